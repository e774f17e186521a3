//! Prescribed motion of wall patches whose surface moves within itself.
//!
//! A rotating drum (a surface of revolution turning about its axis) or a
//! conveyor belt (a plane sliding along itself) keeps its geometry while its
//! material moves: the contact sees the wall velocity at the contact point.
//! Motions that move the geometry (a vibrating plate) are refused for now.
//!
//! Example: `walls { motion { drum { type rotation; origin (0 0 0); axis (0 0 1); omega 6.28; }
//!                           belt { type translation; velocity (0.5 0 0); } } ... }`

use super::wall_set::WallSet;
use crate::config::{ConfigError, DictSource};
use crate::math::{Real, Vec3};
use serde::Deserialize;
use serde_json::Value;

/// How a wall patch's surface moves.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub enum WallMotion {
    /// At rest.
    #[default]
    Fixed,
    /// Sliding along itself at `velocity` [m/s].
    Translation {
        /// Surface velocity [m/s].
        velocity: Vec3,
    },
    /// Turning about the axis through `origin` along unit `axis` at `omega` [rad/s].
    Rotation {
        /// A point of the axis [m].
        origin: Vec3,
        /// Unit axis.
        axis: Vec3,
        /// Angular speed [rad/s], right-handed about `axis`.
        omega: Real,
    },
}

#[derive(Deserialize)]
#[serde(rename_all = "camelCase", deny_unknown_fields)]
struct TranslationSettings {
    velocity: [Real; 3],
}

#[derive(Deserialize)]
#[serde(rename_all = "camelCase", deny_unknown_fields)]
struct RotationSettings {
    origin: [Real; 3],
    axis: [Real; 3],
    omega: Real,
}

impl WallMotion {
    /// Angular velocity of the wall [rad/s] (zero unless it turns).
    pub fn angular_velocity(&self) -> Vec3 {
        match *self {
            WallMotion::Rotation { axis, omega, .. } => axis * omega,
            _ => Vec3::zeros(),
        }
    }

    /// Velocity of the wall's surface at `point` [m/s].
    pub fn velocity_at(&self, point: &Vec3) -> Vec3 {
        match *self {
            WallMotion::Fixed => Vec3::zeros(),
            WallMotion::Translation { velocity } => velocity,
            WallMotion::Rotation {
                origin,
                axis,
                omega,
            } => (axis * omega).cross(&(point - origin)),
        }
    }

    /// A translation from its entries `rest` (all but `type`) at `path`.
    pub fn read_translation(
        rest: &Value,
        path: &str,
        src: &DictSource,
    ) -> Result<Self, ConfigError> {
        let t: TranslationSettings = src.parse(rest, path)?;
        Ok(WallMotion::Translation {
            velocity: Vec3::from(t.velocity),
        })
    }

    /// A rotation from its entries `rest` (all but `type`) at `path`.
    pub fn read_rotation(rest: &Value, path: &str, src: &DictSource) -> Result<Self, ConfigError> {
        let r: RotationSettings = src.parse(rest, path)?;
        let axis = Vec3::from(r.axis)
            .try_normalize(0.0)
            .ok_or_else(|| src.bad_value(&format!("{path}.axis"), "must not be zero"))?;
        Ok(WallMotion::Rotation {
            origin: Vec3::from(r.origin),
            axis,
            omega: r.omega,
        })
    }
}

/// Check that each moving patch exists and moves within its own surface:
/// the wall velocity is tangential at the centre of every face (to 1e-6 of
/// its magnitude).
pub fn check_motions(
    walls: &WallSet,
    motions: &[(String, WallMotion)],
    src: &DictSource,
) -> Result<Vec<WallMotion>, ConfigError> {
    let mut per_patch = vec![WallMotion::Fixed; walls.patch_names.len()];
    for (name, motion) in motions {
        let path = format!("walls.motion.{name}");
        let patch = walls
            .patch_names
            .iter()
            .position(|n| n == name)
            .ok_or_else(|| {
                src.bad_value(
                    &path,
                    format!(
                        "no wall patch of that name; wall patches: ({})",
                        walls.patch_names.join(" ")
                    ),
                )
            })?;
        for (fi, face) in walls
            .faces
            .iter()
            .enumerate()
            .filter(|(_, f)| f.patch == patch)
        {
            // NOTE: checked at face centres: a faceted drum's facets are tangent
            // to the rotation there, though not at their corners.
            let u = motion.velocity_at(&face.centre);
            if u.norm() > 0.0 && u.dot(&face.normal).abs() > 1e-6 * u.norm() {
                return Err(src.bad_value(
                    &path,
                    format!(
                        "the motion is not tangential to the patch at face {fi}: moving geometry \
                         (a vibrating or translating wall) is not supported yet, only surfaces moving \
                         within themselves (a drum about its axis, a belt along its plane)"
                    ),
                ));
            }
        }
        per_patch[patch] = *motion;
    }
    Ok(per_patch)
}
