//! The kernel of one block of the pair pass: the listed pairs screened for
//! contact 64 at a time, the touching ones gathered in batches of the law's
//! lanes, and their forces summed exactly (see [`super::exact_sums`]) onto
//! the block's particles or owed.

use super::*;

/// Which pair a lane of a [`ContactBatch`] holds.
#[derive(Clone, Copy, Debug, Default)]
pub(super) struct HeldPair {
    /// First particle.
    pub(super) a: u32,
    /// Second particle.
    pub(super) b: u32,
    /// Its pair's place in the block's springs.
    pub(super) slot: u32,
}

/// The forces and arms of one block of the pair pass, what it owes other
/// blocks, and its totals.
pub(super) struct BlockSums<'a> {
    /// First particle of the block.
    pub(super) lo: usize,
    /// The blocks of the pass.
    pub(super) blocks: &'a PairBlocks,
    /// The pair forces and the sums of n̂ × f over the contacts (torque
    /// arms) on each particle of the block, exact [N].
    pub(super) sums: &'a mut [ExactSums],
    /// Forces owed to the particles of other blocks, by receiving block.
    pub(super) owed: &'a mut [Vec<DeferredForce>],
    /// Totals of the block.
    pub(super) totals: PairTotals,
}

impl BlockSums<'_> {
    /// Compute the forces of the pairs in `batch` and add them onto both
    /// particles of each (exactly: in any order), then empty the batch; the
    /// springs go back to `springs`. A pair counts in the totals when its
    /// first particle is owned.
    #[inline(always)]
    fn add<
        L: ContactLaw + ?Sized,
        S: Sizes,
        const TALLY: bool,
        const ENERGY: bool,
        const ROLLING: bool,
    >(
        &mut self,
        batch: &mut ContactBatch,
        held: &[HeldPair; LANES],
        springs: &mut BlockSprings<'_>,
        pass: &PairPass<'_, L>,
        sizes: S,
    ) {
        let PairPass {
            store,
            law,
            dt,
            owned,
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
        let (sums, lo) = (&mut *self.sums, self.lo);
        // the sums' unit, the same for every pair when the sizes are alike
        let alike = if S::ALIKE {
            Unit::of_mass(sizes.mass(0)).per_unit
        } else {
            0.0
        };
        let per_unit = |i: usize| {
            if S::ALIKE {
                alike
            } else {
                Unit::of_mass(sizes.mass(i)).per_unit
            }
        };
        // the torques are summed as arms, turned into torques by −r at the
        // end: a rolling torque M enters as −M / r
        let arms = |l: usize, a: usize, b: usize| {
            let arm = batch::get(&batch.arm, l);
            if !ROLLING {
                return (arm, arm);
            }
            let normal = batch::get(&batch.normal, l);
            let m = rolling::torque(
                rolling_friction,
                effective(batch.radius_a[l], batch.radius_b[l]),
                batch::get(&batch.force, l).dot(&normal),
                &normal,
                &(batch::get(&batch.omega_a, l) - batch::get(&batch.omega_b, l)),
                effective(store.inertia[a], store.inertia[b]),
                dt,
            );
            (arm - m / batch.radius_a[l], arm + m / batch.radius_b[l])
        };
        // (the rolling arms' sizes, for the test of the range)
        let mut rolled = [0.0; LANES];
        let (records, pass) = (&mut *springs.records, springs.pass);
        for (l, h) in held[..batch.len].iter().enumerate() {
            let (a, b) = (h.a as usize, h.b as usize);
            records[h.slot as usize] = SpringRecord {
                xi: batch::get(&batch.xi, l),
                touched: pass,
            };
            let force = batch::get(&batch.force, l);
            let (arm_a, arm_b) = arms(l, a, b);
            if ROLLING {
                rolled[l] = (arm_a.abs() + arm_b.abs()).sum();
            }
            // each converted once; the partner's force is its negated words
            let per_a = per_unit(a);
            let force_a = Fixed3::of(&force, per_a);
            let arm_a_words = Fixed3::of(&arm_a, per_a);
            let sum_a = &mut sums[a - lo];
            sum_a.force.add(&force_a);
            sum_a.arm.add(&arm_a_words);
            // (below the block, b - lo wraps round to beyond it)
            let kb = b.wrapping_sub(lo);
            if kb < sums.len() {
                let sum_b = &mut sums[kb];
                if S::ALIKE {
                    sum_b.force.sub(&force_a);
                } else {
                    sum_b.force.sub(&Fixed3::of(&force, per_unit(b)));
                }
                if S::ALIKE && !ROLLING {
                    sum_b.arm.add(&arm_a_words);
                } else {
                    sum_b.arm.add(&Fixed3::of(&arm_b, per_unit(b)));
                }
            } else {
                // (converted where it is received, to the same words)
                self.owed[self.blocks.of(b)].push(DeferredForce {
                    particle: b as u32,
                    force: -force,
                    arm: arm_b,
                });
            }
            if TALLY {
                // (a ghost's pairs are counted by the rank that owns it)
                let counted = a < owned;
                let weight = Real::from(u8::from(counted));
                let overlap_fraction = batch.overlap_fraction[l] * weight;
                let totals = &mut self.totals;
                totals.contacts += usize::from(counted);
                totals.overlap_sum += overlap_fraction;
                totals.overlap_max = totals.overlap_max.max(overlap_fraction);
                if ENERGY {
                    totals.energy += batch.energy[l] * weight;
                }
            }
        }
        // whether a lane's force or arms are out of the range: a test for
        // the batch, of the sums of their components' magnitudes
        let mut beyond = false;
        for (l, rolled) in rolled.iter().enumerate() {
            let mut size = *rolled;
            for c in 0..3 {
                size += batch.force[c][l].abs() + batch.arm[c][l].abs();
            }
            let per_unit = if S::ALIKE {
                alike
            } else {
                Unit::of_mass(batch.mass_a[l].min(batch.mass_b[l])).per_unit
            };
            beyond |= (l < batch.len) & !within_range(size, per_unit);
        }
        if beyond {
            // (rare: the sums of the block's particles of the pairs out of
            // range counted as such; a force owed is tested where received)
            for (l, h) in held[..batch.len].iter().enumerate() {
                let (a, b) = (h.a as usize, h.b as usize);
                let force = batch::get(&batch.force, l);
                let (arm_a, arm_b) = arms(l, a, b);
                let (per_a, per_b) = (per_unit(a), per_unit(b));
                let fits = Fixed3::fits(&force, per_a)
                    && Fixed3::fits(&force, per_b)
                    && Fixed3::fits(&arm_a, per_a)
                    && Fixed3::fits(&arm_b, per_b);
                if !fits {
                    sums[a - lo].poison();
                    if let Some(sum_b) = sums.get_mut(b.wrapping_sub(lo)) {
                        sum_b.poison();
                    }
                }
            }
        }
        batch.len = 0;
    }
}

/// The pair forces onto one block's particles (`sums`, zero before), the
/// pairs of the block starting at `first` in the list, with `springs`, the
/// radii and masses read through `sizes`; a pair of two ghosts is skipped.
///
/// Compiled a second time for processors with AVX2, chosen at run time: the
/// lanes of the batches then go four to an instruction instead of two. The
/// arithmetic is the same (no fused multiply–add), so are the bits.
#[multiversion::multiversion(targets("x86_64+avx+avx2"))]
pub(super) fn pair_block<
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
        owned,
        ghosts_from,
        ..
    } = *pass;
    if springs.records.is_empty() {
        return;
    }
    let pairs = &pairs[first..first + springs.records.len()];
    // the block's first pair whose first particle is a ghost
    let ghosts_from = ghosts_from.saturating_sub(first);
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
        if chunk.end <= ghosts_from {
            touching.screen::<S, false>(store.pos, sizes, start, &pairs[chunk], owned);
        } else {
            touching.screen::<S, true>(store.pos, sizes, start, &pairs[chunk], owned);
        }
        // then whole batches of them, each gathered in a loop of a fixed
        // count: no branch on whether a batch is full
        let mut taken = 0;
        while touching.len - taken >= LANES {
            let slots: [u32; LANES] = std::array::from_fn(|l| touching.slot[taken + l]);
            gather.pairs_into(&slots, &mut batch, &mut held, springs);
            sums.add::<L, S, TALLY, ENERGY, ROLLING>(&mut batch, &held, springs, pass, sizes);
            taken += LANES;
        }
        touching.slot.copy_within(taken..touching.len, 0);
        touching.len -= taken;
    }
    let rest = touching.len;
    gather.pairs_into(&touching.slot[..rest], &mut batch, &mut held, springs);
    sums.add::<L, S, TALLY, ENERGY, ROLLING>(&mut batch, &held, springs, pass, sizes);
}

/// What the gather of touching pairs into a batch reads.
pub(super) struct Gather<'a, S> {
    pub(super) pairs: &'a [[u32; 2]],
    pub(super) pos: &'a [Vec3],
    pub(super) sizes: S,
    pub(super) vel: &'a [Vec3],
    pub(super) omega: &'a [Vec3],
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
pub(super) trait Sizes: Copy {
    /// Whether every particle has the same.
    const ALIKE: bool;
    /// Radius of particle `i` [m].
    fn radius(&self, i: usize) -> Real;
    /// Mass of particle `i` [kg].
    fn mass(&self, i: usize) -> Real;
}

/// Each particle's radius and mass (slices as long as the positions).
#[derive(Clone, Copy)]
pub(super) struct EachParticle<'a> {
    pub(super) radius: &'a [Real],
    pub(super) mass: &'a [Real],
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
pub(super) struct AllAlike {
    pub(super) radius: Real,
    pub(super) mass: Real,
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
pub(super) const SCREEN: usize = 64;

/// Room in the queue: a screen's pairs after fewer than a batch left over.
pub(super) const QUEUED: usize = 128;

const _: () = assert!(SCREEN + LANES <= QUEUED && QUEUED.is_power_of_two());

/// The touching pairs screened and not yet gathered, in list order.
pub(super) struct TouchingQueue {
    /// How many.
    pub(super) len: usize,
    /// Place of each in the block's pairs.
    pub(super) slot: [u32; QUEUED],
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
    /// [`SCREEN`], the first at place `start`), with `GHOSTS` but those of
    /// two ghosts (at `owned` and beyond).
    #[inline(always)]
    fn screen<S: Sizes, const GHOSTS: bool>(
        &mut self,
        pos: &[Vec3],
        sizes: S,
        start: usize,
        pairs: &[[u32; 2]],
        owned: usize,
    ) {
        let mut len = self.len;
        for (k, pair) in pairs.iter().enumerate() {
            let (a, b) = (pair[0] as usize, pair[1] as usize);
            let reach = sizes.radius(a) + sizes.radius(b);
            let dist2 = (pos[a] - pos[b]).norm_squared();
            let touching = dist2 < reach * reach && dist2 != 0.0;
            let touching = touching && (!GHOSTS || a.min(b) < owned);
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
pub(super) struct BlockSprings<'a> {
    /// Tangential spring of each pair [m] and the last pass it touched in.
    pub(super) records: &'a mut [SpringRecord],
    /// This pass: a pair that touched in the pass before carries its spring.
    pub(super) pass: u32,
}
