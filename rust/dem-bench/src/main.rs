//! `dem-settle`: the controlled settling case of `shared/peers` on our engine.
//!
//! Reads the same LAMMPS data file as LAMMPS and LIGGGHTS (atoms: id type
//! diameter density x y z; optional Velocities: id vx vy vz wx wy wz), uses the
//! same parameters (`params.in`: linear spring 25 N/m, e 0.9, μ 0.3,
//! dt = t_c/50, box of side 20 d with floor, open top), runs NSTEPS steps and
//! prints particle-steps per second and the final statistics that the peers
//! print: particle–particle contacts, mean and largest overlap over d,
//! translational and rotational kinetic energy; then the time of each pass
//! and the threads' waiting in the pair pass (thread-seconds outside its
//! tasks, by round).
//!
//! usage: dem-settle DATAFILE NSTEPS [--threads N] [--faces-per-side K]

use dem_core::math::{Real, Vec3};
use dem_core::Origin;
use dem_core::{DictSource, Scene};
use serde_json::json;
use std::f64::consts::PI;
use std::time::Instant;

/// The peers' parameters (params.in), derived the same way.
struct Params {
    rho: Real,
    e: Real,
    mu: Real,
    kn: Real,
    dt: Real,
    wall: Real,
    /// Restitution of a wall contact with the peers' damping per unit reduced mass.
    e_wall: Real,
}

fn params() -> Params {
    let (d, rho, e, mu, kn) = (1.0e-3, 2500.0, 0.9, 0.3, 25.0);
    let m = rho * PI / 6.0 * d * d * d;
    let meff = 0.5 * m;
    let w0 = (kn / meff).sqrt();
    let zeta = -(e as Real).ln() / (PI * PI + (e as Real).ln().powi(2)).sqrt();
    let tc = PI / (w0 * (1.0 - zeta * zeta).sqrt());
    // LAMMPS damps F = -m_eff gamma_n v_n with gamma_n = 2 zeta w0 for walls too
    // (m_eff = m): our restitution-based dashpot 2 zeta_w sqrt(m k) matches that
    // when zeta_w = sqrt(2) zeta.
    let zeta_w = 2.0_f64.sqrt() * zeta;
    let e_wall = (-PI * zeta_w / (1.0 - zeta_w * zeta_w).sqrt()).exp();
    Params {
        rho,
        e,
        mu,
        kn,
        dt: tc / 50.0,
        wall: 20.0 * d,
        e_wall,
    }
}

struct Data {
    id: Vec<i64>,
    diameter: Vec<Real>,
    pos: Vec<Vec3>,
    vel: Vec<Vec3>,
    omega: Vec<Vec3>,
    zhi: Real,
}

fn read_data(path: &str) -> Result<Data, String> {
    let text = std::fs::read_to_string(path).map_err(|e| format!("{path}: {e}"))?;
    let mut data = Data {
        id: vec![],
        diameter: vec![],
        pos: vec![],
        vel: vec![],
        omega: vec![],
        zhi: 0.0,
    };
    let mut section = "";
    let mut index = std::collections::HashMap::new();
    for line in text.lines() {
        let line = line.split('#').next().unwrap_or("").trim();
        if line.is_empty() {
            continue;
        }
        if line.ends_with("zlo zhi") {
            data.zhi = line
                .split_whitespace()
                .nth(1)
                .and_then(|w| w.parse().ok())
                .unwrap_or(0.0);
            continue;
        }
        if line.chars().next().is_some_and(|c| c.is_alphabetic()) {
            section = if line.starts_with("Atoms") {
                "atoms"
            } else if line.starts_with("Velocities") {
                "velocities"
            } else {
                "other"
            };
            continue;
        }
        let w: Vec<Real> = line
            .split_whitespace()
            .filter_map(|x| x.parse().ok())
            .collect();
        match section {
            "atoms" if w.len() >= 7 => {
                index.insert(w[0] as i64, data.id.len());
                data.id.push(w[0] as i64);
                data.diameter.push(w[2]);
                data.pos.push(Vec3::new(w[4], w[5], w[6]));
                data.vel.push(Vec3::zeros());
                data.omega.push(Vec3::zeros());
            }
            "velocities" if w.len() >= 7 => {
                if let Some(&i) = index.get(&(w[0] as i64)) {
                    data.vel[i] = Vec3::new(w[1], w[2], w[3]);
                    data.omega[i] = Vec3::new(w[4], w[5], w[6]);
                }
            }
            _ => {}
        }
    }
    if data.id.is_empty() {
        return Err(format!("{path}: no Atoms"));
    }
    Ok(data)
}

/// The box: floor z = 0 and four side walls up to `top`, each side split into
/// `k` x `k` quads (k = 1: 5 faces).
fn add_box(scene: &mut Scene, l: Real, top: Real, k: usize) -> Result<(), String> {
    // (origin, u, v): faces spanned by u and v with outward normal u x v
    let sides: [(Vec3, Vec3, Vec3); 5] = [
        (
            Vec3::zeros(),
            Vec3::new(0.0, l, 0.0),
            Vec3::new(l, 0.0, 0.0),
        ), // floor, normal -z
        (
            Vec3::zeros(),
            Vec3::new(0.0, 0.0, top),
            Vec3::new(0.0, l, 0.0),
        ), // x = 0, normal -x
        (
            Vec3::new(l, 0.0, 0.0),
            Vec3::new(0.0, l, 0.0),
            Vec3::new(0.0, 0.0, top),
        ), // x = l, +x
        (
            Vec3::zeros(),
            Vec3::new(l, 0.0, 0.0),
            Vec3::new(0.0, 0.0, top),
        ), // y = 0, normal -y
        (
            Vec3::new(0.0, l, 0.0),
            Vec3::new(0.0, 0.0, top),
            Vec3::new(l, 0.0, 0.0),
        ), // y = l, +y
    ];
    let (mut pts, mut offsets, mut labels) = (Vec::new(), vec![0i32], Vec::new());
    for (o, u, v) in sides {
        for a in 0..k {
            for b in 0..k {
                let base = (pts.len() / 3) as i32;
                for (da, db) in [(0, 0), (1, 0), (1, 1), (0, 1)] {
                    let p =
                        o + u * ((a + da) as Real / k as Real) + v * ((b + db) as Real / k as Real);
                    pts.extend_from_slice(&[p.x, p.y, p.z]);
                }
                labels.extend_from_slice(&[base, base + 1, base + 2, base + 3]);
                offsets.push(labels.len() as i32);
            }
        }
    }
    scene
        .add_wall_patch("box", &pts, &offsets, &labels)
        .map_err(|e| e.to_string())
}

fn main() {
    if let Err(e) = run() {
        eprintln!("dem-settle: {e}");
        std::process::exit(1);
    }
}

fn run() -> Result<(), String> {
    let args: Vec<String> = std::env::args().collect();
    if args.len() < 3 {
        return Err(
            "usage: dem-settle DATAFILE NSTEPS [--threads N] [--faces-per-side K] [--hertz E]"
                .into(),
        );
    }
    let nsteps: usize = args[2]
        .parse()
        .map_err(|_| "NSTEPS must be a whole number")?;
    // the value after option `name`, when given and readable
    let opt = |name: &str| {
        args.iter()
            .position(|a| a == name)
            .and_then(|i| args.get(i + 1))
    };
    let whole = |name: &str, default: usize| -> usize {
        opt(name).and_then(|v| v.parse().ok()).unwrap_or(default)
    };
    let (threads, k) = (whole("--threads", 1), whole("--faces-per-side", 1));
    // --hertz E: Hertz-Mindlin with Young's modulus E [Pa] instead of the
    // peers' linear law (E = 6e5 gives about the same stiffness at the dense
    // state's overlaps), to time the law our gas-solid cases use
    let hertz: Option<Real> = opt("--hertz").and_then(|v| v.parse().ok());
    let p = params();
    let data = read_data(&args[1])?;
    let mut scene = peers_scene(&p, &data, &args[1], threads, k, hertz)?;
    let start = Instant::now();
    scene
        .evolve(nsteps as Real * p.dt)
        .map_err(|e| e.to_string())?;
    let seconds = start.elapsed().as_secs_f64();
    let n = data.id.len();
    println!(
        "engine rigid-dem threads {threads} particles {n} steps {nsteps} faces {}",
        5 * k * k
    );
    println!("seconds {seconds:.4}");
    println!(
        "particle_steps_per_second {:.4e}",
        (n * nsteps) as Real / seconds
    );
    print_state(&scene);
    Ok(())
}

/// The peers' scene: their settings, the box of `k` × `k` faces a side, the
/// particles of `data` (read from `file`), ready to evolve.
fn peers_scene(
    p: &Params,
    data: &Data,
    file: &str,
    threads: usize,
    k: usize,
    hertz: Option<Real>,
) -> Result<Scene, String> {
    let law = |e: Real| match hertz {
        None => json!({"contactModel": "linearSpringDashpot", "linearSpringDashpotCoeffs": {
            "stiffness": p.kn, "restitution": e, "friction": p.mu,
            "tangentialStiffness": 2.0 / 7.0 * p.kn, "tangentialDamping": 0.5}}),
        Some(young) => json!({"contactModel": "hertzMindlin", "hertzMindlinCoeffs": {
            "youngsModulus": young, "poissonsRatio": 0.3, "restitution": e,
            "friction": p.mu}}),
    };
    let settings = json!({
        "solution": {"timeStep": p.dt, "skin": 0.1, "threads": threads},
        // a settled (dense) state overlaps by a few per cent of d
        "particles": {"density": p.rho, "overlapTolerance": 0.2},
        "collision": law(p.e),
        "walls": law(p.e_wall),
        "injection": {"peers": {"type": "file", "file": "unused"}}
    });
    let mut scene = Scene::from_tree(&settings, DictSource::unnamed("dem-settle"))
        .map_err(|e| e.to_string())?;
    add_box(&mut scene, p.wall, data.zhi.max(p.wall), k)?;
    scene.set_gravity(Vec3::new(0.0, 0.0, -9.81));
    for i in 0..data.id.len() {
        let origin = Origin::File {
            file: file.to_string(),
            line: i,
        };
        scene
            .add_particle(
                data.id[i],
                data.pos[i],
                data.diameter[i],
                data.vel[i],
                data.omega[i],
                origin,
            )
            .map_err(|e| e.to_string())?;
    }
    scene.finalise().map_err(|e| e.to_string())?;
    Ok(scene)
}

/// The final state's statistics, its hash and the passes' times, one per line.
fn print_state(scene: &Scene) {
    let st = scene.stats();
    let ps = &scene.particles;
    let ke: Real = (0..ps.len())
        .map(|i| 0.5 * ps.mass[i] * ps.vel[i].norm_squared())
        .sum();
    let rke: Real = (0..ps.len())
        .map(|i| 0.5 * ps.inertia[i] * ps.omega[i].norm_squared())
        .sum();
    let zmax = ps.pos.iter().map(|x| x.z).fold(Real::MIN, Real::max);
    println!("pair_contacts {}", st.pair_contacts);
    println!("wall_contacts {}", st.wall_contacts);
    println!(
        "mean_overlap_fraction {:.6e}",
        st.mean_pair_overlap_fraction
    );
    println!("max_overlap_fraction {:.6e}", st.max_overlap_fraction);
    println!("kinetic_energy {ke:.6e}");
    println!("rotational_energy {rke:.6e}");
    println!("zmax {zmax:.6e}");
    println!("neighbour_builds {}", scene.neighbour_builds());
    // FNV-1a over the bits of every centre and velocity, in id order: equal
    // hashes mean bitwise-equal states (threads, runs, code changes)
    let mut order: Vec<usize> = (0..ps.len()).collect();
    order.sort_by_key(|&i| ps.id[i]);
    let mut hash: u64 = 0xcbf2_9ce4_8422_2325;
    for &i in &order {
        for x in ps.pos[i].iter().chain(ps.vel[i].iter()) {
            hash = (hash ^ x.to_bits()).wrapping_mul(0x0100_0000_01b3);
        }
    }
    println!("state_hash {hash:016x}");
    let t = scene.pass_times();
    println!(
        "pass_seconds neighbour {:.4} pairs {:.4} walls {:.4} integration {:.4} wall_listing {:.4}",
        t.neighbour.as_secs_f64(),
        t.pair.as_secs_f64(),
        t.wall.as_secs_f64(),
        t.integrate.as_secs_f64(),
        t.wall_listing.as_secs_f64()
    );
    // the threads' time outside the pair pass's tasks, summed over threads
    println!(
        "thread_waits_seconds first_round {:.4} closing {:.4}",
        t.pair_waits.first_round.as_secs_f64(),
        t.pair_waits.closing.as_secs_f64()
    );
}
