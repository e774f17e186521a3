//! Advancing a scene: `evolve` in equal DEM steps, the force passes of a
//! step, the neighbour-list rebuilds and the listing of the wall faces near
//! each particle.

use super::{
    nearest_face_first,
    parallel::{lend, Build, Transport},
    wall_detection, wall_listing_travel, Scene, StepError, StepStats, CANDIDATE_CHUNK,
    REORDER_EVERY,
};
use crate::coupling;
use crate::integrate::{self, AfterForces};
use crate::math::{Real, Vec3};
use crate::particles::ParticleRun;
use crate::step::{PairStep, PairTally, PairTotals, WallCandidates, WallJob};
use crate::wall::{near_faces, ContactPlane, FaceBins, RigidSurface, WallContact, WallSet};
use rayon::prelude::*;
use std::sync::Arc;
use std::time::Instant;

impl Scene {
    /// Advance by `duration` [s] in equal steps no longer than the DEM time step.
    pub fn evolve(&mut self, duration: Real) -> Result<(), StepError> {
        self.evolve_on(duration, None)
    }

    /// [`Scene::evolve`] for one rank of a decomposed run, with the ghosts
    /// exchanged through `t` at every step (see [`super::parallel`]).
    pub fn evolve_decomposed(
        &mut self,
        duration: Real,
        t: &mut dyn Transport,
    ) -> Result<(), StepError> {
        self.evolve_on(duration, Some(t))
    }

    fn evolve_on(
        &mut self,
        duration: Real,
        halo: Option<&mut dyn Transport>,
    ) -> Result<(), StepError> {
        if !self.ready {
            return Err(StepError::Setup("evolve called before finalise".into()));
        }
        if !(duration > 0.0 && duration.is_finite()) {
            return Err(StepError::Run {
                time: self.time,
                message: format!("duration {duration} must be > 0"),
            });
        }
        if self.settings.particles.fixed {
            // a fixed bed: no motion, the gas's drag is taken by the fixture
            for g in &mut self.particles.gas {
                g.drag_impulse += g.drag_force * duration;
            }
            self.time += duration;
            self.gas_interval += duration;
            self.stats.steps = 0;
            return Ok(());
        }
        let n = ((duration / self.dt) * (1.0 - 1e-12)).ceil().max(1.0) as usize;
        let h = duration / n as Real;
        self.patch_impulse.iter_mut().for_each(|x| *x = 0.0);
        let pool = Arc::clone(&self.pool);
        pool.install(|| self.steps(n, h, halo));
        self.drop_ghosts();
        for (load, imp) in self.patch_loads.iter_mut().zip(&self.patch_impulse) {
            *load = imp / duration;
        }
        self.gas_interval += duration;
        self.stats.steps = n;
        if let Some(i) =
            (0..self.owned()).find(|&i| !self.particles.pos[i].iter().all(|x| x.is_finite()))
        {
            return Err(StepError::Run {
                time: self.time,
                message: format!(
                    "particle {} has a non-finite position: the DEM step {:e} s is too long for this scene",
                    self.particles.id[i], self.dt
                ),
            });
        }
        Ok(())
    }

    /// `n` velocity-Verlet steps of length `h` [s]. The closing half kick of
    /// each step and the opening half kick and drift of the next are one pass
    /// over the particles (the same sums as two), done block by block at the
    /// end of the pair pass, and the drift measures how far the particles
    /// have moved since the pair list was built.
    fn steps(&mut self, n: usize, h: Real, mut halo: Option<&mut dyn Transport>) {
        let start = Instant::now();
        let mut kicks = integrate::HalfKicks::default();
        kicks.set(&self.particles, h);
        let mut moved =
            integrate::kick_drift(&mut self.particles, &kicks, h, self.pairs.reference());
        self.times.integrate += start.elapsed();
        for s in 0..n {
            // impulses count each half kick with the force that kick applies
            // (the kicks count the particles' drag impulses)
            for (imp, f) in self.patch_impulse.iter_mut().zip(&self.patch_now) {
                *imp += f * (0.5 * h);
            }
            let then = if s + 1 < n {
                AfterForces::KickKickDrift
            } else {
                AfterForces::Kick
            };
            // (the totals are read after the last step only)
            moved = self.compute_forces(
                h,
                moved,
                s + 1 == n,
                Some((&mut kicks, then)),
                lend(&mut halo),
            );
            for (imp, f) in self.patch_impulse.iter_mut().zip(&self.patch_now) {
                *imp += f * (0.5 * h);
            }
            self.time += h;
        }
        // (between runs of steps the particles' list holds them)
        self.wall_out
            .store_springs(&mut self.particles.wall_springs);
        self.times.steps += n as u64;
    }

    /// Gravity, pair contacts and wall contacts at the current state; `h` [s]
    /// is the step over which the tangential springs advance (0: none).
    /// Leaves the per-patch load of this instant in `patch_now`. `moved` is
    /// the largest squared displacement since the pair list was built [m²].
    /// The pair contacts are counted into the step's statistics if `tally`.
    /// With `kick`, the half kicks (`kicks`, for steps of `h`) follow the
    /// forces block by block; returns the largest squared displacement since
    /// the pair list was built after them [m²] (zero without a drift). In a
    /// decomposed run (`halo`), all ranks rebuild when any must, and the
    /// ghosts are chosen anew then and moved otherwise.
    pub(super) fn compute_forces(
        &mut self,
        h: Real,
        moved: Real,
        tally: bool,
        kick: Option<(&mut integrate::HalfKicks, AfterForces)>,
        halo: Option<&mut dyn Transport>,
    ) -> Real {
        let check = Instant::now();
        let reordered = match halo {
            None => {
                self.pairs.needs_rebuild(self.particles.len(), moved) && self.rebuild_pairs(None)
            }
            // (what the ranks want of this step, one reduction for all)
            Some(t) => match t.max(self.build_wanted() as u8 as Real) as u8 {
                0 => {
                    self.forward_ghosts(t);
                    false
                }
                1 => {
                    self.halo_build(t);
                    true
                }
                wanted => {
                    self.halo.removed = false;
                    self.rebuild_pairs(Some((t, wanted == Build::Renumbered as u8)));
                    true
                }
            },
        };
        let kick = kick.map(|(kicks, then)| {
            if reordered {
                kicks.set(&self.particles, h);
            }
            (&*kicks, then)
        });
        let start = Instant::now();
        self.times.neighbour += start - check;
        let (owned, p) = (self.owned(), &mut self.particles);
        let walls = &self.walls;
        let method = wall_detection(self.rigid.as_ref(), self.glued.as_ref());
        let detect = |faces: &[u32], c: &Vec3, r: Real, out: &mut Vec<WallContact>| {
            method.contacts(walls, faces, c, r, out)
        };
        // each block of particles closed once its pair and wall forces are
        // summed: the gas forces added, then the kicks
        let close = |run: &mut ParticleRun<'_>| -> Real {
            if !run.gas.is_empty() {
                coupling::add_gas_forces(run.gas, run.vel, run.force);
            }
            kick.map_or(0.0, |(kicks, then)| {
                integrate::kick_run(run, kicks, h, then)
            })
        };
        let (totals, moved) = self.settings.pair.law.pair_pass(
            &mut self.pairs,
            p,
            PairStep {
                dt: h,
                gravity: self.gravity,
                owned,
                tally: match (tally, self.track_energy) {
                    (false, _) => PairTally::Nothing,
                    (true, false) => PairTally::Contacts,
                    (true, true) => PairTally::ContactsAndEnergy,
                },
                rolling_friction: self.settings.pair.rolling_friction,
                uniform: self.uniform_sizes,
                deferred: &mut self.pair_deferred,
                walls: Some(WallJob {
                    law: &*self.settings.wall.contact.law,
                    detect: &detect,
                    motions: &self.motions,
                    candidates: &self.wall_candidates,
                    with_energy: self.track_energy,
                    rolling_friction: self.settings.wall.contact.rolling_friction,
                    out: &mut self.wall_out,
                }),
                close: &close,
                waits: &mut self.times.pair_waits,
            },
        );
        let pair_done = Instant::now();
        // (the wall chunks run beside the pair blocks: their share of the
        // pass is the threads' time they took over the threads)
        let wall = self.wall_out.thread_time() / self.threads().max(1) as u32;
        let pass = pair_done - start;
        self.times.wall += wall.min(pass);
        self.times.pair += pass.saturating_sub(wall);
        self.record_stats(&totals);
        self.times.integrate += pair_done.elapsed();
        moved
    }

    /// The step's counts from the pair pass's totals and the wall pass's
    /// output, and the wall patches' loads at this instant.
    fn record_stats(&mut self, totals: &PairTotals) {
        // totals, serially in index order
        let mut stats = StepStats {
            steps: self.stats.steps,
            pair_contacts: totals.contacts,
            elastic_energy: totals.energy,
            max_overlap_fraction: totals.overlap_max,
            ..StepStats::default()
        };
        if totals.contacts > 0 {
            stats.mean_pair_overlap_fraction = totals.overlap_sum / totals.contacts as Real;
        }
        self.wall_out.patch_loads_into(&mut self.patch_now);
        stats.elastic_energy += self.wall_out.energy();
        stats.max_overlap_fraction = stats.max_overlap_fraction.max(self.wall_out.overlap_max());
        stats.wall_contacts = self.wall_out.n_contacts();
        self.stats = stats;
    }

    /// Rebuild the pair list; every [`REORDER_EVERY`]th time, first put the
    /// particles in cell order so that neighbours sit close in memory
    /// (history then follows the ids; otherwise it is merged by index). Then
    /// renew the wall faces listed near the particles that need it.
    /// Returns whether the particles were put in another order. In a
    /// decomposed run (`halo`, with whether any rank removed particles) the
    /// ghosts are dropped first, the owned particles ordered, and the ghosts
    /// chosen anew before the list is built.
    pub(super) fn rebuild_pairs(&mut self, halo: Option<(&mut dyn Transport, bool)>) -> bool {
        // (the particles near walls are listed anew, and may be renumbered)
        self.wall_out
            .store_springs(&mut self.particles.wall_springs);
        self.drop_ghosts();
        // particles added or removed: indices mean other particles now (in
        // a decomposed run, on any rank: the ghosts come and go at every
        // build, and particles handed over keep their listing)
        let renumbered = match &halo {
            Some((_, removed)) => *removed,
            None => self.pairs.is_detached(),
        };
        let p = &mut self.particles;
        let reorder = self.pairs.builds.is_multiple_of(REORDER_EVERY) || renumbered;
        if reorder {
            self.pairs.detach(&p.id);
            self.grid
                .rebuild(&p.pos, 2.0 * p.max_radius() + self.pairs.skin());
            let order = self.grid.cell_order().to_vec();
            p.permute(&order);
            if renumbered || self.wall_listed_from.len() != order.len() {
                self.wall_listed_from.clear();
                self.wall_candidates = WallCandidates::new();
                self.halo.unlisted.clear();
            } else {
                self.wall_candidates = self.wall_candidates.permuted(&order);
                self.wall_listed_from = order.iter().map(|&i| self.wall_listed_from[i]).collect();
                if self.halo.unlisted.len() == order.len() {
                    self.halo.unlisted = order.iter().map(|&i| self.halo.unlisted[i]).collect();
                }
            }
        }
        if let Some((t, _)) = halo {
            self.receive_ghosts(t, None);
        }
        let p = &mut self.particles;
        self.pairs.rebuild(&mut self.grid, &p.pos, &p.radius, &p.id);
        // (particles come and go only with a build)
        self.uniform_sizes = p.uniform_sizes();
        self.list_wall_faces(false);
        self.halo.reference.clear();
        reorder
    }

    /// List the wall faces near each particle that needs it; the others keep
    /// theirs. A particle moves at most half a skin between two builds, and a
    /// listing serves while its centre stays within the travel of where it
    /// was made: a particle is listed again when the builds since its last
    /// listing, or its distance from where it was, could take it beyond the
    /// travel before the next build (all of them at the first build and after
    /// particles were added or removed). Particles at rest near a wall are
    /// then listed once for many builds. A particle handed over from another
    /// rank is listed where its old rank listed it, unless it is due anew;
    /// with `only_handed_over`, those are the only ones listed (a build of
    /// the halo alone, see [`Scene::halo_build`]).
    pub(super) fn list_wall_faces(&mut self, only_handed_over: bool) {
        let listing = Instant::now();
        let p = &self.particles;
        let skin = self.pairs.skin();
        let travel = wall_listing_travel(skin);
        let build = self.pairs.builds as u32;
        // glued spheres stand out of the faces by their radius
        let beyond = travel + self.glued.as_ref().map_or(0.0, |g| g.radius());
        let lister = FaceLister {
            walls: &self.walls,
            bins: &self.bins,
            rigid: self.rigid.as_ref(),
            beyond,
            travel,
        };
        let (pos, radius) = (&p.pos, &p.radius);
        // (ghosts touch no wall here: their own rank does their walls)
        let owned = self.owned();
        let fresh = self.wall_listed_from.len() != owned;
        if fresh {
            self.wall_listed_from = vec![(Vec3::zeros(), 0); owned];
        }
        // builds a listing serves, and how far from it a centre may be to be
        // kept for one more
        let builds = (travel / (0.5 * skin)).round() as u32;
        let keep2 = (travel - 0.5 * skin).max(0.0).powi(2);
        let stays = |i: usize, &(from, at): &(Vec3, u32)| {
            only_handed_over
                || !fresh
                    && (build.wrapping_sub(at) < builds || (pos[i] - from).norm_squared() < keep2)
        };
        let unlisted = &self.halo.unlisted;
        let handed = |i: usize| !fresh && unlisted.get(i).copied().unwrap_or(false);
        let old = &self.wall_candidates;
        // in threads by fixed chunks of particles, joined in chunk order: each
        // chunk's old candidates, and its new ones where any changed
        type Chunk = (std::ops::Range<usize>, Option<WallCandidates>);
        let chunks: Vec<Chunk> = self
            .wall_listed_from
            .par_chunks_mut(CANDIDATE_CHUNK)
            .enumerate()
            .map(|(chunk, from)| {
                let first = chunk * CANDIDATE_CHUNK;
                let k0 = old.active.partition_point(|&a| (a as usize) < first);
                let k1 = old
                    .active
                    .partition_point(|&a| (a as usize) < first + from.len());
                if from
                    .iter()
                    .enumerate()
                    .all(|(j, f)| stays(first + j, f) && !handed(first + j))
                {
                    return (k0..k1, None);
                }
                let mut part = WallCandidates::new();
                let mut scratch = ListingScratch::default();
                // the old candidates walked in step, kept ones copied in runs
                let (mut k, mut run) = (k0, k0);
                for (i, from) in (first..).zip(from.iter_mut()) {
                    while k < k1 && (old.active[k] as usize) < i {
                        k += 1;
                    }
                    let had = k < k1 && old.active[k] as usize == i;
                    let (stay, handed) = (stays(i, from), handed(i));
                    if stay && !handed {
                        continue;
                    }
                    part.append(old, run..k);
                    run = if had { k + 1 } else { k };
                    // (a particle handed over is listed where it was listed)
                    if !stay {
                        *from = (pos[i], build);
                    }
                    lister.list(i, &from.0, radius[i], &mut part, &mut scratch);
                }
                part.append(old, run..k1);
                (k0..k1, Some(part))
            })
            .collect();
        if chunks.iter().any(|(_, part)| part.is_some()) {
            let mut listed = WallCandidates::new();
            for (kept, part) in &chunks {
                match part {
                    Some(part) => listed.append(part, 0..part.active.len()),
                    None => listed.append(old, kept.clone()),
                }
            }
            self.wall_candidates = listed;
        }
        self.halo.unlisted.clear();
        self.times.wall_listing += listing.elapsed();
    }
}

/// What lists the wall faces near one particle.
struct FaceLister<'a> {
    walls: &'a WallSet,
    bins: &'a FaceBins,
    rigid: Option<&'a RigidSurface>,
    /// How far beyond its radius a face is near [m].
    beyond: Real,
    /// How far a centre may move before its faces are listed again [m].
    travel: Real,
}

/// The listing's vectors, kept from particle to particle.
#[derive(Default)]
struct ListingScratch {
    near: Vec<u32>,
    feet: Vec<u32>,
    planes: Vec<ContactPlane>,
}

impl FaceLister<'_> {
    /// The faces near particle `i` (centre `x`, radius `r`) onto `part`:
    /// as the planes of its foot faces when RIGID finds that they are all it
    /// needs until it next moves `travel`, else as the faces; nothing when
    /// none is near.
    fn list(&self, i: usize, x: &Vec3, r: Real, part: &mut WallCandidates, s: &mut ListingScratch) {
        let walls = self.walls;
        near_faces(walls, self.bins, x, r + self.beyond, &mut s.near);
        if let Some(surface) = self.rigid {
            surface.drop_idle_plane_faces(walls, x, r, self.travel, &mut s.near);
        }
        if s.near.is_empty() {
            return;
        }
        let fast = self.rigid.is_some_and(|surface| {
            nearest_face_first(walls, x, &mut s.near);
            surface.foot_faces(walls, &s.near, x, r, self.travel, &mut s.feet)
        });
        s.planes.clear();
        if fast {
            // the planes are all it needs
            s.planes
                .extend(s.feet.iter().map(|&f| ContactPlane::of_face(walls, f)));
            part.push(i as u32, &[], &s.planes);
        } else {
            part.push(i as u32, &s.near, &[]);
        }
    }
}
