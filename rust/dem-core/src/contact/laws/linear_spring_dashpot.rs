//! Linear spring–dashpot normal contact (`linearSpringDashpot`).
//!
//! F_n = (k_n δ − γ_n v_n) n̂,   γ_n = 2 √(m* k_n) (−ln e) / √(π² + ln² e)
//! where δ is the overlap, v_n = v_rel · n̂ and e the coefficient of restitution.
//! With this damping a binary collision lasts t_c = π / √(k_n/m* − (γ_n/2m*)²)
//! and rebounds with exactly e times its impact speed, whatever the speed.
//! NOTE: the force is not clipped at zero on separation, so e is exact; the
//! short attractive tail is the price (Cundall & Strack 1979; see the README table).
//! Tangential forces (friction, the tangential spring) are a later addition.
//!
//! Example: `linearSpringDashpotCoeffs { stiffness 5000; restitution 0.5; }`

use super::ContactLaw;
use crate::config::{ConfigError, DictSource};
use crate::contact::ContactKinematics;
use crate::math::{Real, Vec3};
use serde::Deserialize;
use serde_json::Value;
use std::f64::consts::PI;

/// Coefficients as written in `linearSpringDashpotCoeffs`.
#[derive(Clone, Debug, Deserialize)]
#[serde(rename_all = "camelCase", deny_unknown_fields)]
pub struct LinearSpringDashpotCoeffs {
    /// Normal spring stiffness k_n [N/m].
    pub stiffness: Real,
    /// Normal coefficient of restitution e [-], 0 < e <= 1.
    pub restitution: Real,
}

/// The law with its derived constants.
#[derive(Clone, Debug)]
pub struct LinearSpringDashpot {
    /// Normal stiffness k_n [N/m].
    stiffness: Real,
    /// Coefficient of restitution e [-].
    restitution: Real,
    /// γ_n / (2 √(m* k_n)) [-]: the damping ratio, independent of the mass.
    damping_ratio: Real,
}

/// Damping ratio ζ for restitution e: ζ = −ln e / √(π² + ln² e).
pub fn damping_ratio(restitution: Real) -> Real {
    let l = restitution.ln();
    -l / (PI * PI + l * l).sqrt()
}

/// Build the law from its `Coeffs` tree.
pub fn new(tree: &Value, path: &str, src: &DictSource) -> Result<Box<dyn ContactLaw>, ConfigError> {
    let c: LinearSpringDashpotCoeffs = src.parse(tree, path)?;
    Ok(Box::new(LinearSpringDashpot::from_coeffs(&c, path, src)?))
}

impl LinearSpringDashpot {
    /// Validate the coefficients and derive the damping.
    pub fn from_coeffs(
        c: &LinearSpringDashpotCoeffs,
        path: &str,
        src: &DictSource,
    ) -> Result<Self, ConfigError> {
        if !(c.stiffness > 0.0 && c.stiffness.is_finite()) {
            return Err(src.bad_value(
                &format!("{path}.stiffness"),
                format!(
                    "{} is not allowed: the stiffness must be > 0 [N/m]",
                    c.stiffness
                ),
            ));
        }
        if !(c.restitution > 0.0 && c.restitution <= 1.0) {
            return Err(src.bad_value(
                &format!("{path}.restitution"),
                format!(
                    "{} is not allowed: the restitution must be in (0, 1]",
                    c.restitution
                ),
            ));
        }
        Ok(Self {
            stiffness: c.stiffness,
            restitution: c.restitution,
            damping_ratio: damping_ratio(c.restitution),
        })
    }

    /// Dashpot coefficient γ_n [kg/s] for effective mass `m_eff` [kg].
    pub fn damping(&self, m_eff: Real) -> Real {
        2.0 * self.damping_ratio * (m_eff * self.stiffness).sqrt()
    }
}

impl ContactLaw for LinearSpringDashpot {
    fn name(&self) -> &'static str {
        "linearSpringDashpot"
    }

    fn force(&self, k: &ContactKinematics) -> Vec3 {
        let f_n = self.stiffness * k.overlap - self.damping(k.m_eff) * k.normal_speed();
        k.normal * f_n
    }

    fn elastic_energy(&self, k: &ContactKinematics) -> Real {
        0.5 * self.stiffness * k.overlap * k.overlap
    }

    fn contact_time(&self, m_eff: Real, _r_eff: Real, _speed: Real) -> Real {
        let omega0_sq = self.stiffness / m_eff;
        let zeta = self.damping_ratio;
        PI / (omega0_sq * (1.0 - zeta * zeta)).sqrt()
    }

    fn describe(&self) -> String {
        format!(
            "linearSpringDashpot (stiffness {} N/m, restitution {})",
            self.stiffness, self.restitution
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn law(k: Real, e: Real) -> LinearSpringDashpot {
        let src = DictSource::unnamed("test");
        LinearSpringDashpot::from_coeffs(
            &LinearSpringDashpotCoeffs {
                stiffness: k,
                restitution: e,
            },
            "c",
            &src,
        )
        .expect("valid coefficients")
    }

    /// Integrate a head-on wall impact with a fine step: the rebound speed is
    /// e times the impact speed and the duration is t_c, as the closed forms say.
    #[test]
    fn restitution_and_contact_time_match_closed_forms() {
        for &e in &[0.1, 0.5, 0.9, 1.0] {
            let l = law(1.0e4, e);
            let m = 1.0e-3;
            let t_c = l.contact_time(m, 1.0e-3, 1.0);
            let dt = t_c / 200_000.0;
            let (mut x, mut v, mut t) = (0.0_f64, -1.0_f64, 0.0_f64);
            let acc = |x: Real, v: Real| {
                let k = ContactKinematics {
                    overlap: -x,
                    normal: Vec3::z(),
                    rel_vel: Vec3::new(0.0, 0.0, v),
                    r_eff: 1.0e-3,
                    m_eff: m,
                };
                l.force(&k).z / m
            };
            // velocity Verlet with the force at the half-step velocity
            let mut a = acc(x, v);
            while x <= 0.0 || t == 0.0 {
                let vh = v + 0.5 * dt * a;
                x += dt * vh;
                a = acc(x, vh);
                v = vh + 0.5 * dt * a;
                t += dt;
            }
            assert!((v - e).abs() < 1e-5 * (1.0 + e), "e {e}: rebound {v}");
            assert!(
                (t - t_c).abs() < 2.0 * dt + 1e-6 * t_c,
                "e {e}: {t} vs {t_c}"
            );
        }
    }

    #[test]
    fn refuses_bad_coefficients() {
        let src = DictSource::unnamed("constant/demProperties");
        for (k, e) in [(-1.0, 0.5), (1.0, 0.0), (1.0, 1.5)] {
            let c = LinearSpringDashpotCoeffs {
                stiffness: k,
                restitution: e,
            };
            assert!(LinearSpringDashpot::from_coeffs(&c, "collision.x", &src).is_err());
        }
    }
}
