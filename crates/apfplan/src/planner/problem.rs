//! The input and the output of one plan.

use super::escape::{field_terms_at, EscapeEvent};
use super::{PlannerParams, Status};
use crate::field::FieldTerms;
use crate::geometry::Vec2;
use crate::world::{Contact, World};

/// The input of one plan.
#[derive(Clone, Debug, PartialEq)]
pub struct Problem {
    pub world: World,
    pub start: Vec2,
    pub goal: Vec2,
    /// Robot radius r ≥ 0.
    pub radius: f64,
    pub params: PlannerParams,
}

/// Where and when a plan collided.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CollisionInfo {
    pub contact: Contact,
    /// Index of the step that collided (its end point is the last path point).
    pub step: usize,
    /// World time of the first contact within the step (exact for static obstacles and for
    /// obstacles translating at constant velocity; otherwise a sampled time at which the
    /// separation is at most the robot radius, found by the adaptive swept test).
    pub time: f64,
    pub point: Vec2,
}

/// The output of one plan.
#[derive(Clone, Debug, PartialEq)]
pub struct PlanResult {
    pub status: Status,
    /// Every position from the start on; on a collision the last one is the colliding point;
    /// when reached, the last one is the goal itself.
    pub path: Vec<Vec2>,
    /// The heading (rad) at each path point for a non-holonomic robot (empty for a holonomic
    /// one).
    pub headings: Vec<f64>,
    /// Number of steps taken.
    pub steps: usize,
    pub path_length: f64,
    /// Least clearance to any obstacle over the path points, each obstacle in its pose at
    /// that point's time (moving obstacles included).
    pub min_clearance: f64,
    /// World time between consecutive path points (point k is at k·time_step).
    pub time_step: f64,
    pub final_goal_distance: f64,
    pub escapes: Vec<EscapeEvent>,
    pub collision: Option<CollisionInfo>,
    /// The global path of the `guided` planner (empty otherwise).
    pub guide: Vec<Vec2>,
    /// Whether `path` was shortcut after planning (`PlannerParams::smooth`); the escapes'
    /// step indices then refer to the path as walked, before smoothing.
    pub smoothed: bool,
}

impl PlanResult {
    pub fn reached(&self) -> bool {
        self.status == Status::Reached
    }

    /// The escapes' terms of the field the planner followed at step `step` (the walked path's
    /// step index), for evaluating exactly that field.
    pub fn field_terms_at(&self, step: usize) -> FieldTerms {
        field_terms_at(&self.escapes, step)
    }
}
