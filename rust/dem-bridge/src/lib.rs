//! The cxx bridge between the DEM engine and the OpenFOAM solver.
//!
//! Only this crate knows both worlds. Data crosses as flat arrays, once per
//! coupling step: vectors as `x0 y0 z0 x1 ...` slices of f64, ids as i64.
//! Every fallible call returns `Result`, which reaches C++ as `rust::Error`
//! (the solver turns it into a FatalError); nothing here panics.
#![allow(unsafe_code)] // the code cxx generates; no hand-written unsafe below

use dem_core::math::{as_flat, vec_at};
use dem_core::GasProperties;
use dem_core::Origin;
use dem_core::Scene;
use dem_core::{PairSpring, WallSpring};
use std::path::Path;

mod decomposed;

#[cxx::bridge(namespace = "dem")]
pub(crate) mod ffi {
    /// Run time of the DEM passes so far, and the steps they took.
    struct PassTimes {
        /// Neighbour-list builds [s].
        neighbour_s: f64,
        /// The pair pass, with the kicks [s].
        pairs_s: f64,
        /// The wall pass [s].
        walls_s: f64,
        /// The step totals [s].
        totals_s: f64,
        /// The DEM threads' time waiting for each other in the pair pass,
        /// summed over the threads [s].
        waiting_s: f64,
        /// DEM threads.
        threads: u32,
        /// DEM steps taken so far.
        steps: u64,
        /// Neighbour-list builds among them.
        builds: u64,
    }

    /// Traffic of a rank's ghosts since the last read.
    struct HaloTraffic {
        /// Ghosts held at the last step.
        ghosts: u64,
        /// Messages sent.
        messages: u64,
        /// Bytes sent.
        bytes: u64,
        /// DEM steps counted.
        steps: u64,
    }

    unsafe extern "C++" {
        include!("demTransport.H");

        /// The solver's reach to the other ranks (Pstream), see demTransport.H.
        type Transport;
        fn my_rank(self: &Transport) -> usize;
        fn n_ranks(self: &Transport) -> usize;
        fn min_over_ranks(self: Pin<&mut Transport>, local: f64) -> f64;
        fn max_over_ranks(self: Pin<&mut Transport>, local: f64) -> f64;
        fn exchange(
            self: Pin<&mut Transport>,
            send: &[f64],
            send_counts: &[usize],
            recv: &mut Vec<f64>,
            recv_counts: &mut Vec<usize>,
        );
        fn exchange_sized(
            self: Pin<&mut Transport>,
            send: &[f64],
            send_counts: &[usize],
            recv_counts: &[usize],
            recv: &mut Vec<f64>,
        );
    }

    extern "Rust" {
        /// The DEM engine of one rank: owns the particles and walls.
        type Engine;

        /// Engine from the scene dictionary: `dict_file` is its case-relative
        /// name (for messages), `settings_json` its tree, `entry_lines_json`
        /// a map from dotted entry path to line.
        fn new_engine(
            dict_file: &str,
            settings_json: &str,
            entry_lines_json: &str,
        ) -> Result<Box<Engine>>;

        /// Add a wall patch: points [m] as xyz, faces as CSR offsets into point labels.
        fn add_wall_patch(
            self: &mut Engine,
            name: &str,
            points_m: &[f64],
            face_offsets: &[i32],
            face_points: &[i32],
        ) -> Result<()>;
        /// Gravitational acceleration [m/s^2] as xyz.
        fn set_gravity(self: &mut Engine, g_m_per_s2: &[f64]) -> Result<()>;
        /// Create the initial particles of the dictionary's injectors; returns how many.
        fn inject(self: &mut Engine, case_dir: &str) -> Result<usize>;
        /// Add particles of a restart (cloud read at the start time).
        fn add_particles(
            self: &mut Engine,
            ids: &[i64],
            positions_m: &[f64],
            diameters_m: &[f64],
            velocities_m_per_s: &[f64],
            angular_velocities_rad_per_s: &[f64],
        ) -> Result<()>;
        /// Check the initial state and fix the DEM time step.
        fn finalise(self: &mut Engine) -> Result<()>;
        /// Advance by `duration_s` in DEM sub-steps.
        fn evolve(self: &mut Engine, duration_s: f64) -> Result<()>;

        /// `finalise` and `evolve` for one rank of a decomposed run: the
        /// ghosts go through `transport` (called on this thread only).
        fn finalise_decomposed(self: &mut Engine, transport: Pin<&mut Transport>) -> Result<()>;
        fn evolve_decomposed(
            self: &mut Engine,
            duration_s: f64,
            transport: Pin<&mut Transport>,
        ) -> Result<()>;
        /// The particles of `ids` with their springs, packed for another rank.
        fn pack_particles(self: &Engine, ids: &[i64]) -> Vec<f64>;
        /// Add the particles of packed `records` whose ids are in `wanted`;
        /// returns the ids added.
        fn unpack_particles(self: &mut Engine, records: &[f64], wanted: &[i64]) -> Vec<i64>;
        /// Take out the particles of `ids`, handed to other ranks (no removal
        /// from the run); returns how many.
        fn hand_over_particles(self: &mut Engine, ids: &[i64]) -> usize;
        /// The ghosts' traffic since the last call.
        fn take_halo_traffic(self: &mut Engine) -> HaloTraffic;
        /// Remove particles by global id; returns how many were removed.
        fn remove_particles(self: &mut Engine, ids: &[i64]) -> usize;

        fn particle_count(self: &Engine) -> usize;
        fn ids(self: &Engine) -> &[i64];
        fn positions_m(self: &Engine) -> &[f64];
        fn velocities_m_per_s(self: &Engine) -> &[f64];
        fn angular_velocities_rad_per_s(self: &Engine) -> &[f64];
        fn diameters_m(self: &Engine) -> Vec<f64>;
        /// Where the initial particle at `index` was defined, for messages.
        fn particle_origin(self: &Engine, index: usize) -> String;
        /// Force [N] and moment about the origin [N m] per wall patch (6 each),
        /// averaged over the last evolve, in the order patches were added.
        fn wall_patch_loads(self: &Engine) -> &[f64];
        /// Translational plus rotational kinetic energy [J].
        fn kinetic_energy_j(self: &Engine) -> f64;
        fn dem_time_step_s(self: &Engine) -> f64;
        fn steps_last_evolve(self: &Engine) -> usize;
        fn pair_contacts(self: &Engine) -> usize;
        fn wall_contacts(self: &Engine) -> usize;
        fn max_overlap_fraction(self: &Engine) -> f64;
        /// Active models and settings, for the log.
        fn summary(self: &Engine) -> String;

        /// Tangential springs of the contacts, for restart files: pairs as
        /// id pairs (2 per contact) and springs [m] (3 per contact), walls as
        /// particle ids, contact normals (3) and springs [m] (3).
        fn history_pair_ids(self: &Engine) -> Vec<i64>;
        fn history_pair_springs_m(self: &Engine) -> Vec<f64>;
        fn history_wall_ids(self: &Engine) -> Vec<i64>;
        fn history_wall_normals(self: &Engine) -> Vec<f64>;
        fn history_wall_springs_m(self: &Engine) -> Vec<f64>;
        /// Restore the springs of a restart (after add_particles, before
        /// finalise); with `only_own`, the springs of particles this engine
        /// does not hold are passed over (a rank of a decomposed run reads
        /// every rank's).
        fn set_contact_history(
            self: &mut Engine,
            pair_ids: &[i64],
            pair_springs_m: &[f64],
            wall_ids: &[i64],
            wall_normals: &[f64],
            wall_springs_m: &[f64],
            only_own: bool,
        ) -> Result<()>;

        /// Whether the scene has a `gas` dictionary (a CFD-DEM run).
        fn gas_active(self: &Engine) -> bool;
        /// `gas.interpolation`: `cell` or `cellPoint`.
        fn gas_interpolation(self: &Engine) -> String;
        /// `gas.voidFraction.method`: `hostCell` or `diffusion`.
        fn void_fraction_method(self: &Engine) -> String;
        /// `gas.voidFraction.minimum` [-].
        fn void_fraction_minimum(self: &Engine) -> f64;
        /// `gas.voidFraction.smoothingLength` [m] (0 when not given).
        fn void_fraction_smoothing_length_m(self: &Engine) -> f64;
        /// Gas density [kg/m^3] and dynamic viscosity [Pa s] (before finalise).
        fn set_gas_properties(
            self: &mut Engine,
            density_kg_per_m3: f64,
            viscosity_pa_s: f64,
        ) -> Result<()>;
        /// Gas velocity [m/s], pressure gradient [Pa/m] and void fraction [-]
        /// at each particle, in the current particle order (see `ids`).
        fn set_gas_state(
            self: &mut Engine,
            gas_velocities_m_per_s: &[f64],
            pressure_gradients_pa_per_m: &[f64],
            void_fractions: &[f64],
        ) -> Result<()>;
        /// Frozen drag coefficient K [kg/s] of each particle (F = K (u - v)).
        fn drag_coefficients_kg_per_s(self: &Engine) -> Vec<f64>;
        /// Drag impulse [N s] each particle received since the gas state was set.
        fn drag_impulses_n_s(self: &Engine) -> Vec<f64>;
        /// The implicit part of the drag: K (u_new - u_old) dt per particle,
        /// from the change of gas velocity [m/s] over the fluid step `dt_s`.
        fn apply_drag_correction(
            self: &mut Engine,
            gas_velocity_changes_m_per_s: &[f64],
            dt_s: f64,
        ) -> Result<()>;
        /// Summed drag (3) and pressure-gradient (3) impulse [N s] from the gas.
        fn gas_momentum_n_s(self: &Engine) -> Vec<f64>;
        /// Total momentum of the particles [kg m/s] (3).
        fn momentum_kg_m_per_s(self: &Engine) -> Vec<f64>;
        /// Run time of the DEM passes so far, and the steps they took.
        fn pass_times(self: &Engine) -> PassTimes;
    }
}

/// The engine behind the opaque handle.
pub struct Engine {
    pub(crate) scene: Scene,
}

fn new_engine(
    dict_file: &str,
    settings_json: &str,
    entry_lines_json: &str,
) -> Result<Box<Engine>, String> {
    let scene =
        Scene::from_json(dict_file, settings_json, entry_lines_json).map_err(|e| e.to_string())?;
    Ok(Box::new(Engine { scene }))
}

fn three(name: &str, v: &[f64], n: usize) -> Result<(), String> {
    if v.len() == 3 * n {
        Ok(())
    } else {
        Err(format!(
            "{name}: expected {} values (3 per particle), got {}",
            3 * n,
            v.len()
        ))
    }
}

impl Engine {
    fn add_wall_patch(
        &mut self,
        name: &str,
        points_m: &[f64],
        face_offsets: &[i32],
        face_points: &[i32],
    ) -> Result<(), String> {
        self.scene
            .add_wall_patch(name, points_m, face_offsets, face_points)
            .map_err(|e| e.to_string())
    }

    fn set_gravity(&mut self, g: &[f64]) -> Result<(), String> {
        three("gravity", g, 1)?;
        self.scene.set_gravity(vec_at(g, 0));
        Ok(())
    }

    fn inject(&mut self, case_dir: &str) -> Result<usize, String> {
        self.scene
            .inject(Path::new(case_dir))
            .map_err(|e| e.to_string())
    }

    fn add_particles(
        &mut self,
        ids: &[i64],
        pos: &[f64],
        d: &[f64],
        vel: &[f64],
        omega: &[f64],
    ) -> Result<(), String> {
        let n = ids.len();
        three("positions", pos, n)?;
        three("velocities", vel, n)?;
        three("angular velocities", omega, n)?;
        if d.len() != n {
            return Err(format!("diameters: expected {n} values, got {}", d.len()));
        }
        for i in 0..n {
            self.scene
                .add_particle(
                    ids[i],
                    vec_at(pos, i),
                    d[i],
                    vec_at(vel, i),
                    vec_at(omega, i),
                    Origin::Restart { index: i },
                )
                .map_err(|e| e.to_string())?;
        }
        Ok(())
    }

    fn finalise(&mut self) -> Result<(), String> {
        self.scene.finalise().map_err(|e| e.to_string())
    }

    fn evolve(&mut self, duration_s: f64) -> Result<(), String> {
        self.scene.evolve(duration_s).map_err(|e| e.to_string())
    }

    fn remove_particles(&mut self, ids: &[i64]) -> usize {
        self.scene.remove_ids(ids)
    }

    fn particle_count(&self) -> usize {
        self.scene.particles.len()
    }

    fn ids(&self) -> &[i64] {
        &self.scene.particles.id
    }

    fn positions_m(&self) -> &[f64] {
        as_flat(&self.scene.particles.pos)
    }

    fn velocities_m_per_s(&self) -> &[f64] {
        as_flat(&self.scene.particles.vel)
    }

    fn angular_velocities_rad_per_s(&self) -> &[f64] {
        as_flat(&self.scene.particles.omega)
    }

    fn diameters_m(&self) -> Vec<f64> {
        self.scene
            .particles
            .radius
            .iter()
            .map(|r| 2.0 * r)
            .collect()
    }

    fn particle_origin(&self, index: usize) -> String {
        self.scene.origin(index)
    }

    fn wall_patch_loads(&self) -> &[f64] {
        self.scene.patch_loads()
    }

    fn kinetic_energy_j(&self) -> f64 {
        self.scene.particles.kinetic_energy()
    }

    fn dem_time_step_s(&self) -> f64 {
        self.scene.time_step()
    }

    fn steps_last_evolve(&self) -> usize {
        self.scene.stats().steps
    }

    fn pair_contacts(&self) -> usize {
        self.scene.stats().pair_contacts
    }

    fn wall_contacts(&self) -> usize {
        self.scene.stats().wall_contacts
    }

    fn max_overlap_fraction(&self) -> f64 {
        self.scene.stats().max_overlap_fraction
    }

    fn summary(&self) -> String {
        self.scene.summary()
    }

    fn history_pair_ids(&self) -> Vec<i64> {
        self.scene
            .contact_history()
            .0
            .iter()
            .flat_map(|s| [s.ids.0, s.ids.1])
            .collect()
    }

    fn history_pair_springs_m(&self) -> Vec<f64> {
        self.scene
            .contact_history()
            .0
            .iter()
            .flat_map(|s| [s.xi.x, s.xi.y, s.xi.z])
            .collect()
    }

    fn history_wall_ids(&self) -> Vec<i64> {
        self.scene
            .contact_history()
            .1
            .iter()
            .map(|s| s.particle)
            .collect()
    }

    fn history_wall_normals(&self) -> Vec<f64> {
        self.scene
            .contact_history()
            .1
            .iter()
            .flat_map(|s| [s.normal.x, s.normal.y, s.normal.z])
            .collect()
    }

    fn history_wall_springs_m(&self) -> Vec<f64> {
        self.scene
            .contact_history()
            .1
            .iter()
            .flat_map(|s| [s.xi.x, s.xi.y, s.xi.z])
            .collect()
    }

    fn set_contact_history(
        &mut self,
        pair_ids: &[i64],
        pair_springs_m: &[f64],
        wall_ids: &[i64],
        wall_normals: &[f64],
        wall_springs_m: &[f64],
        only_own: bool,
    ) -> Result<(), String> {
        let n = pair_ids.len() / 2;
        if pair_ids.len() != 2 * n {
            return Err("contact history: pair ids must come in twos".into());
        }
        three("contact history: pair springs", pair_springs_m, n)?;
        let m = wall_ids.len();
        three("contact history: wall normals", wall_normals, m)?;
        three("contact history: wall springs", wall_springs_m, m)?;
        let mut own: Vec<i64> = self.scene.particles.id.clone();
        own.sort_unstable();
        let held = |id: i64| !only_own || own.binary_search(&id).is_ok();
        let pairs = (0..n)
            .filter(|&k| held(pair_ids[2 * k]) || held(pair_ids[2 * k + 1]))
            .map(|k| PairSpring {
                ids: (pair_ids[2 * k], pair_ids[2 * k + 1]),
                xi: vec_at(pair_springs_m, k),
            })
            .collect();
        let walls: Vec<_> = (0..m)
            .filter(|&k| held(wall_ids[k]))
            .map(|k| WallSpring {
                particle: wall_ids[k],
                normal: vec_at(wall_normals, k),
                xi: vec_at(wall_springs_m, k),
            })
            .collect();
        self.scene
            .set_contact_history(pairs, &walls)
            .map_err(|e| e.to_string())
    }

    fn gas_active(&self) -> bool {
        self.scene.gas().is_some()
    }

    fn gas_interpolation(&self) -> String {
        self.scene
            .gas()
            .map_or(String::new(), |g| g.settings.interpolation.to_string())
    }

    fn void_fraction_method(&self) -> String {
        self.scene.gas().map_or(String::new(), |g| {
            g.settings.void_fraction.method.to_string()
        })
    }

    fn void_fraction_minimum(&self) -> f64 {
        self.scene
            .gas()
            .map_or(0.0, |g| g.settings.void_fraction.minimum)
    }

    fn void_fraction_smoothing_length_m(&self) -> f64 {
        self.scene
            .gas()
            .and_then(|g| g.settings.void_fraction.smoothing_length)
            .unwrap_or(0.0)
    }

    fn set_gas_properties(&mut self, density: f64, viscosity: f64) -> Result<(), String> {
        self.scene
            .set_gas_properties(GasProperties { density, viscosity })
            .map_err(|e| e.to_string())
    }

    fn set_gas_state(&mut self, u: &[f64], grad_p: &[f64], eps: &[f64]) -> Result<(), String> {
        let n = self.scene.particles.len();
        three("gas velocities", u, n)?;
        three("pressure gradients", grad_p, n)?;
        let u: Vec<_> = (0..n).map(|i| vec_at(u, i)).collect();
        let grad: Vec<_> = (0..n).map(|i| vec_at(grad_p, i)).collect();
        self.scene
            .set_gas_state(&u, &grad, eps)
            .map_err(|e| e.to_string())
    }

    fn drag_coefficients_kg_per_s(&self) -> Vec<f64> {
        self.scene
            .particles
            .gas
            .iter()
            .map(|g| g.drag_coefficient)
            .collect()
    }

    fn drag_impulses_n_s(&self) -> Vec<f64> {
        self.scene
            .particles
            .gas
            .iter()
            .flat_map(|g| [g.drag_impulse.x, g.drag_impulse.y, g.drag_impulse.z])
            .collect()
    }

    fn apply_drag_correction(&mut self, du: &[f64], dt: f64) -> Result<(), String> {
        let n = self.scene.particles.len();
        three("gas velocity changes", du, n)?;
        let du: Vec<_> = (0..n).map(|i| vec_at(du, i)).collect();
        self.scene
            .apply_drag_correction(&du, dt)
            .map_err(|e| e.to_string())
    }

    fn gas_momentum_n_s(&self) -> Vec<f64> {
        let m = self.scene.gas_momentum();
        vec![
            m.drag.x,
            m.drag.y,
            m.drag.z,
            m.pressure.x,
            m.pressure.y,
            m.pressure.z,
        ]
    }

    fn momentum_kg_m_per_s(&self) -> Vec<f64> {
        let m = self.scene.momentum();
        vec![m.x, m.y, m.z]
    }

    fn pass_times(&self) -> ffi::PassTimes {
        let t = self.scene.pass_times();
        ffi::PassTimes {
            neighbour_s: t.neighbour.as_secs_f64(),
            pairs_s: t.pair.as_secs_f64(),
            walls_s: t.wall.as_secs_f64(),
            totals_s: t.integrate.as_secs_f64(),
            waiting_s: (t.pair_waits.first_round + t.pair_waits.closing).as_secs_f64(),
            threads: self.scene.threads() as u32,
            steps: t.steps,
            builds: self.scene.neighbour_builds() as u64,
        }
    }
}
