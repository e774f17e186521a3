//! Linear spring–dashpot contact with tangential spring and Coulomb friction
//! (`linearSpringDashpot`), after Cundall & Strack (1979).
//!
//! F_n = (k_n δ − γ_n v_n) n̂,   γ_n = 2 √(m* k_n) (−ln e) / √(π² + ln² e)
//! F_t = −k_t ξ − γ_t v_t,      |F_t| ≤ μ F_n   (ξ truncated when sliding; see `tangential`)
//! where δ is the overlap, v_n = v_rel · n̂, e the coefficient of restitution,
//! k_t = `tangentialStiffness` (default 2/7 k_n) and γ_t = `tangentialDamping` γ_n
//! (default 0.5, as LAMMPS's gran/hooke/history).
//! With this damping a binary collision lasts t_c = π / √(k_n/m* − (γ_n/2m*)²)
//! and rebounds with exactly e times its normal impact speed, whatever the speed.
//! NOTE: the normal force is not clipped at zero on separation, so e is exact;
//! the short attractive tail is the price. Friction 0 (the default) switches
//! the tangential part off.
//!
//! Example: `linearSpringDashpotCoeffs { stiffness 5000; restitution 0.5; friction 0.3; }`

use super::{ContactLaw, ContactSide, RESTITUTION};
use crate::config::{Allowed, ConfigError, DictSource};
use crate::contact::batch::{self, ContactBatch, LANES};
use crate::contact::{tangential, ContactKinematics};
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
    /// Coulomb friction coefficient μ [-] (default 0: no tangential force).
    #[serde(default)]
    pub friction: Real,
    /// Tangential spring stiffness k_t [N/m] (default 2/7 of `stiffness`).
    #[serde(default)]
    pub tangential_stiffness: Option<Real>,
    /// Tangential dashpot as a fraction of the normal one [-] (default 0.5).
    #[serde(default = "half")]
    pub tangential_damping: Real,
}

fn half() -> Real {
    0.5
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
    /// Friction coefficient μ [-].
    friction: Real,
    /// Tangential stiffness k_t [N/m].
    tangential_stiffness: Real,
    /// γ_t / γ_n [-].
    tangential_damping: Real,
}

/// Damping ratio ζ for restitution e: ζ = −ln e / √(π² + ln² e).
pub fn damping_ratio(restitution: Real) -> Real {
    let l = restitution.ln();
    -l / (PI * PI + l * l).sqrt()
}

/// Build the law from its `Coeffs` tree.
pub fn read(
    tree: &Value,
    path: &str,
    _side: ContactSide,
    src: &DictSource,
) -> Result<LinearSpringDashpot, ConfigError> {
    let c: LinearSpringDashpotCoeffs = src.parse(tree, path)?;
    LinearSpringDashpot::from_coeffs(&c, path, src)
}

impl LinearSpringDashpot {
    /// Validate the coefficients and derive the damping.
    pub fn from_coeffs(
        c: &LinearSpringDashpotCoeffs,
        path: &str,
        src: &DictSource,
    ) -> Result<Self, ConfigError> {
        let at = |e: &str| format!("{path}.{e}");
        src.check(&at("stiffness"), c.stiffness, Allowed::POSITIVE, " [N/m]")?;
        src.check(&at("restitution"), c.restitution, RESTITUTION, "")?;
        src.check(&at("friction"), c.friction, Allowed::NON_NEGATIVE, "")?;
        let k_t = c.tangential_stiffness.unwrap_or(2.0 / 7.0 * c.stiffness);
        src.check(&at("tangentialStiffness"), k_t, Allowed::POSITIVE, " [N/m]")?;
        src.check(
            &at("tangentialDamping"),
            c.tangential_damping,
            Allowed::NON_NEGATIVE,
            "",
        )?;
        Ok(Self {
            stiffness: c.stiffness,
            restitution: c.restitution,
            damping_ratio: damping_ratio(c.restitution),
            friction: c.friction,
            tangential_stiffness: k_t,
            tangential_damping: c.tangential_damping,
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

    #[inline(always)]
    fn force(&self, k: &ContactKinematics, xi: &mut Vec3, dt: Real) -> Vec3 {
        let gamma_n = self.damping(k.m_eff);
        let f_n = self.stiffness * k.overlap - gamma_n * k.normal_speed();
        let mut f = k.normal * f_n;
        if self.friction > 0.0 {
            f += tangential::spring_force(
                xi,
                &k.normal,
                &k.rel_vel,
                f_n,
                self.friction,
                self.tangential_stiffness,
                self.tangential_damping * gamma_n,
                dt,
            );
        }
        f
    }

    /// [`Self::force`] lane by lane (see [`batch_force`]).
    fn batch_force(&self, b: &mut ContactBatch, dt: Real, with_energy: bool) {
        batch_force(self, b, dt, with_energy);
    }

    fn elastic_energy(&self, k: &ContactKinematics, xi: &Vec3) -> Real {
        0.5 * self.stiffness * k.overlap * k.overlap
            + 0.5 * self.tangential_stiffness * xi.norm_squared()
    }

    fn contact_time(&self, m_eff: Real, _r_eff: Real, _speed: Real) -> Real {
        let omega0_sq = self.stiffness / m_eff;
        let zeta = self.damping_ratio;
        PI / (omega0_sq * (1.0 - zeta * zeta)).sqrt()
    }

    fn has_friction(&self) -> bool {
        self.friction > 0.0
    }

    fn uses_effective_radius(&self) -> bool {
        false
    }

    fn describe(&self) -> String {
        let mut s = format!(
            "linearSpringDashpot (stiffness {} N/m, restitution {}",
            self.stiffness, self.restitution
        );
        if self.friction > 0.0 {
            s += &format!(
                ", friction {}, tangential stiffness {} N/m, tangential damping {}",
                self.friction, self.tangential_stiffness, self.tangential_damping
            );
        } else {
            s += ", frictionless";
        }
        s + ")"
    }
}

/// [`LinearSpringDashpot::force`] for every lane of `b`, in loops without
/// branches (packed arithmetic), the energies if `with_energy`. Compiled a
/// second time for processors with AVX2, chosen at run time: four lanes to
/// an instruction instead of two; the same arithmetic (no fused
/// multiply–add), so the same bits.
#[multiversion::multiversion(targets("x86_64+avx+avx2"))]
fn batch_force(law: &LinearSpringDashpot, b: &mut ContactBatch, dt: Real, with_energy: bool) {
    batch_lanes(law, b, dt, with_energy);
}

/// The loops of [`batch_force`], compiled into each of its versions (and,
/// called alone, for the processor the build targets).
#[inline(always)]
fn batch_lanes(law: &LinearSpringDashpot, b: &mut ContactBatch, dt: Real, with_energy: bool) {
    // the dashpot depends on the effective mass alone
    let damping = b.per_size(|l| law.damping(b.m_eff[l]));
    for (l, &gamma_n) in damping.iter().enumerate() {
        let (n, v) = (batch::get(&b.normal, l), batch::get(&b.rel_vel, l));
        let f_n = law.stiffness * b.overlap[l] - gamma_n * v.dot(&n);
        let mut f = n * f_n;
        if law.friction > 0.0 {
            let mut xi = batch::get(&b.xi, l);
            f += tangential::spring_force_selected(
                &mut xi,
                &n,
                &v,
                f_n,
                law.friction,
                law.tangential_stiffness,
                law.tangential_damping * gamma_n,
                dt,
            );
            batch::set(&mut b.xi, l, &xi);
        }
        batch::set(&mut b.force, l, &f);
    }
    if with_energy {
        for l in 0..LANES {
            b.energy[l] = law.elastic_energy(&b.contact(l), &batch::get(&b.xi, l));
        }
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
                friction: 0.0,
                tangential_stiffness: None,
                tangential_damping: 0.5,
            },
            "c",
            &src,
        )
        .expect("valid coefficients")
    }

    /// Integrate a head-on wall impact with a fine step: the rebound speed is
    /// e times the impact speed and the duration is t_c, as the closed forms
    /// say, to 1e-6.
    #[test]
    fn restitution_and_contact_time_match_closed_forms() {
        for &e in &[0.1, 0.5, 0.9, 1.0] {
            let l = law(1.0e4, e);
            let m = 1.0e-3;
            let t_c = l.contact_time(m, 1.0e-3, 1.0);
            let dt = t_c / 20_000.0;
            let (mut x, mut v, mut t) = (0.0_f64, -1.0_f64, 0.0_f64);
            let mut xi = Vec3::zeros();
            let mut acc = |x: Real, v: Real| {
                let k = ContactKinematics {
                    overlap: -x,
                    normal: Vec3::z(),
                    rel_vel: Vec3::new(0.0, 0.0, v),
                    r_eff: 1.0e-3,
                    m_eff: m,
                };
                l.force(&k, &mut xi, dt).z / m
            };
            // RK4: the law is under test here, not the DEM integrator
            let (mut x_prev, mut v_prev) = (x, v);
            while x <= 0.0 || t == 0.0 {
                x_prev = x;
                v_prev = v;
                let (k1x, k1v) = (v, acc(x, v));
                let (k2x, k2v) = (
                    v + 0.5 * dt * k1v,
                    acc(x + 0.5 * dt * k1x, v + 0.5 * dt * k1v),
                );
                let (k3x, k3v) = (
                    v + 0.5 * dt * k2v,
                    acc(x + 0.5 * dt * k2x, v + 0.5 * dt * k2v),
                );
                let (k4x, k4v) = (v + dt * k3v, acc(x + dt * k3x, v + dt * k3v));
                x += dt / 6.0 * (k1x + 2.0 * k2x + 2.0 * k3x + k4x);
                v += dt / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v);
                t += dt;
            }
            // the moment the overlap returns to zero, interpolated within the last step
            let s = -x_prev / (x - x_prev);
            let (t_end, v_end) = (t - dt + s * dt, v_prev + s * (v - v_prev));
            assert!((v_end - e).abs() < 1e-6 * e, "e {e}: rebound {v_end}");
            assert!((t_end - t_c).abs() < 1e-6 * t_c, "e {e}: {t_end} vs {t_c}");
        }
    }

    /// The packed lanes give the very forces, springs and energies of
    /// `force` contact by contact, to the bit, on every path of the spring.
    #[test]
    fn batch_matches_contact_by_contact() {
        let src = DictSource::unnamed("test");
        let l = LinearSpringDashpot::from_coeffs(
            &LinearSpringDashpotCoeffs {
                stiffness: 25.0,
                restitution: 0.9,
                friction: 0.3,
                tangential_stiffness: None,
                tangential_damping: 0.5,
            },
            "c",
            &src,
        )
        .expect("valid coefficients");
        let mut rng = crate::math::SplitMix64::new(11);
        let mut u = |s: Real| s * (2.0 * rng.next_unit() - 1.0);
        let dt = 1e-5;
        for round in 0..2_000 {
            let mut b = ContactBatch::default();
            let mut expected = Vec::new();
            for lane in 0..LANES {
                let normal = Vec3::new(u(1.0), u(1.0), 1.5 + u(1.0)).normalize();
                let k = ContactKinematics {
                    overlap: 1e-5 * (1.0 + u(1.0)),
                    normal,
                    rel_vel: Vec3::new(u(0.1), u(0.1), u(0.1)),
                    r_eff: 2.5e-4,
                    m_eff: 6.5e-7 * (1.0 + u(0.5)),
                };
                // fresh, turning and long springs: sticking, capped and sliding
                let xi = match (round + lane) % 3 {
                    0 => Vec3::zeros(),
                    1 => Vec3::new(u(1e-6), u(1e-6), u(1e-6)),
                    _ => Vec3::new(u(1e-4), u(1e-4), u(1e-4)),
                };
                expected.push(b.set_contact(lane, &k, &xi, &l, dt));
            }
            b.assert_versions_give(&l, |b| batch_lanes(&l, b, dt, true), dt, &expected);
        }
    }

    #[test]
    fn refuses_bad_coefficients() {
        let src = DictSource::unnamed("constant/demProperties");
        for (k, e, mu) in [
            (-1.0, 0.5, 0.0),
            (1.0, 0.0, 0.0),
            (1.0, 1.5, 0.0),
            (1.0, 0.5, -0.1),
        ] {
            let c = LinearSpringDashpotCoeffs {
                stiffness: k,
                restitution: e,
                friction: mu,
                tangential_stiffness: None,
                tangential_damping: 0.5,
            };
            assert!(LinearSpringDashpot::from_coeffs(&c, "collision.x", &src).is_err());
        }
    }
}
