//! The wall methods: how the contacts of a sphere with the wall faces near
//! it are found. One file each: [`super::rigid`] (RIGID, exact),
//! [`super::face_interior`] (the naive baseline) and [`super::glued_spheres`]
//! (the traditional baseline).

use super::wall_contact::WallContact;
use super::wall_set::WallSet;
use crate::config::choice;
use crate::math::{Real, Vec3};

choice! {
    /// How walls are detected (`walls.method`).
    pub enum WallMethod {
        /// Face interiors only (exact inside concave boundaries; misses convex
        /// edges and vertices): the naive baseline.
        FaceInterior = "faceInterior",
        /// Spheres glued on the faces: the traditional baseline (see `super::glued_spheres`).
        GluedSpheres = "gluedSpheres",
        /// RIGID: faces, edges and vertices, contacts at the local minima of the
        /// distance to the wall surface (see `super::rigid`).
        Rigid = "rigid",
    }
}

/// A wall method's contact detection.
pub trait WallDetection: Sync {
    /// The contacts of the sphere (`centre`, `radius`) with the listed wall
    /// `faces` (a method may find them on its own: glued spheres), into
    /// `out`, cleared first.
    fn contacts(
        &self,
        walls: &WallSet,
        faces: &[u32],
        centre: &Vec3,
        radius: Real,
        out: &mut Vec<WallContact>,
    );
}
