//! The APF planner: follow the force from the start until the goal is reached, a step
//! collides, the robot stalls with no escape left, or the step budget runs out.
//!
//! On a stall the escape chain picks a strategy: the first one for a stall at a new place,
//! the next one each time the robot stalls again within the influence distance of the
//! previous stall point. Virtual targets and virtual obstacles reshape the field; boundary
//! following and random walks take over the steps until they hand back to the field.

use super::boundary_following::{BoundaryFollower, FollowStep};
use super::escape::EscapeEvent;
use super::guided::Carrot;
use super::random_walk::RandomWalker;
use super::stall::StallDetector;
use super::virtual_obstacle::VirtualObstacle;
use super::virtual_target::VirtualTargetEscape;
use super::{EscapeKind, Motion, PlannerParams, Status};
use crate::baselines::{grid_astar, resample, shortcut, GridAstarParams};
use crate::field::evaluate_field_at;
use crate::geometry::Vec2;
use crate::metrics::path_length;
use crate::shortest_path::{shortest_path, Bound};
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
    /// The global path of the `guided` planner (empty otherwise).
    pub guide: Vec<Vec2>,
    /// Whether `path` was shortcut after planning (`PlannerParams::smooth`); the escapes'
    /// step indices then refer to the path as walked, before smoothing.
    pub smoothed: bool,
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

/// The `guided` planner's global path: the visibility-graph shortest path (tangent bound,
/// strictly clear) among shapes; on a world with an occupancy-grid map, grid A* at half the
/// map's resolution, shortcut under the exact swept test.
fn global_path(world: &World, start: Vec2, goal: Vec2, radius: f64) -> Option<Vec<Vec2>> {
    match &world.map {
        None => shortest_path(world, start, goal, radius, Bound::Upper).map(|sp| sp.points),
        Some(map) => {
            let cell = 0.5 * map.grid().resolution();
            grid_astar(world, start, goal, radius, GridAstarParams { cell }).map(|p| shortcut(world, &p, radius))
        }
    }
}

/// Who moves the robot.
enum Mode {
    Field,
    Boundary(BoundaryFollower),
    /// The moves of a boundary-following look-ahead (static worlds), then hand back.
    Replay(Vec<Vec2>, usize),
    Walk(usize),
}

/// How many times boundary following halves its clearance at one stall place before a full
/// loop counts as a proof of unreachability.
const MAX_NARROWING: u32 = 3;

/// What the escape in charge does with this step.
enum Taken {
    /// Nothing: the field moves the robot.
    Field,
    Move(Vec2),
    /// The escape is over; the field takes over again here.
    HandBack,
}

/// End the running escape (if any) at `step`, optionally recording where.
fn end_escape(escapes: &mut [EscapeEvent], step: usize, at: Option<Vec2>) {
    if let Some(last) = escapes.last_mut() {
        if last.released_step.is_none() {
            last.released_step = Some(step);
            if let Some(q) = at {
                last.target = q;
            }
        }
    }
}

/// [`plan`] with the parts of a [`Problem`] passed separately (no copy of the world).
pub fn plan_in(world: &World, start: Vec2, goal: Vec2, radius: f64, params: &PlannerParams) -> PlanResult {
    let mut p = start;
    let mut path = Vec::with_capacity(params.max_steps.min(1 << 16) + 1);
    path.push(p);
    let mut min_clearance = f64::INFINITY;
    let mut stall = StallDetector::new(params.stall, params.step);
    let esc = &params.escape;
    let mut virtual_target = esc.has(EscapeKind::VirtualTarget).then(|| VirtualTargetEscape::new(esc.virtual_target, params.field.attractive.gain));
    let mut walker = esc.has(EscapeKind::RandomWalk).then(|| RandomWalker::new(esc.random_walk.seed));
    let mut virtual_obstacles: Vec<VirtualObstacle> = Vec::new();
    let mut mode = Mode::Field;
    let mut level = 0usize;
    let mut last_side: Option<f64> = None;
    // Boundary following at this stall place: how many times the clearance was halved after
    // an escape that got stuck or went round without a leave point, and whether the next
    // stall continues that escape.
    let mut narrowed = 0u32;
    let mut retry = false;
    let mut escapes: Vec<EscapeEvent> = Vec::new();
    let mut collision = None;
    let mut status = Status::MaxSteps;
    let mut steps = 0;
    let dt = world.time_step;
    let mut poses = PoseCache::at(world, 0.0);
    let repeat_radius = params.field.repulsive.influence;
    // The paper's own method (virtual target only) keeps a workspace exit a collision.
    let bounds_stall = esc.chain().any(|k| k != EscapeKind::VirtualTarget);

    let mut guide = Vec::new();
    let mut carrot = match params.guide {
        None => None,
        Some(g) => match global_path(world, start, goal, radius) {
            Some(points) => {
                guide = points.clone();
                Some(Carrot::new(points, g.lookahead))
            }
            None => {
                status = Status::Unreachable;
                None
            }
        },
    };

    // A stall seen after a step is handled at the top of the next iteration, after that
    // point's clearance and goal test, so a stall inside the goal tolerance is `reached`.
    let mut stalled = false;
    while status != Status::Unreachable {
        let t = steps as f64 * dt;
        let attractor = carrot.as_mut().map_or(goal, |c| c.update(p));
        let vt = match mode {
            Mode::Field => virtual_target.as_ref().and_then(|e| e.active()),
            _ => None,
        };
        let mut sample = evaluate_field_at(&params.field, world, &mut poses, t, radius, attractor, p, vt);
        min_clearance = min_clearance.min(sample.clearance);
        let to_goal = p.distance(goal);
        if to_goal.is_finite() && to_goal <= params.goal_tolerance {
            status = Status::Reached;
            break;
        }
        // The escapes that take over the steps.
        let taken = match &mut mode {
            Mode::Field => Taken::Field,
            _ if steps >= params.max_steps => break,
            Mode::Boundary(f) => match f.step(world, poses.all_exact(world, t), radius, goal, p, params.step, &mut |_| sample.force()) {
                FollowStep::Move(q) => Taken::Move(q),
                FollowStep::Leave => Taken::HandBack,
                FollowStep::Stuck | FollowStep::Loop if narrowed < MAX_NARROWING => {
                    // Perhaps a passage narrower than the clearance: try again at half of it,
                    // as a continuation of the same stall.
                    end_escape(&mut escapes, steps, Some(p));
                    narrowed += 1;
                    retry = true;
                    mode = Mode::Field;
                    stalled = true;
                    continue;
                }
                FollowStep::Stuck => {
                    end_escape(&mut escapes, steps, Some(p));
                    mode = Mode::Field;
                    stalled = true;
                    continue;
                }
                FollowStep::Loop => {
                    end_escape(&mut escapes, steps, Some(p));
                    status = Status::Unreachable;
                    break;
                }
            },
            Mode::Replay(moves, next) => match moves.get(*next) {
                Some(&q) => {
                    *next += 1;
                    Taken::Move(q)
                }
                None => Taken::HandBack,
            },
            Mode::Walk(remaining) => {
                let q = if *remaining == 0 { None } else { walker.as_mut().and_then(|w| w.step(world, poses.all_exact(world, t), radius, p, params.step)) };
                *remaining = remaining.saturating_sub(1);
                q.map_or(Taken::HandBack, Taken::Move)
            }
        };
        let next = match taken {
            Taken::Move(q) => q,
            Taken::HandBack => {
                end_escape(&mut escapes, steps, Some(p));
                mode = Mode::Field;
                stall.reset();
                continue;
            }
            Taken::Field => {
                for vo in &virtual_obstacles {
                    let (u, g) = vo.evaluate(p);
                    sample.potential += u;
                    sample.gradient += g;
                }
                let force = sample.force();
                let fnorm = force.norm();
                if stalled || stall.force_vanishes(fnorm) {
                    stalled = false;
                    let previous = escapes.last().map(|e| e.stall_point);
                    let repeated = retry || previous.is_some_and(|q| q.distance(p) <= repeat_radius);
                    level = if repeated { level + 1 } else { 0 };
                    if !repeated {
                        narrowed = 0;
                    }
                    let probe = !repeated || std::mem::take(&mut retry);
                    let kind = match esc.at_level(level) {
                        Some(k) if escapes.len() < esc.max_escapes => k,
                        _ => {
                            status = Status::LocalMinimum;
                            break;
                        }
                    };
                    end_escape(&mut escapes, steps, None);
                    if let Some(v) = virtual_target.as_mut() {
                        v.clear();
                    }
                    let mut event = EscapeEvent { kind, step: steps, stall_point: p, target: p, released_step: None };
                    match kind {
                        EscapeKind::VirtualTarget => {
                            let v = virtual_target.as_mut().expect("the chain has a virtual target");
                            event.target = v.place(world, poses.all_exact(world, t), radius, goal, p, steps, previous);
                        }
                        EscapeKind::VirtualObstacle => {
                            let attraction = params.field.attractive.evaluate(p, attractor).1.norm();
                            // The centre goes to the side with less clearance, so the push
                            // is toward the more open side.
                            let n = (attractor - p).perp().normalized();
                            let probe = esc.virtual_obstacle.radius;
                            let all = poses.all_exact(world, t);
                            let open_left = world.clearance_posed(p + n * probe, radius, all).0 >= world.clearance_posed(p - n * probe, radius, all).0;
                            let side = if open_left { -1.0 } else { 1.0 };
                            let vo = VirtualObstacle::place(esc.virtual_obstacle, p, attractor, attraction, side);
                            event.target = vo.center;
                            event.released_step = Some(steps);
                            virtual_obstacles.push(vo);
                        }
                        EscapeKind::BoundaryFollowing => {
                            let mut bp = esc.boundary;
                            bp.clearance *= 0.5f64.powi(narrowed as i32);
                            let (f, moves) = match (probe, last_side) {
                                (false, Some(side)) => (BoundaryFollower::start(bp, world, poses.all_exact(world, t), radius, goal, p, Some(side)), None),
                                _ => {
                                    let budget = (params.max_steps - steps.min(params.max_steps)).min(4000);
                                    let mut probe_poses = PoseCache::at(world, t);
                                    let mut force_at = |q: Vec2| {
                                        let a = carrot.as_ref().map_or(goal, |c| c.peek(q));
                                        evaluate_field_at(&params.field, world, &mut probe_poses, t, radius, a, q, None).force()
                                    };
                                    BoundaryFollower::start_probing(bp, world, poses.all_exact(world, t), radius, goal, p, params.step, budget, &mut force_at)
                                }
                            };
                            last_side = Some(f.side());
                            // The look-ahead's moves are exactly what following would do in a
                            // static world (and a guided carrot cannot change them).
                            mode = match moves {
                                Some(m) if !world.is_dynamic() && carrot.is_none() => Mode::Replay(m, 0),
                                _ => Mode::Boundary(f),
                            };
                        }
                        EscapeKind::RandomWalk => {
                            let n = esc.random_walk.steps as f64 * esc.random_walk.growth.powi(level.min(60) as i32);
                            mode = Mode::Walk(n.min(params.max_steps as f64) as usize);
                        }
                    }
                    escapes.push(event);
                    stall.reset();
                    // Evaluate the field again (or hand over to the escape) before stepping.
                    continue;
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
                        if n > limit {
                            d * (limit / n)
                        } else {
                            d
                        }
                    }
                };
                let q = p + d;
                // With a step-taking or field-reshaping escape in the chain, the workspace
                // bounds are part of the boundary: a field step that would leave them is a
                // stall, not a collision.
                if bounds_stall && !world.contains_disc(q, radius) {
                    stalled = true;
                    continue;
                }
                q
            }
        };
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
        if let Mode::Field = mode {
            stalled = stall.push(p);
            if let (Some(v), Some(last)) = (virtual_target.as_mut(), escapes.last_mut()) {
                if last.kind == EscapeKind::VirtualTarget && last.released_step.is_none() && v.maybe_release(p, last.stall_point, steps) {
                    last.released_step = Some(steps);
                }
            }
        }
    }

    let mut smoothed = false;
    if let (Some(margin), Status::Reached, false) = (params.smooth, status, world.is_dynamic()) {
        let short = shortcut(world, &path, radius + margin);
        let fine = resample(&short, params.step);
        if fine.len() < path.len() {
            path = fine;
            steps = path.len() - 1;
            // The same clearance as the field reports: obstacles, and the bounds when they are walls.
            let walls = |q: Vec2| if world.walls { world.wall_distances(q).iter().map(|w| w.0 - radius).fold(f64::INFINITY, f64::min) } else { f64::INFINITY };
            min_clearance = path.iter().map(|&q| world.clearance(q, radius).0.min(walls(q))).fold(f64::INFINITY, f64::min);
            smoothed = true;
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
        guide,
        smoothed,
    }
}
