//! Walls: the mesh's wall patches as polygon faces, and sphere–wall contact
//! by one of three methods (`method`): RIGID (`rigid`), face interiors
//! (`face_interior`) and glued spheres (`glued_spheres`).

pub mod face_bins;
pub mod face_interior;
pub mod glued_spheres;
pub mod method;
pub mod motion;
pub mod plane_rim;
pub mod rigid;
pub mod wall_contact;
pub mod wall_set;

pub use face_bins::FaceBins;
pub use face_interior::FaceInterior;
pub use glued_spheres::{GluedSpheres, GluedSpheresSettings};
pub use method::{WallDetection, WallMethod};
pub use motion::WallMotion;
pub use rigid::RigidSurface;
pub use wall_contact::{face_under_centre, near_faces, ContactPlane, WallContact};
pub use wall_set::{flat_polygons, WallSet};
