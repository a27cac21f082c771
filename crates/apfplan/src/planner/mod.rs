//! The planner: parameters and presets, the step loop, stall detection, and the escapes —
//! the paper's virtual target, boundary following, random walks, virtual obstacles — plus
//! the `guided` planner's carrot.

mod boundary_following;
mod escape;
mod guided;
mod params;
mod plan;
mod random_walk;
mod stall;
mod status;
mod virtual_obstacle;
mod virtual_target;

pub use boundary_following::{nearest_boundary, segment_clearance, BoundaryFollower, FollowStep};
pub use escape::EscapeEvent;
pub use guided::Carrot;
pub use params::{
    BoundaryParams, EscapeKind, EscapeParams, GuideParams, LeaveRule, Motion, Placement, PlannerParams, Preset, RandomWalkParams, StallParams, TurnSide,
    VirtualObstacleParams, VirtualTargetParams,
};
pub use plan::{plan, plan_in, CollisionInfo, PlanResult, Problem};
pub use random_walk::RandomWalker;
pub use stall::StallDetector;
pub use status::Status;
pub use virtual_obstacle::VirtualObstacle;
pub use virtual_target::VirtualTargetEscape;
