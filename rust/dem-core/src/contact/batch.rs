//! Pair contacts in batches of [`LANES`], held field by field ("lanes").
//!
//! The pair pass gathers the touching pairs of the Verlet list into a batch,
//! then computes their kinematics and forces lane by lane, in loops without
//! branches that the compiler turns into packed (SIMD) arithmetic: one packed
//! square root or division serves several contacts, and the contacts of a
//! batch overlap instead of waiting on each other's long chains of divisions
//! and roots. Each lane does the very operations, in the very order, of the
//! scalar [`crate::contact::ContactLaw::force`], so the results are the same
//! to the last bit.

use super::ContactKinematics;
use crate::math::{Real, Vec3};

/// Contacts in a batch.
pub const LANES: usize = 8;

/// One quantity for each contact of a batch.
pub type Lane = [Real; LANES];

/// A 3-vector for each contact of a batch: `v[0][l]` is the x of lane l.
pub type Lane3 = [Lane; 3];

/// The touching pairs of a batch: what was gathered of their particles,
/// their kinematics, springs and forces.
#[derive(Clone, Debug)]
pub struct ContactBatch {
    /// Lanes in use (the others hold harmless values).
    pub len: usize,
    /// Whether every lane has the same radii and masses, with its effective
    /// radius and mass filled in once (see [`Self::alike`]): the kinematics
    /// then leave them, and a law may work out once what depends on them
    /// alone.
    pub sizes_alike: bool,
    /// Position of the first particle relative to the second [m].
    pub d: Lane3,
    /// Radii [m].
    pub radius_a: Lane,
    /// Radii [m].
    pub radius_b: Lane,
    /// Masses [kg].
    pub mass_a: Lane,
    /// Masses [kg].
    pub mass_b: Lane,
    /// Velocity of the first particle relative to the second [m/s].
    pub dv: Lane3,
    /// Angular velocities [rad/s].
    pub omega_a: Lane3,
    /// Angular velocities [rad/s].
    pub omega_b: Lane3,
    /// Overlap δ [m].
    pub overlap: Lane,
    /// Unit normal from the second particle to the first.
    pub normal: Lane3,
    /// Velocity of the first surface relative to the second at the contact [m/s].
    pub rel_vel: Lane3,
    /// Effective radius [m] (set only for the laws that use it).
    pub r_eff: Lane,
    /// Effective mass [kg].
    pub m_eff: Lane,
    /// Tangential spring [m]: the last step's in, this step's out.
    pub xi: Lane3,
    /// Force on the first particle [N].
    pub force: Lane3,
    /// Elastic energy [J] (set only when asked for).
    pub energy: Lane,
    /// n̂ × force [N]: the torque on each particle is −r (n̂ × force).
    pub arm: Lane3,
    /// Overlap over the smaller diameter [-].
    pub overlap_fraction: Lane,
}

impl Default for ContactBatch {
    fn default() -> Self {
        // unit spheres a unit apart, so that unused lanes never divide by zero
        let one = [1.0; LANES];
        let zero = [0.0; LANES];
        Self {
            len: 0,
            sizes_alike: false,
            d: [one, zero, zero],
            radius_a: one,
            radius_b: one,
            mass_a: one,
            mass_b: one,
            dv: [zero; 3],
            omega_a: [zero; 3],
            omega_b: [zero; 3],
            overlap: zero,
            normal: [one, zero, zero],
            rel_vel: [zero; 3],
            r_eff: one,
            m_eff: one,
            xi: [zero; 3],
            force: [zero; 3],
            energy: zero,
            arm: [zero; 3],
            overlap_fraction: zero,
        }
    }
}

/// Vector `v` of lane `l`.
#[inline(always)]
pub fn get(v: &Lane3, l: usize) -> Vec3 {
    Vec3::new(v[0][l], v[1][l], v[2][l])
}

/// Set vector `v` of lane `l`.
#[inline(always)]
pub fn set(v: &mut Lane3, l: usize, x: &Vec3) {
    v[0][l] = x.x;
    v[1][l] = x.y;
    v[2][l] = x.z;
}

impl ContactBatch {
    /// A batch whose lanes are all of particles of radius `radius` [m] and
    /// mass `mass` [kg], their effective radius and mass worked out once:
    /// the very bits each lane's would have.
    pub fn alike(radius: Real, mass: Real) -> Self {
        Self {
            sizes_alike: true,
            radius_a: [radius; LANES],
            radius_b: [radius; LANES],
            mass_a: [mass; LANES],
            mass_b: [mass; LANES],
            r_eff: [super::effective(radius, radius); LANES],
            m_eff: [super::effective(mass, mass); LANES],
            ..Self::default()
        }
    }

    /// `of_lane(l)` for every lane l, of a quantity that depends on the
    /// lane's sizes alone (effective radius and mass): worked out once, for
    /// lane 0, when the sizes are alike.
    #[inline(always)]
    pub fn per_size<T: Copy>(&self, of_lane: impl Fn(usize) -> T) -> [T; LANES] {
        if self.sizes_alike {
            [of_lane(0); LANES]
        } else {
            std::array::from_fn(of_lane)
        }
    }

    /// Whether every lane is in use.
    pub fn is_full(&self) -> bool {
        self.len == LANES
    }

    /// Overlap, normal, relative velocity and effective mass of every lane,
    /// and the effective radius if `with_radius` (the linear law does not
    /// use it), from what was gathered; the effective radius and mass are
    /// left as they are when the sizes are alike.
    #[inline(always)]
    pub fn kinematics(&mut self, with_radius: bool) {
        for l in 0..LANES {
            let d = [self.d[0][l], self.d[1][l], self.d[2][l]];
            let dist = (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt();
            let (ra, rb) = (self.radius_a[l], self.radius_b[l]);
            // one division for the three components
            let per_dist = 1.0 / dist;
            let n = [d[0] * per_dist, d[1] * per_dist, d[2] * per_dist];
            // (ω_a r_a + ω_b r_b) × n̂
            let w = [
                self.omega_a[0][l] * ra + self.omega_b[0][l] * rb,
                self.omega_a[1][l] * ra + self.omega_b[1][l] * rb,
                self.omega_a[2][l] * ra + self.omega_b[2][l] * rb,
            ];
            let spin = [
                w[1] * n[2] - w[2] * n[1],
                w[2] * n[0] - w[0] * n[2],
                w[0] * n[1] - w[1] * n[0],
            ];
            for c in 0..3 {
                self.normal[c][l] = n[c];
                self.rel_vel[c][l] = self.dv[c][l] - spin[c];
            }
            self.overlap[l] = (ra + rb) - dist;
        }
        if self.sizes_alike {
            return;
        }
        for l in 0..LANES {
            if with_radius {
                self.r_eff[l] = super::effective(self.radius_a[l], self.radius_b[l]);
            }
            self.m_eff[l] = super::effective(self.mass_a[l], self.mass_b[l]);
        }
    }

    /// The torque arm of every lane, once the forces are known.
    #[inline(always)]
    pub fn arms(&mut self) {
        for l in 0..LANES {
            let (n, f) = (get(&self.normal, l), get(&self.force, l));
            set(&mut self.arm, l, &n.cross(&f));
        }
    }

    /// The overlap fraction of every lane.
    #[inline(always)]
    pub fn overlap_fractions(&mut self) {
        for l in 0..LANES {
            self.overlap_fraction[l] =
                self.overlap[l] / (2.0 * self.radius_a[l].min(self.radius_b[l]));
        }
    }

    /// The kinematics of lane `l`, for a law that works contact by contact.
    pub fn contact(&self, l: usize) -> ContactKinematics {
        ContactKinematics {
            overlap: self.overlap[l],
            normal: get(&self.normal, l),
            rel_vel: get(&self.rel_vel, l),
            r_eff: self.r_eff[l],
            m_eff: self.m_eff[l],
        }
    }
}

#[cfg(test)]
impl ContactBatch {
    /// Contact `k` with its spring `xi` into lane `l`; returns what `law`
    /// gives for it contact by contact over `dt`: the force, the spring and
    /// the elastic energy.
    pub fn set_contact(
        &mut self,
        l: usize,
        k: &ContactKinematics,
        xi: &Vec3,
        law: &dyn super::ContactLaw,
        dt: Real,
    ) -> (Vec3, Vec3, Real) {
        self.overlap[l] = k.overlap;
        set(&mut self.normal, l, &k.normal);
        set(&mut self.rel_vel, l, &k.rel_vel);
        self.r_eff[l] = k.r_eff;
        self.m_eff[l] = k.m_eff;
        set(&mut self.xi, l, xi);
        let mut xi_one = *xi;
        let f = law.force(k, &mut xi_one, dt);
        (f, xi_one, law.elastic_energy(k, &xi_one))
    }

    /// Assert that the full batch, through `law`'s version chosen for this
    /// processor and through `baseline` (the version for the build's
    /// target), holds to the bit the forces, springs and energies
    /// `expected` (one for each lane, in order).
    pub fn assert_versions_give(
        mut self,
        law: &dyn super::ContactLaw,
        baseline: impl Fn(&mut Self),
        dt: Real,
        expected: &[(Vec3, Vec3, Real)],
    ) {
        self.len = LANES;
        let mut base = self.clone();
        law.batch_force(&mut self, dt, true);
        baseline(&mut base);
        for b in [&self, &base] {
            for (lane, (f, xi, e)) in expected.iter().enumerate() {
                let (bf, bxi) = (get(&b.force, lane), get(&b.xi, lane));
                for c in 0..3 {
                    assert_eq!(bf[c].to_bits(), f[c].to_bits(), "{bf:?} vs {f:?}");
                    assert_eq!(bxi[c].to_bits(), xi[c].to_bits(), "{bxi:?} vs {xi:?}");
                }
                assert_eq!(b.energy[lane].to_bits(), e.to_bits());
            }
        }
    }
}
