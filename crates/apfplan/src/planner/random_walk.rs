//! Random walks (Barraquand & Latombe's randomized potential field planner): from a stall,
//! a walk of seeded random collision-free steps, longer each time the robot stalls again at
//! the same place, after which the field takes over again.

use super::boundary_following::{nearest_boundary, segment_clearance};
use crate::geometry::Vec2;
use crate::world::{Pose, World};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use std::f64::consts::PI;

/// The random source of one plan's walks (ChaCha8: the same seed, the same walks).
#[derive(Clone, Debug)]
pub struct RandomWalker {
    rng: ChaCha8Rng,
}

impl RandomWalker {
    pub fn new(seed: u64) -> Self {
        RandomWalker { rng: ChaCha8Rng::seed_from_u64(seed) }
    }

    /// A random collision-free step of length `s` from `p` (up to 16 tries), or `None`.
    pub fn step(&mut self, world: &World, poses: &[Pose], r: f64, p: Vec2, s: f64) -> Option<Vec2> {
        for _ in 0..16 {
            let a = self.rng.random_range(0.0..2.0 * PI);
            let q = p + Vec2::new(a.cos(), a.sin()) * s;
            if nearest_boundary(world, q, r, poses).0 > 0.0 && segment_clearance(world, p, q, r, poses) > 0.0 {
                return Some(q);
            }
        }
        None
    }
}
