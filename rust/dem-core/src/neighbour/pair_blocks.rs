//! The blocks of particles that the pair pass shares among threads.
//!
//! The pair pass sums each block's pair forces in one task and defers the
//! forces owed to other blocks' particles (see [`crate::step::pair_forces`]),
//! so the blocks fix the order of every addition: they are drawn from the
//! particles and the pair list alone, never from the number of threads, and
//! the result is the same to the last bit for any number of threads.
//!
//! Blocks of equal numbers of particles are not equal work: at the free
//! surface of a bed, or in a freeboard, particles have fewer neighbours and
//! fewer contacts, and a thread given such a block waits for the others. So
//! the blocks are cut where the estimated cost of the pass is shared equally.

use crate::math::{Real, Vec3};
use rayon::prelude::*;

/// About how many particles a block takes: in smaller blocks more pairs
/// cross blocks (their forces are owed and added in a second round).
pub const PAIR_BLOCK: usize = 2048;

/// The fewest particles a block takes on average when there are several.
const MIN_PAIR_BLOCK: usize = 512;

/// Relative costs in the pair pass of a particle (its gravity and torque), of
/// a listed pair (its screen) and of a touching pair (gather, law, sums),
/// fitted to the time of each block of the pass on one thread in two kinds
/// of scene at once: a dense bed, and particles falling onto a growing bed
/// (where the contacts change between builds). Weights fitted to one kind
/// alone leave the other's blocks far from equal.
const PARTICLE_COST: u32 = 1;
const LISTED_COST: u32 = 3;
const TOUCHING_COST: u32 = 15;

/// Particles per block for `n` particles when the blocks are equal: about
/// [`PAIR_BLOCK`], in a number of blocks that is a multiple of four, so that
/// two or four threads can share them evenly. Beyond about 4e6 particles the
/// rounding of the block size may leave a block or two fewer; among
/// thousands of blocks that is no matter.
pub fn pair_block_size(n: usize) -> usize {
    let fours = ((n + 2 * PAIR_BLOCK) / (4 * PAIR_BLOCK)).max(1);
    n.div_ceil(4 * fours).max(MIN_PAIR_BLOCK)
}

/// How many blocks `n` particles make.
pub fn block_count(n: usize) -> usize {
    n.div_ceil(pair_block_size(n)).max(1)
}

/// Consecutive ranges of particle indices, one for each block.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct PairBlocks {
    /// First particle of each block, and the number of particles last.
    start: Vec<u32>,
}

impl PairBlocks {
    /// [`block_count`]`(n)` blocks of [`pair_block_size`]`(n)` particles (the
    /// last one fewer), for a pass before any pair list is built.
    pub fn equal(n: usize) -> Self {
        let block = pair_block_size(n);
        let start = (0..=block_count(n))
            .map(|b| (b * block).min(n) as u32)
            .collect();
        Self { start }
    }

    /// [`block_count`] blocks of about equal cost, the cost of particle `a`
    /// being `cost[a]`: block k starts at the first particle before which
    /// the cost summed reaches k / blocks of the whole.
    pub fn balanced(cost: &[u32]) -> Self {
        let n = cost.len();
        let blocks = block_count(n) as u64;
        let mut before = Vec::with_capacity(n + 1);
        let mut sum = 0u64;
        before.push(0);
        for &c in cost {
            sum += u64::from(c);
            before.push(sum);
        }
        let mut start: Vec<u32> = (0..blocks)
            .map(|k| before.partition_point(|&s| s * blocks < k * sum) as u32)
            .collect();
        start.push(n as u32);
        Self { start }
    }

    /// Blocks for the pair list `pairs` of particles at `pos` with radii
    /// `radius`, its runs starting at `run_start`: balanced by the cost of
    /// each particle's pass, from its listed pairs and those that touch now.
    pub fn for_list(pairs: &[[u32; 2]], run_start: &[u32], pos: &[Vec3], radius: &[Real]) -> Self {
        let n = pos.len();
        debug_assert_eq!(run_start.len(), n + 1);
        let cost: Vec<u32> = (0..n)
            .into_par_iter()
            .with_min_len(1024)
            .map(|a| {
                let run = &pairs[run_start[a] as usize..run_start[a + 1] as usize];
                let touching = run
                    .iter()
                    .filter(|&&[i, j]| {
                        let (i, j) = (i as usize, j as usize);
                        let reach = radius[i] + radius[j];
                        (pos[i] - pos[j]).norm_squared() < reach * reach
                    })
                    .count() as u32;
                PARTICLE_COST + LISTED_COST * run.len() as u32 + TOUCHING_COST * touching
            })
            .collect();
        Self::balanced(&cost)
    }

    /// Whether these are blocks of `n` particles.
    pub fn covers(&self, n: usize) -> bool {
        self.start.last().is_some_and(|&last| last as usize == n)
    }

    /// How many blocks there are.
    pub fn len(&self) -> usize {
        self.start.len().saturating_sub(1)
    }

    /// Whether there are none.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// The particles of block `b`.
    pub fn range(&self, b: usize) -> std::ops::Range<usize> {
        self.start[b] as usize..self.start[b + 1] as usize
    }

    /// The block of particle `a`.
    #[inline]
    pub fn of(&self, a: usize) -> usize {
        // the last block starting at or before it: empty blocks before it
        // start there too
        self.start.partition_point(|&s| s as usize <= a) - 1
    }

    /// `values` (one for each particle) cut into the blocks' parts.
    pub fn split_mut<'v, T>(&self, mut values: &'v mut [T]) -> Vec<&'v mut [T]> {
        let mut parts = Vec::with_capacity(self.len());
        for b in 0..self.len() {
            let (part, rest) = values.split_at_mut(self.range(b).len());
            parts.push(part);
            values = rest;
        }
        parts
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Equal blocks cover every particle, hold at least the fewest allowed,
    /// come in fours from 2048 particles on (up to 1e6 tried) and are about
    /// 2048 from 16384 on; 1e4 particles make four blocks of 2500.
    #[test]
    fn equal_blocks_come_in_fours() {
        assert_eq!(pair_block_size(10_000), 2500);
        for n in [
            1, 100, 511, 512, 2047, 3000, 8191, 10_000, 65_537, 1_000_000,
        ] {
            let block = pair_block_size(n);
            let blocks = PairBlocks::equal(n);
            assert_eq!(blocks.len(), block_count(n));
            assert!(blocks.covers(n));
            assert!(
                block * blocks.len() >= n && block * (blocks.len() - 1) < n,
                "n {n}"
            );
            assert!(block >= MIN_PAIR_BLOCK, "n {n}: block {block}");
            if n >= 4 * MIN_PAIR_BLOCK {
                assert_eq!(blocks.len() % 4, 0, "n {n}: {} blocks", blocks.len());
            }
            if n >= 8 * PAIR_BLOCK {
                assert!(
                    block.abs_diff(PAIR_BLOCK) * 4 < PAIR_BLOCK,
                    "n {n}: block {block}"
                );
            }
        }
    }

    /// Balanced blocks share the cost to within one particle's cost, cover
    /// the particles in order, and each particle is found in its block.
    #[test]
    fn balanced_blocks_share_the_cost() {
        let mut rng = crate::math::SplitMix64::new(3);
        // a dense bed under a loose freeboard: costly particles first
        let n = 10_000;
        let cost: Vec<u32> = (0..n)
            .map(|a| {
                let depth = if a < 7000 { 30.0 } else { 5.0 };
                (depth * (0.5 + rng.next_unit())) as u32 + 1
            })
            .collect();
        let blocks = PairBlocks::balanced(&cost);
        assert_eq!(blocks.len(), 4);
        assert!(blocks.covers(n));
        let total: u32 = cost.iter().sum();
        let largest = *cost.iter().max().expect("particles");
        for b in 0..blocks.len() {
            let r = blocks.range(b);
            let share: u32 = cost[r.clone()].iter().sum();
            assert!(
                share.abs_diff(total / 4) <= 2 * largest,
                "block {b}: {share} of {total}"
            );
            for a in r {
                assert_eq!(blocks.of(a), b);
            }
        }
        // the loose particles' blocks take more of them
        assert!(blocks.range(3).len() > 2 * blocks.range(0).len());
        // a single costly particle leaves empty blocks, still found right
        let mut cost = vec![1; 4096];
        cost[10] = 1_000_000;
        let blocks = PairBlocks::balanced(&cost);
        assert_eq!(blocks.len(), 4);
        assert!(blocks.range(1).is_empty() && blocks.range(2).is_empty());
        for a in 0..4096 {
            assert!(blocks.range(blocks.of(a)).contains(&a), "particle {a}");
        }
    }
}
