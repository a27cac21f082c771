//! Escapes from local minima as strategies: one trait, one file per strategy, a chain of them.
//!
//! On a stall the [`EscapeChain`] picks a strategy: the first one for a stall at a new place,
//! the next one each time the robot stalls again within the influence distance of the
//! previous stall point (the last one repeats). A strategy either reshapes the field (the
//! virtual target, virtual obstacles: [`Takeover::Reshaped`]) and the field moves the robot
//! on, or takes over the steps (boundary following, random walks: [`Takeover::Steps`]) until
//! it hands back. Each strategy owns its state.

mod boundary_following;
mod event;
mod random_walk;
mod virtual_obstacle;
mod virtual_target;

pub use boundary_following::{BoundaryFollower, BoundaryFollowing, FollowStep};
pub use event::{field_terms_at, EscapeEvent, FieldTerm};
pub use random_walk::{RandomWalk, RandomWalker};
pub use virtual_obstacle::VirtualObstacles;
pub use virtual_target::VirtualTargetEscape;

use super::followed_field::FieldView;
use super::{EscapeKind, EscapeParams, PlannerParams};
use crate::field::FieldTerms;
use crate::geometry::Vec2;
use crate::world::{Pose, World};

/// What an escape sees at a step.
pub struct Ctx<'a> {
    pub world: &'a World,
    /// The obstacles' exact poses now (empty when all are static).
    pub poses: &'a [Pose],
    pub radius: f64,
    pub goal: Vec2,
    /// The robot's position and the world time.
    pub p: Vec2,
    pub t: f64,
    /// Step length and the steps taken so far / still allowed.
    pub step: f64,
    pub steps: usize,
    pub steps_left: usize,
    /// The field the robot follows (goal or carrot, with the escapes' terms).
    pub field: FieldView<'a>,
    /// The field's force at `p`.
    pub force: Vec2,
    /// Whether a strategy may replay moves it looked ahead at: the world model is the whole
    /// world and the robot executes each move exactly (`plan()` with a holonomic robot; not a
    /// controller whose model is sensed anew every cycle, nor a unicycle).
    pub replay: bool,
}

/// How a strategy responds to a stall.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Takeover {
    /// The field was reshaped (its terms changed); the field moves the robot on. `target`:
    /// the strategy's point; `done`: the escape is over at once (a permanent term).
    Reshaped { target: Vec2, done: bool },
    /// The strategy moves the robot from now on, until it hands back.
    Steps,
}

/// One step of a strategy that took over the steps.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum EscapeStep {
    Move(Vec2),
    /// Over: the field takes over again here.
    HandBack,
    /// Stuck here: a new stall; `same_place` continues this stall (the chain's level rises and
    /// the strategy may retry with other settings).
    Stalled {
        same_place: bool,
    },
    /// The strategy went all the way around a closed boundary: a claim that the goal is
    /// unreachable, which the driver accepts only with an independent proof.
    Closed,
}

/// Where a stall is in the chain.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Stall {
    /// How many consecutive stalls at this place came before (0: a new place).
    pub level: usize,
    /// The previous stall point, if any.
    pub previous: Option<Vec2>,
    /// A new place, or a retry the previous strategy asked for (a fresh look is due).
    pub fresh: bool,
    /// How many times a stall came nearer the goal than every earlier one by more than the
    /// influence distance (the escape budget's progress): an escape's memory of the places it
    /// left is kept within one epoch.
    pub epoch: usize,
}

/// An escape strategy.
pub trait Escape {
    fn kind(&self) -> EscapeKind;
    /// A stall at `ctx.p`: reshape the field or take over the steps.
    fn on_stall(&mut self, ctx: &Ctx, stall: Stall, terms: &mut FieldTerms) -> Takeover;
    /// The next move while in charge (only after [`Takeover::Steps`]).
    fn step(&mut self, _ctx: &Ctx) -> EscapeStep {
        EscapeStep::HandBack
    }
    /// After each field step while this strategy's escape is open; true when it is over.
    fn after_field_step(&mut self, _p: Vec2, _stall_point: Vec2, _steps: usize, _terms: &mut FieldTerms) -> bool {
        false
    }
    /// Another stall interrupts this strategy: drop its temporary terms.
    fn interrupt(&mut self, _terms: &mut FieldTerms) {}
}

/// Most escapes at one step: more means the strategies do not free the robot there.
pub const MAX_ESCAPES_PER_STEP: usize = 16;

/// The strategies of a plan, the escapes so far, and the strategy in charge.
pub struct EscapeChain {
    strategies: Vec<Box<dyn Escape>>,
    /// The chain's order as indices into `strategies`.
    order: Vec<usize>,
    max_escapes: usize,
    repeat_radius: f64,
    /// The stall point nearest the goal so far (its distance), and the escapes since a stall
    /// came nearer than that by more than `repeat_radius`.
    best_goal_distance: f64,
    since_progress: usize,
    level: usize,
    epoch: usize,
    same_place: bool,
    stepping: Option<usize>,
    pub events: Vec<EscapeEvent>,
}

impl EscapeChain {
    pub fn new(params: &PlannerParams) -> Self {
        let esc: &EscapeParams = &params.escape;
        let mut strategies: Vec<Box<dyn Escape>> = Vec::new();
        let mut order = Vec::new();
        for kind in esc.chain() {
            let i = match strategies.iter().position(|s| s.kind() == kind) {
                Some(i) => i,
                None => {
                    strategies.push(strategy(kind, params));
                    strategies.len() - 1
                }
            };
            order.push(i);
        }
        let repeat_radius = params.field.repulsive.influence;
        EscapeChain {
            strategies,
            order,
            max_escapes: esc.max_escapes,
            repeat_radius,
            best_goal_distance: f64::INFINITY,
            since_progress: 0,
            level: 0,
            epoch: 0,
            same_place: false,
            stepping: None,
            events: Vec::new(),
        }
    }

    /// Whether a strategy moves the robot now.
    pub fn is_stepping(&self) -> bool {
        self.stepping.is_some()
    }

    /// A stall at `ctx.p`: start the next strategy; false when none is left, or after
    /// `max_escapes` escapes without progress (no stall nearer the goal than every earlier
    /// one by more than the influence distance: a long way through clutter may take many
    /// escapes, a trap takes them all at one place).
    pub fn on_stall(&mut self, ctx: &Ctx, terms: &mut FieldTerms) -> bool {
        let dg = ctx.p.distance(ctx.goal);
        if dg < self.best_goal_distance - self.repeat_radius || self.best_goal_distance.is_infinite() {
            self.best_goal_distance = dg;
            self.since_progress = 0;
            self.epoch += 1;
        }
        let previous = self.events.last().map(|e| e.stall_point);
        let repeated = self.same_place || previous.is_some_and(|q| q.distance(ctx.p) <= self.repeat_radius);
        let fresh = !repeated || std::mem::take(&mut self.same_place);
        self.level = if repeated { self.level + 1 } else { 0 };
        let Some(&i) = self.order.get(self.level.min(self.order.len().max(1) - 1)) else { return false };
        // A strategy that reshapes the field without the robot moving (a virtual obstacle that
        // does not free it) could pile up escapes at one step: at most a few per step.
        let at_this_step = self.events.iter().rev().take_while(|e| e.step == ctx.steps).count();
        if self.since_progress >= self.max_escapes || at_this_step >= MAX_ESCAPES_PER_STEP {
            return false;
        }
        self.since_progress += 1;
        self.end(ctx.steps, None);
        for s in self.strategies.iter_mut() {
            s.interrupt(terms);
        }
        let s = &mut self.strategies[i];
        let mut event = EscapeEvent { kind: s.kind(), step: ctx.steps, stall_point: ctx.p, target: ctx.p, released_step: None, term: None };
        match s.on_stall(ctx, Stall { level: self.level, previous, fresh, epoch: self.epoch }, terms) {
            Takeover::Reshaped { target, done } => {
                event.target = target;
                event.released_step = done.then_some(ctx.steps);
                event.term = match event.kind {
                    EscapeKind::VirtualTarget => terms.virtual_target.map(FieldTerm::Target),
                    EscapeKind::VirtualObstacle => terms.virtual_obstacles.last().copied().map(FieldTerm::Obstacle),
                    _ => None,
                };
            }
            Takeover::Steps => self.stepping = Some(i),
        }
        self.events.push(event);
        true
    }

    /// The move of the strategy in charge; anything but a move ends its escape at `ctx.p`.
    pub fn step(&mut self, ctx: &Ctx) -> EscapeStep {
        let Some(i) = self.stepping else { return EscapeStep::HandBack };
        let s = self.strategies[i].step(ctx);
        if !matches!(s, EscapeStep::Move(_)) {
            self.stepping = None;
            self.end(ctx.steps, Some(ctx.p));
            self.same_place = matches!(s, EscapeStep::Stalled { same_place: true });
        }
        s
    }

    /// After a field step to `p`: a reshaping strategy may end its escape.
    pub fn after_field_step(&mut self, p: Vec2, steps: usize, terms: &mut FieldTerms) {
        let Some(last) = self.events.last_mut() else { return };
        if last.released_step.is_some() {
            return;
        }
        if let Some(s) = self.strategies.iter_mut().find(|s| s.kind() == last.kind) {
            if s.after_field_step(p, last.stall_point, steps, terms) {
                last.released_step = Some(steps);
            }
        }
    }

    /// End the open escape (if any) at `step`, optionally recording where.
    pub fn end(&mut self, step: usize, at: Option<Vec2>) {
        if let Some(last) = self.events.last_mut() {
            if last.released_step.is_none() {
                last.released_step = Some(step);
                if let Some(q) = at {
                    last.target = q;
                }
            }
        }
    }
}

fn strategy(kind: EscapeKind, params: &PlannerParams) -> Box<dyn Escape> {
    let esc = &params.escape;
    match kind {
        EscapeKind::VirtualTarget => Box::new(VirtualTargetEscape::new(esc.virtual_target, params.field.attractive.gain)),
        EscapeKind::BoundaryFollowing => Box::new(BoundaryFollowing::new(esc.boundary, params.field.repulsive.influence)),
        EscapeKind::RandomWalk => Box::new(RandomWalk::new(esc.random_walk, params.max_steps)),
        EscapeKind::VirtualObstacle => Box::new(VirtualObstacles::new(esc.virtual_obstacle, params.field.attractive)),
    }
}
