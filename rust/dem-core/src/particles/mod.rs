//! Particles: the struct-of-arrays store and the sources of initial particles.

pub mod injection;
pub mod store;
pub mod wall_springs;

pub use injection::{InitialParticle, Origin};
pub use store::{ParticleRun, ParticleStore};
pub use wall_springs::WallSprings;
