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

use super::plane_rim::{clearances, planes, point_segment_distance, Corners, NO_PLANE};
use super::wall_contact::{contact_at, WallContact};
use super::wall_set::{WallFace, WallSet};
use crate::math::{Real, Vec3};
use std::collections::HashMap;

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

/// The signed distance s of `centre` from the plane of `face` (negative in
/// front of it) and its foot point there, when the sphere reaches the plane
/// from the front (−R < s ≤ 0); `None` behind the face or out of reach.
fn plane_foot(face: &WallFace, centre: &Vec3, radius: Real) -> Option<(Real, Vec3)> {
    let (signed, foot) = foot_point(face, centre);
    (signed <= 0.0 && -signed < radius).then_some((signed, foot))
}

/// The signed distance of `centre` from the plane of `face` (negative in
/// front of it) and its foot point there.
fn foot_point(face: &WallFace, centre: &Vec3) -> (Real, Vec3) {
    let signed = (centre - face.centre).dot(&face.normal);
    (signed, centre - face.normal * signed)
}

/// `travel` widened for round-off on `face`: how far a foot point on it is
/// taken to move.
fn travel_margin(travel: Real, face: &WallFace) -> Real {
    travel * (1.0 + 1e-9) + 1e-12 * face.circumradius
}

/// For each edge k of `face`, from corner k to the next: e_k × (q − v_k) · n̂,
/// which is |e_k| times how far the in-plane point `q` lies inside that edge
/// (negative outside), and e_k.
fn edge_insides(face: &WallFace, q: Vec3) -> impl Iterator<Item = (Real, Vec3)> + '_ {
    let v = &face.vertices;
    let m = v.len();
    (0..m).map(move |k| {
        let e = v[if k + 1 == m { 0 } else { k + 1 }] - v[k];
        (e.cross(&(q - v[k])).dot(&face.normal), e)
    })
}

impl RigidSurface {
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
        let mut links: Vec<(u32, u32)> = Vec::new();
        for (t, tri) in s.triangles.iter().enumerate() {
            for k in 0..3 {
                let (u, w) = (tri[k], tri[(k + 1) % 3]);
                s.edge_triangles
                    .entry((u.min(w), u.max(w)))
                    .or_default()
                    .push(t as u32);
                links.push((u, w));
                links.push((w, u));
            }
        }
        links.sort_unstable();
        links.dedup();
        s.neighbour_start = vec![0; s.vertices.len() + 1];
        for &(u, _) in &links {
            s.neighbour_start[u as usize + 1] += 1;
        }
        for v in 0..s.vertices.len() {
            s.neighbour_start[v + 1] += s.neighbour_start[v];
        }
        s.neighbours = links.iter().map(|&(_, w)| w).collect();
        let corners = Corners {
            vertices: &s.vertices,
            start: &s.corner_start,
            ids: &s.corners,
        };
        let clear = clearances(walls, &s.plane, &corners, reach);
        s.rim_clearance = clear.rim;
        s.outline_clearance = clear.outline;
        s.outline_edge = clear.outline_edge;
        s.corner_edge_start.push(0);
        for fi in 0..walls.faces.len() {
            let ids = &s.corners[s.corner_start[fi] as usize..s.corner_start[fi + 1] as usize];
            for k in 0..ids.len() {
                let (u, w) = (ids[k], ids[(k + 1) % ids.len()]);
                if let Some(tris) = s.edge_triangles.get(&(u.min(w), u.max(w))) {
                    s.corner_edge_triangles.extend_from_slice(tris);
                }
                s.corner_edge_start
                    .push(s.corner_edge_triangles.len() as u32);
            }
        }
        s
    }

    fn corner(&self, t: usize, k: usize) -> Vec3 {
        self.vertices[self.triangles[t][k] as usize]
    }

    /// Whether no direction along the surface from `p` (on edge (u, w))
    /// leads closer to `x`.
    fn edge_is_minimum(&self, x: &Vec3, p: &Vec3, u: u32, w: u32, tol: Real) -> bool {
        let tris = self
            .edge_triangles
            .get(&(u.min(w), u.max(w)))
            .map_or(&[][..], |v| &v[..]);
        self.edge_is_minimum_among(x, p, u, w, tris, tol)
    }

    /// [`Self::edge_is_minimum`] with the triangles sharing the edge given.
    fn edge_is_minimum_among(
        &self,
        x: &Vec3,
        p: &Vec3,
        u: u32,
        w: u32,
        tris: &[u32],
        tol: Real,
    ) -> bool {
        let (pu, pw) = (self.vertices[u as usize], self.vertices[w as usize]);
        let along = pw - pu;
        for &t in tris {
            let tri = self.triangles[t as usize];
            let third = tri.iter().copied().find(|&v| v != u && v != w).unwrap_or(u);
            let q = self.vertices[third as usize] - pu;
            // in-plane direction from the edge into triangle t
            let into = q - along * (q.dot(&along) / along.norm_squared());
            let Some(into) = into.try_normalize(0.0) else {
                continue;
            };
            if (x - p).dot(&into) > tol {
                return false;
            }
        }
        true
    }

    /// Whether no edge leaving vertex `v` leads closer to `x`.
    fn vertex_is_minimum(&self, x: &Vec3, v: u32, tol: Real) -> bool {
        let pv = self.vertices[v as usize];
        let (s, e) = (
            self.neighbour_start[v as usize] as usize,
            self.neighbour_start[v as usize + 1] as usize,
        );
        self.neighbours[s..e].iter().all(|&u| {
            match (self.vertices[u as usize] - pv).try_normalize(0.0) {
                Some(dir) => (x - pv).dot(&dir) <= tol,
                None => true,
            }
        })
    }

    /// RIGID contacts of the sphere (`centre`, `radius`) with the triangles of
    /// the listed polygon `faces`, into `out` (cleared first), in ascending
    /// face order whatever the order of `faces`.
    ///
    /// The first face listed is looked at first (the neighbour-list build puts
    /// there the face nearest to the sphere). When its plane is out of the
    /// sphere's reach, or the disk the sphere cuts from its plane lies inside
    /// it or clear of the plane's rim ([`Self::plane_clears_others`]), no
    /// other face of that plane can touch the sphere, and those faces are
    /// skipped unread: on a finely meshed wall, most of a sphere's candidates.
    pub fn contacts(
        &self,
        walls: &WallSet,
        faces: &[u32],
        centre: &Vec3,
        radius: Real,
        out: &mut Vec<WallContact>,
    ) {
        out.clear();
        let Some(&first) = faces.first() else {
            return;
        };
        if faces.len() == 1 {
            // no other face to clear, and one face's contacts are in order:
            // most particles near a coarsely meshed wall
            if self.flat_convex[first as usize] {
                self.polygon_contact(walls, first, centre, radius, out);
            } else {
                self.fan_contacts(walls, first, centre, radius, out);
            }
            return;
        }
        let cleared = if self.plane_clears_others(walls, first, centre, radius) {
            self.plane[first as usize]
        } else {
            NO_PLANE
        };
        for (k, &fi) in faces.iter().enumerate() {
            if k > 0 && cleared != NO_PLANE && self.plane[fi as usize] == cleared {
                continue;
            }
            if self.flat_convex[fi as usize] {
                self.polygon_contact(walls, fi, centre, radius, out);
            } else {
                self.fan_contacts(walls, fi, centre, radius, out);
            }
        }
        // (stable: contacts of one face keep their order)
        out.sort_by_key(|c| c.face);
    }

    /// Whether face `fi` shows that no other face of its plane touches the
    /// sphere: the plane is behind the sphere's centre or out of its reach;
    /// or the sphere's foot point q is on the face and the disk of radius
    /// ρ = √(R² − s²) that the sphere cuts from the plane lies inside the face
    /// (every other face of the plane is then at least ρ from q, so at least
    /// R from the centre), or misses the plane's rim (another face's nearest
    /// point to the centre is then on an edge or corner it shares within the
    /// plane, from where the surface leads on towards q, or on a concave
    /// valley, from where either face leads closer: no local minimum of the
    /// distance, no contact). Margins of 1e-9 cover round-off.
    fn plane_clears_others(&self, walls: &WallSet, fi: u32, centre: &Vec3, radius: Real) -> bool {
        if self.plane[fi as usize] == NO_PLANE {
            return false;
        }
        let face = &walls.faces[fi as usize];
        // behind the face or out of reach: the whole plane is
        let Some((signed, on_plane)) = plane_foot(face, centre, radius) else {
            return true;
        };
        let disk2 = (radius * radius - signed * signed) * (1.0 + 2e-9);
        // the foot point inside the face, and how far inside
        let mut disk_inside = true;
        for (inside, e) in edge_insides(face, on_plane) {
            if inside < 0.0 {
                return false;
            }
            disk_inside &= inside * inside >= disk2 * e.norm_squared();
        }
        // the disk inside the face, or clear of the plane's rim
        let clear = self.rim_clearance[fi as usize];
        disk_inside || disk2 <= clear * clear
    }

    /// The same contacts found through every face's triangle fan (any face,
    /// warped or not): the general path, and the reference for the polygon one.
    pub fn contacts_by_triangles(
        &self,
        walls: &WallSet,
        faces: &[u32],
        centre: &Vec3,
        radius: Real,
        out: &mut Vec<WallContact>,
    ) {
        out.clear();
        for &fi in faces {
            self.fan_contacts(walls, fi, centre, radius, out);
        }
    }

    /// Add `contact` unless a contact at the same point is there already; of
    /// two at one point (faces sharing an edge or a corner) the one of the
    /// lower face stays, whichever came first.
    fn push_unique(out: &mut Vec<WallContact>, contact: WallContact, radius: Real) {
        let merge2 = (1e-6 * radius).powi(2);
        match out
            .iter_mut()
            .find(|k| (k.point - contact.point).norm_squared() <= merge2)
        {
            Some(k) if contact.face < k.face => *k = contact,
            Some(_) => {}
            None => out.push(contact),
        }
    }

    /// Contact with a planar convex polygon: its interior, or its boundary.
    fn polygon_contact(
        &self,
        walls: &WallSet,
        fi: u32,
        centre: &Vec3,
        radius: Real,
        out: &mut Vec<WallContact>,
    ) {
        let face = &walls.faces[fi as usize];
        let Some((signed, on_plane)) = plane_foot(face, centre, radius) else {
            return;
        };
        let ids = &self.corners
            [self.corner_start[fi as usize] as usize..self.corner_start[fi as usize + 1] as usize];
        let v = &face.vertices;
        let m = v.len();
        // the sphere meets the plane in a disk of radius √(R² − s²): skip a face
        // whose circumscribed circle that disk cannot reach
        let reach = face.circumradius + (radius * radius - signed * signed).sqrt();
        if (on_plane - face.centre).norm_squared() > reach * reach {
            return;
        }
        // the next corner after k (no integer division in these hot loops)
        let next = |k: usize| if k + 1 == m { 0 } else { k + 1 };
        let inside =
            edge_insides(face, on_plane).all(|(inside, e)| inside >= -1e-12 * e.norm_squared());
        let tol = 1e-9 * radius;
        let (point, minimum) = if inside {
            (on_plane, true)
        } else {
            // the closest point of the boundary: on an edge, or at a corner
            let mut best = (Real::INFINITY, Vec3::zeros(), 0usize, 0.0_f64);
            for k in 0..m {
                let (a, b) = (v[k], v[next(k)]);
                let e = b - a;
                let t = ((centre - a).dot(&e) / e.norm_squared()).clamp(0.0, 1.0);
                let q = a + e * t;
                let d2 = (centre - q).norm_squared();
                if d2 < best.0 {
                    best = (d2, q, k, t);
                }
            }
            let (d2, q, k, t) = best;
            if d2 >= radius * radius {
                return;
            }
            let minimum = if t <= 0.0 {
                self.vertex_is_minimum(centre, ids[k], tol)
            } else if t >= 1.0 {
                self.vertex_is_minimum(centre, ids[next(k)], tol)
            } else {
                let c = self.corner_start[fi as usize] as usize + k;
                let tris = &self.corner_edge_triangles
                    [self.corner_edge_start[c] as usize..self.corner_edge_start[c + 1] as usize];
                self.edge_is_minimum_among(centre, &q, ids[k], ids[next(k)], tris, tol)
            };
            (q, minimum)
        };
        if minimum {
            Self::push_point_contact(face, fi, centre, &point, radius, out);
        }
    }

    /// The contact of the sphere with face `fi` at its nearest point `point`
    /// (a minimum of the distance), when the sphere reaches it.
    fn push_point_contact(
        face: &WallFace,
        fi: u32,
        centre: &Vec3,
        point: &Vec3,
        radius: Real,
        out: &mut Vec<WallContact>,
    ) {
        if let Some(contact) = contact_at(fi, face.patch, centre, point, radius) {
            Self::push_unique(out, contact, radius);
        }
    }

    /// Drop from `faces` the faces that cannot touch the sphere (`centre`,
    /// `radius`) while its centre moves less than `travel`: those out of
    /// reach by more than `travel` (or behind by more), and the idle faces of
    /// planes. A face of a plane gives a contact only at the centre's foot
    /// point on it or at a point of its plane's rim (anywhere else the surface
    /// of the plane leads on towards the foot point), so a face that does not
    /// touch the rim and lies farther than `travel` from the foot point never
    /// does. The others keep their order. On a finely meshed wall this leaves
    /// a sphere a few faces of each plane instead of every face in reach.
    pub fn drop_idle_plane_faces(
        &self,
        walls: &WallSet,
        centre: &Vec3,
        radius: Real,
        travel: Real,
        faces: &mut Vec<u32>,
    ) {
        let reach2 = (radius + travel).powi(2) * (1.0 + 1e-9);
        faces.retain(|&g| {
            let g = g as usize;
            if !self.flat_convex[g] {
                return true;
            }
            // (a flat convex face is a face of a plane)
            let face = &walls.faces[g];
            let (signed, foot) = foot_point(face, centre);
            let margin = travel_margin(travel, face);
            if signed > margin {
                return false;
            }
            let on_rim = self.rim_clearance[g] <= 1e-9 * face.circumradius;
            // the foot point at least as far outside the face as beyond each
            // edge line: (inside / |e|)² against the squares of the distances
            let in_plane2 = reach2 - signed * signed;
            if in_plane2 <= 0.0 {
                return false;
            }
            for (inside, e) in edge_insides(face, foot) {
                if inside < 0.0 {
                    let (d2, e2) = (inside * inside, e.norm_squared());
                    if d2 >= in_plane2 * e2 || (!on_rim && d2 > margin * margin * e2) {
                        return false;
                    }
                }
            }
            true
        });
    }

    /// The faces at whose planes' foot points alone the sphere (`centre`,
    /// `radius`) can touch the listed `faces` while its centre moves less
    /// than `travel`, one face per plane (the one under the centre), in
    /// ascending order, into `out`; `false` (and `out` empty) when that does
    /// not hold and the full detection is needed. [`ContactPlane::contact`]
    /// of each then gives the sphere's contacts: the same as
    /// [`Self::contacts`] gives, bitwise while the foot point stays on the
    /// face, to round-off (and with the face named) where it has crossed
    /// onto another face of the plane. Checked once per list build, on the
    /// faces left by [`Self::drop_idle_plane_faces`]; most particles near a
    /// wall, in its corners too, qualify, whether its faces are larger or
    /// smaller than they are. It holds when every listed face lies in a
    /// plane, and for each of those planes the foot point is on a listed face
    /// of it, and
    /// - either the foot point is more than `travel` inside every edge (it
    ///   moves no more than the centre, so it stays on the face), and if other
    ///   listed faces lie in the plane, the face is farther than the radius
    ///   from the plane's rim (see `plane_rim`: no rim point is then in reach,
    ///   and the nearest points of those faces lead on towards the foot
    ///   point, no local minimum);
    /// - or the face is farther than radius + travel from the plane's rim and
    ///   the foot point farther than travel from the plane's outline (the face
    ///   itself is, or no outline edge of a listed face of the plane comes
    ///   that close: `foot_keeps_off_outline`): the foot point may cross onto
    ///   other faces of the plane (the same plane, to round-off), never out of
    ///   it, and no rim point comes in reach.
    ///
    /// [`ContactPlane::contact`]: crate::wall::ContactPlane::contact
    pub fn foot_faces(
        &self,
        walls: &WallSet,
        faces: &[u32],
        centre: &Vec3,
        radius: Real,
        travel: Real,
        out: &mut Vec<u32>,
    ) -> bool {
        out.clear();
        for (k, &g) in faces.iter().enumerate() {
            let plane = self.plane[g as usize];
            if plane == NO_PLANE {
                out.clear();
                return false;
            }
            if faces[..k].iter().any(|&h| self.plane[h as usize] == plane) {
                continue;
            }
            if !self.holds_foot_point(walls, faces, k, centre, radius, travel, out) {
                out.clear();
                return false;
            }
        }
        out.sort_unstable();
        !out.is_empty()
    }

    /// [`Self::foot_faces`] for the plane of `faces[k]`, its first listed
    /// face: push its face under the centre, when the conditions hold.
    #[allow(clippy::too_many_arguments)]
    fn holds_foot_point(
        &self,
        walls: &WallSet,
        faces: &[u32],
        k: usize,
        centre: &Vec3,
        radius: Real,
        travel: Real,
        out: &mut Vec<u32>,
    ) -> bool {
        let plane = self.plane[faces[k] as usize];
        let mut members = faces[k..]
            .iter()
            .copied()
            .filter(|&g| self.plane[g as usize] == plane);
        let alone = members.clone().count() == 1;
        let Some((f, foot)) = members.find_map(|g| {
            let face = &walls.faces[g as usize];
            let (_, foot) = foot_point(face, centre);
            edge_insides(face, foot)
                .all(|(inside, _)| inside >= 0.0)
                .then_some((g, foot))
        }) else {
            return false;
        };
        let face = &walls.faces[f as usize];
        let margin = travel_margin(travel, face);
        let deep = edge_insides(face, foot).all(|(inside, e)| {
            inside > 0.0 && inside * inside > margin * margin * e.norm_squared()
        });
        let rim = self.rim_clearance[f as usize];
        let on_face = deep && (alone || rim > radius * (1.0 + 1e-9));
        let in_plane = rim > (radius + travel) * (1.0 + 1e-9)
            && (self.outline_clearance[f as usize] > margin
                || self.foot_keeps_off_outline(walls, faces, k, &foot, travel));
        if on_face || in_plane {
            out.push(f);
        }
        on_face || in_plane
    }

    /// Whether the foot point `foot` on the plane of `faces[k]` (its first
    /// listed face) stays farther than `travel` from the plane's outline: no
    /// outline edge of a listed face of the plane within `travel` of the foot
    /// point comes that close. This lets a sphere in a concave valley of fine
    /// faces keep its foot points where its foot point on one wall lies near
    /// an edge between two faces along the valley.
    ///
    /// Why the listed faces suffice: the centre moves to c' with |c' − c| < t
    /// (t = `travel`). The plane's contact can only be wrong if the sphere
    /// then reaches the plane, |s'| < R, with its foot point q' out of the
    /// plane. The segment from q to q' leaves the plane at a point y of an
    /// outline edge, with |q − y| ≤ |q' − q| = L and L² + (|s| − R)² < t². So
    /// |c − y|² = s² + |q − y|² < t² + 2|s|R − R² ≤ (R + t)², as |s| ≤ R + t
    /// for a listed plane: y's face lies within radius + travel of the centre
    /// (the reach of the listing) and within `travel` of q, and
    /// [`Self::drop_idle_plane_faces`] keeps such faces of a plane.
    fn foot_keeps_off_outline(
        &self,
        walls: &WallSet,
        faces: &[u32],
        k: usize,
        foot: &Vec3,
        travel: Real,
    ) -> bool {
        let plane = self.plane[faces[k] as usize];
        faces[k..]
            .iter()
            .filter(|&&g| self.plane[g as usize] == plane)
            .all(|&g| {
                let face = &walls.faces[g as usize];
                let margin = travel_margin(travel, face);
                // faces beyond travel of the foot point by one edge line need no look
                let beyond = edge_insides(face, *foot).any(|(inside, e)| {
                    inside < 0.0 && inside * inside > margin * margin * e.norm_squared()
                });
                let first = self.corner_start[g as usize] as usize;
                let v = &face.vertices;
                beyond
                    || (0..v.len()).all(|j| {
                        !self.outline_edge[first + j]
                            || point_segment_distance(foot, &v[j], &v[(j + 1) % v.len()]) > margin
                    })
            })
    }

    /// Contacts with the triangle fan of polygon `fi`.
    fn fan_contacts(
        &self,
        walls: &WallSet,
        fi: u32,
        centre: &Vec3,
        radius: Real,
        out: &mut Vec<WallContact>,
    ) {
        let tol = 1e-9 * radius;
        {
            let face: &WallFace = &walls.faces[fi as usize];
            for t in
                self.face_start[fi as usize] as usize..self.face_start[fi as usize + 1] as usize
            {
                let (a, b, c) = (self.corner(t, 0), self.corner(t, 1), self.corner(t, 2));
                let (p, feature) = closest_point_on_triangle(centre, &a, &b, &c);
                let gap = centre - p;
                let dist2 = gap.norm_squared();
                if dist2 >= radius * radius || dist2 == 0.0 {
                    continue;
                }
                let tri = self.triangles[t];
                let minimum = match feature {
                    Feature::Face => true,
                    Feature::Edge(k) => self.edge_is_minimum(
                        centre,
                        &p,
                        tri[k as usize],
                        tri[(k as usize + 1) % 3],
                        tol,
                    ),
                    Feature::Vertex(k) => self.vertex_is_minimum(centre, tri[k as usize], tol),
                };
                // NOTE: a centre behind the wall (on the outer side of this
                // triangle) is not pushed further out.
                let n_out = (b - a).cross(&(c - a));
                if !minimum || gap.dot(&n_out) > 0.0 {
                    continue;
                }
                let dist = dist2.sqrt();
                let contact = WallContact {
                    face: fi,
                    patch: face.patch,
                    point: p,
                    normal: gap / dist,
                    overlap: radius - dist,
                };
                Self::push_unique(out, contact, radius);
            }
        }
    }
}

/// Whether a face is planar (to 1e-12 of its size) and convex.
fn is_flat_convex(face: &WallFace) -> bool {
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::wall::{face_interior_contacts, wall_contact::WallContact, ContactPlane};

    fn patch(w: &mut WallSet, name: &str, pts: &[[Real; 3]], faces: &[&[i32]]) {
        let flat: Vec<Real> = pts.iter().flatten().copied().collect();
        let mut offsets = vec![0];
        let mut labels = Vec::new();
        for f in faces {
            labels.extend_from_slice(f);
            offsets.push(labels.len() as i32);
        }
        w.add_patch(name, &flat, &offsets, &labels)
            .expect("valid patch");
    }

    /// [`mixed_plane`] with a wall rising from its edge x = 2 (a concave
    /// valley) and a drop beyond y = 2 (a convex ridge).
    fn mixed_plane_wall_and_drop() -> WallSet {
        let mut w = mixed_plane();
        patch(
            &mut w,
            "wall",
            &[
                [2.0, 0.0, 0.0],
                [2.0, 0.0, 1.0],
                [2.0, 2.0, 1.0],
                [2.0, 2.0, 0.0],
            ],
            &[&[0, 1, 2, 3]],
        );
        patch(
            &mut w,
            "drop",
            &[
                [0.0, 2.0, 0.0],
                [2.0, 2.0, 0.0],
                [2.0, 2.0, -1.0],
                [0.0, 2.0, -1.0],
            ],
            &[&[0, 1, 2, 3]],
        );
        w
    }

    /// The polygon path and the triangle-fan path find the same contacts, for
    /// spheres all over a mesh of mixed polygons with edges, vertices and a groove.
    #[test]
    fn polygon_path_agrees_with_the_triangle_fans() {
        let w = mixed_plane_wall_and_drop();
        let s = RigidSurface::build(&w);
        let faces = all_faces(&w);
        let (mut a, mut b) = (Vec::new(), Vec::new());
        let mut rng = crate::math::SplitMix64::new(4);
        let mut compared = 0;
        for _ in 0..20_000 {
            let c = Vec3::new(
                2.2 * rng.next_unit(),
                2.2 * rng.next_unit(),
                0.3 * rng.next_unit() - 0.1,
            );
            s.contacts(&w, &faces, &c, 0.15, &mut a);
            s.contacts_by_triangles(&w, &faces, &c, 0.15, &mut b);
            assert_eq!(a.len(), b.len(), "at {c:?}: {a:?} vs {b:?}");
            for k in &a {
                assert!(
                    b.iter().any(|j| (j.point - k.point).norm() < 1e-9
                        && (j.overlap - k.overlap).abs() < 1e-12),
                    "at {c:?}"
                );
            }
            compared += a.len();
        }
        assert!(compared > 1000);
    }

    /// [`mixed_plane_wall_and_drop`] and, beside it in the same plane, two
    /// floors of 8 x 8 squares of 0.125, [3, 4] and [4.05, 5.05] by [0, 1], a
    /// slot of 0.05 between them and a hole in the first (its square (3, 2)):
    /// a sphere over a face near the slot or the hole also touches their far
    /// rim, a real contact in the same plane; faces away from the rims have a
    /// clearance to skip by.
    fn with_slot_and_hole() -> WallSet {
        let mut w = mixed_plane_wall_and_drop();
        for (name, x0, hole) in [("left", 3.0, Some((3, 2))), ("right", 4.05, None)] {
            let mut pts = Vec::new();
            for j in 0..9 {
                for i in 0..9 {
                    pts.push([x0 + 0.125 * i as Real, 0.125 * j as Real, 0.0]);
                }
            }
            let quads: Vec<Vec<i32>> = (0..8)
                .flat_map(|j| (0..8).map(move |i| (i, j)))
                .filter(|&ij| Some(ij) != hole)
                .map(|(i, j)| {
                    let id = |a: i32, b: i32| a + 9 * b;
                    vec![id(i, j), id(i, j + 1), id(i + 1, j + 1), id(i + 1, j)]
                })
                .collect();
            let quad_refs: Vec<&[i32]> = quads.iter().map(|q| &q[..]).collect();
            patch(&mut w, name, &pts, &quad_refs);
        }
        // the left floor's edge x = 3 rises into a wall and its edge y = 0
        // drops, both meshed in squares that share the floor's edges: a concave
        // valley and a convex ridge edge for edge with the floor
        let step = 0.125;
        grid_patch(
            &mut w,
            "rise",
            [3.0, 0.0, 0.0],
            [0.0, step, 0.0],
            [0.0, 0.0, step],
        );
        grid_patch(
            &mut w,
            "ridge",
            [3.0, 0.0, 0.0],
            [0.0, 0.0, -step],
            [step, 0.0, 0.0],
        );
        w
    }

    /// A patch of 8 x 8 squares with corners origin + i u + j v, its normal
    /// along v × u (out of the domain).
    fn grid_patch(w: &mut WallSet, name: &str, origin: [Real; 3], u: [Real; 3], v: [Real; 3]) {
        let mut pts = Vec::new();
        for j in 0..9 {
            for i in 0..9 {
                pts.push([0, 1, 2].map(|a| origin[a] + u[a] * i as Real + v[a] * j as Real));
            }
        }
        let id = |a: i32, b: i32| a + 9 * b;
        let quads: Vec<Vec<i32>> = (0..8)
            .flat_map(|j| {
                (0..8).map(move |i| vec![id(i, j), id(i, j + 1), id(i + 1, j + 1), id(i + 1, j)])
            })
            .collect();
        let quad_refs: Vec<&[i32]> = quads.iter().map(|q| &q[..]).collect();
        patch(w, name, &pts, &quad_refs);
    }

    /// The faces of a sphere as the neighbour-list build lists them: those
    /// within radius + skin, less those that cannot touch it, the nearest
    /// first.
    fn listed_faces(s: &RigidSurface, w: &WallSet, c: &Vec3, radius: Real, skin: Real) -> Vec<u32> {
        let mut near: Vec<u32> = all_faces(w)
            .into_iter()
            .filter(|&f| w.faces[f as usize].reached_by(c, radius + skin))
            .collect();
        s.drop_idle_plane_faces(w, c, radius, 0.5 * skin, &mut near);
        if !near.is_empty() {
            crate::scene::nearest_face_first(w, c, &mut near);
        }
        near
    }

    /// A displacement of `centre` shorter than `travel`, in any direction.
    fn moved(rng: &mut crate::math::SplitMix64, centre: &Vec3, travel: Real) -> Vec3 {
        let d = Vec3::new(
            rng.next_unit() - 0.5,
            rng.next_unit() - 0.5,
            rng.next_unit() - 0.5,
        );
        centre + d * (travel * rng.next_unit() / d.norm())
    }

    /// Two lists of contacts of the sphere centred at `at` are the same to
    /// round-off (and of the same patches); the normal to round-off over the
    /// distance of the centre from the wall, which a centre 1e-7 from it
    /// makes 1e-9.
    fn assert_same_contacts(a: &[WallContact], b: &[WallContact], at: &Vec3) {
        assert_eq!(a.len(), b.len(), "at {at:?}: {a:?} vs {b:?}");
        for x in a {
            let normal_tol = 1e-12 + 1e-13 / (at - x.point).norm();
            assert!(
                b.iter().any(|y| x.patch == y.patch
                    && (x.point - y.point).norm() < 1e-12
                    && (x.normal - y.normal).norm() < normal_tol
                    && (x.overlap - y.overlap).abs() < 1e-12),
                "at {at:?}: {a:?} vs {b:?}"
            );
        }
    }

    /// A sphere whose listed faces pass `foot_faces` at the list build gets
    /// from its planes, wherever its centre moves within `travel`, the
    /// contacts of the full detection and of the triangle fans of every face
    /// (the reference path): bitwise while each foot point stays on its face,
    /// to round-off where it has crossed onto another face of the plane. Near
    /// convex edges and corners, the slot, the hole, the groove and the drop
    /// the test refuses, and the full detection is used; in the concave
    /// valley (obtuse, so that a foot point may leave its plane) it holds
    /// with one plane on each side.
    #[test]
    fn foot_point_contacts_hold_while_the_centre_moves_less_than_travel() {
        let w = with_slot_and_hole();
        let s = RigidSurface::build(&w);
        let all = all_faces(&w);
        let skin = 0.04;
        let travel = 0.5 * skin;
        let (mut full, mut reference) = (Vec::new(), Vec::new());
        let mut rng = crate::math::SplitMix64::new(23);
        // the fine floors' squares whose rim clearance a sphere may just exceed
        let floor =
            |f: &usize| ["left", "right"].contains(&w.patch_names[w.faces[*f].patch].as_str());
        let ladder: Vec<usize> = (0..w.faces.len())
            .filter(|f| floor(f) && s.rim_clearance[*f] > 0.07)
            .collect();
        let (mut qualified, mut refused, mut touching, mut crossed, mut valley) = (0, 0, 0, 0, 0);
        // qualified with a foot point near an edge of a face on the outline
        let mut near_outline = 0;
        let mut feet = Vec::new();
        for n in 0..80_000 {
            let (c, radius) = if n % 4 == 3 {
                // in the valley between the left floor and the rise
                let c = Vec3::new(
                    2.95 + 0.3 * rng.next_unit(),
                    rng.next_unit(),
                    0.25 * rng.next_unit(),
                );
                (c, 0.05 + 0.15 * rng.next_unit())
            } else if n % 4 != 0 {
                let c = Vec3::new(
                    5.3 * rng.next_unit() - 0.1,
                    2.2 * rng.next_unit() - 0.1,
                    0.12 * rng.next_unit() - 0.02,
                );
                // from smaller than the floors' squares to wider than the slot
                (c, 0.05 + 0.15 * rng.next_unit())
            } else {
                // over a fine square, a radius within travel below its rim
                // clearance, the centre low: where the rim comes closest
                let f = ladder[(rng.next_unit() * ladder.len() as Real) as usize % ladder.len()];
                let radius = s.rim_clearance[f] - travel * rng.next_unit();
                let o = w.faces[f].centre;
                let c = Vec3::new(
                    o.x + 0.125 * (rng.next_unit() - 0.5),
                    o.y + 0.125 * (rng.next_unit() - 0.5),
                    0.1 * radius * rng.next_unit(),
                );
                (c, radius)
            };
            let near = listed_faces(&s, &w, &c, radius, skin);
            if near.is_empty() {
                continue;
            }
            if !s.foot_faces(&w, &near, &c, radius, travel, &mut feet) {
                refused += 1;
                continue;
            }
            qualified += 1;
            valley += (feet.len() > 1) as usize;
            near_outline += feet.iter().any(|&f| {
                let face = &w.faces[f as usize];
                let (_, foot) = foot_point(face, &c);
                s.outline_clearance[f as usize] <= travel
                    && edge_insides(face, foot).any(|(inside, e)| inside < travel * e.norm())
            }) as usize;
            let planes: Vec<ContactPlane> =
                feet.iter().map(|&f| ContactPlane::of_face(&w, f)).collect();
            let moves = if n % 4 == 0 { 8 } else { 4 };
            for j in 0..moves {
                let x = if n % 4 != 0 {
                    moved(&mut rng, &c, travel)
                } else {
                    // the full travel, along the floor and into it, all round
                    let t = std::f64::consts::TAU * (j as Real + rng.next_unit()) / 8.0;
                    c + Vec3::new(t.cos(), t.sin(), -0.3).normalize() * (travel * 0.999)
                };
                let fast: Vec<WallContact> = planes
                    .iter()
                    .filter_map(|p| p.contact(&x, radius))
                    .collect();
                s.contacts(&w, &near, &x, radius, &mut full);
                s.contacts_by_triangles(&w, &all, &x, radius, &mut reference);
                assert_same_contacts(&fast, &full, &x);
                assert_same_contacts(&fast, &reference, &x);
                for a in &fast {
                    match full.iter().find(|b| b.face == a.face) {
                        Some(b) => assert_eq!(a, b),
                        None => crossed += 1,
                    }
                }
                touching += fast.len();
            }
        }
        assert!(
            qualified > 1000
                && refused > 2000
                && touching > 2000
                && crossed > 100
                && valley > 100
                && near_outline > 100,
            "{qualified} {refused} {touching} {crossed} {valley} {near_outline}"
        );
    }

    /// The faces a build drops never touch the sphere while it moves less
    /// than travel: the full detection over the listed faces gives the
    /// contacts of the triangle fans of every face, for spheres over mixed
    /// polygons, a concave valley, a convex drop, a slot and a hole. Most
    /// spheres over the fine floors keep a few of their faces.
    #[test]
    fn dropped_plane_faces_never_touch() {
        let w = with_slot_and_hole();
        let s = RigidSurface::build(&w);
        let all = all_faces(&w);
        let skin = 0.04;
        let (mut full, mut reference) = (Vec::new(), Vec::new());
        let mut rng = crate::math::SplitMix64::new(31);
        let (mut listed, mut kept, mut touching) = (0, 0, 0);
        for _ in 0..20_000 {
            let c = Vec3::new(
                5.3 * rng.next_unit() - 0.1,
                2.2 * rng.next_unit() - 0.1,
                0.3 * rng.next_unit() - 0.1,
            );
            let radius = 0.05 + 0.2 * rng.next_unit();
            let near = listed_faces(&s, &w, &c, radius, skin);
            if c.x > 3.0 {
                // over the fine floors
                kept += near.len();
                listed += all
                    .iter()
                    .filter(|&&f| w.faces[f as usize].reached_by(&c, radius + skin))
                    .count();
            }
            for _ in 0..3 {
                let x = moved(&mut rng, &c, 0.5 * skin);
                s.contacts(&w, &near, &x, radius, &mut full);
                s.contacts_by_triangles(&w, &all, &x, radius, &mut reference);
                assert_same_contacts(&full, &reference, &x);
                touching += full.len();
            }
        }
        assert!(
            touching > 5000 && 10 * kept < 6 * listed,
            "{touching} {kept} of {listed}"
        );
    }

    /// The rim clearance of every face against the distance from its fan
    /// triangles to points sampled along the rim edges (edges that one face
    /// of the plane has, other than concave valleys with another plane), and
    /// capped at the reach when the surface is built for one.
    #[test]
    fn rim_clearances_are_exact_up_to_the_reach() {
        let w = with_slot_and_hole();
        let exact = RigidSurface::build(&w);
        let reach = 0.3;
        let capped = RigidSurface::build_with_reach(&w, reach);
        let key = |p: &Vec3| [p.x, p.y, p.z].map(|x| (x * 1e9).round() as i64);
        let edges_of = |f: &WallFace| -> Vec<(Vec3, Vec3)> {
            let v = &f.vertices;
            (0..v.len()).map(|k| (v[k], v[(k + 1) % v.len()])).collect()
        };
        let same_edge = |a: (Vec3, Vec3), b: (Vec3, Vec3)| {
            (key(&a.0) == key(&b.0) && key(&a.1) == key(&b.1))
                || (key(&a.0) == key(&b.1) && key(&a.1) == key(&b.0))
        };
        let mut checked = 0;
        for (f, face) in w.faces.iter().enumerate() {
            let p = exact.plane[f];
            if p == NO_PLANE {
                continue;
            }
            let mut rim = Vec::new();
            for (g, other) in w
                .faces
                .iter()
                .enumerate()
                .filter(|&(g, _)| exact.plane[g] == p)
            {
                for e in edges_of(other) {
                    let sharing: Vec<usize> = (0..w.faces.len())
                        .filter(|&h| {
                            h != g && edges_of(&w.faces[h]).into_iter().any(|x| same_edge(x, e))
                        })
                        .collect();
                    let in_plane = sharing.iter().any(|&h| exact.plane[h] == p);
                    let valley = sharing.len() == 1 && {
                        let h = &w.faces[sharing[0]];
                        exact.plane[sharing[0]] != NO_PLANE
                            && (h.centre - other.centre).dot(&other.normal) < 0.0
                            && (other.centre - h.centre).dot(&h.normal) < 0.0
                    };
                    if !in_plane && !valley {
                        rim.push(e);
                    }
                }
            }
            let mut sampled = Real::INFINITY;
            for (a, b) in &rim {
                for k in 0..=200 {
                    let x = a + (b - a) * (k as Real / 200.0);
                    for [t0, t1, t2] in face.triangles() {
                        let (q, _) = closest_point_on_triangle(&x, &t0, &t1, &t2);
                        sampled = sampled.min((x - q).norm());
                    }
                }
            }
            let c = exact.rim_clearance[f];
            // the samples along an edge are at most 1/400 of its length from its nearest point
            assert!(
                c <= sampled + 1e-12 && sampled - c <= 1e-2 + 1e-9 * sampled,
                "face {f}: {c} vs sampled {sampled}"
            );
            let expected = c.min(reach * (1.0 - 1e-9));
            assert!(
                (capped.rim_clearance[f] - expected).abs() <= 1e-12,
                "face {f}: {} vs {expected}",
                capped.rim_clearance[f]
            );
            checked += (c > 0.0) as usize;
        }
        assert!(checked > 50, "{checked}");
        // the left floor's squares along the valley x = 3 keep a clearance
        // (the hole is nearest), those along the ridge y = 0 touch the rim
        let at = |x: Real, y: Real| {
            (0..w.faces.len())
                .find(|&f| (w.faces[f].centre - Vec3::new(x, y, 0.0)).norm() < 1e-9)
                .expect("a square")
        };
        let to_hole = (0.25 as Real).hypot(0.125);
        assert!((exact.rim_clearance[at(3.0625, 0.5625)] - to_hole).abs() < 1e-9);
        assert_eq!(exact.rim_clearance[at(3.5625, 0.0625)], 0.0);
    }

    /// Skipping the rest of a plane once its first face clears it loses no
    /// contact and adds none: against the triangle fans of every face, for
    /// spheres over a mixed plane, a concave wall, a convex drop and floors
    /// with a slot and a hole (whose rims are real contacts next to a face
    /// interior of the same plane, and bound the rim clearance),
    /// with the nearest face first (as the neighbour-list build orders them)
    /// and with a random face first.
    #[test]
    fn skipping_a_cleared_plane_loses_no_contact() {
        let w = with_slot_and_hole();
        let s = RigidSurface::build(&w);
        let faces = all_faces(&w);
        let (mut a, mut b) = (Vec::new(), Vec::new());
        let mut rng = crate::math::SplitMix64::new(11);
        let (mut compared, mut rims, mut cleared) = (0, 0, 0);
        for n in 0..40_000 {
            let c = if n % 2 == 0 {
                Vec3::new(
                    2.2 * rng.next_unit(),
                    2.2 * rng.next_unit(),
                    0.3 * rng.next_unit() - 0.1,
                )
            } else {
                Vec3::new(
                    3.0 + 2.05 * rng.next_unit(),
                    rng.next_unit(),
                    0.35 * rng.next_unit(),
                )
            };
            let r = 0.05 + 0.35 * rng.next_unit();
            s.contacts_by_triangles(&w, &faces, &c, r, &mut b);
            let mut ordered = faces.clone();
            crate::scene::nearest_face_first(&w, &c, &mut ordered);
            let mut shuffled = faces.clone();
            let k = (rng.next_unit() * faces.len() as Real) as usize % faces.len();
            shuffled[..=k].rotate_right(1);
            for list in [&ordered, &shuffled] {
                s.contacts(&w, list, &c, r, &mut a);
                assert_eq!(a.len(), b.len(), "at {c:?}, r {r}: {a:?} vs {b:?}");
                for (x, y) in a.iter().zip(&b) {
                    assert!(
                        (x.point - y.point).norm() < 1e-9 && (x.overlap - y.overlap).abs() < 1e-12,
                        "at {c:?}, r {r}: {a:?} vs {b:?}"
                    );
                }
                compared += a.len();
            }
            // the rim clearance at work: a disk crossing its first face's
            // edges, and clear of the rim
            let first = ordered[0] as usize;
            if c.x > 3.0 && s.rim_clearance[first] > 0.0 && c.z < r {
                let rho = (r * r - c.z * c.z).sqrt();
                let centre = w.faces[first].centre;
                let out_x = (c.x - centre.x).abs() + rho > 0.0625;
                if out_x && rho <= s.rim_clearance[first] {
                    cleared += 1;
                }
            }
            // a face interior and a far rim at once
            if c.x > 3.0 && a.len() == 2 && b.iter().any(|k| k.normal.z < 0.999) {
                rims += 1;
            }
        }
        assert!(
            compared > 10_000 && rims > 100 && cleared > 1000,
            "{compared} contacts, {rims} at a rim, {cleared} spheres cleared by a rim clearance"
        );
    }

    fn all_faces(w: &WallSet) -> Vec<u32> {
        (0..w.faces.len() as u32).collect()
    }

    fn rigid(w: &WallSet, c: Vec3, r: Real) -> Vec<WallContact> {
        let s = RigidSurface::build(w);
        let mut out = Vec::new();
        s.contacts(w, &all_faces(w), &c, r, &mut out);
        out
    }

    /// The plane z = 0 meshed as triangles, quads and an irregular pentagon
    /// (domain above): one contact wherever the sphere sits, normal +z.
    fn mixed_plane() -> WallSet {
        let mut w = WallSet::default();
        // vertices seen from above, faces ordered clockwise (outward normal −z)
        let pts = [
            [0.0, 0.0, 0.0],
            [1.0, 0.0, 0.0],
            [2.0, 0.0, 0.0],
            [0.0, 1.0, 0.0],
            [1.0, 1.0, 0.0],
            [2.0, 1.0, 0.0],
            [0.0, 2.0, 0.0],
            [1.3, 2.0, 0.0],
            [2.0, 2.0, 0.0],
            [0.6, 1.5, 0.0],
        ];
        patch(
            &mut w,
            "floor",
            &pts,
            &[
                &[0, 3, 4, 1],
                &[1, 4, 5],
                &[1, 5, 2],
                &[3, 6, 9],
                &[6, 7, 9],
                &[3, 9, 7, 8, 4],
                &[4, 8, 5],
            ],
        );
        w
    }

    #[test]
    fn tessellated_plane_gives_one_contact_everywhere() {
        let w = mixed_plane();
        for f in &w.faces {
            assert!(
                (f.normal - Vec3::new(0.0, 0.0, -1.0)).norm() < 1e-12,
                "{:?}",
                f.normal
            );
        }
        // face interiors, shared edges, shared vertices, face centres
        for (x, y) in [
            (0.5, 0.5),
            (1.0, 0.5),
            (1.0, 1.0),
            (1.5, 1.0),
            (0.6, 1.5),
            (1.3, 1.8),
            (1.7, 0.3),
            (0.0, 1.0),
        ] {
            let out = rigid(&w, Vec3::new(x, y, 0.08), 0.1);
            assert_eq!(out.len(), 1, "at ({x}, {y}): {out:?}");
            assert!((out[0].overlap - 0.02).abs() < 1e-12);
            assert!((out[0].normal - Vec3::z()).norm() < 1e-12);
        }
    }

    /// A ridge: faces z = 0 (x < 0) and x = 0 (z < 0) meeting at a convex edge
    /// along y; the domain is the outside (x > 0 or z > 0 quadrants' union).
    fn ridge() -> WallSet {
        let mut w = WallSet::default();
        let pts = [
            [-1.0, 0.0, 0.0],
            [-1.0, 1.0, 0.0],
            [0.0, 1.0, 0.0],
            [0.0, 0.0, 0.0],
            [0.0, 1.0, -1.0],
            [0.0, 0.0, -1.0],
        ];
        // top face (normal out of domain is −z), side face (normal −x)
        patch(&mut w, "step", &pts, &[&[0, 1, 2, 3], &[3, 2, 4, 5]]);
        w
    }

    #[test]
    fn convex_edge_gives_one_contact_along_the_feature() {
        let w = ridge();
        assert!((w.faces[0].normal - Vec3::new(0.0, 0.0, -1.0)).norm() < 1e-12);
        assert!((w.faces[1].normal - Vec3::new(-1.0, 0.0, 0.0)).norm() < 1e-12);
        let s = 0.07 / 2.0_f64.sqrt();
        let c = Vec3::new(s, 0.5, s);
        let out = rigid(&w, c, 0.1);
        assert_eq!(out.len(), 1, "{out:?}");
        let n = Vec3::new(1.0, 0.0, 1.0).normalize();
        assert!((out[0].normal - n).norm() < 1e-12);
        assert!((out[0].overlap - 0.03).abs() < 1e-12);
        // face interiors alone miss it: the sphere would sink into the edge
        let bins = crate::wall::FaceBins::build(&w.faces, 0.5);
        let mut scratch = Vec::new();
        let mut naive = Vec::new();
        bins.candidates(
            &(c - Vec3::repeat(0.1)),
            &(c + Vec3::repeat(0.1)),
            &mut scratch,
        );
        face_interior_contacts(&w, &scratch, &c, 0.1, &mut naive);
        assert!(naive.is_empty(), "{naive:?}");
        // on the top face, past the edge: the face contact only
        let out = rigid(&w, Vec3::new(-0.2, 0.5, 0.09), 0.1);
        assert_eq!(out.len(), 1);
        assert!((out[0].normal - Vec3::z()).norm() < 1e-12);
    }

    #[test]
    fn convex_vertex_gives_one_contact() {
        // the corner x, y, z <= 0 of a solid block: three faces, domain outside
        let mut w = WallSet::default();
        let pts = [
            [0.0, 0.0, 0.0],
            [-1.0, 0.0, 0.0],
            [-1.0, -1.0, 0.0],
            [0.0, -1.0, 0.0],
            [0.0, 0.0, -1.0],
            [0.0, -1.0, -1.0],
            [-1.0, 0.0, -1.0],
        ];
        patch(
            &mut w,
            "block",
            &pts,
            &[&[0, 3, 2, 1], &[0, 4, 5, 3], &[0, 1, 6, 4]],
        );
        for f in &w.faces {
            assert!(f.normal.dot(&Vec3::repeat(1.0)) < 0.0, "{:?}", f.normal);
        }
        let c = Vec3::repeat(0.05 / 3.0_f64.sqrt());
        let out = rigid(&w, c, 0.1);
        assert_eq!(out.len(), 1, "{out:?}");
        assert!((out[0].normal - Vec3::repeat(1.0).normalize()).norm() < 1e-12);
        assert!((out[0].overlap - 0.05).abs() < 1e-12);
    }

    #[test]
    fn v_groove_and_concave_corner_give_one_contact_per_face() {
        // V-groove: planes through the y axis at 30° to the horizontal, domain above
        let a = 30.0_f64.to_radians();
        let (ca, sa) = (a.cos(), a.sin());
        let mut w = WallSet::default();
        let pts = [
            [0.0, 0.0, 0.0],
            [0.0, 1.0, 0.0],
            [-ca, 1.0, sa],
            [-ca, 0.0, sa],
            [ca, 1.0, sa],
            [ca, 0.0, sa],
        ];
        patch(&mut w, "groove", &pts, &[&[0, 3, 2, 1], &[0, 1, 4, 5]]);
        let r = 0.1;
        let c = Vec3::new(0.0, 0.5, 0.099 / ca);
        let out = rigid(&w, c, r);
        assert_eq!(out.len(), 2, "{out:?}");
        for k in &out {
            assert!((k.overlap - 0.001).abs() < 1e-9, "{k:?}");
        }
        // corner of a box (x, y, z >= 0): three faces
        let mut w = WallSet::default();
        let pts = [
            [0.0, 0.0, 0.0],
            [1.0, 0.0, 0.0],
            [1.0, 1.0, 0.0],
            [0.0, 1.0, 0.0],
            [0.0, 0.0, 1.0],
            [0.0, 1.0, 1.0],
            [1.0, 0.0, 1.0],
        ];
        patch(
            &mut w,
            "box",
            &pts,
            &[&[0, 3, 2, 1], &[0, 4, 5, 3], &[0, 1, 6, 4]],
        );
        let out = rigid(&w, Vec3::repeat(0.09), 0.1);
        assert_eq!(out.len(), 3, "{out:?}");
    }
}
