//! The Verlet pair list with a skin, and the tangential history of each pair.
//!
//! Pairs closer than r_i + r_j + skin are listed when the list is built; it is
//! rebuilt only when some particle has moved more than half the skin since,
//! so no touching pair can be missing in between. Each pair carries the
//! tangential spring ξ of its contact, oriented as the force on the particle
//! with the smaller global id. History is keyed by the two global ids, so it
//! survives rebuilds, reordering and removal of other particles.
//!
//! A spring is the contact's only while the pair touches: each pair carries
//! the number of the last pair pass in which it touched, and a pass takes
//! a pair's spring only if it touched in the pass before (otherwise the
//! contact is new, and its spring starts at zero). So the pass never sweeps
//! the springs of the listed pairs that do not touch (about half of them)
//! to clear those of contacts that ended.

use super::{CellGrid, PairBlocks};
use crate::math::{Real, Vec3};
use rayon::prelude::*;

/// The tangential spring of a particle pair's contact, by the particles'
/// global ids: the form that survives a reordering, a removal or a restart.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PairSpring {
    /// Global ids of the two particles, the smaller first.
    pub ids: (i64, i64),
    /// The spring ξ on the first particle [m].
    pub xi: Vec3,
}

/// Pairs (or particles) per task of the list build.
const BUILD_CHUNK: usize = 1024;

/// Particles per task of the search for pairs: their costs differ (fewer
/// neighbours at a free surface or a wall), and tasks of 1024 particles of
/// 1e4 left two threads 1.4-1.6 times as fast as one; of 256, 1.7-1.8.
const SEARCH_CHUNK: usize = 256;

/// The order of the list: by first index, then second.
#[inline]
fn pair_key(p: &[u32; 2]) -> u64 {
    (u64::from(p[0]) << 32) | u64::from(p[1])
}

/// A pair's tangential spring and the last pass in which it touched, side
/// by side: a touching pair's pass reads and writes one record.
#[derive(Clone, Copy, Debug, Default)]
pub struct SpringRecord {
    /// Tangential spring [m], oriented as the force on the first particle.
    pub xi: Vec3,
    /// The last pass in which the pair touched.
    pub touched: u32,
}

/// Pairs that may touch (sorted by index pair) and their history.
#[derive(Clone, Debug, Default)]
pub struct PairList {
    /// Particle indices [a, b] of each pair, with id[a] < id[b].
    pub pairs: Vec<[u32; 2]>,
    /// Tangential spring of each pair [m], oriented as the force on a (its
    /// contact's if the pair touched in the last pass, left over from an
    /// ended contact otherwise), with the number of the last pass in which
    /// the pair touched (or, when it was built or carried over, the pass
    /// before the build). One record for both: the touching pairs' pass
    /// streams one array, not two.
    pub history: Vec<SpringRecord>,
    /// Pair passes so far (wrapping: only equality with the last is asked).
    passes: u32,
    /// Start of each particle's run of pairs (those whose first particle it
    /// is; length particles + 1): the pairs of a are
    /// `run_start[a]..run_start[a + 1]`.
    run_start: Vec<u32>,
    /// The blocks of particles the pair pass shares among threads, cut at
    /// the build (none before the first).
    blocks: PairBlocks,
    /// Positions when the list was built [m].
    ref_pos: Vec<Vec3>,
    /// History kept by id pair while the list is invalid (after removals).
    detached: Option<Vec<PairSpring>>,
    /// Skin distance [m].
    skin: Real,
    /// Number of builds so far.
    pub builds: usize,
}

impl PairList {
    /// An empty list with skin `skin` [m].
    pub fn new(skin: Real) -> Self {
        Self {
            skin,
            ..Self::default()
        }
    }

    /// Skin distance [m].
    pub fn skin(&self) -> Real {
        self.skin
    }

    /// Whether the history is held by ids (after removals, reordering or a
    /// restart) rather than by the particle indices of the list.
    pub fn is_detached(&self) -> bool {
        self.detached.is_some()
    }

    /// Whether the list must be rebuilt for `n` particles of which the
    /// farthest has moved by √`moved` [m] since the build (see
    /// [`Self::reference`]).
    pub fn needs_rebuild(&self, n: usize, moved: Real) -> bool {
        self.detached.is_some() || self.ref_pos.len() != n || moved > 0.25 * self.skin * self.skin
    }

    /// The positions at the last build [m] (`None` before a valid build).
    pub fn reference(&self) -> Option<&[Vec3]> {
        (!self.ref_pos.is_empty()).then_some(self.ref_pos.as_slice())
    }

    /// Keep the history by id pairs and drop the list: call before particles
    /// are removed or reordered (indices change), `ids` being the current ids.
    pub fn detach(&mut self, ids: &[i64]) {
        if self.detached.is_none() {
            self.detached = Some(self.keyed_history(ids));
        }
        self.pairs.clear();
        self.history.clear();
        self.run_start.clear();
        self.blocks = PairBlocks::default();
        self.ref_pos.clear();
    }

    /// Follow a reordering of the particles (the one now at `order[k]` moves to
    /// index k): pairs and history keep their ids, the list stays sorted.
    pub fn renumber(&mut self, order: &[usize]) {
        if self.detached.is_some() {
            return;
        }
        let mut new_index = vec![0u32; order.len()];
        for (k, &old) in order.iter().enumerate() {
            new_index[old] = k as u32;
        }
        let mut renumbered: Vec<([u32; 2], Vec3)> = self
            .pairs
            .iter()
            .zip(self.springs())
            .map(|(&[a, b], xi)| ([new_index[a as usize], new_index[b as usize]], xi))
            .collect();
        renumbered.par_sort_unstable_by_key(|(p, _)| pair_key(p));
        self.pairs = renumbered.iter().map(|(p, _)| *p).collect();
        let passes = self.passes;
        self.history = renumbered
            .iter()
            .map(|&(_, xi)| SpringRecord {
                xi,
                touched: passes,
            })
            .collect();
        self.index_runs(order.len());
        // (the next step rebuilds the list, and cuts the blocks)
        self.blocks = PairBlocks::default();
        self.ref_pos.clear();
    }

    /// Tangential springs by id pair (id_a < id_b), for a restart file.
    pub fn history_by_ids(&self, ids: &[i64]) -> Vec<PairSpring> {
        match &self.detached {
            Some(keyed) => keyed.clone(),
            None => self.keyed_history(ids),
        }
    }

    /// Springs by id pair from a restart: used by the next build.
    pub fn set_history_by_ids(&mut self, mut keyed: Vec<PairSpring>) {
        keyed.sort_unstable_by_key(|x| x.ids);
        self.pairs.clear();
        self.history.clear();
        self.run_start.clear();
        self.blocks = PairBlocks::default();
        self.ref_pos.clear();
        self.detached = Some(keyed);
    }

    /// Add springs by id pair to a list held by ids (after [`Self::detach`]):
    /// a pair it holds already keeps its own.
    pub fn merge_history(&mut self, more: Vec<PairSpring>) {
        let keyed = self.detached.get_or_insert_with(Vec::new);
        keyed.extend(more);
        // (stable: the springs held come first, and dedup keeps the first)
        keyed.sort_by_key(|x| x.ids);
        keyed.dedup_by_key(|x| x.ids);
    }

    /// The spring of each pair's contact, zero for a pair that did not
    /// touch in the last pass.
    fn springs(&self) -> impl Iterator<Item = Vec3> + '_ {
        self.history.iter().map(|s| {
            if s.touched == self.passes {
                s.xi
            } else {
                Vec3::zeros()
            }
        })
    }

    fn keyed_history(&self, ids: &[i64]) -> Vec<PairSpring> {
        let mut keyed: Vec<PairSpring> = self
            .pairs
            .iter()
            .zip(self.springs())
            .filter(|(_, xi)| *xi != Vec3::zeros())
            .map(|(&[a, b], xi)| PairSpring {
                ids: (ids[a as usize], ids[b as usize]),
                xi,
            })
            .collect();
        keyed.par_sort_unstable_by_key(|x| x.ids);
        keyed
    }

    /// Build the list for the current positions, carrying the history over.
    pub fn rebuild(&mut self, grid: &mut CellGrid, pos: &[Vec3], radius: &[Real], ids: &[i64]) {
        let detached = self.detached.take();
        // the old list (sorted by index pair), for the history
        let old_pairs = std::mem::take(&mut self.pairs);
        let old_history = std::mem::take(&mut self.history);
        let last = self.passes;
        let r_max = radius.iter().copied().fold(0.0, Real::max);
        grid.rebuild(pos, 2.0 * r_max + self.skin);
        // each particle's pairs with the partners of higher id, in index
        // order: the list sorted by (a, b), so each particle's pairs are
        // contiguous in memory and the history is carried over by one merge
        // with the old sorted list
        let (pairs, run_start) = grid.pairs_within(SEARCH_CHUNK, pos, radius, ids, self.skin);
        self.pairs = pairs;
        self.run_start = run_start;
        self.blocks = PairBlocks::for_list(&self.pairs, &self.run_start, pos, radius);
        // every spring carried over (or zero) is the next pass's to take; the
        // records written in threads (a serial pass to clear them first
        // would not share), each the same whichever thread writes it
        let pairs = &self.pairs;
        let passes = self.passes;
        let carried = |xi: Option<Vec3>| SpringRecord {
            xi: xi.unwrap_or_else(Vec3::zeros),
            touched: passes,
        };
        let new_pairs = pairs.par_iter().with_min_len(BUILD_CHUNK);
        match detached {
            Some(old) => new_pairs
                .map(|&[a, b]| {
                    let key = (ids[a as usize], ids[b as usize]);
                    let k = old.binary_search_by(|x| x.ids.cmp(&key));
                    carried(k.ok().map(|k| old[k].xi))
                })
                .collect_into_vec(&mut self.history),
            // one merge of the two sorted lists: each task walks the old one
            // from where its first pair would be in it
            None => new_pairs
                .map_init(
                    || None,
                    |at: &mut Option<usize>, pair| {
                        let key = pair_key(pair);
                        let k = at.get_or_insert_with(|| {
                            old_pairs.partition_point(|p| pair_key(p) < key)
                        });
                        while *k < old_pairs.len() && pair_key(&old_pairs[*k]) < key {
                            *k += 1;
                        }
                        let same = *k < old_pairs.len()
                            && pair_key(&old_pairs[*k]) == key
                            && old_history[*k].touched == last;
                        carried(same.then(|| old_history[*k].xi))
                    },
                )
                .collect_into_vec(&mut self.history),
        }
        self.ref_pos.clear();
        self.ref_pos.extend_from_slice(pos);
        self.builds += 1;
    }

    /// Where each of `n` particles' run of pairs starts in the sorted list.
    fn index_runs(&mut self, n: usize) {
        self.run_start.clear();
        self.run_start.reserve(n + 1);
        let mut k = 0;
        for a in 0..=n {
            while k < self.pairs.len() && (self.pairs[k][0] as usize) < a {
                k += 1;
            }
            self.run_start.push(k as u32);
        }
    }

    /// Start a pair pass: what it reads of the list, with the springs and
    /// touch marks it updates.
    pub fn begin_pass(&mut self) -> ListParts<'_> {
        self.passes = self.passes.wrapping_add(1);
        ListParts {
            pairs: &self.pairs,
            run_start: &self.run_start,
            blocks: &self.blocks,
            // (as Self::reference, borrowing the field alone)
            reference: (!self.ref_pos.is_empty()).then_some(self.ref_pos.as_slice()),
            history: &mut self.history,
            pass: self.passes,
        }
    }
}

/// The parts of a [`PairList`] the pair pass works with, borrowed together.
pub struct ListParts<'a> {
    /// The pairs, sorted by index pair.
    pub pairs: &'a [[u32; 2]],
    /// Start of each particle's run of pairs (one more entry than particles;
    /// empty before the first build).
    pub run_start: &'a [u32],
    /// The blocks of the pair pass (none before the first build).
    pub blocks: &'a PairBlocks,
    /// The positions at the build (see [`PairList::reference`]).
    pub reference: Option<&'a [Vec3]>,
    /// The tangential spring of each pair [m] and the last pass in which it
    /// touched: a spring is the contact's if it touched in the pass before.
    pub history: &'a mut [SpringRecord],
    /// The number of this pass, to mark the pairs touching in it.
    pub pass: u32,
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::SplitMix64;

    #[test]
    fn history_survives_rebuild_by_id() {
        let mut rng = SplitMix64::new(9);
        let pos: Vec<Vec3> = (0..200)
            .map(|_| Vec3::new(rng.next_unit(), rng.next_unit(), rng.next_unit()) * 0.1)
            .collect();
        let radius = vec![0.005; 200];
        let ids: Vec<i64> = (0..200).map(|i| 1000 - 3 * i).collect();
        let mut grid = CellGrid::default();
        let mut list = PairList::new(0.002);
        list.rebuild(&mut grid, &pos, &radius, &ids);
        assert!(!list.pairs.is_empty());
        for (k, s) in list.history.iter_mut().enumerate() {
            s.xi = Vec3::new(k as Real, 0.0, 0.0);
        }
        let before: Vec<PairSpring> = list.keyed_history(&ids);
        // reorder the particles: history follows the ids
        let order: Vec<usize> = (0..200).rev().collect();
        list.detach(&ids);
        let pos2: Vec<Vec3> = order.iter().map(|&i| pos[i]).collect();
        let ids2: Vec<i64> = order.iter().map(|&i| ids[i]).collect();
        list.rebuild(&mut grid, &pos2, &radius, &ids2);
        let after = list.keyed_history(&ids2);
        assert_eq!(before, after);
        // the list stays sorted by index pair, as the block pair pass needs,
        // and each particle's run starts where its first pair is
        assert!(list.pairs.windows(2).all(|w| w[0] < w[1]));
        for a in 0..200 {
            let run = list.run_start[a] as usize..list.run_start[a + 1] as usize;
            assert!(list.pairs[run.clone()].iter().all(|p| p[0] as usize == a));
            assert_eq!(
                run.len(),
                list.pairs.iter().filter(|p| p[0] as usize == a).count()
            );
        }
        list.renumber(&order);
        for a in 0..200 {
            let run = list.run_start[a] as usize..list.run_start[a + 1] as usize;
            assert!(list.pairs[run].iter().all(|p| p[0] as usize == a));
        }
    }
}
