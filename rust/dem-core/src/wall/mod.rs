//! Walls: the mesh's wall patches as polygon faces, and sphere–wall contact.

pub mod face_bins;
pub mod wall_contact;
pub mod wall_set;

pub use face_bins::FaceBins;
pub use wall_contact::{find_face_interior_contacts, WallContact};
pub use wall_set::{WallFace, WallSet};
