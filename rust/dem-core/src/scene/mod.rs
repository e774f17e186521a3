//! The scene: particles, contact laws, walls and gravity, advanced in time.
//!
//! Life cycle: [`Scene::from_json`] (settings) → [`Scene::add_wall_patch`]
//! and [`Scene::set_gravity`] → [`Scene::inject`] and/or
//! [`Scene::add_particle`] → [`Scene::finalise`] (checks, time step) →
//! [`Scene::evolve`] as often as needed, with [`Scene::remove_ids`] for
//! particles the flow solver removed.

use crate::config::{ConfigError, DictSource};
use crate::coupling::GasCoupling;
use crate::math::{Real, Vec3};
use crate::neighbour::{CellGrid, PairList};
use crate::particles::{Origin, ParticleStore};
use crate::step::{OwedForces, PassWaits, WallCandidates, WallOutput};
use crate::wall::{
    FaceBins, FaceInterior, GluedSpheres, RigidSurface, WallDetection, WallMethod, WallMotion,
    WallSet,
};
use settings::SceneSettings;
use std::fmt;
use std::sync::Arc;
use std::time::Duration;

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

/// The scene's wall method: RIGID when its surface is built, glued spheres
/// when they are, face interiors otherwise.
fn wall_detection<'a>(
    rigid: Option<&'a RigidSurface>,
    glued: Option<&'a GluedSpheres>,
) -> &'a dyn WallDetection {
    match (rigid, glued) {
        (Some(surface), _) => surface,
        (None, Some(g)) => g,
        (None, None) => &FaceInterior,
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
    /// The settings, read and checked.
    settings: SceneSettings,
    /// Particle state.
    pub particles: ParticleStore,
    /// Wall faces.
    walls: WallSet,
    /// Broad phase for walls.
    bins: FaceBins,
    /// The wall surface with its edge and vertex adjacency (method rigid).
    rigid: Option<RigidSurface>,
    /// The glued spheres (method gluedSpheres).
    glued: Option<GluedSpheres>,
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
    /// Whether the run is decomposed among ranks (see [`parallel`]).
    decomposed: bool,
    /// The ghosts of a decomposed run and what is sent of them.
    halo: parallel::Halo,
}
impl Scene {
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
        let method = self.settings.wall.method.name();
        let rolling = |mu: Real| {
            if mu > 0.0 {
                format!(", rolling friction {mu}")
            } else {
                String::new()
            }
        };
        let (rolling_pair, rolling_wall) = (
            self.settings.pair.rolling_friction,
            self.settings.wall.contact.rolling_friction,
        );
        format!(
            "DEM scene ({})\n    particles          : {} (diameter {:e} .. {:e} m, density {} kg/m^3)\n    \
             pair contact       : {}{}\n    wall contact       : {} with {}{}\n    \
             wall patches       : {} ({} faces)\n    gravity            : ({} {} {}) m/s^2\n    \
             DEM time step      : {:e} s (at most {:e} s: a tenth of the shortest contact time {:e} s, {})\n    \
             neighbour list     : skin {:e} m, {} thread(s)\n    \
             gas phase          : {}\n    \
             models off         : {}cohesion{}{}{}",
            self.src.file,
            p.len(), dmin, dmax, self.settings.particles.density,
            self.settings.pair.law.describe(), rolling(rolling_pair),
            method, self.settings.wall.contact.law.describe(), rolling(rolling_wall),
            self.walls.patch_names.join(" "), self.walls.faces.len(),
            self.gravity.x, self.gravity.y, self.gravity.z,
            self.dt, self.contact_time.0 / MIN_STEPS_PER_CONTACT, self.contact_time.0, self.contact_time.1,
            self.pairs.skin(), self.threads(),
            self.gas.as_ref().map_or("off (DEM only)".to_string(), |g| g.describe()),
            if rolling_pair > 0.0 || rolling_wall > 0.0 { "" } else { "rolling resistance, " },
            if self.gas.is_some() { "" } else { ", gas phase" },
            if self.settings.pair.law.has_friction() || self.settings.wall.contact.law.has_friction() { "" } else { ", friction" },
            if self.settings.particles.fixed { "\n    particles fixed    : yes (a fixed bed: no DEM steps)" } else { "" },
        )
    }
}

mod gas;
mod history;
mod parallel;
pub use history::{PairSpring, WallSpring};
pub use parallel::{HaloCounts, Transport};
mod settings;
mod setup;
mod stepping;
#[cfg(test)]
mod tests;
