//! The force passes of one DEM step: pairs (with their sum onto particles), walls.
//!
//! Every pass is parallel (rayon) and gives bitwise the same result for any
//! number of threads: pairs are summed in fixed blocks of particles (see
//! [`pair_forces`]), each particle's wall contacts are its own, and totals
//! (contact counts, energies, wall loads) are summed in a fixed order.

use crate::contact::{effective, rolling, ContactKinematics, ContactLaw};
use crate::math::{Real, Vec3};
use crate::neighbour::PairList;
use crate::particles::ParticleStore;
use crate::wall::{ContactPlane, WallContact, WallMotion};
use rayon::prelude::*;

/// Smallest number of items a rayon task takes (keeps tiny scenes serial).
const MIN_TASK: usize = 512;

/// Smallest number of particles near walls a task of the wall pass takes:
/// each costs about as much as a few hundred pair contacts.
const WALL_TASK: usize = 64;

/// The force of one pair.
#[derive(Clone, Copy, Debug, Default)]
pub struct PairOutput {
    /// Force on the pair's particle a [N] (b receives −f).
    pub force: Vec3,
    /// n̂ × f [N]: the torque on each particle is −r (n̂ × f).
    pub arm: Vec3,
    /// Overlap over the smaller diameter [-]; zero when not touching.
    pub overlap_fraction: Real,
    /// Elastic energy in the contact [J].
    pub energy: Real,
    /// Rolling-resistance torque on a [N m] (b receives the opposite).
    pub rolling: Vec3,
}

/// Totals of the pair pass.
#[derive(Clone, Copy, Debug, Default)]
pub struct PairTotals {
    /// Touching pairs.
    pub contacts: usize,
    /// Sum of their overlaps over the smaller diameter [-].
    pub overlap_sum: Real,
    /// Largest of those [-].
    pub overlap_max: Real,
    /// Elastic energy in the pair contacts [J] (zero unless asked for).
    pub energy: Real,
}

/// What the pair pass reads of a particle: one copy per run of pairs for the
/// run's first particle, read straight from the store for its partners.
#[derive(Clone, Copy, Debug)]
struct PairBody {
    pos: Vec3,
    vel: Vec3,
    omega: Vec3,
    radius: Real,
    mass: Real,
    inertia: Real,
}

/// The particle arrays the pair pass reads.
#[derive(Clone, Copy)]
struct PairStore<'a> {
    pos: &'a [Vec3],
    vel: &'a [Vec3],
    omega: &'a [Vec3],
    radius: &'a [Real],
    mass: &'a [Real],
    inertia: &'a [Real],
}

impl PairStore<'_> {
    #[inline(always)]
    fn body(&self, i: usize) -> PairBody {
        PairBody {
            pos: self.pos[i],
            vel: self.vel[i],
            omega: self.omega[i],
            radius: self.radius[i],
            mass: self.mass[i],
            inertia: self.inertia[i],
        }
    }
}

/// The contact of one listed pair (a, j): its force, or `None` when not
/// touching (the history is then cleared).
#[inline(always)]
#[allow(clippy::too_many_arguments)]
fn pair_contact<L: ContactLaw + ?Sized, const ENERGY: bool, const ROLLING: bool>(
    a: &PairBody,
    j: usize,
    xi: &mut Vec3,
    store: &PairStore<'_>,
    law: &L,
    dt: Real,
    rolling_friction: Real,
) -> Option<PairOutput> {
    let pos_j = store.pos[j];
    let rj = store.radius[j];
    let d = a.pos - pos_j;
    let ri = a.radius;
    let reach = ri + rj;
    let dist2 = d.norm_squared();
    if dist2 >= reach * reach || dist2 == 0.0 {
        *xi = Vec3::zeros();
        return None;
    }
    let dist = dist2.sqrt();
    let normal = d / dist;
    let omega_j = store.omega[j];
    // velocity of a's surface relative to j's at the contact point
    let rel_vel = a.vel - store.vel[j] - (a.omega * ri + omega_j * rj).cross(&normal);
    let k = ContactKinematics {
        overlap: reach - dist,
        normal,
        rel_vel,
        r_eff: effective(ri, rj),
        m_eff: effective(a.mass, store.mass[j]),
    };
    let force = law.force(&k, xi, dt);
    let rolling = if ROLLING {
        rolling::torque(
            rolling_friction,
            k.r_eff,
            force.dot(&normal),
            &normal,
            &(a.omega - omega_j),
            effective(a.inertia, store.inertia[j]),
            dt,
        )
    } else {
        Vec3::zeros()
    };
    Some(PairOutput {
        force,
        arm: normal.cross(&force),
        overlap_fraction: k.overlap / (2.0 * ri.min(rj)),
        energy: if ENERGY {
            law.elastic_energy(&k, xi)
        } else {
            0.0
        },
        rolling,
    })
}

/// Particles per block of the pair pass. Fixed, so that the order in which
/// each particle's forces are summed, and so the result to the last bit, does
/// not depend on the number of threads.
pub const PAIR_BLOCK: usize = 2048;

/// A pair force owed to a particle of another block.
#[derive(Clone, Copy, Debug)]
pub struct DeferredForce {
    /// Index of the particle that receives it.
    pub particle: u32,
    /// Force on it [N].
    pub force: Vec3,
    /// n̂ × f of the pair [N].
    pub arm: Vec3,
}

/// Gravity plus every listed pair's contact force and torque onto the particles.
///
/// Particles are split in fixed blocks of [`PAIR_BLOCK`] indices; pairs are
/// sorted by their first particle, so each block owns a contiguous run of
/// pairs. Blocks run in parallel and add each force onto both particles when
/// both are theirs; a force owed to another block's particle is deferred and
/// added afterwards, block by block. The additions happen in the same order
/// for any number of threads.
///
/// Generic over the law so that each law's pass is compiled with its force
/// inlined; [`ContactLaw::pair_pass`] is the one dynamic call per step.
#[allow(clippy::too_many_arguments)]
pub fn pair_forces<L: ContactLaw + ?Sized>(
    list: &mut PairList,
    p: &mut ParticleStore,
    law: &L,
    dt: Real,
    gravity: Vec3,
    with_energy: bool,
    rolling_friction: Real,
    deferred: &mut Vec<Vec<DeferredForce>>,
) -> PairTotals {
    // the options compiled in, so that a scene pays for none it does not use
    let r = rolling_friction;
    match (with_energy, rolling_friction > 0.0) {
        (false, false) => {
            pair_forces_with::<L, false, false>(list, p, law, dt, gravity, r, deferred)
        }
        (true, false) => pair_forces_with::<L, true, false>(list, p, law, dt, gravity, r, deferred),
        (false, true) => pair_forces_with::<L, false, true>(list, p, law, dt, gravity, r, deferred),
        (true, true) => pair_forces_with::<L, true, true>(list, p, law, dt, gravity, r, deferred),
    }
}

/// [`pair_forces`] with the elastic energy summed if `ENERGY`, and rolling
/// resistance if `ROLLING`.
fn pair_forces_with<L: ContactLaw + ?Sized, const ENERGY: bool, const ROLLING: bool>(
    list: &mut PairList,
    p: &mut ParticleStore,
    law: &L,
    dt: Real,
    gravity: Vec3,
    rolling_friction: Real,
    deferred: &mut Vec<Vec<DeferredForce>>,
) -> PairTotals {
    let n = p.len();
    let n_blocks = n.div_ceil(PAIR_BLOCK).max(1);
    deferred.resize_with(n_blocks, Vec::new);
    let (pairs, run_start, history) = list.runs_and_history_mut();
    // before the first build there are no runs (and no pairs)
    let listed = run_start.len() == n + 1;
    debug_assert!(listed || pairs.is_empty());
    let run_of = |a: usize| -> usize {
        if listed {
            run_start[a.min(n)] as usize
        } else {
            0
        }
    };
    // each block's pairs: the runs of its particles, contiguous
    let mut runs = Vec::with_capacity(n_blocks);
    let mut rest: &mut [Vec3] = history;
    for blk in 0..n_blocks {
        let (first, end) = (run_of(blk * PAIR_BLOCK), run_of((blk + 1) * PAIR_BLOCK));
        let (mine, tail) = std::mem::take(&mut rest).split_at_mut(end - first);
        runs.push((first, mine));
        rest = tail;
    }
    // what the pass reads, beside the forces and torques it writes
    let store = PairStore {
        pos: &p.pos,
        vel: &p.vel,
        omega: &p.omega,
        radius: &p.radius,
        mass: &p.mass,
        inertia: &p.inertia,
    };
    let (force, torque) = (&mut p.force, &mut p.torque);
    let block_totals: Vec<PairTotals> = force
        .par_chunks_mut(PAIR_BLOCK)
        .zip(torque.par_chunks_mut(PAIR_BLOCK))
        .zip(runs.into_par_iter())
        .zip(deferred.par_iter_mut())
        .enumerate()
        .map(|(blk, (((f, t), (first, xis)), owed))| {
            let lo = blk * PAIR_BLOCK;
            for (k, (fi, ti)) in f.iter_mut().zip(t.iter_mut()).enumerate() {
                *fi = gravity * store.mass[lo + k];
                *ti = Vec3::zeros();
            }
            owed.clear();
            let mut totals = PairTotals::default();
            if xis.is_empty() {
                return totals;
            }
            for a in lo..lo + f.len() {
                let run = run_start[a] as usize..run_start[a + 1] as usize;
                if run.is_empty() {
                    continue;
                }
                let body = store.body(a);
                // a's force and arm summed in registers, in the list's order,
                // onto what earlier pairs gave it: the same sum as in memory
                let (mut f_a, mut t_a) = (f[a - lo], t[a - lo]);
                let xis = &mut xis[run.start - first..run.end - first];
                for (pair, xi) in pairs[run].iter().zip(xis.iter_mut()) {
                    let j = pair[1] as usize;
                    let Some(o) = pair_contact::<L, ENERGY, ROLLING>(
                        &body,
                        j,
                        xi,
                        &store,
                        law,
                        dt,
                        rolling_friction,
                    ) else {
                        continue;
                    };
                    // the torques are summed as arms, turned into torques by −r
                    // at the end: a rolling torque M enters as −M / r
                    let (arm_a, arm_j) = if ROLLING {
                        (
                            o.arm - o.rolling / body.radius,
                            o.arm + o.rolling / store.radius[j],
                        )
                    } else {
                        (o.arm, o.arm)
                    };
                    f_a += o.force;
                    t_a += arm_a;
                    if (lo..lo + f.len()).contains(&j) {
                        f[j - lo] -= o.force;
                        t[j - lo] += arm_j;
                    } else {
                        owed.push(DeferredForce {
                            particle: j as u32,
                            force: -o.force,
                            arm: arm_j,
                        });
                    }
                    totals.contacts += 1;
                    totals.overlap_sum += o.overlap_fraction;
                    totals.overlap_max = totals.overlap_max.max(o.overlap_fraction);
                    totals.energy += o.energy;
                }
                f[a - lo] = f_a;
                t[a - lo] = t_a;
            }
            totals
        })
        .collect();
    for owed in deferred.iter() {
        for d in owed {
            force[d.particle as usize] += d.force;
            torque[d.particle as usize] += d.arm;
        }
    }
    torque
        .par_iter_mut()
        .zip(store.radius.par_iter())
        .with_min_len(MIN_TASK)
        .for_each(|(t, r)| *t = -*t * *r);
    let mut totals = PairTotals::default();
    for b in &block_totals {
        totals.contacts += b.contacts;
        totals.overlap_sum += b.overlap_sum;
        totals.overlap_max = totals.overlap_max.max(b.overlap_max);
        totals.energy += b.energy;
    }
    totals
}

/// One wall contact of the last step, for the per-patch loads and the
/// particle's wall history.
#[derive(Clone, Copy, Debug, Default)]
pub struct WallContactOutput {
    /// Index of the particle.
    pub particle: u32,
    /// Patch of the wall.
    pub patch: u32,
    /// Force on the particle [N].
    pub force: Vec3,
    /// Contact point [m].
    pub point: Vec3,
    /// Normal from the wall to the particle.
    normal: Vec3,
    /// Tangential spring after this step [m].
    xi: Vec3,
    /// Overlap over the diameter [-].
    pub overlap_fraction: Real,
    /// Elastic energy in the contact [J] (zero unless asked for).
    pub energy: Real,
}

/// The wall forces on one particle near a wall, summed.
#[derive(Clone, Copy, Debug, Default)]
struct WallSum {
    /// Force [N].
    force: Vec3,
    /// Torque [N m].
    torque: Vec3,
    /// Whether the particle touches a wall at all.
    touching: bool,
}

/// What the wall pass gives the particles near walls: for each of them the
/// sum of its wall forces and torques (most have none: a particle is listed
/// while within a skin of a wall), and every contact, in particle order.
#[derive(Clone, Debug, Default)]
pub struct WallOutput {
    /// One for each entry of [`WallCandidates::active`].
    sums: Vec<WallSum>,
    /// What each task found for its chunk of the active particles, kept from
    /// step to step so that no step allocates.
    parts: Vec<WallPart>,
}

/// The contacts of one chunk of the particles near walls.
#[derive(Clone, Debug, Default)]
struct WallPart {
    /// Its contacts with their forces, in particle order.
    contacts: Vec<WallContactOutput>,
    /// The detected contacts of its particle at hand.
    detected: Vec<WallContact>,
}

impl WallOutput {
    /// Every contact, in particle order.
    pub fn contacts(&self) -> impl Iterator<Item = &WallContactOutput> + '_ {
        self.parts.iter().flat_map(|part| &part.contacts)
    }

    /// How many contacts there are.
    pub fn n_contacts(&self) -> usize {
        self.parts.iter().map(|part| part.contacts.len()).sum()
    }
}

/// The particles near a wall and their wall faces, listed when the pair list
/// is built: a particle moves less than the skin until the next build, so
/// no other particle can touch a wall, and no other face can be touched.
#[derive(Clone, Debug, Default)]
pub struct WallCandidates {
    /// Indices of the particles with faces near them.
    pub active: Vec<u32>,
    /// Start of each active particle's run of faces (length active + 1).
    pub start: Vec<u32>,
    /// Face indices.
    pub faces: Vec<u32>,
    /// Start of each active particle's run of planes (length active + 1):
    /// the planes of the faces under its centre when its contacts can only be
    /// at its foot points on them until the next build
    /// ([`crate::wall::RigidSurface::foot_faces`]); none when the full
    /// detection over its faces is needed.
    pub plane_start: Vec<u32>,
    /// The planes.
    pub planes: Vec<ContactPlane>,
}

impl WallCandidates {
    /// None listed.
    pub fn new() -> Self {
        Self {
            start: vec![0],
            plane_start: vec![0],
            ..Self::default()
        }
    }

    /// The faces of the `k`th active particle (none when it has planes).
    pub fn faces_of(&self, k: usize) -> &[u32] {
        &self.faces[self.start[k] as usize..self.start[k + 1] as usize]
    }

    /// The planes of the `k`th active particle.
    pub fn planes_of(&self, k: usize) -> &[ContactPlane] {
        &self.planes[self.plane_start[k] as usize..self.plane_start[k + 1] as usize]
    }

    /// Add particle `i` (above every particle added before) with its faces
    /// or planes.
    pub fn push(&mut self, i: u32, faces: &[u32], planes: &[ContactPlane]) {
        debug_assert!(self.active.last().is_none_or(|&a| a < i));
        self.active.push(i);
        self.faces.extend_from_slice(faces);
        self.planes.extend_from_slice(planes);
        self.start.push(self.faces.len() as u32);
        self.plane_start.push(self.planes.len() as u32);
    }

    /// Append `other`'s active particles `range`, all after these.
    pub fn append(&mut self, other: &WallCandidates, range: std::ops::Range<usize>) {
        if range.is_empty() {
            return;
        }
        debug_assert!(self
            .active
            .last()
            .is_none_or(|&a| other.active[range.clone()].first().is_none_or(|&b| a < b)));
        let (f0, f1) = (other.start[range.start], other.start[range.end]);
        let (p0, p1) = (other.plane_start[range.start], other.plane_start[range.end]);
        let (faces, planes) = (self.faces.len() as u32, self.planes.len() as u32);
        self.active.extend_from_slice(&other.active[range.clone()]);
        self.faces
            .extend_from_slice(&other.faces[f0 as usize..f1 as usize]);
        self.planes
            .extend_from_slice(&other.planes[p0 as usize..p1 as usize]);
        self.start.extend(
            other.start[range.start + 1..=range.end]
                .iter()
                .map(|s| s - f0 + faces),
        );
        self.plane_start.extend(
            other.plane_start[range.start + 1..=range.end]
                .iter()
                .map(|s| s - p0 + planes),
        );
    }

    /// The same candidates after the particles are put in `order` (the new
    /// index k holds the particle of old index `order[k]`).
    pub fn permuted(&self, order: &[usize]) -> Self {
        let mut slot = vec![u32::MAX; order.len()];
        for (k, &i) in self.active.iter().enumerate() {
            slot[i as usize] = k as u32;
        }
        let mut out = Self::new();
        for (new, &old) in order.iter().enumerate() {
            let k = slot[old] as usize;
            if k != u32::MAX as usize {
                out.push(new as u32, self.faces_of(k), self.planes_of(k));
            }
        }
        out
    }
}

/// A wall contact detector: the contacts of a sphere (centre, radius) with
/// the listed faces near it, into the vector (RIGID, or face interiors only).
pub type WallDetector<'a> = &'a (dyn Fn(&[u32], &Vec3, Real, &mut Vec<WallContact>) + Sync);

/// Wall forces added onto the particles near walls; the contacts in `out`.
#[allow(clippy::too_many_arguments)]
pub fn wall_forces<L: ContactLaw + ?Sized>(
    p: &mut ParticleStore,
    detect: WallDetector<'_>,
    motions: &[WallMotion],
    candidates: &WallCandidates,
    law: &L,
    dt: Real,
    with_energy: bool,
    rolling_friction: Real,
    out: &mut WallOutput,
) {
    out.sums.clear();
    out.sums.resize(candidates.active.len(), WallSum::default());
    out.parts.resize_with(
        candidates.active.len().div_ceil(WALL_TASK),
        WallPart::default,
    );
    // in tasks of fixed chunks of the active particles, each with its own
    // list of contacts, read in order: the same for any number of threads
    let store = &*p;
    let springs = &store.wall_springs;
    candidates
        .active
        .par_chunks(WALL_TASK)
        .zip(out.sums.par_chunks_mut(WALL_TASK))
        .zip(out.parts.par_iter_mut())
        .enumerate()
        .for_each(|(chunk, ((active, sums), part))| {
            let WallPart {
                contacts: found,
                detected: contacts,
            } = part;
            found.clear();
            let (pos, vel, omega, radius, mass, inertia) = (
                &store.pos,
                &store.vel,
                &store.omega,
                &store.radius,
                &store.mass,
                &store.inertia,
            );
            // the springs of the last step, walked in step with the particles
            let mut s = active.first().map_or(0, |&i| springs.first_at(i));
            for (a, (&i, sum)) in active.iter().zip(sums).enumerate() {
                let k = chunk * WALL_TASK + a;
                while s < springs.len() && springs.particle[s] < i {
                    s += 1;
                }
                let old_start = s;
                while s < springs.len() && springs.particle[s] == i {
                    s += 1;
                }
                // (a contact takes at most one old spring: at most 64 looked at)
                let old = old_start..s.min(old_start + 64);
                let i = i as usize;
                let planes = candidates.planes_of(k);
                if planes.is_empty() {
                    detect(candidates.faces_of(k), &pos[i], radius[i], contacts);
                } else {
                    contacts.clear();
                    contacts.extend(
                        planes
                            .iter()
                            .filter_map(|pl| pl.contact(&pos[i], radius[i])),
                    );
                }
                let mut taken = 0u64;
                for c in contacts.iter() {
                    // the spring of the old contact whose normal is closest (within ~35°)
                    let mut xi = Vec3::zeros();
                    let mut best = 0.8;
                    let mut pick = None;
                    for m in old.clone() {
                        let cos = springs.normal[m].dot(&c.normal);
                        if taken & (1 << (m - old.start)) == 0 && cos > best {
                            best = cos;
                            pick = Some(m);
                        }
                    }
                    if let Some(m) = pick {
                        taken |= 1 << (m - old.start);
                        xi = springs.xi[m];
                    }
                    let kin = ContactKinematics {
                        overlap: c.overlap,
                        normal: c.normal,
                        // the particle's surface relative to the wall's, at the contact point
                        rel_vel: vel[i]
                            - omega[i].cross(&c.normal) * radius[i]
                            - motions[c.patch].velocity_at(&c.point),
                        r_eff: radius[i],
                        m_eff: mass[i],
                    };
                    let fw = law.force(&kin, &mut xi, dt);
                    sum.force += fw;
                    sum.torque += (-c.normal * radius[i]).cross(&fw);
                    if rolling_friction > 0.0 {
                        sum.torque += rolling::torque(
                            rolling_friction,
                            radius[i],
                            fw.dot(&c.normal),
                            &c.normal,
                            &(omega[i] - motions[c.patch].angular_velocity()),
                            inertia[i],
                            dt,
                        );
                    }
                    sum.touching = true;
                    found.push(WallContactOutput {
                        particle: i as u32,
                        patch: c.patch as u32,
                        force: fw,
                        point: c.point,
                        normal: c.normal,
                        xi,
                        overlap_fraction: c.overlap / (2.0 * radius[i]),
                        energy: if with_energy {
                            law.elastic_energy(&kin, &xi)
                        } else {
                            0.0
                        },
                    });
                }
            }
        });
    for (&i, sum) in candidates.active.iter().zip(&out.sums) {
        if sum.touching {
            p.force[i as usize] += sum.force;
            p.torque[i as usize] += sum.torque;
        }
    }
    // the springs of this step's contacts replace the old
    let springs = &mut p.wall_springs;
    springs.clear();
    for c in out.contacts() {
        springs.push(c.particle, c.normal, c.xi);
    }
}
