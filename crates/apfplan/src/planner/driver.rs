//! The APF planner's driver: the step loop owns time, the pose, the field step, stall
//! detection, collisions and the status; the escapes ([`super::escape`]) and the stages
//! ([`super::stages`]: the global guide before the loop, smoothing after it) do the rest.
//!
//! Every plan ends within `params.max_steps` steps with exactly one status: `reached` only
//! with the goal itself as the last point (the final leg swept like any step), `unreachable`
//! only with an independent proof ([`crate::shortest_path::provably_disconnected`]).

use super::escape::{Ctx, EscapeChain, EscapeStep};
use super::followed_field::FollowedField;
use super::stages::{global_guide, smooth, track, Carrot, Guide};
use super::{CollisionInfo, EscapeKind, Motion, PlanResult, PlannerParams, Problem, StallDetector, Status};
use crate::field::FieldTerms;
use crate::geometry::Vec2;
use crate::metrics::path_length;
use crate::shortest_path::provably_disconnected;
use crate::world::{PoseCache, World};

/// Plan a path for `problem`. Always terminates within `params.max_steps` steps.
pub fn plan(problem: &Problem) -> PlanResult {
    let Problem { world, start, goal, radius, params } = problem;
    plan_in(world, *start, *goal, *radius, params)
}

/// [`plan`] with the parts of a [`Problem`] passed separately (no copy of the world).
pub fn plan_in(world: &World, start: Vec2, goal: Vec2, radius: f64, params: &PlannerParams) -> PlanResult {
    let (guide, carrot) = match params.guide.map(|g| (g, global_guide(world, start, goal, radius, params.step))) {
        None | Some((_, Guide::None)) => (Vec::new(), None),
        // Static worlds: the tracker stage plans instead of the loop.
        Some((_, Guide::Path(points))) if !world.is_dynamic() => {
            let replan = |p: Vec2| match global_guide(world, p, goal, radius, params.step) {
                Guide::Path(r) => Some(r),
                _ => None,
            };
            let result = track(world, start, goal, radius, params, points, replan);
            return smoothed(world, radius, params, result);
        }
        Some((g, Guide::Path(points))) => (points.clone(), Some(Carrot::new(points, g.lookahead))),
        Some((_, Guide::Unreachable)) => {
            let mut result = Run::new(world, start, goal, radius, params, None).finish(Status::Unreachable, Vec::new());
            result.min_clearance = world.reported_clearance(start, radius);
            return result;
        }
    };
    let mut run = Run::new(world, start, goal, radius, params, carrot);
    let status = run.drive();
    smoothed(world, radius, params, run.finish(status, guide))
}

/// The smoothing stage on a reached result, when the parameters ask for it.
fn smoothed(world: &World, radius: f64, params: &PlannerParams, mut result: PlanResult) -> PlanResult {
    if let (Some(margin), Status::Reached) = (params.smooth, result.status) {
        if let Some(path) = smooth(world, &result.path, radius, margin, params.step) {
            result.steps = path.len() - 1;
            result.min_clearance = path.iter().map(|&q| world.reported_clearance(q, radius)).fold(f64::INFINITY, f64::min);
            result.path_length = path_length(&path);
            result.path = path;
            result.smoothed = true;
        }
    }
    result
}

/// The state of one plan's step loop.
struct Run<'a> {
    world: &'a World,
    goal: Vec2,
    radius: f64,
    params: &'a PlannerParams,
    p: Vec2,
    path: Vec<Vec2>,
    steps: usize,
    min_clearance: f64,
    collision: Option<CollisionInfo>,
    poses: PoseCache,
    field: FollowedField<'a>,
    terms: FieldTerms,
    chain: EscapeChain,
    stall: StallDetector,
    /// A stall seen after a step (or asked for by an escape), handled at the next iteration
    /// after that point's clearance and goal test, so a stall inside the goal tolerance is
    /// `reached`.
    stalled: bool,
    /// With a step-taking or field-reshaping escape in the chain, a field step that would
    /// leave the workspace is a stall, not a collision (the paper's own method keeps it one).
    bounds_stall: bool,
}

impl<'a> Run<'a> {
    fn new(world: &'a World, start: Vec2, goal: Vec2, radius: f64, params: &'a PlannerParams, carrot: Option<Carrot>) -> Self {
        let mut path = Vec::with_capacity(params.max_steps.min(1 << 12) + 2);
        path.push(start);
        Run {
            world,
            goal,
            radius,
            params,
            p: start,
            path,
            steps: 0,
            min_clearance: f64::INFINITY,
            collision: None,
            poses: PoseCache::at(world, 0.0),
            field: FollowedField::new(&params.field, world, radius, goal, carrot),
            terms: FieldTerms::default(),
            chain: EscapeChain::new(params),
            stall: StallDetector::new(params.stall, params.step),
            stalled: false,
            bounds_stall: params.escape.chain().any(|k| k != EscapeKind::VirtualTarget),
        }
    }

    /// The step loop.
    fn drive(&mut self) -> Status {
        loop {
            let t = self.steps as f64 * self.world.time_step;
            let sample = self.field.sample(&mut self.poses, t, self.p, &self.terms);
            self.min_clearance = self.min_clearance.min(sample.clearance);
            if self.p.distance(self.goal) <= self.params.goal_tolerance && self.final_leg(sample.clearance, t) {
                return Status::Reached;
            }
            let stepping = self.chain.is_stepping();
            if stepping && self.steps >= self.params.max_steps {
                return Status::MaxSteps;
            }
            let force = sample.force();
            let stalled = !stepping && (std::mem::take(&mut self.stalled) || self.stall.force_vanishes(force.norm()));
            let next = if stepping || stalled {
                match self.escape_turn(stepping, t, force) {
                    Ok(Some(q)) => q,
                    Ok(None) => continue,
                    Err(status) => return status,
                }
            } else if self.steps >= self.params.max_steps {
                return Status::MaxSteps;
            } else {
                match self.field_step(force) {
                    Some(q) => q,
                    None => {
                        self.stalled = true;
                        continue;
                    }
                }
            };
            if self.advance(next, sample.clearance, t) {
                return Status::Collision;
            }
        }
    }

    /// A turn of the escapes: the move of the strategy in charge (`stepping`), or a new stall
    /// handed to the chain. `Ok(None)`: evaluate the field again; `Err`: the plan ends.
    fn escape_turn(&mut self, stepping: bool, t: f64, force: Vec2) -> Result<Option<Vec2>, Status> {
        let steps_left = self.params.max_steps.saturating_sub(self.steps);
        let poses = self.poses.all_exact(self.world, t);
        let (world, radius, goal, p, step, steps) = (self.world, self.radius, self.goal, self.p, self.params.step, self.steps);
        let ctx = Ctx { world, poses, radius, goal, p, t, step, steps, steps_left, field: &self.field, force };
        if !stepping {
            if !self.chain.on_stall(&ctx, &mut self.terms) {
                return Err(Status::LocalMinimum);
            }
            self.stall.reset();
            return Ok(None);
        }
        match self.chain.step(&ctx) {
            EscapeStep::Move(q) => Ok(Some(q)),
            EscapeStep::HandBack => {
                self.stall.reset();
                Ok(None)
            }
            EscapeStep::Closed if provably_disconnected(world, p, goal, radius) => Err(Status::Unreachable),
            EscapeStep::Closed | EscapeStep::Stalled { .. } => {
                self.stalled = true;
                Ok(None)
            }
        }
    }

    /// The field's move from the current pose along `force`; `None` when it would leave the
    /// workspace and that counts as a stall, or when the force gives no finite direction.
    fn field_step(&self, force: Vec2) -> Option<Vec2> {
        let limit = self.params.step.min(self.p.distance(self.goal));
        let fnorm = force.norm();
        let d = match self.params.motion {
            Motion::Step if fnorm.is_finite() => force * (limit / fnorm),
            Motion::Gradient { alpha } if fnorm.is_finite() && (fnorm * alpha).is_finite() => {
                let d = force * alpha;
                let n = d.norm();
                if n > limit {
                    d * (limit / n)
                } else {
                    d
                }
            }
            // A force too large to square: its direction, scaled first, at the full step.
            _ => (force / force.x.abs().max(force.y.abs())).normalized() * limit,
        };
        let q = self.p + d;
        if !(q.x.is_finite() && q.y.is_finite()) || (self.bounds_stall && !self.world.contains_disc(q, self.radius)) {
            return None;
        }
        Some(q)
    }

    /// Step to `next` with the exact swept test; true on a collision.
    fn advance(&mut self, next: Vec2, clearance: f64, t: f64) -> bool {
        self.steps += 1;
        let dt = self.world.time_step;
        if let Some(hit) = self.world.swept_contact_during(self.p, next, self.radius, clearance, &mut self.poses, t, dt) {
            self.path.push(next);
            self.min_clearance = self.min_clearance.min(hit.clearance);
            self.collision = Some(CollisionInfo { contact: hit.contact, step: self.steps, time: hit.time, point: next });
            return true;
        }
        self.p = next;
        self.path.push(next);
        if !self.chain.is_stepping() {
            self.stalled = self.stall.push(next);
            self.chain.after_field_step(next, self.steps, &mut self.terms);
        }
        false
    }

    /// Within the goal tolerance: the last leg to the goal itself, swept like any step (in
    /// pieces of at most one step length, one time step each); false (planning goes on) when
    /// it is not clear.
    fn final_leg(&mut self, clearance: f64, t: f64) -> bool {
        let d = self.p.distance(self.goal);
        if d == 0.0 {
            return true;
        }
        let n = (d / self.params.step).ceil().max(1.0) as usize;
        let dt = self.world.time_step;
        let (from, mut poses) = (self.p, self.poses.clone());
        let (mut c, mut least) = (clearance, self.min_clearance);
        let mut leg = Vec::with_capacity(n);
        for k in 1..=n {
            let a = leg.last().copied().unwrap_or(from);
            let b = if k == n { self.goal } else { from + (self.goal - from) * (k as f64 / n as f64) };
            let tk = t + (k - 1) as f64 * dt;
            if self.world.swept_contact_during(a, b, self.radius, c, &mut poses, tk, dt).is_some() {
                return false;
            }
            c = self.field.sample(&mut poses, tk + dt, b, &self.terms).clearance;
            least = least.min(c);
            leg.push(b);
        }
        self.steps += n;
        self.p = self.goal;
        self.path.extend(leg);
        self.min_clearance = least;
        self.poses = poses;
        true
    }

    fn finish(self, status: Status, guide: Vec<Vec2>) -> PlanResult {
        let final_goal_distance = self.path.last().map_or(f64::INFINITY, |q| q.distance(self.goal));
        PlanResult {
            status,
            path_length: path_length(&self.path),
            final_goal_distance,
            path: self.path,
            steps: self.steps,
            min_clearance: self.min_clearance,
            time_step: self.world.time_step,
            escapes: self.chain.events,
            collision: self.collision,
            guide,
            smoothed: false,
        }
    }
}
