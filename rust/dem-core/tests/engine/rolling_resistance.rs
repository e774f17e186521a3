//! Rolling resistance between two particles (the wall case is in rigid_walls.rs).

use crate::common::{add, boxed_scene, linear_settings, sphere_mass};
use dem_core::math::Vec3;

/// Two frictionless, elastic spheres start pressed together (overlap δ0, at
/// rest) and spinning against each other about an axis across the contact.
/// The spring pushes them apart with the impulse J = δ0 √(k m*), and the
/// rolling torque μ_r R_r F_n, with R_r = r/2, takes 2 μ_r R_r J / I off
/// their relative spin. The torques are equal and opposite: the sum of the
/// spins does not change.
#[test]
fn rolling_friction_between_two_spheres_takes_the_impulse_off_their_spin() {
    let (k, r, delta0, mu_r, w0) = (1.0e4, 0.002, 2.0e-5, 0.1, 50.0);
    let mut st = linear_settings(k, 1.0, 0.005);
    st["collision"]["rollingFriction"] = mu_r.into();
    let mut s = boxed_scene(&st, 0.1, 0.1);
    s.set_gravity(Vec3::zeros());
    let c = Vec3::new(0.05, 0.05, 0.05);
    let half = Vec3::new(r - 0.5 * delta0, 0.0, 0.0);
    add(
        &mut s,
        0,
        c - half,
        2.0 * r,
        Vec3::zeros(),
        Vec3::new(0.0, w0, 0.0),
    );
    add(
        &mut s,
        1,
        c + half,
        2.0 * r,
        Vec3::zeros(),
        Vec3::new(0.0, -w0, 0.0),
    );
    s.finalise().expect("valid");
    for _ in 0..20 {
        s.evolve(1e-5).expect("runs");
    }
    let p = &s.particles;
    assert!((p.pos[1] - p.pos[0]).norm() > 2.0 * r, "still touching");
    let m = sphere_mass(r, 2500.0);
    let inertia = 0.4 * m * r * r;
    let impulse = delta0 * (k * 0.5 * m).sqrt();
    let expected = 2.0 * w0 - 2.0 * mu_r * 0.5 * r * impulse / inertia;
    let (wa, wb) = (p.omega[0], p.omega[1]);
    let relative = (wa - wb).y;
    println!(
        "relative spin {relative:.6} rad/s, expected {expected:.6}; sum {:.2e}",
        (wa + wb).norm()
    );
    assert!(
        (relative - expected).abs() < 1e-3 * (2.0 * w0 - expected),
        "{relative}"
    );
    assert!((wa + wb).norm() < 1e-9 * w0, "sum of spins {:?}", wa + wb);
}
