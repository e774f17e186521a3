//! Energy balances of whole scenes.

use crate::common::*;

/// An elastic, frictionless gas of spheres in a box conserves energy, with
/// an error of second order in the time step.
#[test]
fn elastic_box_conserves_energy_to_second_order() {
    let mut drift = Vec::new();
    for fraction in [0.04, 0.02] {
        let mut s = boxed_scene(&linear_settings(1.0e3, 1.0, fraction), 0.02, 0.02);
        add_gas(&mut s, 200, 0.002, 0.02, 0.5, 11);
        s.set_energy_tracking(true);
        s.finalise().expect("valid scene");
        let e0 = total_energy(&s);
        let mut worst: f64 = 0.0;
        for _ in 0..200 {
            s.evolve(5e-4).expect("runs");
            worst = worst.max((total_energy(&s) - e0).abs() / e0);
        }
        assert!(s.stats().pair_contacts + s.stats().wall_contacts > 0 || worst > 0.0);
        drift.push(worst);
    }
    println!(
        "relative energy error: {:.3e} (dt), {:.3e} (dt/2)",
        drift[0], drift[1]
    );
    assert!(drift[0] < 1e-2, "energy error {}", drift[0]);
    let order = (drift[0] / drift[1]).log2();
    assert!(order > 1.7, "order of convergence {order}");
}

/// With restitution below one, the total energy (kinetic + elastic +
/// gravitational) of a settling bed never rises by more than the integrator's
/// error: dissipation only.
#[test]
fn damped_settling_only_dissipates() {
    let mut s = boxed_scene(&linear_settings(1.0e4, 0.5, 0.05), 0.02, 0.06);
    add_gas(&mut s, 400, 0.0025, 0.02, 0.2, 5);
    s.set_gravity(dem_core::math::Vec3::new(0.0, 0.0, -9.81));
    s.set_energy_tracking(true);
    s.finalise().expect("valid scene");
    let e0 = total_energy(&s);
    let mut previous = e0;
    let mut worst_rise: f64 = 0.0;
    for _ in 0..400 {
        s.evolve(1e-3).expect("runs");
        let e = total_energy(&s);
        worst_rise = worst_rise.max(e - previous);
        previous = e;
    }
    let ke = s.particles.kinetic_energy();
    println!("largest rise {worst_rise:.3e} J of {e0:.3e} J; final kinetic {ke:.3e} J");
    assert!(
        worst_rise < 1e-4 * e0.abs(),
        "energy rose by {worst_rise} J"
    );
}
