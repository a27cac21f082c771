//! The world a robot plans in: rectangular workspace bounds, optional boundary walls, and the
//! obstacles.

use crate::geometry::{distance_segment_shape, Shape, Vec2};

/// Workspace bounds and obstacles.
#[derive(Clone, Debug, PartialEq)]
pub struct World {
    /// Lower-left corner of the workspace.
    pub lo: Vec2,
    /// Upper-right corner of the workspace.
    pub hi: Vec2,
    /// Whether the bounds also repel like obstacles.
    pub walls: bool,
    pub obstacles: Vec<Shape>,
}

/// What a robot hit.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Contact {
    /// The obstacle with this index.
    Obstacle(usize),
    /// The workspace bounds.
    Workspace,
}

impl World {
    /// Length of the workspace diagonal: the scale that defaults are derived from.
    pub fn diagonal(&self) -> f64 {
        self.lo.distance(self.hi)
    }

    /// Distance from `p` to each of the four bounds with the inward normal, for walls.
    #[inline]
    pub fn wall_distances(&self, p: Vec2) -> [(f64, Vec2); 4] {
        [
            (p.x - self.lo.x, Vec2::new(1.0, 0.0)),
            (self.hi.x - p.x, Vec2::new(-1.0, 0.0)),
            (p.y - self.lo.y, Vec2::new(0.0, 1.0)),
            (self.hi.y - p.y, Vec2::new(0.0, -1.0)),
        ]
    }

    /// Whether a disc of radius `r` at `p` lies inside the bounds (touching is outside).
    #[inline]
    pub fn contains_disc(&self, p: Vec2, r: f64) -> bool {
        p.x - r > self.lo.x && p.x + r < self.hi.x && p.y - r > self.lo.y && p.y + r < self.hi.y
    }

    /// Least clearance (distance minus `r`) from `p` to any obstacle, with the obstacle.
    pub fn clearance(&self, p: Vec2, r: f64) -> (f64, Option<usize>) {
        let mut best = (f64::INFINITY, None);
        for (i, ob) in self.obstacles.iter().enumerate() {
            if ob.distance_lower_bound(p) - r >= best.0 {
                continue;
            }
            let d = ob.distance(p).0 - r;
            if d < best.0 {
                best = (d, Some(i));
            }
        }
        best
    }

    /// Something a disc of radius `r` sweeping from `a` to `b` touches, if any: an exact
    /// segment–shape test, so a step cannot jump over a thin obstacle.
    pub fn swept_contact(&self, a: Vec2, b: Vec2, r: f64) -> Option<Contact> {
        self.swept_contact_with_clearance(a, b, r, f64::NEG_INFINITY)
    }

    /// [`World::swept_contact`] when the clearance at `a` is already known (a lower bound
    /// will do): a step shorter than that clearance cannot touch anything, so the exact
    /// test is skipped.
    #[inline]
    pub fn swept_contact_with_clearance(&self, a: Vec2, b: Vec2, r: f64, clearance_at_a: f64) -> Option<Contact> {
        if !self.contains_disc(b, r) {
            return Some(Contact::Workspace);
        }
        let len = a.distance(b);
        if clearance_at_a > len {
            return None;
        }
        let reach = len + r;
        for (i, ob) in self.obstacles.iter().enumerate() {
            if ob.distance_lower_bound(a) > reach {
                continue;
            }
            if distance_segment_shape(a, b, ob) <= r {
                return Some(Contact::Obstacle(i));
            }
        }
        None
    }
}
