//! Potential fields: the attractive and repulsive terms, the goal factor, and their sum.

mod attractive;
mod goal_factor;
mod potential_field;
mod repulsive;

pub use attractive::{AttractiveKind, AttractiveParams};
pub use goal_factor::GoalFactor;
pub use potential_field::{evaluate_field, evaluate_field_at, FieldParams, FieldSample, VirtualTarget};
pub use repulsive::{RepulsiveKind, RepulsiveParams};
