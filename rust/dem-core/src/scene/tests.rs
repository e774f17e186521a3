//! Unit tests of the scene: the wall faces listed for each particle against
//! every face, and the wall springs the tasks carry against those stored.

use super::*;
use crate::math::SplitMix64;
use serde_json::json;

/// A closed box [0, l]² × [0, h], each side meshed as n × n quads with
/// points of its own (merged by RIGID), normals outward as OpenFOAM's.
fn gridded_box(s: &mut Scene, l: Real, h: Real, n: usize) {
    let sides = [
        ([0.0, 0.0, 0.0], [0.0, l, 0.0], [l, 0.0, 0.0]),
        ([0.0, 0.0, h], [l, 0.0, 0.0], [0.0, l, 0.0]),
        ([0.0, 0.0, 0.0], [0.0, 0.0, h], [0.0, l, 0.0]),
        ([l, 0.0, 0.0], [0.0, l, 0.0], [0.0, 0.0, h]),
        ([0.0, 0.0, 0.0], [l, 0.0, 0.0], [0.0, 0.0, h]),
        ([0.0, l, 0.0], [0.0, 0.0, h], [l, 0.0, 0.0]),
    ];
    let (mut points, mut offsets, mut labels) = (Vec::new(), vec![0], Vec::new());
    for (o, u, v) in sides {
        let (o, u, v) = (Vec3::from(o), Vec3::from(u), Vec3::from(v));
        let first = (points.len() / 3) as i32;
        for j in 0..=n {
            for i in 0..=n {
                let x = o + u * (i as Real / n as Real) + v * (j as Real / n as Real);
                points.extend_from_slice(&[x.x, x.y, x.z]);
            }
        }
        let at = |i: usize, j: usize| first + (j * (n + 1) + i) as i32;
        for j in 0..n {
            for i in 0..n {
                labels.extend([at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)]);
                offsets.push(labels.len() as i32);
            }
        }
    }
    s.add_wall_patch("box", &points, &offsets, &labels)
        .expect("valid box");
}

/// Check each particle's wall contacts of the last step against RIGID
/// over every face of the scene; returns how many there are.
fn assert_listed_contacts_are_those_of_every_face(s: &Scene) -> usize {
    let all: Vec<u32> = (0..s.walls.faces.len() as u32).collect();
    let mut full = Vec::new();
    let listed: Vec<_> = s.wall_out.contacts().collect();
    let p = &s.particles;
    let surface = s.rigid.as_ref().expect("rigid walls");
    let mut n_full = 0;
    for i in 0..p.len() {
        surface.contacts(&s.walls, &all, &p.pos[i], p.radius[i], &mut full);
        n_full += full.len();
        let mine: Vec<_> = listed.iter().filter(|c| c.particle as usize == i).collect();
        assert_eq!(mine.len(), full.len(), "particle {i} at {:?}", p.pos[i]);
        for c in &full {
            let tol = 1e-9 * p.radius[i];
            assert!(
                mine.iter().any(|m| (m.point - c.point).norm() < tol
                    && (m.overlap_fraction * 2.0 * p.radius[i] - c.overlap).abs() < tol),
                "particle {i}: {c:?} not listed"
            );
        }
    }
    n_full
}

/// 125 spheres of a hot granular gas of 1 mm (ids 0 to 124) under
/// gravity in a frictional box of 8 mm meshed as 20 × 20 quads a side,
/// finalised.
fn hot_gas_in_box() -> Scene {
    let law = json!({"contactModel": "linearSpringDashpot",
        "linearSpringDashpotCoeffs": {"stiffness": 200.0, "restitution": 0.3, "friction": 0.3}});
    let settings = json!({"solution": {"timeStepFraction": 0.05}, "particles": {"density": 2500.0},
        "collision": law, "walls": law, "injection": {"none": {"type": "file", "file": "unused"}}});
    let mut s = Scene::from_tree(&settings, DictSource::unnamed("test")).expect("valid settings");
    let (l, d) = (0.008, 0.001);
    gridded_box(&mut s, l, l, 20);
    s.set_gravity(Vec3::new(0.0, 0.0, -9.81));
    let mut rng = SplitMix64::new(7);
    let mut id = 0;
    for k in 0..5 {
        for j in 0..5 {
            for i in 0..5 {
                let x =
                    Vec3::new(i as Real, j as Real, k as Real) * (1.5 * d) + Vec3::repeat(0.9 * d);
                let v = Vec3::new(rng.next_unit(), rng.next_unit(), rng.next_unit())
                    - Vec3::repeat(0.5);
                let origin = Origin::Box {
                    name: "gas".into(),
                    index: id as usize,
                };
                s.add_particle(id, x, d, v * 0.6, Vec3::zeros(), origin)
                    .expect("valid particle");
                id += 1;
            }
        }
    }
    s.finalise().expect("valid scene");
    s
}

/// The wall contacts found through the faces listed near each particle
/// (kept from build to build while it stays, renumbered with the
/// particles, and often only the planes under it) are those of the full
/// RIGID detection over every face of the box, at every step: spheres of
/// a hot granular gas under gravity in a box of fine faces, hitting its
/// sides, edges and corners at all speeds; then with half of them
/// removed, then none.
#[test]
fn listed_wall_contacts_are_those_of_every_face() {
    let mut s = hot_gas_in_box();
    let id = 125;
    let (mut touching, mut kept) = (0, 0);
    for _ in 0..1500 {
        s.evolve(5.0 * s.dt).expect("stable");
        let build = s.pairs.builds as u32;
        kept += s.wall_listed_from.iter().filter(|f| f.1 != build).count();
        touching += assert_listed_contacts_are_those_of_every_face(&s);
    }
    // particles removed (renumbered): the rest listed anew, then none
    let gone: Vec<i64> = (0..id).step_by(2).collect();
    assert_eq!(s.remove_ids(&gone), gone.len());
    for _ in 0..50 {
        s.evolve(5.0 * s.dt).expect("stable");
        assert_listed_contacts_are_those_of_every_face(&s);
    }
    let rest: Vec<i64> = (1..id).step_by(2).collect();
    assert_eq!(s.remove_ids(&rest), rest.len());
    s.evolve(5.0 * s.dt).expect("no particles");
    assert_eq!(s.wall_out.n_contacts(), 0);
    // every step has wall contacts, and most particles keep their listing
    assert!(touching > 30_000 && kept > 125 * 1000, "{touching} {kept}");
}

/// The wall springs a run of steps carries from step to step in the
/// wall pass's tasks are those it would find in the particles' list,
/// which a run of one step reads: 2000 steps at once and 2000 runs of a
/// step give the same particles and wall springs to the last bit.
#[test]
fn wall_springs_carried_by_the_tasks_are_those_stored() {
    let (mut at_once, mut one_by_one) = (hot_gas_in_box(), hot_gas_in_box());
    let dt = at_once.dt;
    at_once.evolve(2000.0 * dt).expect("stable");
    for _ in 0..2000 {
        one_by_one.evolve(dt).expect("stable");
    }
    assert_eq!(at_once.times.steps, one_by_one.times.steps);
    let bits = |s: &Scene| -> Vec<u64> {
        let p = &s.particles;
        p.pos
            .iter()
            .chain(&p.vel)
            .chain(&p.omega)
            .flat_map(|x| x.iter().map(|c| c.to_bits()))
            .collect()
    };
    assert!(bits(&at_once) == bits(&one_by_one));
    let (walls_at_once, walls_one_by_one) =
        (at_once.contact_history().1, one_by_one.contact_history().1);
    // (frictional contacts at the end, with springs that slid)
    let sliding = walls_at_once.iter().filter(|w| w.xi.norm() > 0.0).count();
    assert!(sliding >= 5, "{sliding} wall springs");
    assert_eq!(walls_at_once, walls_one_by_one);
}
