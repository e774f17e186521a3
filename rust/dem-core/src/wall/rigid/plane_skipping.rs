//! What spares RIGID work on planes of faces: a plane that clears the others
//! (its contact disk inside a face or clear of its rim), faces dropped while
//! idle, and particles whose contacts can only be at the foot points of
//! their centres on the planes under them.

use super::*;

/// `travel` widened for round-off on `face`: how far a foot point on it is
/// taken to move.
pub(super) fn travel_margin(travel: Real, face: &WallFace) -> Real {
    travel * (1.0 + 1e-9) + 1e-12 * face.circumradius
}

impl RigidSurface {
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
    pub(super) fn plane_clears_others(
        &self,
        walls: &WallSet,
        fi: u32,
        centre: &Vec3,
        radius: Real,
    ) -> bool {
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
    pub(super) fn holds_foot_point(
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
    pub(super) fn foot_keeps_off_outline(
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
}
