//! The force passes of one DEM step: pairs (with their sum onto particles), walls.
//!
//! Every pass is parallel (rayon) and gives bitwise the same result for any
//! number of threads: pairs are summed in fixed blocks of particles (see
//! [`pair_forces`]), each particle's wall contacts are its own, and totals
//! (contact counts, energies, wall loads) are summed in a fixed order. The
//! pair forces on each particle are summed exactly, in integers (see
//! [`exact_sums`]), so that they are also the same for any order of the
//! particles: a shuffled input, or a rank's own particles with its ghosts.

use crate::contact::batch::{self, ContactBatch, LANES};
use crate::contact::{effective, rolling, ContactLaw};
use crate::math::{Real, Vec3};
use crate::neighbour::pair_list::SpringRecord;
use crate::neighbour::{PairBlocks, PairList};
use crate::particles::{ParticleRun, ParticleStore, WallSprings};
use crate::wall::{ContactPlane, WallContact, WallMotion};
use rayon::prelude::*;
use std::sync::atomic::{AtomicU64, AtomicUsize, Ordering};
use std::sync::{Mutex, PoisonError};
use std::time::{Duration, Instant};

mod exact_sums;
mod pair_block;
mod pair_pass;
mod tasks;
#[cfg(test)]
mod tests;
mod wall_pass;

pub use pair_pass::{
    pair_forces, DeferredForce, OwedForces, PairStep, PairTally, PairTotals, PassWaits,
};
pub use wall_pass::{
    wall_chunk, WallCandidates, WallInputs, WallJob, WallOutput, WallPart, WallSum,
};
// (each part reaches the others' items through `use super::*`)

/// The force passes of a step with one contact law. Every law has them, so a
/// scene holds its laws as `Box<dyn LawPasses>`: one dynamic call per pair
/// pass and per wall chunk, while inside the pass the law's per-contact force
/// calls are static and inlined (the pass is compiled for each law's type).
pub trait LawPasses: ContactLaw {
    /// The pair pass of a step, each block of particles closed by
    /// `step.close` (see [`pair_forces`]).
    fn pair_pass(
        &self,
        list: &mut PairList,
        p: &mut ParticleStore,
        step: PairStep<'_>,
    ) -> (PairTotals, Real);

    /// One chunk of the wall pass of a step (see [`wall_chunk`]); the pair
    /// pass runs the chunks beside its blocks.
    fn wall_chunk(
        &self,
        inputs: &WallInputs<'_>,
        chunk: usize,
        sums: &mut [WallSum],
        part: &mut WallPart,
    );
}

impl<L: ContactLaw> LawPasses for L {
    fn pair_pass(
        &self,
        list: &mut PairList,
        p: &mut ParticleStore,
        step: PairStep<'_>,
    ) -> (PairTotals, Real) {
        pair_forces(list, p, self, step)
    }

    fn wall_chunk(
        &self,
        inputs: &WallInputs<'_>,
        chunk: usize,
        sums: &mut [WallSum],
        part: &mut WallPart,
    ) {
        wall_chunk(self, inputs, chunk, sums, part)
    }
}
use exact_sums::*;
use pair_block::*;
use pair_pass::*;
use tasks::*;
