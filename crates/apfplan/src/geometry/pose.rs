//! A rigid pose (of an obstacle): rotation about a pivot, then translation. Distance queries
//! against a posed shape run in the shape's own frame, so moving an obstacle costs O(1) per
//! query, whatever its number of edges.

use super::Vec2;

/// world = pivot + R(θ)·(local − pivot) + translation.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Pose {
    pub translation: Vec2,
    pub pivot: Vec2,
    pub cos: f64,
    pub sin: f64,
}

impl Pose {
    pub const IDENTITY: Pose = Pose { translation: Vec2::ZERO, pivot: Vec2::ZERO, cos: 1.0, sin: 0.0 };

    /// The pose of an obstacle that does not exist at that time (a recorded trajectory
    /// outside its samples with `outside: absent`): the world's distance queries, the field
    /// and the swept test ignore it ([`Pose::is_absent`]). Its translation is infinite, so a
    /// query that forgot to check would still see it infinitely far away.
    pub const ABSENT: Pose = Pose { translation: Vec2::new(f64::INFINITY, f64::INFINITY), pivot: Vec2::ZERO, cos: 1.0, sin: 0.0 };

    /// Whether this is [`Pose::ABSENT`].
    #[inline]
    pub fn is_absent(&self) -> bool {
        self.translation.x == f64::INFINITY
    }

    pub fn new(translation: Vec2, pivot: Vec2, angle: f64) -> Self {
        Pose::from_sin_cos(translation, pivot, angle.sin_cos())
    }

    /// [`Pose::new`] from the angle's `(sin, cos)`, already evaluated.
    #[inline]
    pub fn from_sin_cos(translation: Vec2, pivot: Vec2, (sin, cos): (f64, f64)) -> Self {
        Pose { translation, pivot, cos, sin }
    }

    #[inline]
    pub fn rotate(&self, v: Vec2) -> Vec2 {
        Vec2::new(self.cos * v.x - self.sin * v.y, self.sin * v.x + self.cos * v.y)
    }

    #[inline]
    pub fn unrotate(&self, v: Vec2) -> Vec2 {
        Vec2::new(self.cos * v.x + self.sin * v.y, -self.sin * v.x + self.cos * v.y)
    }

    /// A point of the shape's frame, in the world.
    #[inline]
    pub fn to_world(&self, q: Vec2) -> Vec2 {
        if self.sin == 0.0 && self.cos == 1.0 {
            return q + self.translation; // a pure translation
        }
        self.pivot + self.rotate(q - self.pivot) + self.translation
    }

    /// A world point, in the shape's frame.
    #[inline]
    pub fn to_local(&self, p: Vec2) -> Vec2 {
        if self.sin == 0.0 && self.cos == 1.0 {
            return p - self.translation;
        }
        self.pivot + self.unrotate(p - self.translation - self.pivot)
    }

    pub fn angle(&self) -> f64 {
        self.sin.atan2(self.cos)
    }
}
