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
            d,
            vel,
            Vec3::zeros(),
            dem_core::particles::Origin::Box {
                name: "gas".into(),
                index: i,
            },
        )
        .expect("valid particle");
    }
}
