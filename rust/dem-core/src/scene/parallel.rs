//! A decomposed run: each rank advances the particles whose host cells lie in
//! its part of the mesh (its owned particles) beside copies of the other
//! ranks' particles within reach of them (ghosts). The flow solver moves the
//! data ([`Transport`], MPI through OpenFOAM's Pstream); the engine decides
//! what goes where.
//!
//! The ghosts are chosen at each build of the pair list, as LAMMPS's
//! `borders` does: a rank receives every particle of another rank that lies
//! closer to the box of its owned particles than the particle's radius plus
//! the rank's largest radius plus the skin, so every pair the serial list
//! would hold has both particles on each rank that owns one of them. Between
//! builds only the ghosts' motion is sent, to the ranks that hold them.
//! Every rank builds when a particle of any rank has moved half a skin: one
//! reduction per step takes the largest of what the ranks want ([`Build`]).
//! Ghosts follow the owned particles in the store during a run of steps and
//! are dropped at its end, so everything outside a run of steps sees the
//! owned particles only.
//!
//! A particle that changes rank (the flow solver's tracking moves it into
//! another rank's cell) is packed with its force and torque, its springs by
//! both ids, its wall springs and where its wall faces were listed, and
//! unpacked by the rank that received its parcel. The next step then
//! rebuilds the list from the last build's centres ([`Scene::halo_build`]),
//! which counts as no build: every rank, and the serial run, build, reorder
//! and list wall faces at the same steps, and with the exact pair sums the
//! answer is the serial run's bit for bit.

use super::{PairSpring, Scene};
use crate::math::{Real, Vec3};
use crate::step::WallCandidates;

/// The exchange between the ranks of a decomposed run. It is called from
/// the thread that called [`Scene::finalise_decomposed`] only (that thread
/// is one of the scene's DEM threads then), as MPI wants.
pub trait Transport: Send {
    /// This rank's number, from 0.
    fn rank(&self) -> usize;
    /// Number of ranks.
    fn ranks(&self) -> usize;
    /// The smallest of `local` over the ranks.
    fn min(&mut self, local: Real) -> Real;
    /// The largest of `local` over the ranks.
    fn max(&mut self, local: Real) -> Real;
    /// Send `send[q]` to each rank q (nothing when empty; this rank's own is
    /// ignored); returns what each rank sent this one (empty from those that
    /// sent nothing).
    fn exchange(&mut self, send: &[Vec<Real>]) -> Vec<Vec<Real>>;
    /// [`Transport::exchange`] when this rank knows how many values each
    /// rank sends it (`recv_counts`, zero for itself): the sizes need not be
    /// exchanged first (the ghosts' motion between builds).
    fn exchange_sized(&mut self, send: &[Vec<Real>], recv_counts: &[usize]) -> Vec<Vec<Real>> {
        let _ = recv_counts;
        self.exchange(send)
    }
}

/// The transport of `halo` lent for one call (the trait object's lifetime
/// shortened with the loan's, which `Option::as_deref_mut` cannot do).
pub(super) fn lend<'a>(halo: &'a mut Option<&mut dyn Transport>) -> Option<&'a mut dyn Transport> {
    match halo {
        Some(t) => Some(&mut **t),
        None => None,
    }
}

/// Values in a ghost record: id, centre, velocity, angular velocity, radius,
/// and the centre the pair list is built from (see [`Scene::halo_build`]).
const GHOST_RECORD: usize = 14;
/// Values in a ghost's motion between builds: centre, velocity, angular velocity.
const MOTION_RECORD: usize = 9;
/// Values of a particle handed to another rank before its springs: a ghost
/// record; the force and torque of the last pass (the next run of steps
/// opens with a half kick by them); where its wall faces were listed and at
/// which build.
const PACKED_RECORD: usize = GHOST_RECORD + 10;

/// What a step of a decomposed run needs before its forces, in increasing
/// order: all ranks do what the most demanding one wants.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub(super) enum Build {
    /// Nothing: the ghosts' motion only.
    Nothing = 0,
    /// The ghosts chosen anew and the list rebuilt from the centres of the
    /// last build (the ghosts were dropped at the end of the last run of
    /// steps, and particles may have changed rank): the list the serial run
    /// holds.
    Halo = 1,
    /// A build: a particle has moved half the skin.
    Moved = 2,
    /// A build after particles were removed (they are listed afresh).
    Renumbered = 3,
}

/// Which particles a rank shares with the others between builds, and what
/// it keeps of its own from build to build while particles come and go.
#[derive(Clone, Debug, Default)]
pub(super) struct Halo {
    /// The owned particles sent to each rank as ghosts, by index.
    send: Vec<Vec<u32>>,
    /// Ghosts received from each rank, in rank order, after the owned ones.
    received: Vec<usize>,
    /// Each owned particle's centre at the last build, while the pair list
    /// is detached (empty otherwise) [m].
    pub(super) reference: Vec<Vec3>,
    /// Owned particles handed over since the last listing, to be listed
    /// where their old rank listed them (by index; empty: none).
    pub(super) unlisted: Vec<bool>,
    /// Whether particles were removed since the last build.
    pub(super) removed: bool,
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

/// The entries of `v` whose `keep` is set (`v` as long as `keep`; else
/// left as it is, having no entry per particle).
fn retain_by<T>(v: &mut Vec<T>, keep: &[bool]) {
    if v.len() == keep.len() {
        let mut k = keep.iter();
        v.retain(|_| *k.next().unwrap_or(&true));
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

    /// Each owned particle's centre at the last build, if known [m].
    fn owned_reference(&self) -> Option<&[Vec3]> {
        let owned = self.owned();
        match self.pairs.reference() {
            Some(r) if r.len() >= owned => Some(&r[..owned]),
            _ => (self.halo.reference.len() == owned).then_some(self.halo.reference.as_slice()),
        }
    }

    /// Detach the pair list (springs kept by id), keeping the owned
    /// particles' centres at the last build.
    pub(super) fn detach_pairs(&mut self) {
        if let Some(r) = self.pairs.reference() {
            let owned = self.owned().min(r.len());
            self.halo.reference = r[..owned].to_vec();
        }
        self.pairs.detach(&self.particles.id);
    }

    /// Drop the ghosts, keeping the pairs' springs by id.
    pub(super) fn drop_ghosts(&mut self) {
        if self.halo.ghosts() == 0 {
            return;
        }
        self.detach_pairs();
        let owned = self.owned();
        self.particles.truncate(owned);
        self.halo.received.clear();
        for s in &mut self.halo.send {
            s.clear();
        }
    }

    /// What is kept per owned particle between builds, for the particles
    /// of `keep` only (the others are being taken out).
    pub(super) fn keep_owned(&mut self, keep: &[bool]) {
        retain_by(&mut self.halo.reference, keep);
        retain_by(&mut self.halo.unlisted, keep);
        if self.wall_listed_from.len() == keep.len() {
            retain_by(&mut self.wall_listed_from, keep);
            let mut new_index = Vec::with_capacity(keep.len());
            let mut kept = 0u32;
            for &k in keep {
                new_index.push(k.then_some(kept));
                kept += k as u32;
            }
            let old = std::mem::replace(&mut self.wall_candidates, WallCandidates::new());
            for (k, &i) in old.active.iter().enumerate() {
                if let Some(j) = new_index.get(i as usize).copied().flatten() {
                    self.wall_candidates
                        .push(j, old.faces_of(k), old.planes_of(k));
                }
            }
        }
    }

    /// What this rank wants of the step before its forces (see [`Build`]).
    pub(super) fn build_wanted(&self) -> Build {
        if self.halo.removed {
            return Build::Renumbered;
        }
        let Some(reference) = self.owned_reference() else {
            return Build::Moved;
        };
        let p = &self.particles;
        // (a ghost's displacement is its own rank's to measure)
        let moved = reference
            .iter()
            .zip(&p.pos)
            .map(|(r, x)| (x - r).norm_squared())
            .fold(0.0, Real::max);
        let skin = self.pairs.skin();
        if moved > 0.25 * skin * skin {
            Build::Moved
        } else if self.pairs.needs_rebuild(p.len(), 0.0) {
            Build::Halo
        } else {
            Build::Nothing
        }
    }

    /// The ghosts chosen anew and the pair list rebuilt as of the last
    /// build, at the start of a run of steps (or after particles changed
    /// rank) when no particle has moved half a skin:
    /// the list is built from the centres of the last build (the owned
    /// particles' and the ghosts'), which gives the very list the serial run
    /// holds, and it counts as no build, so every rank and the serial run
    /// build, order and list their wall faces at the same steps. Only the
    /// particles handed over are listed, where their old rank listed them.
    pub(super) fn halo_build(&mut self, t: &mut dyn Transport) {
        self.wall_out
            .store_springs(&mut self.particles.wall_springs);
        self.drop_ghosts();
        let mut at = match self.owned_reference() {
            Some(r) => r.to_vec(),
            None => self.particles.pos.clone(),
        };
        let ghosts = self.receive_ghosts(t, Some(&at));
        at.extend(ghosts);
        let p = &self.particles;
        let builds = self.pairs.builds;
        self.pairs.rebuild(&mut self.grid, &at, &p.radius, &p.id);
        self.pairs.builds = builds;
        self.uniform_sizes = p.uniform_sizes();
        self.list_wall_faces(true);
    }

    /// Choose and receive the ghosts anew (the store holds the owned
    /// particles only), from the owned particles' centres `at` (the last
    /// build's for a halo build; none: the current ones): every owned particle
    /// closer to another rank's box of owned particles than its radius plus
    /// that rank's largest radius plus the skin goes to that rank. Returns
    /// the ghosts' centres of the same kind.
    pub(super) fn receive_ghosts(
        &mut self,
        t: &mut dyn Transport,
        at: Option<&[Vec3]>,
    ) -> Vec<Vec3> {
        debug_assert_eq!(self.halo.ghosts(), 0);
        let (me, ranks) = (t.rank(), t.ranks());
        let p = &self.particles;
        let at = at.unwrap_or(&p.pos);
        let n = p.len();
        // this rank's box of owned particles and its largest radius, to all
        let mut lo = Vec3::repeat(Real::INFINITY);
        let mut hi = Vec3::repeat(Real::NEG_INFINITY);
        for x in at {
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
            if blo.x > bhi.x {
                continue; // (a rank without particles needs no ghosts)
            }
            let list = &mut self.halo.send[q];
            for (i, (x, r)) in at.iter().zip(&p.radius).enumerate() {
                let reach = r + b[6] + skin;
                if box_distance2(x, &blo, &bhi) < reach * reach {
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
                out.extend(at[i].iter());
            }
        }
        self.halo.count_sent(&records, me);
        let received = t.exchange(&records);
        let density = self.settings.particles.density;
        self.halo.received = vec![0; ranks];
        let mut ghost_at = Vec::new();
        for (q, r) in received.iter().enumerate() {
            if q == me {
                continue;
            }
            for g in r.chunks_exact(GHOST_RECORD) {
                let v = |k: usize| Vec3::new(g[k], g[k + 1], g[k + 2]);
                self.particles
                    .push(g[0] as i64, v(1), g[10], v(4), v(7), density);
                ghost_at.push(v(11));
            }
            self.halo.received[q] = r.len() / GHOST_RECORD;
        }
        self.halo.counts.ghosts = self.halo.ghosts();
        ghost_at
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
        let counts: Vec<usize> = self
            .halo
            .received
            .iter()
            .map(|&c| c * MOTION_RECORD)
            .collect();
        let received = t.exchange_sized(&records, &counts);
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
    /// (pairs by both ids, walls by normal), as one flat record list.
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
        let reference = self.owned_reference();
        let w = &p.wall_springs;
        let mut out = Vec::new();
        for i in (0..owned).filter(|&i| wanted.binary_search(&p.id[i]).is_ok()) {
            let id = p.id[i];
            out.push(id as Real);
            out.extend(p.pos[i].iter().chain(&p.vel[i]).chain(&p.omega[i]));
            out.push(p.radius[i]);
            out.extend(reference.map_or(&p.pos[i], |r| &r[i]).iter());
            out.extend(p.force[i].iter().chain(&p.torque[i]));
            let (from, at) = self
                .wall_listed_from
                .get(i)
                .copied()
                .unwrap_or((p.pos[i], self.pairs.builds as u32));
            out.extend(from.iter());
            out.push(at as Real);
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
        let mut added: Vec<i64> = Vec::new();
        let mut springs = Vec::new();
        let mut walls: Vec<(u32, Vec3, Vec3)> = Vec::new();
        let v = |r: &[Real], k: usize| Vec3::new(r[k], r[k + 1], r[k + 2]);
        if self.owned() < self.particles.len() {
            self.drop_ghosts();
        }
        self.detach_pairs();
        let owned = self.particles.len();
        // (what is kept per particle, if this rank keeps it for all)
        let keeps_reference = self.halo.reference.len() == owned;
        let keeps_listing = self.wall_listed_from.len() == owned;
        if keeps_listing {
            self.halo.unlisted.resize(owned, false);
        }
        let mut k = 0;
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
                    v(r, k + 1),
                    r[k + 10],
                    v(r, k + 4),
                    v(r, k + 7),
                    density,
                );
                p.force[index as usize] = v(r, k + 14);
                p.torque[index as usize] = v(r, k + 17);
                if keeps_reference {
                    self.halo.reference.push(v(r, k + 11));
                }
                if keeps_listing {
                    self.wall_listed_from.push((v(r, k + 20), r[k + 23] as u32));
                    self.halo.unlisted.push(true);
                }
                added.push(id);
            }
            k += PACKED_RECORD;
            let n_walls = r[k] as usize;
            k += 1;
            for _ in 0..n_walls {
                if take {
                    walls.push((index, v(r, k), v(r, k + 3)));
                }
                k += 6;
            }
            let n_pairs = r[k] as usize;
            k += 1;
            for _ in 0..n_pairs {
                if take {
                    springs.push(PairSpring {
                        ids: (r[k] as i64, r[k + 1] as i64),
                        xi: v(r, k + 2),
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
            self.pairs.merge_history(springs);
        }
        added
    }

    /// Take the particles of `ids` out: they went to another rank (unlike
    /// [`Scene::remove_ids`], this is no removal from the run). Returns how
    /// many.
    pub fn hand_over_ids(&mut self, ids: &[i64]) -> usize {
        self.take_out(ids)
    }
}
