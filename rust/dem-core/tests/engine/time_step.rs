//! The default DEM step follows the shortest contact time of the laws in use.

use crate::common::floor_scene;
use dem_core::math::{Real, Vec3};
use dem_core::Origin;
use serde_json::json;
use std::f64::consts::PI;

/// Hertz–Mindlin without `solution.timeStep`: the step is timeStepFraction
/// times the elastic Hertz contact time of two equal spheres at
/// `solution.impactSpeed`, t_c = 2.868 (m*^2/(R* E*^2 v))^(1/5) with
/// m* = m/2, R* = r/2, E* = E/(2(1 - nu^2)) for the pair, m* = m, R* = r,
/// E* = E/(1 - nu^2) against the wall (rigid by default): the wall's is
/// the shorter.
#[test]
fn hertz_default_step_follows_the_impact_speed() {
    let (youngs, nu, density, d, speed): (Real, Real, Real, Real, Real) =
        (1e8, 0.35, 2526.0, 2.5e-3, 1.0);
    let coeffs =
        json!({"youngsModulus": youngs, "poissonsRatio": nu, "restitution": 0.97, "friction": 0.1});
    let settings = json!({
        "solution": {"timeStepFraction": 0.1, "impactSpeed": speed},
        "particles": {"density": density},
        "collision": {"contactModel": "hertzMindlin", "hertzMindlinCoeffs": coeffs},
        "walls": {"contactModel": "hertzMindlin", "hertzMindlinCoeffs": coeffs},
        "injection": {"none": {"type": "file", "file": "unused"}}
    });
    let mut s = floor_scene(&settings, 0.05);
    s.add_particle(
        0,
        Vec3::new(0.0, 0.0, 0.01),
        d,
        Vec3::zeros(),
        Vec3::zeros(),
        Origin::Box {
            name: "t".into(),
            index: 0,
        },
    )
    .expect("valid particle");
    s.finalise().expect("valid scene");
    let m = density * PI / 6.0 * d.powi(3);
    let e_eff = youngs / (2.0 * (1.0 - nu * nu));
    let pair = 2.868 * ((m / 2.0).powi(2) / (d / 4.0 * e_eff * e_eff * speed)).powf(0.2);
    let e_wall = youngs / (1.0 - nu * nu);
    let wall = 2.868 * (m * m / (d / 2.0 * e_wall * e_wall * speed)).powf(0.2);
    assert!(wall < pair);
    let t_c = wall;
    let dt = s.time_step();
    assert!(
        (dt - 0.1 * t_c).abs() < 1e-9 * t_c,
        "step {dt:e} s, expected {:e} s",
        0.1 * t_c
    );
}
