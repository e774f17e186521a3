//! Initial particles against the walls: a sphere cutting into a wall by more
//! than `particles.overlapTolerance` is refused, and so is one whose centre
//! lies exactly on the wall, where contact detection has no normal (it is
//! half inside the wall); one touching the wall is taken.

use crate::common::{floor_scene, linear_settings};
use dem_core::math::{Real, Vec3};
use dem_core::Origin;

/// A floor scene with one sphere of 2 mm with its centre at height z.
fn one_sphere_at(z: Real) -> Result<(), String> {
    let mut s = floor_scene(&linear_settings(1e4, 0.9, 0.02), 0.05);
    s.add_particle(
        0,
        Vec3::new(0.001, 0.002, z),
        2e-3,
        Vec3::zeros(),
        Vec3::zeros(),
        Origin::Box {
            name: "bed".into(),
            index: 0,
        },
    )
    .map_err(|e| e.to_string())?;
    s.finalise().map_err(|e| e.to_string())
}

#[test]
fn a_centre_on_the_wall_is_refused() {
    let err = one_sphere_at(0.0).expect_err("a centre on the floor is refused");
    assert!(
        err.contains("has its centre on wall patch 'floor'"),
        "{err}"
    );
    assert!(err.contains("at least one radius (0.001 m)"), "{err}");
}

#[test]
fn a_centre_just_above_the_wall_overlaps_it() {
    let err = one_sphere_at(1e-12).expect_err("an overlap of a radius is refused");
    assert!(err.contains("overlaps wall patch 'floor'"), "{err}");
}

#[test]
fn a_sphere_touching_the_wall_is_taken() {
    one_sphere_at(1e-3).expect("a sphere resting on the floor is taken");
}
