//! Sphere–wall contacts and the wall faces near a sphere: what every wall
//! method shares (see `method`).

use super::face_bins::FaceBins;
use super::wall_set::WallSet;
use crate::geom::triangle::closest_point_on_triangle;
use crate::math::{Real, Vec3};

/// One sphere–wall contact.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct WallContact {
    /// Face the contact point lies on.
    pub face: u32,
    /// Patch of that face.
    pub patch: usize,
    /// Contact point on the wall [m].
    pub point: Vec3,
    /// Unit normal from the wall to the particle centre.
    pub normal: Vec3,
    /// Overlap δ = R − distance [m], > 0.
    pub overlap: Real,
}

/// The plane of one wall face, all a particle needs of the wall while its
/// contact can only be at the foot point of its centre on that plane
/// ([`crate::wall::RigidSurface::foot_faces`]): kept with the particle's
/// wall candidates, so that its contact is found without reading the face.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ContactPlane {
    /// The face's centre [m].
    pub point: Vec3,
    /// Its outward unit normal (away from the particles).
    pub normal: Vec3,
    /// The face.
    pub face: u32,
    /// Its patch.
    pub patch: u32,
}

impl ContactPlane {
    /// The plane of face `fi`.
    pub fn of_face(walls: &WallSet, fi: u32) -> Self {
        let face = &walls.faces[fi as usize];
        Self {
            point: face.centre,
            normal: face.normal,
            face: fi,
            patch: face.patch as u32,
        }
    }

    /// The contact of the sphere (`centre`, `radius`) at the foot point of its
    /// centre, when the sphere reaches the plane from the front.
    #[inline]
    pub fn contact(&self, centre: &Vec3, radius: Real) -> Option<WallContact> {
        let signed = (centre - self.point).dot(&self.normal);
        if signed > 0.0 || -signed >= radius {
            return None;
        }
        let point = centre - self.normal * signed;
        contact_at(self.face, self.patch as usize, centre, &point, radius)
    }
}

/// The contact of the sphere (`centre`, `radius`) at `point` of face `face`
/// on `patch` (a local minimum of the distance to the wall), when the sphere
/// reaches it.
#[inline]
pub(crate) fn contact_at(
    face: u32,
    patch: usize,
    centre: &Vec3,
    point: &Vec3,
    radius: Real,
) -> Option<WallContact> {
    let gap = centre - point;
    let dist2 = gap.norm_squared();
    if dist2 >= radius * radius || dist2 == 0.0 {
        return None;
    }
    let dist = dist2.sqrt();
    Some(WallContact {
        face,
        patch,
        point: *point,
        normal: gap / dist,
        overlap: radius - dist,
    })
}

/// Faces which the sphere (`centre`, `reach`) may reach
/// ([`crate::wall::WallFace::reached_by`]), in increasing order, into `out`:
/// the wall candidates of a particle for as long as it moves less than
/// `reach` minus its radius. `bins` are built with a margin of at least
/// `reach` ([`FaceBins::build_with_margin`]), so the one bin of the centre
/// holds them all. On a finely meshed wall this keeps the few faces under
/// the particle instead of every face in the bins of its bounding box.
pub fn near_faces(
    walls: &WallSet,
    bins: &FaceBins,
    centre: &Vec3,
    reach: Real,
    out: &mut Vec<u32>,
) {
    out.clear();
    if reach <= bins.margin() {
        out.extend(
            bins.at(centre)
                .iter()
                .filter(|&&fi| walls.faces[fi as usize].reached_by(centre, reach)),
        );
    } else {
        // (bins without the margin: every bin the sphere's box meets)
        let r = Vec3::repeat(reach);
        bins.candidates(&(centre - r), &(centre + r), out);
        out.retain(|&fi| walls.faces[fi as usize].reached_by(centre, reach));
    }
}

/// The first of `faces` on which `centre` lies (within `tol` [m]), by the
/// face's triangle fan. Contact detection has no normal for such a centre
/// (it skips it), so initial input is checked for it separately: a sphere
/// centred on a wall is half inside it.
pub fn face_under_centre(walls: &WallSet, faces: &[u32], centre: &Vec3, tol: Real) -> Option<u32> {
    faces.iter().copied().find(|&f| {
        let face = &walls.faces[f as usize];
        let v = &face.vertices;
        (0..v.len()).any(|k| {
            let (p, _) =
                closest_point_on_triangle(centre, &face.centre, &v[k], &v[(k + 1) % v.len()]);
            (centre - p).norm() <= tol
        })
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geom::triangle::closest_point_on_triangle;
    use crate::math::SplitMix64;
    use crate::wall::face_interior::tests::floor;
    use crate::wall::wall_set::WallFace;

    /// The quick reach test against the exact distance to the face (its fan
    /// triangles), for random flat and warped polygons and random spheres:
    /// no face within reach is ever dropped, and most far faces are.
    #[test]
    fn reach_test_never_drops_a_face_within_reach() {
        let mut rng = SplitMix64::new(17);
        let mut u = |lo: Real, hi: Real| lo + (hi - lo) * rng.next_unit();
        let (mut kept_far, mut far) = (0, 0);
        for _ in 0..2000 {
            let m = 3 + (u(0.0, 4.0) as usize).min(3);
            let warp = if u(0.0, 1.0) < 0.5 { 0.0 } else { u(0.0, 0.2) };
            let vertices: Vec<Vec3> = (0..m)
                .map(|k| {
                    let a = std::f64::consts::TAU * (k as Real + u(0.0, 0.5)) / m as Real;
                    let z = if k % 2 == 0 { warp } else { -warp };
                    Vec3::new(a.cos() * u(0.5, 1.0), a.sin() * u(0.5, 1.0), z)
                })
                .collect();
            let Some(face) = WallFace::new(0, vertices) else {
                continue;
            };
            for _ in 0..20 {
                let centre = Vec3::new(u(-2.0, 2.0), u(-2.0, 2.0), u(-1.5, 1.5));
                let reach = u(0.05, 1.0);
                let distance = face
                    .triangles()
                    .map(|[a, b, c]| {
                        (centre - closest_point_on_triangle(&centre, &a, &b, &c).0).norm()
                    })
                    .fold(Real::INFINITY, Real::min);
                let kept = face.reached_by(&centre, reach);
                if distance < reach {
                    assert!(kept, "dropped a face at {distance} < reach {reach}");
                } else if distance > 1.5 * reach + 0.5 {
                    far += 1;
                    kept_far += kept as usize;
                }
            }
        }
        assert!(
            far > 1000 && kept_far * 10 < far,
            "{kept_far} of {far} far faces kept"
        );
    }

    /// The wall candidates from the one bin of the centre (bins with a
    /// margin) and from every bin the sphere's box meets (bins without) both
    /// hold every face within reach (exact distance to its triangles), and
    /// only faces the reach test keeps. (They may differ in faces beyond
    /// reach that the conservative test keeps: the box misses some.)
    #[test]
    fn near_faces_from_one_bin_or_from_the_box_hold_all_within_reach() {
        let mut w = floor(6);
        // a slanted wall across the floor, so that faces meet at an angle
        let side = [0.0, 0.0, 0.0, 0.0, 6.0, 0.0, 1.0, 6.0, 2.0, 1.0, 0.0, 2.0];
        w.add_patch("side", &side, &[0, 4], &[0, 1, 2, 3])
            .expect("valid");
        let margin = 0.8;
        let with_margin = FaceBins::build_with_margin(&w.faces, 0.5, margin);
        let plain = FaceBins::build(&w.faces, 0.5);
        let mut rng = SplitMix64::new(23);
        let (mut a, mut b, mut listed) = (Vec::new(), Vec::new(), 0);
        for _ in 0..3000 {
            let c = Vec3::new(
                -1.0 + 8.0 * rng.next_unit(),
                -1.0 + 8.0 * rng.next_unit(),
                -1.0 + 3.0 * rng.next_unit(),
            );
            let reach = margin * rng.next_unit();
            near_faces(&w, &with_margin, &c, reach, &mut a);
            near_faces(&w, &plain, &c, reach, &mut b);
            for found in [&a, &b] {
                assert!(found.windows(2).all(|p| p[0] < p[1]), "{found:?}");
                assert!(found
                    .iter()
                    .all(|&k| w.faces[k as usize].reached_by(&c, reach)));
            }
            for (k, f) in w.faces.iter().enumerate() {
                let d = f
                    .triangles()
                    .map(|[p, q, r]| (c - closest_point_on_triangle(&c, &p, &q, &r).0).norm())
                    .fold(Real::INFINITY, Real::min);
                if d < reach {
                    assert!(
                        a.contains(&(k as u32)),
                        "face {k} at {d} < {reach} from {c:?}"
                    );
                    assert!(
                        b.contains(&(k as u32)),
                        "face {k} at {d} < {reach} from {c:?}"
                    );
                    listed += 1;
                }
            }
        }
        assert!(listed > 300, "{listed}");
    }
}
