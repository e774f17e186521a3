//! A convex polygon's distance to a segment in its plane.

use super::segment::point_segment_distance;
use crate::math::{Real, Vec3};

/// Distance between a convex polygon and a segment ab in its plane (unit
/// normal `n`): zero when the segment crosses an edge or starts inside;
/// otherwise it is between an end of one and an edge of the other.
pub fn polygon_segment_distance(poly: &[Vec3], n: &Vec3, a: &Vec3, b: &Vec3) -> Real {
    let side = |p: &Vec3, q: &Vec3, x: &Vec3| (q - p).cross(&(x - p)).dot(n);
    let m = poly.len();
    let mut d = Real::INFINITY;
    let mut a_inside = true;
    for k in 0..m {
        let (c, e) = (&poly[k], &poly[if k + 1 == m { 0 } else { k + 1 }]);
        let (sa, sb) = (side(c, e, a), side(c, e, b));
        if sa * sb < 0.0 && side(a, b, c) * side(a, b, e) < 0.0 {
            return 0.0;
        }
        a_inside &= sa >= 0.0;
        d = d
            .min(point_segment_distance(a, c, e))
            .min(point_segment_distance(b, c, e))
            .min(point_segment_distance(c, a, b));
    }
    if a_inside {
        0.0
    } else {
        d
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geom::segment::point_segment_distance;
    use crate::math::SplitMix64;

    /// The distance of a polygon and a segment against sampling both.
    #[test]
    fn polygon_segment_distance_against_sampling() {
        let mut rng = SplitMix64::new(5);
        let mut u = |lo: Real, hi: Real| lo + (hi - lo) * rng.next_unit();
        let n = Vec3::z();
        for _ in 0..300 {
            let m = 3 + (u(0.0, 4.0) as usize).min(3);
            let (cx, cy) = (u(-1.0, 1.0), u(-1.0, 1.0));
            // a convex polygon: corners on a circle, counter-clockwise about +z
            let poly: Vec<Vec3> = (0..m)
                .map(|k| {
                    let t = std::f64::consts::TAU * (k as Real + u(0.0, 0.8)) / m as Real;
                    Vec3::new(cx + t.cos(), cy + t.sin(), 0.0)
                })
                .collect();
            let a = Vec3::new(u(-3.0, 3.0), u(-3.0, 3.0), 0.0);
            let b = Vec3::new(u(-3.0, 3.0), u(-3.0, 3.0), 0.0);
            let d = polygon_segment_distance(&poly, &n, &a, &b);
            // sample the segment; each sample's distance to the polygon
            let inside = |x: &Vec3| {
                (0..m).all(|k| (poly[(k + 1) % m] - poly[k]).cross(&(x - poly[k])).z >= 0.0)
            };
            let mut sampled = Real::INFINITY;
            for s in 0..=2000 {
                let x = a + (b - a) * (s as Real / 2000.0);
                let dx = if inside(&x) {
                    0.0
                } else {
                    (0..m)
                        .map(|k| point_segment_distance(&x, &poly[k], &poly[(k + 1) % m]))
                        .fold(Real::INFINITY, Real::min)
                };
                sampled = sampled.min(dx);
            }
            assert!(d <= sampled + 1e-12, "{d} > sampled {sampled}");
            assert!(sampled - d < 4e-3, "{d} vs sampled {sampled}");
        }
    }
}
