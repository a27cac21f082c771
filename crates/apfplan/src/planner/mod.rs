//! The planner as parts: parameters and presets, the driver (the step loop), stall detection,
//! the escapes as strategies — the paper's virtual target, boundary following, random walks,
//! virtual obstacles — and the stages around the loop: the global guide of the `guided`
//! planner before it, smoothing after it.

mod controller;
mod driver;
pub mod escape;
mod followed_field;
mod kinematics;
mod params;
mod problem;
mod sensed;
pub mod stages;
mod stall;
mod status;

pub use controller::{Controller, Decision, Obstacle, State, Step};
pub use driver::{plan, plan_in, plan_robot, ARC_TOLERANCE};
pub use escape::{BoundaryFollower, EscapeEvent, FieldTerm, FollowStep, RandomWalker, VirtualTargetEscape};
pub use kinematics::{arc_chords, integrate, wrap_angle, Command, DiffDrive, Kinematics, Robot, MAX_CHORDS};
pub use params::{
    BoundaryParams, EscapeKind, EscapeParams, GuideParams, LeaveRule, Motion, Placement, PlannerParams, Preset, RandomWalkParams, StallParams, TurnSide,
    VirtualObstacleParams, VirtualTargetParams, PRESET_NAMES,
};
pub use problem::{CollisionInfo, PlanResult, Problem};
pub use sensed::{ControlError, ControlStatus, Input, Output, Scan};
pub use stages::Carrot;
pub use stall::StallDetector;
pub use status::Status;
