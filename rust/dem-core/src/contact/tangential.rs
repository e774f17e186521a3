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

/// [`spring_force`] without branches, for the lanes of a
/// [`crate::contact::batch::ContactBatch`]: both sides of each choice are
/// computed and one is selected, so that a loop over lanes compiles to packed
/// arithmetic. Bitwise the same force and spring as [`spring_force`].
#[allow(clippy::too_many_arguments)]
#[inline(always)]
pub fn spring_force_selected(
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
    let length2 = xi.norm_squared();
    let projected = *xi - normal * xi_n;
    let projected2 = length2 - xi_n * xi_n;
    let stretch = (length2 / projected2).sqrt();
    let turned = select3(projected2 > 0.0, &(projected * stretch), &projected);
    let xi_turned = select3(xi_n != 0.0, &turned, xi);
    // 2. integrate the slip
    let v_t = rel_vel - normal * rel_vel.dot(normal);
    let xi_new = xi_turned + v_t * dt;
    let limit = friction * normal_force.max(0.0);
    let spring = xi_new * k_t;
    let spring2 = spring.norm_squared();
    // 3. sliding: the spring is held at the limit
    let sliding = spring2 > limit * limit;
    // 4. sticking: spring and dashpot, never beyond the limit
    let f_t = -spring - v_t * gamma_t;
    let magnitude2 = f_t.norm_squared();
    // one root and one division serve both: the scale of the held spring
    // when sliding, of the capped force otherwise
    let scale = limit / (if sliding { spring2 } else { magnitude2 }).sqrt();
    let capped = select3(magnitude2 > limit * limit, &(f_t * scale), &f_t);
    *xi = select3(sliding, &(xi_new * scale), &xi_new);
    select3(sliding, &(-spring * scale), &capped)
}

/// `a` if `pick`, else `b`, component by component (a select, not a branch).
#[inline(always)]
pub fn select3(pick: bool, a: &Vec3, b: &Vec3) -> Vec3 {
    Vec3::new(
        if pick { a.x } else { b.x },
        if pick { a.y } else { b.y },
        if pick { a.z } else { b.z },
    )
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

    /// The branch-free twin gives the same bits on every path: new
    /// contacts, turning springs, sticking, capped and sliding contacts.
    #[test]
    fn selected_twin_matches_bit_for_bit() {
        let mut rng = crate::math::SplitMix64::new(7);
        let mut u = |s: Real| s * (2.0 * rng.next_unit() - 1.0);
        let mut paths = [0usize; 4];
        for case in 0..20_000 {
            let normal = Vec3::new(u(1.0), u(1.0), u(1.0) + 1.5).normalize();
            let mut xi = match case % 4 {
                0 => Vec3::zeros(),
                1 => normal.cross(&Vec3::new(u(1e-4), u(1e-4), u(1e-4))),
                _ => Vec3::new(u(1e-4), u(1e-4), u(1e-4)),
            };
            let rel_vel = Vec3::new(u(1.0), u(1.0), u(1.0));
            let (f_n, mu, k_t, gamma_t) =
                (u(2.0), u(0.5).abs(), 1e3 * (1.0 + u(0.5)), u(0.2).abs());
            let mut xi2 = xi;
            let f = spring_force(&mut xi, &normal, &rel_vel, f_n, mu, k_t, gamma_t, 1e-4);
            let f2 =
                spring_force_selected(&mut xi2, &normal, &rel_vel, f_n, mu, k_t, gamma_t, 1e-4);
            for c in 0..3 {
                assert_eq!(
                    f[c].to_bits(),
                    f2[c].to_bits(),
                    "case {case}: {f:?} vs {f2:?}"
                );
                assert_eq!(xi[c].to_bits(), xi2[c].to_bits(), "case {case}");
            }
            let limit = mu * f_n.max(0.0);
            let path = if (xi * k_t).norm() > limit {
                0
            } else if f.norm() < limit * (1.0 - 1e-12) {
                1
            } else {
                2
            };
            paths[path] += 1;
            paths[3] += usize::from(case % 4 == 0);
        }
        // sliding, sticking and capped contacts all seen
        assert!(paths.iter().all(|&n| n > 500), "{paths:?}");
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
