//! The scene dictionary read into typed settings: every model chosen, every
//! range checked, before anything is built. What a scene keeps of its
//! dictionary is this, not the tree.

use super::MIN_STEPS_PER_CONTACT;
use crate::config::{
    Allowed, ConfigError, ConfigErrorKind, DemProperties, DictSource, Injector, Limit,
    ParticleSettings, SolutionSettings,
};
use crate::contact::{rolling, ContactSide};
use crate::math::Real;
use crate::models::{read_injector, read_wall_motion, select_contact_law};
use crate::step::LawPasses;
use crate::wall::{GluedSpheresSettings, WallMethod, WallMotion};
use serde_json::Value;

/// One side of contact, particle–particle (`collision`) or particle–wall
/// (`walls`): its law and its rolling friction.
#[derive(Debug)]
pub(super) struct ContactSettings {
    /// The contact law.
    pub law: Box<dyn LawPasses>,
    /// Rolling friction μ_r [-] (0: no rolling resistance).
    pub rolling_friction: Real,
}

/// The `walls` dictionary, read.
#[derive(Debug)]
pub(super) struct WallSettings {
    /// The particle–wall contact law and rolling friction.
    pub contact: ContactSettings,
    /// How walls are detected.
    pub method: WallMethod,
    /// The glued spheres' settings (method gluedSpheres only).
    pub glued: Option<GluedSpheresSettings>,
    /// Prescribed motions of wall patches, by patch name.
    pub motions: Vec<(String, WallMotion)>,
}

/// The whole scene dictionary but the gas, read and checked.
#[derive(Debug)]
pub(super) struct SceneSettings {
    /// DEM time stepping.
    pub solution: SolutionSettings,
    /// Particle material and the initial-state checks.
    pub particles: ParticleSettings,
    /// The injectors, by name.
    pub injectors: Vec<(String, Injector)>,
    /// Particle–particle contact.
    pub pair: ContactSettings,
    /// Particle–wall contact.
    pub wall: WallSettings,
}

impl SceneSettings {
    /// Read `props`, the parsed dictionary of `src` (its `gas` is the
    /// coupling's to read).
    pub fn read(props: DemProperties, src: &DictSource) -> Result<Self, ConfigError> {
        check_particles(&props.particles, src)?;
        check_solution(&props.solution, src)?;
        Ok(Self {
            injectors: read_injectors(&props.injection, src)?,
            pair: read_contact(&props.collision, "collision", ContactSide::Pair, &[], src)?,
            wall: read_walls(&props.walls, src)?,
            solution: props.solution,
            particles: props.particles,
        })
    }
}

/// The ranges of `particles`.
fn check_particles(p: &ParticleSettings, src: &DictSource) -> Result<(), ConfigError> {
    src.check(
        "particles.density",
        p.density,
        Allowed::POSITIVE,
        " [kg/m^3]",
    )?;
    src.check(
        "particles.overlapTolerance",
        p.overlap_tolerance,
        Allowed::between(Limit::Closed(0.0), Limit::Open(0.5)),
        "",
    )
}

/// The ranges of `solution`.
fn check_solution(s: &SolutionSettings, src: &DictSource) -> Result<(), ConfigError> {
    src.check(
        "solution.timeStepFraction",
        s.time_step_fraction,
        Allowed::between(Limit::Open(0.0), Limit::Closed(1.0 / MIN_STEPS_PER_CONTACT)),
        &format!(" (at least {MIN_STEPS_PER_CONTACT} steps per contact)"),
    )?;
    if let Some(dt) = s.time_step {
        src.check("solution.timeStep", dt, Allowed::POSITIVE, " [s]")?;
    }
    src.check(
        "solution.impactSpeed",
        s.impact_speed,
        Allowed::POSITIVE,
        " [m/s]",
    )?;
    src.check(
        "solution.skin",
        s.skin,
        Allowed::between(Limit::Closed(0.0), Limit::Closed(1.0)),
        " (fraction of the largest diameter)",
    )
}

/// Every injector of `injection` (at least one).
fn read_injectors(
    injection: &std::collections::BTreeMap<String, Value>,
    src: &DictSource,
) -> Result<Vec<(String, Injector)>, ConfigError> {
    if injection.is_empty() {
        return Err(src.bad_value(
            "injection",
            "gives no injector: add at least one (type file or box)",
        ));
    }
    injection
        .iter()
        .map(|(name, tree)| {
            Ok((
                name.clone(),
                read_injector(tree, &format!("injection.{name}"), src)?,
            ))
        })
        .collect()
}

/// The law and rolling friction of the block `tree` at `path`, which may
/// also hold `other_entries`.
fn read_contact(
    tree: &Value,
    path: &str,
    side: ContactSide,
    other_entries: &[&str],
    src: &DictSource,
) -> Result<ContactSettings, ConfigError> {
    let mut allowed = other_entries.to_vec();
    allowed.push(rolling::ENTRY);
    Ok(ContactSettings {
        law: select_contact_law(tree, path, side, &allowed, src)?,
        rolling_friction: rolling::read_coefficient(tree, path, src)?,
    })
}

/// The `walls` dictionary.
fn read_walls(tree: &Value, src: &DictSource) -> Result<WallSettings, ConfigError> {
    let contact = read_contact(
        tree,
        "walls",
        ContactSide::Wall,
        &["method", "gluedSpheres", "motion"],
        src,
    )?;
    let method = match tree.get("method") {
        None => WallMethod::Rigid,
        Some(word) => src.parse(word, "walls.method")?,
    };
    let glued = match (method, tree.get("gluedSpheres")) {
        (WallMethod::GluedSpheres, Some(tree)) => Some(GluedSpheresSettings::from_tree(
            tree,
            "walls.gluedSpheres",
            src,
        )?),
        (WallMethod::GluedSpheres, None) => {
            return Err(src.error("walls.gluedSpheres", ConfigErrorKind::MissingEntry))
        }
        _ => None,
    };
    let mut motions = Vec::new();
    if let Some(tree) = tree.get("motion") {
        let dict = tree
            .as_object()
            .ok_or_else(|| src.bad_value("walls.motion", "must be a dictionary of patch names"))?;
        for (name, m) in dict {
            let motion = read_wall_motion(m, &format!("walls.motion.{name}"), src)?;
            motions.push((name.clone(), motion));
        }
    }
    Ok(WallSettings {
        contact,
        method,
        glued,
        motions,
    })
}
