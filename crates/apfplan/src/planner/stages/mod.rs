//! Stages around the step loop: the global guide before it (a global path for the carrot),
//! shortcut smoothing after it. The loop knows neither.

mod carrot;
mod guide;
mod smooth;

pub use carrot::Carrot;
pub use guide::{global_guide, Guide};
pub use smooth::smooth;
