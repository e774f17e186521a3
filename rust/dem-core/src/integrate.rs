//! Time integration: velocity Verlet for translation and rotation.
//!
//! A step of length h is kick (half), drift, forces, kick (half). Forces that
//! depend on velocity (dashpots) see the half-step velocity, as in LAMMPS's
//! `fix nve/sphere`. The scheme is symplectic and second order for
//! conservative forces.

use crate::coupling::GasState;
use crate::math::{Real, Vec3};
use crate::particles::ParticleStore;
use rayon::iter::Either;
use rayon::prelude::*;

/// Particles per parallel task: the pair pass's block
/// ([`crate::forces::PAIR_BLOCK`]). Once the other passes run in threads too,
/// the thread that summed a block's forces has its arrays at hand (at 1e4
/// particles on two cores: 0.25–0.39 ms a step against 0.37–0.41 ms with
/// one task of 65536, measured faster before the other passes were split).
pub(crate) const CHUNK: usize = crate::forces::PAIR_BLOCK;

/// Half kick of one particle with its force `f` and torque `t`.
#[inline(always)]
fn half_kick(v: &mut Vec3, w: &mut Vec3, f: &Vec3, t: &Vec3, mass: Real, inertia: Real, h: Real) {
    *v += f * (0.5 * h / mass);
    *w += t * (0.5 * h / inertia);
}

/// Each task's gas records (`None` without gas), alongside its particles.
fn gas_chunks(
    gas: &mut [GasState],
    particles: usize,
) -> impl IndexedParallelIterator<Item = Option<&mut [GasState]>> {
    if gas.is_empty() {
        Either::Left((0..particles.div_ceil(CHUNK)).into_par_iter().map(|_| None))
    } else {
        Either::Right(gas.par_chunks_mut(CHUNK).map(Some))
    }
}

/// First half: half kick with the current forces, then the full drift. With
/// gas, the drag in those forces is counted into each particle's impulse for
/// the half step, in the same loop (one pass over the particles, not two).
pub fn kick_drift(p: &mut ParticleStore, h: Real) {
    let ParticleStore {
        pos,
        vel,
        omega,
        mass,
        inertia,
        force,
        torque,
        gas,
        ..
    } = p;
    let n = pos.len();
    pos.par_chunks_mut(CHUNK)
        .zip(vel.par_chunks_mut(CHUNK))
        .zip(omega.par_chunks_mut(CHUNK))
        .zip(gas_chunks(gas, n))
        .enumerate()
        .for_each(|(c, (((x, v), w), mut g))| {
            let lo = c * CHUNK;
            for k in 0..x.len() {
                let i = lo + k;
                if let Some(g) = g.as_deref_mut() {
                    g[k].drag_impulse += g[k].drag_force * (0.5 * h);
                }
                half_kick(
                    &mut v[k], &mut w[k], &force[i], &torque[i], mass[i], inertia[i], h,
                );
                x[k] += v[k] * h;
            }
        });
}

/// Second half: half kick with the new forces (and, with gas, their drag
/// counted into the impulse for the half step).
pub fn kick(p: &mut ParticleStore, h: Real) {
    let ParticleStore {
        vel,
        omega,
        mass,
        inertia,
        force,
        torque,
        gas,
        ..
    } = p;
    let n = vel.len();
    vel.par_chunks_mut(CHUNK)
        .zip(omega.par_chunks_mut(CHUNK))
        .zip(gas_chunks(gas, n))
        .enumerate()
        .for_each(|(c, ((v, w), mut g))| {
            let lo = c * CHUNK;
            for k in 0..v.len() {
                let i = lo + k;
                if let Some(g) = g.as_deref_mut() {
                    g[k].drag_impulse += g[k].drag_force * (0.5 * h);
                }
                half_kick(
                    &mut v[k], &mut w[k], &force[i], &torque[i], mass[i], inertia[i], h,
                );
            }
        });
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Free fall under constant force is integrated exactly.
    #[test]
    fn free_fall_is_exact() {
        let mut p = ParticleStore::default();
        p.push(
            0,
            Vec3::zeros(),
            0.1,
            Vec3::new(1.0, 0.0, 0.0),
            Vec3::zeros(),
            1000.0,
        );
        let g = Vec3::new(0.0, 0.0, -9.81);
        let h = 1e-3;
        for _ in 0..1000 {
            p.force[0] = g * p.mass[0];
            kick_drift(&mut p, h);
            p.force[0] = g * p.mass[0];
            kick(&mut p, h);
        }
        let t: Real = 1.0;
        assert!((p.pos[0].z - (-0.5 * 9.81 * t * t)).abs() < 1e-9);
        assert!((p.pos[0].x - 1.0).abs() < 1e-12);
        assert!((p.vel[0].z + 9.81).abs() < 1e-12);
    }
}
