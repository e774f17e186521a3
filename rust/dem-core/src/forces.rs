//! The force passes of one DEM step: pairs (with their sum onto particles), walls.
//!
//! Every pass is parallel (rayon) and gives bitwise the same result for any
//! number of threads: pairs are summed in fixed blocks of particles (see
//! [`pair_forces`]), each particle's wall contacts are its own, and totals
//! (contact counts, energies, wall loads) are summed in a fixed order.

use crate::contact::batch::{self, ContactBatch, LANES};
use crate::contact::{effective, rolling, ContactLaw};
use crate::math::{as_flat_mut, Real, Vec3};
use crate::neighbour::pair_list::{ListParts, SpringRecord};
use crate::neighbour::{PairBlocks, PairList};
use crate::particles::{ParticleRun, ParticleStore, WallSprings};
use crate::wall::{ContactPlane, WallContact, WallMotion};
use rayon::prelude::*;
use std::sync::atomic::{AtomicU64, AtomicUsize, Ordering};
use std::sync::{Mutex, PoisonError};
use std::time::{Duration, Instant};

/// Particles near walls in a chunk of the wall pass, each chunk with its own
/// contacts and sums: each particle costs about as much as a few pair
/// contacts.
const WALL_TASK: usize = 64;

/// Chunks of the wall pass in one task of the pair pass's first round
/// (about 15 µs of work): each task taken costs a shared count that may
/// have to come from the other core's cache (~0.3 µs on this project's
/// machines).
const WALL_CHUNKS_A_TASK: usize = 4;

/// Totals of the pair pass.
#[derive(Clone, Copy, Debug, Default)]
pub struct PairTotals {
    /// Touching pairs.
    pub contacts: usize,
    /// Sum of their overlaps over the smaller diameter [-].
    pub overlap_sum: Real,
    /// Largest of those [-].
    pub overlap_max: Real,
    /// Elastic energy in the pair contacts [J] (zero unless asked for).
    pub energy: Real,
}

/// The particle arrays the pair pass reads.
#[derive(Clone, Copy)]
struct PairStore<'a> {
    pos: &'a [Vec3],
    vel: &'a [Vec3],
    omega: &'a [Vec3],
    mass: &'a [Real],
    inertia: &'a [Real],
}

/// The threads' time outside the tasks of each round of the pair pass,
/// summed over the threads: waiting for the others (a round ends with its
/// last task) and taking the next task. Their busy time over their time in
/// the round is how well the round is shared; on one thread it is the small
/// cost of handing the tasks out.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct PassWaits {
    /// In the first round (the blocks and the wall chunks).
    pub first_round: Duration,
    /// In the closing of the blocks (forces owed, kicks and drift).
    pub closing: Duration,
}

/// What the pair pass counts beside the forces: its totals are read after a
/// call of the scene's advance, so only its last step needs them.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum PairTally {
    /// Nothing: [`PairTotals`] comes back zero.
    Nothing,
    /// Contacts and their overlaps.
    Contacts,
    /// Contacts, overlaps and the elastic energy.
    ContactsAndEnergy,
}

/// A pair force owed to a particle of another block.
#[derive(Clone, Copy, Debug)]
pub struct DeferredForce {
    /// Index of the particle that receives it.
    pub particle: u32,
    /// Force on it [N].
    pub force: Vec3,
    /// n̂ × f of the pair [N].
    pub arm: Vec3,
}

/// The pair forces one block owes the particles of other blocks, by
/// receiving block, each list in the order owed; kept from step to step so
/// that no step allocates.
#[derive(Clone, Debug, Default)]
pub struct OwedForces {
    /// The forces owed to the particles of each block.
    to_block: Vec<Vec<DeferredForce>>,
}

impl OwedForces {
    /// None owed, to any of `n_blocks` blocks.
    fn clear(&mut self, n_blocks: usize) {
        self.to_block.resize_with(n_blocks, Vec::new);
        for owed in &mut self.to_block {
            owed.clear();
        }
    }
}

/// Which pair a lane of a [`ContactBatch`] holds.
#[derive(Clone, Copy, Debug, Default)]
struct HeldPair {
    /// First particle.
    a: u32,
    /// Second particle.
    b: u32,
    /// Its pair's place in the block's springs.
    slot: u32,
}

/// The forces and arms of one block of the pair pass, what it owes other
/// blocks, and its totals.
struct BlockSums<'a> {
    /// First particle of the block.
    lo: usize,
    /// The blocks of the pass.
    blocks: &'a PairBlocks,
    /// Force on each particle of the block [N].
    force: &'a mut [Vec3],
    /// Sum of n̂ × f over each particle's contacts [N] (torque arms).
    torque: &'a mut [Vec3],
    /// Forces owed to the particles of other blocks.
    owed: &'a mut OwedForces,
    /// Totals of the block.
    totals: PairTotals,
}

impl BlockSums<'_> {
    /// Compute the forces of the pairs in `batch` and add them onto both
    /// particles of each, in the batch's order (the list's order), then empty
    /// the batch; the springs go back to `springs`.
    #[inline(always)]
    fn add<L: ContactLaw + ?Sized, const TALLY: bool, const ENERGY: bool, const ROLLING: bool>(
        &mut self,
        batch: &mut ContactBatch,
        held: &[HeldPair; LANES],
        springs: &mut BlockSprings<'_>,
        pass: &PairPass<'_, L>,
    ) {
        let PairPass {
            store,
            law,
            dt,
            rolling_friction,
            ..
        } = *pass;
        if batch.len == 0 {
            return;
        }
        batch.kinematics(law.uses_effective_radius());
        law.batch_force(batch, dt, ENERGY);
        batch.arms();
        if TALLY {
            batch.overlap_fractions();
        }
        // (slices of one length: one bounds check serves each pair of them)
        let (force_sums, lo) = (&mut *self.force, self.lo);
        let torque_sums = &mut self.torque[..force_sums.len()];
        let (records, pass) = (&mut *springs.records, springs.pass);
        for (l, h) in held[..batch.len].iter().enumerate() {
            let (a, b) = (h.a as usize, h.b as usize);
            records[h.slot as usize] = SpringRecord {
                xi: batch::get(&batch.xi, l),
                touched: pass,
            };
            let force = batch::get(&batch.force, l);
            let arm = batch::get(&batch.arm, l);
            // the torques are summed as arms, turned into torques by −r at
            // the end: a rolling torque M enters as −M / r
            let (arm_a, arm_b) = if ROLLING {
                let normal = batch::get(&batch.normal, l);
                let m = rolling::torque(
                    rolling_friction,
                    effective(batch.radius_a[l], batch.radius_b[l]),
                    force.dot(&normal),
                    &normal,
                    &(batch::get(&batch.omega_a, l) - batch::get(&batch.omega_b, l)),
                    effective(store.inertia[a], store.inertia[b]),
                    dt,
                );
                (arm - m / batch.radius_a[l], arm + m / batch.radius_b[l])
            } else {
                (arm, arm)
            };
            force_sums[a - lo] += force;
            torque_sums[a - lo] += arm_a;
            // (below the block, b - lo wraps round to beyond it)
            let kb = b.wrapping_sub(lo);
            if kb < force_sums.len() {
                force_sums[kb] -= force;
                torque_sums[kb] += arm_b;
            } else {
                self.owed.to_block[self.blocks.of(b)].push(DeferredForce {
                    particle: b as u32,
                    force: -force,
                    arm: arm_b,
                });
            }
            if TALLY {
                let overlap_fraction = batch.overlap_fraction[l];
                let totals = &mut self.totals;
                totals.contacts += 1;
                totals.overlap_sum += overlap_fraction;
                totals.overlap_max = totals.overlap_max.max(overlap_fraction);
                if ENERGY {
                    totals.energy += batch.energy[l];
                }
            }
        }
        batch.len = 0;
    }
}

/// What closes a block of particles once its forces are summed (the wall
/// and gas forces added, the kicks): given the block's particles, it
/// returns the largest squared displacement of one since the pair list was
/// built [m²] (zero when they do not move).
pub type CloseRun<'a> = &'a (dyn Fn(&mut ParticleRun<'_>) -> Real + Sync);

/// The settings of a step's pair pass, and what it keeps and calls.
pub struct PairStep<'a> {
    /// Time step over which the springs advance [s].
    pub dt: Real,
    /// Gravity [m/s²].
    pub gravity: Vec3,
    /// What to count beside the forces.
    pub tally: PairTally,
    /// Rolling friction μ_r [-] (0: none).
    pub rolling_friction: Real,
    /// The radius [m] and mass [kg] of every particle when they are all
    /// alike (see [`ParticleStore::uniform_sizes`]).
    pub uniform: Option<(Real, Real)>,
    /// The forces blocks owe each other, kept from step to step.
    pub deferred: &'a mut Vec<OwedForces>,
    /// The wall pass, run beside the blocks (none: no walls).
    pub walls: Option<WallJob<'a>>,
    /// What closes each block, after its wall forces are added.
    pub close: CloseRun<'a>,
    /// Where the threads' waiting in the pass is added.
    pub waits: &'a mut PassWaits,
}

/// The wall pass of a step, which the pair pass runs beside its blocks (see
/// [`pair_forces`]): the walls' law and faces, and where their forces go.
pub struct WallJob<'a> {
    /// The law of the particle–wall contacts.
    pub law: &'a dyn ContactLaw,
    /// The contacts of a particle with its listed faces.
    pub detect: WallDetector<'a>,
    /// The motion of each patch.
    pub motions: &'a [WallMotion],
    /// The particles near walls and their faces.
    pub candidates: &'a WallCandidates,
    /// Whether the contacts' elastic energies are summed.
    pub with_energy: bool,
    /// Rolling friction μ_r of the wall contacts [-] (0: none).
    pub rolling_friction: Real,
    /// The sums and contacts of the pass.
    pub out: &'a mut WallOutput,
}

/// What a block of the pair pass's first round works on, and its totals.
struct BlockTask<'a> {
    /// The block's forces and torque arms, its pairs' first place in the
    /// list and their springs, and what it owes other blocks.
    force: &'a mut [Vec3],
    torque: &'a mut [Vec3],
    first: usize,
    springs: BlockSprings<'a>,
    owed: &'a mut OwedForces,
    totals: PairTotals,
}

/// What a chunk of the wall pass works on: its particles' sums and its
/// part of the contacts.
struct WallTask<'a> {
    sums: &'a mut [WallSum],
    part: &'a mut WallPart,
}

/// The threads' time in a round of tasks (see [`take_tasks`]).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
struct TaskTimes {
    /// In the tasks from the round's `timed_from` on (each thread's from the
    /// first of them it took to the end of its last).
    timed: Duration,
    /// In all the tasks.
    busy: Duration,
}

/// Run tasks `0..count` on the pool's threads, each taken by the next thread
/// that is free, in that order. Returns the threads' time in the tasks.
///
/// Which thread runs a task does not change what it computes: the order
/// only spreads the work. Taken so, the last tasks (small ones) go to the
/// threads that finish first, whether a thread was slower because of its
/// tasks or because the machine slowed its core (on this project's shared
/// machines one core at times ran a third slower than the other for seconds).
fn take_tasks(count: usize, timed_from: usize, run: impl Fn(usize) + Sync) -> TaskTimes {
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
fn waiting(round: Duration, busy: Duration) -> Duration {
    (round * rayon::current_num_threads() as u32).saturating_sub(busy)
}

/// The order in which the first round takes the blocks: the first of each
/// of `shares` contiguous shares of `n_blocks`, then the second of each, and
/// so on, so that with as many threads as shares each thread's blocks are
/// about those its thread closes in the second round (split in halves by
/// rayon), whose forces it then has in its cache.
fn block_order(n_blocks: usize, shares: usize) -> Vec<usize> {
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

/// Gravity plus every listed pair's contact force and torque onto the
/// particles, and the wall pass (`step.walls`) beside them, then each block
/// of particles closed by `step.close` after its wall forces are added,
/// while its data is still in its core's cache. Returns the pass's totals
/// and the largest of what the closing returned.
///
/// Particles are split in the list's blocks of consecutive indices (see
/// [`PairBlocks`]); pairs are sorted by their first particle, so each block
/// owns a contiguous run of pairs. In the first round the blocks run in
/// parallel and add each force onto both particles when both are theirs; a
/// force owed to another block's particle is deferred. The wall pass's
/// chunks are the round's last tasks, taken by the threads that finish
/// their blocks first (the wall pass as a parallel pass of its own, before
/// this one, left two threads 3 % slower on the dense 1e4 case). In the
/// second round each block receives the forces deferred to it and is
/// closed. The additions happen in the same order for any number of
/// threads.
///
/// Generic over the law so that each law's pass is compiled with its force
/// inlined; [`ContactLaw::pair_pass`] is the one dynamic call per step.
pub fn pair_forces<L: ContactLaw + ?Sized>(
    list: &mut PairList,
    p: &mut ParticleStore,
    law: &L,
    step: PairStep<'_>,
) -> (PairTotals, Real) {
    // the options compiled in, so that a scene pays for none it does not use
    use PairTally::*;
    match (step.tally, step.rolling_friction > 0.0) {
        (Nothing, false) => pair_forces_with::<L, false, false, false>(list, p, law, step),
        (Contacts, false) => pair_forces_with::<L, true, false, false>(list, p, law, step),
        (ContactsAndEnergy, false) => pair_forces_with::<L, true, true, false>(list, p, law, step),
        (Nothing, true) => pair_forces_with::<L, false, false, true>(list, p, law, step),
        (Contacts, true) => pair_forces_with::<L, true, false, true>(list, p, law, step),
        (ContactsAndEnergy, true) => pair_forces_with::<L, true, true, true>(list, p, law, step),
    }
}

/// [`pair_forces`] with the totals summed if `TALLY` (and the elastic energy
/// if `ENERGY` too), and rolling resistance if `ROLLING`.
fn pair_forces_with<
    L: ContactLaw + ?Sized,
    const TALLY: bool,
    const ENERGY: bool,
    const ROLLING: bool,
>(
    list: &mut PairList,
    p: &mut ParticleStore,
    law: &L,
    step: PairStep<'_>,
) -> (PairTotals, Real) {
    let PairStep {
        dt,
        gravity,
        rolling_friction,
        uniform,
        deferred,
        mut walls,
        close,
        waits,
        ..
    } = step;
    let n = p.len();
    let ListParts {
        pairs,
        run_start,
        blocks: list_blocks,
        reference,
        history,
        pass,
    } = list.begin_pass();
    // before the first build there are no runs (and no pairs)
    let listed = run_start.len() == n + 1 && list_blocks.covers(n);
    debug_assert!(listed || pairs.is_empty());
    let equal_blocks;
    let blocks = if listed {
        list_blocks
    } else {
        equal_blocks = PairBlocks::equal(n);
        &equal_blocks
    };
    let n_blocks = blocks.len();
    deferred.resize_with(n_blocks, OwedForces::default);
    let run_of = |a: usize| -> usize {
        if listed {
            run_start[a] as usize
        } else {
            0
        }
    };
    // each block's pairs: the runs of its particles, contiguous
    let mut runs = Vec::with_capacity(n_blocks);
    let mut rest = history;
    for blk in 0..n_blocks {
        let range = blocks.range(blk);
        let (first, end) = (run_of(range.start), run_of(range.end));
        let (records, tail) = std::mem::take(&mut rest).split_at_mut(end - first);
        runs.push((first, BlockSprings { records, pass }));
        rest = tail;
    }
    // what the pass reads, beside the forces and torques it writes
    let store = PairStore {
        pos: &p.pos,
        vel: &p.vel,
        omega: &p.omega,
        mass: &p.mass,
        inertia: &p.inertia,
    };
    let (force, torque) = (&mut p.force, &mut p.torque);
    let (p_radius, p_mass) = (&p.radius, &p.mass);
    let tasks: Vec<Mutex<BlockTask<'_>>> = blocks
        .split_mut(force)
        .into_iter()
        .zip(blocks.split_mut(torque))
        .zip(runs)
        .zip(deferred.iter_mut())
        .map(|(((force, torque), (first, springs)), owed)| {
            Mutex::new(BlockTask {
                force,
                torque,
                first,
                springs,
                owed,
                totals: PairTotals::default(),
            })
        })
        .collect();
    let pair_block = |blk: usize| {
        let mut guard = tasks[blk].lock().unwrap_or_else(PoisonError::into_inner);
        let task = &mut *guard;
        task.owed.clear(n_blocks);
        let mut sums = BlockSums {
            lo: blocks.range(blk).start,
            blocks,
            force: &mut *task.force,
            torque: &mut *task.torque,
            owed: &mut *task.owed,
            totals: PairTotals::default(),
        };
        let pass = PairPass {
            pairs,
            store: &store,
            law,
            dt,
            gravity,
            rolling_friction,
        };
        match uniform {
            Some((radius, mass)) => pair_block::<L, AllAlike, TALLY, ENERGY, ROLLING>(
                &pass,
                AllAlike { radius, mass },
                &mut sums,
                task.first,
                &mut task.springs,
            ),
            None => pair_block::<L, EachParticle<'_>, TALLY, ENERGY, ROLLING>(
                &pass,
                EachParticle {
                    radius: &p_radius[..n],
                    mass: &p_mass[..n],
                },
                &mut sums,
                task.first,
                &mut task.springs,
            ),
        }
        task.totals = sums.totals;
    };
    // the first round: every block's pairs, then the wall pass in chunks
    // of the particles near walls, its contacts found with the springs of
    // the last pass (see `take_tasks`)
    let order = block_order(n_blocks, rayon::current_num_threads());
    let first_round = Instant::now();
    let busy = match &mut walls {
        None => take_tasks(n_blocks, n_blocks, |t| pair_block(order[t])).busy,
        &mut Some(WallJob {
            law: wall_law,
            detect,
            motions,
            candidates,
            with_energy,
            rolling_friction: wall_rolling,
            ref mut out,
        }) => {
            let (chunks, last_parts) = out.open_pass(candidates.active.len());
            let inputs = WallInputs {
                pos: &p.pos,
                vel: &p.vel,
                omega: &p.omega,
                radius: &p.radius,
                mass: &p.mass,
                inertia: &p.inertia,
                last_parts,
                stored: &p.wall_springs,
                detect,
                motions,
                candidates,
                dt,
                with_energy,
                rolling_friction: wall_rolling,
            };
            let n_tasks = n_blocks + chunks.len().div_ceil(WALL_CHUNKS_A_TASK);
            let times = take_tasks(n_tasks, n_blocks, |t| {
                if t < n_blocks {
                    return pair_block(order[t]);
                }
                let first = (t - n_blocks) * WALL_CHUNKS_A_TASK;
                let taken = chunks.iter().enumerate().skip(first);
                for (chunk, task) in taken.take(WALL_CHUNKS_A_TASK) {
                    let mut guard = task.lock().unwrap_or_else(PoisonError::into_inner);
                    let WallTask { sums, part } = &mut *guard;
                    wall_law.wall_chunk(&inputs, chunk, sums, part);
                }
            });
            drop(chunks);
            out.close_pass(times.timed);
            times.busy
        }
    };
    waits.first_round += waiting(first_round.elapsed(), busy);
    let block_totals: Vec<PairTotals> = tasks
        .into_iter()
        .map(|task| {
            task.into_inner()
                .unwrap_or_else(PoisonError::into_inner)
                .totals
        })
        .collect();
    // the forces owed, block by block in parallel, each from every block's
    // list for it in block order: each particle receives them in the same
    // order for any number of threads; then the arms become torques, the
    // wall forces are added, and the block is closed
    let deferred = &*deferred;
    let walls = walls.as_ref().map(|job| (&*job.out, job.candidates));
    let lengths = (0..n_blocks).map(|blk| blocks.range(blk).len());
    let closing = Instant::now();
    let busy = AtomicU64::new(0);
    let moved = p
        .runs_mut(lengths, reference)
        .into_par_iter()
        .enumerate()
        .map(|(blk, run)| {
            let start = Instant::now();
            let lo = run.lo;
            for owed in deferred {
                for d in &owed.to_block[blk] {
                    run.force[d.particle as usize - lo] += d.force;
                    run.torque[d.particle as usize - lo] += d.arm;
                }
            }
            busy.fetch_add(start.elapsed().as_nanos() as u64, Ordering::Relaxed);
            close_in_pieces(run, walls, close, &busy)
        })
        .reduce(|| 0.0, Real::max);
    let busy = Duration::from_nanos(busy.into_inner());
    waits.closing += waiting(closing.elapsed(), busy);
    let mut totals = PairTotals::default();
    for b in &block_totals {
        totals.contacts += b.contacts;
        totals.overlap_sum += b.overlap_sum;
        totals.overlap_max = totals.overlap_max.max(b.overlap_max);
        totals.energy += b.energy;
    }
    (totals, moved)
}

/// Most particles closed in one task. The blocks are cut for equal pair
/// work, not equal numbers of particles (at the free surface of a bed a
/// block may hold twice the particles of another), and the closing's work
/// goes with the particles: each block's is shared out in pieces.
const CLOSE_PIECE: usize = 1024;

/// The run's sums of n̂ × f over its contacts turned into their
/// torques, its wall forces added (from `walls`' sums), then the run closed
/// by `close`, in parallel halves down to [`CLOSE_PIECE`] particles; returns
/// the largest of what `close` returned. Each particle's closing is its
/// own: the same bits for any pieces. The pieces' time is added to `busy`
/// [ns] (a piece's, not a split's, which may wait for its other half).
fn close_in_pieces(
    mut run: ParticleRun<'_>,
    walls: Option<(&WallOutput, &WallCandidates)>,
    close: CloseRun<'_>,
    busy: &AtomicU64,
) -> Real {
    if run.len() > CLOSE_PIECE {
        let half = run.len() / 2;
        let (head, tail) = run.split_at(half);
        let (a, b) = rayon::join(
            || close_in_pieces(head, walls, close, busy),
            || close_in_pieces(tail, walls, close, busy),
        );
        return a.max(b);
    }
    let start = Instant::now();
    for (t, r) in as_flat_mut(run.torque).chunks_exact_mut(3).zip(run.radius) {
        for c in t {
            *c = -*c * *r;
        }
    }
    if let Some((out, candidates)) = walls {
        out.add_onto(candidates, &mut run);
    }
    let moved = close(&mut run);
    busy.fetch_add(start.elapsed().as_nanos() as u64, Ordering::Relaxed);
    moved
}

/// What every block of the pair pass reads.
struct PairPass<'a, L: ?Sized> {
    pairs: &'a [[u32; 2]],
    store: &'a PairStore<'a>,
    law: &'a L,
    dt: Real,
    gravity: Vec3,
    rolling_friction: Real,
}

impl<L: ?Sized> Clone for PairPass<'_, L> {
    fn clone(&self) -> Self {
        *self
    }
}

impl<L: ?Sized> Copy for PairPass<'_, L> {}

/// Gravity and the pair forces onto one block's particles (`sums`), the
/// pairs of the block starting at `first` in the list, with `springs`, the
/// radii and masses read through `sizes`.
///
/// Compiled a second time for processors with AVX2, chosen at run time: the
/// lanes of the batches then go four to an instruction instead of two. The
/// arithmetic is the same (no fused multiply–add), so are the bits.
#[multiversion::multiversion(targets("x86_64+avx+avx2"))]
fn pair_block<
    L: ContactLaw + ?Sized,
    S: Sizes,
    const TALLY: bool,
    const ENERGY: bool,
    const ROLLING: bool,
>(
    pass: &PairPass<'_, L>,
    sizes: S,
    sums: &mut BlockSums<'_>,
    first: usize,
    springs: &mut BlockSprings<'_>,
) {
    let PairPass {
        pairs,
        store,
        gravity,
        ..
    } = *pass;
    let block_mass = &store.mass[sums.lo..sums.lo + sums.force.len()];
    for ((fi, ti), m) in sums
        .force
        .iter_mut()
        .zip(sums.torque.iter_mut())
        .zip(block_mass)
    {
        *fi = gravity * *m;
        *ti = Vec3::zeros();
    }
    if springs.records.is_empty() {
        return;
    }
    let pairs = &pairs[first..first + springs.records.len()];
    // (slices of one length: one bounds check serves them all)
    let n = store.pos.len();
    let (vel, omega) = (&store.vel[..n], &store.omega[..n]);
    let mut touching = TouchingQueue::default();
    // when alike, the sizes' lanes are filled once: the gather leaves them
    let mut batch = if S::ALIKE {
        ContactBatch::alike(sizes.radius(0), sizes.mass(0))
    } else {
        ContactBatch::default()
    };
    let mut held = [HeldPair::default(); LANES];
    let gather = Gather {
        pairs,
        pos: store.pos,
        sizes,
        vel,
        omega,
    };
    for start in (0..pairs.len()).step_by(SCREEN) {
        let chunk = start..(start + SCREEN).min(pairs.len());
        // which listed pairs touch: a short loop without branches over every
        // pair, so that the rest of the gather is done for those alone
        touching.screen(store.pos, sizes, start, &pairs[chunk]);
        // then whole batches of them, each gathered in a loop of a fixed
        // count: no branch on whether a batch is full
        let mut taken = 0;
        while touching.len - taken >= LANES {
            let slots: [u32; LANES] = std::array::from_fn(|l| touching.slot[taken + l]);
            gather.pairs_into(&slots, &mut batch, &mut held, springs);
            sums.add::<L, TALLY, ENERGY, ROLLING>(&mut batch, &held, springs, pass);
            taken += LANES;
        }
        touching.slot.copy_within(taken..touching.len, 0);
        touching.len -= taken;
    }
    let rest = touching.len;
    gather.pairs_into(&touching.slot[..rest], &mut batch, &mut held, springs);
    sums.add::<L, TALLY, ENERGY, ROLLING>(&mut batch, &held, springs, pass);
}

/// What the gather of touching pairs into a batch reads.
struct Gather<'a, S> {
    pairs: &'a [[u32; 2]],
    pos: &'a [Vec3],
    sizes: S,
    vel: &'a [Vec3],
    omega: &'a [Vec3],
}

impl<S: Sizes> Gather<'_, S> {
    /// The pairs at `slots` of the block's pairs, with their springs (zero
    /// for a contact that is new), into the lanes of `batch` (which lane
    /// holds which pair into `held`).
    #[inline(always)]
    fn pairs_into(
        &self,
        slots: &[u32],
        batch: &mut ContactBatch,
        held: &mut [HeldPair; LANES],
        springs: &BlockSprings<'_>,
    ) {
        let Self {
            pairs,
            pos,
            sizes,
            vel,
            omega,
        } = *self;
        // (slices of one length: one bounds check serves them all)
        let records = &springs.records[..pairs.len()];
        let previous = springs.pass.wrapping_sub(1);
        for (l, &slot) in slots.iter().enumerate() {
            let slot = slot as usize;
            let [a, b] = pairs[slot].map(|i| i as usize);
            batch::set(&mut batch.d, l, &(pos[a] - pos[b]));
            if !S::ALIKE {
                batch.radius_a[l] = sizes.radius(a);
                batch.radius_b[l] = sizes.radius(b);
                batch.mass_a[l] = sizes.mass(a);
                batch.mass_b[l] = sizes.mass(b);
            }
            batch::set(&mut batch.dv, l, &(vel[a] - vel[b]));
            batch::set(&mut batch.omega_a, l, &omega[a]);
            batch::set(&mut batch.omega_b, l, &omega[b]);
            // (a select, not a branch: the spring or zero)
            let SpringRecord { xi, touched } = records[slot];
            let kept = Real::from(u8::from(touched == previous));
            batch::set(&mut batch.xi, l, &(xi * kept));
            held[l] = HeldPair {
                a: a as u32,
                b: b as u32,
                slot: slot as u32,
            };
        }
        batch.len = slots.len();
    }
}

/// The radii and masses the pair pass reads.
trait Sizes: Copy {
    /// Whether every particle has the same.
    const ALIKE: bool;
    /// Radius of particle `i` [m].
    fn radius(&self, i: usize) -> Real;
    /// Mass of particle `i` [kg].
    fn mass(&self, i: usize) -> Real;
}

/// Each particle's radius and mass (slices as long as the positions).
#[derive(Clone, Copy)]
struct EachParticle<'a> {
    radius: &'a [Real],
    mass: &'a [Real],
}

impl Sizes for EachParticle<'_> {
    const ALIKE: bool = false;
    #[inline(always)]
    fn radius(&self, i: usize) -> Real {
        self.radius[i]
    }
    #[inline(always)]
    fn mass(&self, i: usize) -> Real {
        self.mass[i]
    }
}

/// One radius and mass for all particles (a monodisperse packing): the
/// screen reads no radii and the gather fills no lanes with them, and the
/// sums are the very same.
#[derive(Clone, Copy)]
struct AllAlike {
    radius: Real,
    mass: Real,
}

impl Sizes for AllAlike {
    const ALIKE: bool = true;
    #[inline(always)]
    fn radius(&self, _: usize) -> Real {
        self.radius
    }
    #[inline(always)]
    fn mass(&self, _: usize) -> Real {
        self.mass
    }
}

/// Listed pairs screened at a time for contact.
const SCREEN: usize = 64;

/// Room in the queue: a screen's pairs after fewer than a batch left over.
const QUEUED: usize = 128;
const _: () = assert!(SCREEN + LANES <= QUEUED && QUEUED.is_power_of_two());

/// The touching pairs screened and not yet gathered, in list order.
struct TouchingQueue {
    /// How many.
    len: usize,
    /// Place of each in the block's pairs.
    slot: [u32; QUEUED],
}

impl Default for TouchingQueue {
    fn default() -> Self {
        Self {
            len: 0,
            slot: [0; QUEUED],
        }
    }
}

impl TouchingQueue {
    /// Queue the places of the touching pairs among `pairs` (at most
    /// [`SCREEN`], the first at place `start`).
    #[inline(always)]
    fn screen<S: Sizes>(&mut self, pos: &[Vec3], sizes: S, start: usize, pairs: &[[u32; 2]]) {
        let mut len = self.len;
        for (k, pair) in pairs.iter().enumerate() {
            let (a, b) = (pair[0] as usize, pair[1] as usize);
            let reach = sizes.radius(a) + sizes.radius(b);
            let dist2 = (pos[a] - pos[b]).norm_squared();
            let touching = dist2 < reach * reach && dist2 != 0.0;
            // written in any case, kept by counting it (the few that touch
            // work out their centre distance again): no branch on a coin toss
            self.slot[len % QUEUED] = (start + k) as u32;
            len += usize::from(touching);
        }
        self.len = len;
    }
}

/// The springs of one block's pairs, and the marks of the passes in which
/// they last touched (see [`PairList`]).
struct BlockSprings<'a> {
    /// Tangential spring of each pair [m] and the last pass it touched in.
    records: &'a mut [SpringRecord],
    /// This pass: a pair that touched in the pass before carries its spring.
    pass: u32,
}

/// One wall contact of the last step, for the per-patch loads and the
/// particle's wall history.
#[derive(Clone, Copy, Debug, Default)]
pub struct WallContactOutput {
    /// Index of the particle.
    pub particle: u32,
    /// Patch of the wall.
    pub patch: u32,
    /// Force on the particle [N].
    pub force: Vec3,
    /// Contact point [m].
    pub point: Vec3,
    /// Normal from the wall to the particle.
    normal: Vec3,
    /// Tangential spring after this step [m].
    xi: Vec3,
    /// Overlap over the diameter [-].
    pub overlap_fraction: Real,
    /// Elastic energy in the contact [J] (zero unless asked for).
    pub energy: Real,
}

/// The wall forces on one particle near a wall, summed.
#[derive(Clone, Copy, Debug, Default)]
pub struct WallSum {
    /// Force [N].
    force: Vec3,
    /// Torque [N m].
    torque: Vec3,
    /// Whether the particle touches a wall at all.
    touching: bool,
}

/// What the wall pass gives the particles near walls: for each of them the
/// sum of its wall forces and torques (most have none: a particle is listed
/// while within a skin of a wall), and every contact, in particle order.
///
/// The springs of the contacts stay with the tasks that found them: while
/// the particles near walls are the same, each task of the next pass reads
/// the springs its chunk left in the pass before, and only when the list of
/// those particles is made anew (at a pair-list build) or the step's work is
/// done are they put in the particles' list ([`Self::store_springs`]). Every
/// step used to copy them there, a parallel pass of its own that cost as
/// much as a tenth of the wall pass on two threads.
#[derive(Clone, Debug, Default)]
pub struct WallOutput {
    /// One for each entry of [`WallCandidates::active`].
    sums: Vec<WallSum>,
    /// What each task found for its chunk of the active particles, kept from
    /// step to step so that no step allocates.
    parts: Vec<WallPart>,
    /// Those of the pass before.
    last_parts: Vec<WallPart>,
    /// Whether the springs of the last pass are in `parts` alone, not yet
    /// in the particles' list.
    springs_in_parts: bool,
    /// The threads' time the chunks of the last pass took.
    thread_time: Duration,
}

/// The contacts of one chunk of the particles near walls.
#[derive(Clone, Debug, Default)]
pub struct WallPart {
    /// Its contacts with their forces and springs, in particle order.
    contacts: Vec<WallContactOutput>,
    /// The detected contacts of its particle at hand.
    detected: Vec<WallContact>,
    /// What its contacts load each patch with, 6 a patch: the force on the
    /// wall [N] and its moment about the origin [N m].
    loads: Vec<Real>,
    /// The elastic energy in its contacts [J] (zero unless asked for).
    energy: Real,
    /// The largest overlap over the diameter among its contacts [-].
    overlap_max: Real,
}

impl WallPart {
    /// The loads, energy and largest overlap of the part's contacts, for
    /// `patches` patches, summed in contact order.
    fn tally(&mut self, patches: usize) {
        self.loads.clear();
        self.loads.resize(6 * patches, 0.0);
        (self.energy, self.overlap_max) = (0.0, 0.0);
        for c in &self.contacts {
            let load = &mut self.loads[6 * c.patch as usize..6 * c.patch as usize + 6];
            let f_wall = -c.force;
            let moment = c.point.cross(&f_wall);
            for a in 0..3 {
                load[a] += f_wall[a];
                load[3 + a] += moment[a];
            }
            self.energy += c.energy;
            self.overlap_max = self.overlap_max.max(c.overlap_fraction);
        }
    }
}

impl WallOutput {
    /// Put the springs of the last pass into `springs` (the particles'
    /// list), task by task in particle order, if they are not there yet.
    /// Call before the particles near walls are listed anew or the
    /// particles are renumbered, and when a run of steps ends.
    pub fn store_springs(&mut self, springs: &mut WallSprings) {
        if !self.springs_in_parts {
            return;
        }
        springs.clear();
        for c in self.contacts() {
            springs.push(c.particle, c.normal, c.xi);
        }
        self.springs_in_parts = false;
    }

    /// Every contact, in particle order.
    pub fn contacts(&self) -> impl Iterator<Item = &WallContactOutput> + '_ {
        self.parts.iter().flat_map(|part| &part.contacts)
    }

    /// How many contacts there are.
    pub fn n_contacts(&self) -> usize {
        self.parts.iter().map(|part| part.contacts.len()).sum()
    }

    /// What the contacts load each patch with, 6 a patch (the force on the
    /// wall [N] and its moment about the origin [N m]), into `loads`; each
    /// task's sums added in task order.
    pub fn patch_loads_into(&self, loads: &mut [Real]) {
        loads.iter_mut().for_each(|x| *x = 0.0);
        for part in &self.parts {
            for (sum, x) in loads.iter_mut().zip(&part.loads) {
                *sum += x;
            }
        }
    }

    /// The elastic energy in the contacts [J] (zero unless asked for).
    pub fn energy(&self) -> Real {
        self.parts.iter().map(|part| part.energy).sum()
    }

    /// The largest overlap over the diameter among the contacts [-].
    pub fn overlap_max(&self) -> Real {
        self.parts
            .iter()
            .map(|part| part.overlap_max)
            .fold(0.0, Real::max)
    }

    /// Add the wall forces and torques summed for the particles of `run`
    /// near walls (`candidates`, as in the pass) onto theirs.
    pub fn add_onto(&self, candidates: &WallCandidates, run: &mut ParticleRun<'_>) {
        let (lo, hi) = (run.lo, run.lo + run.force.len());
        let active = &candidates.active;
        let from = active.partition_point(|&i| (i as usize) < lo);
        let to = from + active[from..].partition_point(|&i| (i as usize) < hi);
        for (&i, sum) in active[from..to].iter().zip(&self.sums[from..to]) {
            if sum.touching {
                run.force[i as usize - lo] += sum.force;
                run.torque[i as usize - lo] += sum.torque;
            }
        }
    }
}

/// The particles near a wall and their wall faces, listed when the pair list
/// is built: a particle moves less than the skin until the next build, so
/// no other particle can touch a wall, and no other face can be touched.
#[derive(Clone, Debug, Default)]
pub struct WallCandidates {
    /// Indices of the particles with faces near them.
    pub active: Vec<u32>,
    /// Start of each active particle's run of faces (length active + 1).
    pub start: Vec<u32>,
    /// Face indices.
    pub faces: Vec<u32>,
    /// Start of each active particle's run of planes (length active + 1):
    /// the planes of the faces under its centre when its contacts can only be
    /// at its foot points on them until the next build
    /// ([`crate::wall::RigidSurface::foot_faces`]); none when the full
    /// detection over its faces is needed.
    pub plane_start: Vec<u32>,
    /// The planes.
    pub planes: Vec<ContactPlane>,
}

impl WallCandidates {
    /// None listed.
    pub fn new() -> Self {
        Self {
            start: vec![0],
            plane_start: vec![0],
            ..Self::default()
        }
    }

    /// The faces of the `k`th active particle (none when it has planes).
    pub fn faces_of(&self, k: usize) -> &[u32] {
        &self.faces[self.start[k] as usize..self.start[k + 1] as usize]
    }

    /// The planes of the `k`th active particle.
    pub fn planes_of(&self, k: usize) -> &[ContactPlane] {
        &self.planes[self.plane_start[k] as usize..self.plane_start[k + 1] as usize]
    }

    /// Add particle `i` (above every particle added before) with its faces
    /// or planes.
    pub fn push(&mut self, i: u32, faces: &[u32], planes: &[ContactPlane]) {
        debug_assert!(self.active.last().is_none_or(|&a| a < i));
        self.active.push(i);
        self.faces.extend_from_slice(faces);
        self.planes.extend_from_slice(planes);
        self.start.push(self.faces.len() as u32);
        self.plane_start.push(self.planes.len() as u32);
    }

    /// Append `other`'s active particles `range`, all after these.
    pub fn append(&mut self, other: &WallCandidates, range: std::ops::Range<usize>) {
        if range.is_empty() {
            return;
        }
        debug_assert!(self
            .active
            .last()
            .is_none_or(|&a| other.active[range.clone()].first().is_none_or(|&b| a < b)));
        let (f0, f1) = (other.start[range.start], other.start[range.end]);
        let (p0, p1) = (other.plane_start[range.start], other.plane_start[range.end]);
        let (faces, planes) = (self.faces.len() as u32, self.planes.len() as u32);
        self.active.extend_from_slice(&other.active[range.clone()]);
        self.faces
            .extend_from_slice(&other.faces[f0 as usize..f1 as usize]);
        self.planes
            .extend_from_slice(&other.planes[p0 as usize..p1 as usize]);
        self.start.extend(
            other.start[range.start + 1..=range.end]
                .iter()
                .map(|s| s - f0 + faces),
        );
        self.plane_start.extend(
            other.plane_start[range.start + 1..=range.end]
                .iter()
                .map(|s| s - p0 + planes),
        );
    }

    /// The same candidates after the particles are put in `order` (the new
    /// index k holds the particle of old index `order[k]`).
    pub fn permuted(&self, order: &[usize]) -> Self {
        let mut slot = vec![u32::MAX; order.len()];
        for (k, &i) in self.active.iter().enumerate() {
            slot[i as usize] = k as u32;
        }
        let mut out = Self::new();
        for (new, &old) in order.iter().enumerate() {
            let k = slot[old] as usize;
            if k != u32::MAX as usize {
                out.push(new as u32, self.faces_of(k), self.planes_of(k));
            }
        }
        out
    }
}

/// What the wall pass keeps of a contact in a lane of its batch.
#[derive(Clone, Copy, Debug, Default)]
struct HeldWallContact {
    /// The particle's place among its task's particles near walls.
    active: u32,
    /// Index of the particle.
    particle: u32,
    /// Patch of the wall.
    patch: u32,
    /// Contact point [m].
    point: Vec3,
}

/// Wall contacts waiting for their forces: the law takes them [`LANES`] at a
/// time, as it takes pairs (packed arithmetic, no branches to mispredict).
#[derive(Clone, Debug, Default)]
struct WallBatch {
    /// Their kinematics and springs.
    lanes: ContactBatch,
    /// Which contact each lane holds.
    held: [HeldWallContact; LANES],
}

/// What turns a batch of wall contacts into forces on their particles.
struct WallContactForces<'a, L: ?Sized> {
    law: &'a L,
    dt: Real,
    with_energy: bool,
    rolling_friction: Real,
    omega: &'a [Vec3],
    inertia: &'a [Real],
    motions: &'a [WallMotion],
}

impl<L: ContactLaw + ?Sized> WallContactForces<'_, L> {
    /// The forces of the contacts in `batch`, added in the batch's order onto
    /// the sums of their particles and listed in `found`; empties the batch.
    #[inline(always)]
    fn add(&self, batch: &mut WallBatch, sums: &mut [WallSum], found: &mut Vec<WallContactOutput>) {
        let lanes = &mut batch.lanes;
        if lanes.len == 0 {
            return;
        }
        self.law.batch_force(lanes, self.dt, self.with_energy);
        for (l, h) in batch.held[..lanes.len].iter().enumerate() {
            let (fw, normal) = (batch::get(&lanes.force, l), batch::get(&lanes.normal, l));
            // (a wall contact's effective radius is the particle's)
            let radius = lanes.r_eff[l];
            let sum = &mut sums[h.active as usize];
            sum.force += fw;
            sum.torque += (-normal * radius).cross(&fw);
            if self.rolling_friction > 0.0 {
                let i = h.particle as usize;
                let motion = &self.motions[h.patch as usize];
                sum.torque += rolling::torque(
                    self.rolling_friction,
                    radius,
                    fw.dot(&normal),
                    &normal,
                    &(self.omega[i] - motion.angular_velocity()),
                    self.inertia[i],
                    self.dt,
                );
            }
            sum.touching = true;
            found.push(WallContactOutput {
                particle: h.particle,
                patch: h.patch,
                force: fw,
                point: h.point,
                normal,
                xi: batch::get(&lanes.xi, l),
                overlap_fraction: lanes.overlap[l] / (2.0 * radius),
                energy: if self.with_energy {
                    lanes.energy[l]
                } else {
                    0.0
                },
            });
        }
        lanes.len = 0;
    }
}

/// Where a task of the wall pass finds the springs of the last step: what
/// its chunk found in the pass before, or the particles' list.
#[derive(Clone, Copy)]
enum LastSprings<'a> {
    Found(&'a [WallContactOutput]),
    Stored(&'a WallSprings),
}

impl LastSprings<'_> {
    #[inline]
    fn len(&self) -> usize {
        match self {
            Self::Found(c) => c.len(),
            Self::Stored(s) => s.len(),
        }
    }

    /// The position of the first spring of a particle of index `i` or higher.
    #[inline]
    fn first_at(&self, i: u32) -> usize {
        match self {
            Self::Found(c) => c.partition_point(|c| c.particle < i),
            Self::Stored(s) => s.first_at(i),
        }
    }

    #[inline]
    fn particle(&self, k: usize) -> u32 {
        match self {
            Self::Found(c) => c[k].particle,
            Self::Stored(s) => s.particle[k],
        }
    }

    #[inline]
    fn normal(&self, k: usize) -> Vec3 {
        match self {
            Self::Found(c) => c[k].normal,
            Self::Stored(s) => s.normal[k],
        }
    }

    #[inline]
    fn xi(&self, k: usize) -> Vec3 {
        match self {
            Self::Found(c) => c[k].xi,
            Self::Stored(s) => s.xi[k],
        }
    }
}

/// A wall contact detector: the contacts of a sphere (centre, radius) with
/// the listed faces near it, into the vector (RIGID, or face interiors only).
pub type WallDetector<'a> = &'a (dyn Fn(&[u32], &Vec3, Real, &mut Vec<WallContact>) + Sync);

/// What every chunk of the wall pass reads.
pub struct WallInputs<'a> {
    pos: &'a [Vec3],
    vel: &'a [Vec3],
    omega: &'a [Vec3],
    radius: &'a [Real],
    mass: &'a [Real],
    inertia: &'a [Real],
    /// The parts of the pass before, when the springs of the last step are
    /// in them alone (none: they are in the particles' list, `stored`).
    last_parts: Option<&'a [WallPart]>,
    stored: &'a WallSprings,
    detect: WallDetector<'a>,
    motions: &'a [WallMotion],
    candidates: &'a WallCandidates,
    dt: Real,
    with_energy: bool,
    rolling_friction: Real,
}

impl WallOutput {
    /// Open a wall pass over `n_active` particles near walls: the chunks of
    /// [`WALL_TASK`] of them, each with its sums and its part of the
    /// contacts, with the parts of the pass before if the springs of the
    /// last step are in them alone.
    fn open_pass(&mut self, n_active: usize) -> (Vec<Mutex<WallTask<'_>>>, Option<&[WallPart]>) {
        // (each chunk clears its own sums)
        self.sums.resize(n_active, WallSum::default());
        let chunks = n_active.div_ceil(WALL_TASK);
        std::mem::swap(&mut self.parts, &mut self.last_parts);
        debug_assert!(!self.springs_in_parts || self.last_parts.len() == chunks);
        self.parts.resize_with(chunks, WallPart::default);
        let tasks = self
            .sums
            .chunks_mut(WALL_TASK)
            .zip(self.parts.iter_mut())
            .map(|(sums, part)| Mutex::new(WallTask { sums, part }))
            .collect();
        let last_parts = self.springs_in_parts.then_some(self.last_parts.as_slice());
        (tasks, last_parts)
    }

    /// Close the pass: the springs of its contacts are in its parts alone,
    /// and its chunks took `thread_time` of the threads' time.
    fn close_pass(&mut self, thread_time: Duration) {
        self.springs_in_parts = true;
        self.thread_time = thread_time;
    }

    /// The threads' time the chunks of the last pass took (on one thread,
    /// the pass's time).
    pub fn thread_time(&self) -> Duration {
        self.thread_time
    }
}

/// The wall forces and torques on chunk `chunk` of the particles near walls
/// (`inputs.candidates`), summed for each into `sums`, with the chunk's
/// contacts into `part`: the contacts of each particle with its faces,
/// each taking the spring of the contact of the last step whose normal is
/// closest (within about 35°). Each particle's sums are its own, in the
/// order of its contacts: the same bits for any chunks and threads.
pub fn wall_chunk<L: ContactLaw + ?Sized>(
    law: &L,
    inputs: &WallInputs<'_>,
    chunk: usize,
    sums: &mut [WallSum],
    part: &mut WallPart,
) {
    let WallInputs {
        pos,
        vel,
        omega,
        radius,
        mass,
        inertia,
        last_parts,
        stored,
        detect,
        motions,
        candidates,
        dt,
        with_energy,
        rolling_friction,
    } = *inputs;
    let springs = match last_parts {
        Some(parts) => LastSprings::Found(&parts[chunk].contacts),
        None => LastSprings::Stored(stored),
    };
    let first = chunk * WALL_TASK;
    let active = &candidates.active[first..first + sums.len()];
    part.contacts.clear();
    let WallPart {
        contacts: found,
        detected: contacts,
        ..
    } = &mut *part;
    // the springs of the last step, walked in step with the particles
    let mut s = active.first().map_or(0, |&i| springs.first_at(i));
    let mut batch = WallBatch::default();
    let forces = WallContactForces {
        law,
        dt,
        with_energy,
        rolling_friction,
        omega,
        inertia,
        motions,
    };
    for (a, &i) in active.iter().enumerate() {
        sums[a] = WallSum::default();
        let k = first + a;
        while s < springs.len() && springs.particle(s) < i {
            s += 1;
        }
        let old_start = s;
        while s < springs.len() && springs.particle(s) == i {
            s += 1;
        }
        // (a contact takes at most one old spring: at most 64 looked at)
        let old = old_start..s.min(old_start + 64);
        let i = i as usize;
        let planes = candidates.planes_of(k);
        if planes.is_empty() {
            detect(candidates.faces_of(k), &pos[i], radius[i], contacts);
        } else {
            // (a loop of pushes: `extend` over a filter of unknown length
            // took a tenth of the wall pass's time)
            contacts.clear();
            for plane in planes {
                if let Some(c) = plane.contact(&pos[i], radius[i]) {
                    contacts.push(c);
                }
            }
        }
        let mut taken = 0u64;
        for c in contacts.iter() {
            // the spring of the old contact whose normal is closest (within ~35°)
            let mut xi = Vec3::zeros();
            let mut best = 0.8;
            let mut pick = None;
            for m in old.clone() {
                let cos = springs.normal(m).dot(&c.normal);
                if taken & (1 << (m - old.start)) == 0 && cos > best {
                    best = cos;
                    pick = Some(m);
                }
            }
            if let Some(m) = pick {
                taken |= 1 << (m - old.start);
                xi = springs.xi(m);
            }
            // the particle's surface relative to the wall's, at the contact point
            let rel_vel = vel[i]
                - omega[i].cross(&c.normal) * radius[i]
                - motions[c.patch].velocity_at(&c.point);
            let l = batch.lanes.len;
            let lanes = &mut batch.lanes;
            lanes.overlap[l] = c.overlap;
            batch::set(&mut lanes.normal, l, &c.normal);
            batch::set(&mut lanes.rel_vel, l, &rel_vel);
            lanes.r_eff[l] = radius[i];
            lanes.m_eff[l] = mass[i];
            batch::set(&mut lanes.xi, l, &xi);
            batch.held[l] = HeldWallContact {
                active: a as u32,
                particle: i as u32,
                patch: c.patch as u32,
                point: c.point,
            };
            lanes.len += 1;
            if lanes.is_full() {
                forces.add(&mut batch, sums, found);
            }
        }
    }
    forces.add(&mut batch, sums, found);
    part.tally(motions.len());
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::config::DictSource;
    use crate::contact::laws::linear_spring_dashpot::{
        LinearSpringDashpot, LinearSpringDashpotCoeffs,
    };
    use crate::neighbour::CellGrid;

    /// A frictional linear law of stiffness 1e3 N/m and restitution 0.5.
    fn frictional_law(friction: Real) -> LinearSpringDashpot {
        let coefficients = LinearSpringDashpotCoeffs {
            stiffness: 1e3,
            restitution: 0.5,
            friction,
            tangential_stiffness: None,
            tangential_damping: 0.5,
        };
        LinearSpringDashpot::from_coeffs(&coefficients, "c", &DictSource::unnamed("test"))
            .expect("valid coefficients")
    }

    /// Every task of the pair pass's first round runs once on any number
    /// of threads, and only those from `timed_from` on are timed.
    #[test]
    fn every_task_is_taken_once() {
        use std::sync::atomic::{AtomicUsize, Ordering::Relaxed};
        for threads in 1..=3 {
            let pool = rayon::ThreadPoolBuilder::new()
                .num_threads(threads)
                .build()
                .expect("a pool");
            pool.install(|| {
                let runs: Vec<AtomicUsize> = (0..37).map(|_| AtomicUsize::new(0)).collect();
                let untimed = take_tasks(37, 37, |t| {
                    runs[t].fetch_add(1, Relaxed);
                });
                assert!(
                    runs.iter().all(|r| r.load(Relaxed) == 1),
                    "{threads} threads"
                );
                assert_eq!(untimed.timed, Duration::ZERO);
                let pause = Duration::from_millis(3);
                let timed = take_tasks(5, 2, |t| {
                    if t >= 2 {
                        std::thread::sleep(pause);
                    }
                });
                assert!(timed.timed >= 3 * pause, "{timed:?} on {threads} threads");
                assert!(timed.busy >= 3 * pause, "{timed:?} on {threads} threads");
            });
        }
    }

    /// A round's waiting is the threads' time outside its tasks: on two
    /// threads, with one task that sleeps and one that does not, the thread
    /// with the short one waits for the other the whole sleep; on one
    /// thread nothing waits.
    #[test]
    fn waiting_is_the_time_outside_the_tasks() {
        let pause = Duration::from_millis(20);
        for threads in [1, 2] {
            let pool = rayon::ThreadPoolBuilder::new()
                .num_threads(threads)
                .build()
                .expect("a pool");
            pool.install(|| {
                let start = Instant::now();
                let times = take_tasks(2, 2, |t| {
                    if t == 0 {
                        std::thread::sleep(pause);
                    }
                });
                let round = start.elapsed();
                let waited = waiting(round, times.busy);
                assert!(times.busy >= pause, "{times:?}");
                if threads == 2 {
                    assert!(waited >= pause / 2, "{waited:?} of {round:?} waited");
                } else {
                    assert!(waited <= round - pause, "{waited:?} of {round:?} waited");
                }
            });
        }
    }

    /// The blocks are taken share by share in turn, each once.
    #[test]
    fn blocks_are_taken_share_by_share() {
        assert_eq!(block_order(4, 2), [0, 2, 1, 3]);
        assert_eq!(block_order(5, 2), [0, 2, 1, 3, 4]);
        assert_eq!(block_order(4, 1), [0, 1, 2, 3]);
        assert_eq!(block_order(3, 8), [0, 1, 2]);
        assert!(block_order(0, 2).is_empty());
        for n in 0..40 {
            for shares in 1..6 {
                let mut order = block_order(n, shares);
                order.sort_unstable();
                assert_eq!(order, (0..n).collect::<Vec<_>>());
            }
        }
    }

    /// A contact that ends leaves no spring behind: two spheres touch while
    /// sliding (the spring stretches), part while still listed, and touch
    /// again without sliding: the new contact has no tangential force, and
    /// while apart no spring is kept for a restart.
    #[test]
    fn spring_ends_with_its_contact() {
        let law = frictional_law(0.5);
        let r = 1e-3;
        let mut p = ParticleStore::default();
        p.push(1, Vec3::zeros(), r, Vec3::zeros(), Vec3::zeros(), 2500.0);
        p.push(
            2,
            Vec3::new(1.9 * r, 0.0, 0.0),
            r,
            Vec3::zeros(),
            Vec3::zeros(),
            2500.0,
        );
        let mut list = PairList::new(0.5 * r);
        let mut grid = CellGrid::default();
        list.rebuild(&mut grid, &p.pos, &p.radius, &p.id);
        assert_eq!(list.pairs.len(), 1);
        let (mut deferred, mut waits) = (Vec::new(), PassWaits::default());
        let mut pass = |p: &mut ParticleStore, list: &mut PairList| {
            let step = PairStep {
                dt: 1e-5,
                gravity: Vec3::zeros(),
                tally: PairTally::Contacts,
                rolling_friction: 0.0,
                uniform: p.uniform_sizes(),
                deferred: &mut deferred,
                walls: None,
                close: &|_: &mut ParticleRun<'_>| 0.0,
                waits: &mut waits,
            };
            pair_forces(list, p, &law, step).0.contacts
        };
        // touching and sliding along y: a tangential force
        p.vel[1] = Vec3::new(0.0, 0.1, 0.0);
        for _ in 0..3 {
            assert_eq!(pass(&mut p, &mut list), 1);
        }
        assert!(p.force[0].y.abs() > 0.0);
        // apart, still listed: no contact, no spring kept
        p.pos[1].x = 2.2 * r;
        assert_eq!(pass(&mut p, &mut list), 0);
        assert!(list.history_by_ids(&p.id).is_empty());
        // together again without sliding: a normal force alone
        p.pos[1].x = 1.9 * r;
        p.vel[1] = Vec3::zeros();
        assert_eq!(pass(&mut p, &mut list), 1);
        assert!(p.force[0].x < 0.0);
        assert_eq!(p.force[0].y, 0.0, "{:?}", p.force[0]);
        assert_eq!(list.builds, 1);
    }

    /// The pass for particles all alike (no radius or mass read from the
    /// arrays, the laws' size terms worked out once a batch) gives the very
    /// forces and torques of the general pass, on a random packing with many
    /// contacts, for both laws.
    #[test]
    fn alike_particles_give_the_same_bits() {
        use crate::contact::laws::hertz_mindlin::{HertzMindlin, HertzMindlinCoeffs};
        use crate::contact::laws::ContactSide;
        let hertz = HertzMindlinCoeffs {
            youngs_modulus: 1e7,
            poissons_ratio: 0.3,
            restitution: 0.7,
            friction: 0.3,
            wall_youngs_modulus: None,
            wall_poissons_ratio: None,
        };
        let hertz =
            HertzMindlin::from_coeffs(&hertz, ContactSide::Pair, "c", &DictSource::unnamed("test"))
                .expect("valid coefficients");
        let laws: [&dyn ContactLaw; 2] = [&frictional_law(0.3), &hertz];
        for law in laws {
            alike_and_general_agree(law);
        }
    }

    /// The check of [`alike_particles_give_the_same_bits`] with `law`.
    fn alike_and_general_agree(law: &dyn ContactLaw) {
        let mut rng = crate::math::SplitMix64::new(11);
        let mut u = |s: Real| s * (2.0 * rng.next_unit() - 1.0);
        let r = 1e-3;
        let mut p = ParticleStore::default();
        for id in 0..3000 {
            let x = Vec3::new(u(0.02), u(0.02), u(0.02));
            let v = Vec3::new(u(0.1), u(0.1), u(0.1));
            p.push(id, x, r, v, Vec3::new(u(10.0), u(10.0), u(10.0)), 2500.0);
        }
        let alike = p.uniform_sizes();
        assert_eq!(alike, Some((r, p.mass[0])));
        let mut results = Vec::new();
        for uniform in [alike, None] {
            let mut p = p.clone();
            let mut list = PairList::new(0.1 * r);
            list.rebuild(&mut CellGrid::default(), &p.pos, &p.radius, &p.id);
            let (mut deferred, mut waits) = (Vec::new(), PassWaits::default());
            let mut contacts = 0;
            for _ in 0..3 {
                let step = PairStep {
                    dt: 1e-5,
                    gravity: Vec3::new(0.0, 0.0, -9.81),
                    tally: PairTally::Contacts,
                    rolling_friction: 0.0,
                    uniform,
                    deferred: &mut deferred,
                    walls: None,
                    close: &|_: &mut ParticleRun<'_>| 0.0,
                    waits: &mut waits,
                };
                contacts = pair_forces(&mut list, &mut p, law, step).0.contacts;
            }
            assert!(contacts > 500, "{contacts} contacts");
            let bits = |v: &[Vec3]| -> Vec<u64> {
                v.iter()
                    .flat_map(|x| x.iter().map(|c| c.to_bits()))
                    .collect()
            };
            let springs: Vec<Vec3> = list.history.iter().map(|s| s.xi).collect();
            results.push((bits(&p.force), bits(&p.torque), bits(&springs)));
        }
        assert!(results[0] == results[1], "{}", law.name());
    }
}
