//! The APF planner: follow the force from the start until the goal is reached, a step
//! collides, the robot stalls with no escape left, or the step budget runs out.

use super::stall::StallDetector;
use super::virtual_target::{EscapeEvent, VirtualTargetEscape};
use super::{Escape, Motion, PlannerParams, Status};
use crate::field::evaluate_field_at;
use crate::geometry::Vec2;
use crate::metrics::path_length;
use crate::world::{Contact, PoseCache, World};

/// The input of one plan.
#[derive(Clone, Debug, PartialEq)]
pub struct Problem {
    pub world: World,
    pub start: Vec2,
    pub goal: Vec2,
    /// Robot radius r ≥ 0.
    pub radius: f64,
    pub params: PlannerParams,
}

/// Where and when a plan collided.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CollisionInfo {
    pub contact: Contact,
    /// Index of the step that collided (its end point is the last path point).
    pub step: usize,
    /// World time of the first contact within the step (exact for static obstacles and for
    /// obstacles translating at constant velocity; within a sub-step's chord otherwise).
    pub time: f64,
    pub point: Vec2,
}

/// The output of one plan.
#[derive(Clone, Debug, PartialEq)]
pub struct PlanResult {
    pub status: Status,
    /// Every position from the start on; on a collision the last one is the colliding point.
    pub path: Vec<Vec2>,
    /// Number of steps taken.
    pub steps: usize,
    pub path_length: f64,
    /// Least clearance to any obstacle over the path points, each obstacle in its pose at
    /// that point's time (moving obstacles included).
    pub min_clearance: f64,
    /// World time between consecutive path points (point k is at k·time_step).
    pub time_step: f64,
    pub final_goal_distance: f64,
    pub escapes: Vec<EscapeEvent>,
    pub collision: Option<CollisionInfo>,
}

impl PlanResult {
    pub fn reached(&self) -> bool {
        self.status == Status::Reached
    }
}

/// Plan a path for `problem`. Always terminates within `params.max_steps` steps.
pub fn plan(problem: &Problem) -> PlanResult {
    let Problem { world, start, goal, radius, params } = problem;
    plan_in(world, *start, *goal, *radius, params)
}

/// [`plan`] with the parts of a [`Problem`] passed separately (no copy of the world).
pub fn plan_in(world: &World, start: Vec2, goal: Vec2, radius: f64, params: &PlannerParams) -> PlanResult {
    let mut p = start;
    let mut path = Vec::with_capacity(params.max_steps.min(1 << 16) + 1);
    path.push(p);
    let mut min_clearance = f64::INFINITY;
    let mut stall = StallDetector::new(params.stall, params.step);
    let mut escape = match params.escape {
        Escape::None => None,
        Escape::VirtualTarget(vt) => Some(VirtualTargetEscape::new(vt, params.field.attractive.gain)),
    };
    let mut escapes: Vec<EscapeEvent> = Vec::new();
    let mut collision = None;
    let mut status = Status::MaxSteps;
    let mut steps = 0;
    let dt = world.time_step;
    let mut poses = PoseCache::at(world, 0.0);

    // A stall seen after a step is handled at the top of the next iteration, after that
    // point's clearance and goal test, so a stall inside the goal tolerance is `reached`.
    let mut stalled = false;
    loop {
        let t = steps as f64 * dt;
        let sample = evaluate_field_at(&params.field, world, &mut poses, t, radius, goal, p, escape.as_ref().and_then(|e| e.active()));
        min_clearance = min_clearance.min(sample.clearance);
        let to_goal = p.distance(goal);
        if to_goal.is_finite() && to_goal <= params.goal_tolerance {
            status = Status::Reached;
            break;
        }
        let force = sample.force();
        let fnorm = force.norm();
        if stalled || stall.force_vanishes(fnorm) {
            stalled = false;
            match escape.as_mut() {
                Some(esc) if escapes.len() < esc.max_escapes() => {
                    let previous = escapes.last().map(|e| e.stall_point);
                    if let Some(last) = escapes.last_mut() {
                        last.released_step.get_or_insert(steps);
                    }
                    let target = esc.place(world, poses.all_exact(world, t), radius, goal, p, steps, previous);
                    escapes.push(EscapeEvent { step: steps, stall_point: p, target, released_step: None });
                    stall.reset();
                    // Evaluate the field again with the new attractor before stepping.
                    continue;
                }
                _ => {
                    status = Status::LocalMinimum;
                    break;
                }
            }
        }
        if steps >= params.max_steps {
            break;
        }
        let limit = params.step.min(to_goal);
        let d = match params.motion {
            Motion::Step => force * (limit / fnorm),
            Motion::Gradient { alpha } => {
                let d = force * alpha;
                let n = d.norm();
                if n > limit { d * (limit / n) } else { d }
            }
        };
        let next = p + d;
        steps += 1;
        if let Some(hit) = world.swept_contact_during(p, next, radius, sample.clearance, &mut poses, t, dt) {
            path.push(next);
            min_clearance = min_clearance.min(hit.clearance);
            collision = Some(CollisionInfo { contact: hit.contact, step: steps, time: hit.time, point: next });
            status = Status::Collision;
            break;
        }
        p = next;
        path.push(p);
        stalled = stall.push(p);
        if let (Some(esc), Some(last)) = (escape.as_mut(), escapes.last_mut()) {
            if last.released_step.is_none() && esc.maybe_release(p, last.stall_point, steps) {
                last.released_step = Some(steps);
            }
        }
    }

    PlanResult {
        status,
        path_length: path_length(&path),
        final_goal_distance: path.last().map_or(f64::INFINITY, |q| q.distance(goal)),
        path,
        steps,
        min_clearance,
        time_step: dt,
        escapes,
        collision,
    }
}
