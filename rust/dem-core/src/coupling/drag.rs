//! Drag laws: the force the gas exerts on one sphere, apart from the
//! pressure-gradient (buoyancy) force, which is applied separately.
//!
//! Every law gives a drag coefficient K [kg/s] with `F_drag = K (u − v)`,
//! u the interstitial gas velocity and v the particle velocity. Written in
//! the volume-averaged form of Xu & Yu (1997), "model A": the gas momentum
//! equation carries `−eps grad p` and loses exactly the sum of the drag
//! forces, while each particle also feels `−V_p grad p`.
//!
//! The particle Reynolds number is based on the superficial slip velocity,
//! `Re = eps rho |u − v| d / mu`, in all three laws.

pub use crate::config::DragModel;
use crate::math::Real;
use std::f64::consts::PI;

/// Density and dynamic viscosity of the gas.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GasProperties {
    /// Density [kg/m^3].
    pub density: Real,
    /// Dynamic viscosity [Pa s].
    pub viscosity: Real,
}

/// Void fraction where Ergun gives way to Wen & Yu.
const ERGUN_WEN_YU_SWITCH: Real = 0.8;

#[cfg(test)]
/// Drag coefficient of a single sphere, Schiller & Naumann (1933), with the
/// Newton-regime plateau 0.44 above Re = 1000.
pub fn schiller_naumann(re: Real) -> Real {
    if re < 1000.0 {
        24.0 / re * (1.0 + 0.15 * re.powf(0.687))
    } else {
        0.44
    }
}

impl DragModel {
    /// Drag coefficient K [kg/s] of a sphere of diameter `d` [m] at void
    /// fraction `eps` (0 < eps <= 1) and slip speed `slip` = |u − v| [m/s].
    /// Finite and >= 0 for every slip, including zero (the Stokes limit).
    pub fn coefficient(self, d: Real, eps: Real, slip: Real, gas: &GasProperties) -> Real {
        let mu = gas.viscosity;
        let re = eps * gas.density * slip * d / mu;
        let volume = PI / 6.0 * d * d * d;
        match self {
            DragModel::ErgunWenYu => {
                let solid = 1.0 - eps;
                if eps < ERGUN_WEN_YU_SWITCH {
                    // beta [kg/m^3/s] per unit bed volume; F = V_p beta/(1−eps) (u − v)
                    let beta = 150.0 * solid * solid * mu / (eps * d * d)
                        + 1.75 * solid * gas.density * slip / d;
                    volume * beta / solid
                } else {
                    // Cd Re is finite as Re -> 0: 24 (1 + 0.15 Re^0.687)
                    let cd_re = if re < 1000.0 {
                        24.0 * (1.0 + 0.15 * re.powf(0.687))
                    } else {
                        0.44 * re
                    };
                    // 0.75 Cd eps (1−eps) rho |w| / d eps^-2.65, times V_p/(1−eps)
                    volume * 0.75 * cd_re * mu / (d * d) * eps.powf(-2.65)
                }
            }
            DragModel::DiFelice => {
                // F = (pi/8) Cd rho d^2 eps^(2−chi) |w| w, Cd = (0.63 + 4.8/sqrt(Re))^2
                let chi = 3.7 - 0.65 * (-0.5 * (1.5 - re.max(1e-300).log10()).powi(2)).exp();
                // Cd Re |w| written so that Re -> 0 stays finite:
                // Cd |w| rho d = (0.63 sqrt(Re) + 4.8)^2 mu / (eps d) * ... / Re * Re
                let root = re.sqrt();
                let cd_re = (0.63 * root + 4.8).powi(2); // = Cd Re
                PI / 8.0 * cd_re * mu * d / eps * eps.powf(2.0 - chi)
            }
            DragModel::Beetstra => {
                let phi = 1.0 - eps;
                let e2 = eps * eps;
                let low = 10.0 * phi / e2 + e2 * (1.0 + 1.5 * phi.sqrt());
                let inertial = if re > 0.0 {
                    0.413 * re / (24.0 * e2) * (1.0 / eps + 3.0 * phi * eps + 8.4 * re.powf(-0.343))
                        / (1.0 + 10f64.powf(3.0 * phi) * re.powf(-(1.0 + 4.0 * phi) / 2.0))
                } else {
                    0.0
                };
                // F_d = 3 pi mu d eps (u − v) F(phi, Re)
                3.0 * PI * mu * d * eps * (low + inertial)
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const AIR: GasProperties = GasProperties {
        density: 1.2,
        viscosity: 1.8e-5,
    };

    fn rel(a: Real, b: Real) -> Real {
        (a - b).abs() / b.abs()
    }

    /// Ergun below the switch: the bed pressure drop `n K U/eps` (n spheres
    /// per volume, interstitial u = U/eps, force balance eps dp/dz = n K u)
    /// is the Ergun equation in its textbook form.
    #[test]
    fn ergun_gives_the_ergun_pressure_drop() {
        let (d, eps, superficial) = (1e-3, 0.45, 0.3);
        let u = superficial / eps;
        let k = DragModel::ErgunWenYu.coefficient(d, eps, u, &AIR);
        let n = (1.0 - eps) / (PI / 6.0 * d * d * d);
        let dp_dz = n * k * u / eps;
        let ergun = 150.0 * AIR.viscosity * (1.0 - eps).powi(2) * superficial
            / (eps.powi(3) * d * d)
            + 1.75 * AIR.density * (1.0 - eps) * superficial * superficial / (eps.powi(3) * d);
        assert!(rel(dp_dz, ergun) < 1e-12, "{dp_dz} {ergun}");
    }

    /// Wen–Yu and Di Felice tend to the single-sphere drag as eps -> 1, and
    /// Beetstra to Stokes' law as Re -> 0.
    #[test]
    fn dilute_limits_are_the_single_sphere_drag() {
        let d = 1e-4;
        for slip in [1e-4, 0.1, 1.0, 30.0] {
            let re = AIR.density * slip * d / AIR.viscosity;
            let single = PI / 8.0 * schiller_naumann(re) * AIR.density * d * d * slip;
            let k = DragModel::ErgunWenYu.coefficient(d, 1.0, slip, &AIR);
            assert!(rel(k, single) < 1e-12, "Wen-Yu at {slip}: {k} {single}");
            // Di Felice's own single-sphere Cd differs from Schiller–Naumann by < 10 %
            let cd = (0.63 + 4.8 / re.sqrt()).powi(2);
            let dif = PI / 8.0 * cd * AIR.density * d * d * slip;
            let k = DragModel::DiFelice.coefficient(d, 1.0, slip, &AIR);
            assert!(rel(k, dif) < 1e-12, "Di Felice at {slip}: {k} {dif}");
        }
        let stokes = 3.0 * PI * AIR.viscosity * 1e-4;
        let k = DragModel::Beetstra.coefficient(1e-4, 1.0, 0.0, &AIR);
        assert!(rel(k, stokes) < 1e-12, "{k} {stokes}");
        for m in [
            DragModel::ErgunWenYu,
            DragModel::DiFelice,
            DragModel::Beetstra,
        ] {
            for eps in [0.3, 0.5, 0.79, 0.81, 1.0] {
                let k = m.coefficient(1e-3, eps, 0.0, &AIR);
                assert!(k.is_finite() && k > 0.0, "{m:?} at eps {eps}: {k}");
            }
        }
    }

    /// Beetstra's dense Stokes limit is a Carman–Kozeny bed (180 instead of
    /// Ergun's 150), and its value at a published point: phi = 0.4, Re = 0
    /// gives F = 10*0.4/0.36 + 0.36 (1 + 1.5 sqrt 0.4) = 11.8126.
    #[test]
    fn beetstra_matches_its_published_form() {
        let (d, eps) = (1e-3, 0.6);
        let k = DragModel::Beetstra.coefficient(d, eps, 0.0, &AIR);
        let f = k / (3.0 * PI * AIR.viscosity * d * eps);
        let expected = 10.0 * 0.4 / 0.36 + 0.36 * (1.0 + 1.5 * 0.4_f64.sqrt());
        assert!(rel(f, expected) < 1e-12, "{f} {expected}");
        assert!((expected - 11.8126).abs() < 1e-4);
    }
}
