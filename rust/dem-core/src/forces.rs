//! The force passes of one DEM step: pairs (with their sum onto particles), walls.
//!
//! Every pass is parallel (rayon) and gives bitwise the same result for any
//! number of threads: each pair's force is computed once into its own slot,
//! each particle then sums its pairs in the fixed order of the pair list, and
//! each particle's wall contacts are its own. Totals (contact counts,
//! energies, wall loads) are summed serially in index order afterwards.

use crate::contact::{effective, ContactKinematics, ContactLaw};
use crate::math::{Real, Vec3};
use crate::neighbour::PairList;
use crate::particles::store::MAX_WALL_CONTACTS;
use crate::particles::ParticleStore;
use crate::wall::{face_interior_contacts, WallSet};
use rayon::prelude::*;

/// Smallest number of items a rayon task takes (keeps tiny scenes serial).
const MIN_TASK: usize = 512;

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

/// The contact of one listed pair: its force, or `None` when not touching (the
/// history is then cleared).
#[inline(always)]
fn pair_contact<L: ContactLaw + ?Sized>(
    i: usize,
    j: usize,
    xi: &mut Vec3,
    p: &ParticleStore,
    law: &L,
    dt: Real,
    with_energy: bool,
) -> Option<PairOutput> {
    let d = p.pos[i] - p.pos[j];
    let reach = p.radius[i] + p.radius[j];
    let dist2 = d.norm_squared();
    if dist2 >= reach * reach || dist2 == 0.0 {
        *xi = Vec3::zeros();
        return None;
    }
    let dist = dist2.sqrt();
    let normal = d / dist;
    let (ri, rj) = (p.radius[i], p.radius[j]);
    // velocity of i's surface relative to j's at the contact point
    let rel_vel = p.vel[i] - p.vel[j] - (p.omega[i] * ri + p.omega[j] * rj).cross(&normal);
    let k = ContactKinematics {
        overlap: reach - dist,
        normal,
        rel_vel,
        r_eff: effective(ri, rj),
        m_eff: effective(p.mass[i], p.mass[j]),
    };
    let force = law.force(&k, xi, dt);
    Some(PairOutput {
        force,
        arm: normal.cross(&force),
        overlap_fraction: k.overlap / (2.0 * ri.min(rj)),
        energy: if with_energy {
            law.elastic_energy(&k, xi)
        } else {
            0.0
        },
    })
}

/// Gravity plus every listed pair's contact force and torque onto the particles.
///
/// Generic over the law so that each law's pass is compiled with its force
/// inlined; [`ContactLaw::pair_pass`] is the one dynamic call per step.
///
/// On one thread the forces are added straight onto both particles of each
/// pair, in pair order. On several, each pair's force goes into its own slot
/// of `out` and each particle then sums its pairs in pair order: the same
/// additions in the same order, so both give bitwise the same result.
pub fn pair_forces<L: ContactLaw + ?Sized>(
    list: &mut PairList,
    p: &mut ParticleStore,
    law: &L,
    dt: Real,
    gravity: Vec3,
    with_energy: bool,
    out: &mut Vec<PairOutput>,
) -> PairTotals {
    let mut totals = PairTotals::default();
    let mut tally = |o: &PairOutput| {
        totals.contacts += 1;
        totals.overlap_sum += o.overlap_fraction;
        totals.overlap_max = totals.overlap_max.max(o.overlap_fraction);
        totals.energy += o.energy;
    };
    if rayon::current_num_threads() == 1 {
        for i in 0..p.len() {
            p.force[i] = gravity * p.mass[i];
            p.torque[i] = Vec3::zeros();
        }
        let (pairs, history) = list.pairs_and_history_mut();
        for (&[a, b], xi) in pairs.iter().zip(history.iter_mut()) {
            let (i, j) = (a as usize, b as usize);
            if let Some(o) = pair_contact(i, j, xi, p, law, dt, with_energy) {
                p.force[i] += o.force;
                p.force[j] -= o.force;
                p.torque[i] += o.arm;
                p.torque[j] += o.arm;
                tally(&o);
            }
        }
        for i in 0..p.len() {
            p.torque[i] = -p.torque[i] * p.radius[i];
        }
        return totals;
    }

    out.resize(list.pairs.len(), PairOutput::default());
    {
        let (pairs, history) = list.pairs_and_history_mut();
        let store = &*p;
        pairs
            .par_iter()
            .zip(history.par_iter_mut())
            .zip(out.par_iter_mut())
            .with_min_len(MIN_TASK)
            .for_each(|((&[a, b], xi), o)| {
                *o = pair_contact(a as usize, b as usize, xi, store, law, dt, with_energy)
                    .unwrap_or_default();
            });
    }
    let (mass, radius) = (&p.mass, &p.radius);
    let list = &*list;
    p.force
        .par_iter_mut()
        .zip(p.torque.par_iter_mut())
        .enumerate()
        .with_min_len(MIN_TASK)
        .for_each(|(i, (f, t))| {
            let mut force = gravity * mass[i];
            let mut arm = Vec3::zeros();
            for (k, is_b) in list.incident(i) {
                let o = &out[k];
                if o.overlap_fraction == 0.0 {
                    continue; // not touching: skipped, as on one thread
                }
                if is_b {
                    force -= o.force;
                } else {
                    force += o.force;
                }
                arm += o.arm;
            }
            *f = force;
            *t = -arm * radius[i];
        });
    for o in out.iter().filter(|o| o.overlap_fraction > 0.0) {
        tally(o);
    }
    totals
}

/// One particle's wall contacts of the last step, for the per-patch loads.
#[derive(Clone, Copy, Debug, Default)]
pub struct WallOutput {
    /// Contacts in use.
    pub len: u8,
    /// Patch of each contact.
    pub patch: [u32; MAX_WALL_CONTACTS],
    /// Force on the particle [N].
    pub force: [Vec3; MAX_WALL_CONTACTS],
    /// Contact point [m].
    pub point: [Vec3; MAX_WALL_CONTACTS],
    /// Largest overlap over the diameter [-].
    pub overlap_fraction: Real,
    /// Elastic energy in the contacts [J].
    pub energy: Real,
}

/// The wall faces near each particle, listed when the pair list is built
/// (CSR: particle i's faces are `faces[start[i]..start[i + 1]]`).
#[derive(Clone, Debug, Default)]
pub struct WallCandidates {
    /// Start of each particle's run (length particles + 1).
    pub start: Vec<u32>,
    /// Face indices.
    pub faces: Vec<u32>,
}

impl WallCandidates {
    fn of(&self, i: usize) -> &[u32] {
        &self.faces[self.start[i] as usize..self.start[i + 1] as usize]
    }
}

/// Wall forces added onto each particle; records in `out` (one per particle).
pub fn wall_forces<L: ContactLaw + ?Sized>(
    p: &mut ParticleStore,
    walls: &WallSet,
    candidates: &WallCandidates,
    law: &L,
    dt: Real,
    with_energy: bool,
    out: &mut Vec<WallOutput>,
) {
    out.resize(p.len(), WallOutput::default());
    let ParticleStore {
        pos,
        vel,
        omega,
        radius,
        mass,
        force,
        torque,
        wall_history,
        ..
    } = p;
    let (pos, vel, omega, radius, mass) = (&*pos, &*vel, &*omega, &*radius, &*mass);
    force
        .par_iter_mut()
        .zip(torque.par_iter_mut())
        .zip(wall_history.par_iter_mut())
        .zip(out.par_iter_mut())
        .enumerate()
        .with_min_len(MIN_TASK)
        .for_each_init(Vec::new, |contacts, (i, (((f, t), hist), o))| {
            let near = candidates.of(i);
            // most particles are far from every wall: touch nothing
            o.len = 0;
            o.overlap_fraction = 0.0;
            o.energy = 0.0;
            if near.is_empty() && hist.len == 0 {
                return;
            }
            face_interior_contacts(walls, near, &pos[i], radius[i], contacts);
            if contacts.is_empty() && hist.len == 0 {
                return;
            }
            let old = *hist;
            let mut taken = [false; MAX_WALL_CONTACTS];
            hist.len = 0;
            for c in contacts.iter().take(MAX_WALL_CONTACTS) {
                // the spring of the old contact whose normal is closest (within ~35°)
                let mut xi = Vec3::zeros();
                let mut best = 0.8;
                let mut pick = None;
                for (k, (n_old, used)) in old
                    .normal
                    .iter()
                    .zip(&taken)
                    .take(old.len as usize)
                    .enumerate()
                {
                    let cos = n_old.dot(&c.normal);
                    if !used && cos > best {
                        best = cos;
                        pick = Some(k);
                    }
                }
                if let Some(k) = pick {
                    taken[k] = true;
                    xi = old.xi[k];
                }
                let k = ContactKinematics {
                    overlap: c.overlap,
                    normal: c.normal,
                    rel_vel: vel[i] - omega[i].cross(&c.normal) * radius[i],
                    r_eff: radius[i],
                    m_eff: mass[i],
                };
                let fw = law.force(&k, &mut xi, dt);
                *f += fw;
                *t += (-c.normal * radius[i]).cross(&fw);
                let n = hist.len as usize;
                hist.normal[n] = c.normal;
                hist.xi[n] = xi;
                hist.len += 1;
                let m = o.len as usize;
                o.patch[m] = c.patch as u32;
                o.force[m] = fw;
                o.point[m] = c.point;
                o.len += 1;
                o.overlap_fraction = o.overlap_fraction.max(c.overlap / (2.0 * radius[i]));
                if with_energy {
                    o.energy += law.elastic_energy(&k, &xi);
                }
            }
        });
}
