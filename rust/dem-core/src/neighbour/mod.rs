//! Neighbour search: which particle pairs are close enough to touch.

pub mod cell_grid;

pub use cell_grid::CellGrid;
