//! A decomposed run, each rank a thread: the ranks own the particles of
//! slabs of the box, exchange ghosts through channels at every step and hand
//! a particle that crossed into another slab to that slab's rank, springs and
//! all, as the flow solver does after its tracking. The union of the ranks'
//! particles must follow the same motion as one scene with them all.

use crate::common::*;
use dem_core::math::{Real, Vec3};
use dem_core::{Scene, Transport};
use std::sync::mpsc::{channel, Receiver, Sender};

/// One rank's end of a set of channels between every two ranks.
struct ChannelTransport {
    rank: usize,
    to: Vec<Sender<Vec<Real>>>,
    from: Vec<Receiver<Vec<Real>>>,
}

/// The transports of `ranks` ranks, one each.
fn transports(ranks: usize) -> Vec<ChannelTransport> {
    let mut senders: Vec<Vec<Option<Sender<Vec<Real>>>>> = vec![];
    let mut receivers: Vec<Vec<Option<Receiver<Vec<Real>>>>> = vec![];
    for _ in 0..ranks {
        senders.push((0..ranks).map(|_| None).collect());
        receivers.push((0..ranks).map(|_| None).collect());
    }
    for (q, row) in senders.iter_mut().enumerate() {
        for (r, slot) in row.iter_mut().enumerate() {
            // (q sends to r)
            let (tx, rx) = channel();
            *slot = Some(tx);
            receivers[r][q] = Some(rx);
        }
    }
    senders
        .into_iter()
        .zip(receivers)
        .enumerate()
        .map(|(rank, (to, from))| ChannelTransport {
            rank,
            to: to.into_iter().map(Option::unwrap).collect(),
            from: from.into_iter().map(Option::unwrap).collect(),
        })
        .collect()
}

impl ChannelTransport {
    fn all(&mut self, x: Real) -> Vec<Real> {
        let n = self.to.len();
        self.exchange(&vec![vec![x]; n])
            .into_iter()
            .enumerate()
            .map(|(q, v)| if q == self.rank { x } else { v[0] })
            .collect()
    }
}

impl Transport for ChannelTransport {
    fn rank(&self) -> usize {
        self.rank
    }
    fn ranks(&self) -> usize {
        self.to.len()
    }
    fn min(&mut self, local: Real) -> Real {
        self.all(local).into_iter().fold(Real::INFINITY, Real::min)
    }
    fn max(&mut self, local: Real) -> Real {
        self.all(local)
            .into_iter()
            .fold(Real::NEG_INFINITY, Real::max)
    }
    fn exchange(&mut self, send: &[Vec<Real>]) -> Vec<Vec<Real>> {
        for (q, tx) in self.to.iter().enumerate() {
            if q != self.rank {
                tx.send(send[q].clone()).expect("rank alive");
            }
        }
        (0..self.to.len())
            .map(|q| {
                if q == self.rank {
                    Vec::new()
                } else {
                    self.from[q].recv().expect("rank alive")
                }
            })
            .collect()
    }
}

const L: Real = 0.03;
const STEPS_PER_CALL: Real = 100.0;

/// The particle state sorted by id: ids, centres, velocities, spins.
type State = Vec<(i64, Vec3, Vec3, Vec3)>;

/// 1200 frictional spheres of sizes 0.7..1 d poured into a box: the scene
/// before finalise, the same for every rank.
fn poured(threads: usize) -> Scene {
    let mut settings = linear_settings(1.0e4, 0.5, 0.05);
    settings["solution"]["threads"] = threads.into();
    settings["collision"]["linearSpringDashpotCoeffs"]["friction"] = 0.5.into();
    settings["walls"]["linearSpringDashpotCoeffs"]["friction"] = 0.3.into();
    let mut s = boxed_scene(&settings, L, 0.1);
    add_sized_gas(&mut s, 1200, 0.0025, 0.3, L, 0.3, 7);
    s.set_gravity(Vec3::new(0.0, 0.0, -9.81));
    s
}

fn state(s: &Scene) -> State {
    let p = &s.particles;
    let mut v: State = (0..p.id.len())
        .map(|i| (p.id[i], p.pos[i], p.vel[i], p.omega[i]))
        .collect();
    v.sort_by_key(|x| x.0);
    v
}

/// The rank of the slab of x, of `ranks` slabs across the box.
fn slab(x: &Vec3, ranks: usize) -> usize {
    ((x.x / L * ranks as Real).floor().max(0.0) as usize).min(ranks - 1)
}

fn serial(calls: usize, threads: usize) -> Vec<State> {
    let mut s = poured(threads);
    s.finalise().expect("valid scene");
    let mut out = vec![];
    for _ in 0..calls {
        s.evolve(STEPS_PER_CALL * s.time_step()).expect("runs");
        out.push(state(&s));
    }
    out
}

/// The run on `ranks` ranks (threads), particles handed over after every
/// call; returns the union of the ranks' particles and the particles that
/// changed rank.
fn decomposed(ranks: usize, calls: usize, threads: usize) -> (Vec<State>, usize) {
    let handles: Vec<_> = transports(ranks)
        .into_iter()
        .map(|mut t| {
            std::thread::spawn(move || {
                let me = t.rank;
                let mut s = poured(threads);
                let others: Vec<i64> = (0..s.particles.id.len())
                    .filter(|&i| slab(&s.particles.pos[i], ranks) != me)
                    .map(|i| s.particles.id[i])
                    .collect();
                s.remove_ids(&others);
                s.finalise_decomposed(&mut t).expect("valid scene");
                let mut moved = 0;
                let mut out = vec![];
                for _ in 0..calls {
                    let dt = s.time_step();
                    s.evolve_decomposed(STEPS_PER_CALL * dt, &mut t)
                        .expect("runs");
                    // the particles now in another slab go to its rank
                    let p = &s.particles;
                    let leaving: Vec<i64> = (0..p.id.len())
                        .filter(|&i| slab(&p.pos[i], ranks) != me)
                        .map(|i| p.id[i])
                        .collect();
                    let packed = s.pack_particles(&leaving);
                    let received = t.exchange(&vec![packed; ranks]);
                    s.hand_over_ids(&leaving);
                    for r in &received {
                        let ids = arriving(r, me, ranks);
                        moved += s.unpack_particles(r, &ids).len();
                    }
                    out.push(state(&s));
                }
                (out, moved)
            })
        })
        .collect();
    let mut all: Vec<State> = vec![State::new(); calls];
    let mut moved = 0;
    for h in handles {
        let (parts, m) = h.join().expect("rank ran");
        for (a, part) in all.iter_mut().zip(parts) {
            a.extend(part);
        }
        moved += m;
    }
    for a in &mut all {
        a.sort_by_key(|x| x.0);
    }
    (all, moved)
}

/// The ids of the packed particles of `records` that lie in the slab of `me`.
fn arriving(records: &[Real], me: usize, ranks: usize) -> Vec<i64> {
    Scene::packed_particles(records)
        .into_iter()
        .filter(|(_, x)| slab(x, ranks) == me)
        .map(|(id, _)| id)
        .collect()
}

fn largest_difference(a: &State, b: &State) -> Real {
    assert_eq!(a.len(), b.len(), "as many particles");
    a.iter()
        .zip(b)
        .map(|(x, y)| {
            assert_eq!(x.0, y.0, "the same ids");
            (x.1 - y.1).norm()
        })
        .fold(0.0, Real::max)
}

/// 300 calls of 100 steps: the spheres fall, pile up across the slabs'
/// boundaries and change rank; the ranks' union (centres, velocities, spins)
/// is the serial run's, bit for bit, after every call.
#[test]
fn two_and_three_ranks_follow_the_serial_run() {
    let calls = 300;
    let reference = serial(calls, 1);
    for ranks in [2, 3] {
        let (run, moved) = decomposed(ranks, calls, 1);
        let diffs: Vec<Real> = reference
            .iter()
            .zip(&run)
            .map(|(a, b)| largest_difference(a, b))
            .collect();
        let diff = diffs.iter().copied().fold(0.0, Real::max);
        let first = diffs.iter().position(|&d| d > 0.0);
        eprintln!(
            "{ranks} ranks: {moved} hand-overs, largest distance from serial {diff:e} m, first at call {first:?}"
        );
        assert_eq!(first, None, "{ranks} ranks: {diff:e} m from the serial run");
        // (velocities and spins too, after every call)
        let same = reference.iter().zip(&run).all(|(a, b)| a == b);
        assert!(
            same,
            "{ranks} ranks: a velocity or spin differs from the serial run"
        );
        assert!(moved > 20, "particles must change rank ({moved})");
    }
}
