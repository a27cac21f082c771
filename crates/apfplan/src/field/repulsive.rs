//! Repulsive potential of one obstacle as a function of the clearance ρ (the distance to the
//! obstacle minus the robot radius), zero beyond the influence distance d0.

/// Shape of the repulsive potential (`paper`, `khatib` in scenario files).
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum RepulsiveKind {
    /// U = ½·η·(1/ρ² − 1/d0²) (paper eq. 2); force η/ρ³·∇ρ (paper eq. 4).
    Paper,
    /// U = ½·η·(1/ρ − 1/d0)² (Khatib 1986); force η·(1/ρ − 1/d0)/ρ²·∇ρ.
    Khatib,
}

/// Parameters of the repulsive potential, shared by all obstacles.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RepulsiveParams {
    pub kind: RepulsiveKind,
    /// Gain η > 0.
    pub gain: f64,
    /// Influence distance d0 > 0 (the paper calls it "the radius").
    pub influence: f64,
    /// κ ≥ 0 (time per length): the repulsion of a moving obstacle is scaled by
    /// 1 + κ·max(0, v·n̂), v the velocity of its nearest point and n̂ the unit vector from it
    /// to the robot. 0 disables it.
    pub velocity_gain: f64,
}

impl RepulsiveParams {
    /// U(ρ) and dU/dρ for a clearance `rho` with 0 < ρ ≤ d0; (0, 0) beyond d0 and
    /// (+∞, 0) for ρ ≤ 0 (the field is not defined inside an obstacle).
    #[inline]
    pub fn evaluate(&self, rho: f64) -> (f64, f64) {
        let d0 = self.influence;
        if rho > d0 {
            return (0.0, 0.0);
        }
        if rho <= 0.0 {
            return (f64::INFINITY, 0.0);
        }
        let eta = self.gain;
        let inv = 1.0 / rho;
        match self.kind {
            RepulsiveKind::Paper => (0.5 * eta * (inv * inv - 1.0 / (d0 * d0)), -eta * inv * inv * inv),
            RepulsiveKind::Khatib => {
                let a = inv - 1.0 / d0;
                (0.5 * eta * a * a, -eta * a * inv * inv)
            }
        }
    }
}
