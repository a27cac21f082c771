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

use super::{BoundaryParams, LeaveRule, StallDetector, StallParams, TurnSide};
use crate::geometry::{distance_segment_shape, Vec2};
use crate::world::{Pose, World};
use std::f64::consts::PI;

/// Clearance (distance minus `r`) from `p` to the nearest obstacle or workspace bound, with
/// the unit normal pointing away from it.
pub fn nearest_boundary(world: &World, p: Vec2, r: f64, poses: &[Pose]) -> (f64, Vec2) {
    let (c, n, _) = nearest_with_source(world, p, r, poses);
    (c, n)
}

/// [`nearest_boundary`] and whether the nearest thing is a workspace bound.
fn nearest_with_source(world: &World, p: Vec2, r: f64, poses: &[Pose]) -> (f64, Vec2, bool) {
    let mut best = (f64::INFINITY, Vec2::new(0.0, 1.0), false);
    for (d, n) in world.wall_distances(p) {
        if d - r < best.0 {
            best = (d - r, n, true);
        }
    }
    let (c, i) = world.clearance_posed(p, r, poses);
    if c < best.0 {
        let n = match (i, &world.map) {
            (Some(i), _) => {
                let (d, q) = world.distance_posed(i, p, poses);
                let n = (p - q).normalized();
                if d < 0.0 {
                    -n
                } else {
                    n
                }
            }
            // The map is nearest: the direction of its distance field's gradient.
            (None, Some(map)) => map.distance(p).1.normalized(),
            (None, None) => Vec2::ZERO,
        };
        best = (c, if n == Vec2::ZERO { best.1 } else { n }, false);
    }
    best
}

/// Least clearance of a disc of radius `r` swept from `a` to `b` against the obstacles in the
/// given poses, the map and the workspace bounds (exact segment–shape and segment–cell
/// distances).
pub fn segment_clearance(world: &World, a: Vec2, b: Vec2, r: f64, poses: &[Pose]) -> f64 {
    let mut best =
        [a.x - world.lo.x, world.hi.x - a.x, a.y - world.lo.y, world.hi.y - a.y, b.x - world.lo.x, world.hi.x - b.x, b.y - world.lo.y, world.hi.y - b.y]
            .into_iter()
            .fold(f64::INFINITY, f64::min)
            - r;
    if let Some(map) = &world.map {
        best = best.min(map.segment_distance(a, b) - r);
    }
    let reach = a.distance(b);
    for (i, ob) in world.obstacles.iter().enumerate() {
        let (la, lb) = match poses.get(i) {
            None => (a, b),
            Some(pose) => (pose.to_local(a), pose.to_local(b)),
        };
        if ob.distance_lower_bound(la) - r - reach >= best {
            continue;
        }
        best = best.min(distance_segment_shape(la, lb, ob) - r);
    }
    best
}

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
}

impl BoundaryFollower {
    /// Start following at the stall point `p`; `previous_side` is the side of the last
    /// boundary escape at the same place, kept by the `auto` rule.
    pub fn start(params: BoundaryParams, world: &World, poses: &[Pose], r: f64, goal: Vec2, p: Vec2, previous_side: Option<f64>) -> Self {
        let (c, n) = nearest_boundary(world, p, r, poses);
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
        }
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
    ) -> (Self, Option<Vec<Vec2>>) {
        let rule = Self::start(params, world, poses, r, goal, p, None);
        if params.side != TurnSide::Auto {
            return (rule, None);
        }
        let mut sides = [(rule.clone(), p, true, Vec::new()), (rule.clone().with_side(-rule.side), p, true, Vec::new())];
        for _ in 0..budget {
            for (f, q, alive, moves) in sides.iter_mut() {
                if !*alive {
                    continue;
                }
                match f.step(world, poses, r, goal, *q, s, force_at) {
                    FollowStep::Move(n) => {
                        *q = n;
                        moves.push(n);
                    }
                    FollowStep::Leave => {
                        let side = if f.reversed { -f.side } else { f.side };
                        return (rule.with_side(side), Some(std::mem::take(moves)));
                    }
                    FollowStep::Stuck | FollowStep::Loop => *alive = false,
                }
            }
            if !sides[0].2 && !sides[1].2 {
                break;
            }
        }
        (rule, None)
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
        let (c, n, bound) = nearest_with_source(world, p, r, poses);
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
            if on_line && dg > 0.0 {
                let end = p + (goal - p) * (look.min(dg) / dg);
                if segment_clearance(world, p, end, r, poses) > 0.0 && force_at(p).dot(goal - p) > 0.0 {
                    return FollowStep::Leave;
                }
            }
        }
        // Loops are counted at the first point where the robot reached the boundary.
        let target = self.params.clearance + 0.5 * s;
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
            let (cq, _) = nearest_boundary(world, q, r, poses);
            if cq >= self.floor && segment_clearance(world, p, q, r, poses) > 0.0 {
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
