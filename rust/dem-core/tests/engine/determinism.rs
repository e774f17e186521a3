//! Results are bitwise identical for one and two threads, and from run to run.

use crate::common::*;
use dem_core::math::Vec3;

/// 3000 frictional spheres poured into a box for 2000 steps, with
/// `threads`, of one size or (`spread` > 0) of sizes down to 1 - `spread`
/// of it: the pair pass reads the sizes from the arrays only then.
fn settle(threads: usize, spread: f64) -> (Vec<i64>, Vec<Vec3>, Vec<Vec3>, Vec<Vec3>) {
    let mut settings = linear_settings(1.0e4, 0.5, 0.05);
    settings["solution"]["threads"] = threads.into();
    settings["collision"]["linearSpringDashpotCoeffs"]["friction"] = 0.5.into();
    settings["walls"]["linearSpringDashpotCoeffs"]["friction"] = 0.3.into();
    let mut s = boxed_scene(&settings, 0.04, 0.2);
    add_sized_gas(&mut s, 3000, 0.0025, spread, 0.04, 0.3, 21);
    s.set_gravity(Vec3::new(0.0, 0.0, -9.81));
    s.finalise().expect("valid scene");
    let mut most = 0;
    for _ in 0..200 {
        s.evolve(50.0 * s.time_step()).expect("runs");
        most = most.max(s.stats().pair_contacts);
    }
    assert!(most > 10, "the test must have contacts (spread {spread})");
    let p = &s.particles;
    (p.id.clone(), p.pos.clone(), p.vel.clone(), p.omega.clone())
}

/// Also on three threads, which share the four blocks unevenly (one, one
/// and two) and take the wall tasks in yet other orders.
#[test]
fn one_and_two_threads_agree_bitwise() {
    for spread in [0.0, 0.3] {
        let one = settle(1, spread);
        let two = settle(2, spread);
        let again = settle(2, spread);
        let three = settle(3, spread);
        assert_eq!(one, two, "1 vs 2 threads, spread {spread}");
        assert_eq!(two, again, "run to run, spread {spread}");
        assert_eq!(one, three, "1 vs 3 threads, spread {spread}");
    }
}
