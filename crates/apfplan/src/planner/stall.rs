//! Stall detection: a vanishing force, or oscillation — the net displacement over the last
//! W steps below a fraction of W·s.

use super::StallParams;
use crate::geometry::Vec2;

/// Watches the last W positions.
#[derive(Clone, Debug)]
pub struct StallDetector {
    params: StallParams,
    limit: f64,
    ring: Vec<Vec2>,
    next: usize,
    filled: usize,
}

impl StallDetector {
    pub fn new(params: StallParams, step: f64) -> Self {
        let w = params.window.max(1);
        StallDetector { params, limit: params.fraction * w as f64 * step, ring: vec![Vec2::ZERO; w], next: 0, filled: 0 }
    }

    /// Forget the history (after an escape starts).
    pub fn reset(&mut self) {
        self.filled = 0;
        self.next = 0;
    }

    /// Whether a force of this magnitude is a stall by itself (a NaN force counts: the
    /// robot cannot follow it).
    #[inline]
    pub fn force_vanishes(&self, force_norm: f64) -> bool {
        force_norm.is_nan() || force_norm <= self.params.force_threshold
    }

    /// Record the position after a step; true when the robot oscillates.
    #[inline]
    pub fn push(&mut self, p: Vec2) -> bool {
        let w = self.ring.len();
        let oldest = self.ring[self.next];
        self.ring[self.next] = p;
        self.next = (self.next + 1) % w;
        if self.filled < w {
            self.filled += 1;
            return false;
        }
        // `oldest` was recorded W steps before `p`.
        p.distance(oldest) < self.limit
    }
}
