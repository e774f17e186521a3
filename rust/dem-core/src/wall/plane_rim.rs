//! Planes of the wall surface, and how far each face lies from its plane's rim.
//!
//! Flat convex faces of one patch with the same outward normal and offset
//! form a plane (a wall meshed finely is one plane of many faces). The rim of
//! a plane is made of the edges that are not shared by two of its faces: the
//! plane's outline, and the edges of slots, holes and of faces of other kinds
//! beside it, except where the outline is a concave valley with a flat face of
//! another plane: a point of a concave valley is never a local minimum of the
//! distance from a centre in front of both faces (going into either face leads
//! closer), and a centre behind a flat face has no contact with it. Away from
//! the rim the distance from a sphere centre to the
//! plane's faces has no local minimum but the centre's foot point: from any
//! other point, an edge shared within the plane or a corner surrounded by the
//! plane's faces, the surface leads on towards the foot point. So a sphere
//! whose foot point lies farther than its radius from the rim has one contact
//! with the whole plane, whichever face the foot point is on
//! ([`crate::wall::RigidSurface::foot_faces`]).
//!
//! [`clearances`] gives, for each face, its distances to the rim and to the
//! outline of its plane, exact up to a reach set by the largest sphere
//! (nothing farther is ever asked), found through cubic bins of the outline's
//! edges.

use super::wall_set::WallSet;
use crate::geom::polygon::polygon_segment_distance;
use crate::math::{Real, Vec3};
use std::collections::HashMap;

/// The plane number of a face that is not flat and convex.
pub const NO_PLANE: u32 = u32::MAX;

/// The plane number of each face: flat convex faces of one patch with the same
/// outward normal and offset, both rounded to 1e-12 (the offset of the
/// surface's extent `size`), share one; [`NO_PLANE`] for the others.
pub fn planes(walls: &WallSet, flat_convex: &[bool], size: Real) -> Vec<u32> {
    let mut index: HashMap<[i64; 5], u32> = HashMap::new();
    let q = |x: Real| (x * 1e12).round() as i64;
    walls
        .faces
        .iter()
        .zip(flat_convex)
        .map(|(face, &flat)| {
            if !flat {
                return NO_PLANE;
            }
            let n = face.normal;
            let key = [
                q(n.x),
                q(n.y),
                q(n.z),
                q(n.dot(&face.centre) / size.max(Real::MIN_POSITIVE)),
                face.patch as i64,
            ];
            let next = index.len() as u32;
            *index.entry(key).or_insert(next)
        })
        .collect()
}

/// The corners of the surface's polygon faces, as indices into its merged
/// vertices (so that faces sharing an edge share its two indices).
pub struct Corners<'a> {
    /// Vertex positions [m].
    pub vertices: &'a [Vec3],
    /// Start of each face's corners (length faces + 1).
    pub start: &'a [u32],
    /// Vertex index of each corner.
    pub ids: &'a [u32],
}

impl Corners<'_> {
    fn of(&self, f: usize) -> &[u32] {
        &self.ids[self.start[f] as usize..self.start[f + 1] as usize]
    }
}

/// Most bins one face's query may visit before its plane's outline edges are
/// all tested instead (a face far larger than the reach).
const MAX_QUERY_BINS: usize = 1 << 14;

/// How far each face lies from the edges of its plane.
#[derive(Clone, Debug, Default)]
pub struct Clearances {
    /// From the rim (the outline less its concave valleys).
    pub rim: Vec<Real>,
    /// From the outline (every edge not shared within the plane): how far the
    /// foot point of a centre over the face may move and stay in the plane.
    pub outline: Vec<Real>,
    /// For each corner of each face (aligned with [`Corners::ids`]): whether
    /// the edge from it to the next corner is on the outline of the face's
    /// plane; `false` for faces of no plane.
    pub outline_edge: Vec<bool>,
}

/// For each face of a plane, its distances to the rim and to the outline of
/// its plane, exact up to `reach` and `reach` where farther (less a 1e-9 share
/// for round-off: lower bounds); zero for faces of no plane and for faces
/// touching them.
pub fn clearances(
    walls: &WallSet,
    plane: &[u32],
    corners: &Corners<'_>,
    reach: Real,
) -> Clearances {
    let outline = PlaneOutline::find(walls, plane, corners);
    let bins = OutlineBins::build(&outline.edges, corners, reach);
    let cap = if reach.is_finite() {
        reach
    } else {
        Real::INFINITY
    };
    let mut out = Clearances::default();
    for (f, &p) in plane.iter().enumerate() {
        let ids = corners.of(f);
        out.outline_edge.extend((0..ids.len()).map(|k| {
            let (u, w) = edge(ids, k);
            p != NO_PLANE && outline.at_edge[&(p, u, w)] != 2
        }));
    }
    let mut seen = vec![u32::MAX; outline.edges.len()];
    let mut near = Vec::new();
    for (f, &p) in plane.iter().enumerate() {
        if p == NO_PLANE {
            out.rim.push(0.0);
            out.outline.push(0.0);
            continue;
        }
        let poly: Vec<Vec3> = corners
            .of(f)
            .iter()
            .map(|&v| corners.vertices[v as usize])
            .collect();
        // the outline edges that may lie within reach of the face
        near.clear();
        if !bins.edges_near(&poly, p, f as u32, cap, &mut seen, &mut near) {
            near.extend_from_slice(&outline.of_plane[p as usize]);
        }
        let normal = walls.faces[f].normal;
        let (mut rim_clear, mut outline_clear) = (cap, cap);
        for &e in &near {
            let (_, u, w) = outline.edges[e as usize];
            let (a, b) = (corners.vertices[u as usize], corners.vertices[w as usize]);
            let d = polygon_segment_distance(&poly, &normal, &a, &b);
            outline_clear = outline_clear.min(d);
            if outline.on_rim[e as usize] {
                rim_clear = rim_clear.min(d);
            }
        }
        out.rim.push(rim_clear * (1.0 - 1e-9));
        out.outline.push(outline_clear * (1.0 - 1e-9));
    }
    out
}

/// The edge from corner `k` of a face with corners `ids` to the next, by its
/// two vertices, the smaller first.
fn edge(ids: &[u32], k: usize) -> (u32, u32) {
    let (u, w) = (ids[k], ids[if k + 1 == ids.len() { 0 } else { k + 1 }]);
    (u.min(w), u.max(w))
}

/// The outline of every plane: the edges of its faces not shared by two of
/// them, and which of those are on its rim (not a concave valley).
struct PlaneOutline {
    /// How many faces of its plane share each edge, by (plane, vertices).
    at_edge: HashMap<(u32, u32, u32), u32>,
    /// The outline's edges as (plane, vertices), sorted.
    edges: Vec<(u32, u32, u32)>,
    /// Whether each outline edge is on the rim.
    on_rim: Vec<bool>,
    /// The outline edges of each plane.
    of_plane: Vec<Vec<u32>>,
}

impl PlaneOutline {
    fn find(walls: &WallSet, plane: &[u32], corners: &Corners<'_>) -> Self {
        let n_faces = plane.len();
        let mut at_edge: HashMap<(u32, u32, u32), u32> = HashMap::new();
        for f in (0..n_faces).filter(|&f| plane[f] != NO_PLANE) {
            let ids = corners.of(f);
            for k in 0..ids.len() {
                let (u, w) = edge(ids, k);
                *at_edge.entry((plane[f], u, w)).or_insert(0) += 1;
            }
        }
        // the faces at each edge, of any plane
        let mut faces_at: HashMap<(u32, u32), Vec<u32>> = HashMap::new();
        for f in 0..n_faces {
            let ids = corners.of(f);
            for k in 0..ids.len() {
                faces_at.entry(edge(ids, k)).or_default().push(f as u32);
            }
        }
        let size = |f: u32| walls.faces[f as usize].circumradius;
        // whether the edge joins a face of the plane to a flat face of another
        // plane across a concave valley: each face's centre in front of the other
        let concave = |p: u32, u: u32, w: u32| {
            let [g, h] = faces_at[&(u, w)][..] else {
                return false;
            };
            let (g, h) = if plane[g as usize] == p {
                (g, h)
            } else {
                (h, g)
            };
            let (fg, fh) = (&walls.faces[g as usize], &walls.faces[h as usize]);
            let tol = 1e-9 * size(g).max(size(h));
            plane[g as usize] == p
                && plane[h as usize] != p
                && plane[h as usize] != NO_PLANE
                && (fh.centre - fg.centre).dot(&fg.normal) < -tol
                && (fg.centre - fh.centre).dot(&fh.normal) < -tol
        };
        let mut edges: Vec<(u32, u32, u32)> = at_edge
            .iter()
            .filter(|&(_, &n)| n != 2)
            .map(|(&key, _)| key)
            .collect();
        edges.sort_unstable();
        let on_rim = edges.iter().map(|&(p, u, w)| !concave(p, u, w)).collect();
        let n_planes = plane
            .iter()
            .filter(|&&p| p != NO_PLANE)
            .map(|&p| p as usize + 1)
            .max()
            .unwrap_or(0);
        let mut of_plane: Vec<Vec<u32>> = vec![Vec::new(); n_planes];
        for (e, &(p, _, _)) in edges.iter().enumerate() {
            of_plane[p as usize].push(e as u32);
        }
        Self {
            at_edge,
            edges,
            on_rim,
            of_plane,
        }
    }
}

/// Bins of side `cell` over the wall: each outline edge, cut in pieces no
/// longer than a side, in the bins its pieces' boxes meet, by plane.
struct OutlineBins {
    /// The lowest corner of the wall's box [m].
    lo: Vec3,
    /// The side of a bin [m].
    cell: Real,
    /// The diagonal of the wall's box [m].
    extent: Real,
    /// The outline edges in each bin, by (plane, bin).
    bins: HashMap<(u32, [i64; 3]), Vec<u32>>,
}

impl OutlineBins {
    fn build(edges: &[(u32, u32, u32)], corners: &Corners<'_>, reach: Real) -> Self {
        let (lo, hi) = corners.vertices.iter().fold(
            (
                Vec3::repeat(Real::INFINITY),
                Vec3::repeat(Real::NEG_INFINITY),
            ),
            |(lo, hi), v| (lo.inf(v), hi.sup(v)),
        );
        let extent = (hi - lo).norm().max(Real::MIN_POSITIVE);
        let cell = if reach.is_finite() && reach > 0.0 {
            reach.min(extent).max(1e-9 * extent)
        } else {
            extent
        };
        let mut out = Self {
            lo,
            cell,
            extent,
            bins: HashMap::new(),
        };
        for (e, &(p, u, w)) in edges.iter().enumerate() {
            let (a, b) = (corners.vertices[u as usize], corners.vertices[w as usize]);
            let pieces = ((b - a).norm() / cell).ceil().max(1.0) as usize;
            for k in 0..pieces {
                let s = a + (b - a) * (k as Real / pieces as Real);
                let t = a + (b - a) * ((k + 1) as Real / pieces as Real);
                let (bl, bh) = (out.bin(&s.inf(&t)), out.bin(&s.sup(&t)));
                for i in bl[0]..=bh[0] {
                    for j in bl[1]..=bh[1] {
                        for l in bl[2]..=bh[2] {
                            let list = out.bins.entry((p, [i, j, l])).or_default();
                            if list.last() != Some(&(e as u32)) {
                                list.push(e as u32);
                            }
                        }
                    }
                }
            }
        }
        out
    }

    /// The bin of point `x`.
    fn bin(&self, x: &Vec3) -> [i64; 3] {
        let b = (x - self.lo) / self.cell;
        [b.x.floor() as i64, b.y.floor() as i64, b.z.floor() as i64]
    }

    /// The outline edges of plane `p` in the bins within `cap` of the face
    /// `f` with corners `poly`, each once (`seen` marks them by face), onto
    /// `near`; false when that would visit more than [`MAX_QUERY_BINS`] bins
    /// (then the caller takes every edge of the plane).
    fn edges_near(
        &self,
        poly: &[Vec3],
        p: u32,
        f: u32,
        cap: Real,
        seen: &mut [u32],
        near: &mut Vec<u32>,
    ) -> bool {
        let (mut fl, mut fh) = (poly[0], poly[0]);
        for v in poly {
            fl = fl.inf(v);
            fh = fh.sup(v);
        }
        let margin = Vec3::repeat(cap.min(self.extent));
        let (bl, bh) = (self.bin(&(fl - margin)), self.bin(&(fh + margin)));
        let n_bins = (0..3)
            .map(|a| (bh[a] - bl[a] + 1) as usize)
            .fold(1usize, |n, k| n.saturating_mul(k));
        if n_bins > MAX_QUERY_BINS {
            return false;
        }
        for i in bl[0]..=bh[0] {
            for j in bl[1]..=bh[1] {
                for l in bl[2]..=bh[2] {
                    for &e in self.bins.get(&(p, [i, j, l])).map_or(&[][..], |v| &v[..]) {
                        if seen[e as usize] != f {
                            seen[e as usize] = f;
                            near.push(e);
                        }
                    }
                }
            }
        }
        true
    }
}
