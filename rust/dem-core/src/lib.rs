//! Soft-sphere discrete element engine with exact wall contact.
//!
//! Pure Rust, no OpenFOAM types: the OpenFOAM solver `rigidDemFoam` drives it
//! through the `dem-bridge` crate. Everything is SI. Sign conventions for
//! contacts are written once, in [`contact`].

// The engine's parts are its own; what the bridge, the benches and the
// integration tests use is re-exported below, and nothing else.
mod config;
mod contact;
mod coupling;
mod geom;
mod integrate;
pub mod math;
mod models;
mod neighbour;
mod particles;
mod scene;
mod step;
mod wall;

pub use config::{ConfigError, DictSource};
pub use coupling::GasProperties;
pub use particles::Origin;
pub use scene::{HaloCounts, PairSpring, Scene, StepError, Transport, WallSpring};
pub use wall::flat_polygons;

/// What the kernel benchmarks time: a contact law's force on given kinematics.
pub mod kernels {
    pub use crate::contact::{ContactKinematics, ContactLaw, ContactSide};
    pub use crate::models::select_contact_law;
}
