//! Time integration: velocity Verlet for translation and rotation.
//!
//! A step of length h is kick (half), drift, forces, kick (half). Forces that
//! depend on velocity (dashpots) see the half-step velocity, as in LAMMPS's
//! `fix nve/sphere`. The scheme is symplectic and second order for
//! conservative forces.

use crate::math::{as_flat, as_flat_mut, Real, Vec3};
use crate::particles::{ParticleRun, ParticleStore};
use rayon::prelude::*;

/// Particles per parallel task. Each particle's update is its own, so the
/// result does not depend on it; small enough that 1e4 particles make 20
/// tasks, an even share for two threads (the pair pass's blocks of 2048 would
/// make 5).
pub(crate) const CHUNK: usize = 512;

/// h / 2m and h / 2I of every particle, for steps of length h: worked out
/// once for a run of steps (and again whenever the particles are put in
/// another order), not twice a step. Each is held three times over, once
/// for each component of the velocity it scales, so that the kicks run over
/// flat arrays of components in packed arithmetic; when every particle has
/// the same mass and radius, the two factors are held once for all (no
/// array read a step).
#[derive(Clone, Debug, Default)]
pub struct HalfKicks {
    /// h / 2m for each velocity component [s/kg] (empty when alike).
    per_mass: Vec<Real>,
    /// h / 2I for each angular velocity component [s/(kg m²)] (empty when
    /// alike).
    per_inertia: Vec<Real>,
    /// h / 2m and h / 2I of every particle, when they are all alike.
    alike: Option<(Real, Real)>,
}

impl HalfKicks {
    /// The factors of the particles of `p` for steps of length `h` [s].
    pub fn set(&mut self, p: &ParticleStore, h: Real) {
        self.per_mass.clear();
        self.per_inertia.clear();
        // (the inertia follows from the radius and mass, alike too)
        self.alike = p
            .uniform_sizes()
            .map(|(_, m)| (0.5 * h / m, 0.5 * h / p.inertia[0]));
        if self.alike.is_none() {
            let thrice = |x: Real| [x; 3];
            self.per_mass
                .extend(p.mass.iter().flat_map(|m| thrice(0.5 * h / m)));
            self.per_inertia
                .extend(p.inertia.iter().flat_map(|j| thrice(0.5 * h / j)));
        }
    }

    /// Whether they are the factors of `n` particles.
    fn serve(&self, n: usize) -> bool {
        self.alike.is_some() || self.per_mass.len() == 3 * n
    }
}

/// The half kicks (and the drift) that follow the forces of an instant.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum AfterForces {
    /// The closing half kick of a step and the opening half kick and drift
    /// of the next.
    KickKickDrift,
    /// The closing half kick of the last step of a run.
    Kick,
}

/// The kicks `then` on the particles of `run` with their forces (see
/// [`kicks_and_drift`]). Returns the largest squared distance of a drifted
/// particle from its reference [m²] (zero without a drift or reference).
pub fn kick_run(run: &mut ParticleRun<'_>, kicks: &HalfKicks, h: Real, then: AfterForces) -> Real {
    match then {
        AfterForces::KickKickDrift => kick_run_with::<2, true>(run, kicks, h),
        AfterForces::Kick => kick_run_with::<1, false>(run, kicks, h),
    }
}

/// The two halves of a step meet here: `HALF_KICKS` half kicks (one, or two
/// where the end of one step and the start of the next are done in one pass)
/// with the current forces, then the drift if `DRIFT`. With gas, the drag
/// in those forces is counted into each particle's impulse for each half
/// step in the same loop. Returns the largest squared distance of a drifted
/// particle from its reference (the pair list's build positions) [m²], zero
/// without, so that the rebuild check needs no pass of its own.
fn kick_run_with<const HALF_KICKS: usize, const DRIFT: bool>(
    run: &mut ParticleRun<'_>,
    kicks: &HalfKicks,
    h: Real,
) -> Real {
    let (lo, hi) = (run.lo, run.lo + run.pos.len());
    for g in run.gas.iter_mut() {
        for _ in 0..HALF_KICKS {
            g.drag_impulse += g.drag_force * (0.5 * h);
        }
    }
    let (fx, tx) = (as_flat(run.force), as_flat(run.torque));
    let (xs, vs, ws) = (
        as_flat_mut(run.pos),
        as_flat_mut(run.vel),
        as_flat_mut(run.omega),
    );
    match kicks.alike {
        Some((kv, kw)) => kick_components::<HALF_KICKS, DRIFT, SameFactor>(
            [xs, vs, ws],
            [fx, tx],
            [SameFactor(kv), SameFactor(kw)],
            h,
        ),
        None => kick_components::<HALF_KICKS, DRIFT, &[Real]>(
            [xs, vs, ws],
            [fx, tx],
            [
                &kicks.per_mass[3 * lo..3 * hi],
                &kicks.per_inertia[3 * lo..3 * hi],
            ],
            h,
        ),
    }
    let mut moved: Real = 0.0;
    if let (true, Some(r)) = (DRIFT, run.reference) {
        for (x, r) in run.pos.iter().zip(r) {
            // (no NaN to pass over: a plain comparison)
            let d2 = (x - r).norm_squared();
            moved = if d2 > moved { d2 } else { moved };
        }
    }
    moved
}

/// [`kick_run_with`] over all particles, in parallel tasks of [`CHUNK`].
fn kicks_and_drift<const HALF_KICKS: usize, const DRIFT: bool>(
    p: &mut ParticleStore,
    kicks: &HalfKicks,
    h: Real,
    reference: Option<&[Vec3]>,
) -> Real {
    let n = p.len();
    assert!(kicks.serve(n), "half kicks of other particles");
    let lengths = (0..n).step_by(CHUNK).map(|lo| CHUNK.min(n - lo));
    p.runs_mut(lengths, reference)
        .into_par_iter()
        .map(|mut run| kick_run_with::<HALF_KICKS, DRIFT>(&mut run, kicks, h))
        .reduce(|| 0.0, Real::max)
}

/// The half-kick factor of each component of a run's velocities.
trait ComponentFactors: Copy {
    /// Those of the first `m` components.
    fn first(self, m: usize) -> Self;
    /// That of component `k`.
    fn at(self, k: usize) -> Real;
}

/// One factor for each component.
impl ComponentFactors for &[Real] {
    #[inline(always)]
    fn first(self, m: usize) -> Self {
        &self[..m]
    }

    #[inline(always)]
    fn at(self, k: usize) -> Real {
        self[k]
    }
}

/// The same factor for every component: particles all alike.
#[derive(Clone, Copy)]
struct SameFactor(Real);

impl ComponentFactors for SameFactor {
    #[inline(always)]
    fn first(self, _: usize) -> Self {
        self
    }

    #[inline(always)]
    fn at(self, _: usize) -> Real {
        self.0
    }
}

/// The kicks and drift of [`kicks_and_drift`] component by component: the
/// very sums of a particle's vectors, in a loop the compiler packs. The
/// centres, velocities and angular velocities are updated in place from the
/// force and torque components with the half-kick factors of each (h/2m,
/// h/2I); the same bits whichever way the factors are held.
///
/// Compiled a second time for processors with AVX2, chosen at run time (four
/// components to an instruction instead of two; no fused multiply–add, so
/// the same bits).
#[multiversion::multiversion(targets("x86_64+avx+avx2"))]
fn kick_components<const HALF_KICKS: usize, const DRIFT: bool, K: ComponentFactors>(
    [xs, vs, ws]: [&mut [Real]; 3],
    [fx, tx]: [&[Real]; 2],
    [kv, kw]: [K; 2],
    h: Real,
) {
    // slices of one length: one bounds check serves them all
    let m = vs.len();
    let (xs, ws) = (&mut xs[..m], &mut ws[..m]);
    let (fx, tx) = (&fx[..m], &tx[..m]);
    let (kv, kw) = (kv.first(m), kw.first(m));
    for k in 0..m {
        // (each half kick on its own: the same sums as two passes)
        for _ in 0..HALF_KICKS {
            vs[k] += fx[k] * kv.at(k);
            ws[k] += tx[k] * kw.at(k);
        }
        if DRIFT {
            xs[k] += vs[k] * h;
        }
    }
}

/// First half of a step: half kick with the current forces, then the full
/// drift. Returns the largest squared displacement from `reference` [m²].
pub fn kick_drift(
    p: &mut ParticleStore,
    kicks: &HalfKicks,
    h: Real,
    reference: Option<&[Vec3]>,
) -> Real {
    kicks_and_drift::<1, true>(p, kicks, h, reference)
}

#[cfg(test)]
/// Second half of a step: half kick with the new forces.
pub fn kick(p: &mut ParticleStore, kicks: &HalfKicks, h: Real) {
    kicks_and_drift::<1, false>(p, kicks, h, None);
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
        let mut kicks = HalfKicks::default();
        kicks.set(&p, h);
        for _ in 0..1000 {
            p.force[0] = g * p.mass[0];
            kick_drift(&mut p, &kicks, h, None);
            p.force[0] = g * p.mass[0];
            kick(&mut p, &kicks, h);
        }
        let t: Real = 1.0;
        assert!((p.pos[0].z - (-0.5 * 9.81 * t * t)).abs() < 1e-9);
        assert!((p.pos[0].x - 1.0).abs() < 1e-12);
        assert!((p.vel[0].z + 9.81).abs() < 1e-12);
    }
}
