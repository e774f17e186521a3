//! Scalar and vector aliases used throughout the engine.

/// Floating-point type of every physical quantity.
pub type Real = f64;

/// A 3-vector [SI unit of the quantity it holds].
pub type Vec3 = nalgebra::Vector3<Real>;

/// View a slice of vectors as the flat `x0 y0 z0 x1 ...` array that crosses the bridge.
pub fn as_flat(v: &[Vec3]) -> &[Real] {
    bytemuck::cast_slice(v)
}

/// The same view, mutable.
pub fn as_flat_mut(v: &mut [Vec3]) -> &mut [Real] {
    bytemuck::cast_slice_mut(v)
}

/// Read vector `i` out of a flat `xyz` array.
pub fn vec_at(flat: &[Real], i: usize) -> Vec3 {
    Vec3::new(flat[3 * i], flat[3 * i + 1], flat[3 * i + 2])
}

/// A small deterministic random number generator (SplitMix64), so that a
/// generated packing is the same on every machine and every run.
#[derive(Clone, Debug)]
pub struct SplitMix64 {
    state: u64,
}

impl SplitMix64 {
    /// Generator started from `seed`.
    pub fn new(seed: u64) -> Self {
        Self { state: seed }
    }

    /// Next raw 64-bit value.
    pub fn next_u64(&mut self) -> u64 {
        self.state = self.state.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.state;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    /// Uniform value in [0, 1).
    pub fn next_unit(&mut self) -> Real {
        (self.next_u64() >> 11) as Real / (1u64 << 53) as Real
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn flat_view_is_xyz_interleaved() {
        let v = vec![Vec3::new(1.0, 2.0, 3.0), Vec3::new(4.0, 5.0, 6.0)];
        assert_eq!(as_flat(&v), &[1.0, 2.0, 3.0, 4.0, 5.0, 6.0]);
        assert_eq!(vec_at(as_flat(&v), 1), v[1]);
    }

    #[test]
    fn splitmix_is_uniform_enough() {
        let mut rng = SplitMix64::new(12345);
        let n = 100_000;
        let mean: Real = (0..n).map(|_| rng.next_unit()).sum::<Real>() / n as Real;
        assert!((mean - 0.5).abs() < 0.01, "mean {mean}");
    }
}
