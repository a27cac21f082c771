//! Stages around the step loop: the global guide before it (a global path for the carrot),
//! the `guided` planner's tracker instead of it in static worlds, shortcut smoothing after
//! it. The loop knows none of them.

mod carrot;
mod guide;
mod smooth;
mod track;

pub use carrot::Carrot;
pub use guide::{global_guide, Guide};
pub use smooth::smooth;
pub use track::track;
