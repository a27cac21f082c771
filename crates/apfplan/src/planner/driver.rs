//! The APF planner's driver: the step loop owns time, the pose, the field step, stall
//! detection, collisions and the status; the escapes ([`super::escape`]) and the stages
//! ([`super::stages`]: the global guide before the loop, smoothing after it) do the rest.
//!
//! Every plan ends within `params.max_steps` steps with exactly one status: `reached` only
//! with the goal itself as the last point (the final leg swept like any step), `unreachable`
//! only with an independent proof ([`crate::shortest_path::provably_disconnected`]).

use super::controller::{Controller, Decision, State};
use super::kinematics::{arc_chords, integrate, Command, Kinematics, Robot};
use super::stages::{global_guide, smooth, track, Carrot, Guide};
use super::{CollisionInfo, PlanResult, PlannerParams, Problem, Status};
use crate::geometry::Vec2;
use crate::metrics::path_length;
use crate::world::{Hit, PoseCache, World};

/// The sagitta tolerance of a unicycle's arc in the swept test, as a fraction of the step.
pub const ARC_TOLERANCE: f64 = 1e-3;

/// Plan a path for `problem`. Always terminates within `params.max_steps` steps.
pub fn plan(problem: &Problem) -> PlanResult {
    let Problem { world, start, goal, radius, params } = problem;
    plan_in(world, *start, *goal, *radius, params)
}

/// [`plan`] with the parts of a [`Problem`] passed separately (no copy of the world).
pub fn plan_in(world: &World, start: Vec2, goal: Vec2, radius: f64, params: &PlannerParams) -> PlanResult {
    plan_robot(world, start, 0.0, goal, &Robot::holonomic(radius), params)
}

/// [`plan_in`] for a robot of any kinematics starting with `heading` (rad; a unicycle's path
/// then comes with its headings).
pub fn plan_robot(world: &World, start: Vec2, heading: f64, goal: Vec2, robot: &Robot, params: &PlannerParams) -> PlanResult {
    let (radius, robot) = (robot.radius, *robot);
    let (guide, carrot) = match params.guide.map(|g| (g, global_guide(world, start, goal, radius, params.step))) {
        None | Some((_, Guide::None)) => (Vec::new(), None),
        // Static worlds and a holonomic robot: the tracker stage plans instead of the loop.
        Some((_, Guide::Path(points))) if !world.is_dynamic() && matches!(robot.kinematics, Kinematics::Holonomic) => {
            let replan = |p: Vec2| match global_guide(world, p, goal, radius, params.step) {
                Guide::Path(r) => Some(r),
                _ => None,
            };
            let result = track(world, start, goal, radius, params, points, replan);
            return smoothed(world, radius, params, result);
        }
        Some((g, Guide::Path(points))) => (points.clone(), Some(Carrot::new(points, g.lookahead))),
        Some((_, Guide::Unreachable)) => {
            let mut result = Run::new(world, (start, heading), goal, robot, params, None).finish(Status::Unreachable, Vec::new());
            result.min_clearance = world.reported_clearance(start, radius);
            return result;
        }
    };
    let mut run = Run::new(world, (start, heading), goal, robot, params, carrot);
    let status = run.drive();
    smoothed(world, radius, params, run.finish(status, guide))
}

/// The smoothing stage on a reached result, when the parameters ask for it. A unicycle's path
/// (it has headings) is what the robot executed, arc by arc: a shortcut polyline is not, so it
/// is kept as walked.
fn smoothed(world: &World, radius: f64, params: &PlannerParams, mut result: PlanResult) -> PlanResult {
    if let (Some(margin), Status::Reached, true) = (params.smooth, result.status, result.headings.is_empty()) {
        if let Some(path) = smooth(world, &result.path, radius, margin, params.step) {
            result.steps = path.len() - 1;
            result.min_clearance = world.least_reported_clearance(&path, radius);
            result.path_length = path_length(&path);
            result.path = path;
            result.smoothed = true;
        }
    }
    result
}

/// The plant of one plan: the controller's moves executed in the scenario's world (the swept
/// test of each, the path, the clearance, the collision).
struct Run<'a> {
    world: &'a World,
    goal: Vec2,
    radius: f64,
    state: State,
    path: Vec<Vec2>,
    headings: Vec<f64>,
    min_clearance: f64,
    collision: Option<CollisionInfo>,
    poses: PoseCache,
    controller: Controller,
}

impl<'a> Run<'a> {
    fn new(world: &'a World, (start, heading): (Vec2, f64), goal: Vec2, robot: Robot, params: &PlannerParams, carrot: Option<Carrot>) -> Self {
        let mut path = Vec::with_capacity(params.max_steps.min(1 << 12) + 2);
        path.push(start);
        let headings = if robot.kinematics == Kinematics::Holonomic { Vec::new() } else { vec![heading] };
        Run {
            world,
            goal,
            radius: robot.radius,
            state: State { position: start, heading, speed: 0.0, yaw_rate: 0.0 },
            path,
            headings,
            min_clearance: f64::INFINITY,
            collision: None,
            poses: PoseCache::at(world, 0.0),
            controller: Controller::with_carrot(*params, robot, goal, carrot).with_period(world.time_step),
        }
    }

    /// The step loop: the controller's cycles against the scenario's world.
    fn drive(&mut self) -> Status {
        loop {
            let t = self.controller.steps() as f64 * self.world.time_step;
            let step = self.controller.step(self.world, &mut self.poses, self.state, t);
            self.min_clearance = self.min_clearance.min(step.least);
            match step.decision {
                Decision::Reached { leg, least } => {
                    self.min_clearance = self.min_clearance.min(least);
                    if let Some(&last) = leg.last() {
                        self.state.position = last;
                        self.path.extend(leg);
                    }
                    return Status::Reached;
                }
                Decision::End(status) => return status,
                Decision::Move { to, heading, command } => {
                    if self.advance(to, heading, command, step.clearance, t) {
                        return Status::Collision;
                    }
                }
            }
        }
    }

    /// Execute one move with the exact swept test (a unicycle's arc as chords, see
    /// [`arc_chords`]); true on a collision.
    #[inline(always)]
    fn advance(&mut self, next: Vec2, heading: f64, command: Command, clearance: f64, t: f64) -> bool {
        let dt = self.world.time_step;
        let hit = if self.headings.is_empty() {
            self.world.swept_contact_during(self.state.position, next, self.radius, clearance, &mut self.poses, t, dt)
        } else {
            self.arc_contact(command, clearance, t)
        };
        self.path.push(next);
        if !self.headings.is_empty() {
            self.headings.push(heading);
        }
        if let Some(hit) = hit {
            self.min_clearance = self.min_clearance.min(hit.clearance);
            self.collision = Some(CollisionInfo { contact: hit.contact, step: self.controller.steps(), time: hit.time, point: next });
            return true;
        }
        self.state = State { position: next, heading, speed: command.speed, yaw_rate: command.yaw_rate };
        false
    }

    /// The swept test of a unicycle's arc over one period: each chord swept with the radius
    /// grown by the sagitta bound (conservative by at most [`ARC_TOLERANCE`] × step).
    fn arc_contact(&mut self, command: Command, clearance: f64, t: f64) -> Option<Hit> {
        let dt = self.world.time_step;
        let (v, w) = (command.speed, command.yaw_rate);
        let (k, sag) = arc_chords(v, w, dt, ARC_TOLERANCE * self.controller.params().step);
        let (mut a, h0) = (self.state.position, self.state.heading);
        for j in 1..=k {
            let (b, _) = integrate(self.state.position, h0, v, w, dt * j as f64 / k as f64);
            let c = if j == 1 { clearance - sag } else { f64::NEG_INFINITY };
            let tj = t + dt * (j - 1) as f64 / k as f64;
            if let Some(hit) = self.world.swept_contact_during(a, b, self.radius + sag, c, &mut self.poses, tj, dt / k as f64) {
                return Some(hit);
            }
            a = b;
        }
        None
    }

    fn finish(self, status: Status, guide: Vec<Vec2>) -> PlanResult {
        let final_goal_distance = self.path.last().map_or(f64::INFINITY, |q| q.distance(self.goal));
        PlanResult {
            status,
            path_length: path_length(&self.path),
            final_goal_distance,
            path: self.path,
            headings: self.headings,
            steps: self.controller.steps(),
            min_clearance: self.min_clearance,
            time_step: self.world.time_step,
            escapes: self.controller.into_escapes(),
            collision: self.collision,
            guide,
            smoothed: false,
        }
    }
}
