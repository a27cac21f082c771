//! What one escape did, for results, plots and animations.

use super::EscapeKind;
use crate::geometry::Vec2;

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
}
