//! Struct-of-arrays particle state, one entry per sphere.
//!
//! `id` is the global particle id, stable for the whole run (and across ranks
//! in parallel runs); the array index `idx` changes when particles are
//! removed or reordered for memory locality.

use super::WallSprings;
use crate::coupling::GasState;
use crate::math::{Real, Vec3};
use rayon::prelude::*;
use std::f64::consts::PI;

/// Fewest particles a task of the reordering gathers.
const PERMUTE_CHUNK: usize = 2048;

/// The motion and forces of a run of consecutive particles, for the work
/// that closes a step run by run (see [`crate::step::pair_forces`]).
#[derive(Debug)]
pub struct ParticleRun<'a> {
    /// Index of the first particle.
    pub lo: usize,
    /// Centres [m].
    pub pos: &'a mut [Vec3],
    /// Velocities [m/s].
    pub vel: &'a mut [Vec3],
    /// Angular velocities [rad/s].
    pub omega: &'a mut [Vec3],
    /// Forces [N].
    pub force: &'a mut [Vec3],
    /// Torques [N m].
    pub torque: &'a mut [Vec3],
    /// Radii [m].
    pub radius: &'a [Real],
    /// Gas states (empty without gas).
    pub gas: &'a mut [GasState],
    /// Centres when the pair list was built [m] (none before a build).
    pub reference: Option<&'a [Vec3]>,
}

impl<'a> ParticleRun<'a> {
    /// Number of particles in the run.
    pub fn len(&self) -> usize {
        self.pos.len()
    }

    /// Whether it has none.
    pub fn is_empty(&self) -> bool {
        self.pos.is_empty()
    }

    /// The run's first `mid` particles and the rest, as two runs.
    pub fn split_at(self, mid: usize) -> (Self, Self) {
        let (pos, pos_tail) = self.pos.split_at_mut(mid);
        let (vel, vel_tail) = self.vel.split_at_mut(mid);
        let (omega, omega_tail) = self.omega.split_at_mut(mid);
        let (force, force_tail) = self.force.split_at_mut(mid);
        let (torque, torque_tail) = self.torque.split_at_mut(mid);
        let (radius, radius_tail) = self.radius.split_at(mid);
        // (without gas, both halves empty)
        let (gas, gas_tail) = self.gas.split_at_mut(mid.min(self.gas.len()));
        let (reference, reference_tail) = match self.reference.map(|r| r.split_at(mid)) {
            Some((head, tail)) => (Some(head), Some(tail)),
            None => (None, None),
        };
        let head = Self {
            lo: self.lo,
            pos,
            vel,
            omega,
            force,
            torque,
            radius,
            gas,
            reference,
        };
        let tail = Self {
            lo: self.lo + mid,
            pos: pos_tail,
            vel: vel_tail,
            omega: omega_tail,
            force: force_tail,
            torque: torque_tail,
            radius: radius_tail,
            gas: gas_tail,
            reference: reference_tail,
        };
        (head, tail)
    }
}

/// State of all particles on this engine.
#[derive(Clone, Debug, Default)]
pub struct ParticleStore {
    /// Global id of each particle.
    pub id: Vec<i64>,
    /// Centre [m].
    pub pos: Vec<Vec3>,
    /// Velocity [m/s].
    pub vel: Vec<Vec3>,
    /// Angular velocity [rad/s].
    pub omega: Vec<Vec3>,
    /// Radius [m].
    pub radius: Vec<Real>,
    /// Mass [kg].
    pub mass: Vec<Real>,
    /// Moment of inertia of the solid sphere [kg m^2].
    pub inertia: Vec<Real>,
    /// Force accumulated in the current step [N].
    pub force: Vec<Vec3>,
    /// Torque accumulated in the current step [N m].
    pub torque: Vec<Vec3>,
    /// Tangential springs of the wall contacts.
    pub wall_springs: WallSprings,
    /// What the gas does to each particle; empty unless the scene is coupled
    /// to a gas phase (see [`ParticleStore::enable_gas`]).
    pub gas: Vec<GasState>,
    /// Whether particles carry a gas state.
    gas_enabled: bool,
}

impl ParticleStore {
    /// The particles cut into runs of the lengths `lengths` (which add up to
    /// the number of particles), each with its part of `reference` (the
    /// centres at the pair list's build, one for each particle, if any).
    pub fn runs_mut<'a>(
        &'a mut self,
        lengths: impl Iterator<Item = usize>,
        reference: Option<&'a [Vec3]>,
    ) -> Vec<ParticleRun<'a>> {
        let n = self.len();
        let reference = reference.filter(|r| r.len() == n);
        let with_gas = !self.gas.is_empty();
        let (mut pos, mut vel, mut omega) =
            (&mut self.pos[..], &mut self.vel[..], &mut self.omega[..]);
        let (mut force, mut torque) = (&mut self.force[..], &mut self.torque[..]);
        let (mut radius, mut gas) = (&self.radius[..], &mut self.gas[..]);
        // each array's run taken off its front
        fn front<'s, T>(rest: &mut &'s mut [T], len: usize) -> &'s mut [T] {
            let (run, tail) = std::mem::take(rest).split_at_mut(len);
            *rest = tail;
            run
        }
        let mut runs = Vec::new();
        let mut lo = 0;
        for len in lengths {
            let (run_radius, tail) = radius.split_at(len);
            radius = tail;
            runs.push(ParticleRun {
                lo,
                pos: front(&mut pos, len),
                vel: front(&mut vel, len),
                omega: front(&mut omega, len),
                force: front(&mut force, len),
                torque: front(&mut torque, len),
                radius: run_radius,
                gas: if with_gas {
                    front(&mut gas, len)
                } else {
                    &mut []
                },
                reference: reference.map(|r| &r[lo..lo + len]),
            });
            lo += len;
        }
        debug_assert_eq!(lo, n);
        runs
    }

    /// The radius [m] and mass [kg] of every particle, when all are alike
    /// to the last bit (a monodisperse packing of one material); `None`
    /// otherwise, or without particles.
    pub fn uniform_sizes(&self) -> Option<(Real, Real)> {
        let (&r, &m) = (self.radius.first()?, self.mass.first()?);
        let alike = self.radius.iter().all(|x| x.to_bits() == r.to_bits())
            && self.mass.iter().all(|x| x.to_bits() == m.to_bits());
        alike.then_some((r, m))
    }

    /// Number of particles.
    pub fn len(&self) -> usize {
        self.id.len()
    }

    /// Whether there are none.
    pub fn is_empty(&self) -> bool {
        self.id.is_empty()
    }

    /// Append one solid sphere of density `density` [kg/m^3].
    pub fn push(
        &mut self,
        id: i64,
        pos: Vec3,
        radius: Real,
        vel: Vec3,
        omega: Vec3,
        density: Real,
    ) {
        let mass = density * 4.0 / 3.0 * PI * radius.powi(3);
        self.id.push(id);
        self.pos.push(pos);
        self.vel.push(vel);
        self.omega.push(omega);
        self.radius.push(radius);
        self.mass.push(mass);
        self.inertia.push(0.4 * mass * radius * radius);
        self.force.push(Vec3::zeros());
        self.torque.push(Vec3::zeros());
        if self.gas_enabled {
            self.gas.push(GasState::default());
        }
    }

    /// Keep the first `n` particles only (a decomposed run's ghosts, which
    /// follow the owned particles, dropped). The wall springs of the rest go
    /// too.
    pub fn truncate(&mut self, n: usize) {
        if n >= self.len() {
            return;
        }
        self.id.truncate(n);
        self.pos.truncate(n);
        self.vel.truncate(n);
        self.omega.truncate(n);
        self.radius.truncate(n);
        self.mass.truncate(n);
        self.inertia.truncate(n);
        self.force.truncate(n);
        self.torque.truncate(n);
        if self.gas_enabled {
            self.gas.truncate(n);
        }
        let n = n as u32;
        self.wall_springs.renumber(|i| (i < n).then_some(i));
    }

    /// Give every particle, present and future, a gas state.
    pub fn enable_gas(&mut self) {
        self.gas_enabled = true;
        self.gas.resize(self.len(), GasState::default());
    }

    /// Whether particles carry a gas state.
    pub fn has_gas(&self) -> bool {
        self.gas_enabled
    }

    /// Remove every particle whose id is in `ids` (sorted or not); order of
    /// the others is kept. Returns how many were removed.
    pub fn remove_ids(&mut self, ids: &[i64]) -> usize {
        if ids.is_empty() {
            return 0;
        }
        let mut gone: Vec<i64> = ids.to_vec();
        gone.sort_unstable();
        let keep: Vec<bool> = self
            .id
            .iter()
            .map(|i| gone.binary_search(i).is_err())
            .collect();
        let before = self.len();
        retain(&mut self.id, &keep);
        retain(&mut self.pos, &keep);
        retain(&mut self.vel, &keep);
        retain(&mut self.omega, &keep);
        retain(&mut self.radius, &keep);
        retain(&mut self.mass, &keep);
        retain(&mut self.inertia, &keep);
        retain(&mut self.force, &keep);
        retain(&mut self.torque, &keep);
        let mut new_index = Vec::with_capacity(keep.len());
        let mut kept = 0u32;
        for &k in &keep {
            new_index.push(k.then_some(kept));
            kept += k as u32;
        }
        self.wall_springs.renumber(|i| new_index[i as usize]);
        if self.gas_enabled {
            retain(&mut self.gas, &keep);
        }
        before - self.len()
    }

    /// Reorder: the particle now at `order[k]` moves to index k.
    pub fn permute(&mut self, order: &[usize]) {
        debug_assert_eq!(order.len(), self.len());
        permute(&mut self.id, order);
        permute(&mut self.pos, order);
        permute(&mut self.vel, order);
        permute(&mut self.omega, order);
        permute(&mut self.radius, order);
        permute(&mut self.mass, order);
        permute(&mut self.inertia, order);
        permute(&mut self.force, order);
        permute(&mut self.torque, order);
        let mut new_index = vec![0u32; order.len()];
        for (k, &i) in order.iter().enumerate() {
            new_index[i] = k as u32;
        }
        self.wall_springs.renumber(|i| Some(new_index[i as usize]));
        if self.gas_enabled {
            permute(&mut self.gas, order);
        }
    }

    /// Translational plus rotational kinetic energy [J].
    pub fn kinetic_energy(&self) -> Real {
        (0..self.len())
            .map(|i| {
                0.5 * self.mass[i] * self.vel[i].norm_squared()
                    + 0.5 * self.inertia[i] * self.omega[i].norm_squared()
            })
            .sum()
    }

    /// Largest radius [m], zero when empty.
    pub fn max_radius(&self) -> Real {
        self.radius.iter().copied().fold(0.0, Real::max)
    }
}

fn retain<T: Copy>(v: &mut Vec<T>, keep: &[bool]) {
    let mut k = keep.iter();
    v.retain(|_| *k.next().unwrap_or(&false));
}

/// `v` in the order `order` (an index of `v` for each place), gathered in
/// parallel chunks.
fn permute<T: Copy + Send + Sync>(v: &mut Vec<T>, order: &[usize]) {
    let reordered: Vec<T> = order
        .par_iter()
        .with_min_len(PERMUTE_CHUNK)
        .map(|&i| v[i])
        .collect();
    *v = reordered;
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn mass_inertia_removal_and_permutation() {
        let mut s = ParticleStore::default();
        for i in 0..4 {
            s.push(
                10 + i,
                Vec3::new(i as Real, 0.0, 0.0),
                0.5,
                Vec3::x(),
                Vec3::zeros(),
                1000.0,
            );
        }
        let m = 1000.0 * 4.0 / 3.0 * PI * 0.125;
        assert!((s.mass[0] - m).abs() < 1e-12);
        assert!((s.inertia[0] - 0.4 * m * 0.25).abs() < 1e-12);
        assert_eq!(s.remove_ids(&[13, 11, 99]), 2);
        assert_eq!(s.id, vec![10, 12]);
        assert_eq!(s.pos[1].x, 2.0);
        assert!((s.kinetic_energy() - m).abs() < 1e-12);
        s.permute(&[1, 0]);
        assert_eq!(s.id, vec![12, 10]);
        assert_eq!(s.pos[0].x, 2.0);
    }
}
