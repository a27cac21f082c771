//! Classic global planners that the benchmark runs beside APF, under the same validity
//! checks (the core's exact distance queries).

mod grid_astar;
mod shortcut;

pub(crate) use grid_astar::Node;
pub use grid_astar::{grid_astar, GridAstarParams, MAX_GRID_CELLS};
pub use shortcut::{resample, shortcut};
