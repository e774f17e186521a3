//! Rolling resistance: a constant torque against the rolling of a contact,
//! switched on only when a block asks for it (`rollingFriction μ_r;`).
//!
//! M_r = −min(μ_r R_r F_n, I* |ω_r| / Δt) ω̂_r on i (and −M_r on j), where
//! ω_r is the rolling part of the relative angular velocity ω_i − ω_j (its
//! component along the contact normal, twisting, is not resisted), R_r the
//! effective radius, F_n the normal force and I* the effective moment of
//! inertia. This is the constant directional torque model (model A of Ai,
//! Chen, Rotter & Ooi 2011, Powder Technol. 206:269,
//! doi:10.1016/j.powtec.2010.09.030). The cap I* |ω_r| / Δt keeps the torque
//! from reversing the rolling within one step, so a sphere that has stopped
//! rolling stays at rest instead of rocking.
//! A sphere rolling on a plane then decelerates at (5/7) μ_r g.

use crate::config::{Allowed, ConfigError, DictSource};
use crate::math::{Real, Vec3};
use serde_json::Value;

/// Dictionary entry of the coefficient, in `collision` and in `walls`.
pub const ENTRY: &str = "rollingFriction";

/// The coefficient μ_r [-] of the block `tree` at `path` (0 when absent: off).
pub fn read_coefficient(tree: &Value, path: &str, src: &DictSource) -> Result<Real, ConfigError> {
    let entry = format!("{path}.{ENTRY}");
    match tree.get(ENTRY) {
        None => Ok(0.0),
        Some(v) => {
            let mu = v
                .as_f64()
                .ok_or_else(|| src.bad_value(&entry, "must be a number"))?;
            src.check(&entry, mu, Allowed::NON_NEGATIVE, "")?;
            Ok(mu)
        }
    }
}

/// Rolling-resistance torque on i [N m] for coefficient `mu_r`, effective
/// radius `r_roll` [m], normal force `normal_force` [N] along the unit
/// `normal`, relative angular velocity `w_rel` = ω_i − ω_j [rad/s],
/// effective moment of inertia `inertia` [kg m²] and step `dt` [s].
#[inline]
pub fn torque(
    mu_r: Real,
    r_roll: Real,
    normal_force: Real,
    normal: &Vec3,
    w_rel: &Vec3,
    inertia: Real,
    dt: Real,
) -> Vec3 {
    let rolling = w_rel - normal * w_rel.dot(normal);
    let speed = rolling.norm();
    if speed == 0.0 || normal_force <= 0.0 {
        return Vec3::zeros();
    }
    let magnitude = (mu_r * r_roll * normal_force).min(inertia * speed / dt);
    -rolling * (magnitude / speed)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reads_the_coefficient_and_refuses_a_negative_one() {
        let src = DictSource::unnamed("constant/demProperties");
        let tree = serde_json::json!({"rollingFriction": 0.02});
        assert_eq!(read_coefficient(&tree, "walls", &src).expect("valid"), 0.02);
        assert_eq!(
            read_coefficient(&serde_json::json!({}), "walls", &src).expect("valid"),
            0.0
        );
        let e = read_coefficient(
            &serde_json::json!({"rollingFriction": -0.1}),
            "collision",
            &src,
        )
        .unwrap_err();
        assert_eq!(e.path, "collision.rollingFriction");
        assert!(e.to_string().contains("must be >= 0"), "{e}");
    }

    #[test]
    fn opposes_rolling_ignores_twisting_and_never_reverses() {
        let n = Vec3::z();
        // rolling about y: the torque is along -y, of size mu_r R F_n
        let m = torque(0.1, 0.002, 5.0, &n, &Vec3::new(0.0, 30.0, 7.0), 1.0, 1e-6);
        assert!((m - Vec3::new(0.0, -0.001, 0.0)).norm() < 1e-15, "{m:?}");
        // twisting only: none
        assert_eq!(
            torque(0.1, 0.002, 5.0, &n, &Vec3::new(0.0, 0.0, 7.0), 1.0, 1e-6),
            Vec3::zeros()
        );
        // nearly stopped: capped so that one step brings the rolling to zero, not past it
        let (inertia, dt, w) = (1e-9, 1e-5, Vec3::new(1e-3, 0.0, 0.0));
        let m = torque(0.1, 0.002, 5.0, &n, &w, inertia, dt);
        assert!((w + m * (dt / inertia)).norm() < 1e-18, "{m:?}");
    }
}
