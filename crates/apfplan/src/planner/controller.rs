//! The online controller (ruckig's shape: an input object in, an output object with a status
//! out): one control cycle is one planner step. It keeps stall detection, the escapes (and the
//! paper's virtual target) and the carrot across calls, and owns the step rule — `plan()`
//! ([`super::plan`]) is this controller run in a loop against the scenario's own world model.
//!
//! [`Controller::update`] builds its world model from what the robot senses this cycle (shape
//! obstacles at their sensed poses, with velocities; a laser scan as a point cloud) beside an
//! optional known static world, evaluated at model time 0 = the input's time; the driver calls
//! [`Controller::step`] with the scenario's world and its own time instead.

use super::escape::{Ctx, EscapeChain, EscapeStep};
use super::followed_field::FollowedField;
use super::kinematics::{integrate, Command, Kinematics, Robot};
use super::stages::{global_guide, Carrot, Guide};
use super::{EscapeEvent, EscapeKind, Motion, PlannerParams, StallDetector, Status};
use crate::field::FieldTerms;
use crate::geometry::{Shape, Vec2};
use crate::shortest_path::provably_disconnected;
use crate::world::{PoseCache, World};

/// The robot's state at a cycle.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct State {
    pub position: Vec2,
    /// Heading θ (rad); a holonomic robot keeps it.
    pub heading: f64,
    /// Forward speed and yaw rate now (the accelerations of a unicycle are limited from them).
    pub speed: f64,
    pub yaw_rate: f64,
}

/// What one cycle decided.
#[derive(Clone, Debug, PartialEq)]
pub enum Decision {
    /// Execute `command` for one period; the robot is then at `to` with `heading`.
    Move { to: Vec2, heading: f64, command: Command },
    /// Within the goal tolerance. A holonomic robot's last leg to the goal itself (`leg`, in
    /// pieces of at most one step, one period each, swept and clear; its least clearance
    /// `least`); empty for a unicycle, which stops within the tolerance.
    Reached { leg: Vec<Vec2>, least: f64 },
    /// The controller gave up with this status.
    End(Status),
}

/// One cycle's decision with the clearance at the robot's position: `clearance` from the last
/// field evaluation, `least` the least over the cycle's evaluations (the same point and time).
#[derive(Clone, Debug, PartialEq)]
pub struct Step {
    pub decision: Decision,
    pub clearance: f64,
    pub least: f64,
}

/// The online APF controller.
pub struct Controller {
    params: PlannerParams,
    robot: Robot,
    /// Seconds per cycle.
    period: f64,
    goal: Vec2,
    field: FollowedField,
    terms: FieldTerms,
    chain: EscapeChain,
    stall: StallDetector,
    /// A stall seen after a step (or asked for by an escape), handled at the next cycle after
    /// that point's clearance and goal test, so a stall inside the goal tolerance is `reached`.
    stalled: bool,
    /// With a step-taking or field-reshaping escape in the chain, a field step that would
    /// leave the workspace is a stall, not a collision (the paper's own method keeps it one).
    bounds_stall: bool,
    /// Cycles that moved the robot (a final leg counts its pieces).
    steps: usize,
    /// The last move was a field step: the next cycle records the position it reached.
    observe: bool,
    /// This cycle's model is sensed (it changes from cycle to cycle).
    pub(super) sensing: bool,
    pub(super) model: super::sensed::Model,
}

impl Controller {
    /// A controller toward `goal` with a period of 1 s (see [`Controller::with_period`]).
    pub fn new(params: PlannerParams, robot: Robot, goal: Vec2) -> Self {
        Controller::with_carrot(params, robot, goal, None)
    }

    /// The guide stage for an online controller (the `guided` preset): the global path from
    /// `from` on `world` — what the controller knows of the world — followed with a carrot
    /// from now on. Without a guide in the parameters, the controller as it is.
    /// `Err(Status::Unreachable)` when the guide proves that no path exists.
    pub fn with_guide(mut self, world: &World, from: Vec2) -> Result<Self, Status> {
        let Some(g) = self.params.guide else { return Ok(self) };
        match global_guide(world, from, self.goal, self.robot.radius, self.params.step) {
            Guide::None => Ok(self),
            Guide::Path(points) => {
                self.field = FollowedField::new(self.params.field, self.robot.radius, self.goal, Some(Carrot::new(points, g.lookahead)));
                Ok(self)
            }
            Guide::Unreachable => Err(Status::Unreachable),
        }
    }

    pub(super) fn with_carrot(params: PlannerParams, robot: Robot, goal: Vec2, carrot: Option<Carrot>) -> Self {
        Controller {
            params,
            robot,
            period: 1.0,
            goal,
            field: FollowedField::new(params.field, robot.radius, goal, carrot),
            terms: FieldTerms::default(),
            chain: EscapeChain::new(&params),
            stall: StallDetector::new(params.stall, params.step),
            stalled: false,
            bounds_stall: params.escape.chain().any(|k| k != EscapeKind::VirtualTarget),
            steps: 0,
            observe: false,
            sensing: false,
            model: super::sensed::Model::default(),
        }
    }

    /// The same controller with `period` seconds per cycle (finite, > 0).
    pub fn with_period(mut self, period: f64) -> Self {
        self.period = period;
        self
    }

    pub fn params(&self) -> &PlannerParams {
        &self.params
    }

    pub fn robot(&self) -> &Robot {
        &self.robot
    }

    pub fn period(&self) -> f64 {
        self.period
    }

    pub fn goal(&self) -> Vec2 {
        self.goal
    }

    /// Cycles that moved the robot so far.
    pub fn steps(&self) -> usize {
        self.steps
    }

    /// The escapes so far.
    pub fn escapes(&self) -> &[EscapeEvent] {
        &self.chain.events
    }

    pub(super) fn into_escapes(self) -> Vec<EscapeEvent> {
        self.chain.events
    }

    /// The escape open now, if any.
    pub fn open_escape(&self) -> Option<EscapeKind> {
        self.chain.events.last().filter(|e| e.released_step.is_none()).map(|e| e.kind)
    }

    /// The point the robot is pulled toward: the paper's virtual target while it is held,
    /// else the attractor (the goal, or the guided planner's carrot).
    pub fn target(&self) -> Vec2 {
        self.terms.virtual_target.map_or(self.field.attractor(), |v| v.point)
    }

    /// The escapes' field terms now.
    pub fn terms(&self) -> &FieldTerms {
        &self.terms
    }

    /// One cycle in `world` at time `t` (the step rule): the field at the robot's position,
    /// the goal test, stall detection and the escapes, then the move the kinematics allow.
    #[inline(always)]
    pub fn step(&mut self, world: &World, poses: &mut PoseCache, s: State, t: f64) -> Step {
        let p = s.position;
        if std::mem::take(&mut self.observe) {
            self.stalled = self.stall.push(p);
            self.chain.after_field_step(p, self.steps, &mut self.terms);
        }
        let mut least = f64::INFINITY;
        loop {
            let sample = self.field.sample(world, poses, t, p, &self.terms);
            let clearance = sample.clearance;
            least = least.min(clearance);
            let done = |decision| Step { decision, clearance, least };
            if p.distance(self.goal) <= self.params.goal_tolerance {
                if let Some((leg, leg_least)) = self.arrive(world, poses, p, clearance, t) {
                    return done(Decision::Reached { leg, least: leg_least });
                }
            }
            let stepping = self.chain.is_stepping();
            if stepping && self.steps >= self.params.max_steps {
                return done(Decision::End(Status::MaxSteps));
            }
            let force = sample.force();
            let stalled = !stepping && (std::mem::take(&mut self.stalled) || self.stall.force_vanishes(force.norm()));
            let want = if stepping || stalled {
                match self.escape_turn(world, poses, p, stepping, t, force) {
                    Ok(Some(q)) => q,
                    Ok(None) => continue,
                    Err(status) => return done(Decision::End(status)),
                }
            } else if self.steps >= self.params.max_steps {
                return done(Decision::End(Status::MaxSteps));
            } else {
                match self.field_step(world, p, force) {
                    Some(q) => q,
                    None => {
                        self.stalled = true;
                        continue;
                    }
                }
            };
            self.steps += 1;
            self.observe = !self.chain.is_stepping();
            return done(self.execute(s, want));
        }
    }

    /// The move toward `want` that the kinematics allow over one period.
    fn execute(&self, s: State, want: Vec2) -> Decision {
        match self.robot.kinematics {
            Kinematics::Holonomic => {
                let velocity = (want - s.position) / self.period;
                Decision::Move { to: want, heading: s.heading, command: Command { velocity, speed: velocity.norm(), yaw_rate: 0.0 } }
            }
            Kinematics::DiffDrive(dd) => {
                let rho = s.position.distance(self.goal);
                let (v, w) = dd.command(want - s.position, s.heading, s.speed, s.yaw_rate, self.period, rho);
                let (to, heading) = integrate(s.position, s.heading, v, w, self.period);
                let velocity = Vec2::new(s.heading.cos(), s.heading.sin()) * v;
                Decision::Move { to, heading, command: Command { velocity, speed: v, yaw_rate: w } }
            }
        }
    }

    /// A turn of the escapes: the move of the strategy in charge (`stepping`), or a new stall
    /// handed to the chain. `Ok(None)`: evaluate the field again; `Err`: the controller gives up.
    fn escape_turn(&mut self, world: &World, poses: &mut PoseCache, p: Vec2, stepping: bool, t: f64, force: Vec2) -> Result<Option<Vec2>, Status> {
        let steps_left = self.params.max_steps.saturating_sub(self.steps);
        let poses = poses.all_exact(world, t);
        let (radius, goal, step, steps) = (self.robot.radius, self.goal, self.params.step, self.steps);
        let replay = !self.sensing && self.robot.kinematics == Kinematics::Holonomic;
        let ctx = Ctx { world, poses, radius, goal, p, t, step, steps, steps_left, field: self.field.view(world), force, replay };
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

    /// The field's move from `p` along `force`; `None` when it would leave the workspace and
    /// that counts as a stall, or when the force gives no finite direction.
    #[inline(always)]
    fn field_step(&self, world: &World, p: Vec2, force: Vec2) -> Option<Vec2> {
        let limit = self.params.step.min(p.distance(self.goal));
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
        let q = p + d;
        if !(q.x.is_finite() && q.y.is_finite()) || (self.bounds_stall && !world.contains_disc(q, self.robot.radius)) {
            return None;
        }
        Some(q)
    }

    /// Within the goal tolerance: a holonomic robot's last leg to the goal itself, swept like
    /// any step (in pieces of at most one step length, one period each), with its least
    /// clearance; `None` (the controller goes on) when it is not clear or does not fit in the
    /// steps left (a plan ends within `max_steps`). A unicycle stops here.
    fn arrive(&mut self, world: &World, poses: &mut PoseCache, from: Vec2, clearance: f64, t: f64) -> Option<(Vec<Vec2>, f64)> {
        if matches!(self.robot.kinematics, Kinematics::DiffDrive(_)) {
            return Some((Vec::new(), f64::INFINITY));
        }
        let d = from.distance(self.goal);
        if d == 0.0 {
            return Some((Vec::new(), f64::INFINITY));
        }
        let n = (d / self.params.step).ceil().max(1.0) as usize;
        if self.steps + n > self.params.max_steps {
            // The leg does not fit in the step budget: not reached within it.
            return None;
        }
        let (dt, radius) = (self.period, self.robot.radius);
        let mut leg_poses = poses.clone();
        let (mut c, mut least) = (clearance, f64::INFINITY);
        let mut leg = Vec::with_capacity(n);
        for k in 1..=n {
            let a = leg.last().copied().unwrap_or(from);
            let b = if k == n { self.goal } else { from + (self.goal - from) * (k as f64 / n as f64) };
            let tk = t + (k - 1) as f64 * dt;
            if world.swept_contact_during(a, b, radius, c, &mut leg_poses, tk, dt).is_some() {
                return None;
            }
            c = self.field.sample(world, &mut leg_poses, tk + dt, b, &self.terms).clearance;
            least = least.min(c);
            leg.push(b);
        }
        self.steps += n;
        *poses = leg_poses;
        Some((leg, least))
    }
}

/// A sensed shape obstacle: its shape at its pose now, and its velocity (zero: static).
#[derive(Clone, Debug, PartialEq)]
pub struct Obstacle {
    pub shape: Shape,
    pub velocity: Vec2,
}
