//! A uniform grid of bins over the wall faces: the broad phase for walls.
//!
//! Each face is listed in every bin its bounding box touches, so a sphere
//! only looks at the faces listed in the bins its own bounding box touches.
//! Bins built with a margin list each face in every bin its bounding box
//! grown by the margin touches: then the one bin of a point holds every face
//! within the margin of it, once ([`FaceBins::at`]).

use super::wall_set::WallFace;
use crate::math::{Real, Vec3};

/// Bins over the wall surface.
#[derive(Clone, Debug, Default)]
pub struct FaceBins {
    /// Lower corner [m].
    origin: Vec3,
    /// Bin edge length [m].
    size: Real,
    /// Bins along x, y, z.
    dims: [usize; 3],
    /// Start of each bin's run in `faces` (CSR, length bins + 1).
    start: Vec<usize>,
    /// Face indices, bin by bin.
    faces: Vec<u32>,
    /// How far each face's bounding box was grown before binning [m].
    margin: Real,
}

impl FaceBins {
    /// Build bins of edge about `bin_size` [m] (grown if the grid would be too large).
    pub fn build(faces: &[WallFace], bin_size: Real) -> Self {
        Self::build_with_margin(faces, bin_size, 0.0)
    }

    /// Bins in which each face is listed wherever its bounding box grown by
    /// `margin` [m] reaches, so that [`Self::at`] a point gives every face
    /// within `margin` of it.
    pub fn build_with_margin(faces: &[WallFace], bin_size: Real, margin: Real) -> Self {
        if faces.is_empty() {
            return Self::default();
        }
        let grow = Vec3::repeat(margin);
        let (bb_min, bb_max) = (
            |f: &WallFace| f.bb_min - grow,
            |f: &WallFace| f.bb_max + grow,
        );
        let mut lo = bb_min(&faces[0]);
        let mut hi = bb_max(&faces[0]);
        for f in faces {
            lo = lo.inf(&bb_min(f));
            hi = hi.sup(&bb_max(f));
        }
        let span = hi - lo;
        let max_bins = (8 * faces.len() + 4096) as Real;
        let mut size = bin_size.max(1e-12 * span.max().max(1e-300));
        loop {
            let bins: Real = (0..3).map(|k| (span[k] / size).floor() + 1.0).product();
            if bins <= max_bins {
                break;
            }
            size *= (bins / max_bins).cbrt().max(1.01);
        }
        let mut dims = [0usize; 3];
        for k in 0..3 {
            dims[k] = (span[k] / size).floor() as usize + 1;
        }
        let mut bins = Self {
            origin: lo,
            size,
            dims,
            start: vec![0; dims[0] * dims[1] * dims[2] + 1],
            faces: Vec::new(),
            margin,
        };
        // two passes: count, then fill
        let mut count = vec![0usize; bins.start.len()];
        for f in faces {
            bins.for_each_bin(&bb_min(f), &bb_max(f), |b| count[b + 1] += 1);
        }
        bins.start = count;
        for b in 0..bins.start.len() - 1 {
            bins.start[b + 1] += bins.start[b];
        }
        let mut fill = bins.start.clone();
        let mut listed = vec![0u32; *bins.start.last().unwrap_or(&0)];
        for (i, f) in faces.iter().enumerate() {
            bins.for_each_bin(&bb_min(f), &bb_max(f), |b| {
                listed[fill[b]] = i as u32;
                fill[b] += 1;
            });
        }
        bins.faces = listed;
        bins
    }

    fn coords(&self, p: &Vec3) -> [usize; 3] {
        let mut c = [0usize; 3];
        for k in 0..3 {
            let f = ((p[k] - self.origin[k]) / self.size).floor();
            c[k] = (f.max(0.0) as usize).min(self.dims[k] - 1);
        }
        c
    }

    fn for_each_bin(&self, lo: &Vec3, hi: &Vec3, mut f: impl FnMut(usize)) {
        let (a, b) = (self.coords(lo), self.coords(hi));
        for z in a[2]..=b[2] {
            for y in a[1]..=b[1] {
                for x in a[0]..=b[0] {
                    f(x + self.dims[0] * (y + self.dims[1] * z));
                }
            }
        }
    }

    /// The faces listed in the bin of point `p`, in increasing order, each
    /// once: every face within the margin of `p` is there (none outside the
    /// binned region).
    pub fn at(&self, p: &Vec3) -> &[u32] {
        if self.dims[0] == 0 {
            return &[];
        }
        let top = self.top();
        if (0..3).any(|k| !(p[k] >= self.origin[k] && p[k] <= top[k])) {
            return &[];
        }
        let [x, y, z] = self.coords(p);
        let b = x + self.dims[0] * (y + self.dims[1] * z);
        &self.faces[self.start[b]..self.start[b + 1]]
    }

    /// How far each face's bounding box was grown before binning [m].
    pub fn margin(&self) -> Real {
        self.margin
    }

    /// Faces whose bins meet the box `[lo, hi]`, each once, into `out` (cleared first).
    pub fn candidates(&self, lo: &Vec3, hi: &Vec3, out: &mut Vec<u32>) {
        out.clear();
        if self.dims[0] == 0 {
            return;
        }
        // a box entirely outside the binned region touches no face
        let top = self.top();
        if (0..3).any(|k| hi[k] < self.origin[k] || lo[k] > top[k]) {
            return;
        }
        self.for_each_bin(lo, hi, |b| {
            out.extend_from_slice(&self.faces[self.start[b]..self.start[b + 1]])
        });
        out.sort_unstable();
        out.dedup();
    }

    /// Upper corner of the binned region [m].
    fn top(&self) -> Vec3 {
        self.origin + Vec3::from(self.dims.map(|d| d as Real)) * self.size
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn finds_the_faces_near_a_point_only() {
        // a strip of 10 unit squares along x
        let faces: Vec<WallFace> = (0..10)
            .map(|i| {
                let x = i as Real;
                WallFace::new(
                    0,
                    vec![
                        Vec3::new(x, 0.0, 0.0),
                        Vec3::new(x, 1.0, 0.0),
                        Vec3::new(x + 1.0, 1.0, 0.0),
                        Vec3::new(x + 1.0, 0.0, 0.0),
                    ],
                )
                .expect("face")
            })
            .collect();
        let bins = FaceBins::build(&faces, 0.5);
        let mut out = Vec::new();
        let c = Vec3::new(4.5, 0.5, 0.1);
        // bins give a superset: the face itself, perhaps a neighbour, never far faces
        bins.candidates(&(c - Vec3::repeat(0.2)), &(c + Vec3::repeat(0.2)), &mut out);
        assert!(
            out.contains(&4) && out.iter().all(|&f| (3..=5).contains(&f)),
            "{out:?}"
        );
        let c = Vec3::new(5.0, 0.5, 0.1);
        bins.candidates(&(c - Vec3::repeat(0.2)), &(c + Vec3::repeat(0.2)), &mut out);
        assert!(out.contains(&4) && out.contains(&5) && out.iter().all(|&f| (3..=6).contains(&f)));
        bins.candidates(&Vec3::repeat(50.0), &Vec3::repeat(51.0), &mut out);
        assert!(out.is_empty());
    }

    /// With a margin, the bin of a point lists every face within the margin
    /// of it, in order, each once: the same as the box query, for points all
    /// over and around the strip.
    #[test]
    fn the_bin_of_a_point_holds_every_face_within_the_margin() {
        let faces: Vec<WallFace> = (0..10)
            .map(|i| {
                let x = 0.7 * i as Real;
                let v = [
                    [x, 0.0, 0.1 * x],
                    [x, 1.0, 0.0],
                    [x + 0.7, 1.0, 0.0],
                    [x + 0.7, 0.0, 0.0],
                ];
                WallFace::new(0, v.iter().map(|p| Vec3::new(p[0], p[1], p[2])).collect())
                    .expect("face")
            })
            .collect();
        let margin = 0.3;
        let bins = FaceBins::build_with_margin(&faces, 0.25, margin);
        let mut rng = crate::math::SplitMix64::new(11);
        let mut listed = 0;
        for _ in 0..5000 {
            let p = Vec3::new(
                -1.0 + 9.0 * rng.next_unit(),
                -1.0 + 3.0 * rng.next_unit(),
                -1.0 + 2.0 * rng.next_unit(),
            );
            let at = bins.at(&p);
            assert!(at.windows(2).all(|w| w[0] < w[1]), "{at:?}");
            for (k, f) in faces.iter().enumerate() {
                let near =
                    (0..3).all(|a| p[a] >= f.bb_min[a] - margin && p[a] <= f.bb_max[a] + margin);
                if near {
                    assert!(
                        at.contains(&(k as u32)),
                        "face {k} within the margin of {p:?}"
                    );
                    listed += 1;
                }
            }
        }
        assert!(listed > 500);
        assert!(bins.at(&Vec3::repeat(50.0)).is_empty());
    }
}
