//! Scenes built in Rust for the engine's integration tests.
#![allow(dead_code)]

use dem_core::math::{Real, Vec3};
use dem_core::{DictSource, Scene};
use serde_json::{json, Value};

/// Settings with the linear law for pairs and walls and no injector content
/// beyond one `file` placeholder (tests add particles by hand).
pub fn linear_settings(stiffness: Real, restitution: Real, fraction: Real) -> Value {
    let law = json!({"contactModel": "linearSpringDashpot",
        "linearSpringDashpotCoeffs": {"stiffness": stiffness, "restitution": restitution}});
    json!({
        "solution": {"timeStepFraction": fraction},
        "particles": {"density": 2500.0},
        "collision": law,
        "walls": law,
        "injection": {"none": {"type": "file", "file": "unused"}}
    })
}

/// A scene from settings, with a closed box [0, l]^2 x [0, h] as one wall patch.
pub fn boxed_scene(settings: &Value, l: Real, h: Real) -> Scene {
    let mut s = Scene::from_tree(settings, DictSource::unnamed("test")).expect("valid settings");
    let p = [
        [0.0, 0.0, 0.0],
        [l, 0.0, 0.0],
        [l, l, 0.0],
        [0.0, l, 0.0],
        [0.0, 0.0, h],
        [l, 0.0, h],
        [l, l, h],
        [0.0, l, h],
    ];
    let flat: Vec<Real> = p.iter().flatten().copied().collect();
    // vertex order gives outward normals, as OpenFOAM orders boundary faces
    let faces: [[i32; 4]; 6] = [
        [0, 3, 2, 1],
        [4, 5, 6, 7],
        [0, 4, 7, 3],
        [1, 2, 6, 5],
        [0, 1, 5, 4],
        [3, 7, 6, 2],
    ];
    let labels: Vec<i32> = faces.iter().flatten().copied().collect();
    let offsets: Vec<i32> = (0..=6).map(|i| 4 * i).collect();
    s.add_wall_patch("box", &flat, &offsets, &labels)
        .expect("valid box");
    s
}

/// Total mechanical energy: kinetic, elastic and gravitational [J].
pub fn total_energy(s: &Scene) -> Real {
    s.particles.kinetic_energy() + s.stats().elastic_energy + s.gravitational_energy()
}

/// Lattice of `n` spheres of diameter `d` in the box with random velocities up to `speed`.
pub fn add_gas(s: &mut Scene, n: usize, d: Real, l: Real, speed: Real, seed: u64) {
    add_sized_gas(s, n, d, 0.0, l, speed, seed);
}

/// [`add_gas`] with diameters drawn between `d` (1 - `spread`) and `d` (a
/// polydisperse packing when `spread` > 0).
pub fn add_sized_gas(
    s: &mut Scene,
    n: usize,
    d: Real,
    spread: Real,
    l: Real,
    speed: Real,
    seed: u64,
) {
    let mut rng = dem_core::math::SplitMix64::new(seed);
    let per_row = ((l - 1.5 * d) / (1.5 * d)).floor() as usize + 1;
    for i in 0..n {
        let (a, b, c) = (
            i % per_row,
            (i / per_row) % per_row,
            i / (per_row * per_row),
        );
        let pos = Vec3::new(a as Real, b as Real, c as Real) * 1.5 * d + Vec3::repeat(0.75 * d);
        let vel = Vec3::new(
            rng.next_unit() - 0.5,
            rng.next_unit() - 0.5,
            rng.next_unit() - 0.5,
        ) * 2.0
            * speed;
        s.add_particle(
            i as i64,
            pos,
            if spread > 0.0 {
                d * (1.0 - spread * rng.next_unit())
            } else {
                d
            },
            vel,
            Vec3::zeros(),
            dem_core::Origin::Box {
                name: "gas".into(),
                index: i,
            },
        )
        .expect("valid particle");
    }
}

/// Settings with `hertzMindlin` for pairs and a rigid wall, a fixed DEM step `dt` [s].
pub fn hertz_settings(
    youngs: Real,
    poisson: Real,
    density: Real,
    restitution: Real,
    friction: Real,
    dt: Real,
    speed: Real,
) -> Value {
    let coeffs = json!({"youngsModulus": youngs, "poissonsRatio": poisson, "restitution": restitution, "friction": friction});
    json!({
        "solution": {"timeStep": dt, "impactSpeed": speed},
        "particles": {"density": density},
        "collision": {"contactModel": "hertzMindlin", "hertzMindlinCoeffs": coeffs},
        "walls": {"contactModel": "hertzMindlin", "hertzMindlinCoeffs": coeffs},
        "injection": {"none": {"type": "file", "file": "unused"}}
    })
}

/// A scene whose only wall is the plane z = 0 (one square face of side 2 `half`), domain above.
pub fn floor_scene(settings: &Value, half: Real) -> Scene {
    let mut s = Scene::from_tree(settings, DictSource::unnamed("test")).expect("valid settings");
    let pts = [
        -half, -half, 0.0, -half, half, 0.0, half, half, 0.0, half, -half, 0.0,
    ];
    s.add_wall_patch("floor", &pts, &[0, 4], &[0, 1, 2, 3])
        .expect("valid floor");
    s
}

/// What one impact did.
#[derive(Debug, Clone, Copy)]
pub struct Impact {
    /// Largest contact force on particle 0 [N].
    pub force_max: Real,
    /// Largest overlap [m].
    pub overlap_max: Real,
    /// Duration of the contact [s].
    pub duration: Real,
    /// Velocity of each particle after the impact [m/s].
    pub vel: [Vec3; 2],
    /// Angular velocity of each particle after the impact [rad/s].
    pub omega: [Vec3; 2],
}

/// Run a finalised scene step by step until the contact that starts now has ended.
pub fn run_impact(s: &mut Scene, dt: Real) -> Impact {
    let (mut force_max, mut overlap_max, mut steps, mut started) =
        (0.0_f64, 0.0_f64, 0usize, false);
    let d_min = 2.0
        * s.particles
            .radius
            .iter()
            .copied()
            .fold(Real::INFINITY, Real::min);
    for _ in 0..10_000_000 {
        s.evolve(dt).expect("runs");
        let st = s.stats();
        let touching = st.pair_contacts + st.wall_contacts > 0;
        if touching {
            started = true;
            steps += 1;
            force_max = force_max.max(s.particles.force[0].norm());
            overlap_max = overlap_max.max(st.max_overlap_fraction * d_min);
        } else if started {
            break;
        }
    }
    let idx = |id: i64| s.particles.id.iter().position(|&i| i == id);
    let get = |id: i64| {
        idx(id).map_or((Vec3::zeros(), Vec3::zeros()), |k| {
            (s.particles.vel[k], s.particles.omega[k])
        })
    };
    let (v0, w0) = get(0);
    let (v1, w1) = get(1);
    Impact {
        force_max,
        overlap_max,
        duration: steps as Real * dt,
        vel: [v0, v1],
        omega: [w0, w1],
    }
}

/// Add particle `id` of diameter `d` at `pos` with velocity and spin.
pub fn add(s: &mut Scene, id: i64, pos: Vec3, d: Real, vel: Vec3, omega: Vec3) {
    s.add_particle(
        id,
        pos,
        d,
        vel,
        omega,
        dem_core::Origin::Box {
            name: "test".into(),
            index: id as usize,
        },
    )
    .expect("valid particle");
}

/// Mass of a sphere of radius `r` and density `rho` [kg].
pub fn sphere_mass(r: Real, rho: Real) -> Real {
    rho * 4.0 / 3.0 * std::f64::consts::PI * r.powi(3)
}
