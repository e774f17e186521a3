//! Sphere–wall contact by face interiors (the naive method).
//!
//! A contact is a face whose plane is within one radius of the centre and
//! whose interior contains the centre's projection. Inside a box, a duct or
//! any concave corner this is exact. At convex edges and vertices it misses
//! the contact (the sphere dips into the edge) until the projection enters a
//! face: that is what RIGID's edge and vertex features fix.
//! Projections landing on an edge shared by coplanar faces are one contact,
//! not two: candidates whose points coincide (to 1e-6 R) are merged.

#[cfg(test)]
use super::face_bins::FaceBins;
use super::method::WallDetection;
use super::wall_contact::WallContact;
use super::wall_set::WallSet;
use crate::geom::triangle;
use crate::math::{Real, Vec3};

/// The face-interior method (`walls.method faceInterior`).
#[derive(Clone, Copy, Debug, Default)]
pub struct FaceInterior;

impl WallDetection for FaceInterior {
    fn contacts(
        &self,
        walls: &WallSet,
        faces: &[u32],
        centre: &Vec3,
        radius: Real,
        out: &mut Vec<WallContact>,
    ) {
        out.clear();
        for &fi in faces {
            let face = &walls.faces[fi as usize];
            // quick reject: the sphere does not reach the face's (warp-widened) plane
            let plane_distance = (centre - face.centre).dot(&face.normal);
            if radius + plane_distance + face.warp <= 0.0 || plane_distance - face.warp >= radius {
                continue;
            }
            for [a, b, c] in face.triangles() {
                let Some(n_out) = (b - a).cross(&(c - a)).try_normalize(0.0) else {
                    continue;
                };
                // signed distance along the outward normal: negative on the particles' side
                let signed = (centre - a).dot(&n_out);
                let overlap = radius + signed;
                // NOTE: a centre more than R behind the face is not this face's contact.
                if overlap <= 0.0 || overlap >= 2.0 * radius {
                    continue;
                }
                let p = centre - n_out * signed;
                if !triangle::contains(&p, &a, &b, &c, &n_out) {
                    continue;
                }
                let contact = WallContact {
                    face: fi,
                    patch: face.patch,
                    point: p,
                    normal: -n_out,
                    overlap,
                };
                let tol2 = (1e-6 * radius).powi(2);
                match out
                    .iter_mut()
                    .find(|k| (k.point - p).norm_squared() <= tol2)
                {
                    Some(k) if k.overlap < overlap => *k = contact,
                    Some(_) => {}
                    None => out.push(contact),
                }
                break; // the projection lies in one triangle of this face's fan
            }
        }
    }
}

#[cfg(test)]
/// Contacts of the sphere (`centre`, `radius`) with the walls, into `out`
/// (cleared first); `scratch` is reused between calls to avoid allocation.
pub fn find_face_interior_contacts(
    walls: &WallSet,
    bins: &FaceBins,
    centre: &Vec3,
    radius: Real,
    scratch: &mut Vec<u32>,
    out: &mut Vec<WallContact>,
) {
    let reach = Vec3::repeat(radius);
    bins.candidates(&(centre - reach), &(centre + reach), scratch);
    FaceInterior.contacts(walls, scratch, centre, radius, out);
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;

    /// A floor z = 0 of `n` x `n` unit quads (domain above, so normals point -z).
    pub(crate) fn floor(n: usize) -> WallSet {
        let mut pts = Vec::new();
        for j in 0..=n {
            for i in 0..=n {
                pts.extend_from_slice(&[i as Real, j as Real, 0.0]);
            }
        }
        let id = |i: usize, j: usize| (i + (n + 1) * j) as i32;
        let (mut offsets, mut labels) = (vec![0], Vec::new());
        for j in 0..n {
            for i in 0..n {
                labels.extend_from_slice(&[id(i, j), id(i, j + 1), id(i + 1, j + 1), id(i + 1, j)]);
                offsets.push(labels.len() as i32);
            }
        }
        let mut w = WallSet::default();
        w.add_patch("floor", &pts, &offsets, &labels)
            .expect("valid");
        w
    }

    #[test]
    fn one_contact_on_face_edge_and_shared_vertex() {
        let w = floor(4);
        let bins = FaceBins::build(&w.faces, 0.5);
        let (mut scratch, mut out) = (Vec::new(), Vec::new());
        for (x, y) in [(1.5, 1.5), (2.0, 1.5), (2.0, 2.0), (1.25, 3.0)] {
            let c = Vec3::new(x, y, 0.09);
            find_face_interior_contacts(&w, &bins, &c, 0.1, &mut scratch, &mut out);
            assert_eq!(out.len(), 1, "at ({x}, {y}): {out:?}");
            assert!((out[0].overlap - 0.01).abs() < 1e-12);
            assert_eq!(out[0].normal, Vec3::z());
        }
    }

    #[test]
    fn concave_corner_gives_one_contact_per_wall() {
        // floor z=0 and side wall x=0, domain in x>0, z>0
        let mut w = WallSet::default();
        let floor = [0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 1.0, 1.0, 0.0, 1.0, 0.0, 0.0];
        w.add_patch("floor", &floor, &[0, 4], &[0, 1, 2, 3])
            .expect("valid");
        let side = [0.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 1.0, 1.0, 0.0, 1.0, 0.0];
        w.add_patch("side", &side, &[0, 4], &[0, 1, 2, 3])
            .expect("valid");
        assert_eq!(w.faces[1].normal, Vec3::new(-1.0, 0.0, 0.0));
        let bins = FaceBins::build(&w.faces, 0.5);
        let (mut scratch, mut out) = (Vec::new(), Vec::new());
        find_face_interior_contacts(
            &w,
            &bins,
            &Vec3::new(0.08, 0.5, 0.09),
            0.1,
            &mut scratch,
            &mut out,
        );
        assert_eq!(out.len(), 2);
        let patches: Vec<usize> = out.iter().map(|c| c.patch).collect();
        assert!(patches.contains(&0) && patches.contains(&1));
    }

    #[test]
    fn sphere_away_from_the_wall_has_no_contact() {
        let w = floor(2);
        let bins = FaceBins::build(&w.faces, 0.5);
        let (mut scratch, mut out) = (Vec::new(), Vec::new());
        find_face_interior_contacts(
            &w,
            &bins,
            &Vec3::new(1.0, 1.0, 0.2),
            0.1,
            &mut scratch,
            &mut out,
        );
        assert!(out.is_empty());
    }
}
