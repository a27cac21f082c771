//! The goal factor f(p) that multiplies every repulsive potential so that repulsion vanishes
//! at the goal: the paper's improvement (eq. 6, sign corrected) and Ge & Cui's power form.

use crate::geometry::Vec2;

/// Goal factor f(p) as a function of the goal distance ρ_g.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum GoalFactor {
    /// f = 1 (the traditional field).
    None,
    /// f = 1 − exp(−ρ_g²/σ²): the paper's eq. 6 with its sign misprint corrected and a
    /// length scale σ (σ = 1 is the printed form).
    Exponential { scale: f64 },
    /// f = (ρ_g/σ)^n (Ge & Cui 2000; σ = 1 is their printed form).
    Power { scale: f64, exponent: f64 },
}

impl GoalFactor {
    /// f and ∇f at `p` for the goal `goal`.
    #[inline]
    pub fn evaluate(&self, p: Vec2, goal: Vec2) -> (f64, Vec2) {
        let d = p - goal;
        match *self {
            GoalFactor::None => (1.0, Vec2::ZERO),
            GoalFactor::Exponential { scale } => {
                let s2 = scale * scale;
                let e = (-d.norm_sq() / s2).exp();
                (1.0 - e, d * (2.0 * e / s2))
            }
            GoalFactor::Power { scale, exponent: n } => {
                let r2 = d.norm_sq();
                if r2 == 0.0 {
                    // ∇f → 0 at the goal for n > 1; f is not differentiable there for n ≤ 1.
                    return (0.0, Vec2::ZERO);
                }
                let f = (r2.sqrt() / scale).powf(n);
                (f, d * (n * f / r2))
            }
        }
    }
}
