//! Virtual obstacles as a field term: a stall point becomes a permanent repulsive bump (the
//! planner's virtual-obstacle escape places them), so the field itself is reshaped and the
//! robot does not settle in the same minimum again.
//!
//! U_v(p) = ½·k_v·(d_v − |p − c|)² for |p − c| < d_v, 0 beyond; the centre c sits δ = d_v/4
//! from the stall point, 45° off the direction to the goal on the side given by the caller
//! (a bump centred on the stall point would leave it an equilibrium, and one straight ahead
//! keeps a symmetric trap symmetric), and k_v makes the push at the stall point `gain` times
//! the attraction there.

use crate::geometry::Vec2;

/// One virtual obstacle.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct VirtualObstacle {
    pub center: Vec2,
    pub radius: f64,
    pub gain: f64,
}

impl VirtualObstacle {
    /// The virtual obstacle of influence radius d_v = `influence` for a stall at `p` with goal
    /// `goal`, where the attraction has magnitude `attraction` and the push there is `push`
    /// times it; `side` (±1) turns its centre off the goal direction, toward
    /// the side the robot should not go.
    pub fn place(influence: f64, push: f64, p: Vec2, goal: Vec2, attraction: f64, side: f64) -> Self {
        let u = (goal - p).normalized();
        let u = if u == Vec2::ZERO { Vec2::new(1.0, 0.0) } else { u };
        let u = u.rotated(side * std::f64::consts::FRAC_PI_4);
        let delta = 0.25 * influence;
        let gain = push * attraction.max(f64::MIN_POSITIVE) / (influence - delta);
        VirtualObstacle { center: p + u * delta, radius: influence, gain }
    }

    /// U_v(p) and ∇U_v(p).
    #[inline]
    pub fn evaluate(&self, p: Vec2) -> (f64, Vec2) {
        let d = p - self.center;
        let rho = d.norm();
        if rho >= self.radius || rho == 0.0 {
            return (0.0, Vec2::ZERO);
        }
        let gap = self.radius - rho;
        (0.5 * self.gain * gap * gap, d * (-self.gain * gap / rho))
    }
}
