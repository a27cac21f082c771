//! Potential fields: the attractive and repulsive terms, the goal factor, the escapes'
//! terms (virtual target, virtual obstacles), and their sum.

mod attractive;
mod goal_factor;
mod potential_field;
mod repulsive;
mod virtual_obstacle;
mod virtual_target;

pub use attractive::{AttractiveKind, AttractiveParams};
pub use goal_factor::GoalFactor;
pub use potential_field::{evaluate_field, evaluate_field_at, evaluate_field_batch, FieldParams, FieldSample, FieldTerms, BATCH_PREFETCH_MIN};
pub use repulsive::{RepulsiveKind, RepulsiveParams};
pub use virtual_obstacle::VirtualObstacle;
pub use virtual_target::VirtualTarget;
