//! Contact between two bodies: conventions, kinematics and contact laws.
//!
//! Conventions, for pairs and walls alike:
//! - the normal `normal` is a unit vector pointing from j (or the wall) to i;
//! - `overlap` δ > 0 means the bodies are in contact;
//! - `rel_vel` is the velocity of i relative to j at the contact point, so
//!   `rel_vel · normal < 0` while they approach;
//! - forces are the force on i (j, or the wall, receives the opposite).
//!
//! For a wall, `r_eff` is the particle radius and `m_eff` the particle mass.

pub mod batch;
pub mod laws;
pub mod rolling;
pub mod tangential;

use crate::math::{Real, Vec3};

pub use laws::{ContactLaw, ContactSide};

/// The geometry and motion of one contact, computed once and used by the laws.
#[derive(Clone, Copy, Debug)]
pub struct ContactKinematics {
    /// Overlap δ [m], positive in contact.
    pub overlap: Real,
    /// Unit normal from j (or the wall) to i.
    pub normal: Vec3,
    /// Velocity of i relative to j at the contact point [m/s].
    pub rel_vel: Vec3,
    /// Effective radius R* [m].
    pub r_eff: Real,
    /// Effective mass m* [kg].
    pub m_eff: Real,
}

impl ContactKinematics {
    /// Normal component of the relative velocity [m/s], negative while approaching.
    pub fn normal_speed(&self) -> Real {
        self.rel_vel.dot(&self.normal)
    }
}

/// Effective mass of two bodies [kg]; `m_j = ∞` gives `m_i` (a wall).
pub fn effective(a: Real, b: Real) -> Real {
    a * b / (a + b)
}
