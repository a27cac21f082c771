//! The planner: parameters and presets, the step loop, stall detection and the paper's
//! virtual-target escape.

mod params;
mod plan;
mod stall;
mod status;
mod virtual_target;

pub use params::{Escape, Motion, Placement, PlannerParams, Preset, StallParams, VirtualTargetParams};
pub use plan::{plan, plan_in, CollisionInfo, PlanResult, Problem};
pub use stall::StallDetector;
pub use status::Status;
pub use virtual_target::{EscapeEvent, VirtualTargetEscape};
