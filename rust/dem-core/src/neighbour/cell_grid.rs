//! A linked-cell grid over particle centres, rebuilt by counting sort.
//!
//! Cells are at least one largest diameter wide, so every touching pair sits
//! in the same or in adjacent cells. The grid spans the particles' bounding
//! box; when particles are far apart the cells grow so that the grid never
//! has more than a few cells per particle.

use super::counting_sort::sort_by_key;
use crate::math::{Real, Vec3};
use rayon::prelude::*;

/// Fewest particles a task of the grid's cell finding takes.
const CELL_CHUNK: usize = 2048;

/// Cells and the particles in them.
#[derive(Clone, Debug, Default)]
pub struct CellGrid {
    /// Lower corner of the grid [m].
    origin: Vec3,
    /// Cell edge length [m].
    cell_size: Real,
    /// Cells along x, y, z.
    dims: [usize; 3],
    /// Start of each cell's run in `sorted` (length cells + 1).
    cell_start: Vec<usize>,
    /// Particle indices ordered by cell.
    sorted: Vec<usize>,
    /// Cell of each particle.
    cell_of: Vec<usize>,
    /// The particles in cell order, as the pair-list build reads them.
    members: Vec<Member>,
    /// The pairs each chunk of the search found, kept with their room from
    /// build to build.
    found: Vec<Vec<[u32; 2]>>,
}

/// What the pair-list build reads of a candidate particle, side by side.
#[derive(Clone, Copy, Debug, Default)]
struct Member {
    pos: Vec3,
    radius: Real,
    id: i64,
    index: u32,
}

impl CellGrid {
    /// Rebuild for `pos` with cells at least `min_cell_size` [m] wide.
    pub fn rebuild(&mut self, pos: &[Vec3], min_cell_size: Real) {
        let n = pos.len();
        if n == 0 {
            self.dims = [0; 3];
            self.cell_start.clear();
            self.sorted.clear();
            self.cell_of.clear();
            return;
        }
        let mut lo = pos[0];
        let mut hi = pos[0];
        for p in pos {
            lo = lo.inf(p);
            hi = hi.sup(p);
        }
        let span = hi - lo;
        let max_cells = (4 * n + 64) as Real;
        let mut size = min_cell_size.max(1e-300);
        loop {
            let cells: Real = (0..3).map(|k| (span[k] / size).floor() + 1.0).product();
            if cells <= max_cells {
                break;
            }
            size *= (cells / max_cells).cbrt().max(1.01);
        }
        self.origin = lo;
        self.cell_size = size;
        for k in 0..3 {
            self.dims[k] = (span[k] / size).floor() as usize + 1;
        }
        let n_cells = self.dims[0] * self.dims[1] * self.dims[2];
        let mut cell_of = std::mem::take(&mut self.cell_of);
        pos.par_iter()
            .with_min_len(CELL_CHUNK)
            .map(|p| self.cell_index(self.coords(p)))
            .collect_into_vec(&mut cell_of);
        self.cell_of = cell_of;
        self.cell_start.clear();
        self.cell_start.resize(n_cells + 1, 0);
        for &c in &self.cell_of {
            self.cell_start[c + 1] += 1;
        }
        for c in 0..n_cells {
            self.cell_start[c + 1] += self.cell_start[c];
        }
        let mut fill = self.cell_start.clone();
        self.sorted.clear();
        self.sorted.resize(n, 0);
        for (i, &c) in self.cell_of.iter().enumerate() {
            self.sorted[fill[c]] = i;
            fill[c] += 1;
        }
    }

    fn coords(&self, p: &Vec3) -> [usize; 3] {
        let mut c = [0usize; 3];
        for k in 0..3 {
            // (the cast truncates, which is the floor here: the grid spans
            // the particles, and it saturates below zero)
            let f = (p[k] - self.origin[k]) / self.cell_size;
            c[k] = (f as usize).min(self.dims[k] - 1);
        }
        c
    }

    fn cell_index(&self, c: [usize; 3]) -> usize {
        c[0] + self.dims[0] * (c[1] + self.dims[1] * c[2])
    }

    /// Particle indices in cell order (for reordering particles in memory).
    pub fn cell_order(&self) -> &[usize] {
        &self.sorted
    }

    /// Call `f(i, j)` once for every pair i < j in the same or adjacent cells.
    pub fn for_each_candidate_pair(&self, mut f: impl FnMut(usize, usize)) {
        for cz in 0..self.dims[2] {
            self.for_each_candidate_pair_from_layer(cz, &mut f);
        }
    }

    /// The pair list's runs: for every particle i in index order, the
    /// particles j of its own and the 26 adjacent cells with a higher id
    /// whose centres are closer than r_i + r_j + `skin`, in increasing j.
    ///
    /// Each pair of particles is tested once, from the one that comes first
    /// in cell order: against the rest of its cell and the 13 cells of the
    /// forward half of its neighbourhood (five runs of memory: the rest of its
    /// row, and four rows of three cells), read from a copy of the particles
    /// in cell order (centre, radius, id, index side by side). The pairs
    /// found go, by a counting sort, to the run of their particle of lower
    /// id, and each run (a handful of pairs) is sorted by partner. The tests
    /// run in threads by fixed chunks of `chunk` particles in cell order,
    /// joined in chunk order: the same list for any number of threads. Returns the pairs and
    /// the start of each particle's run (one more entry than particles).
    pub fn pairs_within(
        &mut self,
        chunk: usize,
        pos: &[Vec3],
        radius: &[Real],
        ids: &[i64],
        skin: Real,
    ) -> (Vec<[u32; 2]>, Vec<u32>) {
        let n = self.cell_of.len();
        debug_assert!(pos.len() == n && radius.len() == n && ids.len() == n);
        let mut members = std::mem::take(&mut self.members);
        self.sorted
            .par_iter()
            .with_min_len(CELL_CHUNK)
            .map(|&j| Member {
                pos: pos[j],
                radius: radius[j],
                id: ids[j],
                index: j as u32,
            })
            .collect_into_vec(&mut members);
        self.members = members;
        let mut found = std::mem::take(&mut self.found);
        found.resize_with(n.div_ceil(chunk.max(1)), Vec::new);
        let this = &*self;
        found.par_iter_mut().enumerate().for_each(|(c, pairs)| {
            let lo = c * chunk;
            let hi = (lo + chunk).min(n);
            pairs.clear();
            let mut run: Vec<[u32; 2]> = Vec::new();
            for at in lo..hi {
                this.pairs_of(at, skin, &mut run, pairs);
            }
        });
        // each pair to the run of its first particle (a counting sort in
        // threads), then each run (a handful of pairs) by partner, by
        // insertion sort in the same task
        let parts: Vec<&[[u32; 2]]> = found.iter().map(Vec::as_slice).collect();
        let (mut pairs, mut run_start) = (Vec::new(), Vec::new());
        sort_by_key(
            &parts,
            n,
            |pair| pair[0] as usize,
            &mut pairs,
            &mut run_start,
            |_, starts: &[u32], out| sort_runs_by_partner(starts, out),
        );
        self.found = found;
        (pairs, run_start)
    }

    /// The pairs of the member at `at` with its forward candidates whose
    /// spheres come within `skin` of touching, onto `pairs` (`run` is
    /// scratch).
    #[inline]
    fn pairs_of(&self, at: usize, skin: Real, run: &mut Vec<[u32; 2]>, pairs: &mut Vec<[u32; 2]>) {
        let home = &self.members[at];
        // (its cell's coordinates worked out again from its centre, as the
        // grid found them: three divisions that pipeline, where those of
        // the cell's index by the grid's dimensions wait on each other, and
        // no look-up in particle order)
        let ranges = self.forward_ranges(at, self.coords(&home.pos));
        run.resize(ranges.iter().map(|r| r.1 - r.0).sum(), [0; 2]);
        // every candidate written, the count advanced only for those kept:
        // no branch on the distance, a coin toss; the pair as (lower id,
        // higher id), its reach summed in that order (r_a + skin + r_b), so
        // that whether a pair is listed does not hang on which of the two
        // tests it
        let mut kept = 0;
        for &(a, b) in &ranges {
            for m in &self.members[a..b] {
                let home_first = home.id < m.id;
                let (first, second) = if home_first { (home, m) } else { (m, home) };
                let reach = (first.radius + skin) + second.radius;
                let keep = (first.pos - second.pos).norm_squared() < reach * reach;
                run[kept] = [first.index, second.index];
                kept += usize::from(keep);
            }
        }
        pairs.extend_from_slice(&run[..kept]);
    }

    /// The ranges of `members` that hold the candidates of the particle at
    /// `at` in cell order, in the cell of coordinates `home`: the rest of its
    /// cell with the next cell along x (one run of memory), then the four
    /// rows of three cells of the forward half of its neighbourhood (empty
    /// where the grid ends). Every other neighbour comes before it in cell
    /// order and tests it.
    #[inline]
    fn forward_ranges(&self, at: usize, home: [usize; 3]) -> [(usize, usize); 5] {
        let [nx, ny, nz] = self.dims;
        let [cx, cy, cz] = home;
        let (x0, x1) = (cx.saturating_sub(1), (cx + 2).min(nx));
        let mut ranges = [(0, 0); 5];
        let row = self.cell_index([0, cy, cz]);
        ranges[0] = (at + 1, self.cell_start[row + x1]);
        // rows (y + 1, z), then (y - 1 .. y + 1, z + 1)
        let mut k = 1;
        let mut push = |y: usize, z: usize| {
            let row = self.cell_index([0, y, z]);
            ranges[k] = (self.cell_start[row + x0], self.cell_start[row + x1]);
            k += 1;
        };
        if cy + 1 < ny {
            push(cy + 1, cz);
        }
        if cz + 1 < nz {
            for y in cy.saturating_sub(1)..(cy + 2).min(ny) {
                push(y, cz + 1);
            }
        }
        ranges
    }

    /// The candidate pairs whose first cell is in layer `cz` (every pair of
    /// cells once: the home cell with itself and with half its neighbours).
    fn for_each_candidate_pair_from_layer(&self, cz: usize, mut f: impl FnMut(usize, usize)) {
        if self.dims[0] == 0 {
            return;
        }
        for cy in 0..self.dims[1] {
            for cx in 0..self.dims[0] {
                let home = self.cell_index([cx, cy, cz]);
                let home_run = &self.sorted[self.cell_start[home]..self.cell_start[home + 1]];
                if home_run.is_empty() {
                    continue;
                }
                // pairs inside the home cell
                for (a, &i) in home_run.iter().enumerate() {
                    for &j in &home_run[a + 1..] {
                        f(i.min(j), i.max(j));
                    }
                }
                // half of the 26 neighbours, so each pair of cells is visited once
                for &(dx, dy, dz) in HALF_STENCIL {
                    let (nx, ny, nz) = (cx as i64 + dx, cy as i64 + dy, cz as i64 + dz);
                    if nx < 0
                        || ny < 0
                        || nz < 0
                        || nx >= self.dims[0] as i64
                        || ny >= self.dims[1] as i64
                        || nz >= self.dims[2] as i64
                    {
                        continue;
                    }
                    let other = self.cell_index([nx as usize, ny as usize, nz as usize]);
                    let run = &self.sorted[self.cell_start[other]..self.cell_start[other + 1]];
                    for &i in home_run {
                        for &j in run {
                            f(i.min(j), i.max(j));
                        }
                    }
                }
            }
        }
    }
}

/// The 13 neighbour offsets (dx, dy, dz) with (dz, dy, dx) lexicographically positive.
const HALF_STENCIL: &[(i64, i64, i64)] = &[
    (1, 0, 0),
    (-1, 1, 0),
    (0, 1, 0),
    (1, 1, 0),
    (-1, -1, 1),
    (0, -1, 1),
    (1, -1, 1),
    (-1, 0, 1),
    (0, 0, 1),
    (1, 0, 1),
    (-1, 1, 1),
    (0, 1, 1),
    (1, 1, 1),
];

/// Each run of pairs (those of one first particle, a handful, from `starts`)
/// sorted by partner, by insertion sort.
fn sort_runs_by_partner(starts: &[u32], out: &mut [[u32; 2]]) {
    for w in starts.windows(2) {
        let run = &mut out[(w[0] - starts[0]) as usize..(w[1] - starts[0]) as usize];
        for k in 1..run.len() {
            let mut m = k;
            while m > 0 && run[m - 1][1] > run[m][1] {
                run.swap(m - 1, m);
                m -= 1;
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::SplitMix64;
    use std::collections::BTreeSet;

    /// The grid finds exactly the pairs a brute-force scan finds.
    #[test]
    fn same_pairs_as_brute_force() {
        let mut rng = SplitMix64::new(3);
        let pos: Vec<Vec3> = (0..400)
            .map(|_| Vec3::new(rng.next_unit(), rng.next_unit(), 0.3 * rng.next_unit()))
            .collect();
        let cutoff = 0.08;
        let mut grid = CellGrid::default();
        grid.rebuild(&pos, cutoff);
        let mut found = BTreeSet::new();
        grid.for_each_candidate_pair(|i, j| {
            assert!(i < j);
            if (pos[i] - pos[j]).norm() < cutoff {
                assert!(found.insert((i, j)), "pair ({i},{j}) visited twice");
            }
        });
        let mut brute = BTreeSet::new();
        for i in 0..pos.len() {
            for j in i + 1..pos.len() {
                if (pos[i] - pos[j]).norm() < cutoff {
                    brute.insert((i, j));
                }
            }
        }
        assert_eq!(found, brute);
        assert!(!brute.is_empty());
    }

    /// The runs hold, for each particle in turn, exactly the pairs the half
    /// stencil finds, with the particle first where it has the lower id, on
    /// one to three threads.
    #[test]
    fn runs_are_the_sorted_pair_list() {
        let mut rng = SplitMix64::new(5);
        let pos: Vec<Vec3> = (0..500)
            .map(|_| {
                Vec3::new(
                    rng.next_unit(),
                    0.5 * rng.next_unit(),
                    0.3 * rng.next_unit(),
                )
            })
            .collect();
        let radius: Vec<Real> = (0..500).map(|_| 0.02 + 0.03 * rng.next_unit()).collect();
        let ids: Vec<i64> = (0..500).map(|_| (rng.next_u64() >> 1) as i64).collect();
        let skin = 0.01;
        let mut grid = CellGrid::default();
        grid.rebuild(&pos, 2.0 * 0.05 + skin);
        let near = |i: usize, j: usize| (pos[i] - pos[j]).norm() < radius[i] + radius[j] + skin;
        let mut expected = Vec::new();
        grid.for_each_candidate_pair(|i, j| {
            if near(i, j) {
                let (a, b) = if ids[i] < ids[j] { (i, j) } else { (j, i) };
                expected.push([a as u32, b as u32]);
            }
        });
        expected.sort_unstable();
        assert!(expected.len() > 500);
        // (the counting sort's ranges of first particles are one a thread)
        for threads in [1, 2, 3] {
            let pool = rayon::ThreadPoolBuilder::new()
                .num_threads(threads)
                .build()
                .expect("a pool");
            for chunk in [1, 7, 64, 4096] {
                let (pairs, start) =
                    pool.install(|| grid.pairs_within(chunk, &pos, &radius, &ids, skin));
                assert_eq!(pairs, expected, "{threads} threads, chunks of {chunk}");
                assert_eq!(start.len(), pos.len() + 1);
                for a in 0..pos.len() {
                    let run = &pairs[start[a] as usize..start[a + 1] as usize];
                    assert!(run.iter().all(|p| p[0] as usize == a));
                }
            }
        }
    }

    #[test]
    fn far_outlier_does_not_explode_the_grid() {
        let mut pos: Vec<Vec3> = (0..10)
            .map(|i| Vec3::new(i as Real * 1e-3, 0.0, 0.0))
            .collect();
        pos.push(Vec3::new(1e6, 1e6, 1e6));
        let mut grid = CellGrid::default();
        grid.rebuild(&pos, 2e-3);
        assert!(grid.cell_start.len() <= 4 * pos.len() + 65);
    }
}
