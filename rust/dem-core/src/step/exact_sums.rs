//! Exact sums of the pair forces and torque arms on each particle: in fixed
//! point (integers), so that any order of the additions gives the same bits.
//!
//! A particle's pair forces are summed in an order that depends on the
//! particles' order and on the cuts of the pass's blocks (which block a pair
//! falls in, which forces are owed to another block). Summed in floating
//! point, another order gives other bits: a shuffled input file, or an MPI
//! rank holding some of the particles with ghost copies of its neighbours'.
//! Integer addition is associative, so the pair pass sums each particle's
//! pair forces and torque arms (`n̂ × f`, rolling torques as `−M / r`: force
//! units) in integers, and turns each sum into a [`Real`] once, when its
//! block is closed, before gravity and the wall and gas forces are added in
//! their fixed order.
//!
//! # Representation
//!
//! Each component of a contribution f [N] is taken in units of a resolution
//! q [N], x = f / q, as two integer words: hi = round(x 2^-44) and
//! lo = round(x − hi 2^44), ties to even, so that x ≈ hi 2^44 + lo to
//! within q / 2. Both are exact in f64 (q and 2^44 are powers of two; the
//! remainder x − hi 2^44 is a multiple of x's ulp below 2^43), and both
//! roundings are odd functions: the words of −f are the negated words of f.
//! So a pair's force is converted once and its negated words go to the
//! other particle, and a force owed to another block, converted there, gives
//! that block's particle the very words. A particle's sums are the sums of
//! its contributions' words (i64, each word summed on its own); its force is
//! (Σhi 2^44 + Σlo) q, rounded once to a [`Real`] (twice only when a word's
//! sum reaches 2^53, beyond 128 contributions of the largest size: still the
//! same bits for any order).
//!
//! The roundings use the 1.5 × 2^52 rounder (adding it to a number below
//! 2^51 in magnitude leaves that number rounded to an integer in the low
//! bits of the mantissa), not `round`, a library call on x86-64 without
//! SSE 4.1, nor the saturating `as` casts: a few packed additions and
//! subtractions for the four lanes of a vector (x, y, z, and z again, so
//! that a vector's words are one packed operation of four lanes).
//!
//! # Resolution and range
//!
//! The resolution is each particle's own, from its mass m:
//! q = 2^(e − 56) N with 2^e ≤ m / (1 kg) < 2^(e + 1), a power of two
//! derived from the particle alone, so that it is the same on every rank
//! and for its ghost copies (no reduction over the particles), and it
//! follows each particle's force scale in a polydisperse bed. A particle of
//! mass m feels its weight m g (g ≈ 9.81 m/s², at least 8 m/s² × 2^e kg),
//! whose ulp is at least 2^(e − 49) N: each contribution's error, at most
//! q / 2 = 2^(e − 57) N, is below 1/256 of that ulp, and far below the ulp
//! of the contact forces that carry a bed.
//!
//! A contribution (each component) must be below 2^90 q = 2^(e + 34) N in
//! magnitude, at least 2^33 m × 1 m/s² ≈ 8.8 × 10^8 times the particle's
//! weight. Then |hi| ≤ 2^46 and |lo| ≤ 2^43: the i64 sums hold 2^17
//! contributions of the largest size (more than the contacts any sphere can
//! have with spheres a hundredth of its size). The pair pass tests the
//! range once a batch of pairs (the sum of the magnitudes of each lane's
//! components), each pair only when that fails. A contribution beyond the
//! range, or not finite, is counted in the fourth lane of the particle's
//! force's `lo` word (which then differs from z's by the count), and the
//! particle's force and torque come out NaN (never a wrapped integer): the
//! scene then stops with the particle's non-finite position, the error of
//! a step too long for the scene, as before.

use crate::math::{Real, Vec3};

/// 1.5 × 2^52: a number below 2^51 in magnitude plus this is that number
/// rounded to an integer (to nearest, ties to even), which the low bits of
/// the sum's mantissa hold.
const ROUNDER: Real = 1.5 * power_of_two(52);

/// The bits of [`ROUNDER`], as an integer.
const ROUNDER_BITS: i64 = ROUNDER.to_bits() as i64;

/// 2^44: the weight of a `hi` word in units of the resolution.
const SPLIT: Real = power_of_two(44);

/// 2^-44.
const PER_SPLIT: Real = power_of_two(-44);

/// 2^90: the largest magnitude of a contribution, in units of the resolution.
const LIMIT: Real = power_of_two(90);

/// How many binary orders of magnitude the resolution is below the mass
/// [kg] × 1 m/s².
const BELOW_MASS: u64 = 56;

/// 2^`k` (for |k| < 1023).
const fn power_of_two(k: i64) -> Real {
    Real::from_bits(((1023 + k) as u64) << 52)
}

const _: () = assert!(SPLIT * PER_SPLIT == 1.0 && LIMIT * PER_SPLIT < ROUNDER / 3.0);

/// Units [N] (the resolution q) and its inverse of the exact sums of a
/// particle of mass `mass` [kg] (see the module's docs).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Unit {
    /// q [N].
    pub unit: Real,
    /// 1 / q [1/N].
    pub per_unit: Real,
}

impl Unit {
    /// The resolution of the sums of a particle of mass `mass` [kg]: 2^-56 N
    /// times `mass` rounded down to a power of two. (Masses are positive and
    /// far from the ends of the range of a [`Real`].)
    #[inline(always)]
    pub fn of_mass(mass: Real) -> Self {
        // the exponent field of the mass, and the power of two of the unit
        let field = (mass.to_bits() >> 52) & 0x7ff;
        debug_assert!(mass > 0.0 && (BELOW_MASS + 1..2047).contains(&field));
        Self {
            unit: Real::from_bits((field - BELOW_MASS) << 52),
            per_unit: Real::from_bits((2 * 1023 + BELOW_MASS - field) << 52),
        }
    }
}

/// Whether a contribution of magnitude `size` [N] (at least that of each
/// of its components) is within the range in units of 1 / `per_unit` [N]
/// (NaN is not).
#[inline(always)]
pub fn within_range(size: Real, per_unit: Real) -> bool {
    size * per_unit < LIMIT
}

/// A vector in fixed point: lanes x, y, z of the `hi` and `lo` words (see
/// the module's docs), and a fourth lane that repeats z's words (so that a
/// vector is one packed operation of four lanes), but in a sum that has
/// counted a contribution out of range: then its `lo` word differs from
/// z's by the count.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Fixed3 {
    /// Words of weight 2^44 units.
    pub hi: [i64; 4],
    /// Words of weight one unit.
    pub lo: [i64; 4],
}

impl Fixed3 {
    /// Zero.
    pub const ZERO: Self = Self {
        hi: [0; 4],
        lo: [0; 4],
    };

    /// The words of `v` [N] in units of 1 / `per_unit` [N] (wrong beyond the
    /// range: see [`within_range`]).
    #[inline(always)]
    pub fn of(v: &Vec3, per_unit: Real) -> Self {
        let x = [
            v.x * per_unit,
            v.y * per_unit,
            v.z * per_unit,
            v.z * per_unit,
        ];
        let (mut hi, mut lo) = ([0; 4], [0; 4]);
        for c in 0..4 {
            let rounded = x[c] * PER_SPLIT + ROUNDER;
            let rest = x[c] - (rounded - ROUNDER) * SPLIT;
            hi[c] = rounded.to_bits() as i64 - ROUNDER_BITS;
            lo[c] = (rest + ROUNDER).to_bits() as i64 - ROUNDER_BITS;
        }
        Self { hi, lo }
    }

    /// Whether `v` [N] is within the range in units of 1 / `per_unit` [N].
    #[inline(always)]
    pub fn fits(v: &Vec3, per_unit: Real) -> bool {
        v.iter().all(|&c| within_range(c.abs(), per_unit))
    }

    /// Add `x` (each word on its own: any order of additions gives the same).
    #[inline(always)]
    pub fn add(&mut self, x: &Self) {
        for c in 0..4 {
            self.hi[c] += x.hi[c];
            self.lo[c] += x.lo[c];
        }
    }

    /// Take `x` off (the negated words: exactly the words of minus what
    /// `x` holds).
    #[inline(always)]
    pub fn sub(&mut self, x: &Self) {
        for c in 0..4 {
            self.hi[c] -= x.hi[c];
            self.lo[c] -= x.lo[c];
        }
    }

    /// The sum as a vector [N], in units of `unit` [N] (rounded once), and
    /// zero left in its place.
    #[inline(always)]
    pub fn take_vector(&mut self, unit: Real) -> Vec3 {
        let (hi, lo) = (self.hi, self.lo);
        *self = Self::ZERO;
        let c = |c: usize| (hi[c] as Real * SPLIT + lo[c] as Real) * unit;
        Vec3::new(c(0), c(1), c(2))
    }
}

/// The exact sums of one particle's pair forces and torque arms.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct ExactSums {
    /// Sum of the pair forces (and, in its fourth lane, the count of
    /// contributions out of range).
    pub force: Fixed3,
    /// Sum of n̂ × f over the contacts (torque arms).
    pub arm: Fixed3,
}

impl ExactSums {
    /// None yet.
    pub const ZERO: Self = Self {
        force: Fixed3::ZERO,
        arm: Fixed3::ZERO,
    };

    /// Count a contribution out of range: the sums come out NaN.
    #[inline(always)]
    pub fn poison(&mut self) {
        self.force.lo[3] += 1;
    }

    /// Add a contribution owed by another block: force `force` and arm
    /// `arm` [N], in units of 1 / `per_unit`.
    #[inline(always)]
    pub fn add_owed(&mut self, force: &Vec3, arm: &Vec3, per_unit: Real) {
        self.force.add(&Fixed3::of(force, per_unit));
        self.arm.add(&Fixed3::of(arm, per_unit));
        if !(Fixed3::fits(force, per_unit) && Fixed3::fits(arm, per_unit)) {
            self.poison();
        }
    }

    /// The force and the sum of arms [N] in units of `unit` [N], NaN if a
    /// contribution was out of range; zero left in their place.
    #[inline(always)]
    pub fn take_vectors(&mut self, unit: Real) -> (Vec3, Vec3) {
        let poisoned = self.force.lo[3] != self.force.lo[2];
        let (force, arm) = (self.force.take_vector(unit), self.arm.take_vector(unit));
        if poisoned {
            let nan = Vec3::repeat(Real::NAN);
            return (nan, nan);
        }
        (force, arm)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Exact value of the words in units (as i128).
    fn value(x: &Fixed3, c: usize) -> i128 {
        i128::from(x.hi[c]) * (1 << 44) + i128::from(x.lo[c])
    }

    /// The words are the value rounded to the unit, negation gives the
    /// negated words, and any order of the additions the same sums.
    #[test]
    fn words_round_and_negate_exactly() {
        let mut rng = crate::math::SplitMix64::new(5);
        let unit = Unit::of_mass(1.3e-6);
        assert_eq!(unit.unit * unit.per_unit, 1.0);
        assert!(unit.unit <= 1.3e-6 * 2f64.powi(-56) && 1.3e-6 * 2f64.powi(-57) < unit.unit);
        let mut parts = Vec::new();
        for k in 0..2000 {
            // magnitudes from 1e-25 N to 1e3 N (the range is 2^14 N), of both signs
            let scale = 10f64.powf(-25.0 + 28.0 * rng.next_unit());
            let mut u = || scale * (2.0 * rng.next_unit() - 1.0);
            let v = Vec3::new(u(), u(), if k % 7 == 0 { 0.0 } else { u() });
            let x = Fixed3::of(&v, unit.per_unit);
            assert!(Fixed3::fits(&v, unit.per_unit), "{v:?}");
            assert_eq!((x.hi[3], x.lo[3]), (x.hi[2], x.lo[2]));
            let mut minus = Fixed3::ZERO;
            minus.sub(&x);
            assert_eq!(Fixed3::of(&-v, unit.per_unit), minus, "{v:?}");
            for c in 0..3 {
                let exact = v[c] * unit.per_unit;
                let err = (value(&x, c) as f64 - exact).abs();
                // (the value in f64 rounds beyond 2^53 units)
                assert!(err <= 0.5 + exact.abs() * 2f64.powi(-52), "{v:?}: {err}");
            }
            parts.push(x);
        }
        let sum = |parts: &[Fixed3]| {
            let mut s = Fixed3::ZERO;
            parts.iter().for_each(|x| s.add(x));
            s
        };
        let forward = sum(&parts);
        parts.reverse();
        assert_eq!(forward, sum(&parts));
        parts.swap(3, 1000);
        assert_eq!(forward, sum(&parts));
    }

    /// A contribution beyond the range, or not finite, makes the sums NaN;
    /// the largest in range does not, and sums of words beyond 2^51 (many
    /// of the largest contributions) come out as their exact value rounded
    /// once. Each sum is left zero.
    #[test]
    fn beyond_the_range_is_nan() {
        let unit = Unit::of_mass(1.0);
        let largest = LIMIT * unit.unit * (1.0 - 1e-15);
        let mut s = ExactSums::ZERO;
        let v = Vec3::new(largest, -largest, 0.0);
        s.add_owed(&v, &Vec3::zeros(), unit.per_unit);
        assert_eq!(s.take_vectors(unit.unit).0, v);
        assert_eq!(s, ExactSums::ZERO);
        for _ in 0..100 {
            s.add_owed(&v, &(v * 0.3), unit.per_unit);
        }
        let exact = i128::from(s.force.hi[0]) * (1 << 44) + i128::from(s.force.lo[0]);
        assert!(s.force.hi[0] > 1 << 51);
        let (f, t) = s.take_vectors(unit.unit);
        assert_eq!(f.x, exact as Real * unit.unit);
        assert_eq!(f.y, -f.x);
        assert!((t.x / f.x - 0.3).abs() < 1e-15);
        for bad in [
            LIMIT * unit.unit,
            -LIMIT * unit.unit,
            Real::INFINITY,
            Real::NAN,
        ] {
            let mut s = ExactSums::ZERO;
            s.add_owed(&Vec3::new(0.0, 1.0, 1.0), &Vec3::zeros(), unit.per_unit);
            let w = Vec3::new(0.0, bad, 1.0);
            assert!(!Fixed3::fits(&w, unit.per_unit));
            s.add_owed(&w, &Vec3::zeros(), unit.per_unit);
            s.add_owed(&Vec3::zeros(), &w, unit.per_unit);
            let (f, t) = s.take_vectors(unit.unit);
            assert!(f.iter().chain(t.iter()).all(|c| c.is_nan()), "{bad}");
            assert_eq!(s, ExactSums::ZERO);
        }
    }
}
