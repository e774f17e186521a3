//! The force passes of one DEM step: pairs, their gather onto particles, walls.
//!
//! Every pass is parallel (rayon) and gives bitwise the same result for any
//! number of threads: each pair's force is computed once into its own slot,
//! each particle then sums its pairs in the fixed order of the pair list, and
//! each particle's wall contacts are its own. Totals (contact counts,
//! energies, wall loads) are summed serially in index order afterwards.

use crate::contact::{effective, ContactKinematics, ContactLaw};
use crate::math::{Real, Vec3};
use crate::neighbour::PairList;
use crate::particles::store::{WallHistory, MAX_WALL_CONTACTS};
use crate::particles::ParticleStore;
use crate::wall::{find_face_interior_contacts, FaceBins, WallSet};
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

/// Forces of every listed pair into `out`; pairs not touching get zero force
/// and lose their history.
pub fn pair_forces(
    list: &mut PairList,
    p: &ParticleStore,
    law: &dyn ContactLaw,
    dt: Real,
    out: &mut Vec<PairOutput>,
) {
    out.resize(list.pairs.len(), PairOutput::default());
    let (pairs, history) = list.pairs_and_history_mut();
    let (pos, vel, omega, radius, mass) = (&p.pos, &p.vel, &p.omega, &p.radius, &p.mass);
    pairs
        .par_iter()
        .zip(history.par_iter_mut())
        .zip(out.par_iter_mut())
        .with_min_len(MIN_TASK)
        .for_each(|((&[a, b], xi), o)| {
            let (i, j) = (a as usize, b as usize);
            let d = pos[i] - pos[j];
            let reach = radius[i] + radius[j];
            let dist2 = d.norm_squared();
            if dist2 >= reach * reach || dist2 == 0.0 {
                *xi = Vec3::zeros();
                *o = PairOutput::default();
                return;
            }
            let dist = dist2.sqrt();
            let normal = d / dist;
            // velocity of i's surface relative to j's at the contact point
            let rel_vel = vel[i]
                - vel[j]
                - omega[i].cross(&normal) * radius[i]
                - omega[j].cross(&normal) * radius[j];
            let k = ContactKinematics {
                overlap: reach - dist,
                normal,
                rel_vel,
                r_eff: effective(radius[i], radius[j]),
                m_eff: effective(mass[i], mass[j]),
            };
            let force = law.force(&k, xi, dt);
            *o = PairOutput {
                force,
                arm: normal.cross(&force),
                overlap_fraction: k.overlap / (2.0 * radius[i].min(radius[j])),
                energy: law.elastic_energy(&k, xi),
            };
        });
}

/// Gravity plus the pair forces, summed onto each particle in pair-list order.
pub fn gather(p: &mut ParticleStore, list: &PairList, out: &[PairOutput], gravity: Vec3) {
    let (mass, radius) = (&p.mass, &p.radius);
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

/// Wall forces added onto each particle; records in `out` (one per particle).
pub fn wall_forces(
    p: &mut ParticleStore,
    walls: &WallSet,
    bins: &FaceBins,
    law: &dyn ContactLaw,
    dt: Real,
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
        .for_each_init(
            || (Vec::new(), Vec::new()),
            |(faces, contacts), (i, (((f, t), hist), o))| {
                find_face_interior_contacts(walls, bins, &pos[i], radius[i], faces, contacts);
                let old = *hist;
                let mut taken = [false; MAX_WALL_CONTACTS];
                *hist = WallHistory::default();
                *o = WallOutput::default();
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
                    o.energy += law.elastic_energy(&k, &xi);
                }
            },
        );
}
