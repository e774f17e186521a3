//! The engine's integration tests: whole scenes built in Rust, each checked
//! against an analytical or published answer. One test binary for all of
//! them (a module each), so the optimized build links once, not once a file.

mod common;

mod analytic_energy;
mod chung_ooi;
mod decomposed;
mod determinism;
mod gas_coupling;
mod initial_input;
mod restart_and_removal;
mod rigid_walls;
mod rolling_resistance;
mod time_step;
