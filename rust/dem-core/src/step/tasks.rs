//! Tasks of the force passes and their timing: threads take the next task
//! free (blocks of the pair pass, chunks of the wall pass), and the time a
//! thread spends outside its tasks in a round is its waiting.

use super::*;

/// Particles near walls in a chunk of the wall pass, each chunk with its own
/// contacts and sums: each particle costs about as much as a few pair
/// contacts.
pub(super) const WALL_TASK: usize = 64;

/// Chunks of the wall pass in one task of the pair pass's first round
/// (about 15 µs of work): each task taken costs a shared count that may
/// have to come from the other core's cache.
pub(super) const WALL_CHUNKS_A_TASK: usize = 4;

/// What a block of the pair pass's first round works on, and its totals.
pub(super) struct BlockTask<'a> {
    /// The block's pairs' first place in the list and their springs, and
    /// its sums and what it owes other blocks.
    pub(super) first: usize,
    pub(super) springs: BlockSprings<'a>,
    pub(super) owed: &'a mut OwedForces,
    pub(super) totals: PairTotals,
}

/// What a chunk of the wall pass works on: its particles' sums and its
/// part of the contacts.
pub(super) struct WallTask<'a> {
    pub(super) sums: &'a mut [WallSum],
    pub(super) part: &'a mut WallPart,
}

/// The threads' time in a round of tasks (see [`take_tasks`]).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub(super) struct TaskTimes {
    /// In the tasks from the round's `timed_from` on (each thread's from the
    /// first of them it took to the end of its last).
    pub(super) timed: Duration,
    /// In all the tasks.
    pub(super) busy: Duration,
}

/// Run tasks `0..count` on the pool's threads, each taken by the next thread
/// that is free, in that order. Returns the threads' time in the tasks.
///
/// Which thread runs a task does not change what it computes: the order
/// only spreads the work. Taken so, the last tasks (small ones) go to the
/// threads that finish first, whether a thread was slower because of its
/// tasks or because the machine slowed its core (shared virtual machines do,
/// for seconds at a time).
pub(super) fn take_tasks(count: usize, timed_from: usize, run: impl Fn(usize) + Sync) -> TaskTimes {
    let next = AtomicUsize::new(0);
    let (timed, busy) = (AtomicU64::new(0), AtomicU64::new(0));
    let threads = rayon::current_num_threads().clamp(1, count.max(1));
    (0..threads).into_par_iter().for_each(|_| {
        let (mut since, mut in_tasks) = (None, Duration::ZERO);
        loop {
            let t = next.fetch_add(1, Ordering::Relaxed);
            if t >= count {
                break;
            }
            let start = Instant::now();
            if t >= timed_from && since.is_none() {
                since = Some(start);
            }
            run(t);
            in_tasks += start.elapsed();
        }
        if let Some(since) = since {
            timed.fetch_add(since.elapsed().as_nanos() as u64, Ordering::Relaxed);
        }
        busy.fetch_add(in_tasks.as_nanos() as u64, Ordering::Relaxed);
    });
    TaskTimes {
        timed: Duration::from_nanos(timed.into_inner()),
        busy: Duration::from_nanos(busy.into_inner()),
    }
}

/// The threads' time outside the tasks of a round that lasted `round` on
/// all the pool's threads, `busy` of it in tasks.
pub(super) fn waiting(round: Duration, busy: Duration) -> Duration {
    (round * rayon::current_num_threads() as u32).saturating_sub(busy)
}

/// The order in which the first round takes the blocks: the first of each
/// of `shares` contiguous shares of `n_blocks`, then the second of each, and
/// so on, so that with as many threads as shares each thread's blocks are
/// about those its thread closes in the second round (split in halves by
/// rayon), whose forces it then has in its cache.
pub(super) fn block_order(n_blocks: usize, shares: usize) -> Vec<usize> {
    let shares = shares.clamp(1, n_blocks.max(1));
    let share_start = |s: usize| s * n_blocks / shares;
    let mut order = Vec::with_capacity(n_blocks);
    for k in 0.. {
        let before = order.len();
        for s in 0..shares {
            let blk = share_start(s) + k;
            if blk < share_start(s + 1) {
                order.push(blk);
            }
        }
        if order.len() == before {
            break;
        }
    }
    order
}
