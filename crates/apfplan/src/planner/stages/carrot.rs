//! The `guided` planner's carrot: a point that moves along the guide stage's global path a
//! fixed arc length ahead of the robot's projection onto it, which the field attracts the
//! robot to — the global-planner-plus-local-controller pattern of navigation
//! stacks. Not a pure potential-field planner, and reported as its own planner.

use crate::geometry::{nearest_point_segment, Vec2};

/// A carrot on a polyline.
#[derive(Clone, Debug)]
pub struct Carrot {
    points: Vec<Vec2>,
    /// Arc length at each point.
    arc: Vec<f64>,
    progress: f64,
    lookahead: f64,
}

impl Carrot {
    /// A carrot on the polyline `points` (at least one point), `lookahead` ahead.
    pub fn new(points: Vec<Vec2>, lookahead: f64) -> Self {
        let mut arc = Vec::with_capacity(points.len());
        let mut s = 0.0;
        for (i, p) in points.iter().enumerate() {
            if i > 0 {
                s += p.distance(points[i - 1]);
            }
            arc.push(s);
        }
        Carrot { points, arc, progress: 0.0, lookahead }
    }

    pub fn points(&self) -> &[Vec2] {
        &self.points
    }

    /// The robot's progress (arc length) after the last [`Carrot::update`].
    pub fn progress(&self) -> f64 {
        self.progress
    }

    /// The index of the first point strictly beyond arc length `s`.
    pub fn index_after(&self, s: f64) -> usize {
        self.arc.partition_point(|&a| a <= s)
    }

    fn total(&self) -> f64 {
        self.arc.last().copied().unwrap_or(0.0)
    }

    /// The point at arc length `s` (clamped to the path).
    pub fn point_at(&self, s: f64) -> Vec2 {
        let s = s.clamp(0.0, self.total());
        let i = self.arc.partition_point(|&a| a <= s).clamp(1, self.points.len().max(2) - 1);
        if self.points.len() < 2 {
            return self.points[0];
        }
        let (a, b) = (self.points[i - 1], self.points[i]);
        let len = self.arc[i] - self.arc[i - 1];
        if len <= 0.0 {
            b
        } else {
            a + (b - a) * ((s - self.arc[i - 1]) / len)
        }
    }

    /// The carrot for a robot at `p` without advancing the progress.
    pub fn peek(&self, p: Vec2) -> Vec2 {
        self.point_at(self.progress_at(p) + self.lookahead)
    }

    /// The point of the path at the progress a robot at `p` would have (its projection onto
    /// the path ahead), without advancing the progress.
    pub fn projection(&self, p: Vec2) -> Vec2 {
        self.point_at(self.progress_at(p))
    }

    /// Advance the robot's progress with its position `p` and return the carrot.
    pub fn update(&mut self, p: Vec2) -> Vec2 {
        self.progress = self.progress_at(p);
        self.point_at(self.progress + self.lookahead)
    }

    /// The robot's progress at `p`: monotone, the nearest point of the path within two
    /// lookaheads of the current progress.
    fn progress_at(&self, p: Vec2) -> f64 {
        let window = self.progress + 2.0 * self.lookahead;
        let mut best = (f64::INFINITY, self.progress);
        for i in 1..self.points.len() {
            if self.arc[i] < self.progress {
                continue;
            }
            if self.arc[i - 1] > window {
                break;
            }
            let q = nearest_point_segment(p, self.points[i - 1], self.points[i]);
            let d = p.distance(q);
            if d < best.0 {
                best = (d, self.arc[i - 1] + q.distance(self.points[i - 1]));
            }
        }
        self.progress.max(best.1.min(window))
    }
}
