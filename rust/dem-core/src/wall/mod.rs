//! Walls: the mesh's wall patches as polygon faces, and sphere–wall contact.

pub mod face_bins;
pub mod glued_spheres;
pub mod motion;
pub mod plane_rim;
pub mod rigid;
pub mod wall_contact;
pub mod wall_set;

use crate::config::choice;

choice! {
    /// How walls are detected (`walls.method`).
    pub enum WallMethod {
        /// Face interiors only (exact inside concave boundaries; misses convex
        /// edges and vertices): the naive baseline.
        FaceInterior = "faceInterior",
        /// Spheres glued on the faces: the traditional baseline (see `glued_spheres`).
        GluedSpheres = "gluedSpheres",
        /// RIGID: faces, edges and vertices, contacts at the local minima of the
        /// distance to the wall surface (see `rigid`).
        Rigid = "rigid",
    }
}

pub use face_bins::FaceBins;
pub use glued_spheres::{GluedSpheres, GluedSpheresSettings};
pub use motion::WallMotion;
pub use rigid::RigidSurface;
pub use wall_contact::{
    face_interior_contacts, face_under_centre, near_faces, ContactPlane, WallContact,
};
pub use wall_set::{flat_polygons, WallSet};
