//! The planner as parts: parameters and presets, the driver (the step loop), stall detection,
//! the escapes as strategies — the paper's virtual target, boundary following, random walks,
//! virtual obstacles — and the stages around the loop: the global guide of the `guided`
//! planner before it, smoothing after it.

mod driver;
pub mod escape;
mod followed_field;
mod params;
mod problem;
pub mod stages;
mod stall;
mod status;

pub use driver::{plan, plan_in};
pub use escape::{BoundaryFollower, EscapeEvent, FieldTerm, FollowStep, RandomWalker, VirtualTargetEscape};
pub use params::{
    BoundaryParams, EscapeKind, EscapeParams, GuideParams, LeaveRule, Motion, Placement, PlannerParams, Preset, RandomWalkParams, StallParams, TurnSide,
    VirtualObstacleParams, VirtualTargetParams, PRESET_NAMES,
};
pub use problem::{CollisionInfo, PlanResult, Problem};
pub use stages::Carrot;
pub use stall::StallDetector;
pub use status::Status;
