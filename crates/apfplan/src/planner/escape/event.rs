//! What one escape did, for results, plots and animations.

use crate::field::{FieldTerms, VirtualObstacle, VirtualTarget};
use crate::geometry::Vec2;
use crate::planner::EscapeKind;

/// One escape: which strategy ran, where the robot stalled, and for how long.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct EscapeEvent {
    pub kind: EscapeKind,
    /// Step at which the stall was detected (the escape starts there).
    pub step: usize,
    pub stall_point: Vec2,
    /// The strategy's point: the virtual target, the virtual obstacle's centre, the point
    /// where boundary following left the boundary or where the random walk ended (the stall
    /// point until then).
    pub target: Vec2,
    /// Step at which the escape ended: the target was removed, the boundary left, the walk
    /// finished (`None` if the plan ended first; a virtual obstacle is never removed).
    pub released_step: Option<usize>,
    /// The term the escape added to the field (virtual target, virtual obstacle), if any.
    pub term: Option<FieldTerm>,
}

/// A term an escape adds to the field.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum FieldTerm {
    Target(VirtualTarget),
    Obstacle(VirtualObstacle),
}

/// The escapes' terms of the field the planner followed at step `step`: the virtual target
/// held then, and every virtual obstacle placed at or before it.
pub fn field_terms_at(events: &[EscapeEvent], step: usize) -> FieldTerms {
    let mut terms = FieldTerms::default();
    for e in events.iter().filter(|e| e.step <= step) {
        match e.term {
            Some(FieldTerm::Target(t)) if e.released_step.is_none_or(|r| step < r) => terms.virtual_target = Some(t),
            Some(FieldTerm::Obstacle(o)) => terms.virtual_obstacles.push(o),
            _ => {}
        }
    }
    terms
}
