//! The paper's virtual target point (§3.2) as a field term: an extra quadratic attractor,
//! U_v = ½·k_v·|p − p_v|², while the planner's virtual-target escape holds it.

use crate::geometry::Vec2;

/// An extra attractor: the paper's virtual target point.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct VirtualTarget {
    pub point: Vec2,
    /// Gain k_v of its quadratic attraction.
    pub gain: f64,
}

impl VirtualTarget {
    /// U_v(p) and ∇U_v(p).
    #[inline]
    pub fn evaluate(&self, p: Vec2) -> (f64, Vec2) {
        let d = p - self.point;
        (0.5 * self.gain * d.norm_sq(), d * self.gain)
    }
}
