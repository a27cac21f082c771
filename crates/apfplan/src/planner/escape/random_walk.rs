//! Random walks (Barraquand & Latombe's randomized potential field planner): from a stall,
//! a walk of seeded random collision-free steps, longer each time the robot stalls again at
//! the same place, after which the field takes over again.

use super::{Ctx, Escape, EscapeStep, Stall, Takeover};
use crate::field::FieldTerms;
use crate::geometry::Vec2;
use crate::planner::{EscapeKind, RandomWalkParams};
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
            if world.nearest_boundary(q, r, poses).clearance > 0.0 && world.segment_clearance(p, q, r, poses) > 0.0 {
                return Some(q);
            }
        }
        None
    }
}

/// The random-walk escape: a walk of `steps · growth^level` steps from each stall.
#[derive(Clone, Debug)]
pub struct RandomWalk {
    params: RandomWalkParams,
    max_steps: usize,
    walker: RandomWalker,
    remaining: usize,
}

impl RandomWalk {
    pub fn new(params: RandomWalkParams, max_steps: usize) -> Self {
        RandomWalk { params, max_steps, walker: RandomWalker::new(params.seed), remaining: 0 }
    }
}

impl Escape for RandomWalk {
    fn kind(&self) -> EscapeKind {
        EscapeKind::RandomWalk
    }

    fn on_stall(&mut self, _ctx: &Ctx, stall: Stall, _terms: &mut FieldTerms) -> Takeover {
        let n = self.params.steps as f64 * self.params.growth.powi(stall.level.min(60) as i32);
        self.remaining = n.min(self.max_steps as f64) as usize;
        Takeover::Steps
    }

    fn step(&mut self, ctx: &Ctx) -> EscapeStep {
        let q = if self.remaining == 0 { None } else { self.walker.step(ctx.world, ctx.poses, ctx.radius, ctx.p, ctx.step) };
        self.remaining = self.remaining.saturating_sub(1);
        q.map_or(EscapeStep::HandBack, EscapeStep::Move)
    }
}
