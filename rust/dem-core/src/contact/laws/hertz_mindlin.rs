//! Hertz–Mindlin contact with viscous damping and Coulomb friction (`hertzMindlin`).
//!
//! F_n = max(K δ^(3/2) − c_n v_n, 0),  K = (4/3) E* √R*
//! F_t = −S_t ξ − c_t v_t,  |F_t| ≤ μ F_n,   S_t = 8 G* √(R* δ)   (ξ truncated when sliding)
//! c_n = C √(K m*) δ^(1/4),  c_t = C √(2/3) √(S_t m*)
//! This is the damping of Tsuji, Tanaka & Ishida (1992), Powder Technol.
//! 71:239 (doi:10.1016/0032-5910(92)88030-L), c_n = 2√(5/6) β √(S_n m*) with
//! S_n = 2E*√(R*δ), written as C = √5 β. Its restitution depends on C alone
//! (not on speed, mass or stiffness). The normal force is never attractive:
//! without the clip, the dashpot pulls the spheres together for the last
//! ~15 % of a contact at e = 0.5, where friction cannot act, and sliding
//! impacts then miss the Coulomb impulse μ(1+e)m*v_n. The clip changes the
//! restitution that a given C gives, so C is found once per law by
//! integrating the dimensionless impact x'' = min(−x^(3/2) − C x^(1/4) x', 0)
//! and bisecting on the rebound speed: a head-on impact rebounds with e.
//! (Without the clip the usual closed form β = −ln e / √(ln² e + π²) is
//! exact; the unit test checks that too, as a test of the integrator.)
//!
//! Materials: for two particles of one material E* = E / (2(1−ν²)),
//! G* = G / (2(2−ν)) with G = E / (2(1+ν)); against a wall,
//! 1/E* = (1−ν²)/E + (1−ν_w²)/E_w and 1/G* = (2−ν)/G + (2−ν_w)/G_w, a rigid
//! wall (the default) having E_w = ∞.
//!
//! Example: `hertzMindlinCoeffs { youngsModulus 1e8; poissonsRatio 0.3; restitution 0.9; friction 0.3; }`

use super::{ContactLaw, ContactSide, POISSONS_RATIO, RESTITUTION};
use crate::config::{Allowed, ConfigError, DictSource};
use crate::contact::batch::{self, ContactBatch, LANES};
use crate::contact::{tangential, ContactKinematics};
use crate::math::{Real, Vec3};
use serde::Deserialize;
use serde_json::Value;

/// Coefficients as written in `hertzMindlinCoeffs`.
#[derive(Clone, Debug, Deserialize)]
#[serde(rename_all = "camelCase", deny_unknown_fields)]
pub struct HertzMindlinCoeffs {
    /// Young's modulus of the particles E [Pa].
    pub youngs_modulus: Real,
    /// Poisson's ratio of the particles ν [-].
    pub poissons_ratio: Real,
    /// Normal coefficient of restitution e [-], 0 < e <= 1.
    pub restitution: Real,
    /// Coulomb friction coefficient μ [-] (default 0: no tangential force).
    #[serde(default)]
    pub friction: Real,
    /// Young's modulus of the wall E_w [Pa] (walls only; default: rigid).
    #[serde(default)]
    pub wall_youngs_modulus: Option<Real>,
    /// Poisson's ratio of the wall ν_w [-] (walls only; default: the particles').
    #[serde(default)]
    pub wall_poissons_ratio: Option<Real>,
}

/// The law with its derived constants.
#[derive(Clone, Debug)]
pub struct HertzMindlin {
    /// Effective Young's modulus E* [Pa].
    e_eff: Real,
    /// Effective shear modulus G* [Pa].
    g_eff: Real,
    /// Restitution e [-].
    restitution: Real,
    /// Dimensionless damping C [-] that gives `restitution`.
    damping: Real,
    /// Friction coefficient μ [-].
    friction: Real,
}

/// Build the law from its `Coeffs` tree.
pub fn read(
    tree: &Value,
    path: &str,
    side: ContactSide,
    src: &DictSource,
) -> Result<HertzMindlin, ConfigError> {
    let c: HertzMindlinCoeffs = src.parse(tree, path)?;
    HertzMindlin::from_coeffs(&c, side, path, src)
}

impl HertzMindlin {
    /// Validate the coefficients and derive the effective moduli and damping.
    pub fn from_coeffs(
        c: &HertzMindlinCoeffs,
        side: ContactSide,
        path: &str,
        src: &DictSource,
    ) -> Result<Self, ConfigError> {
        let at = |e: &str| format!("{path}.{e}");
        src.check(
            &at("youngsModulus"),
            c.youngs_modulus,
            Allowed::POSITIVE,
            " [Pa]",
        )?;
        src.check(&at("poissonsRatio"), c.poissons_ratio, POISSONS_RATIO, "")?;
        src.check(&at("restitution"), c.restitution, RESTITUTION, "")?;
        src.check(&at("friction"), c.friction, Allowed::NON_NEGATIVE, "")?;
        let (e, nu) = (c.youngs_modulus, c.poissons_ratio);
        let g = e / (2.0 * (1.0 + nu));
        let (e_eff, g_eff) = match side {
            ContactSide::Pair => {
                for (name, v) in [
                    ("wallYoungsModulus", c.wall_youngs_modulus),
                    ("wallPoissonsRatio", c.wall_poissons_ratio),
                ] {
                    if v.is_some() {
                        return Err(src.bad_value(
                            &at(name),
                            "is a wall property: give it in walls, not in collision",
                        ));
                    }
                }
                (e / (2.0 * (1.0 - nu * nu)), g / (2.0 * (2.0 - nu)))
            }
            ContactSide::Wall => {
                let nu_w = c.wall_poissons_ratio.unwrap_or(nu);
                src.check(&at("wallPoissonsRatio"), nu_w, POISSONS_RATIO, "")?;
                match c.wall_youngs_modulus {
                    None => (e / (1.0 - nu * nu), g / (2.0 - nu)),
                    Some(e_w) => {
                        src.check(&at("wallYoungsModulus"), e_w, Allowed::POSITIVE, " [Pa]")?;
                        let g_w = e_w / (2.0 * (1.0 + nu_w));
                        (
                            1.0 / ((1.0 - nu * nu) / e + (1.0 - nu_w * nu_w) / e_w),
                            1.0 / ((2.0 - nu) / g + (2.0 - nu_w) / g_w),
                        )
                    }
                }
            }
        };
        Ok(Self {
            e_eff,
            g_eff,
            restitution: c.restitution,
            damping: damping_for_restitution(c.restitution),
            friction: c.friction,
        })
    }
}

/// Rebound speed of the dimensionless damped Hertz impact
/// x'' = −x^(3/2) − C x^(1/4) x', x(0) = 0, x'(0) = 1 (RK4), with the force
/// clipped at zero (never attractive) when `clip`.
pub fn rebound_speed(damping: Real, clip: bool) -> Real {
    let rhs = |x: Real, v: Real| -> Real {
        let xp = x.max(0.0);
        let a = -xp * xp.sqrt() - damping * xp.sqrt().sqrt() * v;
        if clip {
            a.min(0.0)
        } else {
            a
        }
    };
    let h = 2e-4;
    let (mut x, mut v) = (0.0_f64, 1.0_f64);
    // the elastic impact lasts about 3.2 time units; a damped one longer
    for _ in 0..1_000_000 {
        let (k1x, k1v) = (v, rhs(x, v));
        let (k2x, k2v) = (v + 0.5 * h * k1v, rhs(x + 0.5 * h * k1x, v + 0.5 * h * k1v));
        let (k3x, k3v) = (v + 0.5 * h * k2v, rhs(x + 0.5 * h * k2x, v + 0.5 * h * k2v));
        let (k4x, k4v) = (v + h * k3v, rhs(x + h * k3x, v + h * k3v));
        let x_new = x + h / 6.0 * (k1x + 2.0 * k2x + 2.0 * k3x + k4x);
        let v_new = v + h / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v);
        if x_new <= 0.0 && v_new < 0.0 {
            // interpolate the speed at the crossing of x = 0
            let s = x / (x - x_new);
            return -(v + s * (v_new - v));
        }
        x = x_new;
        v = v_new;
    }
    0.0
}

/// The damping C whose impact, with the force clipped at zero, rebounds with
/// `restitution` (bisection).
pub fn damping_for_restitution(restitution: Real) -> Real {
    if restitution >= 1.0 {
        return 0.0;
    }
    let (mut lo, mut hi) = (0.0_f64, 1.0_f64);
    while rebound_speed(hi, true) > restitution {
        hi *= 2.0;
    }
    for _ in 0..60 {
        let mid = 0.5 * (lo + hi);
        if rebound_speed(mid, true) > restitution {
            lo = mid;
        } else {
            hi = mid;
        }
        if hi - lo < 1e-12 * hi {
            break;
        }
    }
    0.5 * (lo + hi)
}

impl HertzMindlin {
    /// Hertz constant K = (4/3) E* √R* [N/m^(3/2)].
    fn hertz_constant(&self, r_eff: Real) -> Real {
        4.0 / 3.0 * self.e_eff * r_eff.sqrt()
    }
}

impl ContactLaw for HertzMindlin {
    fn name(&self) -> &'static str {
        "hertzMindlin"
    }

    #[inline(always)]
    fn force(&self, k: &ContactKinematics, xi: &mut Vec3, dt: Real) -> Vec3 {
        let delta = k.overlap.max(0.0);
        let kh = self.hertz_constant(k.r_eff);
        let root = delta.sqrt();
        let c_n = self.damping * (kh * k.m_eff).sqrt() * root.sqrt();
        let f_n = (kh * delta * root - c_n * k.normal_speed()).max(0.0);
        let mut f = k.normal * f_n;
        if self.friction > 0.0 {
            let s_t = 8.0 * self.g_eff * (k.r_eff * delta).sqrt();
            let c_t = self.damping * (2.0 / 3.0 * s_t * k.m_eff).sqrt();
            if s_t > 0.0 {
                f += tangential::spring_force(
                    xi,
                    &k.normal,
                    &k.rel_vel,
                    f_n,
                    self.friction,
                    s_t,
                    c_t,
                    dt,
                );
            }
        }
        f
    }

    fn elastic_energy(&self, k: &ContactKinematics, xi: &Vec3) -> Real {
        let delta = k.overlap.max(0.0);
        let s_t = 8.0 * self.g_eff * (k.r_eff * delta).sqrt();
        0.4 * self.hertz_constant(k.r_eff) * delta * delta * delta.sqrt()
            + 0.5 * s_t * xi.norm_squared()
    }

    fn contact_time(&self, m_eff: Real, r_eff: Real, speed: Real) -> Real {
        // elastic Hertz: t_c = 2.868 (m*^2 / (R* E*^2 v))^(1/5); damping only lengthens it
        2.868 * (m_eff * m_eff / (r_eff * self.e_eff * self.e_eff * speed)).powf(0.2)
    }

    fn has_friction(&self) -> bool {
        self.friction > 0.0
    }

    fn describe(&self) -> String {
        format!(
            "hertzMindlin (E* {:e} Pa, G* {:e} Pa, restitution {}, friction {})",
            self.e_eff, self.g_eff, self.restitution, self.friction
        )
    }

    /// [`Self::force`] lane by lane (see [`batch_force`]).
    fn batch_force(&self, b: &mut ContactBatch, dt: Real, with_energy: bool) {
        batch_force(self, b, dt, with_energy);
    }
}

/// [`HertzMindlin::force`] for every lane of `b`, in loops without branches
/// (packed arithmetic: the law's five roots a contact, and the spring's two
/// roots and divisions, several lanes to an instruction), the energies if
/// `with_energy`. Compiled a second time for processors with AVX2, chosen at
/// run time; the same arithmetic in the same order (no fused multiply–add),
/// so the same bits as contact by contact.
#[multiversion::multiversion(targets("x86_64+avx+avx2"))]
fn batch_force(law: &HertzMindlin, b: &mut ContactBatch, dt: Real, with_energy: bool) {
    batch_lanes(law, b, dt, with_energy);
}

/// The loops of [`batch_force`], compiled into each of its versions (and,
/// called alone, for the processor the build targets).
#[inline(always)]
fn batch_lanes(law: &HertzMindlin, b: &mut ContactBatch, dt: Real, with_energy: bool) {
    // the Hertz constant and the dashpot's factor depend on the sizes alone
    let sized = b.per_size(|l| {
        let kh = law.hertz_constant(b.r_eff[l]);
        (kh, law.damping * (kh * b.m_eff[l]).sqrt())
    });
    for (l, &(kh, damping)) in sized.iter().enumerate() {
        let (n, v) = (batch::get(&b.normal, l), batch::get(&b.rel_vel, l));
        let delta = b.overlap[l].max(0.0);
        let root = delta.sqrt();
        let c_n = damping * root.sqrt();
        let f_n = (kh * delta * root - c_n * v.dot(&n)).max(0.0);
        let mut f = n * f_n;
        if law.friction > 0.0 {
            let s_t = 8.0 * law.g_eff * (b.r_eff[l] * delta).sqrt();
            let c_t = law.damping * (2.0 / 3.0 * s_t * b.m_eff[l]).sqrt();
            let old = batch::get(&b.xi, l);
            let mut xi = old;
            let f_t =
                tangential::spring_force_selected(&mut xi, &n, &v, f_n, law.friction, s_t, c_t, dt);
            // (selected, not added as zero: −0 + 0 is +0)
            let springs = s_t > 0.0;
            f = tangential::select3(springs, &(f + f_t), &f);
            batch::set(&mut b.xi, l, &tangential::select3(springs, &xi, &old));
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

    /// The packed lanes give the very forces, springs and energies of
    /// `force` contact by contact, to the bit: with and without friction,
    /// lanes of different and of alike sizes, springs fresh, sticking,
    /// capped and sliding, and overlaps of zero (no spring) and below.
    #[test]
    fn batch_matches_contact_by_contact() {
        let src = DictSource::unnamed("test");
        let mut rng = crate::math::SplitMix64::new(7);
        let mut u = |s: Real| s * (2.0 * rng.next_unit() - 1.0);
        let dt = 1e-6;
        for friction in [0.0, 0.3] {
            let c = HertzMindlinCoeffs {
                youngs_modulus: 1e7,
                poissons_ratio: 0.3,
                restitution: 0.7,
                friction,
                wall_youngs_modulus: None,
                wall_poissons_ratio: None,
            };
            let law = HertzMindlin::from_coeffs(&c, ContactSide::Pair, "c", &src)
                .expect("valid coefficients");
            for round in 0..2_000 {
                let alike = round % 2 == 0;
                let (r_eff, m_eff) = (2.5e-4 * (1.0 + u(0.5)), 6.5e-7 * (1.0 + u(0.5)));
                let mut b = if alike {
                    ContactBatch::alike(2.0 * r_eff, 2.0 * m_eff)
                } else {
                    ContactBatch::default()
                };
                let mut expected = Vec::new();
                for lane in 0..LANES {
                    let normal = Vec3::new(u(1.0), u(1.0), 1.5 + u(1.0)).normalize();
                    let overlap = match (round + lane) % 7 {
                        0 => 0.0,
                        1 => -1e-6,
                        _ => 1e-5 * (1.0 + u(1.0)),
                    };
                    let (r, m) = if alike {
                        (b.r_eff[lane], b.m_eff[lane])
                    } else {
                        (2.5e-4 * (1.0 + u(0.5)), 6.5e-7 * (1.0 + u(0.5)))
                    };
                    let k = ContactKinematics {
                        overlap,
                        normal,
                        rel_vel: Vec3::new(u(0.1), u(0.1), u(0.1)),
                        r_eff: r,
                        m_eff: m,
                    };
                    let xi = match (round + lane) % 3 {
                        0 => Vec3::zeros(),
                        1 => Vec3::new(u(1e-7), u(1e-7), u(1e-7)),
                        _ => Vec3::new(u(1e-4), u(1e-4), u(1e-4)),
                    };
                    expected.push(b.set_contact(lane, &k, &xi, &law, dt));
                }
                b.assert_versions_give(&law, |b| batch_lanes(&law, b, dt, true), dt, &expected);
            }
        }
    }

    #[test]
    fn elastic_dimensionless_impact_rebounds_fully() {
        assert!((rebound_speed(0.0, true) - 1.0).abs() < 1e-9);
    }

    #[test]
    fn calibrated_damping_gives_the_restitution() {
        for e in [0.05, 0.3, 0.5, 0.7, 0.9, 0.99] {
            let c = damping_for_restitution(e);
            assert!((rebound_speed(c, true) - e).abs() < 1e-9, "e {e}");
        }
        // the integrator against an independent closed form: without the clip,
        // Tsuji's damping with beta = -ln e / sqrt(ln^2 e + pi^2) rebounds with e
        for e in [0.1_f64, 0.3, 0.5, 0.7, 0.9] {
            let beta = -e.ln() / (e.ln().powi(2) + std::f64::consts::PI.powi(2)).sqrt();
            let got = rebound_speed(5.0_f64.sqrt() * beta, false);
            assert!((got - e).abs() < 1e-5, "e {e}: {got}");
        }
    }

    #[test]
    fn wall_entries_are_refused_between_particles() {
        let src = DictSource::unnamed("constant/demProperties");
        let c = HertzMindlinCoeffs {
            youngs_modulus: 1e8,
            poissons_ratio: 0.3,
            restitution: 0.9,
            friction: 0.3,
            wall_youngs_modulus: Some(2e11),
            wall_poissons_ratio: None,
        };
        let e =
            HertzMindlin::from_coeffs(&c, ContactSide::Pair, "collision.hertzMindlinCoeffs", &src)
                .unwrap_err();
        assert_eq!(e.path, "collision.hertzMindlinCoeffs.wallYoungsModulus");
        assert!(
            HertzMindlin::from_coeffs(&c, ContactSide::Wall, "walls.hertzMindlinCoeffs", &src)
                .is_ok()
        );
    }
}
