//! The tangential spring with history and the Coulomb limit, shared by the laws.
//!
//! ξ is the spring's elongation [m], stored with the contact. Each step:
//! 1. ξ is rotated onto the current tangent plane (its normal part removed,
//!    its length kept), so it follows a contact that rolls or turns;
//! 2. ξ += v_t dt, with v_t the tangential slip velocity at the contact;
//! 3. F_t = −k_t ξ − γ_t v_t;
//! 4. when |F_t| > μ F_n the contact slides: F_t is scaled to μ F_n and ξ is
//!    truncated to the elongation that gives that force, ξ = −(F_t + γ_t v_t)/k_t,
//!    not reset to zero (Cundall & Strack 1979; as LAMMPS's gran/hooke/history).

use crate::math::{Real, Vec3};

/// Tangential force on i [N] and the updated spring `xi` [m].
///
/// `normal` is the unit normal, `rel_vel` the relative velocity at the
/// contact point, `normal_force` the normal force magnitude [N] (the Coulomb
/// limit is `friction * max(normal_force, 0)`), `k_t` [N/m] and `gamma_t`
/// [kg/s] the spring and dashpot, `dt` the step [s].
#[allow(clippy::too_many_arguments)]
pub fn spring_force(
    xi: &mut Vec3,
    normal: &Vec3,
    rel_vel: &Vec3,
    normal_force: Real,
    friction: Real,
    k_t: Real,
    gamma_t: Real,
    dt: Real,
) -> Vec3 {
    // 1. onto the current tangent plane, keeping the length
    let length = xi.norm();
    *xi -= normal * xi.dot(normal);
    let projected = xi.norm();
    if projected > 0.0 && projected != length {
        *xi *= length / projected;
    }
    // 2. integrate the slip
    let v_t = rel_vel - normal * rel_vel.dot(normal);
    *xi += v_t * dt;
    // 3. spring and dashpot
    let mut f_t = -(*xi * k_t) - v_t * gamma_t;
    // 4. Coulomb
    let limit = friction * normal_force.max(0.0);
    let magnitude = f_t.norm();
    if magnitude > limit {
        f_t *= if magnitude > 0.0 {
            limit / magnitude
        } else {
            0.0
        };
        *xi = -(f_t + v_t * gamma_t) / k_t;
    }
    f_t
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sticks_below_and_slides_at_the_coulomb_limit() {
        let n = Vec3::z();
        let v = Vec3::new(1.0, 0.0, 0.0);
        let mut xi = Vec3::zeros();
        // small slip: elastic, F = -k xi
        let f = spring_force(&mut xi, &n, &v, 10.0, 0.5, 100.0, 0.0, 1e-3);
        assert!((f.x + 0.1).abs() < 1e-12 && (xi.x - 1e-3).abs() < 1e-15);
        // large slip: capped at mu F_n, spring truncated (not zeroed)
        for _ in 0..1000 {
            spring_force(&mut xi, &n, &v, 10.0, 0.5, 100.0, 0.0, 1e-3);
        }
        let f = spring_force(&mut xi, &n, &v, 10.0, 0.5, 100.0, 0.0, 1e-3);
        assert!((f.norm() - 5.0).abs() < 1e-12, "{f:?}");
        assert!((xi.x - 0.05).abs() < 1e-12, "{xi:?}");
    }

    #[test]
    fn history_turns_with_the_normal() {
        let mut xi = Vec3::new(1e-3, 0.0, 0.0);
        let n = Vec3::new(1.0, 0.0, 1.0).normalize();
        spring_force(&mut xi, &n, &Vec3::zeros(), 1.0, 10.0, 1.0, 0.0, 1e-3);
        assert!(xi.dot(&n).abs() < 1e-18);
        assert!((xi.norm() - 1e-3).abs() < 1e-15);
    }
}
