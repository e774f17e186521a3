//! Unit tests of the force passes.

use super::*;
use crate::config::DictSource;
use crate::contact::laws::linear_spring_dashpot::{LinearSpringDashpot, LinearSpringDashpotCoeffs};
use crate::neighbour::CellGrid;

/// A frictional linear law of stiffness 1e3 N/m and restitution 0.5.
fn frictional_law(friction: Real) -> LinearSpringDashpot {
    let coefficients = LinearSpringDashpotCoeffs {
        stiffness: 1e3,
        restitution: 0.5,
        friction,
        tangential_stiffness: None,
        tangential_damping: 0.5,
    };
    LinearSpringDashpot::from_coeffs(&coefficients, "c", &DictSource::unnamed("test"))
        .expect("valid coefficients")
}

/// Every task of the pair pass's first round runs once on any number
/// of threads, and only those from `timed_from` on are timed.
#[test]
fn every_task_is_taken_once() {
    use std::sync::atomic::{AtomicUsize, Ordering::Relaxed};
    for threads in 1..=3 {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .expect("a pool");
        pool.install(|| {
            let runs: Vec<AtomicUsize> = (0..37).map(|_| AtomicUsize::new(0)).collect();
            let untimed = take_tasks(37, 37, |t| {
                runs[t].fetch_add(1, Relaxed);
            });
            assert!(
                runs.iter().all(|r| r.load(Relaxed) == 1),
                "{threads} threads"
            );
            assert_eq!(untimed.timed, Duration::ZERO);
            let pause = Duration::from_millis(3);
            let timed = take_tasks(5, 2, |t| {
                if t >= 2 {
                    std::thread::sleep(pause);
                }
            });
            assert!(timed.timed >= 3 * pause, "{timed:?} on {threads} threads");
            assert!(timed.busy >= 3 * pause, "{timed:?} on {threads} threads");
        });
    }
}

/// A round's waiting is the threads' time outside its tasks: on two
/// threads, with one task that sleeps and one that does not, the thread
/// with the short one waits for the other the whole sleep; on one
/// thread nothing waits.
#[test]
fn waiting_is_the_time_outside_the_tasks() {
    let pause = Duration::from_millis(20);
    for threads in [1, 2] {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .expect("a pool");
        pool.install(|| {
            let start = Instant::now();
            let times = take_tasks(2, 2, |t| {
                if t == 0 {
                    std::thread::sleep(pause);
                }
            });
            let round = start.elapsed();
            let waited = waiting(round, times.busy);
            assert!(times.busy >= pause, "{times:?}");
            if threads == 2 {
                assert!(waited >= pause / 2, "{waited:?} of {round:?} waited");
            } else {
                assert!(waited <= round - pause, "{waited:?} of {round:?} waited");
            }
        });
    }
}

/// The blocks are taken share by share in turn, each once.
#[test]
fn blocks_are_taken_share_by_share() {
    assert_eq!(block_order(4, 2), [0, 2, 1, 3]);
    assert_eq!(block_order(5, 2), [0, 2, 1, 3, 4]);
    assert_eq!(block_order(4, 1), [0, 1, 2, 3]);
    assert_eq!(block_order(3, 8), [0, 1, 2]);
    assert!(block_order(0, 2).is_empty());
    for n in 0..40 {
        for shares in 1..6 {
            let mut order = block_order(n, shares);
            order.sort_unstable();
            assert_eq!(order, (0..n).collect::<Vec<_>>());
        }
    }
}

/// A contact that ends leaves no spring behind: two spheres touch while
/// sliding (the spring stretches), part while still listed, and touch
/// again without sliding: the new contact has no tangential force, and
/// while apart no spring is kept for a restart.
#[test]
fn spring_ends_with_its_contact() {
    let law = frictional_law(0.5);
    let r = 1e-3;
    let mut p = ParticleStore::default();
    p.push(1, Vec3::zeros(), r, Vec3::zeros(), Vec3::zeros(), 2500.0);
    p.push(
        2,
        Vec3::new(1.9 * r, 0.0, 0.0),
        r,
        Vec3::zeros(),
        Vec3::zeros(),
        2500.0,
    );
    let mut list = PairList::new(0.5 * r);
    let mut grid = CellGrid::default();
    list.rebuild(&mut grid, &p.pos, &p.radius, &p.id);
    assert_eq!(list.pairs.len(), 1);
    let (mut deferred, mut waits) = (Vec::new(), PassWaits::default());
    let mut pass = |p: &mut ParticleStore, list: &mut PairList| {
        let step = PairStep {
            dt: 1e-5,
            gravity: Vec3::zeros(),
            owned: p.len(),
            tally: PairTally::Contacts,
            rolling_friction: 0.0,
            uniform: p.uniform_sizes(),
            deferred: &mut deferred,
            walls: None,
            close: &|_: &mut ParticleRun<'_>| 0.0,
            waits: &mut waits,
        };
        pair_forces(list, p, &law, step).0.contacts
    };
    // touching and sliding along y: a tangential force
    p.vel[1] = Vec3::new(0.0, 0.1, 0.0);
    for _ in 0..3 {
        assert_eq!(pass(&mut p, &mut list), 1);
    }
    assert!(p.force[0].y.abs() > 0.0);
    // apart, still listed: no contact, no spring kept
    p.pos[1].x = 2.2 * r;
    assert_eq!(pass(&mut p, &mut list), 0);
    assert!(list.history_by_ids(&p.id).is_empty());
    // together again without sliding: a normal force alone
    p.pos[1].x = 1.9 * r;
    p.vel[1] = Vec3::zeros();
    assert_eq!(pass(&mut p, &mut list), 1);
    assert!(p.force[0].x < 0.0);
    assert_eq!(p.force[0].y, 0.0, "{:?}", p.force[0]);
    assert_eq!(list.builds, 1);
}

/// The pass for particles all alike (no radius or mass read from the
/// arrays, the laws' size terms worked out once a batch) gives the very
/// forces and torques of the general pass, on a random packing with many
/// contacts, for both laws.
#[test]
fn alike_particles_give_the_same_bits() {
    use crate::contact::laws::hertz_mindlin::{HertzMindlin, HertzMindlinCoeffs};
    use crate::contact::laws::ContactSide;
    let hertz = HertzMindlinCoeffs {
        youngs_modulus: 1e7,
        poissons_ratio: 0.3,
        restitution: 0.7,
        friction: 0.3,
        wall_youngs_modulus: None,
        wall_poissons_ratio: None,
    };
    let hertz =
        HertzMindlin::from_coeffs(&hertz, ContactSide::Pair, "c", &DictSource::unnamed("test"))
            .expect("valid coefficients");
    let laws: [&dyn ContactLaw; 2] = [&frictional_law(0.3), &hertz];
    for law in laws {
        alike_and_general_agree(law);
    }
}

/// The check of [`alike_particles_give_the_same_bits`] with `law`.
fn alike_and_general_agree(law: &dyn ContactLaw) {
    let mut rng = crate::math::SplitMix64::new(11);
    let mut u = |s: Real| s * (2.0 * rng.next_unit() - 1.0);
    let r = 1e-3;
    let mut p = ParticleStore::default();
    for id in 0..3000 {
        let x = Vec3::new(u(0.02), u(0.02), u(0.02));
        let v = Vec3::new(u(0.1), u(0.1), u(0.1));
        p.push(id, x, r, v, Vec3::new(u(10.0), u(10.0), u(10.0)), 2500.0);
    }
    let alike = p.uniform_sizes();
    assert_eq!(alike, Some((r, p.mass[0])));
    let mut results = Vec::new();
    for uniform in [alike, None] {
        let mut p = p.clone();
        let mut list = PairList::new(0.1 * r);
        list.rebuild(&mut CellGrid::default(), &p.pos, &p.radius, &p.id);
        let (mut deferred, mut waits) = (Vec::new(), PassWaits::default());
        let mut contacts = 0;
        for _ in 0..3 {
            let step = PairStep {
                dt: 1e-5,
                gravity: Vec3::new(0.0, 0.0, -9.81),
                owned: p.len(),
                tally: PairTally::Contacts,
                rolling_friction: 0.0,
                uniform,
                deferred: &mut deferred,
                walls: None,
                close: &|_: &mut ParticleRun<'_>| 0.0,
                waits: &mut waits,
            };
            contacts = pair_forces(&mut list, &mut p, law, step).0.contacts;
        }
        assert!(contacts > 500, "{contacts} contacts");
        let bits = |v: &[Vec3]| -> Vec<u64> {
            v.iter()
                .flat_map(|x| x.iter().map(|c| c.to_bits()))
                .collect()
        };
        let springs: Vec<Vec3> = list.history.iter().map(|s| s.xi).collect();
        results.push((bits(&p.force), bits(&p.torque), bits(&springs)));
    }
    assert!(results[0] == results[1], "{}", law.name());
}

/// The Hertz–Mindlin law of the tests: E = 1e7 Pa, ν = 0.3, e = 0.7, μ = 0.3.
fn hertz_law() -> crate::contact::laws::hertz_mindlin::HertzMindlin {
    use crate::contact::laws::hertz_mindlin::{HertzMindlin, HertzMindlinCoeffs};
    use crate::contact::laws::ContactSide;
    let hertz = HertzMindlinCoeffs {
        youngs_modulus: 1e7,
        poissons_ratio: 0.3,
        restitution: 0.7,
        friction: 0.3,
        wall_youngs_modulus: None,
        wall_poissons_ratio: None,
    };
    HertzMindlin::from_coeffs(&hertz, ContactSide::Pair, "c", &DictSource::unnamed("test"))
        .expect("valid coefficients")
}

/// A dense random pack: 4000 spheres of radii 1 mm (or, with `spread`,
/// down to 1 - `spread` of it) at random places in a cube of 30 mm (a
/// solid fraction about 0.6: many contacts, some deep), with random
/// velocities and spins, and its pair list.
fn dense_pack(spread: Real) -> (ParticleStore, PairList) {
    let mut rng = crate::math::SplitMix64::new(23);
    let mut u = |s: Real| s * (2.0 * rng.next_unit() - 1.0);
    let r = 1e-3;
    let mut p = ParticleStore::default();
    for id in 0..4000 {
        let x = Vec3::new(u(0.015), u(0.015), u(0.015));
        let v = Vec3::new(u(0.1), u(0.1), u(0.1));
        let radius = r * (1.0 - spread * 0.5 * (1.0 + u(1.0)));
        p.push(
            id,
            x,
            radius,
            v,
            Vec3::new(u(10.0), u(10.0), u(10.0)),
            2500.0,
        );
    }
    let mut list = PairList::new(0.1 * r);
    list.rebuild(&mut CellGrid::default(), &p.pos, &p.radius, &p.id);
    (p, list)
}

/// One pair pass over `p` with `list`, gravity −9.81 m/s² along z, the
/// particles from `owned` on ghosts; its totals.
fn one_pass(
    law: &dyn ContactLaw,
    p: &mut ParticleStore,
    list: &mut PairList,
    owned: usize,
) -> PairTotals {
    let (mut deferred, mut waits) = (Vec::new(), PassWaits::default());
    let step = PairStep {
        dt: 1e-5,
        gravity: Vec3::new(0.0, 0.0, -9.81),
        owned,
        tally: PairTally::ContactsAndEnergy,
        rolling_friction: 0.0,
        uniform: p.uniform_sizes(),
        deferred: &mut deferred,
        walls: None,
        close: &|_: &mut ParticleRun<'_>| 0.0,
        waits: &mut waits,
    };
    pair_forces(list, p, law, step).0
}

/// Each touching pair of `list`'s force and torque arm on its first
/// particle, computed alone in a batch of one (the lanes' arithmetic is the
/// same for any lane), new contacts all (no springs carried), with the
/// pair's indices.
fn pair_forces_one_by_one(
    law: &dyn ContactLaw,
    p: &ParticleStore,
    list: &PairList,
) -> Vec<(usize, usize, Vec3, Vec3)> {
    let mut out = Vec::new();
    for &[a, b] in &list.pairs {
        let (a, b) = (a as usize, b as usize);
        let d = p.pos[a] - p.pos[b];
        let reach = p.radius[a] + p.radius[b];
        if d.norm_squared() >= reach * reach {
            continue;
        }
        let mut batch = ContactBatch::default();
        batch::set(&mut batch.d, 0, &d);
        batch.radius_a[0] = p.radius[a];
        batch.radius_b[0] = p.radius[b];
        batch.mass_a[0] = p.mass[a];
        batch.mass_b[0] = p.mass[b];
        batch::set(&mut batch.dv, 0, &(p.vel[a] - p.vel[b]));
        batch::set(&mut batch.omega_a, 0, &p.omega[a]);
        batch::set(&mut batch.omega_b, 0, &p.omega[b]);
        batch.len = 1;
        batch.kinematics(law.uses_effective_radius());
        law.batch_force(&mut batch, 1e-5, false);
        batch.arms();
        out.push((a, b, batch::get(&batch.force, 0), batch::get(&batch.arm, 0)));
    }
    out
}

/// The exact (fixed-point) sums of a dense pack's pair forces and torques
/// agree with the plain f64 sums, pair by pair in the list's order, to
/// round-off: within 1e-12 of the sum of the magnitudes of each particle's
/// contributions, for both laws, one size and many.
#[test]
fn exact_sums_agree_with_f64_sums() {
    let (linear, hertz) = (frictional_law(0.3), hertz_law());
    let laws: [&dyn ContactLaw; 2] = [&linear, &hertz];
    for law in laws {
        for spread in [0.0, 0.4] {
            let (mut p, mut list) = dense_pack(spread);
            let contributions = pair_forces_one_by_one(law, &p, &list);
            let n = p.len();
            let gravity = Vec3::new(0.0, 0.0, -9.81);
            let (mut force, mut arm) = (vec![Vec3::zeros(); n], vec![Vec3::zeros(); n]);
            let mut scale = vec![0.0; n];
            for (i, m) in p.mass.iter().enumerate() {
                force[i] = gravity * *m;
                scale[i] = (gravity * *m).norm();
            }
            for &(a, b, f, t) in &contributions {
                force[a] += f;
                force[b] -= f;
                arm[a] += t;
                arm[b] += t;
                scale[a] += f.norm() + t.norm();
                scale[b] += f.norm() + t.norm();
            }
            let totals = one_pass(law, &mut p, &mut list, n);
            assert_eq!(totals.contacts, contributions.len());
            assert!(totals.contacts > 2000, "{} contacts", totals.contacts);
            let (mut worst, mut differ) = (0.0, 0);
            for i in 0..n {
                let torque = arm[i] * -p.radius[i];
                let force_error = (p.force[i] - force[i]).amax();
                let torque_error = (p.torque[i] - torque).amax() / p.radius[i];
                let error = force_error.max(torque_error) / scale[i];
                worst = Real::max(worst, error);
                differ += usize::from(p.force[i] != force[i]);
            }
            assert!(worst < 1e-12, "{}, spread {spread}: {worst:e}", law.name());
            // (the sums are not the f64 sums: the test compares)
            assert!(differ > 0, "{}, spread {spread}", law.name());
        }
    }
}

/// With the particles from `owned` on ghosts: the owned particles' forces
/// and torques are the very bits of the pass without ghosts, a pair of two
/// ghosts gives no force, and the totals count the pairs whose first
/// particle is owned.
#[test]
fn ghost_pairs_are_skipped_or_not_counted() {
    let law = frictional_law(0.3);
    let (p, list) = dense_pack(0.0);
    let n = p.len();
    let owned = n / 2;
    let contributions = pair_forces_one_by_one(&law, &p, &list);
    let (mut all, mut all_list) = (p.clone(), list.clone());
    let everyone = one_pass(&law, &mut all, &mut all_list, n);
    let (mut some, mut some_list) = (p.clone(), list.clone());
    let counted = one_pass(&law, &mut some, &mut some_list, owned);
    assert_eq!(all.force[..owned], some.force[..owned]);
    assert_eq!(all.torque[..owned], some.torque[..owned]);
    let first_owned = contributions.iter().filter(|c| c.0 < owned).count();
    assert!(first_owned < everyone.contacts);
    assert_eq!(counted.contacts, first_owned);
    assert!(counted.energy < everyone.energy && counted.overlap_sum < everyone.overlap_sum);
    // a ghost touching ghosts alone feels gravity alone
    let mut touches_owned = vec![false; n];
    let mut touches = vec![false; n];
    for &(a, b, _, _) in &contributions {
        touches[a] = true;
        touches[b] = true;
        touches_owned[a] |= b < owned;
        touches_owned[b] |= a < owned;
    }
    let lonely: Vec<usize> = (owned..n)
        .filter(|&i| touches[i] && !touches_owned[i])
        .collect();
    assert!(lonely.len() > 100, "{} ghosts among ghosts", lonely.len());
    for i in lonely {
        assert_eq!(some.force[i], Vec3::new(0.0, 0.0, -9.81) * p.mass[i]);
        assert_eq!(some.torque[i], Vec3::zeros());
        assert_ne!(all.force[i], some.force[i]);
    }
}

/// A pair force out of the sums' range (here not finite: a NaN velocity)
/// makes the force and torque of both its particles NaN, and no other's:
/// the scene then stops on their non-finite positions.
#[test]
fn a_force_out_of_range_makes_its_particles_nan() {
    let law = frictional_law(0.3);
    let r = 1e-3;
    let mut p = ParticleStore::default();
    for (id, x) in [(1, 0.0), (2, 1.9), (3, 10.0), (4, 20.0), (5, 21.9)] {
        let pos = Vec3::new(x * r, 0.0, 0.0);
        p.push(id, pos, r, Vec3::zeros(), Vec3::zeros(), 2500.0);
    }
    p.vel[1].y = Real::NAN;
    let mut list = PairList::new(0.5 * r);
    list.rebuild(&mut CellGrid::default(), &p.pos, &p.radius, &p.id);
    let n = p.len();
    assert_eq!(one_pass(&law, &mut p, &mut list, n).contacts, 2);
    for i in 0..n {
        let nan = p.force[i]
            .iter()
            .chain(p.torque[i].iter())
            .all(|c| c.is_nan());
        let finite = p.force[i]
            .iter()
            .chain(p.torque[i].iter())
            .all(|c| c.is_finite());
        assert!(if i < 2 { nan } else { finite }, "{i}: {:?}", p.force[i]);
    }
    assert!(p.force[3].x < 0.0 && p.force[4].x > 0.0);
}
