//! Boundary following: on a stall, walk along the boundary of the blocking obstacles at a set
//! clearance and hand back to the field by a leave rule (distance decrease or Bug2).
//!
//! The robot follows a level set of the distance to the union of all obstacles (and the
//! workspace bounds), so obstacles that touch or nearly touch are followed as one combined
//! boundary. Each step goes along the tangent of that level set with a proportional
//! correction toward the clearance setpoint; a step that would undercut the clearance floor
//! or sweep into an obstacle is turned away from the boundary in 15° increments.
//! A full loop around the hit point without a leave point relaxes the leave rule's clear
//! line to one step; a second loop proves that, at this clearance, the goal cannot be reached
//! around this boundary (status `unreachable`).
//!
//! Between escapes the field moves the robot, and it can carry the robot from a leave point
//! straight back to where it stalled (a free pocket whose exits are narrower than the followed
//! level set: the follower leaves at the pocket's tip toward the goal each time). The escape
//! therefore remembers its hit and leave points since the last progress toward the goal; on a
//! stall within d0 of an earlier hit point that earlier leave point is false: no follower
//! leaves within d0/2 of it again, and the next way out is looked for on both sides and at
//! every clearance down to the smallest at once (the first follower to reach a leave point).

use super::{Ctx, Escape, EscapeStep, Stall, Takeover};
use crate::field::FieldTerms;
use crate::geometry::Vec2;
use crate::planner::{BoundaryParams, EscapeKind, LeaveRule, StallDetector, StallParams, TurnSide};
use crate::world::{Pose, PoseCache, World};
use std::f64::consts::PI;

/// One step of boundary following.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum FollowStep {
    /// Move to this point.
    Move(Vec2),
    /// The leave rule holds: hand back to the field here.
    Leave,
    /// No direction keeps the clearance floor.
    Stuck,
    /// Two full loops without a leave point.
    Loop,
}

/// The state of one boundary-following escape.
#[derive(Clone, Debug)]
pub struct BoundaryFollower {
    params: BoundaryParams,
    side: f64,
    hit: Vec2,
    hit_goal_distance: f64,
    floor: f64,
    away: bool,
    loops: u32,
    steps: usize,
    /// Whether the follower already turned back at the workspace bounds.
    reversed: bool,
    near_bound: bool,
    anchor: Option<Vec2>,
    /// Net progress over the last steps: a follower that chatters in place is stuck.
    watch: StallDetector,
    /// Leave points from which the field brought the robot back to where it stalled, and the
    /// radius around each within which the follower does not leave again.
    false_leaves: Vec<Vec2>,
    refuse_radius: f64,
}

impl BoundaryFollower {
    /// Start following at the stall point `p`; `previous_side` is the side of the last
    /// boundary escape at the same place, kept by the `auto` rule.
    pub fn start(params: BoundaryParams, world: &World, poses: &[Pose], r: f64, goal: Vec2, p: Vec2, previous_side: Option<f64>) -> Self {
        let n = world.nearest_boundary(p, r, poses);
        let c = n.clearance;
        let n = n.normal;
        let side = match params.side {
            TurnSide::Left => 1.0,
            TurnSide::Right => -1.0,
            TurnSide::Auto => previous_side.unwrap_or_else(|| if n.perp().dot(goal - p) >= 0.0 { 1.0 } else { -1.0 }),
        };
        BoundaryFollower {
            params,
            side,
            hit: p,
            hit_goal_distance: p.distance(goal),
            floor: params.clearance.min(0.5 * c.max(0.0)),
            away: false,
            loops: 0,
            steps: 0,
            reversed: false,
            near_bound: false,
            anchor: None,
            watch: StallDetector::new(StallParams { force_threshold: 0.0, window: 40, fraction: 0.05 }, 1.0),
            false_leaves: Vec::new(),
            refuse_radius: 0.0,
        }
    }

    /// A follower that does not leave within `radius` of these points (leave points from
    /// which the field brought the robot back).
    pub fn refusing(mut self, points: &[Vec2], radius: f64) -> Self {
        self.false_leaves = points.to_vec();
        self.refuse_radius = radius;
        self
    }

    /// The `auto` side by look-ahead: follow both sides on copies, with the obstacles frozen
    /// in their current poses, alternating one step each for at most `budget` steps per side,
    /// and take the side that reaches a leave point first (neither: the tangent rule's side).
    /// Also returns the winning copy's moves up to its leave point, which a static world can
    /// replay instead of following again.
    #[allow(clippy::too_many_arguments)]
    pub fn start_probing(
        params: BoundaryParams,
        world: &World,
        poses: &[Pose],
        r: f64,
        goal: Vec2,
        p: Vec2,
        s: f64,
        budget: usize,
        force_at: &mut dyn FnMut(Vec2) -> Vec2,
        refuse: (&[Vec2], f64),
    ) -> (Self, Option<Vec<Vec2>>) {
        let rule = Self::start(params, world, poses, r, goal, p, None).refusing(refuse.0, refuse.1);
        if params.side != TurnSide::Auto {
            return (rule, None);
        }
        let both = [rule.clone(), rule.clone().with_side(-rule.side)];
        match Self::probe_first(&both, world, poses, r, goal, p, s, budget, force_at) {
            Some((_, side, moves)) => (rule.with_side(side), Some(moves)),
            None => (rule, None),
        }
    }

    /// Look-ahead over several followers (other sides, other clearances): follow each on a
    /// copy, one step each in turn, for at most `budget` steps each, and return the index of
    /// the first that reaches a leave point, the side it follows there (a copy that turned
    /// back at a bound follows the other) and its moves up to there.
    #[allow(clippy::too_many_arguments)]
    pub fn probe_first(
        followers: &[BoundaryFollower],
        world: &World,
        poses: &[Pose],
        r: f64,
        goal: Vec2,
        p: Vec2,
        s: f64,
        budget: usize,
        force_at: &mut dyn FnMut(Vec2) -> Vec2,
    ) -> Option<(usize, f64, Vec<Vec2>)> {
        let mut runs: Vec<_> = followers.iter().map(|f| (f.clone(), p, true, Vec::new())).collect();
        for _ in 0..budget {
            for (i, (f, q, alive, moves)) in runs.iter_mut().enumerate() {
                if !*alive {
                    continue;
                }
                match f.step(world, poses, r, goal, *q, s, force_at) {
                    FollowStep::Move(n) => {
                        *q = n;
                        moves.push(n);
                    }
                    FollowStep::Leave => return Some((i, if f.reversed { -f.side } else { f.side }, std::mem::take(moves))),
                    FollowStep::Stuck | FollowStep::Loop => *alive = false,
                }
            }
            if runs.iter().all(|r| !r.2) {
                break;
            }
        }
        None
    }

    /// A follower on a given side (+1 left, −1 right).
    pub fn with_side(mut self, side: f64) -> Self {
        self.side = side;
        self
    }

    /// +1: obstacle on the left (counter-clockwise around it); −1: on the right.
    pub fn side(&self) -> f64 {
        self.side
    }

    /// The clearance the follower guarantees from now on.
    pub fn floor(&self) -> f64 {
        self.floor
    }

    /// The next move from `p` for a step length `s`.
    ///
    /// `force_at` gives the field's force at a point: a leave point also needs the force to
    /// have a component toward the goal, so that the field does not push the robot straight
    /// back to where it stalled.
    #[allow(clippy::too_many_arguments)]
    pub fn step(&mut self, world: &World, poses: &[Pose], r: f64, goal: Vec2, p: Vec2, s: f64, force_at: &mut dyn FnMut(Vec2) -> Vec2) -> FollowStep {
        let crate::world::Nearest { clearance: c, normal: n, bound } = world.nearest_boundary(p, r, poses);
        // The workspace bounds are not an obstacle to go around (without walls they do not
        // repel): turn back once along the obstacles; a second time, give up.
        if bound && !world.walls && c < self.params.clearance + s {
            if !self.near_bound {
                self.near_bound = true;
                if self.reversed {
                    // From bound to bound along the obstacles without a leave point: the
                    // followed boundary and the bounds close the region, like a full loop.
                    return FollowStep::Loop;
                }
                self.reversed = true;
                self.side = -self.side;
                self.away = false;
                self.anchor = None;
                // The way back is the second pass: leave with the relaxed clear line.
                self.loops = 1;
            }
        } else {
            self.near_bound = false;
        }
        if c >= self.params.clearance {
            self.floor = self.params.clearance;
        }
        let dg = p.distance(goal);
        if self.steps >= 2 && dg < self.hit_goal_distance - s {
            let on_line = match self.params.leave {
                LeaveRule::Distance => true,
                LeaveRule::Bug2 => {
                    let m = goal - self.hit;
                    let len = m.norm();
                    len > 0.0 && (p - self.hit).cross(m).abs() / len <= s
                }
            };
            let look = if self.loops > 0 { s } else { self.params.lookahead };
            let refused = self.false_leaves.iter().any(|q| q.distance(p) < self.refuse_radius);
            if on_line && dg > 0.0 && !refused {
                let end = p + (goal - p) * (look.min(dg) / dg);
                if world.segment_clearance(p, end, r, poses) > 0.0 {
                    // The field takes over here: its first step (at most one step length along
                    // the force) must be free too, or the robot would collide at once.
                    let f = force_at(p);
                    if f.dot(goal - p) > 0.0 && world.segment_clearance(p, p + f.normalized() * s.min(dg), r, poses) > 0.0 {
                        return FollowStep::Leave;
                    }
                }
            }
        }
        // Loops are counted at the first point where the robot reached the boundary. The
        // setpoint sits above the clearance by half a step, or by half the clearance where
        // that is less (a narrowed clearance must fit a passage narrower than the step).
        let target = self.params.clearance + 0.5 * s.min(self.params.clearance);
        if self.anchor.is_none() && c <= target + s {
            self.anchor = Some(p);
        }
        let dh = self.anchor.map_or(0.0, |a| p.distance(a));
        let ring = (4.0 * s).max(self.params.clearance);
        if dh > ring {
            self.away = true;
        } else if self.away && dh < 1.5 * s {
            self.away = false;
            self.loops += 1;
            if self.loops >= 2 {
                return FollowStep::Loop;
            }
        }
        let t = n.perp() * self.side;
        let e = ((target - c) / s).clamp(-1.0, 1.0);
        let base = (t + n * e).normalized();
        for k in 0..=12 {
            let dir = base.rotated(-self.side * k as f64 * PI / 12.0);
            let q = p + dir * s;
            let cq = world.nearest_boundary(q, r, poses).clearance;
            if cq >= self.floor && world.segment_clearance(p, q, r, poses) > 0.0 {
                self.steps += 1;
                // The watch's window is in steps of length `s` (it was built for s = 1).
                if self.watch.push(q / s) {
                    return self.stuck();
                }
                return FollowStep::Move(q);
            }
        }
        self.stuck()
    }

    /// Stuck; after turning back at the workspace bounds, stuck at the other end of the
    /// boundary (a corner with the bounds): the region is closed, as by a loop.
    fn stuck(&self) -> FollowStep {
        if self.reversed {
            FollowStep::Loop
        } else {
            FollowStep::Stuck
        }
    }
}

/// How many times boundary following halves its clearance at one stall place before a full
/// loop counts as a claim of unreachability: down to 1/32 of the set clearance (on the
/// `cylinders` family, seed 1, 200 scenes: three halvings reach 195, five 197).
const MAX_NARROWING: u32 = 5;

/// Who moves the robot while boundary following is in charge.
#[derive(Clone, Debug)]
enum Following {
    Idle,
    Follow(BoundaryFollower),
    /// The moves of the look-ahead (static worlds): what following would do, replayed.
    Replay(Vec<Vec2>, usize),
}

/// The boundary-following escape: the side chosen by look-ahead on a fresh stall (kept on a
/// repeated one at the same place), the clearance halved up to five times for passages
/// narrower than it, a closed loop at the smallest clearance claimed as unreachable, and no
/// leave again near a leave point from which the field brought the robot back.
#[derive(Clone, Debug)]
pub struct BoundaryFollowing {
    params: BoundaryParams,
    narrowed: u32,
    last_side: Option<f64>,
    mode: Following,
    /// The radius of a stall place (the influence distance d0, as the chain's).
    radius: f64,
    /// The hit (stall) point and the leave point of each escape that left since the last
    /// progress toward the goal, the last escape's hit point, and the progress epoch.
    left: Vec<(Vec2, Vec2)>,
    hit: Vec2,
    epoch: Option<usize>,
}

impl BoundaryFollowing {
    pub fn new(params: BoundaryParams, radius: f64) -> Self {
        BoundaryFollowing { params, narrowed: 0, last_side: None, mode: Following::Idle, radius, left: Vec::new(), hit: Vec2::ZERO, epoch: None }
    }
}

impl Escape for BoundaryFollowing {
    fn kind(&self) -> EscapeKind {
        EscapeKind::BoundaryFollowing
    }

    fn on_stall(&mut self, ctx: &Ctx, stall: Stall, terms: &mut FieldTerms) -> Takeover {
        if stall.level == 0 {
            self.narrowed = 0;
        }
        // The leave points of earlier escapes from (within d0 of) here, since the last
        // progress: the field brought the robot back from each, so none is a way out.
        if self.epoch != Some(stall.epoch) {
            self.left.clear();
        }
        self.epoch = Some(stall.epoch);
        // The side is kept at the same place only (the chain's level also counts the virtual
        // target's stall before it).
        let here = self.last_side.is_some() && self.hit.distance(ctx.p) <= self.radius;
        self.hit = ctx.p;
        let false_leaves: Vec<Vec2> = self.left.iter().filter(|(h, _)| h.distance(ctx.p) <= self.radius).map(|&(_, l)| l).collect();
        let came_back = !false_leaves.is_empty();
        let refuse = (&false_leaves[..], 0.5 * self.radius);
        let (world, poses, r, goal, p) = (ctx.world, ctx.poses, ctx.radius, ctx.goal, ctx.p);
        if came_back {
            // The way out taken before led back: look for the nearest other one, on both sides
            // and at every clearance from the one in use down to the smallest (an exit
            // narrower than the level set, which the follower would otherwise pass by).
            let mut followers = Vec::new();
            for k in self.narrowed..=MAX_NARROWING {
                let mut bp = self.params;
                bp.clearance *= 0.5f64.powi(k as i32);
                let f = BoundaryFollower::start(bp, world, poses, r, goal, p, None).refusing(refuse.0, refuse.1);
                let side = f.side();
                followers.push((k, f.clone()));
                followers.push((k, f.with_side(-side)));
            }
            let budget = ctx.steps_left.min(4000);
            let mut probe_poses = PoseCache::at(world, ctx.t);
            let terms = &*terms;
            let mut force_at = |q: Vec2| ctx.field.force_peek(&mut probe_poses, ctx.t, q, terms);
            let (levels, mut only): (Vec<u32>, Vec<BoundaryFollower>) = followers.into_iter().unzip();
            if let Some((i, _, moves)) = BoundaryFollower::probe_first(&only, world, poses, r, goal, p, ctx.step, budget, &mut force_at) {
                let (k, f) = (levels[i], only.swap_remove(i));
                self.narrowed = k;
                self.last_side = Some(f.side());
                self.mode = match moves {
                    m if ctx.replay && !world.is_dynamic() && !ctx.field.is_guided() => Following::Replay(m, 0),
                    _ => Following::Follow(f),
                };
                return Takeover::Steps;
            }
        }
        let mut bp = self.params;
        bp.clearance *= 0.5f64.powi(self.narrowed as i32);
        let (f, moves) = match (stall.fresh, self.last_side) {
            (false, Some(side)) if here => (BoundaryFollower::start(bp, world, poses, r, goal, p, Some(side)).refusing(refuse.0, refuse.1), None),
            _ => {
                let budget = ctx.steps_left.min(4000);
                let mut probe_poses = PoseCache::at(world, ctx.t);
                let terms = &*terms;
                let mut force_at = |q: Vec2| ctx.field.force_peek(&mut probe_poses, ctx.t, q, terms);
                BoundaryFollower::start_probing(bp, world, poses, r, goal, p, ctx.step, budget, &mut force_at, refuse)
            }
        };
        self.last_side = Some(f.side());
        // The look-ahead's moves are exactly what following would do in a static world (and a
        // guided carrot cannot change them).
        self.mode = match moves {
            Some(m) if ctx.replay && !world.is_dynamic() && !ctx.field.is_guided() => Following::Replay(m, 0),
            _ => Following::Follow(f),
        };
        Takeover::Steps
    }

    fn step(&mut self, ctx: &Ctx) -> EscapeStep {
        let force = ctx.force;
        let s = match &mut self.mode {
            Following::Idle => EscapeStep::HandBack,
            Following::Replay(moves, next) => match moves.get(*next) {
                Some(&q) => {
                    *next += 1;
                    EscapeStep::Move(q)
                }
                None => {
                    self.left.push((self.hit, ctx.p));
                    EscapeStep::HandBack
                }
            },
            Following::Follow(f) => match f.step(ctx.world, ctx.poses, ctx.radius, ctx.goal, ctx.p, ctx.step, &mut |_| force) {
                FollowStep::Move(q) => EscapeStep::Move(q),
                FollowStep::Leave => {
                    self.left.push((self.hit, ctx.p));
                    EscapeStep::HandBack
                }
                // Perhaps a passage narrower than the clearance: try again at half of it, as a
                // continuation of the same stall.
                FollowStep::Stuck | FollowStep::Loop if self.narrowed < MAX_NARROWING => {
                    self.narrowed += 1;
                    EscapeStep::Stalled { same_place: true }
                }
                FollowStep::Stuck => EscapeStep::Stalled { same_place: false },
                FollowStep::Loop => EscapeStep::Closed,
            },
        };
        if !matches!(s, EscapeStep::Move(_)) {
            self.mode = Following::Idle;
        }
        s
    }
}
