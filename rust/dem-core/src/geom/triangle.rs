//! A triangle's closest point to a point and the feature it lies on, and
//! whether a point in its plane lies in it.

use crate::math::Vec3;

/// Where on a triangle its closest point lies.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Feature {
    /// Interior of the triangle.
    Face,
    /// On edge k (from vertex k to vertex k+1 mod 3).
    Edge(u8),
    /// At vertex k.
    Vertex(u8),
}
/// Closest point of triangle (a, b, c) to `x`, and its feature (Voronoi regions,
/// after Ericson, Real-Time Collision Detection, §5.1.5).
pub fn closest_point_on_triangle(x: &Vec3, a: &Vec3, b: &Vec3, c: &Vec3) -> (Vec3, Feature) {
    let ab = b - a;
    let ac = c - a;
    let ap = x - a;
    let d1 = ab.dot(&ap);
    let d2 = ac.dot(&ap);
    if d1 <= 0.0 && d2 <= 0.0 {
        return (*a, Feature::Vertex(0));
    }
    let bp = x - b;
    let d3 = ab.dot(&bp);
    let d4 = ac.dot(&bp);
    if d3 >= 0.0 && d4 <= d3 {
        return (*b, Feature::Vertex(1));
    }
    let vc = d1 * d4 - d3 * d2;
    if vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0 {
        let v = d1 / (d1 - d3);
        return (a + ab * v, Feature::Edge(0));
    }
    let cp = x - c;
    let d5 = ab.dot(&cp);
    let d6 = ac.dot(&cp);
    if d6 >= 0.0 && d5 <= d6 {
        return (*c, Feature::Vertex(2));
    }
    let vb = d5 * d2 - d1 * d6;
    if vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0 {
        let w = d2 / (d2 - d6);
        return (a + ac * w, Feature::Edge(2));
    }
    let va = d3 * d6 - d5 * d4;
    if va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0 {
        let w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
        return (b + (c - b) * w, Feature::Edge(1));
    }
    let denom = 1.0 / (va + vb + vc);
    let v = vb * denom;
    let w = vc * denom;
    (a + ab * v + ac * w, Feature::Face)
}

/// Whether `p`, in the plane of triangle abc with unit normal `n`, lies in
/// it, edges included.
// NOTE: the tolerance, relative to each edge's length, keeps a point that
// lands exactly on an edge shared by two triangles inside both; callers
// merge the two contacts into one.
pub fn contains(p: &Vec3, a: &Vec3, b: &Vec3, c: &Vec3, n: &Vec3) -> bool {
    let on_inner_side = |u: &Vec3, v: &Vec3| {
        let e = v - u;
        e.cross(&(p - u)).dot(n) >= -1e-12 * e.norm_squared()
    };
    on_inner_side(a, b) && on_inner_side(b, c) && on_inner_side(c, a)
}
