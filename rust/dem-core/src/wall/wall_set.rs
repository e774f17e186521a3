//! The wall surface: every face of the mesh's wall-type patches.
//!
//! A face is a polygon with any number of vertices. It is split into a fan of
//! triangles about its centre, as OpenFOAM does for possibly warped faces, so
//! a warped quad is two-to-four exact triangles rather than an approximate plane.
//! OpenFOAM orders boundary-face vertices so that the normal points out of
//! the domain; the particles are on the other side.

use crate::math::{Real, Vec3};

/// One polygon face of a wall patch.
#[derive(Clone, Debug)]
pub struct WallFace {
    /// Index of the patch in [`WallSet::patch_names`].
    pub patch: usize,
    /// Vertices in OpenFOAM order [m].
    pub vertices: Vec<Vec3>,
    /// Average of the vertices [m]: the apex of the triangle fan.
    pub centre: Vec3,
    /// Unit normal, pointing out of the fluid domain (area-weighted over the fan).
    pub normal: Vec3,
    /// Largest distance of a vertex from the face's mean plane [m] (0 for planar faces).
    pub warp: Real,
    /// Largest distance of a vertex from the centre [m].
    pub circumradius: Real,
    /// Lower corner of the bounding box [m].
    pub bb_min: Vec3,
    /// Upper corner of the bounding box [m].
    pub bb_max: Vec3,
}

/// All wall faces, with their patch names.
#[derive(Clone, Debug, Default)]
pub struct WallSet {
    /// Names of the wall patches, in the order they were added.
    pub patch_names: Vec<String>,
    /// Every face of every wall patch.
    pub faces: Vec<WallFace>,
}

/// Why a wall patch was refused.
#[derive(Clone, Debug, PartialEq)]
pub struct WallError(pub String);

impl std::fmt::Display for WallError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.0)
    }
}

/// A patch given as polygons (points [m], and each face's point labels) in
/// the flat form [`WallSet::add_patch`] and the bridge take: xyz per point,
/// CSR offsets (faces + 1) into the labels.
pub fn flat_polygons<F: AsRef<[i32]>>(
    points: &[[Real; 3]],
    faces: &[F],
) -> (Vec<Real>, Vec<i32>, Vec<i32>) {
    let flat: Vec<Real> = points.iter().flatten().copied().collect();
    let mut offsets = vec![0];
    let mut labels = Vec::new();
    for f in faces {
        labels.extend_from_slice(f.as_ref());
        offsets.push(labels.len() as i32);
    }
    (flat, offsets, labels)
}

impl WallSet {
    /// Add a patch from flat arrays: `points` (xyz per point), and faces as
    /// CSR `offsets` (length faces + 1) into `labels` (point indices).
    pub fn add_patch(
        &mut self,
        name: &str,
        points: &[Real],
        offsets: &[i32],
        labels: &[i32],
    ) -> Result<usize, WallError> {
        let bad = |m: String| WallError(format!("wall patch '{name}': {m}"));
        if !points.len().is_multiple_of(3) {
            return Err(bad(format!(
                "{} point coordinates is not a multiple of 3",
                points.len()
            )));
        }
        let n_points = points.len() / 3;
        if offsets.is_empty()
            || offsets[0] != 0
            || *offsets.last().unwrap_or(&0) as usize != labels.len()
        {
            return Err(bad("face offsets do not match the face point labels".into()));
        }
        let patch = self.patch_names.len();
        self.patch_names.push(name.to_string());
        for (f, w) in offsets.windows(2).enumerate() {
            let (a, b) = (w[0] as usize, w[1] as usize);
            if b < a + 3 || b > labels.len() {
                return Err(bad(format!("face {f} has fewer than 3 points")));
            }
            let mut vertices = Vec::with_capacity(b - a);
            for &l in &labels[a..b] {
                let l = l as usize;
                if l >= n_points {
                    return Err(bad(format!(
                        "face {f} uses point {l}, but there are {n_points}"
                    )));
                }
                vertices.push(Vec3::new(
                    points[3 * l],
                    points[3 * l + 1],
                    points[3 * l + 2],
                ));
            }
            let face = WallFace::new(patch, vertices)
                .ok_or_else(|| bad(format!("face {f} has zero area")))?;
            self.faces.push(face);
        }
        Ok(patch)
    }

    /// Number of wall patches.
    pub fn n_patches(&self) -> usize {
        self.patch_names.len()
    }
}

impl WallFace {
    /// A face from its vertices; `None` when its area is zero.
    pub fn new(patch: usize, vertices: Vec<Vec3>) -> Option<Self> {
        let centre = vertices.iter().sum::<Vec3>() / vertices.len() as Real;
        let mut area2 = Vec3::zeros();
        let mut bb_min = vertices[0];
        let mut bb_max = vertices[0];
        for (a, b) in fan_edges(&vertices) {
            area2 += (a - centre).cross(&(b - centre));
            bb_min = bb_min.inf(&a);
            bb_max = bb_max.sup(&a);
        }
        let normal = area2.try_normalize(0.0)?;
        let warp = vertices
            .iter()
            .map(|v| (v - centre).dot(&normal).abs())
            .fold(0.0, Real::max);
        let circumradius = vertices
            .iter()
            .map(|v| (v - centre).norm())
            .fold(0.0, Real::max);
        Some(Self {
            patch,
            vertices,
            centre,
            normal,
            warp,
            circumradius,
            bb_min,
            bb_max,
        })
    }

    /// The fan triangles (centre, a, b), one per polygon edge a→b.
    pub fn triangles(&self) -> impl Iterator<Item = [Vec3; 3]> + '_ {
        fan_edges(&self.vertices).map(move |(a, b)| [self.centre, a, b])
    }

    /// Whether the sphere (`centre`, `reach`) may reach the face: it reaches
    /// the (warp-widened) plane and, in that plane, the disk it cuts meets
    /// the face's circumscribed circle. Every point of the face lies within
    /// `warp` of its plane, `circumradius` of its centre and inside its
    /// bounding box, so a face the sphere reaches always passes (the test is
    /// conservative, never exact).
    #[inline]
    pub fn reached_by(&self, centre: &Vec3, reach: Real) -> bool {
        // beyond the bounding box grown by the reach: out of reach (cheaply)
        if (0..3).any(|k| centre[k] < self.bb_min[k] - reach || centre[k] > self.bb_max[k] + reach)
        {
            return false;
        }
        let offset = centre - self.centre;
        let plane_distance = offset.dot(&self.normal);
        if reach + plane_distance + self.warp <= 0.0 || plane_distance - self.warp >= reach {
            return false;
        }
        let nearest_plane = (plane_distance.abs() - self.warp).max(0.0);
        let disk = (reach * reach - nearest_plane * nearest_plane).sqrt();
        let in_plane2 = offset.norm_squared() - plane_distance * plane_distance;
        let limit = self.circumradius + disk;
        in_plane2 <= limit * limit * (1.0 + 1e-12)
    }
}

/// Consecutive vertex pairs around a polygon, closing the loop.
fn fan_edges(v: &[Vec3]) -> impl Iterator<Item = (Vec3, Vec3)> + '_ {
    (0..v.len()).map(move |i| (v[i], v[(i + 1) % v.len()]))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn quad_patch_normal_and_bounds() {
        let mut w = WallSet::default();
        // unit square in z = 0, ordered so the normal is -z (domain above)
        let pts = [0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 1.0, 1.0, 0.0, 1.0, 0.0, 0.0];
        w.add_patch("floor", &pts, &[0, 4], &[0, 1, 2, 3])
            .expect("valid");
        let f = &w.faces[0];
        assert!((f.normal - Vec3::new(0.0, 0.0, -1.0)).norm() < 1e-15);
        assert_eq!(f.bb_max, Vec3::new(1.0, 1.0, 0.0));
        assert_eq!(f.triangles().count(), 4);
    }

    #[test]
    fn bad_faces_are_refused_with_the_patch_name() {
        let mut w = WallSet::default();
        let pts = [0.0; 9];
        let e = w.add_patch("walls", &pts, &[0, 3], &[0, 1, 2]).unwrap_err();
        assert_eq!(e.0, "wall patch 'walls': face 0 has zero area");
        let e = w.add_patch("walls", &pts, &[0, 3], &[0, 1, 7]).unwrap_err();
        assert!(e.0.contains("uses point 7"));
    }
}
