//! The scene: particles, contact laws, walls and gravity, advanced in time.
//!
//! Life cycle: [`Scene::from_json`] (settings) → [`Scene::add_wall_patch`]
//! and [`Scene::set_gravity`] → [`Scene::inject`] and/or
//! [`Scene::add_particle`] → [`Scene::finalise`] (checks, time step) →
//! [`Scene::evolve`] as often as needed, with [`Scene::remove_ids`] for
//! particles the flow solver removed.

use crate::config::{ConfigError, ConfigErrorKind, DemProperties, DictSource, Injector};
use crate::contact::{effective, rolling, select_contact_law, ContactLaw, ContactSide};
use crate::coupling::{self, GasCoupling, GasMomentum, GasProperties};
use crate::forces::{
    OwedForces, PairStep, PairTally, PassWaits, WallCandidates, WallJob, WallOutput,
};
use crate::integrate::{self, AfterForces};
use crate::math::{Real, Vec3};
use crate::neighbour::{CellGrid, PairList};
use crate::particles::injection::{fill_box, read_positions_file};
use crate::particles::{InitialParticle, Origin, ParticleRun, ParticleStore};
use crate::wall::{
    face_interior_contacts, face_under_centre, near_faces, ContactPlane, FaceBins, GluedSpheres,
    GluedSpheresSettings, RigidSurface, WallContact, WallMotion, WallSet,
};
use rayon::prelude::*;
use serde_json::Value;
use std::fmt;
use std::path::Path;
use std::sync::Arc;
use std::time::{Duration, Instant};

/// Fewest DEM steps allowed per contact time: a requested step beyond
/// t_c / MIN_STEPS_PER_CONTACT is refused (the default is 1/20 of t_c).
pub const MIN_STEPS_PER_CONTACT: Real = 10.0;

/// A failure while setting up or advancing the scene.
#[derive(Clone, Debug, PartialEq)]
pub enum StepError {
    /// Settings or initial particles are wrong.
    Config(ConfigError),
    /// The state is not usable (no particles, a wall patch refused, ...).
    Setup(String),
    /// The run failed at time `time`.
    Run { time: Real, message: String },
}

impl fmt::Display for StepError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            StepError::Config(e) => write!(f, "{e}"),
            StepError::Setup(m) => f.write_str(m),
            StepError::Run { time, message } => write!(f, "at DEM time {time:e} s: {message}"),
        }
    }
}

impl std::error::Error for StepError {}

impl From<ConfigError> for StepError {
    fn from(e: ConfigError) -> Self {
        StepError::Config(e)
    }
}

/// The tangential spring of a particle pair: (id_a, id_b) with id_a < id_b, ξ on a [m].
pub type PairSpring = ((i64, i64), Vec3);

/// The tangential spring of a wall contact: particle id, contact normal, ξ [m].
pub type WallSpring = (i64, Vec3, Vec3);

/// How walls are detected.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum WallMethod {
    /// Face interiors only (exact inside concave boundaries; misses convex
    /// edges and vertices): the naive baseline.
    FaceInterior,
    /// RIGID: faces, edges and vertices, contacts at the local minima of the
    /// distance to the wall surface (see `wall::rigid`).
    Rigid,
    /// Spheres glued on the faces: the traditional baseline (see `wall::glued_spheres`).
    GluedSpheres,
}

const WALL_METHODS: &[(&str, WallMethod)] = &[
    ("faceInterior", WallMethod::FaceInterior),
    ("gluedSpheres", WallMethod::GluedSpheres),
    ("rigid", WallMethod::Rigid),
];

/// Contacts of a sphere with the wall faces near it: RIGID when its surface
/// is given, glued spheres when they are, face interiors otherwise.
fn detect_wall_contacts(
    walls: &WallSet,
    rigid: Option<&RigidSurface>,
    glued: Option<&GluedSpheres>,
    faces: &[u32],
    centre: &Vec3,
    radius: Real,
    out: &mut Vec<WallContact>,
) {
    match (rigid, glued) {
        (Some(surface), _) => surface.contacts(walls, faces, centre, radius, out),
        (None, Some(g)) => g.contacts(centre, radius, out),
        (None, None) => face_interior_contacts(walls, faces, centre, radius, out),
    }
}

/// Move the face whose centre is nearest to `x` to the front of `faces` (the
/// others keep their order): RIGID looks at it first, and when the sphere's
/// contact disk lies inside it or clear of its plane's rim, skips the rest of
/// its plane ([`RigidSurface::contacts`]).
pub(crate) fn nearest_face_first(walls: &WallSet, x: &Vec3, faces: &mut [u32]) {
    let nearest = faces
        .iter()
        .enumerate()
        .map(|(k, &f)| (k, (walls.faces[f as usize].centre - x).norm_squared()))
        .fold(
            (0, Real::INFINITY),
            |best, kd| if kd.1 < best.1 { kd } else { best },
        )
        .0;
    faces[..=nearest].rotate_right(1);
}

/// Neighbour-list builds between two reorderings of the particles. Particles
/// drift apart in memory slowly (a build happens when one has moved half the
/// skin), while a reordering moves every array and carries the history by
/// id: 8 keeps memory order and saves most of that work.
const REORDER_EVERY: usize = 8;

/// How far a particle's centre may move from where the wall faces near it
/// were listed before they are listed anew [m], for a neighbour skin `skin`
/// [m]: twice the skin. The longer it is, the less often a particle is listed
/// and the more faces each listing keeps (on a finely meshed wall the
/// listing costs more than the pair list's build; the wall pass changes
/// little). Particles at rest near a wall keep their listing while they stay.
fn wall_listing_travel(skin: Real) -> Real {
    2.0 * skin
}

/// Particles per task when the wall faces near each particle are listed.
const CANDIDATE_CHUNK: usize = 1024;

/// Counts from the last evolve call.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct StepStats {
    /// Particle–particle contacts at the last step.
    pub pair_contacts: usize,
    /// Particle–wall contacts at the last step.
    pub wall_contacts: usize,
    /// Largest overlap at the last step, as a fraction of the particle diameter [-].
    pub max_overlap_fraction: Real,
    /// DEM steps taken by the last evolve call.
    pub steps: usize,
    /// Elastic energy stored in all contacts at the last step [J] (with energy tracking on).
    pub elastic_energy: Real,
    /// Mean overlap of the particle–particle contacts over the smaller diameter [-].
    pub mean_pair_overlap_fraction: Real,
}

/// Run time spent in each pass of the DEM, summed over the run.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct PassTimes {
    /// Neighbour-list rebuilds (with the reordering and the wall candidates).
    pub neighbour: Duration,
    /// The part of `neighbour` that lists the wall faces near each particle.
    pub wall_listing: Duration,
    /// Pair contacts, and the closing of each block of particles after them:
    /// the wall and gas forces added, the half kicks and the drift.
    pub pair: Duration,
    /// Wall contacts (their detection and forces). They run among the pair
    /// pass's tasks: this is the threads' time they took over the number of
    /// threads, and `pair` the rest of the pass.
    pub wall: Duration,
    /// The opening half kick of a run of steps, and the totals of each step.
    pub integrate: Duration,
    /// The threads' time outside the pair pass's tasks, summed over the
    /// threads (part of `pair` and `wall`): mostly waiting for the others
    /// at the end of its two rounds.
    pub pair_waits: PassWaits,
    /// DEM steps taken.
    pub steps: u64,
}

/// Everything the DEM advances.
#[derive(Debug)]
pub struct Scene {
    /// Where the settings came from (for messages).
    src: DictSource,
    /// Typed settings.
    props: DemProperties,
    /// Particle state.
    pub particles: ParticleStore,
    /// Particle–particle contact law.
    pair_law: Box<dyn ContactLaw>,
    /// Particle–wall contact law.
    wall_law: Box<dyn ContactLaw>,
    /// Rolling friction μ_r of pairs and of walls [-] (0: no rolling resistance).
    rolling_friction: [Real; 2],
    /// Wall detection method.
    wall_method: WallMethod,
    /// Wall faces.
    walls: WallSet,
    /// Broad phase for walls.
    bins: FaceBins,
    /// The wall surface with its edge and vertex adjacency (method rigid).
    rigid: Option<RigidSurface>,
    /// Glued-sphere settings (method gluedSpheres).
    glued_settings: Option<GluedSpheresSettings>,
    /// The glued spheres (method gluedSpheres).
    glued: Option<GluedSpheres>,
    /// Motions of wall patches by name, as read (`walls.motion`).
    motion_settings: Vec<(String, WallMotion)>,
    /// Motion of each wall patch (set by finalise).
    motions: Vec<WallMotion>,
    /// Broad phase for pairs.
    grid: CellGrid,
    /// Verlet list of pairs with their tangential history.
    pairs: PairList,
    /// Pair forces owed across blocks, per block (scratch of the pair pass).
    pair_deferred: Vec<OwedForces>,
    /// The radius and mass of every particle when all are alike, found at
    /// each pair-list build (the pair pass then reads them from no array).
    uniform_sizes: Option<(Real, Real)>,
    /// Centre of each particle when its wall faces were last listed, and the
    /// pair-list build then (empty when none are).
    wall_listed_from: Vec<(Vec3, u32)>,
    /// Wall contacts of each particle in the current step.
    wall_out: WallOutput,
    /// Wall faces near each particle, listed with the pair list.
    wall_candidates: WallCandidates,
    /// Threads of the force and integration passes.
    pool: Arc<rayon::ThreadPool>,
    /// Gravitational acceleration [m/s^2].
    gravity: Vec3,
    /// DEM time step [s] (set by finalise).
    dt: Real,
    /// Shortest contact time [s] and which contact it is.
    contact_time: (Real, &'static str),
    /// DEM time [s].
    time: Real,
    /// Next free particle id.
    next_id: i64,
    /// Where each initial particle came from (until finalise).
    origins: Vec<Origin>,
    /// Force [N] and moment about the origin [N m] on each wall patch,
    /// time-averaged over the last evolve call (6 values per patch).
    patch_loads: Vec<Real>,
    /// Per-patch impulse accumulated during an evolve call.
    patch_impulse: Vec<Real>,
    /// Force and moment on each wall patch at the current instant.
    patch_now: Vec<Real>,
    /// Counts from the last step.
    stats: StepStats,
    /// Whether finalise has run.
    ready: bool,
    /// Whether contacts' elastic energy is summed every step (for energy balances).
    track_energy: bool,
    /// The gas coupling (`gas` in the dictionary); None: DEM only.
    gas: Option<GasCoupling>,
    /// Time evolved since the gas state was last set [s].
    gas_interval: Real,
    /// Run time of each pass.
    times: PassTimes,
}

impl Scene {
    /// Scene from the settings tree (`settings_json`) of `file`, with the
    /// adapter's map of entry lines (`lines_json`, may be empty).
    pub fn from_json(
        file: &str,
        settings_json: &str,
        lines_json: &str,
    ) -> Result<Self, ConfigError> {
        let src = DictSource::with_lines_json(file, lines_json)?;
        let tree: Value = serde_json::from_str(settings_json).map_err(|e| {
            src.error(
                "",
                ConfigErrorKind::Syntax(format!("bad settings tree from the adapter: {e}")),
            )
        })?;
        Self::from_tree(&tree, src)
    }

    /// Scene from a settings tree and its source.
    pub fn from_tree(tree: &Value, src: DictSource) -> Result<Self, ConfigError> {
        let props: DemProperties = src.parse(tree, "")?;
        let p = &props.particles;
        if !(p.density > 0.0 && p.density.is_finite()) {
            return Err(src.bad_value(
                "particles.density",
                format!("{} is not allowed: it must be > 0 [kg/m^3]", p.density),
            ));
        }
        if !(0.0..0.5).contains(&p.overlap_tolerance) {
            return Err(src.bad_value(
                "particles.overlapTolerance",
                format!(
                    "{} is not allowed: it must be in [0, 0.5)",
                    p.overlap_tolerance
                ),
            ));
        }
        let s = &props.solution;
        if !(s.time_step_fraction > 0.0 && s.time_step_fraction <= 1.0 / MIN_STEPS_PER_CONTACT) {
            return Err(src.bad_value(
                "solution.timeStepFraction",
                format!(
                    "{} is not allowed: it must be in (0, {}] (at least {} steps per contact)",
                    s.time_step_fraction,
                    1.0 / MIN_STEPS_PER_CONTACT,
                    MIN_STEPS_PER_CONTACT
                ),
            ));
        }
        if let Some(dt) = s.time_step {
            if !(dt > 0.0 && dt.is_finite()) {
                return Err(src.bad_value(
                    "solution.timeStep",
                    format!("{dt} is not allowed: it must be > 0 [s]"),
                ));
            }
        }
        if !(s.impact_speed > 0.0 && s.impact_speed.is_finite()) {
            return Err(src.bad_value(
                "solution.impactSpeed",
                format!("{} is not allowed: it must be > 0 [m/s]", s.impact_speed),
            ));
        }
        if !(s.skin >= 0.0 && s.skin <= 1.0) {
            return Err(src.bad_value(
                "solution.skin",
                format!(
                    "{} is not allowed: it must be in [0, 1] (fraction of the largest diameter)",
                    s.skin
                ),
            ));
        }
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(s.threads)
            .build()
            .map_err(|e| {
                src.bad_value(
                    "solution.threads",
                    format!("cannot start {} threads: {e}", s.threads),
                )
            })?;
        if props.injection.is_empty() {
            return Err(src.bad_value(
                "injection",
                "gives no injector: add at least one (type file or box)",
            ));
        }
        for (name, tree) in &props.injection {
            Injector::from_tree(tree, &format!("injection.{name}"), &src)?;
        }
        let pair_law = select_contact_law(
            &props.collision,
            "collision",
            ContactSide::Pair,
            &[rolling::ENTRY],
            &src,
        )?;
        let wall_law = select_contact_law(
            &props.walls.tree,
            "walls",
            ContactSide::Wall,
            &["method", "gluedSpheres", "motion", rolling::ENTRY],
            &src,
        )?;
        let rolling_friction = [
            rolling::read_coefficient(&props.collision, "collision", &src)?,
            rolling::read_coefficient(&props.walls.tree, "walls", &src)?,
        ];
        let wall_method = match props.walls.tree.get("method") {
            None => WallMethod::Rigid,
            Some(Value::String(name)) => WALL_METHODS
                .iter()
                .find(|(n, _)| n == name)
                .map(|(_, m)| *m)
                .ok_or_else(|| {
                    src.error(
                        "walls.method",
                        ConfigErrorKind::UnknownModel {
                            name: name.clone(),
                            valid: WALL_METHODS.iter().map(|(n, _)| n.to_string()).collect(),
                        },
                    )
                })?,
            Some(_) => return Err(src.bad_value("walls.method", "must be a word")),
        };
        let glued_settings = match (wall_method, props.walls.tree.get("gluedSpheres")) {
            (WallMethod::GluedSpheres, Some(tree)) => Some(GluedSpheresSettings::from_tree(
                tree,
                "walls.gluedSpheres",
                &src,
            )?),
            (WallMethod::GluedSpheres, None) => {
                return Err(src.error("walls.gluedSpheres", ConfigErrorKind::MissingEntry))
            }
            _ => None,
        };
        let gas = match &props.gas {
            Some(settings) => Some(GasCoupling::from_settings(settings.clone(), &src)?),
            None => None,
        };
        let mut motions = Vec::new();
        if let Some(tree) = props.walls.tree.get("motion") {
            let dict = tree.as_object().ok_or_else(|| {
                src.bad_value("walls.motion", "must be a dictionary of patch names")
            })?;
            for (name, m) in dict {
                motions.push((
                    name.clone(),
                    WallMotion::from_tree(m, &format!("walls.motion.{name}"), &src)?,
                ));
            }
        }
        let mut particles = ParticleStore::default();
        if gas.is_some() {
            particles.enable_gas();
        }
        Ok(Self {
            src,
            props,
            particles,
            pair_law,
            wall_law,
            rolling_friction,
            wall_method,
            walls: WallSet::default(),
            bins: FaceBins::default(),
            rigid: None,
            glued_settings,
            glued: None,
            motion_settings: motions,
            motions: Vec::new(),
            grid: CellGrid::default(),
            pairs: PairList::default(),
            pair_deferred: Vec::new(),
            uniform_sizes: None,
            wall_listed_from: Vec::new(),
            wall_out: WallOutput::default(),
            wall_candidates: WallCandidates::new(),
            pool: Arc::new(pool),
            gravity: Vec3::zeros(),
            dt: 0.0,
            contact_time: (0.0, ""),
            time: 0.0,
            next_id: 0,
            origins: Vec::new(),
            patch_loads: Vec::new(),
            patch_impulse: Vec::new(),
            patch_now: Vec::new(),
            stats: StepStats::default(),
            ready: false,
            track_energy: false,
            gas,
            gas_interval: 0.0,
            times: PassTimes::default(),
        })
    }

    /// Add a wall patch (see [`WallSet::add_patch`] for the arrays).
    pub fn add_wall_patch(
        &mut self,
        name: &str,
        points: &[Real],
        offsets: &[i32],
        labels: &[i32],
    ) -> Result<(), StepError> {
        self.walls
            .add_patch(name, points, offsets, labels)
            .map_err(|e| StepError::Setup(e.to_string()))?;
        self.patch_loads.resize(6 * self.walls.n_patches(), 0.0);
        self.patch_impulse.resize(6 * self.walls.n_patches(), 0.0);
        self.patch_now.resize(6 * self.walls.n_patches(), 0.0);
        self.ready = false;
        Ok(())
    }

    /// Set gravitational acceleration [m/s^2].
    pub fn set_gravity(&mut self, g: Vec3) {
        self.gravity = g;
    }

    /// Create the particles of every injector; `case_dir` is the case root.
    /// Returns how many were added.
    pub fn inject(&mut self, case_dir: &Path) -> Result<usize, StepError> {
        let mut all: Vec<InitialParticle> = Vec::new();
        for (name, tree) in &self.props.injection {
            let path = format!("injection.{name}");
            match Injector::from_tree(tree, &path, &self.src)? {
                Injector::File(f) => {
                    all.extend(read_positions_file(case_dir, &f, &path, &self.src)?)
                }
                Injector::Box(b) => all.extend(fill_box(name, &b, &path, &self.src)?),
            }
        }
        let n = all.len();
        for p in all {
            let id = self.next_id;
            self.add_initial(id, p);
        }
        Ok(n)
    }

    fn add_initial(&mut self, id: i64, p: InitialParticle) {
        self.particles.push(
            id,
            p.pos,
            0.5 * p.diameter,
            p.vel,
            p.omega,
            self.props.particles.density,
        );
        self.origins.push(p.origin);
        self.next_id = self.next_id.max(id + 1);
        self.ready = false;
    }

    /// Add one particle with a given global id (a restart); `origin` names it in messages.
    pub fn add_particle(
        &mut self,
        id: i64,
        pos: Vec3,
        diameter: Real,
        vel: Vec3,
        omega: Vec3,
        origin: Origin,
    ) -> Result<(), StepError> {
        if !(diameter > 0.0 && diameter.is_finite()) {
            return Err(StepError::Setup(format!(
                "{origin}: diameter {diameter} is not allowed: it must be > 0 [m]"
            )));
        }
        self.add_initial(
            id,
            InitialParticle {
                pos,
                diameter,
                vel,
                omega,
                origin,
            },
        );
        Ok(())
    }

    /// Check the initial state, choose the time step and build the broad phases.
    pub fn finalise(&mut self) -> Result<(), StepError> {
        if self.gas.as_ref().is_some_and(|g| g.properties.is_none()) {
            return Err(StepError::Setup(format!(
                "{}: gas: the flow solver gave no gas density and viscosity",
                self.src.file
            )));
        }
        if self.particles.is_empty() {
            return Err(StepError::Setup(format!(
                "{}: injection: the injectors give no particles",
                self.src.file
            )));
        }
        if self.walls.faces.is_empty() {
            return Err(StepError::Setup(
                "the mesh has no wall patch: rigidDemFoam needs at least one boundary patch of type wall".into(),
            ));
        }
        if self.wall_method == WallMethod::Rigid {
            // the clearances are asked up to a radius plus a listing's travel,
            // less than this
            let skin = self.props.solution.skin * 2.0 * self.particles.max_radius();
            self.rigid = Some(RigidSurface::build_with_reach(
                &self.walls,
                self.particles.max_radius() + wall_listing_travel(skin) + skin,
            ));
        }
        self.motions =
            crate::wall::motion::check_motions(&self.walls, &self.motion_settings, &self.src)?;
        if let Some(settings) = self.glued_settings {
            self.glued = Some(GluedSpheres::build(
                &self.walls,
                settings,
                self.particles.max_radius(),
            ));
        }
        self.check_initial_overlaps()?;
        self.choose_time_step()?;
        let bin_size = 2.0 * self.particles.max_radius();
        let skin = self.props.solution.skin * 2.0 * self.particles.max_radius();
        // the farthest a particle's wall candidates are looked for (see
        // rebuild_pairs): the bin of its centre then lists them all
        // (a hair more, for the round-off of the same sum in another order)
        let reach = (self.particles.max_radius()
            + wall_listing_travel(skin)
            + self.glued.as_ref().map_or(0.0, |g| g.radius()))
            * (1.0 + 1e-12);
        self.bins = FaceBins::build_with_margin(&self.walls.faces, bin_size, reach);
        let restored = std::mem::take(&mut self.pairs);
        self.pairs = PairList::new(skin);
        self.wall_listed_from.clear();
        self.wall_candidates = WallCandidates::new();
        self.pairs
            .set_history_by_ids(restored.history_by_ids(&self.particles.id));
        let pool = Arc::clone(&self.pool);
        pool.install(|| self.compute_forces(0.0, 0.0, true, None));
        self.wall_out
            .store_springs(&mut self.particles.wall_springs);
        self.ready = true;
        Ok(())
    }

    fn check_initial_overlaps(&mut self) -> Result<(), StepError> {
        let tol = self.props.particles.overlap_tolerance;
        let p = &self.particles;
        self.grid.rebuild(&p.pos, 2.0 * p.max_radius());
        // a restarted particle's overlaps with others restarted are contacts
        let restarted: Vec<bool> = self
            .origins
            .iter()
            .map(|o| matches!(o, Origin::Restart { .. }))
            .collect();
        let mut worst: Option<(usize, usize, Real)> = None;
        self.grid.for_each_candidate_pair(|i, j| {
            if restarted[i] && restarted[j] {
                return;
            }
            let allowed = 2.0 * tol * p.radius[i].min(p.radius[j]);
            let overlap = p.radius[i] + p.radius[j] - (p.pos[i] - p.pos[j]).norm();
            if overlap > allowed && worst.is_none_or(|w| overlap > w.2) {
                worst = Some((i, j, overlap));
            }
        });
        if let Some((i, j, overlap)) = worst {
            let d = 2.0 * p.radius[i].min(p.radius[j]);
            return Err(StepError::Setup(format!(
                "initial particles overlap: particle {} ({}) and particle {} ({}) overlap by {:.3} % \
                 of the smaller diameter; {}: particles.overlapTolerance allows {} %",
                p.id[i], self.origins[i], p.id[j], self.origins[j],
                100.0 * overlap / d, self.src.file, 100.0 * tol
            )));
        }
        let bins = FaceBins::build(&self.walls.faces, 2.0 * p.max_radius());
        let mut scratch = Vec::new();
        let mut contacts = Vec::new();
        for i in (0..p.len()).filter(|&i| !restarted[i]) {
            let reach = Vec3::repeat(p.radius[i]);
            bins.candidates(&(p.pos[i] - reach), &(p.pos[i] + reach), &mut scratch);
            detect_wall_contacts(
                &self.walls,
                self.rigid.as_ref(),
                self.glued.as_ref(),
                &scratch,
                &p.pos[i],
                p.radius[i],
                &mut contacts,
            );
            if let Some(c) = contacts
                .iter()
                .find(|c| c.overlap > 2.0 * tol * p.radius[i])
            {
                return Err(StepError::Setup(format!(
                    "initial particle {} ({}) overlaps wall patch '{}' by {:.3} % of its diameter; \
                     {}: particles.overlapTolerance allows {} %",
                    p.id[i], self.origins[i], self.walls.patch_names[c.patch],
                    100.0 * c.overlap / (2.0 * p.radius[i]), self.src.file, 100.0 * tol
                )));
            }
            if let Some(f) = face_under_centre(&self.walls, &scratch, &p.pos[i], 1e-9 * p.radius[i])
            {
                return Err(StepError::Setup(format!(
                    "initial particle {} ({}) has its centre on wall patch '{}': half of it is \
                     inside the wall; move it at least one radius ({} m) away from the wall",
                    p.id[i],
                    self.origins[i],
                    self.walls.patch_names[self.walls.faces[f as usize].patch],
                    p.radius[i]
                )));
            }
        }
        Ok(())
    }

    /// Shortest contact time over the particle sizes present, pairs and walls.
    fn choose_time_step(&mut self) -> Result<(), StepError> {
        let p = &self.particles;
        let (mut m_min, mut r_min) = (Real::INFINITY, Real::INFINITY);
        for i in 0..p.len() {
            if p.mass[i] < m_min {
                m_min = p.mass[i];
                r_min = p.radius[i];
            }
        }
        // laws whose contact time depends on the impact speed (Hertz) take
        // solution.impactSpeed; effective radius r/2 between two equal spheres
        let speed = self.props.solution.impact_speed;
        let pair =
            self.pair_law
                .contact_time(effective(m_min, m_min), effective(r_min, r_min), speed);
        let wall = self.wall_law.contact_time(m_min, r_min, speed);
        if !(pair.is_finite() && wall.is_finite() && pair > 0.0 && wall > 0.0) {
            return Err(StepError::Setup(format!(
                "{}: no finite contact time (pairs {pair:e} s, walls {wall:e} s): \
                 check the contact laws' coefficients and solution.impactSpeed",
                self.src.file
            )));
        }
        self.contact_time = if pair <= wall {
            (pair, "particle-particle contact of the lightest particles")
        } else {
            (wall, "particle-wall contact of the lightest particle")
        };
        let t_c = self.contact_time.0;
        let bound = t_c / MIN_STEPS_PER_CONTACT;
        self.dt = match self.props.solution.time_step {
            Some(dt) if dt > bound => {
                return Err(StepError::Config(self.src.bad_value(
                    "solution.timeStep",
                    format!(
                        "{dt:e} s is beyond the stability bound {bound:e} s (t_c/{MIN_STEPS_PER_CONTACT}, \
                         with the shortest contact time t_c = {t_c:e} s of the {}); \
                         set at most {bound:e} or remove the entry for the default t_c*{}",
                        self.contact_time.1, self.props.solution.time_step_fraction
                    ),
                )))
            }
            Some(dt) => dt,
            None => self.props.solution.time_step_fraction * t_c,
        };
        Ok(())
    }

    /// Advance by `duration` [s] in equal steps no longer than the DEM time step.
    pub fn evolve(&mut self, duration: Real) -> Result<(), StepError> {
        if !self.ready {
            return Err(StepError::Setup("evolve called before finalise".into()));
        }
        if !(duration > 0.0 && duration.is_finite()) {
            return Err(StepError::Run {
                time: self.time,
                message: format!("duration {duration} must be > 0"),
            });
        }
        if self.props.particles.fixed {
            // a fixed bed: no motion, the gas's drag is taken by the fixture
            for g in &mut self.particles.gas {
                g.drag_impulse += g.drag_force * duration;
            }
            self.time += duration;
            self.gas_interval += duration;
            self.stats.steps = 0;
            return Ok(());
        }
        let n = ((duration / self.dt) * (1.0 - 1e-12)).ceil().max(1.0) as usize;
        let h = duration / n as Real;
        self.patch_impulse.iter_mut().for_each(|x| *x = 0.0);
        let pool = Arc::clone(&self.pool);
        pool.install(|| self.steps(n, h));
        for (load, imp) in self.patch_loads.iter_mut().zip(&self.patch_impulse) {
            *load = imp / duration;
        }
        self.gas_interval += duration;
        self.stats.steps = n;
        if let Some(i) = (0..self.particles.len())
            .find(|&i| !self.particles.pos[i].iter().all(|x| x.is_finite()))
        {
            return Err(StepError::Run {
                time: self.time,
                message: format!(
                    "particle {} has a non-finite position: the DEM step {:e} s is too long for this scene",
                    self.particles.id[i], self.dt
                ),
            });
        }
        Ok(())
    }

    /// `n` velocity-Verlet steps of length `h` [s]. The closing half kick of
    /// each step and the opening half kick and drift of the next are one pass
    /// over the particles (the same sums as two), done block by block at the
    /// end of the pair pass, and the drift measures how far the particles
    /// have moved since the pair list was built.
    fn steps(&mut self, n: usize, h: Real) {
        let start = Instant::now();
        let mut kicks = integrate::HalfKicks::default();
        kicks.set(&self.particles, h);
        let mut moved =
            integrate::kick_drift(&mut self.particles, &kicks, h, self.pairs.reference());
        self.times.integrate += start.elapsed();
        for s in 0..n {
            // impulses count each half kick with the force that kick applies
            // (the kicks count the particles' drag impulses)
            for (imp, f) in self.patch_impulse.iter_mut().zip(&self.patch_now) {
                *imp += f * (0.5 * h);
            }
            let then = if s + 1 < n {
                AfterForces::KickKickDrift
            } else {
                AfterForces::Kick
            };
            // (the totals are read after the last step only)
            moved = self.compute_forces(h, moved, s + 1 == n, Some((&mut kicks, then)));
            for (imp, f) in self.patch_impulse.iter_mut().zip(&self.patch_now) {
                *imp += f * (0.5 * h);
            }
            self.time += h;
        }
        // (between runs of steps the particles' list holds them)
        self.wall_out
            .store_springs(&mut self.particles.wall_springs);
        self.times.steps += n as u64;
    }

    /// Gravity, pair contacts and wall contacts at the current state; `h` [s]
    /// is the step over which the tangential springs advance (0: none).
    /// Leaves the per-patch load of this instant in `patch_now`. `moved` is
    /// the largest squared displacement since the pair list was built [m²].
    /// The pair contacts are counted into the step's statistics if `tally`.
    /// With `kick`, the half kicks (`kicks`, for steps of `h`) follow the
    /// forces block by block; returns the largest squared displacement since
    /// the pair list was built after them [m²] (zero without a drift).
    fn compute_forces(
        &mut self,
        h: Real,
        moved: Real,
        tally: bool,
        kick: Option<(&mut integrate::HalfKicks, AfterForces)>,
    ) -> Real {
        let check = Instant::now();
        let reordered =
            self.pairs.needs_rebuild(self.particles.len(), moved) && self.rebuild_pairs();
        let kick = kick.map(|(kicks, then)| {
            if reordered {
                kicks.set(&self.particles, h);
            }
            (&*kicks, then)
        });
        let start = Instant::now();
        self.times.neighbour += start - check;
        let p = &mut self.particles;
        let (walls, rigid, glued) = (&self.walls, self.rigid.as_ref(), self.glued.as_ref());
        let detect = |faces: &[u32], c: &Vec3, r: Real, out: &mut Vec<WallContact>| {
            detect_wall_contacts(walls, rigid, glued, faces, c, r, out)
        };
        // each block of particles closed once its pair and wall forces are
        // summed: the gas forces added, then the kicks
        let close = |run: &mut ParticleRun<'_>| -> Real {
            if !run.gas.is_empty() {
                coupling::add_gas_forces(run.gas, run.vel, run.force);
            }
            kick.map_or(0.0, |(kicks, then)| {
                integrate::kick_run(run, kicks, h, then)
            })
        };
        let (totals, moved) = self.pair_law.pair_pass(
            &mut self.pairs,
            p,
            PairStep {
                dt: h,
                gravity: self.gravity,
                tally: match (tally, self.track_energy) {
                    (false, _) => PairTally::Nothing,
                    (true, false) => PairTally::Contacts,
                    (true, true) => PairTally::ContactsAndEnergy,
                },
                rolling_friction: self.rolling_friction[0],
                uniform: self.uniform_sizes,
                deferred: &mut self.pair_deferred,
                walls: Some(WallJob {
                    law: &*self.wall_law,
                    detect: &detect,
                    motions: &self.motions,
                    candidates: &self.wall_candidates,
                    with_energy: self.track_energy,
                    rolling_friction: self.rolling_friction[1],
                    out: &mut self.wall_out,
                }),
                close: &close,
                waits: &mut self.times.pair_waits,
            },
        );
        let pair_done = Instant::now();
        // (the wall chunks run beside the pair blocks: their share of the
        // pass is the threads' time they took over the threads)
        let wall = self.wall_out.thread_time() / self.threads().max(1) as u32;
        let pass = pair_done - start;
        self.times.wall += wall.min(pass);
        self.times.pair += pass.saturating_sub(wall);
        // totals, serially in index order
        let mut stats = StepStats {
            steps: self.stats.steps,
            pair_contacts: totals.contacts,
            elastic_energy: totals.energy,
            max_overlap_fraction: totals.overlap_max,
            ..StepStats::default()
        };
        if totals.contacts > 0 {
            stats.mean_pair_overlap_fraction = totals.overlap_sum / totals.contacts as Real;
        }
        self.wall_out.patch_loads_into(&mut self.patch_now);
        stats.elastic_energy += self.wall_out.energy();
        stats.max_overlap_fraction = stats.max_overlap_fraction.max(self.wall_out.overlap_max());
        stats.wall_contacts = self.wall_out.n_contacts();
        self.stats = stats;
        self.times.integrate += pair_done.elapsed();
        moved
    }

    /// Rebuild the pair list; every [`REORDER_EVERY`]th time, first put the
    /// particles in cell order so that neighbours sit close in memory
    /// (history then follows the ids; otherwise it is merged by index). Then
    /// renew the wall faces listed near the particles that need it.
    /// Returns whether the particles were put in another order.
    fn rebuild_pairs(&mut self) -> bool {
        // (the particles near walls are listed anew, and may be renumbered)
        self.wall_out
            .store_springs(&mut self.particles.wall_springs);
        let p = &mut self.particles;
        // particles added or removed: indices mean other particles now
        let renumbered = self.pairs.is_detached();
        let reorder = self.pairs.builds.is_multiple_of(REORDER_EVERY) || renumbered;
        if reorder {
            self.pairs.detach(&p.id);
            self.grid
                .rebuild(&p.pos, 2.0 * p.max_radius() + self.pairs.skin());
            let order = self.grid.cell_order().to_vec();
            p.permute(&order);
            if renumbered || self.wall_listed_from.len() != order.len() {
                self.wall_listed_from.clear();
                self.wall_candidates = WallCandidates::new();
            } else {
                self.wall_candidates = self.wall_candidates.permuted(&order);
                self.wall_listed_from = order.iter().map(|&i| self.wall_listed_from[i]).collect();
            }
        }
        self.pairs.rebuild(&mut self.grid, &p.pos, &p.radius, &p.id);
        // (particles come and go only with a build)
        self.uniform_sizes = p.uniform_sizes();
        self.list_wall_faces();
        reorder
    }

    /// List the wall faces near each particle that needs it; the others keep
    /// theirs. A particle moves at most half a skin between two builds, and a
    /// listing serves while its centre stays within the travel of where it
    /// was made: a particle is listed again when the builds since its last
    /// listing, or its distance from where it was, could take it beyond the
    /// travel before the next build (all of them at the first build and after
    /// particles were added or removed). Particles at rest near a wall are
    /// then listed once for many builds.
    fn list_wall_faces(&mut self) {
        let listing = Instant::now();
        let p = &self.particles;
        let skin = self.pairs.skin();
        let travel = wall_listing_travel(skin);
        let build = self.pairs.builds as u32;
        // glued spheres stand out of the faces by their radius
        let beyond = travel + self.glued.as_ref().map_or(0.0, |g| g.radius());
        let (walls, bins, rigid) = (&self.walls, &self.bins, self.rigid.as_ref());
        let (pos, radius) = (&p.pos, &p.radius);
        let fresh = self.wall_listed_from.len() != p.len();
        if fresh {
            self.wall_listed_from = vec![(Vec3::zeros(), 0); p.len()];
        }
        // builds a listing serves, and how far from it a centre may be to be
        // kept for one more
        let builds = (travel / (0.5 * skin)).round() as u32;
        let keep2 = (travel - 0.5 * skin).max(0.0).powi(2);
        let stays = |i: usize, &(from, at): &(Vec3, u32)| {
            !fresh && (build.wrapping_sub(at) < builds || (pos[i] - from).norm_squared() < keep2)
        };
        let old = &self.wall_candidates;
        // in threads by fixed chunks of particles, joined in chunk order: each
        // chunk's old candidates, and its new ones where any changed
        type Chunk = (std::ops::Range<usize>, Option<WallCandidates>);
        let chunks: Vec<Chunk> = self
            .wall_listed_from
            .par_chunks_mut(CANDIDATE_CHUNK)
            .enumerate()
            .map(|(chunk, from)| {
                let first = chunk * CANDIDATE_CHUNK;
                let k0 = old.active.partition_point(|&a| (a as usize) < first);
                let k1 = old
                    .active
                    .partition_point(|&a| (a as usize) < first + from.len());
                if from.iter().enumerate().all(|(j, f)| stays(first + j, f)) {
                    return (k0..k1, None);
                }
                let mut part = WallCandidates::new();
                let (mut near, mut feet, mut planes) = (Vec::new(), Vec::new(), Vec::new());
                // the old candidates walked in step, kept ones copied in runs
                let (mut k, mut run) = (k0, k0);
                for (i, from) in (first..).zip(from.iter_mut()) {
                    while k < k1 && (old.active[k] as usize) < i {
                        k += 1;
                    }
                    let had = k < k1 && old.active[k] as usize == i;
                    if stays(i, from) {
                        continue;
                    }
                    part.append(old, run..k);
                    run = if had { k + 1 } else { k };
                    *from = (pos[i], build);
                    near_faces(walls, bins, &pos[i], radius[i] + beyond, &mut near);
                    if let Some(surface) = rigid {
                        surface.drop_idle_plane_faces(walls, &pos[i], radius[i], travel, &mut near);
                    }
                    if near.is_empty() {
                        continue;
                    }
                    let fast = rigid.is_some_and(|surface| {
                        nearest_face_first(walls, &pos[i], &mut near);
                        surface.foot_faces(walls, &near, &pos[i], radius[i], travel, &mut feet)
                    });
                    planes.clear();
                    if fast {
                        // the planes are all it needs
                        planes.extend(feet.iter().map(|&f| ContactPlane::of_face(walls, f)));
                        part.push(i as u32, &[], &planes);
                    } else {
                        part.push(i as u32, &near, &[]);
                    }
                }
                part.append(old, run..k1);
                (k0..k1, Some(part))
            })
            .collect();
        if chunks.iter().any(|(_, part)| part.is_some()) {
            let mut listed = WallCandidates::new();
            for (kept, part) in &chunks {
                match part {
                    Some(part) => listed.append(part, 0..part.active.len()),
                    None => listed.append(old, kept.clone()),
                }
            }
            self.wall_candidates = listed;
        }
        self.times.wall_listing += listing.elapsed();
    }

    /// Remove particles by global id (those that left the domain). Returns how many.
    pub fn remove_ids(&mut self, ids: &[i64]) -> usize {
        // the solver asks after every fluid step, mostly with none to remove:
        // the pair list stays valid unless one goes
        let mut gone = ids.to_vec();
        gone.sort_unstable();
        if !self
            .particles
            .id
            .iter()
            .any(|i| gone.binary_search(i).is_ok())
        {
            return 0;
        }
        self.pairs.detach(&self.particles.id);
        self.particles.remove_ids(&gone)
    }

    /// Where the particle at index `idx` was defined (`constant/demPositions:4`,
    /// `injection.bed particle 12`), for messages about the initial state.
    pub fn origin(&self, idx: usize) -> String {
        self.origins
            .get(idx)
            .map_or_else(|| "unknown origin".to_string(), |o| o.to_string())
    }

    /// DEM time step [s] (after finalise).
    pub fn time_step(&self) -> Real {
        self.dt
    }

    /// DEM time advanced so far [s].
    pub fn time(&self) -> Real {
        self.time
    }

    /// Whether the scene is coupled to a gas phase (`gas` in the dictionary).
    pub fn gas(&self) -> Option<&GasCoupling> {
        self.gas.as_ref()
    }

    /// Density [kg/m^3] and dynamic viscosity [Pa s] of the gas.
    pub fn set_gas_properties(&mut self, properties: GasProperties) -> Result<(), StepError> {
        let Some(gas) = self.gas.as_mut() else {
            return Err(StepError::Setup(format!(
                "{}: the scene has no gas dictionary",
                self.src.file
            )));
        };
        let valid = |x: Real| x > 0.0 && x.is_finite();
        if !(valid(properties.density) && valid(properties.viscosity)) {
            return Err(StepError::Setup(format!(
                "gas density {} kg/m^3 and viscosity {} Pa s must be > 0",
                properties.density, properties.viscosity
            )));
        }
        gas.properties = Some(properties);
        Ok(())
    }

    /// The gas at each particle for the coming fluid step, in the current
    /// particle order: velocity [m/s], pressure gradient [Pa/m] and void
    /// fraction [-]. Freezes each particle's drag coefficient at the current
    /// slip and restarts the impulse sums.
    pub fn set_gas_state(
        &mut self,
        gas_velocity: &[Vec3],
        pressure_gradient: &[Vec3],
        void_fraction: &[Real],
    ) -> Result<(), StepError> {
        let time = self.time;
        let run_error = |message: String| StepError::Run { time, message };
        let Some(gas) = self.gas.as_ref() else {
            return Err(run_error("set_gas_state on a scene without gas".into()));
        };
        let Some(properties) = gas.properties else {
            return Err(run_error("set_gas_state before set_gas_properties".into()));
        };
        let p = &mut self.particles;
        let n = p.len();
        if gas_velocity.len() != n || pressure_gradient.len() != n || void_fraction.len() != n {
            return Err(run_error(format!(
                "gas state for {} / {} / {} particles, the engine has {n}",
                gas_velocity.len(),
                pressure_gradient.len(),
                void_fraction.len()
            )));
        }
        for i in 0..n {
            let (u, grad, eps) = (gas_velocity[i], pressure_gradient[i], void_fraction[i]);
            if !(eps > 0.0 && eps <= 1.0) {
                return Err(run_error(format!(
                    "particle {}: void fraction {eps} outside (0, 1]",
                    p.id[i]
                )));
            }
            if !(u.iter().chain(grad.iter()).all(|x| x.is_finite())) {
                return Err(run_error(format!(
                    "particle {}: non-finite gas velocity {u:?} or pressure gradient {grad:?}",
                    p.id[i]
                )));
            }
            let d = 2.0 * p.radius[i];
            let slip = (u - p.vel[i]).norm();
            let g = &mut p.gas[i];
            // take the old gas forces out of the force the next half kick applies
            p.force[i] -= g.drag_force + g.pressure_force;
            g.gas_velocity = u;
            g.drag_coefficient = gas.drag.coefficient(d, eps, slip, &properties);
            g.pressure_force = if gas.settings.pressure_gradient_force {
                -grad * (std::f64::consts::PI / 6.0 * d * d * d)
            } else {
                Vec3::zeros()
            };
            g.drag_force = (u - p.vel[i]) * g.drag_coefficient;
            g.drag_impulse = Vec3::zeros();
            p.force[i] += g.drag_force + g.pressure_force;
        }
        self.gas_interval = 0.0;
        Ok(())
    }

    /// The implicit part of the drag, after the gas solve: each particle
    /// receives `K (u_new − u_old) dt`, with `gas_velocity_change` [m/s] the
    /// change of the gas velocity the gas equation used for it (current
    /// order) and `dt` [s] the fluid step.
    pub fn apply_drag_correction(
        &mut self,
        gas_velocity_change: &[Vec3],
        dt: Real,
    ) -> Result<(), StepError> {
        let p = &mut self.particles;
        if !p.has_gas() || gas_velocity_change.len() != p.len() {
            return Err(StepError::Run {
                time: self.time,
                message: format!(
                    "drag correction for {} particles, the engine has {} (gas {})",
                    gas_velocity_change.len(),
                    p.len(),
                    p.has_gas()
                ),
            });
        }
        for (i, du) in gas_velocity_change.iter().enumerate() {
            let impulse = du * (p.gas[i].drag_coefficient * dt);
            if !self.props.particles.fixed {
                p.vel[i] += impulse / p.mass[i];
            }
            p.gas[i].drag_impulse += impulse;
        }
        Ok(())
    }

    /// Sums of what the gas gave the particles since the gas state was set.
    pub fn gas_momentum(&self) -> GasMomentum {
        let mut m = GasMomentum::default();
        for g in &self.particles.gas {
            m.drag += g.drag_impulse;
            m.pressure += g.pressure_force * self.gas_interval;
        }
        m
    }

    /// Run time spent in each DEM pass so far.
    pub fn pass_times(&self) -> PassTimes {
        self.times
    }

    /// Threads of the force and integration passes.
    pub fn threads(&self) -> usize {
        self.pool.current_num_threads()
    }

    /// Total momentum of the particles [kg m/s].
    pub fn momentum(&self) -> Vec3 {
        let p = &self.particles;
        (0..p.len()).map(|i| p.vel[i] * p.mass[i]).sum()
    }

    /// The tangential springs of every contact, for a restart file:
    /// pairs as (id_a, id_b, ξ) with id_a < id_b, walls as (id, normal, ξ).
    pub fn contact_history(&self) -> (Vec<PairSpring>, Vec<WallSpring>) {
        let p = &self.particles;
        let pairs = self.pairs.history_by_ids(&p.id);
        let w = &p.wall_springs;
        let walls = (0..w.len())
            .map(|k| (p.id[w.particle[k] as usize], w.normal[k], w.xi[k]))
            .collect();
        (pairs, walls)
    }

    /// Restore the springs written by [`Scene::contact_history`] (before finalise).
    pub fn set_contact_history(
        &mut self,
        pairs: Vec<((i64, i64), Vec3)>,
        walls: &[(i64, Vec3, Vec3)],
    ) -> Result<(), StepError> {
        let index: std::collections::HashMap<i64, usize> = self
            .particles
            .id
            .iter()
            .enumerate()
            .map(|(i, &id)| (id, i))
            .collect();
        let mut restored = Vec::with_capacity(walls.len());
        for &(id, normal, xi) in walls {
            let i = *index.get(&id).ok_or_else(|| {
                StepError::Setup(format!(
                    "contact history: wall contact of particle {id}, which is not in the cloud"
                ))
            })?;
            restored.push((i as u32, normal, xi));
        }
        self.particles.wall_springs.replace(restored);
        self.pairs.set_history_by_ids(pairs);
        Ok(())
    }

    /// How many times the pair list has been built.
    pub fn neighbour_builds(&self) -> usize {
        self.pairs.builds
    }

    /// Sum the contacts' elastic energy into [`StepStats::elastic_energy`] every step.
    pub fn set_energy_tracking(&mut self, on: bool) {
        self.track_energy = on;
    }

    /// Gravitational potential energy of the particles, zero at the origin [J].
    pub fn gravitational_energy(&self) -> Real {
        let p = &self.particles;
        (0..p.len())
            .map(|i| -p.mass[i] * self.gravity.dot(&p.pos[i]))
            .sum()
    }

    /// Counts from the last step.
    pub fn stats(&self) -> StepStats {
        self.stats
    }

    /// Force [N] and moment about the origin [N m] on each wall patch,
    /// averaged over the last evolve call: 6 values per patch.
    pub fn patch_loads(&self) -> &[Real] {
        &self.patch_loads
    }

    /// Names of the wall patches, in the order of [`Scene::patch_loads`].
    pub fn patch_names(&self) -> &[String] {
        &self.walls.patch_names
    }

    /// A few lines for the log: active models, particles, time step.
    pub fn summary(&self) -> String {
        let p = &self.particles;
        let (dmin, dmax) = p
            .radius
            .iter()
            .fold((Real::INFINITY, 0.0_f64), |(a, b), r| {
                (a.min(2.0 * r), b.max(2.0 * r))
            });
        let method = WALL_METHODS
            .iter()
            .find(|(_, m)| *m == self.wall_method)
            .map_or("", |(n, _)| n);
        let rolling = |mu: Real| {
            if mu > 0.0 {
                format!(", rolling friction {mu}")
            } else {
                String::new()
            }
        };
        let [rolling_pair, rolling_wall] = self.rolling_friction;
        format!(
            "DEM scene ({})\n    particles          : {} (diameter {:e} .. {:e} m, density {} kg/m^3)\n    \
             pair contact       : {}{}\n    wall contact       : {} with {}{}\n    \
             wall patches       : {} ({} faces)\n    gravity            : ({} {} {}) m/s^2\n    \
             DEM time step      : {:e} s (at most {:e} s: a tenth of the shortest contact time {:e} s, {})\n    \
             neighbour list     : skin {:e} m, {} thread(s)\n    \
             gas phase          : {}\n    \
             models off         : {}cohesion{}{}{}",
            self.src.file,
            p.len(), dmin, dmax, self.props.particles.density,
            self.pair_law.describe(), rolling(rolling_pair),
            method, self.wall_law.describe(), rolling(rolling_wall),
            self.walls.patch_names.join(" "), self.walls.faces.len(),
            self.gravity.x, self.gravity.y, self.gravity.z,
            self.dt, self.contact_time.0 / MIN_STEPS_PER_CONTACT, self.contact_time.0, self.contact_time.1,
            self.pairs.skin(), self.threads(),
            self.gas.as_ref().map_or("off (DEM only)".to_string(), |g| g.describe()),
            if rolling_pair > 0.0 || rolling_wall > 0.0 { "" } else { "rolling resistance, " },
            if self.gas.is_some() { "" } else { ", gas phase" },
            if self.pair_law.has_friction() || self.wall_law.has_friction() { "" } else { ", friction" },
            if self.props.particles.fixed { "\n    particles fixed    : yes (a fixed bed: no DEM steps)" } else { "" },
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::SplitMix64;
    use serde_json::json;

    /// A closed box [0, l]² × [0, h], each side meshed as n × n quads with
    /// points of its own (merged by RIGID), normals outward as OpenFOAM's.
    fn gridded_box(s: &mut Scene, l: Real, h: Real, n: usize) {
        let sides = [
            ([0.0, 0.0, 0.0], [0.0, l, 0.0], [l, 0.0, 0.0]),
            ([0.0, 0.0, h], [l, 0.0, 0.0], [0.0, l, 0.0]),
            ([0.0, 0.0, 0.0], [0.0, 0.0, h], [0.0, l, 0.0]),
            ([l, 0.0, 0.0], [0.0, l, 0.0], [0.0, 0.0, h]),
            ([0.0, 0.0, 0.0], [l, 0.0, 0.0], [0.0, 0.0, h]),
            ([0.0, l, 0.0], [0.0, 0.0, h], [l, 0.0, 0.0]),
        ];
        let (mut points, mut offsets, mut labels) = (Vec::new(), vec![0], Vec::new());
        for (o, u, v) in sides {
            let (o, u, v) = (Vec3::from(o), Vec3::from(u), Vec3::from(v));
            let first = (points.len() / 3) as i32;
            for j in 0..=n {
                for i in 0..=n {
                    let x = o + u * (i as Real / n as Real) + v * (j as Real / n as Real);
                    points.extend_from_slice(&[x.x, x.y, x.z]);
                }
            }
            let at = |i: usize, j: usize| first + (j * (n + 1) + i) as i32;
            for j in 0..n {
                for i in 0..n {
                    labels.extend([at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)]);
                    offsets.push(labels.len() as i32);
                }
            }
        }
        s.add_wall_patch("box", &points, &offsets, &labels)
            .expect("valid box");
    }

    /// Check each particle's wall contacts of the last step against RIGID
    /// over every face of the scene; returns how many there are.
    fn assert_listed_contacts_are_those_of_every_face(s: &Scene) -> usize {
        let all: Vec<u32> = (0..s.walls.faces.len() as u32).collect();
        let mut full = Vec::new();
        let listed: Vec<&crate::forces::WallContactOutput> = s.wall_out.contacts().collect();
        let p = &s.particles;
        let surface = s.rigid.as_ref().expect("rigid walls");
        let mut n_full = 0;
        for i in 0..p.len() {
            surface.contacts(&s.walls, &all, &p.pos[i], p.radius[i], &mut full);
            n_full += full.len();
            let mine: Vec<_> = listed.iter().filter(|c| c.particle as usize == i).collect();
            assert_eq!(mine.len(), full.len(), "particle {i} at {:?}", p.pos[i]);
            for c in &full {
                let tol = 1e-9 * p.radius[i];
                assert!(
                    mine.iter().any(|m| (m.point - c.point).norm() < tol
                        && (m.overlap_fraction * 2.0 * p.radius[i] - c.overlap).abs() < tol),
                    "particle {i}: {c:?} not listed"
                );
            }
        }
        n_full
    }

    /// 125 spheres of a hot granular gas of 1 mm (ids 0 to 124) under
    /// gravity in a frictional box of 8 mm meshed as 20 × 20 quads a side,
    /// finalised.
    fn hot_gas_in_box() -> Scene {
        let law = json!({"contactModel": "linearSpringDashpot",
            "linearSpringDashpotCoeffs": {"stiffness": 200.0, "restitution": 0.3, "friction": 0.3}});
        let settings = json!({"solution": {"timeStepFraction": 0.05}, "particles": {"density": 2500.0},
            "collision": law, "walls": law, "injection": {"none": {"type": "file", "file": "unused"}}});
        let mut s =
            Scene::from_tree(&settings, DictSource::unnamed("test")).expect("valid settings");
        let (l, d) = (0.008, 0.001);
        gridded_box(&mut s, l, l, 20);
        s.set_gravity(Vec3::new(0.0, 0.0, -9.81));
        let mut rng = SplitMix64::new(7);
        let mut id = 0;
        for k in 0..5 {
            for j in 0..5 {
                for i in 0..5 {
                    let x = Vec3::new(i as Real, j as Real, k as Real) * (1.5 * d)
                        + Vec3::repeat(0.9 * d);
                    let v = Vec3::new(rng.next_unit(), rng.next_unit(), rng.next_unit())
                        - Vec3::repeat(0.5);
                    let origin = Origin::Box {
                        name: "gas".into(),
                        index: id as usize,
                    };
                    s.add_particle(id, x, d, v * 0.6, Vec3::zeros(), origin)
                        .expect("valid particle");
                    id += 1;
                }
            }
        }
        s.finalise().expect("valid scene");
        s
    }

    /// The wall contacts found through the faces listed near each particle
    /// (kept from build to build while it stays, renumbered with the
    /// particles, and often only the planes under it) are those of the full
    /// RIGID detection over every face of the box, at every step: spheres of
    /// a hot granular gas under gravity in a box of fine faces, hitting its
    /// sides, edges and corners at all speeds; then with half of them
    /// removed, then none.
    #[test]
    fn listed_wall_contacts_are_those_of_every_face() {
        let mut s = hot_gas_in_box();
        let id = 125;
        let (mut touching, mut kept) = (0, 0);
        for _ in 0..1500 {
            s.evolve(5.0 * s.dt).expect("stable");
            let build = s.pairs.builds as u32;
            kept += s.wall_listed_from.iter().filter(|f| f.1 != build).count();
            touching += assert_listed_contacts_are_those_of_every_face(&s);
        }
        // particles removed (renumbered): the rest listed anew, then none
        let gone: Vec<i64> = (0..id).step_by(2).collect();
        assert_eq!(s.remove_ids(&gone), gone.len());
        for _ in 0..50 {
            s.evolve(5.0 * s.dt).expect("stable");
            assert_listed_contacts_are_those_of_every_face(&s);
        }
        let rest: Vec<i64> = (1..id).step_by(2).collect();
        assert_eq!(s.remove_ids(&rest), rest.len());
        s.evolve(5.0 * s.dt).expect("no particles");
        assert_eq!(s.wall_out.n_contacts(), 0);
        // every step has wall contacts, and most particles keep their listing
        assert!(touching > 30_000 && kept > 125 * 1000, "{touching} {kept}");
    }

    /// The wall springs a run of steps carries from step to step in the
    /// wall pass's tasks are those it would find in the particles' list,
    /// which a run of one step reads: 2000 steps at once and 2000 runs of a
    /// step give the same particles and wall springs to the last bit.
    #[test]
    fn wall_springs_carried_by_the_tasks_are_those_stored() {
        let (mut at_once, mut one_by_one) = (hot_gas_in_box(), hot_gas_in_box());
        let dt = at_once.dt;
        at_once.evolve(2000.0 * dt).expect("stable");
        for _ in 0..2000 {
            one_by_one.evolve(dt).expect("stable");
        }
        assert_eq!(at_once.times.steps, one_by_one.times.steps);
        let bits = |s: &Scene| -> Vec<u64> {
            let p = &s.particles;
            p.pos
                .iter()
                .chain(&p.vel)
                .chain(&p.omega)
                .flat_map(|x| x.iter().map(|c| c.to_bits()))
                .collect()
        };
        assert!(bits(&at_once) == bits(&one_by_one));
        let (walls_at_once, walls_one_by_one) =
            (at_once.contact_history().1, one_by_one.contact_history().1);
        // (frictional contacts at the end, with springs that slid)
        let sliding = walls_at_once.iter().filter(|w| w.2.norm() > 0.0).count();
        assert!(sliding >= 5, "{sliding} wall springs");
        assert_eq!(walls_at_once, walls_one_by_one);
    }
}
