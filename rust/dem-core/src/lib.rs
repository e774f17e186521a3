//! Soft-sphere discrete element engine with exact wall contact.
//!
//! Pure Rust, no OpenFOAM types: the OpenFOAM solver `rigidDemFoam` drives it
//! through the `dem-bridge` crate. Everything is SI. Sign conventions for
//! contacts are written once, in [`contact`].

pub mod config;
pub mod contact;
pub mod coupling;
pub mod geom;
pub mod integrate;
pub mod math;
pub mod models;
pub mod neighbour;
pub mod particles;
pub mod scene;
pub mod step;
pub mod wall;

pub use config::{ConfigError, DictSource};
pub use scene::{Scene, StepError};
