//! Neighbour search: which particle pairs are close enough to touch.

pub mod cell_grid;
pub mod counting_sort;
pub mod pair_blocks;
pub mod pair_list;

pub use cell_grid::CellGrid;
pub use pair_blocks::PairBlocks;
pub use pair_list::PairList;
