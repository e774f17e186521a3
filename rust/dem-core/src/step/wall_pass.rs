//! The wall pass: the wall contacts of chunks of the particles near walls,
//! their forces through the wall law in batches, the springs carried from
//! step to step and the patch loads.

use super::*;

/// The wall pass of a step, which the pair pass runs beside its blocks (see
/// [`pair_forces`]): the walls' law and faces, and where their forces go.
pub struct WallJob<'a> {
    /// The law of the particle–wall contacts.
    pub law: &'a dyn LawPasses,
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
    pub(super) normal: Vec3,
    /// Tangential spring after this step [m].
    pub(super) xi: Vec3,
    /// Overlap over the diameter [-].
    pub overlap_fraction: Real,
    /// Elastic energy in the contact [J] (zero unless asked for).
    pub energy: Real,
}

/// The wall forces on one particle near a wall, summed.
#[derive(Clone, Copy, Debug, Default)]
pub struct WallSum {
    /// Force [N].
    pub(super) force: Vec3,
    /// Torque [N m].
    pub(super) torque: Vec3,
    /// Whether the particle touches a wall at all.
    pub(super) touching: bool,
}

/// What the wall pass gives the particles near walls: for each of them the
/// sum of its wall forces and torques (most have none: a particle is listed
/// while within a skin of a wall), and every contact, in particle order.
///
/// The springs of the contacts stay with the tasks that found them: while
/// the particles near walls are the same, each task of the next pass reads
/// the springs its chunk left in the pass before, and only when the list of
/// those particles is made anew (at a pair-list build) or the step's work is
/// done are they put in the particles' list ([`Self::store_springs`]):
/// copying them there every step would be a pass of its own.
#[derive(Clone, Debug, Default)]
pub struct WallOutput {
    /// One for each entry of [`WallCandidates::active`].
    pub(super) sums: Vec<WallSum>,
    /// What each task found for its chunk of the active particles, kept from
    /// step to step so that no step allocates.
    pub(super) parts: Vec<WallPart>,
    /// Those of the pass before.
    pub(super) last_parts: Vec<WallPart>,
    /// Whether the springs of the last pass are in `parts` alone, not yet
    /// in the particles' list.
    pub(super) springs_in_parts: bool,
    /// The threads' time the chunks of the last pass took.
    pub(super) thread_time: Duration,
}

/// The contacts of one chunk of the particles near walls.
#[derive(Clone, Debug, Default)]
pub struct WallPart {
    /// Its contacts with their forces and springs, in particle order.
    pub(super) contacts: Vec<WallContactOutput>,
    /// The detected contacts of its particle at hand.
    pub(super) detected: Vec<WallContact>,
    /// What its contacts load each patch with, 6 a patch: the force on the
    /// wall [N] and its moment about the origin [N m].
    pub(super) loads: Vec<Real>,
    /// The elastic energy in its contacts [J] (zero unless asked for).
    pub(super) energy: Real,
    /// The largest overlap over the diameter among its contacts [-].
    pub(super) overlap_max: Real,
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
pub(super) struct HeldWallContact {
    /// The particle's place among its task's particles near walls.
    pub(super) active: u32,
    /// Index of the particle.
    pub(super) particle: u32,
    /// Patch of the wall.
    pub(super) patch: u32,
    /// Contact point [m].
    pub(super) point: Vec3,
}

/// Wall contacts waiting for their forces: the law takes them [`LANES`] at a
/// time, as it takes pairs (packed arithmetic, no branches to mispredict).
#[derive(Clone, Debug, Default)]
pub(super) struct WallBatch {
    /// Their kinematics and springs.
    pub(super) lanes: ContactBatch,
    /// Which contact each lane holds.
    pub(super) held: [HeldWallContact; LANES],
}

/// What turns a batch of wall contacts into forces on their particles.
pub(super) struct WallContactForces<'a, L: ?Sized> {
    pub(super) law: &'a L,
    pub(super) dt: Real,
    pub(super) with_energy: bool,
    pub(super) rolling_friction: Real,
    pub(super) omega: &'a [Vec3],
    pub(super) inertia: &'a [Real],
    pub(super) motions: &'a [WallMotion],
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
pub(super) enum LastSprings<'a> {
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
    pub(super) pos: &'a [Vec3],
    pub(super) vel: &'a [Vec3],
    pub(super) omega: &'a [Vec3],
    pub(super) radius: &'a [Real],
    pub(super) mass: &'a [Real],
    pub(super) inertia: &'a [Real],
    /// The parts of the pass before, when the springs of the last step are
    /// in them alone (none: they are in the particles' list, `stored`).
    pub(super) last_parts: Option<&'a [WallPart]>,
    pub(super) stored: &'a WallSprings,
    pub(super) detect: WallDetector<'a>,
    pub(super) motions: &'a [WallMotion],
    pub(super) candidates: &'a WallCandidates,
    pub(super) dt: Real,
    pub(super) with_energy: bool,
    pub(super) rolling_friction: Real,
}

impl WallOutput {
    /// Open a wall pass over `n_active` particles near walls: the chunks of
    /// [`WALL_TASK`] of them, each with its sums and its part of the
    /// contacts, with the parts of the pass before if the springs of the
    /// last step are in them alone.
    pub(super) fn open_pass(
        &mut self,
        n_active: usize,
    ) -> (Vec<Mutex<WallTask<'_>>>, Option<&[WallPart]>) {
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
    pub(super) fn close_pass(&mut self, thread_time: Duration) {
        self.springs_in_parts = true;
        self.thread_time = thread_time;
    }

    /// The threads' time the chunks of the last pass took (on one thread,
    /// the pass's time).
    pub fn thread_time(&self) -> Duration {
        self.thread_time
    }
}

// (the three helpers below are called per particle or per contact in the
// wall pass's inner loop: without being inlined, their calls cost more
// instructions than their bodies)
/// The contacts of the `k`th active particle (centre `x`, radius `r`) into
/// `contacts`: from its cached planes when it has them, else found on its
/// listed faces by `detect`.
#[inline(always)]
fn find_contacts(
    candidates: &WallCandidates,
    k: usize,
    detect: WallDetector<'_>,
    x: &Vec3,
    r: Real,
    contacts: &mut Vec<WallContact>,
) {
    let planes = candidates.planes_of(k);
    if planes.is_empty() {
        detect(candidates.faces_of(k), x, r, contacts);
    } else {
        // (a loop of pushes: faster here than `extend` over a filter)
        contacts.clear();
        for plane in planes {
            if let Some(c) = plane.contact(x, r) {
                contacts.push(c);
            }
        }
    }
}

/// The spring of the particle's old contact (of `old`, those not yet
/// `taken`) whose normal is closest to `normal`, within about 35°, marked
/// taken; zero when there is none (a new contact).
#[inline(always)]
fn take_old_spring(
    springs: &LastSprings<'_>,
    old: std::ops::Range<usize>,
    taken: &mut u64,
    normal: &Vec3,
) -> Vec3 {
    let mut best = 0.8;
    let mut pick = None;
    for m in old.clone() {
        let cos = springs.normal(m).dot(normal);
        if *taken & (1 << (m - old.start)) == 0 && cos > best {
            best = cos;
            pick = Some(m);
        }
    }
    match pick {
        Some(m) => {
            *taken |= 1 << (m - old.start);
            springs.xi(m)
        }
        None => Vec3::zeros(),
    }
}

impl WallBatch {
    /// Add contact `c` of a particle of radius `r` and mass `m` with the
    /// relative surface velocity `rel_vel` and spring `xi` to the next lane.
    #[inline(always)]
    fn push(
        &mut self,
        c: &WallContact,
        rel_vel: &Vec3,
        r: Real,
        m: Real,
        xi: &Vec3,
        held: HeldWallContact,
    ) {
        let l = self.lanes.len;
        let lanes = &mut self.lanes;
        lanes.overlap[l] = c.overlap;
        batch::set(&mut lanes.normal, l, &c.normal);
        batch::set(&mut lanes.rel_vel, l, rel_vel);
        lanes.r_eff[l] = r;
        lanes.m_eff[l] = m;
        batch::set(&mut lanes.xi, l, xi);
        self.held[l] = held;
        lanes.len += 1;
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
        find_contacts(candidates, k, detect, &pos[i], radius[i], contacts);
        let mut taken = 0u64;
        for c in contacts.iter() {
            let xi = take_old_spring(&springs, old.clone(), &mut taken, &c.normal);
            // the particle's surface relative to the wall's, at the contact point
            let rel_vel = vel[i]
                - omega[i].cross(&c.normal) * radius[i]
                - motions[c.patch].velocity_at(&c.point);
            let held = HeldWallContact {
                active: a as u32,
                particle: i as u32,
                patch: c.patch as u32,
                point: c.point,
            };
            batch.push(c, &rel_vel, radius[i], mass[i], &xi, held);
            if batch.lanes.is_full() {
                forces.add(&mut batch, sums, found);
            }
        }
    }
    forces.add(&mut batch, sums, found);
    part.tally(motions.len());
}
