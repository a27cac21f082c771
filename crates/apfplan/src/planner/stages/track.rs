//! The `guided` planner's tracker (static worlds): the field follows a carrot on the global
//! path — attraction and goal factor toward the carrot, repulsion limited to the corridor the
//! path proved free (its influence capped by the clearance of the global path around the
//! robot's progress), every step under the exact swept test. A step the swept test refuses,
//! or a stall, hands the robot to the path itself: back to its projection on the path, then
//! along the path in steps; a move the path cannot make either (the robot stranded beside
//! it) replans from the current pose, and, failing that, walks back along its own clear track
//! to the start and follows the global path from there. So the plan reaches the goal whenever
//! the global path does, within the step budget. The field's own steps are watched: a robot
//! whose walked length runs ahead of its progress along the path (it slides along a wall
//! instead of following) is handed to the path too. And the plan is never much worse than
//! the global path it follows: a reached plan more than [`MAX_DETOUR`] longer than the global
//! path, or a plan that does not reach, gives way to the global path itself, walked in swept
//! steps from the start, when that reaches.

use super::carrot::Carrot;
use crate::field::{evaluate_field_at, FieldParams, FieldTerms};
use crate::geometry::Vec2;
use crate::metrics::path_length;
use crate::planner::{PlanResult, PlannerParams, StallDetector, Status};
use crate::world::{LeastClearance, PoseCache, World};

/// Replans from the current pose before the tracker gives the field up for good.
const MAX_REPLANS: usize = 3;

/// The most a reached plan may exceed the length of the global path it follows (a fraction
/// of it): the price of the clearance the field keeps; beyond it, the global path itself.
pub const MAX_DETOUR: f64 = 0.02;

/// While the field tracks, its walked length may exceed the progress along the path by this
/// fraction of the progress plus [`DRIFT_STEPS`] steps; beyond it (the robot oscillates in
/// place, or slides along a wall), the robot follows the path.
const DRIFT: f64 = 0.02;
const DRIFT_STEPS: f64 = 3.0;

struct Tracker<'a> {
    world: &'a World,
    goal: Vec2,
    radius: f64,
    params: &'a PlannerParams,
    path: Vec<Vec2>,
    /// Length of `path`.
    walked: f64,
    min_clearance: LeastClearance,
}

impl Tracker<'_> {
    fn p(&self) -> Vec2 {
        *self.path.last().unwrap_or(&self.goal)
    }

    fn clear(&self, a: Vec2, b: Vec2) -> bool {
        self.world.swept_contact(a, b, self.radius).is_none()
    }

    fn budget_left(&self) -> bool {
        self.path.len() <= self.params.max_steps
    }

    /// Take the straight move to `q` in pieces of at most one step, each swept; false (and no
    /// move) when some piece is not clear or the budget runs out first. (Swept piece by piece,
    /// each a short query of the spatial index, not the whole move's box at once.)
    fn walk_to(&mut self, q: Vec2) -> bool {
        let from = self.p();
        let n = (from.distance(q) / self.params.step).ceil().max(1.0) as usize;
        if self.path.len() + n > self.params.max_steps + 1 {
            return false;
        }
        let piece = |k: usize| if k == n { q } else { from + (q - from) * (k as f64 / n as f64) };
        if !(1..=n).all(|k| self.clear(piece(k - 1), piece(k))) {
            return false;
        }
        for k in 1..=n {
            self.push(piece(k));
        }
        true
    }

    fn push(&mut self, q: Vec2) {
        self.min_clearance.add(self.world, q, self.radius);
        self.walked += self.p().distance(q);
        self.path.push(q);
    }

    /// The plan's result: the path walked, with `status`; `guide` the first global path.
    fn result(self, status: Status, guide: Vec<Vec2>) -> PlanResult {
        PlanResult {
            status,
            path_length: path_length(&self.path),
            final_goal_distance: self.p().distance(self.goal),
            steps: self.path.len() - 1,
            min_clearance: self.min_clearance.value(),
            time_step: self.world.time_step,
            escapes: Vec::new(),
            collision: None,
            guide,
            smoothed: false,
            headings: Vec::new(),
            path: self.path,
        }
    }

    /// Follow `route` from the robot's projection on it to its end, every piece swept; false
    /// when a piece is not clear or the budget runs out.
    fn follow(&mut self, route: &Carrot, from_progress: f64) -> bool {
        let q = route.point_at(from_progress);
        if !self.walk_to(q) {
            return false;
        }
        let pts = route.points();
        let start = route.index_after(from_progress);
        for &v in &pts[start..] {
            if !self.walk_to(v) {
                return false;
            }
        }
        true
    }
}

/// The field's parameters with the repulsion's influence capped at `cap`.
fn capped(field: &FieldParams, cap: f64) -> FieldParams {
    let mut f = *field;
    f.repulsive.influence = f.repulsive.influence.min(cap.max(0.0));
    f
}

/// Track `route` (a clear global path from `start` to `goal`) in the static `world`; the
/// result as the driver reports it (no escapes). `replan(p)` gives a clear global path from
/// `p` to the goal.
pub fn track(
    world: &World,
    start: Vec2,
    goal: Vec2,
    radius: f64,
    params: &PlannerParams,
    route: Vec<Vec2>,
    replan: impl Fn(Vec2) -> Option<Vec<Vec2>>,
) -> PlanResult {
    let fresh = || {
        let mut min_clearance = LeastClearance::new();
        min_clearance.add(world, start, radius);
        Tracker { world, goal, radius, params, path: vec![start], walked: 0.0, min_clearance }
    };
    let mut t = fresh();
    let mut run = Pursuit::new(world, radius, params, route);
    let status = loop {
        let p = t.p();
        if p.distance(goal) <= params.goal_tolerance && (p == goal || t.walk_to(goal)) {
            break Status::Reached;
        }
        if !t.budget_left() {
            break Status::MaxSteps;
        }
        if run.tracking && run.field_step(&mut t) {
            continue;
        }
        // Refused or stalled: the path itself.
        let progress = run.carrot.progress();
        if t.follow(&run.carrot, progress) {
            continue;
        }
        if !t.budget_left() {
            break Status::MaxSteps;
        }
        if let Some(status) = run.recover(&mut t, &replan) {
            break status;
        }
    };
    // Never much worse than the global path: the path itself when the plan is longer by more
    // than MAX_DETOUR or does not reach, and the path reaches.
    let guide_length = path_length(&run.guide);
    if status != Status::Reached || t.walked > guide_length * (1.0 + MAX_DETOUR) {
        let mut direct = fresh();
        let walked_it = run.guide.first() == Some(&start) && run.guide[1..].iter().all(|&v| direct.walk_to(v));
        if walked_it && direct.p() == goal && (status != Status::Reached || direct.walked < t.walked) {
            return direct.result(Status::Reached, run.guide);
        }
    }
    t.result(status, run.guide)
}

/// The tracker's pursuit of the route: the carrot and the corridor of the route followed now,
/// stall detection, and the replans spent.
struct Pursuit<'a> {
    world: &'a World,
    radius: f64,
    lookahead: f64,
    /// The first global path (the route walked back to as the last resort).
    guide: Vec<Vec2>,
    carrot: Carrot,
    corridor: Corridor,
    stall: StallDetector,
    poses: PoseCache,
    replans: usize,
    tracking: bool,
    /// The walked length and the progress when the field began tracking the current route.
    since: (f64, f64),
}

impl<'a> Pursuit<'a> {
    fn new(world: &'a World, radius: f64, params: &PlannerParams, route: Vec<Vec2>) -> Self {
        let lookahead = params.guide.map_or(params.step, |g| g.lookahead).max(params.step);
        let guide = route.clone();
        let carrot = Carrot::new(route, lookahead);
        // The clearance of the route at its points, for the corridor cap.
        let corridor = corridor_of(world, &carrot, radius);
        let (stall, poses) = (StallDetector::new(params.stall, params.step), PoseCache::at(world, 0.0));
        Pursuit { world, radius, lookahead, guide, carrot, corridor, stall, poses, replans: 0, tracking: true, since: (0.0, 0.0) }
    }

    /// One step of the field toward the carrot, repulsion capped by the corridor, swept: true
    /// when it was taken and the robot does not stall; otherwise tracking ends (false).
    fn field_step(&mut self, t: &mut Tracker) -> bool {
        let (p, params, goal) = (t.p(), t.params, t.goal);
        let c = self.carrot.update(p);
        // Sliding instead of following: the walked length runs ahead of the progress.
        let (walked, progress) = (t.walked - self.since.0, self.carrot.progress() - self.since.1);
        if walked > progress * (1.0 + DRIFT) + DRIFT_STEPS * params.step {
            self.tracking = false;
            return false;
        }
        let cap = self.corridor.cap(self.carrot.progress(), self.lookahead);
        let field = capped(&params.field, cap);
        let sample = evaluate_field_at(&field, self.world, &mut self.poses, 0.0, self.radius, c, p, &FieldTerms::default());
        let f = sample.force();
        let limit = params.step.min(p.distance(c).max(1e-12 * params.step)).min(p.distance(goal));
        let n = f.norm();
        let q = if n.is_finite() && n > params.stall.force_threshold { p + f * (limit / n) } else { p };
        // The step is taken only when the robot still sees the path from there (so that it
        // can always go back to it in a straight line): at once when the move back lies in the
        // clear disc around p (the field's exact clearance there), else by the swept test.
        let sees_path = |q: Vec2| {
            let back = self.carrot.projection(q);
            sample.clearance > p.distance(q) + q.distance(back) + 1e-9 * params.step || t.clear(q, back)
        };
        if q != p && q.x.is_finite() && q.y.is_finite() && self.world.contains_disc(q, self.radius) && t.clear(p, q) && sees_path(q) {
            t.push(q);
            if !self.stall.push(q) {
                return true;
            }
        }
        self.tracking = false;
        false
    }

    /// Stranded beside the path: replan from here (at most [`MAX_REPLANS`] times), or walk
    /// back along the track and follow the first route from the start. `None` to go on; the
    /// final status when that fails too.
    fn recover(&mut self, t: &mut Tracker, replan: &impl Fn(Vec2) -> Option<Vec<Vec2>>) -> Option<Status> {
        let p = t.p();
        if self.replans < MAX_REPLANS {
            self.replans += 1;
            if let Some(r) = replan(p).filter(|r| r.len() >= 2) {
                self.carrot = Carrot::new(r, self.lookahead);
                self.corridor = corridor_of(self.world, &self.carrot, self.radius);
                self.stall.reset();
                self.tracking = true;
                self.since = (t.walked, 0.0);
                return None;
            }
        }
        let back: Vec<Vec2> = t.path.iter().rev().skip(1).copied().collect();
        let ok = back.into_iter().all(|q| t.walk_to(q));
        let home = Carrot::new(self.guide.clone(), self.lookahead);
        if !(ok && t.follow(&home, 0.0)) {
            return Some(if t.budget_left() { Status::LocalMinimum } else { Status::MaxSteps });
        }
        None
    }
}

/// The clearance of a route piece by piece.
struct Corridor {
    /// Arc length at each point of the route.
    arc: Vec<f64>,
    /// The least clearance of each piece (the point's own for a one-point route).
    clearance: Vec<f64>,
}

impl Corridor {
    /// The least clearance of the route's pieces within `window` of arc length `s`.
    fn cap(&self, s: f64, window: f64) -> f64 {
        let i = self.arc.partition_point(|&a| a < s - window).saturating_sub(1);
        let mut best = f64::INFINITY;
        for k in i..self.clearance.len() {
            if self.arc[k] > s + window {
                break;
            }
            best = best.min(self.clearance[k]);
        }
        best
    }
}

/// The corridor of a route: the exact clearance of the swept disc along each piece (a piece
/// passing an obstacle's corner is as narrow as its closest point, not its ends).
fn corridor_of(world: &World, route: &Carrot, radius: f64) -> Corridor {
    let pts = route.points();
    let mut arc = Vec::with_capacity(pts.len());
    let mut s = 0.0;
    for (i, p) in pts.iter().enumerate() {
        if i > 0 {
            s += p.distance(pts[i - 1]);
        }
        arc.push(s);
    }
    let clearance = if pts.len() < 2 {
        pts.iter().map(|&q| world.reported_clearance(q, radius)).collect()
    } else {
        pts.windows(2).map(|w| world.segment_clearance(w[0], w[1], radius, &[])).collect()
    };
    Corridor { arc, clearance }
}
