//! The engine's side of the gas coupling: the momentum it reports receiving
//! from the gas is the momentum its particles gained, and a sphere in still
//! gas settles at the terminal velocity of its drag law.

use crate::common::boxed_scene;
use dem_core::math::{Real, Vec3};
use dem_core::GasProperties;
use dem_core::Origin;
use dem_core::Scene;
use serde_json::json;
use std::f64::consts::PI;

const AIR: GasProperties = GasProperties {
    density: 1.2,
    viscosity: 1.8e-5,
};

fn gas_settings(drag: &str) -> serde_json::Value {
    let law = json!({"contactModel": "linearSpringDashpot",
        "linearSpringDashpotCoeffs": {"stiffness": 200.0, "restitution": 0.8, "friction": 0.3}});
    json!({
        "particles": {"density": 2500.0},
        "collision": law,
        "walls": law,
        "injection": {"none": {"type": "file", "file": "unused"}},
        "gas": {"dragModel": drag}
    })
}

fn origin(i: usize) -> Origin {
    Origin::Box {
        name: "test".into(),
        index: i,
    }
}

/// A bed of spheres in a closed box, blown upwards by a gas whose velocity
/// and void fraction vary from particle to particle, with friction, walls
/// and gravity: over many fluid steps the particles' momentum changes by
/// exactly gravity + wall impulse + what the engine says the gas gave.
#[test]
fn momentum_from_the_gas_is_what_the_particles_gain() {
    for drag in ["ErgunWenYu", "DiFelice", "Beetstra"] {
        let mut s = boxed_scene(&gas_settings(drag), 0.02, 0.04);
        s.set_gravity(Vec3::new(0.0, 0.0, -9.81));
        s.set_gas_properties(AIR).expect("valid gas");
        let d = 2e-3;
        let mut k = 0;
        for a in 0..8 {
            for b in 0..8 {
                for c in 0..4 {
                    let pos = Vec3::new(
                        1.5e-3 + 2.2e-3 * a as Real,
                        1.5e-3 + 2.2e-3 * b as Real,
                        1.2e-3 + 2.1e-3 * c as Real,
                    );
                    s.add_particle(k, pos, d, Vec3::zeros(), Vec3::zeros(), origin(k as usize))
                        .expect("valid particle");
                    k += 1;
                }
            }
        }
        s.finalise().expect("valid scene");
        let dt_fluid = 5e-4;
        let mass: Real = s.particles.mass.iter().sum();
        let g = Vec3::new(0.0, 0.0, -9.81);
        let (mut gained, mut expected) = (Vec3::zeros(), Vec3::zeros());
        for step in 0..200 {
            let n = s.particles.len();
            let mut u = Vec::with_capacity(n);
            let mut grad = Vec::with_capacity(n);
            let mut eps = Vec::with_capacity(n);
            for i in 0..n {
                let x = s.particles.pos[i];
                u.push(Vec3::new(0.1 * (x.y * 300.0).sin(), 0.0, 1.5 + 20.0 * x.x));
                grad.push(Vec3::new(0.0, 0.0, -2000.0 - 1e5 * x.z));
                eps.push(0.45 + 0.5 * (x.z / 0.04).min(1.0));
            }
            let before = s.momentum();
            s.set_gas_state(&u, &grad, &eps).expect("valid gas state");
            s.evolve(dt_fluid).expect("runs");
            // the gas solve changed the gas velocity by this much
            let du: Vec<Vec3> = (0..n)
                .map(|i| {
                    Vec3::new(
                        0.0,
                        1e-3 * (step as Real).cos(),
                        -0.01 * i as Real / n as Real,
                    )
                })
                .collect();
            s.apply_drag_correction(&du, dt_fluid).expect("sizes agree");
            let from_gas = s.gas_momentum();
            let walls: Vec3 = s
                .patch_loads()
                .chunks(6)
                .map(|l| -Vec3::new(l[0], l[1], l[2]) * dt_fluid)
                .sum();
            gained += s.momentum() - before;
            expected += g * (mass * dt_fluid) + walls + from_gas.drag + from_gas.pressure;
        }
        let scale = mass * 9.81 * 200.0 * dt_fluid;
        let err = (gained - expected).norm() / scale;
        assert!(
            err < 1e-12,
            "{drag}: gained {gained:?}, expected {expected:?}, relative {err:e}"
        );
        // and the bed really was pushed around by the gas
        assert!(gained.norm() > 1e-3 * scale, "{drag}: {gained:?}");
    }
}

/// Terminal velocity by bisection on the force balance of a single sphere
/// in still air (eps = 1): (pi/8) Cd(Re) rho d^2 v^2 = (rho_p − rho) V g,
/// with Cd the law's single-sphere form. Written here independently of the
/// engine's drag module.
fn terminal_velocity(d: Real, rho_p: Real, cd: impl Fn(Real) -> Real) -> Real {
    let weight = (rho_p - AIR.density) * PI / 6.0 * d.powi(3) * 9.81;
    let drag = |v: Real| {
        let re = AIR.density * v * d / AIR.viscosity;
        PI / 8.0 * cd(re) * AIR.density * d * d * v * v
    };
    let (mut lo, mut hi) = (1e-9, 100.0);
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if drag(mid) < weight {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    0.5 * (lo + hi)
}

/// One sphere released in still air, coupled every 1 ms with the
/// hydrostatic pressure gradient: it reaches the terminal velocity of its
/// drag law (Wen–Yu at eps = 1 is Schiller–Naumann).
#[test]
fn a_settling_sphere_reaches_the_terminal_velocity() {
    let schiller_naumann = |re: Real| {
        if re < 1000.0 {
            24.0 / re * (1.0 + 0.15 * re.powf(0.687))
        } else {
            0.44
        }
    };
    let di_felice = |re: Real| (0.63 + 4.8 / re.sqrt()).powi(2);
    for (drag, d) in [
        ("ErgunWenYu", 1e-4),
        ("ErgunWenYu", 1e-3),
        ("DiFelice", 5e-4),
    ] {
        let v_t = if drag == "DiFelice" {
            terminal_velocity(d, 2500.0, di_felice)
        } else {
            terminal_velocity(d, 2500.0, schiller_naumann)
        };
        let mut s: Scene = boxed_scene(&gas_settings(drag), 0.1, 100.0);
        s.set_gravity(Vec3::new(0.0, 0.0, -9.81));
        s.set_gas_properties(AIR).expect("valid gas");
        s.add_particle(
            0,
            Vec3::new(0.05, 0.05, 99.0),
            d,
            Vec3::zeros(),
            Vec3::zeros(),
            origin(0),
        )
        .expect("valid particle");
        s.finalise().expect("valid scene");
        let hydrostatic = Vec3::new(0.0, 0.0, -AIR.density * 9.81);
        let dt_fluid = 1e-3;
        let steps = (20.0 * v_t / 9.81 / dt_fluid) as usize + 100;
        for _ in 0..steps {
            s.set_gas_state(&[Vec3::zeros()], &[hydrostatic], &[1.0])
                .expect("valid gas state");
            s.evolve(dt_fluid).expect("runs");
        }
        let v = -s.particles.vel[0].z;
        assert!(
            (v - v_t).abs() < 1e-6 * v_t,
            "{drag} d {d}: {v} m/s against {v_t} m/s"
        );
    }
}

/// Without a gas dictionary there is no gas state at all, and asking for one is an error.
#[test]
fn a_dem_only_scene_carries_no_gas() {
    let mut settings = gas_settings("ErgunWenYu");
    settings.as_object_mut().expect("object").remove("gas");
    let mut s = boxed_scene(&settings, 0.01, 0.01);
    s.add_particle(
        0,
        Vec3::repeat(0.005),
        1e-3,
        Vec3::zeros(),
        Vec3::zeros(),
        origin(0),
    )
    .expect("valid particle");
    assert!(s.particles.gas.is_empty());
    assert!(s.set_gas_properties(AIR).is_err());
    s.finalise().expect("valid scene");
    assert!(s
        .set_gas_state(&[Vec3::zeros()], &[Vec3::zeros()], &[1.0])
        .is_err());
    assert!(
        s.summary().contains("gas phase          : off"),
        "{}",
        s.summary()
    );
}

/// Bad gas dictionaries name the entry and what is allowed.
#[test]
fn gas_entries_are_checked() {
    use dem_core::DictSource;
    let cases = [
        (json!({"dragModel": "Stokes"}), "gas.dragModel: unknown"),
        (
            json!({"dragModel": "ErgunWenYu", "interpolation": "linear"}),
            "gas.interpolation",
        ),
        (
            json!({"dragModel": "ErgunWenYu", "voidFraction": {"method": "diffusion"}}),
            "gas.voidFraction.smoothingLength",
        ),
        (
            json!({"dragModel": "ErgunWenYu", "voidFraction": {"minimum": 1.2}}),
            "gas.voidFraction.minimum",
        ),
        (
            json!({"dragModel": "ErgunWenYu", "voidFraction": {"mehtod": "hostCell"}}),
            "gas.voidFraction.mehtod",
        ),
    ];
    for (gas, expected) in cases {
        let mut settings = gas_settings("ErgunWenYu");
        settings["gas"] = gas;
        let e = Scene::from_tree(&settings, DictSource::unnamed("constant/demProperties"))
            .expect_err("refused");
        assert!(e.to_string().contains(expected), "{e}");
    }
}
