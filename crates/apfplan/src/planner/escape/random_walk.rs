//! Random walks (Barraquand & Latombe's randomized potential field planner): from a stall,
//! a walk of seeded random collision-free steps, longer each time the robot stalls again at
//! the same place, after which the field takes over again — where the field's fixed step has
//! room. A walk that ends (or cannot move) within a step of an obstacle or the workspace
//! bounds goes on, at most `walk_steps` more steps, until it is more than a step clear, backing
//! out the way it came while no random step is free; so the field's first step cannot reach an
//! obstacle that stands still. (Ended anywhere collision-free, a walk could stop in the wedge
//! between two close circles, where the two repulsions are huge and nearly cancel, and the
//! field's step along their sum entered one of them.)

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
            if free(world, poses, r, p, q) {
                return Some(q);
            }
        }
        None
    }
}

/// Whether the move from `p` to `q` is collision-free for a robot of radius `r`.
fn free(world: &World, poses: &[Pose], r: f64, p: Vec2, q: Vec2) -> bool {
    world.nearest_boundary(q, r, poses).clearance > 0.0 && world.segment_clearance(p, q, r, poses) > 0.0
}

/// The random-walk escape: a walk of `steps · growth^level` steps from each stall.
#[derive(Clone, Debug)]
pub struct RandomWalk {
    params: RandomWalkParams,
    max_steps: usize,
    walker: RandomWalker,
    remaining: usize,
    /// Steps the walk may still go on to end a step clear of the obstacles.
    extra: usize,
    /// The walk's points so far (the stall point first), to back out along.
    trail: Vec<Vec2>,
}

impl RandomWalk {
    pub fn new(params: RandomWalkParams, max_steps: usize) -> Self {
        RandomWalk { params, max_steps, walker: RandomWalker::new(params.seed), remaining: 0, extra: 0, trail: Vec::new() }
    }
}

impl Escape for RandomWalk {
    fn kind(&self) -> EscapeKind {
        EscapeKind::RandomWalk
    }

    fn on_stall(&mut self, _ctx: &Ctx, stall: Stall, _terms: &mut FieldTerms) -> Takeover {
        let n = self.params.steps as f64 * self.params.growth.powi(stall.level.min(60) as i32);
        self.remaining = n.min(self.max_steps as f64) as usize;
        self.extra = self.params.steps.min(self.max_steps);
        self.trail.clear();
        Takeover::Steps
    }

    fn step(&mut self, ctx: &Ctx) -> EscapeStep {
        // More than a step clear of everything: the field's step cannot reach it.
        let room = || ctx.world.nearest_boundary(ctx.p, ctx.radius, ctx.poses).clearance > ctx.step;
        // The planned steps are taken; an extra step only where there is no room (known then).
        let extra = self.remaining == 0;
        if !extra {
            self.remaining -= 1;
        } else if self.extra > 0 && !room() {
            self.extra -= 1;
        } else {
            return EscapeStep::HandBack;
        }
        match self.walker.step(ctx.world, ctx.poses, ctx.radius, ctx.p, ctx.step) {
            Some(q) => {
                self.trail.push(ctx.p);
                EscapeStep::Move(q)
            }
            None if extra || !room() => match self.trail.pop() {
                // The way it came is free unless an obstacle moved into it.
                Some(q) if free(ctx.world, ctx.poses, ctx.radius, ctx.p, q) => EscapeStep::Move(q),
                _ => EscapeStep::HandBack,
            },
            None => EscapeStep::HandBack,
        }
    }
}
