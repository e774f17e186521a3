//! RIGID: exact contact of a sphere with an arbitrary wall surface.
//!
//! The wall surface is the union of the wall faces, each split into its fan of
//! triangles about the face centre (as in [`WallFace::triangles`]). For a
//! sphere of centre c and radius R, every triangle within reach gives its
//! closest point p and the feature p lies on (interior, edge or vertex). A
//! candidate is a contact only if it is a local minimum of the distance from
//! c to the whole surface, i.e. no direction along the surface from p leads
//! closer to c:
//! - interior of a triangle: always;
//! - on an edge: (c − p) · t ≤ 0 for the in-plane direction t (perpendicular
//!   to the edge, pointing into the triangle) of every triangle sharing it;
//! - at a vertex: (c − p) · e ≤ 0 for every edge direction e leaving it.
//!
//! Candidates whose points coincide (within 1e-6 R) are one contact. So a
//! tessellated plane gives one contact wherever the sphere sits, a convex edge
//! or vertex one contact with the normal along c − p, a concave valley or
//! corner one per face, and nothing is counted twice.
//!
//! Overlap δ = R − |c − p|, normal (c − p)/|c − p|.

use super::method::WallDetection;
use super::plane_rim::{clearances, planes, Corners, NO_PLANE};
use super::wall_contact::{contact_at, WallContact};
use super::wall_set::{WallFace, WallSet};
use crate::geom::segment::point_segment_distance;
use crate::math::{Real, Vec3};
use std::collections::HashMap;

use crate::geom::triangle::{closest_point_on_triangle, Feature};

mod minima;
mod plane_skipping;
#[cfg(test)]
mod tests;

/// The wall surface as triangles with shared vertices, and its adjacency.
#[derive(Clone, Debug, Default)]
pub struct RigidSurface {
    /// Vertex positions [m]: mesh points first, then face centres.
    vertices: Vec<Vec3>,
    /// Vertex indices of each triangle (the fan of its polygon face).
    triangles: Vec<[u32; 3]>,
    /// Polygon face of each triangle.
    face_of: Vec<u32>,
    /// First triangle of each polygon face (length faces + 1).
    face_start: Vec<u32>,
    /// Triangles sharing each edge (keyed by the sorted vertex pair).
    edge_triangles: HashMap<(u32, u32), Vec<u32>>,
    /// Vertices joined to each vertex by an edge (CSR).
    neighbour_start: Vec<u32>,
    neighbours: Vec<u32>,
    /// Surface vertex of each polygon corner (CSR by face, as `face_start` for corners).
    corner_start: Vec<u32>,
    corners: Vec<u32>,
    /// Whether each polygon face is planar and convex: then its closest point
    /// is found on the polygon directly, without its triangle fan.
    flat_convex: Vec<bool>,
    /// Triangles sharing the edge from each polygon corner to the next (CSR
    /// aligned with `corners`), so the polygon path needs no hashing.
    corner_edge_start: Vec<u32>,
    corner_edge_triangles: Vec<u32>,
    /// Plane of each flat convex face: faces of one patch in one plane
    /// share a number; [`NO_PLANE`] for the others (see `plane_rim`).
    /// See [`Self::contacts`] for what it saves.
    plane: Vec<u32>,
    /// For each face of a plane: its distance to the rim of its plane (the
    /// edges no other face of the plane shares, less the concave valleys with
    /// flat faces of other planes; see `plane_rim`), exact up to the reach the
    /// surface was built for, a hair less for round-off; 0 where the face
    /// touches the rim. See [`Self::plane_clears_others`] and
    /// [`Self::foot_faces`].
    rim_clearance: Vec<Real>,
    /// For each face of a plane: its distance to the outline of its plane
    /// (the rim and the concave valleys), as `rim_clearance`.
    outline_clearance: Vec<Real>,
    /// For each corner (aligned with `corners`): whether the edge to the next
    /// corner is on the outline of its face's plane.
    outline_edge: Vec<bool>,
}

/// Whether a face is planar (to 1e-12 of its size) and convex.
pub(super) fn is_flat_convex(face: &WallFace) -> bool {
    let v = &face.vertices;
    let size = (face.bb_max - face.bb_min).norm();
    if face.warp > 1e-12 * size {
        return false;
    }
    let m = v.len();
    (0..m).all(|k| {
        let (a, b, c) = (v[k], v[(k + 1) % m], v[(k + 2) % m]);
        (b - a).cross(&(c - b)).dot(&face.normal) >= -1e-12 * size * size
    })
}

/// The signed distance s of `centre` from the plane of `face` (negative in
/// front of it) and its foot point there, when the sphere reaches the plane
/// from the front (−R < s ≤ 0); `None` behind the face or out of reach.
pub(super) fn plane_foot(face: &WallFace, centre: &Vec3, radius: Real) -> Option<(Real, Vec3)> {
    let (signed, foot) = foot_point(face, centre);
    (signed <= 0.0 && -signed < radius).then_some((signed, foot))
}

/// The signed distance of `centre` from the plane of `face` (negative in
/// front of it) and its foot point there.
pub(super) fn foot_point(face: &WallFace, centre: &Vec3) -> (Real, Vec3) {
    let signed = (centre - face.centre).dot(&face.normal);
    (signed, centre - face.normal * signed)
}

/// For each edge k of `face`, from corner k to the next: e_k × (q − v_k) · n̂,
/// which is |e_k| times how far the in-plane point `q` lies inside that edge
/// (negative outside), and e_k.
pub(super) fn edge_insides(face: &WallFace, q: Vec3) -> impl Iterator<Item = (Real, Vec3)> + '_ {
    let v = &face.vertices;
    let m = v.len();
    (0..m).map(move |k| {
        let e = v[if k + 1 == m { 0 } else { k + 1 }] - v[k];
        (e.cross(&(q - v[k])).dot(&face.normal), e)
    })
}

impl RigidSurface {
    #[cfg(test)]
    /// Build from the wall faces. Coincident points of different faces are
    /// merged (to 1e-9 of the surface's extent) so that faces of different
    /// patches share their edges.
    pub fn build(walls: &WallSet) -> Self {
        Self::build_with_reach(walls, Real::INFINITY)
    }

    /// [`Self::build`] for spheres that look no farther than `reach` from
    /// their centre (their largest radius plus the neighbour skin): the rim
    /// clearances are then exact up to `reach` only, which is all that is
    /// asked of them, and found in bins of that size.
    pub fn build_with_reach(walls: &WallSet, reach: Real) -> Self {
        let mut s = Self::default();
        let (lo, hi) = walls.faces.iter().fold(
            (
                Vec3::repeat(Real::INFINITY),
                Vec3::repeat(Real::NEG_INFINITY),
            ),
            |(lo, hi), f| (lo.inf(&f.bb_min), hi.sup(&f.bb_max)),
        );
        let tol = 1e-9 * (hi - lo).norm().max(Real::MIN_POSITIVE);
        let mut index: HashMap<[i64; 3], u32> = HashMap::new();
        let mut vertex = |p: Vec3, s: &mut Self| -> u32 {
            let key = [
                (p.x / tol).round() as i64,
                (p.y / tol).round() as i64,
                (p.z / tol).round() as i64,
            ];
            *index.entry(key).or_insert_with(|| {
                s.vertices.push(p);
                (s.vertices.len() - 1) as u32
            })
        };
        s.face_start.push(0);
        s.corner_start.push(0);
        for (fi, face) in walls.faces.iter().enumerate() {
            let ids: Vec<u32> = face.vertices.iter().map(|v| vertex(*v, &mut s)).collect();
            s.corners.extend_from_slice(&ids);
            s.corner_start.push(s.corners.len() as u32);
            s.flat_convex.push(is_flat_convex(face));
            if ids.len() == 3 {
                s.triangles.push([ids[0], ids[1], ids[2]]);
                s.face_of.push(fi as u32);
            } else {
                let centre = vertex(face.centre, &mut s);
                for k in 0..ids.len() {
                    s.triangles.push([centre, ids[k], ids[(k + 1) % ids.len()]]);
                    s.face_of.push(fi as u32);
                }
            }
            s.face_start.push(s.triangles.len() as u32);
        }
        s.plane = planes(walls, &s.flat_convex, (hi - lo).norm());
        s.link_triangles();
        let corners = Corners {
            vertices: &s.vertices,
            start: &s.corner_start,
            ids: &s.corners,
        };
        let clear = clearances(walls, &s.plane, &corners, reach);
        s.rim_clearance = clear.rim;
        s.outline_clearance = clear.outline;
        s.outline_edge = clear.outline_edge;
        s.list_corner_edge_triangles(walls.faces.len());
        s
    }

    /// The triangles at each edge, and each vertex's neighbours along the
    /// triangles' edges.
    fn link_triangles(&mut self) {
        let mut links: Vec<(u32, u32)> = Vec::new();
        for (t, tri) in self.triangles.iter().enumerate() {
            for k in 0..3 {
                let (u, w) = (tri[k], tri[(k + 1) % 3]);
                self.edge_triangles
                    .entry((u.min(w), u.max(w)))
                    .or_default()
                    .push(t as u32);
                links.push((u, w));
                links.push((w, u));
            }
        }
        links.sort_unstable();
        links.dedup();
        self.neighbour_start = vec![0; self.vertices.len() + 1];
        for &(u, _) in &links {
            self.neighbour_start[u as usize + 1] += 1;
        }
        for v in 0..self.vertices.len() {
            self.neighbour_start[v + 1] += self.neighbour_start[v];
        }
        self.neighbours = links.iter().map(|&(_, w)| w).collect();
    }

    /// The triangles at each corner edge of each of the `n_faces` faces.
    fn list_corner_edge_triangles(&mut self, n_faces: usize) {
        self.corner_edge_start.push(0);
        for fi in 0..n_faces {
            let ids =
                &self.corners[self.corner_start[fi] as usize..self.corner_start[fi + 1] as usize];
            for k in 0..ids.len() {
                let (u, w) = (ids[k], ids[(k + 1) % ids.len()]);
                if let Some(tris) = self.edge_triangles.get(&(u.min(w), u.max(w))) {
                    self.corner_edge_triangles.extend_from_slice(tris);
                }
                self.corner_edge_start
                    .push(self.corner_edge_triangles.len() as u32);
            }
        }
    }
}
