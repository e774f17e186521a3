//! Geometric queries on primitives, free of the engine's types: a
//! triangle's closest point and feature, whether a point in its plane lies
//! in it, a segment's distance to a point, a convex polygon's to a segment.

pub mod polygon;
pub mod segment;
pub mod triangle;
