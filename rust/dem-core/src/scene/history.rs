//! What a restart and a removal need: the contacts' tangential springs by
//! particle ids, read and set, and particles removed by id.

use super::{Scene, StepError};
use crate::math::Vec3;
pub use crate::neighbour::pair_list::PairSpring;

/// The tangential spring of a wall contact, by the particle's global id.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct WallSpring {
    /// Global id of the particle.
    pub particle: i64,
    /// The contact normal, from the wall to the particle [-].
    pub normal: Vec3,
    /// The spring ξ on the particle [m].
    pub xi: Vec3,
}

impl Scene {
    /// Remove particles by global id (those that left the domain). Returns how many.
    pub fn remove_ids(&mut self, ids: &[i64]) -> usize {
        let n = self.take_out(ids);
        // (the next build lists every particle afresh, on every rank)
        self.halo.removed |= n > 0;
        n
    }

    /// Take the particles of `ids` out of the scene (removed, or handed to
    /// another rank); what is kept per particle between builds follows.
    pub(super) fn take_out(&mut self, ids: &[i64]) -> usize {
        // the solver asks after every fluid step, mostly with none to remove:
        // the pair list stays valid unless one goes
        let mut gone = ids.to_vec();
        gone.sort_unstable();
        if !self
            .particles
            .id
            .iter()
            .any(|i| gone.binary_search(i).is_ok())
        {
            return 0;
        }
        self.detach_pairs();
        let keep: Vec<bool> = self
            .particles
            .id
            .iter()
            .map(|i| gone.binary_search(i).is_err())
            .collect();
        self.keep_owned(&keep);
        if self.origins.len() == self.particles.len() {
            // (before finalise: the initial particles' origins go with them)
            let ids = &self.particles.id;
            let mut k = 0;
            self.origins.retain(|_| {
                k += 1;
                gone.binary_search(&ids[k - 1]).is_err()
            });
        }
        self.particles.remove_ids(&gone)
    }

    /// The tangential springs of every contact, for a restart file:
    /// pairs and wall contacts by particle ids. A pair is this scene's to
    /// give when it holds the pair's first particle (of the lower id), so
    /// that the ranks of a decomposed run give each pair once.
    pub fn contact_history(&self) -> (Vec<PairSpring>, Vec<WallSpring>) {
        let p = &self.particles;
        let mut held = p.id[..self.owned()].to_vec();
        held.sort_unstable();
        let mut pairs = self.pairs.history_by_ids(&p.id);
        pairs.retain(|s| held.binary_search(&s.ids.0).is_ok());
        let w = &p.wall_springs;
        let walls = (0..w.len())
            .map(|k| WallSpring {
                particle: p.id[w.particle[k] as usize],
                normal: w.normal[k],
                xi: w.xi[k],
            })
            .collect();
        (pairs, walls)
    }

    /// Restore the springs written by [`Scene::contact_history`] (before finalise).
    pub fn set_contact_history(
        &mut self,
        pairs: Vec<PairSpring>,
        walls: &[WallSpring],
    ) -> Result<(), StepError> {
        let index: std::collections::HashMap<i64, usize> = self
            .particles
            .id
            .iter()
            .enumerate()
            .map(|(i, &id)| (id, i))
            .collect();
        let mut restored = Vec::with_capacity(walls.len());
        for &WallSpring {
            particle: id,
            normal,
            xi,
        } in walls
        {
            let i = *index.get(&id).ok_or_else(|| {
                StepError::Setup(format!(
                    "contact history: wall contact of particle {id}, which is not in the cloud"
                ))
            })?;
            restored.push((i as u32, normal, xi));
        }
        self.particles.wall_springs.replace(restored);
        self.pairs.set_history_by_ids(pairs);
        Ok(())
    }
}
