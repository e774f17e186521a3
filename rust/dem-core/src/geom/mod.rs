//! Geometric queries on primitives, free of the engine's types.

pub mod triangle;
