//! The contact-law interface: the physics of one contact (force, stored
//! energy, contact time), nothing of the passes that apply it.
//!
//! Adding a law: one file here and one line in [`crate::models::CONTACT_LAWS`].
//! A dictionary selects a law with `contactModel <name>;` and gives its
//! coefficients in `<name>Coeffs { ... }`. The same law serves pairs and
//! walls; a wall block may carry wall-material entries that a pair block refuses.

pub mod hertz_mindlin;
pub mod linear_spring_dashpot;

use super::batch::{self, ContactBatch};
use super::ContactKinematics;
use crate::config::{Allowed, Limit};
use crate::math::{Real, Vec3};

/// Whether a law acts between two particles or between a particle and a wall.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ContactSide {
    /// Two particles of the same material.
    Pair,
    /// A particle and a wall.
    Wall,
}

/// A contact force law, shared by particle–particle and particle–wall contacts.
pub trait ContactLaw: Send + Sync + std::fmt::Debug {
    /// Dictionary name of the law (`linearSpringDashpot`).
    fn name(&self) -> &'static str;
    /// Force on i [N] for one contact, advancing its tangential spring `xi` [m] over `dt` [s].
    fn force(&self, k: &ContactKinematics, xi: &mut Vec3, dt: Real) -> Vec3;
    /// Elastic energy stored in the contact's springs [J] (for energy balances).
    fn elastic_energy(&self, k: &ContactKinematics, xi: &Vec3) -> Real;
    /// Duration of a binary collision [s] for effective mass `m_eff` [kg] and radius `r_eff` [m]
    /// at impact speed `speed` [m/s] (laws that do not depend on it ignore it).
    fn contact_time(&self, m_eff: Real, r_eff: Real, speed: Real) -> Real;
    /// Whether the law has tangential forces (friction > 0), and so needs contact history.
    fn has_friction(&self) -> bool;
    /// Whether the force depends on the effective radius (batched pair
    /// contacts work it out only for a law that does).
    fn uses_effective_radius(&self) -> bool {
        true
    }
    /// One line describing the law and its coefficients, for the log.
    fn describe(&self) -> String;

    /// The forces of the touching pairs of `batch`, whose kinematics are
    /// computed, onto `batch.force`, their springs updated in `batch.xi`
    /// (and their elastic energies if `with_energy`). By default lane by lane
    /// through [`Self::force`]; a law may do it in packed arithmetic, to the
    /// same bits.
    fn batch_force(&self, batch: &mut ContactBatch, dt: Real, with_energy: bool) {
        for l in 0..batch.len {
            let k = batch.contact(l);
            let mut xi = batch::get(&batch.xi, l);
            let f = self.force(&k, &mut xi, dt);
            batch::set(&mut batch.force, l, &f);
            batch::set(&mut batch.xi, l, &xi);
            if with_energy {
                batch.energy[l] = self.elastic_energy(&k, &xi);
            }
        }
    }
}

/// A coefficient of restitution: (0, 1].
pub(crate) const RESTITUTION: Allowed = Allowed::between(Limit::Open(0.0), Limit::Closed(1.0));
/// Poisson's ratio of an isotropic elastic solid: (-1, 0.5].
pub(crate) const POISSONS_RATIO: Allowed = Allowed::between(Limit::Open(-1.0), Limit::Closed(0.5));
