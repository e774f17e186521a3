//! The pair pass: the listed pairs summed in fixed blocks of particles, the
//! forces one block owes another's particles added block by block, each
//! block closed (its exact sums turned into forces and torques, gravity,
//! wall and gas forces, the kicks and the drift).

use super::*;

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
pub(super) struct PairStore<'a> {
    pub(super) pos: &'a [Vec3],
    pub(super) vel: &'a [Vec3],
    pub(super) omega: &'a [Vec3],
    pub(super) mass: &'a [Real],
    pub(super) inertia: &'a [Real],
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
/// receiving block, each list in the order owed, and the block's own exact
/// sums (see [`exact_sums`](super::exact_sums)); kept from step to step so
/// that no step allocates.
#[derive(Clone, Debug, Default)]
pub struct OwedForces {
    /// The forces owed to the particles of each block.
    pub(super) to_block: Vec<Vec<DeferredForce>>,
    /// The pair forces and torque arms on each particle of the block: zero
    /// between passes (the closing of the block takes them).
    pub(super) sums: Vec<ExactSums>,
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
    /// Particles owned: those at index `owned` and beyond are ghosts,
    /// copies of another rank's particles near this one's. A pair of two
    /// ghosts is skipped; a pair counts in the totals (contacts, overlaps,
    /// energy) when its first particle (the lower id) is owned.
    pub owned: usize,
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

/// Every listed pair's contact force and torque onto the particles plus
/// gravity, and the wall pass (`step.walls`) beside them, then each block
/// of particles closed by `step.close` after its wall forces are added,
/// while its data is still in its core's cache. Returns the pass's totals
/// and the largest of what the closing returned.
///
/// Particles are split in the list's blocks of consecutive indices (see
/// [`PairBlocks`]); pairs are sorted by their first particle, so each block
/// owns a contiguous run of pairs. In the first round the blocks run in
/// parallel and add each force onto both particles when both are theirs; a
/// force owed to another block's particle is deferred. The pair forces
/// and arms are summed exactly, in integers (see
/// [`exact_sums`](super::exact_sums)): the same bits for any order of the
/// particles and any cuts of the blocks. The wall pass's chunks are the
/// round's last tasks, taken by the threads that finish their blocks first
/// (a parallel wall pass of its own, before this one, would make the
/// threads wait for each other once more). In the second round each block
/// receives the forces deferred to it, its sums become forces and torque
/// arms, gravity is added, and the block is closed. The other additions
/// happen in the same order for any number of threads.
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
pub(super) fn pair_forces_with<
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
        owned,
        rolling_friction,
        uniform,
        deferred,
        mut walls,
        close,
        waits,
        ..
    } = step;
    let n = p.len();
    let list = list.begin_pass();
    // before the first build there are no runs (and no pairs)
    let listed = list.run_start.len() == n + 1 && list.blocks.covers(n);
    debug_assert!(listed || list.pairs.is_empty());
    let equal_blocks;
    let blocks = if listed {
        list.blocks
    } else {
        equal_blocks = PairBlocks::equal(n);
        &equal_blocks
    };
    let n_blocks = blocks.len();
    deferred.resize_with(n_blocks, OwedForces::default);
    let run_start = if listed { list.run_start } else { &[] };
    // what the pass reads, beside the forces and torques it writes
    let store = PairStore {
        pos: &p.pos,
        vel: &p.vel,
        omega: &p.omega,
        mass: &p.mass,
        inertia: &p.inertia,
    };
    let springs = BlockSprings {
        records: list.history,
        pass: list.pass,
    };
    let tasks = block_tasks(blocks, run_start, springs, deferred);
    // the pairs whose first particle is a ghost come last
    let owned = owned.min(n);
    let ghosts_from = run_start.get(owned).map_or(0, |&r| r as usize);
    let pass = PairPass {
        pairs: list.pairs,
        store: &store,
        law,
        dt,
        owned,
        ghosts_from,
        rolling_friction,
    };
    let sizes = Sizes::of(uniform, &p.radius[..n], &p.mass[..n]);
    let pair_block = |blk: usize| {
        let mut guard = tasks[blk].lock().unwrap_or_else(PoisonError::into_inner);
        run_block::<L, TALLY, ENERGY, ROLLING>(&pass, sizes, blocks, blk, &mut guard);
    };
    // the first round: every block's pairs, then the wall pass in chunks
    // of the particles near walls, its contacts found with the springs of
    // the last pass (see `take_tasks`)
    let first_round = Instant::now();
    let around = ParticlesAround {
        store: &store,
        radius: &p.radius,
        stored: &p.wall_springs,
    };
    let busy = blocks_then_walls(n_blocks, &pair_block, walls.as_mut(), &around, dt);
    waits.first_round += waiting(first_round.elapsed(), busy);
    let totals = PairTotals::of_blocks(tasks);
    let walls = walls.as_ref().map(|job| (&*job.out, job.candidates));
    let closing = Closing {
        blocks,
        reference: list.reference,
        gravity,
        walls,
        close,
    };
    let moved = close_blocks(p, &closing, deferred, waits);
    (totals, moved)
}

impl PairTotals {
    /// The totals of the blocks' tasks, summed in block order.
    fn of_blocks(tasks: Vec<Mutex<BlockTask<'_>>>) -> Self {
        tasks
            .into_iter()
            .map(|task| {
                task.into_inner()
                    .unwrap_or_else(PoisonError::into_inner)
                    .totals
            })
            .fold(Self::default(), Self::add)
    }

    /// The totals of two parts of the pass.
    fn add(self, b: Self) -> Self {
        Self {
            contacts: self.contacts + b.contacts,
            overlap_sum: self.overlap_sum + b.overlap_sum,
            overlap_max: self.overlap_max.max(b.overlap_max),
            energy: self.energy + b.energy,
        }
    }
}

/// One task a block of particles: its pairs' springs (the runs of its
/// particles, contiguous), and its sums and what it owes the other blocks.
/// `run_start` is empty before the first build (no pairs).
fn block_tasks<'a>(
    blocks: &PairBlocks,
    run_start: &[u32],
    springs: BlockSprings<'a>,
    deferred: &'a mut [OwedForces],
) -> Vec<Mutex<BlockTask<'a>>> {
    let run_of = |a: usize| run_start.get(a).map_or(0, |&r| r as usize);
    let BlockSprings { records, pass } = springs;
    let mut runs = Vec::with_capacity(blocks.len());
    let mut rest = records;
    for blk in 0..blocks.len() {
        let range = blocks.range(blk);
        let (first, end) = (run_of(range.start), run_of(range.end));
        let (records, tail) = std::mem::take(&mut rest).split_at_mut(end - first);
        runs.push((first, BlockSprings { records, pass }));
        rest = tail;
    }
    runs.into_iter()
        .zip(deferred.iter_mut())
        .map(|((first, springs), owed)| {
            Mutex::new(BlockTask {
                first,
                springs,
                owed,
                totals: PairTotals::default(),
            })
        })
        .collect()
}

/// The sizes of the particles, as the pair kernel reads them.
#[derive(Clone, Copy)]
enum Sizes<'a> {
    /// All alike: the kernel reads no array.
    Alike(AllAlike),
    /// Each particle its own.
    Each(EachParticle<'a>),
}

impl<'a> Sizes<'a> {
    /// All alike when `uniform` gives their radius and mass, else each's own.
    fn of(uniform: Option<(Real, Real)>, radius: &'a [Real], mass: &'a [Real]) -> Self {
        match uniform {
            Some((radius, mass)) => Sizes::Alike(AllAlike { radius, mass }),
            None => Sizes::Each(EachParticle { radius, mass }),
        }
    }
}

/// The pairs of block `blk` summed into its task.
fn run_block<L: ContactLaw + ?Sized, const TALLY: bool, const ENERGY: bool, const ROLLING: bool>(
    pass: &PairPass<'_, L>,
    sizes: Sizes<'_>,
    blocks: &PairBlocks,
    blk: usize,
    task: &mut BlockTask<'_>,
) {
    task.owed.clear(blocks.len());
    let range = blocks.range(blk);
    let OwedForces { to_block, sums } = &mut *task.owed;
    // (the closing of the last pass left them zero)
    sums.resize(range.len(), ExactSums::ZERO);
    let mut sums = BlockSums {
        lo: range.start,
        blocks,
        sums,
        owed: to_block,
        totals: PairTotals::default(),
    };
    match sizes {
        Sizes::Alike(alike) => pair_block::<L, AllAlike, TALLY, ENERGY, ROLLING>(
            pass,
            alike,
            &mut sums,
            task.first,
            &mut task.springs,
        ),
        Sizes::Each(each) => pair_block::<L, EachParticle<'_>, TALLY, ENERGY, ROLLING>(
            pass,
            each,
            &mut sums,
            task.first,
            &mut task.springs,
        ),
    }
    task.totals = sums.totals;
}

/// What the wall pass reads of the particles beside the pair store.
struct ParticlesAround<'a> {
    store: &'a PairStore<'a>,
    radius: &'a [Real],
    stored: &'a WallSprings,
}

/// The first round: the blocks' pairs (`pair_block`), then the wall pass's
/// chunks as the round's last tasks. Returns the threads' busy time.
fn blocks_then_walls(
    n_blocks: usize,
    pair_block: &(dyn Fn(usize) + Sync),
    walls: Option<&mut WallJob<'_>>,
    around: &ParticlesAround<'_>,
    dt: Real,
) -> Duration {
    let order = block_order(n_blocks, rayon::current_num_threads());
    let Some(job) = walls else {
        return take_tasks(n_blocks, n_blocks, |t| pair_block(order[t])).busy;
    };
    let (chunks, last_parts) = job.out.open_pass(job.candidates.active.len());
    let store = around.store;
    let inputs = WallInputs {
        pos: store.pos,
        vel: store.vel,
        omega: store.omega,
        radius: around.radius,
        mass: store.mass,
        inertia: store.inertia,
        last_parts,
        stored: around.stored,
        detect: job.detect,
        motions: job.motions,
        candidates: job.candidates,
        dt,
        with_energy: job.with_energy,
        rolling_friction: job.rolling_friction,
    };
    let wall_law = job.law;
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
    job.out.close_pass(times.timed);
    times.busy
}

/// What the closing of the blocks reads beside the particles.
pub(super) struct Closing<'a> {
    /// The blocks of the pass.
    pub(super) blocks: &'a PairBlocks,
    /// Centres when the pair list was built [m] (none before a build).
    pub(super) reference: Option<&'a [Vec3]>,
    /// Gravity [m/s²].
    pub(super) gravity: Vec3,
    /// The wall pass's output and its particles (none: no walls).
    pub(super) walls: Option<(&'a WallOutput, &'a WallCandidates)>,
    /// What closes each block, after its wall forces are added.
    pub(super) close: CloseRun<'a>,
}

/// The second round: the forces owed, block by block in parallel, each from
/// every block's list for it, added to its exact sums; then the sums become
/// forces and torques, gravity and the wall forces are added, and the block
/// is closed. Returns the largest of what the closing returned.
fn close_blocks(
    p: &mut ParticleStore,
    closing: &Closing<'_>,
    deferred: &mut [OwedForces],
    waits: &mut PassWaits,
) -> Real {
    let blocks = closing.blocks;
    let lengths = (0..blocks.len()).map(|blk| blocks.range(blk).len());
    let start_closing = Instant::now();
    let busy = AtomicU64::new(0);
    // each block's sums to write, every block's owed forces to read
    let (sums, owed): (Vec<_>, Vec<_>) = deferred
        .iter_mut()
        .map(|o| (&mut o.sums[..], &o.to_block[..]))
        .unzip();
    // (the masses lent out of the store while its runs are borrowed: a run
    // has none, and nothing else reads them meanwhile)
    let mass = std::mem::take(&mut p.mass);
    let moved = p
        .runs_mut(lengths, closing.reference)
        .into_par_iter()
        .zip(sums)
        .enumerate()
        .map(|(blk, (run, sums))| {
            let start = Instant::now();
            let (lo, n) = (run.lo, run.len());
            let (sums, mass) = (&mut sums[..n], &mass[lo..lo + n]);
            for owed in &owed {
                for d in &owed[blk] {
                    let k = d.particle as usize - lo;
                    sums[k].add_owed(&d.force, &d.arm, Unit::of_mass(mass[k]).per_unit);
                }
            }
            busy.fetch_add(start.elapsed().as_nanos() as u64, Ordering::Relaxed);
            let block = ClosedRun { run, sums, mass };
            close_in_pieces(block, closing, &busy)
        })
        .reduce(|| 0.0, Real::max);
    p.mass = mass;
    let busy = Duration::from_nanos(busy.into_inner());
    waits.closing += waiting(start_closing.elapsed(), busy);
    moved
}

/// A run of particles to close, with their exact sums and masses.
pub(super) struct ClosedRun<'a, 'r> {
    pub(super) run: ParticleRun<'r>,
    pub(super) sums: &'a mut [ExactSums],
    pub(super) mass: &'a [Real],
}

impl ClosedRun<'_, '_> {
    /// The first `mid` particles and the rest.
    fn split_at(self, mid: usize) -> (Self, Self) {
        let (run, run_tail) = self.run.split_at(mid);
        let (sums, sums_tail) = self.sums.split_at_mut(mid);
        let (mass, mass_tail) = self.mass.split_at(mid);
        (
            Self { run, sums, mass },
            Self {
                run: run_tail,
                sums: sums_tail,
                mass: mass_tail,
            },
        )
    }
}

/// Most particles closed in one task. The blocks are cut for equal pair
/// work, not equal numbers of particles (at the free surface of a bed a
/// block may hold twice the particles of another), and the closing's work
/// goes with the particles: each block's is shared out in pieces.
pub(super) const CLOSE_PIECE: usize = 1024;

/// The run's exact sums turned into forces plus gravity and into the
/// torques of its sums of n̂ × f, its wall forces added (from the wall
/// pass's sums), then the run closed by `close`, in parallel halves down
/// to [`CLOSE_PIECE`] particles; returns the largest of what `close`
/// returned. Each particle's closing is its own: the same bits for any
/// pieces. The pieces' time is added to `busy` [ns] (a piece's, not a
/// split's, which may wait for its other half).
pub(super) fn close_in_pieces(
    block: ClosedRun<'_, '_>,
    closing: &Closing<'_>,
    busy: &AtomicU64,
) -> Real {
    if block.run.len() > CLOSE_PIECE {
        let half = block.run.len() / 2;
        let (head, tail) = block.split_at(half);
        let (a, b) = rayon::join(
            || close_in_pieces(head, closing, busy),
            || close_in_pieces(tail, closing, busy),
        );
        return a.max(b);
    }
    let start = Instant::now();
    let ClosedRun {
        mut run,
        sums,
        mass,
    } = block;
    sums_into_forces(
        sums,
        mass,
        run.radius,
        run.force,
        run.torque,
        closing.gravity,
    );
    if let Some((out, candidates)) = closing.walls {
        out.add_onto(candidates, &mut run);
    }
    let moved = (closing.close)(&mut run);
    busy.fetch_add(start.elapsed().as_nanos() as u64, Ordering::Relaxed);
    moved
}

/// The forces [N] of particles of masses `mass` [kg] from their exact
/// sums plus gravity [m/s²] (in that order; the walls and the gas come
/// next), and their torques [N m] from their sums of arms and radii [m];
/// the sums left zero for the next pass. Compiled a second time for
/// processors with AVX2, chosen at run time (the same arithmetic).
#[multiversion::multiversion(targets("x86_64+avx+avx2"))]
fn sums_into_forces(
    sums: &mut [ExactSums],
    mass: &[Real],
    radius: &[Real],
    force: &mut [Vec3],
    torque: &mut [Vec3],
    gravity: Vec3,
) {
    // (slices of one length: one bounds check serves them all)
    let n = sums.len();
    let (mass, radius) = (&mass[..n], &radius[..n]);
    let (force, torque) = (&mut force[..n], &mut torque[..n]);
    for k in 0..n {
        let (f, arm) = sums[k].take_vectors(Unit::of_mass(mass[k]).unit);
        force[k] = f + gravity * mass[k];
        torque[k] = arm * -radius[k];
    }
}

/// What every block of the pair pass reads.
pub(super) struct PairPass<'a, L: ?Sized> {
    pub(super) pairs: &'a [[u32; 2]],
    pub(super) store: &'a PairStore<'a>,
    pub(super) law: &'a L,
    pub(super) dt: Real,
    /// Particles owned (the rest are ghosts).
    pub(super) owned: usize,
    /// The first pair of a ghost (pairs sorted by their first particle).
    pub(super) ghosts_from: usize,
    pub(super) rolling_friction: Real,
}

impl<L: ?Sized> Clone for PairPass<'_, L> {
    fn clone(&self) -> Self {
        *self
    }
}

impl<L: ?Sized> Copy for PairPass<'_, L> {}
