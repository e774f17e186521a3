//! Setting a scene up: the settings and their checks, the walls, gravity,
//! injection and added particles, then `finalise`: the initial overlaps
//! with particles and walls, and the DEM time step from the contact laws.

use super::settings::SceneSettings;
use super::{
    parallel::{lend, Transport},
    wall_detection, wall_listing_travel, PassTimes, Scene, StepError, StepStats, WallMethod,
    MIN_STEPS_PER_CONTACT,
};
use crate::config::{ConfigError, ConfigErrorKind, DemProperties, DictSource, Injector};
use crate::contact::effective;
use crate::coupling::GasCoupling;
use crate::math::{Real, Vec3};
use crate::neighbour::{CellGrid, PairList};
use crate::particles::injection::{fill_box, read_positions_file};
use crate::particles::{InitialParticle, Origin, ParticleStore};
use crate::step::{WallCandidates, WallOutput};
use crate::wall::{face_under_centre, FaceBins, GluedSpheres, RigidSurface, WallSet};
use serde_json::Value;
use std::path::Path;
use std::sync::Arc;

impl Scene {
    /// Scene from the settings tree (`settings_json`) of `file`, with the
    /// adapter's map of entry lines (`lines_json`, may be empty).
    pub fn from_json(
        file: &str,
        settings_json: &str,
        lines_json: &str,
    ) -> Result<Self, ConfigError> {
        let src = DictSource::with_lines_json(file, lines_json)?;
        let tree: Value = serde_json::from_str(settings_json).map_err(|e| {
            src.error(
                "",
                ConfigErrorKind::Syntax(format!("bad settings tree from the adapter: {e}")),
            )
        })?;
        Self::from_tree(&tree, src)
    }

    /// Scene from a settings tree and its source.
    pub fn from_tree(tree: &Value, src: DictSource) -> Result<Self, ConfigError> {
        let mut props: DemProperties = src.parse(tree, "")?;
        let gas_settings = props.gas.take();
        let settings = SceneSettings::read(props, &src)?;
        let threads = settings.solution.threads;
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .map_err(|e| {
                src.bad_value(
                    "solution.threads",
                    format!("cannot start {threads} threads: {e}"),
                )
            })?;
        let gas = match gas_settings {
            Some(gas) => Some(GasCoupling::from_settings(gas, &src)?),
            None => None,
        };
        let mut particles = ParticleStore::default();
        if gas.is_some() {
            particles.enable_gas();
        }
        Ok(Self {
            src,
            settings,
            particles,
            walls: WallSet::default(),
            bins: FaceBins::default(),
            rigid: None,
            glued: None,
            motions: Vec::new(),
            grid: CellGrid::default(),
            pairs: PairList::default(),
            pair_deferred: Vec::new(),
            uniform_sizes: None,
            wall_listed_from: Vec::new(),
            wall_out: WallOutput::default(),
            wall_candidates: WallCandidates::new(),
            pool: Arc::new(pool),
            gravity: Vec3::zeros(),
            dt: 0.0,
            contact_time: (0.0, ""),
            time: 0.0,
            next_id: 0,
            origins: Vec::new(),
            patch_loads: Vec::new(),
            patch_impulse: Vec::new(),
            patch_now: Vec::new(),
            stats: StepStats::default(),
            ready: false,
            track_energy: false,
            gas,
            gas_interval: 0.0,
            times: PassTimes::default(),
            decomposed: false,
            halo: Default::default(),
        })
    }

    /// Add a wall patch (see [`WallSet::add_patch`] for the arrays).
    pub fn add_wall_patch(
        &mut self,
        name: &str,
        points: &[Real],
        offsets: &[i32],
        labels: &[i32],
    ) -> Result<(), StepError> {
        self.walls
            .add_patch(name, points, offsets, labels)
            .map_err(|e| StepError::Setup(e.to_string()))?;
        self.patch_loads.resize(6 * self.walls.n_patches(), 0.0);
        self.patch_impulse.resize(6 * self.walls.n_patches(), 0.0);
        self.patch_now.resize(6 * self.walls.n_patches(), 0.0);
        self.ready = false;
        Ok(())
    }

    /// Set gravitational acceleration [m/s^2].
    pub fn set_gravity(&mut self, g: Vec3) {
        self.gravity = g;
    }

    /// Create the particles of every injector; `case_dir` is the case root.
    /// Returns how many were added.
    pub fn inject(&mut self, case_dir: &Path) -> Result<usize, StepError> {
        let mut all: Vec<InitialParticle> = Vec::new();
        for (name, injector) in &self.settings.injectors {
            let path = format!("injection.{name}");
            match injector {
                Injector::File(f) => {
                    all.extend(read_positions_file(case_dir, f, &path, &self.src)?)
                }
                Injector::Box(b) => all.extend(fill_box(name, b, &path, &self.src)?),
            }
        }
        let n = all.len();
        for p in all {
            let id = self.next_id;
            self.add_initial(id, p);
        }
        Ok(n)
    }

    fn add_initial(&mut self, id: i64, p: InitialParticle) {
        self.particles.push(
            id,
            p.pos,
            0.5 * p.diameter,
            p.vel,
            p.omega,
            self.settings.particles.density,
        );
        self.origins.push(p.origin);
        self.next_id = self.next_id.max(id + 1);
        self.ready = false;
    }

    /// Add one particle with a given global id (a restart); `origin` names it in messages.
    pub fn add_particle(
        &mut self,
        id: i64,
        pos: Vec3,
        diameter: Real,
        vel: Vec3,
        omega: Vec3,
        origin: Origin,
    ) -> Result<(), StepError> {
        if !(diameter > 0.0 && diameter.is_finite()) {
            return Err(StepError::Setup(format!(
                "{origin}: diameter {diameter} is not allowed: it must be > 0 [m]"
            )));
        }
        self.add_initial(
            id,
            InitialParticle {
                pos,
                diameter,
                vel,
                omega,
                origin,
            },
        );
        Ok(())
    }

    /// Check the initial state, choose the time step and build the broad phases.
    pub fn finalise(&mut self) -> Result<(), StepError> {
        self.finalise_on(None)
    }

    /// [`Scene::finalise`] for one rank of a decomposed run: the time step,
    /// the skin and the reaches from all ranks' particles, and the first
    /// forces with the ghosts (see [`super::parallel`]).
    pub fn finalise_decomposed(&mut self, t: &mut dyn Transport) -> Result<(), StepError> {
        self.decomposed = true;
        // this thread joins the DEM threads, so that the passes' exchanges
        // run on it (MPI is called from the thread that started it)
        let threads = self.threads();
        self.pool = Arc::new(
            rayon::ThreadPoolBuilder::new()
                .num_threads(threads)
                .use_current_thread()
                .build()
                .map_err(|e| {
                    StepError::Setup(format!("cannot start {threads} DEM threads: {e}"))
                })?,
        );
        self.finalise_on(Some(t))
    }

    fn finalise_on(&mut self, mut halo: Option<&mut dyn Transport>) -> Result<(), StepError> {
        if self.gas.as_ref().is_some_and(|g| g.properties.is_none()) {
            return Err(StepError::Setup(format!(
                "{}: gas: the flow solver gave no gas density and viscosity",
                self.src.file
            )));
        }
        let local_max_radius = self.particles.max_radius();
        self.halo.max_radius = match lend(&mut halo) {
            Some(t) => t.max(local_max_radius),
            None => local_max_radius,
        };
        if self.run_max_radius() == 0.0 {
            return Err(StepError::Setup(format!(
                "{}: injection: the injectors give no particles",
                self.src.file
            )));
        }
        if self.walls.faces.is_empty() {
            return Err(StepError::Setup(
                "the mesh has no wall patch: rigidDemFoam needs at least one boundary patch of type wall".into(),
            ));
        }
        if self.settings.wall.method == WallMethod::Rigid {
            // the clearances are asked up to a radius plus a listing's travel,
            // less than this
            let skin = self.settings.solution.skin * 2.0 * self.run_max_radius();
            self.rigid = Some(RigidSurface::build_with_reach(
                &self.walls,
                self.run_max_radius() + wall_listing_travel(skin) + skin,
            ));
        }
        self.motions = crate::wall::motion::check_motions(
            &self.walls,
            &self.settings.wall.motions,
            &self.src,
        )?;
        if let Some(settings) = self.settings.wall.glued {
            self.glued = Some(GluedSpheres::build(
                &self.walls,
                settings,
                self.run_max_radius(),
            ));
        }
        if !self.particles.is_empty() {
            self.check_initial_overlaps()?;
        }
        self.choose_time_step(lend(&mut halo))?;
        let bin_size = 2.0 * self.run_max_radius();
        let skin = self.settings.solution.skin * 2.0 * self.run_max_radius();
        // the farthest a particle's wall candidates are looked for (see
        // rebuild_pairs): the bin of its centre then lists them all
        // (a hair more, for the round-off of the same sum in another order)
        let reach = (self.run_max_radius()
            + wall_listing_travel(skin)
            + self.glued.as_ref().map_or(0.0, |g| g.radius()))
            * (1.0 + 1e-12);
        self.bins = FaceBins::build_with_margin(&self.walls.faces, bin_size, reach);
        let restored = std::mem::take(&mut self.pairs);
        self.pairs = PairList::new(skin);
        self.wall_listed_from.clear();
        self.wall_candidates = WallCandidates::new();
        self.pairs
            .set_history_by_ids(restored.history_by_ids(&self.particles.id));
        let pool = Arc::clone(&self.pool);
        pool.install(|| self.compute_forces(0.0, 0.0, true, None, halo));
        self.wall_out
            .store_springs(&mut self.particles.wall_springs);
        self.drop_ghosts();
        self.ready = true;
        Ok(())
    }

    fn check_initial_overlaps(&mut self) -> Result<(), StepError> {
        let tol = self.settings.particles.overlap_tolerance;
        let p = &self.particles;
        self.grid.rebuild(&p.pos, 2.0 * p.max_radius());
        // a restarted particle's overlaps with others restarted are contacts
        let restarted: Vec<bool> = self
            .origins
            .iter()
            .map(|o| matches!(o, Origin::Restart { .. }))
            .collect();
        let mut worst: Option<(usize, usize, Real)> = None;
        self.grid.for_each_candidate_pair(|i, j| {
            if restarted[i] && restarted[j] {
                return;
            }
            let allowed = 2.0 * tol * p.radius[i].min(p.radius[j]);
            let overlap = p.radius[i] + p.radius[j] - (p.pos[i] - p.pos[j]).norm();
            if overlap > allowed && worst.is_none_or(|w| overlap > w.2) {
                worst = Some((i, j, overlap));
            }
        });
        if let Some((i, j, overlap)) = worst {
            let d = 2.0 * p.radius[i].min(p.radius[j]);
            return Err(StepError::Setup(format!(
                "initial particles overlap: particle {} ({}) and particle {} ({}) overlap by {:.3} % \
                 of the smaller diameter; {}: particles.overlapTolerance allows {} %",
                p.id[i], self.origins[i], p.id[j], self.origins[j],
                100.0 * overlap / d, self.src.file, 100.0 * tol
            )));
        }
        let bins = FaceBins::build(&self.walls.faces, 2.0 * p.max_radius());
        let mut scratch = Vec::new();
        let mut contacts = Vec::new();
        for i in (0..p.len()).filter(|&i| !restarted[i]) {
            let reach = Vec3::repeat(p.radius[i]);
            bins.candidates(&(p.pos[i] - reach), &(p.pos[i] + reach), &mut scratch);
            wall_detection(self.rigid.as_ref(), self.glued.as_ref()).contacts(
                &self.walls,
                &scratch,
                &p.pos[i],
                p.radius[i],
                &mut contacts,
            );
            if let Some(c) = contacts
                .iter()
                .find(|c| c.overlap > 2.0 * tol * p.radius[i])
            {
                return Err(StepError::Setup(format!(
                    "initial particle {} ({}) overlaps wall patch '{}' by {:.3} % of its diameter; \
                     {}: particles.overlapTolerance allows {} %",
                    p.id[i], self.origins[i], self.walls.patch_names[c.patch],
                    100.0 * c.overlap / (2.0 * p.radius[i]), self.src.file, 100.0 * tol
                )));
            }
            if let Some(f) = face_under_centre(&self.walls, &scratch, &p.pos[i], 1e-9 * p.radius[i])
            {
                return Err(StepError::Setup(format!(
                    "initial particle {} ({}) has its centre on wall patch '{}': half of it is \
                     inside the wall; move it at least one radius ({} m) away from the wall",
                    p.id[i],
                    self.origins[i],
                    self.walls.patch_names[self.walls.faces[f as usize].patch],
                    p.radius[i]
                )));
            }
        }
        Ok(())
    }

    /// Shortest contact time over the particle sizes present, pairs and walls.
    /// The DEM time step from the lightest particle's contacts (of all
    /// ranks, given their `halo`).
    fn choose_time_step(&mut self, halo: Option<&mut dyn Transport>) -> Result<(), StepError> {
        let p = &self.particles;
        let (mut m_min, mut r_min) = (Real::INFINITY, Real::INFINITY);
        for i in 0..p.len() {
            if p.mass[i] < m_min {
                m_min = p.mass[i];
                r_min = p.radius[i];
            }
        }
        if let Some(t) = halo {
            let lightest = t.min(m_min);
            r_min = t.min(if m_min == lightest {
                r_min
            } else {
                Real::INFINITY
            });
            m_min = lightest;
        }
        // laws whose contact time depends on the impact speed (Hertz) take
        // solution.impactSpeed; effective radius r/2 between two equal spheres
        let speed = self.settings.solution.impact_speed;
        let pair = self.settings.pair.law.contact_time(
            effective(m_min, m_min),
            effective(r_min, r_min),
            speed,
        );
        let wall = self
            .settings
            .wall
            .contact
            .law
            .contact_time(m_min, r_min, speed);
        if !(pair.is_finite() && wall.is_finite() && pair > 0.0 && wall > 0.0) {
            return Err(StepError::Setup(format!(
                "{}: no finite contact time (pairs {pair:e} s, walls {wall:e} s): \
                 check the contact laws' coefficients and solution.impactSpeed",
                self.src.file
            )));
        }
        self.contact_time = if pair <= wall {
            (pair, "particle-particle contact of the lightest particles")
        } else {
            (wall, "particle-wall contact of the lightest particle")
        };
        let t_c = self.contact_time.0;
        let bound = t_c / MIN_STEPS_PER_CONTACT;
        self.dt = match self.settings.solution.time_step {
            Some(dt) if dt > bound => {
                return Err(StepError::Config(self.src.bad_value(
                    "solution.timeStep",
                    format!(
                        "{dt:e} s is beyond the stability bound {bound:e} s (t_c/{MIN_STEPS_PER_CONTACT}, \
                         with the shortest contact time t_c = {t_c:e} s of the {}); \
                         set at most {bound:e} or remove the entry for the default t_c*{}",
                        self.contact_time.1, self.settings.solution.time_step_fraction
                    ),
                )))
            }
            Some(dt) => dt,
            None => self.settings.solution.time_step_fraction * t_c,
        };
        Ok(())
    }
}
