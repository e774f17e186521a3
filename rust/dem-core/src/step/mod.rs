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

mod pair_block;
mod pair_pass;
mod tasks;
#[cfg(test)]
mod tests;
mod wall_pass;

pub use pair_pass::{
    pair_forces, CloseRun, DeferredForce, OwedForces, PairStep, PairTally, PairTotals, PassWaits,
};
pub use wall_pass::{
    wall_chunk, WallCandidates, WallContactOutput, WallDetector, WallInputs, WallJob, WallOutput,
    WallPart, WallSum,
};
// (each part reaches the others' items through `use super::*`)
use pair_block::*;
use pair_pass::*;
use tasks::*;
