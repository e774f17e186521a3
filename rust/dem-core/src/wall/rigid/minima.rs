//! RIGID's query: the candidates of the faces near a sphere, kept where they
//! are local minima of the distance to the wall surface, one per feature.

use super::*;

impl RigidSurface {
    pub(super) fn corner(&self, t: usize, k: usize) -> Vec3 {
        self.vertices[self.triangles[t][k] as usize]
    }

    /// Whether no direction along the surface from `p` (on edge (u, w))
    /// leads closer to `x`.
    pub(super) fn edge_is_minimum(&self, x: &Vec3, p: &Vec3, u: u32, w: u32, tol: Real) -> bool {
        let tris = self
            .edge_triangles
            .get(&(u.min(w), u.max(w)))
            .map_or(&[][..], |v| &v[..]);
        self.edge_is_minimum_among(x, p, u, w, tris, tol)
    }

    /// [`Self::edge_is_minimum`] with the triangles sharing the edge given.
    pub(super) fn edge_is_minimum_among(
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
    pub(super) fn vertex_is_minimum(&self, x: &Vec3, v: u32, tol: Real) -> bool {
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

    #[cfg(test)]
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
    pub(super) fn push_unique(out: &mut Vec<WallContact>, contact: WallContact, radius: Real) {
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
    pub(super) fn polygon_contact(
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
    pub(super) fn push_point_contact(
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

    /// Contacts with the triangle fan of polygon `fi`.
    pub(super) fn fan_contacts(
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

impl WallDetection for RigidSurface {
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
    fn contacts(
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
}
