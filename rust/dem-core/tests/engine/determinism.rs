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

/// The state of a scene by id: ids, and the bits of each centre, velocity
/// and spin, sorted by id.
type StateBits = (Vec<i64>, Vec<[u64; 9]>);

/// The state of `s` sorted by id, as bits.
fn state_by_id(s: &dem_core::Scene) -> StateBits {
    let p = &s.particles;
    let mut order: Vec<usize> = (0..p.len()).collect();
    order.sort_by_key(|&i| p.id[i]);
    let bits = order
        .iter()
        .map(|&i| {
            let mut b = [0; 9];
            let all = p.pos[i]
                .iter()
                .chain(p.vel[i].iter())
                .chain(p.omega[i].iter());
            for (b, x) in b.iter_mut().zip(all) {
                *b = x.to_bits();
            }
            b
        })
        .collect();
    (order.iter().map(|&i| p.id[i]).collect(), bits)
}

/// 1500 spheres on a lattice of spacing 1.1 d with random velocities up to
/// 0.5 m/s (the same from `seed`), added to a box in the order `order` (a
/// permutation of 0..1500: the same ids, places, sizes and velocities), and
/// poured for 3000 steps with walls and gravity, with the linear law or
/// Hertz–Mindlin (`hertz`), sizes down to 1 - `spread` of the largest, and
/// rolling friction; the state sorted by id, and the most pair contacts.
fn pour(hertz: bool, spread: f64, threads: usize, order: &[usize]) -> (StateBits, usize) {
    let (d, l) = (0.0025, 0.04);
    let mut settings = if hertz {
        hertz_settings(1e7, 0.3, 2500.0, 0.6, 0.4, 5e-6, 1.0)
    } else {
        linear_settings(1.0e4, 0.5, 0.05)
    };
    settings["solution"]["threads"] = threads.into();
    settings["collision"]["rollingFriction"] = 0.1.into();
    if !hertz {
        settings["collision"]["linearSpringDashpotCoeffs"]["friction"] = 0.5.into();
        settings["walls"]["linearSpringDashpotCoeffs"]["friction"] = 0.3.into();
    }
    let mut rng = dem_core::math::SplitMix64::new(33);
    let mut u = || rng.next_unit() - 0.5;
    let per_row = (l / (1.02 * d)) as usize;
    let drawn: Vec<(Vec3, f64, Vec3)> = (0..order.len())
        .map(|i| {
            let (a, b, c) = (
                i % per_row,
                (i / per_row) % per_row,
                i / (per_row * per_row),
            );
            let place = Vec3::new(a as f64, b as f64, c as f64) * 1.02 * d;
            let pos = place + Vec3::repeat(0.51 * d) + Vec3::new(u(), u(), u()) * 0.01 * d;
            let size = d * (1.0 - spread * (u() + 0.5));
            (pos, size, Vec3::new(u(), u(), u()))
        })
        .collect();
    let mut s = boxed_scene(&settings, l, 0.2);
    for &i in order {
        let (pos, size, vel) = drawn[i];
        add(&mut s, i as i64, pos, size, vel, Vec3::zeros());
    }
    s.set_gravity(Vec3::new(0.0, 0.0, -9.81));
    s.finalise().expect("valid scene");
    let mut most = 0;
    for _ in 0..60 {
        s.evolve(50.0 * s.time_step()).expect("runs");
        most = most.max(s.stats().pair_contacts);
    }
    (state_by_id(&s), most)
}

/// The particles given in another order (the same ids, places, sizes and
/// velocities: a shuffled input file, as a rank holds its own and its
/// ghosts in an order of its own) give bitwise the same state after 3000
/// steps with contacts and walls, for both laws, one and several sizes,
/// one and two threads: each particle's pair forces are summed exactly.
#[test]
fn shuffled_particles_give_the_same_bits() {
    let n = 1500;
    let in_order: Vec<usize> = (0..n).collect();
    let mut rng = dem_core::math::SplitMix64::new(77);
    let mut shuffled = in_order.clone();
    for k in (1..n).rev() {
        let j = (rng.next_unit() * (k + 1) as f64) as usize;
        shuffled.swap(k, j.min(k));
    }
    let reversed: Vec<usize> = in_order.iter().rev().copied().collect();
    for hertz in [false, true] {
        for spread in [0.0, 0.3] {
            let (reference, most) = pour(hertz, spread, 1, &in_order);
            assert!(
                most > 50,
                "{most} contacts (hertz {hertz}, spread {spread})"
            );
            for (threads, order) in [(1, &shuffled), (2, &shuffled), (2, &reversed)] {
                let (state, _) = pour(hertz, spread, threads, order);
                assert!(
                    state == reference,
                    "hertz {hertz}, spread {spread}, {threads} threads: {} of {n} particles differ",
                    state
                        .1
                        .iter()
                        .zip(&reference.1)
                        .filter(|(a, b)| a != b)
                        .count()
                );
            }
        }
    }
}
