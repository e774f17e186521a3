//! `dem-lockstep`: how well this machine runs two threads in lock step, on
//! data of their own or handed between them: the reference for the thread
//! scaling in the peers' benchmark.
//!
//! A run is PHASES phases of a fixed piece of work, done on one thread (all
//! of it), then on two (half each) that wait for each other at the end of
//! every phase, as the engine's threads do at the end of each pass. While
//! one waits it yields its core, as rayon's threads do (no `pause` loop: on
//! the project's virtual machines, rayon patched to spin on `pause` made the
//! engine's two-thread runs 2.7 times slower). The work is either
//! - `arithmetic`: eight independent multiply–add chains held in registers,
//!   sized to last about PHASE_SECONDS a phase on one thread: bound by the
//!   latency of each multiply and add, it leaves most of the core's
//!   arithmetic units idle; or
//! - `throughput`: the same with 48 chains, as many as keep the core's
//!   multiply and add units busy: bound by what the core can issue, as the
//!   engine's contact batches are, so it slows when another thread shares
//!   the physical core (on a shared host, the core's other hyperthread may
//!   run another guest); or
//! - `streaming`: passes over an array of BYTES (each thread its own half),
//!   every element scaled and shifted, as many a phase as last about
//!   PHASE_SECONDS on one thread: the memory traffic of passes over the
//!   particles; or
//! - `shared-streaming`: the same, but in each phase a thread takes the half
//!   the other thread worked on in the phase before, so that every line it
//!   reads was last written by the other core (as the particles a block
//!   reads were closed by the other thread when the blocks change hands).
//!
//! The engine's step mixes these kinds (its contact batches keep the core's
//! units busy, its gathers and passes over the particles stream memory, its
//! blocks read particles the other thread closed), so the ratios printed are
//! what this machine allows each kind of its work at that moment.
//!
//! usage: dem-lockstep arithmetic|throughput|streaming|shared-streaming [--phases 500]
//!                     [--phase-seconds 9.5e-4] [--bytes 6e6]

use std::hint::black_box;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::{Mutex, PoisonError};
use std::time::{Duration, Instant};

/// The work of a run.
#[derive(Clone, Copy)]
enum Work {
    /// Multiply–add chains, this many rounds a phase in all; with `wide`,
    /// [`WIDE`] chains instead of [`NARROW`].
    Arithmetic { rounds: u64, wide: bool },
    /// This many passes a phase over an array of `values` values in all;
    /// with `swap`, the threads take each other's half every phase.
    Streaming {
        values: usize,
        passes: usize,
        swap: bool,
    },
}

/// Chains of the latency-bound arithmetic.
const NARROW: usize = 8;

/// Chains of the throughput-bound arithmetic: with two multiply and two add
/// units of four lanes and a few cycles' latency each, a core needs a few
/// dozen independent values in flight to keep them busy.
const WIDE: usize = 48;

/// `rounds` rounds of `CHAINS` independent chains x ← a x + b.
fn chains<const CHAINS: usize>(rounds: u64) -> f64 {
    let mut x: [f64; CHAINS] = std::array::from_fn(|i| 1.0 + 0.01 * i as f64);
    let (a, b) = (black_box(0.999_999_9), black_box(1e-7));
    for _ in 0..rounds {
        for v in &mut x {
            *v = *v * a + b;
        }
    }
    x.iter().sum()
}

/// `rounds` rounds of the wide or the narrow chains.
fn arithmetic(wide: bool, rounds: u64) -> f64 {
    if wide {
        chains::<WIDE>(rounds)
    } else {
        chains::<NARROW>(rounds)
    }
}

/// `passes` passes over `values`, each value scaled and shifted.
fn stream(values: &mut [f64], passes: usize) {
    for _ in 0..passes {
        let (a, b) = (black_box(0.999_999_9), black_box(1e-9));
        for v in values.iter_mut() {
            *v = *v * a + b;
        }
        black_box(&mut *values);
    }
}

/// The time of `phases` phases on one thread, all of the work.
fn one_thread(work: Work, phases: usize, data: &mut [f64]) -> Duration {
    let start = Instant::now();
    for _ in 0..phases {
        match work {
            Work::Arithmetic { rounds, wide } => {
                black_box(arithmetic(wide, rounds));
            }
            Work::Streaming { passes, .. } => stream(data, passes),
        }
    }
    start.elapsed()
}

/// The time of `phases` phases on two threads, half of the work each, the
/// two meeting at the end of every phase.
fn two_threads(work: Work, phases: usize, data: &mut [f64]) -> Duration {
    let arrived = AtomicUsize::new(0);
    let half = data.len() / 2;
    let (first, second) = data.split_at_mut(half);
    // (each phase's halves are taken by one thread each: never contended)
    let halves = [Mutex::new(first), Mutex::new(second)];
    let start = Instant::now();
    std::thread::scope(|s| {
        for me in 0..2 {
            let (arrived, halves) = (&arrived, &halves);
            s.spawn(move || {
                for phase in 0..phases {
                    match work {
                        Work::Arithmetic { rounds, wide } => {
                            black_box(arithmetic(wide, rounds / 2));
                        }
                        Work::Streaming { passes, swap, .. } => {
                            let h = if swap { (me + phase) % 2 } else { me };
                            let mut part = halves[h].lock().unwrap_or_else(PoisonError::into_inner);
                            stream(&mut part, passes);
                        }
                    }
                    arrived.fetch_add(1, Ordering::AcqRel);
                    while arrived.load(Ordering::Acquire) < 2 * (phase + 1) {
                        std::thread::yield_now();
                    }
                }
            });
        }
    });
    start.elapsed()
}

fn main() {
    if let Err(e) = run() {
        eprintln!("dem-lockstep: {e}");
        std::process::exit(1);
    }
}

fn run() -> Result<(), String> {
    let args: Vec<String> = std::env::args().collect();
    let usage =
        "usage: dem-lockstep arithmetic|throughput|streaming|shared-streaming [--phases 500] \
                 [--phase-seconds 9.5e-4] [--bytes 6e6]";
    let kind = args.get(1).ok_or(usage)?.as_str();
    let opt = |name: &str, default: f64| -> Result<f64, String> {
        match args.iter().position(|a| a == name) {
            None => Ok(default),
            Some(i) => args
                .get(i + 1)
                .and_then(|v| v.parse::<f64>().ok())
                .filter(|v| *v > 0.0 && v.is_finite())
                .ok_or(format!("{name} needs a positive number; {usage}")),
        }
    };
    let phases = opt("--phases", 500.0)?.round() as usize;
    if phases == 0 {
        return Err(format!("--phases needs at least 1; {usage}"));
    }
    let phase_seconds = opt("--phase-seconds", 9.5e-4)?;
    let bytes = opt("--bytes", 6e6)?;
    let (work, mut data) = match kind {
        "arithmetic" | "throughput" => {
            // the rounds that last about a phase, from a run of a known count
            let wide = kind == "throughput";
            let probe = if wide { 40_000 } else { 200_000 };
            let start = Instant::now();
            black_box(arithmetic(wide, probe));
            let per_round = start.elapsed().as_secs_f64() / probe as f64;
            let rounds = (phase_seconds / per_round).max(2.0) as u64;
            (Work::Arithmetic { rounds, wide }, Vec::new())
        }
        "streaming" | "shared-streaming" => {
            let values = ((bytes / 8.0) as usize).max(2);
            // every page touched before the timing, and the passes that
            // last about a phase timed on it
            let mut data = vec![1.0; values];
            let start = Instant::now();
            stream(&mut data, 20);
            let per_pass = start.elapsed().as_secs_f64() / 20.0;
            let passes = (phase_seconds / per_pass).round().max(1.0) as usize;
            let swap = kind == "shared-streaming";
            (
                Work::Streaming {
                    values,
                    passes,
                    swap,
                },
                data,
            )
        }
        _ => return Err(format!("unknown work '{kind}'; {usage}")),
    };
    let one = one_thread(work, phases, &mut data).as_secs_f64();
    let two = two_threads(work, phases, &mut data).as_secs_f64();
    let size = match work {
        Work::Arithmetic { rounds, .. } => format!("rounds_a_phase {rounds}"),
        Work::Streaming { values, passes, .. } => {
            format!("bytes {} passes_a_phase {passes}", 8 * values)
        }
    };
    println!(
        "lockstep {kind} phases {phases} {size} one_thread_seconds {one:.4} \
         two_threads_seconds {two:.4} ratio {:.3}",
        one / two
    );
    Ok(())
}
