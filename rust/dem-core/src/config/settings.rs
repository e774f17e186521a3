//! The typed form of `constant/demProperties`.
//!
//! Each struct maps one dictionary; entry names are OpenFOAM-style camelCase.
//! `docs/demProperties.md` documents every entry for users; the `///` lines
//! here are the reference for developers.

use serde::Deserialize;
use serde_json::Value;
use std::collections::BTreeMap;

/// The whole scene dictionary.
#[derive(Clone, Debug, Deserialize)]
#[serde(rename_all = "camelCase", deny_unknown_fields)]
pub struct DemProperties {
    /// Time stepping of the DEM.
    #[serde(default)]
    pub solution: SolutionSettings,
    /// Particle material and initial-state checks.
    pub particles: ParticleSettings,
    /// Particle–particle contact: `contactModel`, its `<model>Coeffs` and
    /// `rollingFriction`. A tree here: the law it names says which entries
    /// it reads (see `crate::scene::settings`, which reads it).
    pub collision: Value,
    /// Particle–wall contact: as `collision`, and `method`, `gluedSpheres`
    /// and `motion`.
    pub walls: Value,
    /// Named sources of initial particles (at least one), each a tree whose
    /// `type` picks the injector (`crate::models::INJECTORS`).
    pub injection: BTreeMap<String, Value>,
    /// The gas phase and its coupling; absent: DEM only, no gas solved.
    #[serde(default)]
    pub gas: Option<super::GasSettings>,
}

/// DEM time-step control.
#[derive(Clone, Debug, Deserialize)]
#[serde(rename_all = "camelCase", deny_unknown_fields)]
pub struct SolutionSettings {
    /// DEM time step [s]; absent means `timeStepFraction` of the shortest contact time.
    #[serde(default)]
    pub time_step: Option<f64>,
    /// Fraction of the shortest contact time used as the default DEM step [-] (default 0.05).
    #[serde(default = "default_time_step_fraction")]
    pub time_step_fraction: f64,
    /// Largest impact speed expected [m/s], for laws whose contact time depends on it (default 1).
    #[serde(default = "default_impact_speed")]
    pub impact_speed: f64,
    /// Neighbour-list skin as a fraction of the largest diameter [-] (default 0.1).
    #[serde(default = "default_skin")]
    pub skin: f64,
    /// Threads of the DEM (0: all cores, or RAYON_NUM_THREADS) (default 1).
    // NOTE: default 1, so that a case takes a second core only when asked;
    // a scene of fewer than two pair blocks (2 x 2048 particles) gains little
    // from more (docs/benchmarks.md has the measured scaling).
    #[serde(default = "one")]
    pub threads: usize,
}

fn default_impact_speed() -> f64 {
    1.0
}

fn default_skin() -> f64 {
    0.1
}

fn one() -> usize {
    1
}

fn default_time_step_fraction() -> f64 {
    0.05
}

impl Default for SolutionSettings {
    fn default() -> Self {
        Self {
            time_step: None,
            time_step_fraction: default_time_step_fraction(),
            impact_speed: default_impact_speed(),
            skin: default_skin(),
            threads: one(),
        }
    }
}

/// Particle material and the checks of the initial state.
#[derive(Clone, Debug, Deserialize)]
#[serde(rename_all = "camelCase", deny_unknown_fields)]
pub struct ParticleSettings {
    /// Solid density [kg/m^3].
    pub density: f64,
    /// Largest initial overlap allowed between two particles, as a fraction of
    /// the smaller diameter [-] (default 0.01).
    #[serde(default = "default_overlap_tolerance")]
    pub overlap_tolerance: f64,
    /// Particles stay where they are, at rest: a fixed bed that gas flows
    /// through (no DEM steps are taken) (default no).
    #[serde(default, deserialize_with = "super::switch")]
    pub fixed: bool,
}

fn default_overlap_tolerance() -> f64 {
    0.01
}

/// One source of initial particles, chosen by its `type` entry.
#[derive(Clone, Debug)]
pub enum Injector {
    /// Particles listed in a file in `constant/`.
    File(FileInjector),
    /// A jittered lattice filling a box.
    Box(BoxInjector),
}

/// Particles listed one per line in a file (format: `docs/demProperties.md`).
#[derive(Clone, Debug, Deserialize)]
#[serde(rename_all = "camelCase", deny_unknown_fields)]
pub struct FileInjector {
    /// File name relative to `constant/`.
    pub file: String,
}

/// A jittered simple-cubic lattice of equal spheres filling a box region.
#[derive(Clone, Debug, Deserialize)]
#[serde(rename_all = "camelCase", deny_unknown_fields)]
pub struct BoxInjector {
    /// Lower corner of the box [m].
    pub min: [f64; 3],
    /// Upper corner of the box [m].
    pub max: [f64; 3],
    /// Particle diameter [m].
    pub diameter: f64,
    /// Number of particles.
    pub number: usize,
    /// Lattice spacing as a multiple of the diameter [-] (default 1.1, at least 1).
    #[serde(default = "default_spacing")]
    pub spacing: f64,
    /// Random offset of each particle, as a fraction of the free gap [-] (default 0.5, 0..1).
    #[serde(default = "default_jitter")]
    pub jitter: f64,
    /// Initial velocity [m/s] (default zero).
    #[serde(default)]
    pub velocity: [f64; 3],
    /// Seed of the jitter's random sequence (default 1).
    #[serde(default = "default_seed")]
    pub seed: u64,
}

fn default_spacing() -> f64 {
    1.1
}
fn default_jitter() -> f64 {
    0.5
}
fn default_seed() -> u64 {
    1
}
