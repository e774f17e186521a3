//! Chung & Ooi (2011), "Benchmark tests for verifying discrete element
//! modelling codes at particle impact level", Granular Matter 13:643–656,
//! doi:10.1007/s10035-010-0223-x. Parameter sets as encoded in Kratos
//! Multiphysics' DEM benchmarks (see shared/VALIDATION.md); each result is
//! compared with its analytical answer within 1 %:
//! - tests 1–2 (elastic normal impact): Hertz's peak force, peak overlap and
//!   contact time, δ_max = (15 m* v² / (16 E* √R*))^(2/5),
//!   F_max = (4/3) E* √R* δ_max^(3/2), t_c = 2.868 (m*² / (R* E*² v))^(1/5);
//! - test 3 (restitution sweep): rebound speed / impact speed = e;
//! - tests 4–8 (oblique impacts and spin) in the regime of gross sliding,
//!   where friction acts at its Coulomb limit through the whole contact: the
//!   tangential impulse is μ (1 + e) m* v_n, so a sphere on a plane loses
//!   μ (1 + e) v_n of tangential speed and gains 5 μ (1 + e) v_n / (2R) of
//!   spin. The sticking regime (small angles) has no closed form and is left
//!   to a later comparison with the paper's curves.

use crate::common::*;
use dem_core::math::{Real, Vec3};
use std::f64::consts::PI;

/// Material: E [Pa], ν, ρ [kg/m³].
struct Material {
    name: &'static str,
    youngs: Real,
    poisson: Real,
    density: Real,
}

const ALUMINA: Material = Material {
    name: "alumina",
    youngs: 3.8e11,
    poisson: 0.23,
    density: 4000.0,
};
const CAST_IRON: Material = Material {
    name: "cast iron",
    youngs: 1.0e11,
    poisson: 0.25,
    density: 7000.0,
};
const AL_ALLOY: Material = Material {
    name: "aluminium alloy",
    youngs: 7.0e10,
    poisson: 0.33,
    density: 2700.0,
};
const NYLON: Material = Material {
    name: "nylon",
    youngs: 2.5e9,
    poisson: 0.4,
    density: 1000.0,
};
const STEEL: Material = Material {
    name: "steel",
    youngs: 2.08e11,
    poisson: 0.3,
    density: 7850.0,
};
const POLYETHYLENE: Material = Material {
    name: "polyethylene",
    youngs: 1.0e9,
    poisson: 0.4,
    density: 1400.0,
};
const COPPER: Material = Material {
    name: "copper",
    youngs: 1.2e11,
    poisson: 0.35,
    density: 8900.0,
};

fn within(name: &str, got: Real, want: Real, tol: Real) {
    let err = (got - want).abs() / want.abs();
    println!(
        "{name}: {got:.6e} vs {want:.6e} ({:+.3} %)",
        100.0 * (got - want) / want
    );
    assert!(
        err < tol,
        "{name}: {got} vs {want} (error {:.3} %)",
        100.0 * err
    );
}

/// Hertz contact time for m*, R*, E* and approach speed v [s].
fn hertz_time(m: Real, r: Real, e: Real, v: Real) -> Real {
    2.868 * (m * m / (r * e * e * v)).powf(0.2)
}

/// Test 1: two identical elastic spheres, head on at ±10 m/s.
#[test]
fn test1_elastic_sphere_sphere_normal_impact() {
    let (r, v) = (0.01, 10.0);
    let (e_mod, nu, rho) = (4.8e10, 0.2, 2800.0);
    let m_eff = 0.5 * sphere_mass(r, rho);
    let (r_eff, e_eff) = (0.5 * r, e_mod / (2.0 * (1.0 - nu * nu)));
    let t_c = hertz_time(m_eff, r_eff, e_eff, 2.0 * v);
    let dt = t_c / 2000.0;
    let mut s = floor_scene(&hertz_settings(e_mod, nu, rho, 1.0, 0.0, dt, 2.0 * v), 0.1);
    add(
        &mut s,
        0,
        Vec3::new(0.0, 0.0, 0.5),
        2.0 * r,
        Vec3::new(v, 0.0, 0.0),
        Vec3::zeros(),
    );
    add(
        &mut s,
        1,
        Vec3::new(2.0 * r + 1e-12, 0.0, 0.5),
        2.0 * r,
        Vec3::new(-v, 0.0, 0.0),
        Vec3::zeros(),
    );
    s.finalise().expect("valid");
    let out = run_impact(&mut s, dt);
    let delta = (15.0 * m_eff * (2.0 * v).powi(2) / (16.0 * e_eff * r_eff.sqrt())).powf(0.4);
    within("test 1 peak overlap", out.overlap_max, delta, 0.01);
    within(
        "test 1 peak force",
        out.force_max,
        4.0 / 3.0 * e_eff * r_eff.sqrt() * delta.powf(1.5),
        0.01,
    );
    within("test 1 contact time", out.duration, t_c, 0.01);
    within("test 1 rebound", out.vel[0].x, -v, 1e-3);
}

/// Test 2: an elastic sphere on a rigid plane at 0.2 m/s.
#[test]
fn test2_elastic_sphere_wall_normal_impact() {
    let (r, v) = (0.1, 0.2);
    let (e_mod, nu, rho) = (7.0e10, 0.3, 2699.0);
    let m = sphere_mass(r, rho);
    let e_eff = e_mod / (1.0 - nu * nu);
    let t_c = hertz_time(m, r, e_eff, v);
    let dt = t_c / 2000.0;
    let mut s = floor_scene(&hertz_settings(e_mod, nu, rho, 1.0, 0.0, dt, v), 1.0);
    add(
        &mut s,
        0,
        Vec3::new(0.0, 0.0, r + 1e-12),
        2.0 * r,
        Vec3::new(0.0, 0.0, -v),
        Vec3::zeros(),
    );
    s.finalise().expect("valid");
    let out = run_impact(&mut s, dt);
    let delta = (15.0 * m * v * v / (16.0 * e_eff * r.sqrt())).powf(0.4);
    within("test 2 peak overlap", out.overlap_max, delta, 0.01);
    within(
        "test 2 peak force",
        out.force_max,
        4.0 / 3.0 * e_eff * r.sqrt() * delta.powf(1.5),
        0.01,
    );
    within("test 2 contact time", out.duration, t_c, 0.01);
}

/// Test 3: the restitution of sphere–wall impacts equals the input, six
/// values, alumina and cast iron (R 2.5 mm, 3.9 m/s).
#[test]
fn test3_restitution_sweep() {
    let (r, v) = (0.0025, 3.9);
    for mat in [ALUMINA, CAST_IRON] {
        for e in [0.05, 0.2, 0.4, 0.6, 0.8, 1.0] {
            let m = sphere_mass(r, mat.density);
            let dt = hertz_time(m, r, mat.youngs / (1.0 - mat.poisson.powi(2)), v) / 1000.0;
            let mut s = floor_scene(
                &hertz_settings(mat.youngs, mat.poisson, mat.density, e, 0.0, dt, v),
                0.1,
            );
            add(
                &mut s,
                0,
                Vec3::new(0.0, 0.0, r + 1e-12),
                2.0 * r,
                Vec3::new(0.0, 0.0, -v),
                Vec3::zeros(),
            );
            s.finalise().expect("valid");
            let out = run_impact(&mut s, dt);
            within(
                &format!("test 3 {} e = {e}", mat.name),
                out.vel[0].z / v,
                e,
                0.01,
            );
        }
    }
}

/// A sphere hitting the floor with (tangential, normal) velocity and spin about y;
/// returns the impact.
#[allow(clippy::too_many_arguments)]
fn sphere_on_plane(
    mat: &Material,
    r: Real,
    e: Real,
    mu: Real,
    v_t: Real,
    v_n: Real,
    spin_y: Real,
    speed: Real,
) -> Impact {
    let m = sphere_mass(r, mat.density);
    let dt = hertz_time(m, r, mat.youngs / (1.0 - mat.poisson.powi(2)), v_n) / 2000.0;
    let mut s = floor_scene(
        &hertz_settings(mat.youngs, mat.poisson, mat.density, e, mu, dt, speed),
        100.0 * r,
    );
    add(
        &mut s,
        0,
        Vec3::new(0.0, 0.0, r + 1e-12 * r),
        2.0 * r,
        Vec3::new(v_t, 0.0, -v_n),
        Vec3::new(0.0, spin_y, 0.0),
    );
    s.finalise().expect("valid");
    run_impact(&mut s, dt)
}

/// Gross sliding on a plane: Δv_t = −μ(1+e)v_n along the slip, |Δω| = 5μ(1+e)v_n/(2R).
#[allow(clippy::too_many_arguments)]
fn check_sliding(
    name: &str,
    out: &Impact,
    r: Real,
    e: Real,
    mu: Real,
    v_t: Real,
    v_n: Real,
    spin_y: Real,
) {
    // slip of the contact point (bottom of the sphere, at −R ẑ) along x: v_t − ω_y R;
    // friction −sign(slip) F there gives the torque (−R ẑ) × F = +sign(slip) R F ŷ
    let slip = v_t - spin_y * r;
    let sign = slip.signum();
    let impulse = mu * (1.0 + e) * v_n; // per unit mass
    within(
        &format!("{name}: normal rebound"),
        out.vel[0].z,
        e * v_n,
        0.01,
    );
    within(
        &format!("{name}: tangential velocity"),
        out.vel[0].x,
        v_t - sign * impulse,
        0.01,
    );
    within(
        &format!("{name}: spin"),
        out.omega[0].y,
        spin_y + sign * 2.5 * impulse / r,
        0.01,
    );
}

/// Test 4: oblique impacts of alumina at 3.9 m/s (R 2.5 mm, μ 0.092, e 0.98),
/// angles from the normal beyond the sticking limit tan θ = 3.5 μ (1 + e).
#[test]
fn test4_oblique_impact_constant_speed() {
    let (r, v, mu, e): (Real, Real, Real, Real) = (0.0025, 3.9, 0.092, 0.98);
    let limit = (3.5 * mu * (1.0 + e)).atan().to_degrees();
    for angle in [40.0_f64, 50.0, 60.0, 70.0, 80.0] {
        assert!(angle > limit);
        let th = angle * PI / 180.0;
        let (v_t, v_n) = (v * th.sin(), v * th.cos());
        let out = sphere_on_plane(&ALUMINA, r, e, mu, v_t, v_n, 0.0, v);
        check_sliding(
            &format!("test 4 at {angle} deg"),
            &out,
            r,
            e,
            mu,
            v_t,
            v_n,
            0.0,
        );
    }
}

/// Test 5: constant normal speed 5 m/s, tangential speed V_st with
/// V_st / (μ V_n) beyond 3.5 (1 + e); steel and polyethylene (R 10 µm, μ 0.3, e 1).
#[test]
fn test5_oblique_impact_constant_normal_speed() {
    let (r, v_n, mu, e) = (1.0e-5, 5.0, 0.3, 1.0);
    for mat in [STEEL, POLYETHYLENE] {
        for ratio in [8.0, 10.0, 15.0] {
            let v_t = ratio * mu * v_n;
            let out = sphere_on_plane(
                &mat,
                r,
                e,
                mu,
                v_t,
                v_n,
                0.0,
                (v_t * v_t + v_n * v_n).sqrt(),
            );
            check_sliding(
                &format!("test 5 {} at V_st/(mu V_cn) = {ratio}", mat.name),
                &out,
                r,
                e,
                mu,
                v_t,
                v_n,
                0.0,
            );
        }
    }
}

/// Test 6: normal impact at 0.2 m/s of a spinning sphere (R 0.1 m, μ 0.4, e 0.5),
/// spin beyond the sliding limit R ω > 3.5 μ (1 + e) v_n; aluminium alloy and nylon.
#[test]
fn test6_spinning_sphere_on_plane() {
    let (r, v_n, mu, e) = (0.1, 0.2, 0.4, 0.5);
    for mat in [AL_ALLOY, NYLON] {
        for spin in [6.0, 10.0, -20.0] {
            let out = sphere_on_plane(&mat, r, e, mu, 0.0, v_n, spin, v_n);
            check_sliding(
                &format!("test 6 {} spin {spin}", mat.name),
                &out,
                r,
                e,
                mu,
                0.0,
                v_n,
                spin,
            );
        }
    }
}

/// Test 7: two identical spheres head on at ±0.2 m/s, both spinning about y
/// (R 0.1 m, μ 0.4, e 0.5); aluminium alloy and copper. Each receives the
/// tangential impulse μ (1 + e) m* v_rel: Δv_t = ∓J/m, Δω = 5 J / (2 m R).
#[test]
fn test7_spinning_sphere_pair() {
    let (r, v, mu, e) = (0.1, 0.2, 0.4, 0.5);
    for mat in [AL_ALLOY, COPPER] {
        for spin in [10.0, 20.0] {
            let m = sphere_mass(r, mat.density);
            let e_eff = mat.youngs / (2.0 * (1.0 - mat.poisson.powi(2)));
            let dt = hertz_time(0.5 * m, 0.5 * r, e_eff, 2.0 * v) / 2000.0;
            let mut s = floor_scene(
                &hertz_settings(mat.youngs, mat.poisson, mat.density, e, mu, dt, 2.0 * v),
                0.1,
            );
            let w = Vec3::new(0.0, spin, 0.0);
            add(
                &mut s,
                0,
                Vec3::new(0.0, 0.0, 1.0),
                2.0 * r,
                Vec3::new(v, 0.0, 0.0),
                w,
            );
            add(
                &mut s,
                1,
                Vec3::new(2.0 * r * (1.0 + 1e-12), 0.0, 1.0),
                2.0 * r,
                Vec3::new(-v, 0.0, 0.0),
                w,
            );
            s.finalise().expect("valid");
            let out = run_impact(&mut s, dt);
            // sphere 0's contact point (at +R x̂) moves at −ωR ẑ, sphere 1's at +ωR ẑ:
            // friction pushes 0 along +ẑ and 1 along −ẑ, and slows both spins
            let j = mu * (1.0 + e) * 0.5 * m * 2.0 * v; // tangential impulse magnitude
            let name = format!("test 7 {} spin {spin}", mat.name);
            within(&format!("{name}: rebound"), out.vel[0].x, -e * v, 0.01);
            within(
                &format!("{name}: tangential velocity 0"),
                out.vel[0].z,
                j / m,
                0.01,
            );
            within(
                &format!("{name}: tangential velocity 1"),
                out.vel[1].z,
                -j / m,
                0.01,
            );
            within(
                &format!("{name}: spin 0"),
                out.omega[0].y,
                spin - 2.5 * j / (m * r),
                0.01,
            );
            within(
                &format!("{name}: spin 1"),
                out.omega[1].y,
                spin - 2.5 * j / (m * r),
                0.01,
            );
        }
    }
}

/// Test 8: a spinning sphere with tangential velocity on a plane (R 0.1 m,
/// 0.2 m/s, μ 0.4, e 0.5), spin against and with the motion, in gross sliding.
#[test]
fn test8_spinning_sliding_sphere_on_plane() {
    let (r, v_n, mu, e) = (0.1, 0.2, 0.4, 0.5);
    for (v_t, spin) in [(1.0, -4.0), (0.2, 8.0), (-1.0, -4.0)] {
        let out = sphere_on_plane(&AL_ALLOY, r, e, mu, v_t, v_n, spin, v_n);
        check_sliding(
            &format!("test 8 v_t {v_t} spin {spin}"),
            &out,
            r,
            e,
            mu,
            v_t,
            v_n,
            spin,
        );
    }
}
