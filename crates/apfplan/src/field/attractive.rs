//! Attractive potential toward the goal (paper eq. 1), quadratic or conic beyond a switch
//! distance.

use crate::geometry::Vec2;

/// Shape of the attractive potential.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum AttractiveKind {
    /// U = ½·k·ρ_g² (paper eq. 1).
    Quadratic,
    /// Quadratic within `switch_distance` d*, then U = d*·k·ρ_g − ½·k·d*² (continuous value
    /// and gradient at d*), so far goals do not produce huge forces.
    Conic { switch_distance: f64 },
}

/// Parameters of the attractive potential.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AttractiveParams {
    pub kind: AttractiveKind,
    /// Gain k > 0.
    pub gain: f64,
}

impl AttractiveParams {
    /// Potential and its gradient at `p` for a goal (or virtual target) at `goal`.
    #[inline]
    pub fn evaluate(&self, p: Vec2, goal: Vec2) -> (f64, Vec2) {
        let d = p - goal;
        let k = self.gain;
        match self.kind {
            AttractiveKind::Quadratic => (0.5 * k * d.norm_sq(), d * k),
            AttractiveKind::Conic { switch_distance: ds } => {
                let r = d.norm();
                if r <= ds {
                    (0.5 * k * r * r, d * k)
                } else {
                    (ds * k * r - 0.5 * k * ds * ds, d * (k * ds / r))
                }
            }
        }
    }
}
