//! Poses of the moving obstacles, computed lazily: a pose is evaluated only for an obstacle
//! that a query cannot rule out from its last known pose. Between evaluations every material
//! point of an obstacle moves at most `max_point_speed · Δt`, so a stale pose with that slack
//! still gives a valid lower bound of the distance.

use super::{Pose, World};

/// Per-obstacle poses with the time each was evaluated at (empty for a static world).
#[derive(Clone, Debug, Default)]
pub struct PoseCache {
    poses: Vec<Pose>,
    stamps: Vec<f64>,
}

impl PoseCache {
    /// Poses at time `t` for every obstacle, all exact.
    pub fn at(world: &World, t: f64) -> Self {
        let mut c = PoseCache::default();
        if world.is_dynamic() {
            world.poses_at(t, &mut c.poses);
            c.stamps = vec![t; c.poses.len()];
        }
        c
    }

    /// The pose of obstacle `i` as last evaluated, and how far it may have moved since, at `t`.
    #[inline]
    pub fn stale(&self, world: &World, i: usize, t: f64) -> Option<(Pose, f64)> {
        let m = world.motion(i)?;
        Some((self.poses[i], m.max_point_speed * (t - self.stamps[i]).abs()))
    }

    /// The exact pose of obstacle `i` at `t` (identity for a static one), evaluated if needed.
    #[inline]
    pub fn exact(&mut self, world: &World, i: usize, t: f64) -> Pose {
        match world.motion(i) {
            None => Pose::IDENTITY,
            Some(m) => {
                if self.stamps[i] != t {
                    self.poses[i] = m.pose(t);
                    self.stamps[i] = t;
                }
                self.poses[i]
            }
        }
    }

    /// Every pose exact at `t` (for the rare queries that look at the whole world).
    pub fn all_exact(&mut self, world: &World, t: f64) -> &[Pose] {
        for i in 0..self.poses.len() {
            self.exact(world, i, t);
        }
        &self.poses
    }
}
