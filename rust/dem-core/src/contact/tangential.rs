//! The tangential spring with history and the Coulomb limit, shared by the laws.
//!
//! ξ is the spring's elongation [m], stored with the contact. Each step:
//! 1. ξ is rotated onto the current tangent plane (its normal part removed,
//!    its length kept), so it follows a contact that rolls or turns;
//! 2. ξ += v_t dt, with v_t the tangential slip velocity at the contact;
//! 3. when the spring alone exceeds the Coulomb limit, |k_t ξ| > μ F_n, the
//!    contact slides: ξ is truncated to the elongation that gives the limit
//!    (not reset to zero) and F_t = −k_t ξ, the dashpot idle while sliding;
//! 4. otherwise it sticks: F_t = −k_t ξ − γ_t v_t, capped at μ F_n without
//!    touching ξ (the dashpot alone never turns the spring against the slip).
//!
//! NOTE: truncating ξ to −(F_t + γ_t v_t)/k_t instead (as LAMMPS's
//! gran/hooke/history does) lets a strong dashpot point the spring along the
//! slip; with a stiffening Mindlin spring the friction force then reverses for
//! a while early in a sliding impact (seen: 12 % less tangential impulse in
//! Chung & Ooi's test 6).

use crate::math::{Real, Vec3};

/// Tangential force on i [N] and the updated spring `xi` [m].
///
/// `normal` is the unit normal, `rel_vel` the relative velocity at the
/// contact point, `normal_force` the normal force magnitude [N] (the Coulomb
/// limit is `friction * max(normal_force, 0)`), `k_t` [N/m] and `gamma_t`
/// [kg/s] the spring and dashpot, `dt` the step [s].
#[allow(clippy::too_many_arguments)]
#[inline(always)]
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
    let xi_n = xi.dot(normal);
    if xi_n != 0.0 {
        let length2 = xi.norm_squared();
        *xi -= normal * xi_n;
        let projected2 = length2 - xi_n * xi_n;
        if projected2 > 0.0 {
            *xi *= (length2 / projected2).sqrt();
        }
    }
    // 2. integrate the slip
    let v_t = rel_vel - normal * rel_vel.dot(normal);
    *xi += v_t * dt;
    let limit = friction * normal_force.max(0.0);
    let spring = *xi * k_t;
    let spring2 = spring.norm_squared();
    if spring2 > limit * limit {
        // 3. sliding: the spring is held at the limit
        let scale = limit / spring2.sqrt();
        *xi *= scale;
        return -spring * scale;
    }
    // 4. sticking: spring and dashpot, never beyond the limit
    let f_t = -spring - v_t * gamma_t;
    let magnitude2 = f_t.norm_squared();
    if magnitude2 > limit * limit {
        f_t * (limit / magnitude2.sqrt())
    } else {
        f_t
    }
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
