//! `dem-wallcost`: accuracy against cost of the wall methods.
//!
//! Case 1 (roll): a frictional sphere (R = 2 mm) rolls 0.1 s across a floor
//! meshed as a jittered mix of quads and triangles; the error is the largest
//! deviation of its centre from the trajectory on a one-quad floor computed
//! with RIGID (the exact answer for a plane), over R.
//! Case 2 (groove): a sphere at rest in a V-groove inclined at 30°, each wall a
//! strip of quads; the error is the largest relative deviation of a wall's
//! force from m g / (2 cos 30°).
//! Prints one line per method: method, glued radius / R, roll error, roll
//! time [s], groove error, groove time [s].

use dem_core::flat_polygons;
use dem_core::math::{Real, Vec3};
use dem_core::Origin;
use dem_core::{DictSource, Scene};
use serde_json::{json, Value};
use std::time::Instant;

const R: Real = 0.002;
const RHO: Real = 2500.0;
const K: Real = 1.0e4;

type Patch = (&'static str, Vec<[Real; 3]>, Vec<Vec<i32>>);

fn settings(method: &str, glued: Option<Real>, friction: Real) -> Value {
    let law = json!({"contactModel": "linearSpringDashpot", "linearSpringDashpotCoeffs":
        {"stiffness": K, "restitution": 0.5, "friction": friction}});
    let mut walls = law.clone();
    walls["method"] = method.into();
    if let Some(r) = glued {
        walls["gluedSpheres"] = json!({"radius": r, "spacing": r});
    }
    json!({"solution": {"timeStep": 2e-6}, "particles": {"density": RHO}, "collision": law, "walls": walls,
           "injection": {"none": {"type": "file", "file": "unused"}}})
}

fn scene(settings: &Value, patches: &[Patch]) -> Scene {
    let mut s =
        Scene::from_tree(settings, DictSource::unnamed("dem-wallcost")).expect("valid settings");
    for (name, pts, faces) in patches {
        let (flat, offsets, labels) = flat_polygons(pts, faces);
        s.add_wall_patch(name, &flat, &offsets, &labels)
            .expect("valid patch");
    }
    s.set_gravity(Vec3::new(0.0, 0.0, -9.81));
    s
}

/// Floor z = 0 over [0, 0.1]^2: one quad (n = 1) or a jittered n x n mix of quads and triangles.
fn floor(n: usize) -> Patch {
    let l = 0.1;
    if n == 1 {
        return (
            "floor",
            vec![[0.0, 0.0, 0.0], [0.0, l, 0.0], [l, l, 0.0], [l, 0.0, 0.0]],
            vec![vec![0, 1, 2, 3]],
        );
    }
    let h = l / n as Real;
    let mut pts = Vec::new();
    for j in 0..=n {
        for i in 0..=n {
            let (mut x, mut y) = (i as Real * h, j as Real * h);
            if i > 0 && i < n && j > 0 && j < n {
                x += 0.2 * h * ((i * 7 + j * 3) % 5) as Real / 5.0;
                y += 0.2 * h * ((i * 3 + j * 11) % 5) as Real / 5.0;
            }
            pts.push([x, y, 0.0]);
        }
    }
    let id = |i: usize, j: usize| (i + (n + 1) * j) as i32;
    let mut faces = Vec::new();
    for j in 0..n {
        for i in 0..n {
            let (a, b, c, d) = (id(i, j), id(i, j + 1), id(i + 1, j + 1), id(i + 1, j));
            if (i + j) % 2 == 0 {
                faces.push(vec![a, b, c, d]);
            } else {
                faces.push(vec![a, b, c]);
                faces.push(vec![a, c, d]);
            }
        }
    }
    ("floor", pts, faces)
}

fn sphere_mass() -> Real {
    RHO * 4.0 / 3.0 * std::f64::consts::PI * R.powi(3)
}

fn add(s: &mut Scene, pos: Vec3, vel: Vec3) {
    s.add_particle(
        0,
        pos,
        2.0 * R,
        vel,
        Vec3::zeros(),
        Origin::Box {
            name: "test".into(),
            index: 0,
        },
    )
    .expect("valid");
}

/// Centre path of the roll every 200 steps (the glued spheres' lift removed), and the run time.
fn roll(method: &str, glued: Option<Real>, n: usize) -> (Vec<Vec3>, Real) {
    let lift = glued.unwrap_or(0.0);
    let mut s = scene(&settings(method, glued, 0.4), &[floor(n)]);
    add(
        &mut s,
        Vec3::new(0.01, 0.013, R + lift - sphere_mass() * 9.81 / K),
        Vec3::new(0.3, 0.17, 0.0),
    );
    s.finalise().expect("valid");
    let start = Instant::now();
    let mut path = Vec::new();
    for _ in 0..250 {
        s.evolve(200.0 * 2e-6).expect("runs");
        path.push(s.particles.pos[0] - Vec3::new(0.0, 0.0, lift));
    }
    (path, start.elapsed().as_secs_f64())
}

/// Largest relative error of the groove walls' forces, and the run time.
fn groove(method: &str, glued: Option<Real>) -> (Real, Real) {
    let a: Real = 30.0_f64.to_radians();
    let (ca, sa) = (a.cos(), a.sin());
    // each wall a strip of 20 quads along the groove; outward normals point under the walls
    let strip = |name: &'static str, sign: Real| -> Patch {
        let mut pts = Vec::new();
        let mut faces = Vec::new();
        for k in 0..=20 {
            let y = -0.01 + 0.001 * k as Real;
            pts.push([0.0, y, 0.0]);
            pts.push([sign * 0.02 * ca, y, 0.02 * sa]);
        }
        for k in 0..20i32 {
            let (p0, p1, q0, q1) = (2 * k, 2 * k + 1, 2 * k + 2, 2 * k + 3);
            faces.push(if sign < 0.0 {
                vec![p0, p1, q1, q0]
            } else {
                vec![p0, q0, q1, p1]
            });
        }
        (name, pts, faces)
    };
    let lift = glued.unwrap_or(0.0);
    let mut s = scene(
        &settings(method, glued, 0.0),
        &[strip("left", -1.0), strip("right", 1.0)],
    );
    add(
        &mut s,
        Vec3::new(0.0, 0.0, (R + lift) / ca + 1e-4),
        Vec3::zeros(),
    );
    s.finalise().expect("valid");
    let start = Instant::now();
    for _ in 0..100 {
        s.evolve(2e-3).expect("runs");
    }
    let expected = sphere_mass() * 9.81 / (2.0 * ca);
    let loads = s.patch_loads();
    let err = (0..2)
        .map(|k| {
            ((Vec3::new(loads[6 * k], loads[6 * k + 1], loads[6 * k + 2]).norm() - expected)
                / expected)
                .abs()
        })
        .fold(0.0, Real::max);
    (err, start.elapsed().as_secs_f64())
}

fn main() {
    let (reference, _) = roll("rigid", None, 1);
    let mut cases: Vec<(&str, Option<Real>)> = vec![("rigid", None), ("faceInterior", None)];
    for f in [1.0, 0.5, 0.25, 0.125] {
        cases.push(("gluedSpheres", Some(f * R)));
    }
    println!(
        "# method glued_radius_over_R roll_error_over_R roll_seconds groove_error groove_seconds"
    );
    for (method, glued) in cases {
        let (path, t_roll) = roll(method, glued, 10);
        let err = path
            .iter()
            .zip(&reference)
            .map(|(a, b)| (a - b).norm() / R)
            .fold(0.0, Real::max);
        let (g_err, t_groove) = groove(method, glued);
        println!(
            "{method} {} {err:.4e} {t_roll:.4e} {g_err:.4e} {t_groove:.4e}",
            glued.map_or(0.0, |g| g / R)
        );
    }
}
