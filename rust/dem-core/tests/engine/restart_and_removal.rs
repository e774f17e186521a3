//! A restart takes the overlaps of its written state as they are: they are
//! the contacts the particles were in. The same overlaps in fresh input are
//! refused (`particles.overlapTolerance`), and so is a fresh particle
//! overlapping a restarted one. Removing particles that are not there
//! leaves the pair list as it is.

use crate::common::{floor_scene, linear_settings};
use dem_core::math::Vec3;
use dem_core::Origin;

/// Two spheres of 2 mm overlapping by 2 % of the diameter, resting on the
/// floor with 3 % overlap, each with `origin(k)`; a third, `third`, apart.
fn overlapping_pair(origin: impl Fn(usize) -> Origin, third: Origin) -> Result<(), String> {
    let mut s = floor_scene(&linear_settings(1e4, 0.9, 0.02), 0.05);
    let d = 2e-3;
    let z = 0.5 * d * (1.0 - 0.06);
    for (k, x) in [0.0, 0.98 * d].into_iter().enumerate() {
        s.add_particle(
            k as i64,
            Vec3::new(x, 0.0, z),
            d,
            Vec3::zeros(),
            Vec3::zeros(),
            origin(k),
        )
        .map_err(|e| e.to_string())?;
    }
    s.add_particle(
        2,
        Vec3::new(0.5 * d, 0.0, 1.4 * d),
        d,
        Vec3::zeros(),
        Vec3::zeros(),
        third,
    )
    .map_err(|e| e.to_string())?;
    s.finalise().map_err(|e| e.to_string())
}

fn fresh(index: usize) -> Origin {
    Origin::Box {
        name: "bed".into(),
        index,
    }
}

#[test]
fn restart_accepts_its_contacts_fresh_input_does_not() {
    let restart = |index| Origin::Restart { index };
    // the third sphere touches neither: only the pair and the floor matter
    overlapping_pair(restart, Origin::Restart { index: 2 }).expect("a restart's contacts pass");
    let fresh_err = overlapping_pair(fresh, fresh(2)).expect_err("fresh overlaps are refused");
    assert!(
        fresh_err.contains("initial particles overlap"),
        "{fresh_err}"
    );
    assert!(fresh_err.contains("overlapTolerance"), "{fresh_err}");
}

#[test]
fn fresh_particle_overlapping_a_restarted_one_is_refused() {
    let mut s = floor_scene(&linear_settings(1e4, 0.9, 0.02), 0.05);
    let d = 2e-3;
    let origins = [Origin::Restart { index: 0 }, fresh(0)];
    for (k, origin) in origins.into_iter().enumerate() {
        s.add_particle(
            k as i64,
            Vec3::new(k as f64 * 0.9 * d, 0.0, d),
            d,
            Vec3::zeros(),
            Vec3::zeros(),
            origin,
        )
        .expect("valid particle");
    }
    let err = s
        .finalise()
        .expect_err("a fresh overlap is refused")
        .to_string();
    assert!(err.contains("restart cloud particle 0"), "{err}");
    assert!(err.contains("injection.bed particle 0"), "{err}");
}

/// The solver asks to remove the particles that left after every fluid
/// step, mostly with none: the pair list (and the contacts' history) stays
/// as it is unless a particle really goes.
#[test]
fn removing_nothing_keeps_the_pair_list() {
    let mut s = floor_scene(&linear_settings(1e4, 0.9, 0.02), 0.05);
    let d = 2e-3;
    for k in 0..4 {
        crate::common::add(
            &mut s,
            k,
            Vec3::new(k as f64 * 1.5 * d, 0.0, 0.5 * d),
            d,
            Vec3::zeros(),
            Vec3::zeros(),
        );
    }
    s.finalise().expect("valid scene");
    s.evolve(10.0 * s.time_step()).expect("steps");
    let builds = s.neighbour_builds();
    assert_eq!(s.remove_ids(&[]), 0);
    assert_eq!(s.remove_ids(&[17, -3]), 0);
    s.evolve(10.0 * s.time_step()).expect("steps");
    assert_eq!(s.neighbour_builds(), builds, "no particle went: no rebuild");
    assert_eq!(s.remove_ids(&[17, 2]), 1);
    s.evolve(10.0 * s.time_step()).expect("steps");
    assert_eq!(
        s.neighbour_builds(),
        builds + 1,
        "a particle went: one rebuild"
    );
}
