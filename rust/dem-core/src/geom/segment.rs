//! A segment's distance to a point.

use crate::math::{Real, Vec3};

/// Distance from `x` to the segment ab.
pub fn point_segment_distance(x: &Vec3, a: &Vec3, b: &Vec3) -> Real {
    let e = b - a;
    let t = ((x - a).dot(&e) / e.norm_squared()).clamp(0.0, 1.0);
    (x - (a + e * t)).norm()
}
