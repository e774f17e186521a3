//! RIGID through the whole engine: walls of several faces behave as the
//! smooth surfaces they tessellate, convex edges are felt, grooves share the
//! load as statics says.

use crate::common::*;
use dem_core::flat_polygons;
use dem_core::math::{Real, Vec3};
use dem_core::{DictSource, Scene};
use serde_json::Value;

/// Linear law with friction, walls detected by `method`.
fn settings(method: &str, friction: Real, restitution: Real, dt: Real) -> Value {
    let mut s = linear_settings(1.0e4, restitution, 0.05);
    s["solution"]["timeStep"] = dt.into();
    s["collision"]["linearSpringDashpotCoeffs"]["friction"] = friction.into();
    s["walls"]["linearSpringDashpotCoeffs"]["friction"] = friction.into();
    s["walls"]["method"] = method.into();
    s
}

/// A wall patch: name, points, faces (point labels).
type Patch = (&'static str, Vec<[Real; 3]>, Vec<Vec<i32>>);

fn scene(settings: &Value, patches: &[Patch]) -> Scene {
    let mut s = Scene::from_tree(settings, DictSource::unnamed("test")).expect("valid");
    for (name, pts, faces) in patches {
        let (flat, offsets, labels) = flat_polygons(pts, faces);
        s.add_wall_patch(name, &flat, &offsets, &labels)
            .expect("valid patch");
    }
    s.set_gravity(Vec3::new(0.0, 0.0, -9.81));
    s
}

/// The floor z = 0 over [0, 0.1]^2 as one quad, or as an n x n grid whose
/// cells are alternately quads, two triangles, and a pentagon with a split
/// edge (unstructured-looking, all in the plane). Domain above.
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
            // a small in-plane jitter of interior points keeps the mesh irregular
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
            match (i + 2 * j) % 3 {
                0 => faces.push(vec![a, b, c, d]),
                1 => {
                    faces.push(vec![a, b, c]);
                    faces.push(vec![a, c, d]);
                }
                _ => {
                    // the cell's right edge split by its midpoint: a pentagon
                    let (p, q) = (pts[c as usize], pts[d as usize]);
                    pts.push([(p[0] + q[0]) / 2.0, (p[1] + q[1]) / 2.0, 0.0]);
                    let m = (pts.len() - 1) as i32;
                    faces.push(vec![a, b, c, m, d]);
                }
            }
        }
    }
    ("floor", pts, faces)
}

/// A sphere sliding and rolling (with friction) across a floor: its
/// trajectory on an unstructured tessellation is the one-quad trajectory.
#[test]
fn rolling_across_a_tessellated_plane_is_the_single_plane_trajectory() {
    let (r, dt) = (0.002, 2e-6);
    let run = |n: usize| {
        let mut s = scene(&settings("rigid", 0.4, 0.5, dt), &[floor(n)]);
        let m = sphere_mass(r, 2500.0);
        let z0 = r - m * 9.81 / 1.0e4; // at static overlap
        add(
            &mut s,
            0,
            Vec3::new(0.01, 0.013, z0),
            2.0 * r,
            Vec3::new(0.3, 0.17, 0.0),
            Vec3::new(0.0, 0.0, 0.0),
        );
        s.finalise().expect("valid");
        let mut path = Vec::new();
        for _ in 0..1000 {
            s.evolve(100.0 * dt).expect("runs");
            assert_eq!(s.stats().wall_contacts, 1, "exactly one contact");
            path.push((s.particles.pos[0], s.particles.omega[0]));
        }
        path
    };
    let smooth = run(1);
    let meshed = run(12);
    let mut worst: Real = 0.0;
    for ((a, wa), (b, wb)) in smooth.iter().zip(&meshed) {
        worst = worst
            .max((a - b).norm() / r)
            .max((wa - wb).norm() * r / 0.3);
    }
    let travelled = (smooth.last().expect("ran").0 - smooth[0].0).norm();
    println!("travelled {travelled:.4} m over the meshed floor; largest deviation {worst:.2e} R");
    assert!(travelled > 0.04, "the sphere must cross many faces");
    assert!(worst < 1e-9, "deviation {worst:e} R");
}

/// A sphere at rest in a V-groove whose walls are inclined at alpha: each wall
/// carries N = m g / (2 cos alpha).
#[test]
fn v_groove_carries_the_static_load() {
    for alpha_deg in [20.0_f64, 30.0, 45.0] {
        let a = alpha_deg.to_radians();
        let (ca, sa) = (a.cos(), a.sin());
        let left = (
            "left",
            vec![
                [0.0, -1.0, 0.0],
                [-ca, -1.0, sa],
                [-ca, 1.0, sa],
                [0.0, 1.0, 0.0],
            ],
            vec![vec![0, 1, 2, 3]],
        );
        let right = (
            "right",
            vec![
                [0.0, -1.0, 0.0],
                [0.0, 1.0, 0.0],
                [ca, 1.0, sa],
                [ca, -1.0, sa],
            ],
            vec![vec![0, 1, 2, 3]],
        );
        let r = 0.002;
        let mut s = scene(&settings("rigid", 0.0, 0.3, 2e-6), &[left, right]);
        add(
            &mut s,
            0,
            Vec3::new(0.0, 0.0, r / ca + 1e-5),
            2.0 * r,
            Vec3::zeros(),
            Vec3::zeros(),
        );
        s.finalise().expect("valid");
        for _ in 0..200 {
            s.evolve(1e-3).expect("runs");
        }
        let m = sphere_mass(r, 2500.0);
        let expected = m * 9.81 / (2.0 * ca);
        let loads = s.patch_loads();
        assert_eq!(s.stats().wall_contacts, 2);
        for (k, name) in ["left", "right"].iter().enumerate() {
            let f = Vec3::new(loads[6 * k], loads[6 * k + 1], loads[6 * k + 2]).norm();
            println!(
                "alpha {alpha_deg}: {name} wall {f:.6e} N, m g / (2 cos alpha) = {expected:.6e} N"
            );
            assert!(
                (f - expected).abs() < 1e-3 * expected,
                "{name}: {f} vs {expected}"
            );
        }
    }
}

/// A frictionless sphere sliding off a convex edge: with RIGID the contact
/// force decreases continuously as the contact point goes from the face onto
/// the edge; with face interiors only it drops to zero at once, with the
/// sphere still overlapping the edge.
#[test]
fn sliding_over_a_convex_edge_keeps_the_force_continuous() {
    // a step: top face z = 0 for x < 0, side face x = 0 for z < 0 (domain outside the block)
    let step = (
        "step",
        vec![
            [-1.0, -1.0, 0.0],
            [-1.0, 1.0, 0.0],
            [0.0, 1.0, 0.0],
            [0.0, -1.0, 0.0],
            [0.0, 1.0, -1.0],
            [0.0, -1.0, -1.0],
        ],
        vec![vec![0, 1, 2, 3], vec![3, 2, 4, 5]],
    );
    let r = 0.002;
    let m = sphere_mass(r, 2500.0);
    let weight = m * 9.81;
    let largest_jump = |method: &str| {
        let mut s = scene(
            &settings(method, 0.0, 0.3, 1e-6),
            std::slice::from_ref(&step),
        );
        add(
            &mut s,
            0,
            Vec3::new(-0.004, 0.0, r - weight / 1.0e4),
            2.0 * r,
            Vec3::new(0.05, 0.0, 0.0),
            Vec3::zeros(),
        );
        s.finalise().expect("valid");
        let (mut previous, mut jump): (Real, Real) = (weight, 0.0);
        for _ in 0..200_000 {
            s.evolve(1e-6).expect("runs");
            let f = s.particles.force[0] - Vec3::new(0.0, 0.0, -weight);
            jump = jump.max((f.norm() - previous).abs());
            previous = f.norm();
            if s.particles.pos[0].z < -r {
                break;
            }
        }
        jump / weight
    };
    let rigid = largest_jump("rigid");
    let naive = largest_jump("faceInterior");
    println!("largest step-to-step change of the wall force / m g: RIGID {rigid:.2e}, face interiors {naive:.2e}");
    assert!(rigid < 0.02, "RIGID jump {rigid}");
    assert!(
        naive > 0.5,
        "face interiors should drop the contact abruptly ({naive})"
    );
}

/// The baselines on the same roll: face interiors are exact on a plane too,
/// glued spheres (radius R/2, pitch R/2) make the floor bumpy — the sphere
/// bounces and drifts off the smooth path.
#[test]
fn baselines_on_the_tessellated_plane() {
    let (r, dt) = (0.002, 2e-6);
    let m = sphere_mass(r, 2500.0);
    let run = |method: &str, n: usize| {
        let mut st = settings(method, 0.4, 0.5, dt);
        let lift = if method == "gluedSpheres" {
            st["walls"]["gluedSpheres"] =
                serde_json::json!({"radius": 0.5 * r, "spacing": 0.5 * r});
            0.5 * r
        } else {
            0.0
        };
        let mut s = scene(&st, &[floor(n)]);
        add(
            &mut s,
            0,
            Vec3::new(0.01, 0.013, r + lift - m * 9.81 / 1.0e4),
            2.0 * r,
            Vec3::new(0.3, 0.17, 0.0),
            Vec3::zeros(),
        );
        s.finalise().expect("valid");
        let (mut path, mut most) = (Vec::new(), 0);
        for _ in 0..500 {
            s.evolve(100.0 * dt).expect("runs");
            most = most.max(s.stats().wall_contacts);
            path.push(s.particles.pos[0] - Vec3::new(0.0, 0.0, lift));
        }
        (path, most)
    };
    let (smooth, _) = run("rigid", 1);
    for method in ["rigid", "faceInterior", "gluedSpheres"] {
        let (path, most) = run(method, 12);
        let dev = path
            .iter()
            .zip(&smooth)
            .map(|(a, b)| (a - b).norm() / r)
            .fold(0.0, Real::max);
        let z: Vec<Real> = path.iter().map(|p| p.z).collect();
        let bounce = (z.iter().copied().fold(Real::MIN, Real::max)
            - z.iter().copied().fold(Real::MAX, Real::min))
            / r;
        println!("{method:>13}: largest deviation from the smooth path {dev:.2e} R, height range {bounce:.2e} R, up to {most} wall contacts");
        match method {
            "gluedSpheres" => assert!(
                dev > 1e-3 && bounce > 1e-3,
                "glued spheres should show their bumps"
            ),
            _ => assert!(dev < 1e-9 && most == 1, "{method}: {dev}"),
        }
    }
}

/// A sphere set down at rest on a conveyor belt (the floor's surface moving
/// at V along x): friction drags it until it rolls without slip, at 2V/7.
#[test]
fn sphere_on_a_conveyor_belt_ends_rolling_at_two_sevenths_of_its_speed() {
    let (r, v_belt) = (0.002, 0.2);
    let mut st = settings("rigid", 0.4, 0.5, 2e-6);
    st["walls"]["motion"] =
        serde_json::json!({"floor": {"type": "translation", "velocity": [v_belt, 0.0, 0.0]}});
    let mut s = scene(&st, &[floor(6)]);
    let m = sphere_mass(r, 2500.0);
    add(
        &mut s,
        0,
        Vec3::new(0.01, 0.05, r - m * 9.81 / 1.0e4),
        2.0 * r,
        Vec3::zeros(),
        Vec3::zeros(),
    );
    s.finalise().expect("valid");
    for _ in 0..100 {
        s.evolve(1e-3).expect("runs");
    }
    let (v, w) = (s.particles.vel[0], s.particles.omega[0]);
    let slip = v.x - w.y * r - v_belt;
    println!(
        "final speed {:.6} m/s, 2V/7 = {:.6} m/s, slip {slip:.2e} m/s",
        v.x,
        2.0 * v_belt / 7.0
    );
    assert!(
        (v.x - 2.0 * v_belt / 7.0).abs() < 1e-3 * v_belt,
        "speed {}",
        v.x
    );
    assert!(slip.abs() < 1e-3 * v_belt);
}

#[test]
fn moving_geometry_and_unknown_patches_are_refused() {
    for (motion, expected) in [
        (
            serde_json::json!({"floor": {"type": "translation", "velocity": [0.0, 0.0, 0.1]}}),
            "not tangential",
        ),
        (
            serde_json::json!({"flor": {"type": "rotation", "origin": [0.0, 0.0, 0.0], "axis": [0.0, 0.0, 1.0], "omega": 1.0}}),
            "no wall patch of that name",
        ),
    ] {
        let mut st = settings("rigid", 0.4, 0.5, 2e-6);
        st["walls"]["motion"] = motion;
        let mut s = scene(&st, &[floor(1)]);
        add(
            &mut s,
            0,
            Vec3::new(0.05, 0.05, 0.01),
            0.004,
            Vec3::zeros(),
            Vec3::zeros(),
        );
        let e = s.finalise().unwrap_err().to_string();
        assert!(e.contains("walls.motion.") && e.contains(expected), "{e}");
    }
}

/// 150 frictional spheres tumbling in a rotating drum meshed as 48 x 4
/// quads (a faceted cylinder turning about its axis, end caps at rest): no
/// sphere ever gets through the wall, and the bed is carried up the rising side.
#[test]
fn rotating_faceted_drum_holds_its_tumbling_bed() {
    let (radius, length, sides) = (0.03, 0.02, 48);
    let mut pts = Vec::new();
    for k in 0..sides {
        let a = 2.0 * std::f64::consts::PI * k as Real / sides as Real;
        for j in 0..=4 {
            pts.push([radius * a.cos(), radius * a.sin(), length * j as Real / 4.0]);
        }
    }
    let id = |k: usize, j: usize| ((k % sides) * 5 + j) as i32;
    // outward normals (away from the axis, and out of the end caps)
    let faces: Vec<Vec<i32>> = (0..sides)
        .flat_map(|k| {
            (0..4).map(move |j| vec![id(k, j), id(k + 1, j), id(k + 1, j + 1), id(k, j + 1)])
        })
        .collect();
    let caps = {
        let bottom: Vec<i32> = (0..sides).rev().map(|k| id(k, 0)).collect();
        let top: Vec<i32> = (0..sides).map(|k| id(k, 4)).collect();
        vec![bottom, top]
    };
    let omega = 3.0; // rad/s about +z
    let mut st = settings("rigid", 0.5, 0.5, 5e-6);
    st["walls"]["motion"] = serde_json::json!({"drum": {"type": "rotation", "origin": [0.0, 0.0, 0.0], "axis": [0.0, 0.0, 1.0], "omega": omega}});
    let mut s = scene(&st, &[("drum", pts.clone(), faces), ("caps", pts, caps)]);
    // gravity along -y (the drum axis is horizontal, along z)
    s.set_gravity(Vec3::new(0.0, -9.81, 0.0));
    let d = 0.003;
    let mut n = 0;
    for a in 0..6 {
        for b in 0..5 {
            for c in 0..5 {
                let p = Vec3::new(
                    -0.009 + 0.0036 * a as Real,
                    -0.012 + 0.0036 * b as Real,
                    0.003 + 0.0036 * c as Real,
                );
                add(&mut s, n, p, d, Vec3::zeros(), Vec3::zeros());
                n += 1;
            }
        }
    }
    s.finalise().expect("valid");
    // distance of a centre from the faceted wall: the nearest facet line of
    // the convex polygon cross-section (facet k's mid-angle, inscribed radius)
    let inscribed = radius * (std::f64::consts::PI / sides as Real).cos();
    let to_wall = |p: &Vec3| {
        (0..sides)
            .map(|k| {
                let mid = 2.0 * std::f64::consts::PI * (k as Real + 0.5) / sides as Real;
                inscribed - (p.x * mid.cos() + p.y * mid.sin())
            })
            .fold(Real::INFINITY, Real::min)
    };
    let mut worst: Real = 0.0;
    for _ in 0..600 {
        s.evolve(1e-3).expect("runs");
        for p in &s.particles.pos {
            worst = worst.max(0.5 * d - to_wall(p));
        }
    }
    // the largest overlap an impact can make: a fall across the drum, v sqrt(m / k)
    let m = sphere_mass(0.5 * d, 2500.0);
    let bound = (2.0 * 9.81 * 2.0 * radius).sqrt() * (m / 1.0e4).sqrt();
    let mean_x = s.particles.pos.iter().map(|p| p.x).sum::<Real>() / n as Real;
    println!("deepest overlap of a sphere with the drum wall {worst:.3e} m (bound {bound:.3e} m); bed centre x {mean_x:.4} m");
    assert!(worst < bound, "a sphere went {worst} m into the wall");
    // turning counter-clockwise (seen from +z), the wall rising at x > 0 lifts the bed there
    assert!(mean_x > 0.002, "bed centre x {mean_x}");
    assert_eq!(s.particles.len(), n as usize);
}

/// A sphere rolling on a floor with rolling friction μ_r slows down at
/// (5/7) μ_r g (constant torque μ_r R m g against the rolling, friction
/// keeping it from slipping), stops at v0² / (2 a), and then stays at rest.
#[test]
fn rolling_friction_stops_a_rolling_sphere_at_five_sevenths_mu_r_g() {
    let (r, v0, mu_r) = (0.002, 0.1, 0.05);
    let mut st = settings("rigid", 0.5, 0.5, 2e-6);
    st["walls"]["rollingFriction"] = mu_r.into();
    let mut s = scene(&st, &[floor(4)]);
    let m = sphere_mass(r, 2500.0);
    let x0 = 0.02;
    add(
        &mut s,
        0,
        Vec3::new(x0, 0.05, r - m * 9.81 / 1.0e4),
        2.0 * r,
        Vec3::new(v0, 0.0, 0.0),
        Vec3::new(0.0, v0 / r, 0.0),
    );
    s.finalise().expect("valid");
    assert!(
        s.summary().contains("rolling friction 0.05"),
        "{}",
        s.summary()
    );
    let a = 5.0 / 7.0 * mu_r * 9.81;
    for _ in 0..100 {
        s.evolve(1e-3).expect("runs");
    }
    let v = s.particles.vel[0].x;
    let expected = v0 - a * 0.1;
    println!("speed at 0.1 s {v:.6} m/s, v0 - (5/7) mu_r g t = {expected:.6} m/s");
    assert!((v - expected).abs() < 0.01 * (v0 - expected), "speed {v}");
    for _ in 0..400 {
        s.evolve(1e-3).expect("runs");
    }
    let (x, v, w) = (
        s.particles.pos[0].x,
        s.particles.vel[0],
        s.particles.omega[0],
    );
    let stop = v0 * v0 / (2.0 * a);
    println!(
        "stopped after {:.6} m (v0^2 / 2a = {stop:.6} m), speed {:.2e}, spin {:.2e}",
        x - x0,
        v.norm(),
        w.norm()
    );
    assert!(
        ((x - x0) - stop).abs() < 0.01 * stop,
        "travelled {}",
        x - x0
    );
    assert!(
        v.norm() < 1e-5 && w.norm() * r < 1e-5,
        "still moving: {v:?} {w:?}"
    );
}
