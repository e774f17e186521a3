//! A decomposed run: each rank advances the particles whose host cells lie in
//! its part of the mesh (its owned particles) beside copies of the other
//! ranks' particles within reach of them (ghosts). The flow solver moves the
//! data ([`Transport`], MPI through OpenFOAM's Pstream); the engine decides
//! what goes where.
//!
//! The ghosts are chosen at each build of the pair list, as LAMMPS's
//! `borders` does: a rank receives every particle of another rank that lies
//! closer to the box of its owned particles than the two largest radii plus
//! the skin, so every pair the serial list would hold has both particles on
//! each rank that owns one of them. Between builds only the ghosts' motion is
//! sent, to the ranks that hold them. Every rank rebuilds when a particle of
//! any rank has moved half a skin (one logical reduction per step), so the
//! lists stay valid together. Ghosts follow the owned particles in the store
//! during a run of steps and are dropped at its end, so everything outside a
//! run of steps sees the owned particles only.
//!
//! A particle that changes rank (the flow solver's tracking moves it into
//! another rank's cell) is packed with its springs, by partner id, and its
//! wall springs, and unpacked by the rank that received its parcel.

use super::{PairSpring, Scene};
use crate::math::{Real, Vec3};

/// The exchange between the ranks of a decomposed run. It is called from
/// the thread that called [`Scene::finalise_decomposed`] only (that thread
/// is one of the scene's DEM threads then), as MPI wants.
pub trait Transport: Send {
    /// This rank's number, from 0.
    fn rank(&self) -> usize;
    /// Number of ranks.
    fn ranks(&self) -> usize;
    /// Whether `local` holds on any rank.
    fn any(&mut self, local: bool) -> bool;
    /// The smallest of `local` over the ranks.
    fn min(&mut self, local: Real) -> Real;
    /// The largest of `local` over the ranks.
    fn max(&mut self, local: Real) -> Real;
    /// Send `send[q]` to each rank q (nothing when empty; this rank's own is
    /// ignored); returns what each rank sent this one (empty from those that
    /// sent nothing).
    fn exchange(&mut self, send: &[Vec<Real>]) -> Vec<Vec<Real>>;
}

/// The transport of `halo` lent for one call (the trait object's lifetime
/// shortened with the loan's, which `Option::as_deref_mut` cannot do).
pub(super) fn lend<'a>(halo: &'a mut Option<&mut dyn Transport>) -> Option<&'a mut dyn Transport> {
    match halo {
        Some(t) => Some(&mut **t),
        None => None,
    }
}

/// Values in a ghost record: id, centre, velocity, angular velocity, radius.
const GHOST_RECORD: usize = 11;
/// Values in a ghost's motion between builds: centre, velocity, angular velocity.
const MOTION_RECORD: usize = 9;
/// Values of a particle handed to another rank before its springs: a ghost
/// record, then the force and torque of the last pass (the next run of
/// steps opens with a half kick by them).
const PACKED_RECORD: usize = GHOST_RECORD + 6;

/// Which particles a rank shares with the others between builds.
#[derive(Clone, Debug, Default)]
pub(super) struct Halo {
    /// The owned particles sent to each rank as ghosts, by index.
    send: Vec<Vec<u32>>,
    /// Ghosts received from each rank, in rank order, after the owned ones.
    received: Vec<usize>,
    /// Whether the owned particles changed (arrived, left, removed) since
    /// the last build: they are then put in cell order and listed afresh.
    pub(super) owned_changed: bool,
    /// The largest radius of all ranks [m] (set by finalise).
    pub(super) max_radius: Real,
    /// What went out and came in: see [`HaloCounts`].
    pub(super) counts: HaloCounts,
}

/// Traffic of a rank's halo since the counts were last read.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct HaloCounts {
    /// Ghosts held at the last step.
    pub ghosts: usize,
    /// Messages sent (one per rank and exchange with data for it).
    pub messages: u64,
    /// Bytes sent.
    pub bytes: u64,
    /// Steps counted.
    pub steps: u64,
}

impl Halo {
    /// Number of ghosts held.
    pub(super) fn ghosts(&self) -> usize {
        self.received.iter().sum()
    }

    fn count_sent(&mut self, send: &[Vec<Real>], me: usize) {
        for (q, s) in send.iter().enumerate() {
            if q != me && !s.is_empty() {
                self.counts.messages += 1;
                self.counts.bytes += (s.len() * std::mem::size_of::<Real>()) as u64;
            }
        }
    }
}

/// Squared distance from `x` to the box `[lo, hi]` [m²].
fn box_distance2(x: &Vec3, lo: &Vec3, hi: &Vec3) -> Real {
    (0..3)
        .map(|k| {
            let d = (lo[k] - x[k]).max(x[k] - hi[k]).max(0.0);
            d * d
        })
        .sum()
}

impl Scene {
    /// Owned particles: those of the store before the ghosts.
    pub(super) fn owned(&self) -> usize {
        self.particles.len() - self.halo.ghosts()
    }

    /// The largest radius of every particle of the run [m]: all ranks' in a
    /// decomposed run, so that the skin and the reach agree among ranks.
    pub(super) fn run_max_radius(&self) -> Real {
        if self.decomposed {
            self.halo.max_radius
        } else {
            self.particles.max_radius()
        }
    }

    /// Drop the ghosts, keeping the pairs' springs by id.
    pub(super) fn drop_ghosts(&mut self) {
        if self.halo.ghosts() == 0 {
            return;
        }
        self.pairs.detach(&self.particles.id);
        let owned = self.owned();
        self.particles.truncate(owned);
        self.halo.received.clear();
        for s in &mut self.halo.send {
            s.clear();
        }
    }

    /// The largest squared displacement of an owned particle since the pair
    /// list was built [m²] (the ghosts' own rank measures theirs).
    pub(super) fn owned_moved(&self) -> Real {
        let Some(reference) = self.pairs.reference() else {
            return 0.0;
        };
        let p = &self.particles;
        (0..self.owned().min(reference.len()))
            .map(|i| (p.pos[i] - reference[i]).norm_squared())
            .fold(0.0, Real::max)
    }

    /// Choose and receive the ghosts anew (the store holds the owned
    /// particles only): every owned particle closer to another rank's box of
    /// owned particles than its radius plus that rank's largest radius plus
    /// the skin goes to that rank.
    pub(super) fn receive_ghosts(&mut self, t: &mut dyn Transport) {
        debug_assert_eq!(self.halo.ghosts(), 0);
        let (me, ranks) = (t.rank(), t.ranks());
        let p = &self.particles;
        let n = p.len();
        // this rank's box of owned particles and its largest radius, to all
        let mut lo = Vec3::repeat(Real::INFINITY);
        let mut hi = Vec3::repeat(Real::NEG_INFINITY);
        for x in &p.pos {
            lo = lo.inf(x);
            hi = hi.sup(x);
        }
        let mine = vec![lo.x, lo.y, lo.z, hi.x, hi.y, hi.z, p.max_radius()];
        let boxes = t.exchange(&vec![mine; ranks]);
        let skin = self.pairs.skin();
        self.halo.send.resize_with(ranks, Vec::new);
        let mut records: Vec<Vec<Real>> = vec![Vec::new(); ranks];
        for (q, b) in boxes.iter().enumerate() {
            self.halo.send[q].clear();
            if q == me || b.len() != 7 || n == 0 {
                continue;
            }
            let (blo, bhi) = (Vec3::new(b[0], b[1], b[2]), Vec3::new(b[3], b[4], b[5]));
            if !(blo.x <= bhi.x) {
                continue; // (a rank without particles needs no ghosts)
            }
            let list = &mut self.halo.send[q];
            for i in 0..n {
                let reach = p.radius[i] + b[6] + skin;
                if box_distance2(&p.pos[i], &blo, &bhi) < reach * reach {
                    list.push(i as u32);
                }
            }
            let out = &mut records[q];
            out.reserve(list.len() * GHOST_RECORD);
            for &i in list.iter() {
                let i = i as usize;
                out.push(p.id[i] as Real);
                out.extend(p.pos[i].iter().chain(&p.vel[i]).chain(&p.omega[i]));
                out.push(p.radius[i]);
            }
        }
        self.halo.count_sent(&records, me);
        let received = t.exchange(&records);
        let density = self.settings.particles.density;
        self.halo.received = vec![0; ranks];
        for (q, r) in received.iter().enumerate() {
            if q == me {
                continue;
            }
            for g in r.chunks_exact(GHOST_RECORD) {
                let at = |k: usize| Vec3::new(g[k], g[k + 1], g[k + 2]);
                self.particles
                    .push(g[0] as i64, at(1), g[10], at(4), at(7), density);
            }
            self.halo.received[q] = r.len() / GHOST_RECORD;
        }
        self.halo.counts.ghosts = self.halo.ghosts();
    }

    /// Send the ghosts' motion to the ranks that hold them and take in that
    /// of this rank's ghosts (between builds).
    pub(super) fn forward_ghosts(&mut self, t: &mut dyn Transport) {
        let me = t.rank();
        let p = &self.particles;
        let records: Vec<Vec<Real>> = self
            .halo
            .send
            .iter()
            .map(|list| {
                let mut out = Vec::with_capacity(list.len() * MOTION_RECORD);
                for &i in list {
                    let i = i as usize;
                    out.extend(p.pos[i].iter().chain(&p.vel[i]).chain(&p.omega[i]));
                }
                out
            })
            .collect();
        self.halo.count_sent(&records, me);
        self.halo.counts.steps += 1;
        let received = t.exchange(&records);
        let mut at = self.owned();
        let p = &mut self.particles;
        for (q, &count) in self.halo.received.iter().enumerate() {
            let r = received.get(q).map_or(&[][..], |r| r.as_slice());
            for g in r.chunks_exact(MOTION_RECORD).take(count) {
                p.pos[at] = Vec3::new(g[0], g[1], g[2]);
                p.vel[at] = Vec3::new(g[3], g[4], g[5]);
                p.omega[at] = Vec3::new(g[6], g[7], g[8]);
                at += 1;
            }
        }
    }

    /// The traffic of the halo since the last call, then counted afresh.
    pub fn take_halo_counts(&mut self) -> HaloCounts {
        let counts = self.halo.counts;
        self.halo.counts = HaloCounts {
            ghosts: counts.ghosts,
            ..HaloCounts::default()
        };
        counts
    }

    /// The particles of `ids` packed for another rank, with their springs
    /// (pairs by partner id, walls by normal), as one flat record list.
    pub fn pack_particles(&self, ids: &[i64]) -> Vec<Real> {
        let mut wanted: Vec<i64> = ids.to_vec();
        wanted.sort_unstable();
        let p = &self.particles;
        let owned = self.owned();
        // (the springs of the particles packed, found in one sweep)
        let pairs: Vec<PairSpring> = self
            .pairs
            .history_by_ids(&p.id)
            .into_iter()
            .filter(|s| {
                wanted.binary_search(&s.ids.0).is_ok() || wanted.binary_search(&s.ids.1).is_ok()
            })
            .collect();
        let w = &p.wall_springs;
        let mut out = Vec::new();
        for i in (0..owned).filter(|&i| wanted.binary_search(&p.id[i]).is_ok()) {
            let id = p.id[i];
            out.push(id as Real);
            out.extend(p.pos[i].iter().chain(&p.vel[i]).chain(&p.omega[i]));
            out.push(p.radius[i]);
            out.extend(p.force[i].iter().chain(&p.torque[i]));
            let (k0, k1) = (w.first_at(i as u32), w.first_at(i as u32 + 1));
            out.push((k1 - k0) as Real);
            for k in k0..k1 {
                out.extend(w.normal[k].iter().chain(&w.xi[k]));
            }
            let springs: Vec<&PairSpring> = pairs
                .iter()
                .filter(|s| s.ids.0 == id || s.ids.1 == id)
                .collect();
            out.push(springs.len() as Real);
            for s in springs {
                out.push(s.ids.0 as Real);
                out.push(s.ids.1 as Real);
                out.extend(s.xi.iter());
            }
        }
        out
    }

    /// The ids and centres of the particles packed in `records` (by
    /// [`Scene::pack_particles`]).
    pub fn packed_particles(records: &[Real]) -> Vec<(i64, Vec3)> {
        let mut out = Vec::new();
        let mut k = 0;
        while k + PACKED_RECORD < records.len() {
            out.push((
                records[k] as i64,
                Vec3::new(records[k + 1], records[k + 2], records[k + 3]),
            ));
            k += PACKED_RECORD;
            k += 1 + 6 * records[k] as usize;
            k += 1 + 5 * records[k] as usize;
        }
        out
    }

    /// Add the particles of `records` (from [`Scene::pack_particles`]) whose
    /// ids are in `wanted`, springs and all; returns the ids added.
    pub fn unpack_particles(&mut self, records: &[Real], wanted: &[i64]) -> Vec<i64> {
        let mut wanted: Vec<i64> = wanted.to_vec();
        wanted.sort_unstable();
        let density = self.settings.particles.density;
        let mut added = Vec::new();
        let mut springs = Vec::new();
        let mut walls: Vec<(u32, Vec3, Vec3)> = Vec::new();
        let mut k = 0;
        let at = |r: &[Real], k: usize| Vec3::new(r[k], r[k + 1], r[k + 2]);
        while k + PACKED_RECORD < records.len() {
            let r = records;
            let id = r[k] as i64;
            // (the first record of an id counts)
            let take = wanted.binary_search(&id).is_ok() && !added.contains(&id);
            let index = self.particles.len() as u32;
            if take {
                let p = &mut self.particles;
                p.push(
                    id,
                    at(r, k + 1),
                    r[k + 10],
                    at(r, k + 4),
                    at(r, k + 7),
                    density,
                );
                p.force[index as usize] = at(r, k + 11);
                p.torque[index as usize] = at(r, k + 14);
                added.push(id);
            }
            k += PACKED_RECORD;
            let n_walls = r[k] as usize;
            k += 1;
            for _ in 0..n_walls {
                if take {
                    walls.push((index, at(r, k), at(r, k + 3)));
                }
                k += 6;
            }
            let n_pairs = r[k] as usize;
            k += 1;
            for _ in 0..n_pairs {
                if take {
                    springs.push(PairSpring {
                        ids: (r[k] as i64, r[k + 1] as i64),
                        xi: at(r, k + 2),
                    });
                }
                k += 5;
            }
        }
        if !added.is_empty() {
            let w = &mut self.particles.wall_springs;
            let mut all: Vec<(u32, Vec3, Vec3)> = (0..w.len())
                .map(|k| (w.particle[k], w.normal[k], w.xi[k]))
                .collect();
            all.extend(walls);
            w.replace(all);
            self.pairs.detach(&self.particles.id);
            self.pairs.merge_history(springs);
            self.halo.owned_changed = true;
        }
        added
    }
}
