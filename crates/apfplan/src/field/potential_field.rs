//! The total potential U = U_att + Σ_i f·U_rep,i (+ the escapes' terms: a virtual target's
//! attraction, virtual obstacles) and its analytic gradient; the force is F = −∇U.

use super::{AttractiveParams, GoalFactor, RepulsiveParams, VirtualObstacle, VirtualTarget};
use crate::geometry::{Shape, Vec2};
use crate::world::{
    candidate_entry, item_box_distance, prefetch, Candidate, Candidates, ItemBox, NearList, ObstacleMotion, PoseCache, SpatialIndex, World, MIN_MOVING_INDEXED,
};

/// The parameters that define a field (everything but the world and the goal).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FieldParams {
    pub attractive: AttractiveParams,
    pub repulsive: RepulsiveParams,
    pub goal_factor: GoalFactor,
}

/// The terms the planner's escapes add to the field at a step: the paper's virtual target
/// (while it is held) and the virtual obstacles placed so far. `potential`/`force` take them
/// too, so they evaluate exactly the field the planner followed at that step.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct FieldTerms {
    pub virtual_target: Option<VirtualTarget>,
    pub virtual_obstacles: Vec<VirtualObstacle>,
}

impl FieldTerms {
    /// No extra term: the field of the parameters alone.
    pub const NONE: FieldTerms = FieldTerms { virtual_target: None, virtual_obstacles: Vec::new() };

    /// Only a virtual target.
    pub fn with_target(target: VirtualTarget) -> Self {
        FieldTerms { virtual_target: Some(target), virtual_obstacles: Vec::new() }
    }

    #[inline]
    fn add(&self, p: Vec2, u: &mut f64, grad: &mut Vec2) {
        if let Some(vt) = &self.virtual_target {
            let (uv, gv) = vt.evaluate(p);
            *u += uv;
            *grad += gv;
        }
        for vo in &self.virtual_obstacles {
            let (uv, gv) = vo.evaluate(p);
            *u += uv;
            *grad += gv;
        }
    }
}

/// The field evaluated at one point.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FieldSample {
    /// Total potential (+∞ inside an obstacle).
    pub potential: f64,
    /// ∇U; the force is its negative.
    pub gradient: Vec2,
    /// Least clearance (distance minus robot radius) to any obstacle, walls included.
    pub clearance: f64,
    /// Index of the nearest obstacle (`None` for a wall, the map or an empty world).
    pub nearest: Option<usize>,
}

impl FieldSample {
    #[inline]
    pub fn force(&self) -> Vec2 {
        -self.gradient
    }
}

/// Evaluate the field of `params` in `world` (obstacles at rest) for a robot of radius
/// `radius` at `p`.
#[inline]
pub fn evaluate_field(params: &FieldParams, world: &World, radius: f64, goal: Vec2, p: Vec2, terms: &FieldTerms) -> FieldSample {
    evaluate_field_at(params, world, &mut PoseCache::at(world, 0.0), 0.0, radius, goal, p, terms)
}

/// Evaluate the field with the obstacles in their poses at time `time` (`poses` caches them:
/// a moving obstacle's pose is evaluated only when its stale pose cannot rule it out).
///
/// With `repulsive.velocity_gain` κ > 0, each moving obstacle's repulsive term is scaled by
/// 1 + κ·max(0, v·n̂) (v: velocity of its nearest point, n̂: unit vector from it to the
/// robot); the result is then a force field, not the gradient of the reported potential.
#[allow(clippy::too_many_arguments)]
#[inline]
pub fn evaluate_field_at(
    params: &FieldParams,
    world: &World,
    poses: &mut PoseCache,
    time: f64,
    radius: f64,
    goal: Vec2,
    p: Vec2,
    terms: &FieldTerms,
) -> FieldSample {
    let (mut u, mut grad) = params.attractive.evaluate(p, goal);
    terms.add(p, &mut u, &mut grad);
    let (f, grad_f) = params.goal_factor.evaluate(p, goal);
    let rep = &params.repulsive;
    let (influence, velocity_gain) = (rep.influence, rep.velocity_gain);
    let mut sum = Sum { repulsive: rep, influence, velocity_gain, f, grad_f, p, radius, u, grad, clearance: f64::INFINITY, nearest: None };
    obstacle_terms(&mut sum, world, poses, time);
    boundary_terms(&mut sum, world);
    FieldSample { potential: sum.u, gradient: sum.grad, clearance: sum.clearance, nearest: sum.nearest }
}

/// Obstacles from which [`evaluate_field_batch`] prefetches (a world whose shapes and index
/// outgrow the processor's caches: at 32 bytes a circle, 2¹⁵ of them fill a megabyte).
pub const BATCH_PREFETCH_MIN: usize = 1 << 15;

/// [`evaluate_field_at`] at each of `points`, in order (`out(k, sample)` for the k-th): the
/// same samples bit for bit. In a world of at least [`BATCH_PREFETCH_MIN`] obstacles with a
/// spatial index, the index rows, cell lists (and the circles kept beside them) and static
/// obstacles (in a grid that keeps no circles; one that does keeps those of a mostly-circle
/// world, whose few other shapes are not prefetched) near the points a few
/// ahead are prefetched while the current one is evaluated (the cells within reach of the
/// influence and one ring beyond, where the exact clearance's search goes first), so points
/// at unrelated places of a world larger than the caches overlap their cache misses instead
/// of paying them one after another.
#[allow(clippy::too_many_arguments)]
pub fn evaluate_field_batch(
    params: &FieldParams,
    world: &World,
    poses: &mut PoseCache,
    time: f64,
    radius: f64,
    goal: Vec2,
    points: &[Vec2],
    terms: &FieldTerms,
    mut out: impl FnMut(usize, FieldSample),
) {
    let reach = params.repulsive.influence + radius;
    let ix = world.spatial_index().filter(|ix| world.obstacles.len() >= BATCH_PREFETCH_MIN && ix.bins_statics() && reach.is_finite());
    let boxed = |k: usize| points.get(k).map(|&p| (p - Vec2::new(reach, reach), p + Vec2::new(reach, reach)));
    for (k, &p) in points.iter().enumerate() {
        if let Some(ix) = ix {
            if let Some((lo, hi)) = boxed(k + 3) {
                ix.prefetch_rows(lo, hi, 1);
            }
            if let Some((lo, hi)) = boxed(k + 2) {
                ix.prefetch_lists(lo, hi, 1);
            }
            // (A grid that keeps its circles beside the entries had them loaded by stage 2; the
            // few other shapes of such a world are not worth a pass over the entries.)
            if let Some((lo, hi)) = boxed(k + 1).filter(|_| !ix.keeps_circles()) {
                ix.listed(lo, hi, 1, |i| prefetch(&world.obstacles[i as usize]));
            }
        }
        out(k, evaluate_field_at(params, world, poses, time, radius, goal, p, terms));
    }
}

/// The running sums of one evaluation at `p`: the potential and its gradient, the least
/// clearance and its obstacle, with what every repulsive term needs (the goal factor f, ∇f).
/// The influence distance and the velocity gain are copies (read for every obstacle: a
/// value the loop keeps in a register, not a load through `repulsive`).
struct Sum<'a> {
    repulsive: &'a RepulsiveParams,
    influence: f64,
    velocity_gain: f64,
    f: f64,
    grad_f: Vec2,
    p: Vec2,
    radius: f64,
    u: f64,
    grad: Vec2,
    clearance: f64,
    nearest: Option<usize>,
}

impl Sum<'_> {
    /// One repulsive term f·U_rep(ρ)·scale and its gradient (∇f·U_rep + dir·f·U_rep′)·scale,
    /// within the influence distance only.
    #[inline(always)]
    fn add(&mut self, rho: f64, dir: Vec2, scale: f64) {
        if rho <= self.influence {
            let (ur, dur) = self.repulsive.evaluate(rho);
            self.u += self.f * ur * scale;
            if ur.is_finite() {
                self.grad += (self.grad_f * ur + dir * (self.f * dur)) * scale;
            }
        }
    }

    /// A clearance `rho` of `nearest` (`None`: a wall, the map, a sensed point): the least one
    /// so far wins.
    #[inline(always)]
    fn clearance(&mut self, rho: f64, nearest: Option<usize>) {
        if rho < self.clearance {
            self.clearance = rho;
            self.nearest = nearest;
        }
    }
}

/// Every obstacle's term. The static obstacles within reach of the influence come from the
/// spatial index (in index order, merged with the moving ones, so the sums add the same terms
/// in the same order as the plain loop); the nearest one beyond, for the exact clearance,
/// from its outward search.
#[inline(always)]
fn obstacle_terms(sum: &mut Sum, world: &World, poses: &mut PoseCache, time: f64) {
    let p = sum.p;
    let reach = sum.influence + sum.radius;
    let (mut cands, mut binned) = (None, None);
    let indexed = match world.spatial_index() {
        Some(ix) if reach.is_finite() => {
            let (lo, hi) = (p - Vec2::new(reach, reach), p + Vec2::new(reach, reach));
            let moving = if ix.moving().len() < MIN_MOVING_INDEXED {
                None
            } else {
                poses.moving_candidates(world, ix, lo, hi, time, time, binned.insert(Candidates::default()))
            };
            match moving {
                // Few static obstacles and the moving ones not binned: the plain loop.
                None if !ix.bins_statics() => None,
                moving => ix.box_listed(lo, hi, cands.insert(Candidates::default())).map(|c| (ix, c, moving, (lo, hi))),
            }
        }
        _ => None,
    };
    match indexed {
        None if world.motions.is_empty() => {
            for i in 0..world.obstacles.len() {
                obstacle_term::<false>(sum, world, poses, time, i);
            }
        }
        None => {
            // Each obstacle's motion looked up once: a static one's term as in a static world,
            // a moving one's with its motion in hand.
            for i in 0..world.obstacles.len() {
                match world.motion(i) {
                    None => obstacle_term::<false>(sum, world, poses, time, i),
                    Some(m) => moving_term(sum, world, poses, time, i, m),
                }
            }
        }
        Some((ix, statics, moving, query)) => indexed_terms(sum, world, poses, time, ix, statics, moving, query),
    }
}

/// [`obstacle_terms`] through the spatial index: its static candidates (with the entries that
/// listed them: a circle's term from the copy beside its entry) merged with the
/// moving ones (`binned`: those of the pose cache's window near p; `None`: every moving
/// one), in index order, then the nearest ones beyond; `[lo, hi]` is the query box they were
/// asked for. Inlined, as everything that takes the
/// running sums: a call taking `&mut Sum` would keep them in memory rather than registers in
/// every loop (+5 % on a 10-obstacle step, measured).
#[inline(always)]
#[allow(clippy::too_many_arguments)]
fn indexed_terms(
    sum: &mut Sum,
    world: &World,
    poses: &mut PoseCache,
    time: f64,
    ix: &SpatialIndex,
    statics: &[u64],
    binned: Option<&[u32]>,
    (lo, hi): (Vec2, Vec2),
) {
    let reach = sum.influence + sum.radius;
    let moving = binned.unwrap_or(ix.moving());
    let mut m = 0;
    for &c in statics {
        let s = c.id();
        while m < moving.len() && moving[m] < s {
            obstacle_term::<true>(sum, world, poses, time, moving[m] as usize);
            m += 1;
        }
        match ix.item_circle(candidate_entry(c)) {
            Some(circle) => static_term(sum, &Shape::Circle(circle), s as usize),
            None => obstacle_term::<false>(sum, world, poses, time, s as usize),
        }
    }
    for &i in &moving[m..] {
        obstacle_term::<true>(sum, world, poses, time, i as usize);
    }
    if sum.clearance > sum.influence {
        nearest_beyond(sum, world, ix, reach);
        if binned.is_some() {
            // The neighbour list that answered the query box `[lo, hi]`, if one did (then the
            // candidates were its entries that meet the box, not every entry of the box's cells,
            // and the search below must go through the list).
            let near = poses.take_near(lo, hi, time);
            if let Some(movers) = poses.take_movers(time) {
                let found = nearest_moving_beyond(world, poses, movers.grid(), near.as_deref(), (sum.p, sum.radius, reach, time), (sum.clearance, sum.nearest));
                (sum.clearance, sum.nearest) = found;
                poses.put_movers(movers);
            }
            if let Some(near) = near {
                poses.put_near(near);
            }
        }
    }
}

/// One obstacle's term (skipped when the cheap bound proves it is out of influence and
/// farther than the nearest one found so far: the clearance stays exact). Always inlined, so
/// that the plain loop compiles exactly as a loop (small worlds). `MAY_MOVE` false: obstacle
/// `i` is known to be static (a world without motions, the index's static candidates), and
/// the motion lookups are compiled out — the same arithmetic as their `None` arms.
#[inline(always)]
fn obstacle_term<const MAY_MOVE: bool>(sum: &mut Sum, world: &World, poses: &mut PoseCache, time: f64, i: usize) {
    if !MAY_MOVE {
        return static_term(sum, &world.obstacles[i], i);
    }
    match world.motion(i) {
        None => obstacle_term::<false>(sum, world, poses, time, i),
        Some(m) => moving_term(sum, world, poses, time, i, m),
    }
}

/// Static obstacle `i`'s term, its shape in hand (the world's, or the copy the spatial index
/// keeps beside a cell's entry: the same values, the same arithmetic).
#[inline(always)]
fn static_term(sum: &mut Sum, shape: &Shape, i: usize) {
    let (p, radius, d0) = (sum.p, sum.radius, sum.influence);
    let lb = shape.distance_lower_bound(p) - radius;
    if lb > d0 && lb >= sum.clearance {
        return;
    }
    let (d, q) = shape.distance(p);
    let rho = d - radius;
    sum.clearance(rho, Some(i));
    let dir = (p - q).normalized();
    sum.add(rho, if d < 0.0 { -dir } else { dir }, 1.0);
}

/// A moving obstacle's term, its motion `m` in hand (as [`obstacle_term`]: skipped when its
/// stale bound proves it out of influence and farther than the nearest one so far).
#[inline(always)]
fn moving_term(sum: &mut Sum, world: &World, poses: &mut PoseCache, time: f64, i: usize, m: &ObstacleMotion) {
    let (p, radius, d0) = (sum.p, sum.radius, sum.influence);
    let lb = moving_lower_bound(world, poses, i, m, p, time) - radius;
    if lb > d0 && lb >= sum.clearance {
        return;
    }
    // An absent obstacle: +∞, no term.
    let (d, q) = world.distance_in_pose(i, p, &poses.exact_of(m, i, time));
    let rho = d - radius;
    sum.clearance(rho, Some(i));
    let dir = (p - q).normalized();
    let dir = if d < 0.0 { -dir } else { dir };
    let kappa = sum.velocity_gain;
    let scale = if kappa > 0.0 && rho <= d0 { 1.0 + kappa * m.point_velocity(time, q).dot(dir).max(0.0) } else { 1.0 };
    sum.add(rho, dir, scale);
}

/// A lower bound of obstacle `i`'s distance from `p` at `time` from its last evaluated pose
/// (no motion evaluated): that pose's bound less how far the obstacle may have moved since
/// (NaN for an absent pose: it rules nothing out).
#[inline(always)]
fn stale_lower_bound(world: &World, poses: &PoseCache, i: usize, p: Vec2, time: f64) -> f64 {
    match world.motion(i) {
        None => world.obstacles[i].distance_lower_bound(p),
        Some(m) => moving_lower_bound(world, poses, i, m, p, time),
    }
}

/// [`stale_lower_bound`] of a moving obstacle `i` whose motion `m` the caller holds.
#[inline(always)]
fn moving_lower_bound(world: &World, poses: &PoseCache, i: usize, m: &ObstacleMotion, p: Vec2, time: f64) -> f64 {
    let (pose, slack) = poses.stale_of(m, i, time);
    if pose.sin != 0.0 {
        // A rotated pose: the disc of radius `extent` about the moved pivot bounds the
        // obstacle whatever its angle, so no rotation is needed to rule it out.
        (p - (m.pivot + pose.translation)).norm() - m.extent - slack
    } else {
        world.obstacles[i].distance_lower_bound(pose.to_local(p)) - slack
    }
}

/// The clearance of a disc of radius `radius` at `p` to the repelling walls (+∞ without them),
/// the cutoff the outward searches start from.
#[inline(always)]
fn wall_clearance(world: &World, p: Vec2, radius: f64) -> f64 {
    if world.walls {
        world.wall_distances(p).iter().fold(f64::INFINITY, |m, w| m.min(w.0 - radius))
    } else {
        f64::INFINITY
    }
}

/// Nothing within influence: the nearest static obstacle beyond the box of reach `reach`
/// (walls that are nearer cut the search short; they win the report then).
#[inline(always)]
fn nearest_beyond(sum: &mut Sum, world: &World, ix: &SpatialIndex, reach: f64) {
    let (p, radius) = (sum.p, sum.radius);
    let (mut clearance, mut nearest) = (sum.clearance, sum.nearest);
    let wall = wall_clearance(world, p, radius);
    let lo = p - Vec2::new(reach, reach);
    let hi = p + Vec2::new(reach, reach);
    ix.expand_listed(lo, hi, true, clearance.min(wall) + radius - reach, |i, circle| {
        let i = i as usize;
        let copy = circle.map(Shape::Circle);
        let shape = copy.as_ref().unwrap_or_else(|| &world.obstacles[i]);
        if shape.distance_lower_bound(p) - radius <= clearance {
            let rho = shape.distance(p).0 - radius;
            if rho < clearance || (rho == clearance && nearest.is_some_and(|j| i < j)) {
                clearance = rho;
                nearest = Some(i);
            }
        }
        // Distance from the box of what still matters (see `expand`: a point at distance D
        // from the box is at least reach + D from p).
        clearance.min(wall) + radius - reach
    });
    (sum.clearance, sum.nearest) = (clearance, nearest);
}

/// Nothing within influence, the moving obstacles binned for a window of time: the nearest
/// moving one beyond the box of reach `reach` about `p` — first among the pose cache's
/// neighbour list `near` (when the candidates came from it), which settles it when the nearest
/// listed one is nearer than anything the list leaves out; else outward through the window's
/// grid (each ruled out by its window box or its stale bound where it can be, else evaluated),
/// as [`nearest_beyond`] does for the static ones; the clearance and nearest obstacle so far
/// in, the new ones out (by value: see [`indexed_terms`]).
#[inline(never)]
fn nearest_moving_beyond(
    world: &World,
    poses: &mut PoseCache,
    grid: &SpatialIndex,
    near: Option<&NearList>,
    (p, radius, reach, time): (Vec2, f64, f64, f64),
    (mut clearance, mut nearest): (f64, Option<usize>),
) -> (f64, Option<usize>) {
    let wall = wall_clearance(world, p, radius);
    // An entry's box over the window holds it at every time of the window (the box is grown by
    // the rounding margin): farther than the nearest one so far, it is ruled out without
    // reading its motion or its pose (`None`, a large obstacle: never ruled out so).
    let beyond = |b: Option<&ItemBox>, clearance: f64| b.is_some_and(|b| item_box_distance(b, p) - radius > clearance);
    // Otherwise its stale bound, else its exact distance; NaN (an absent pose's stamp) rules
    // nothing out.
    let mut consider = |i: u32, clearance: &mut f64, nearest: &mut Option<usize>| {
        let i = i as usize;
        let lb = stale_lower_bound(world, poses, i, p, time) - radius;
        if lb <= *clearance || lb.is_nan() {
            let rho = world.distance_in_pose(i, p, &poses.exact(world, i, time)).0 - radius;
            if rho < *clearance || (rho == *clearance && nearest.is_some_and(|j| i < j)) {
                *clearance = rho;
                *nearest = Some(i);
            }
        }
    };
    // The search starts from the box of reach `reach` about p, or from the neighbour list's
    // box (which holds it): `reach` is then how far that box's nearest side is from p.
    let (mut lo, mut hi, mut reach) = (p - Vec2::new(reach, reach), p + Vec2::new(reach, reach), reach);
    if let Some(NearList { entries, bounds: Some((a, b)), .. }) = near {
        for (i, window_box) in entries {
            if !beyond(Some(window_box), clearance) {
                consider(*i, &mut clearance, &mut nearest);
            }
        }
        // Every obstacle the list leaves out lies outside its box at every time of the window
        // (farther than the rounding margin).
        let outside = (p.x - a.x).min(b.x - p.x).min(p.y - a.y).min(b.y - p.y);
        if outside - 4.0 * grid.margin() > clearance.min(wall) + radius {
            return (clearance, nearest);
        }
        (lo, hi, reach) = (*a, *b, outside);
    }
    // A moving obstacle's window box spans several cells (its path over the window): the
    // ones just seen are skipped (a small direct-mapped table; a second visit would find the
    // same distance, so skipping changes nothing). The cells meeting the box were seen: the
    // query's candidates, or the neighbour list, which lists every entry of the cells its box
    // meets.
    let mut seen = [u32::MAX; 32];
    grid.expand_boxed(lo, hi, true, clearance.min(wall) + radius - reach, |i, window_box| {
        if !beyond(window_box, clearance) && std::mem::replace(&mut seen[i as usize % 32], i) != i {
            consider(i, &mut clearance, &mut nearest);
        }
        clearance.min(wall) + radius - reach
    });
    (clearance, nearest)
}

/// The map, the sensed points and the walls, in that order.
#[inline(always)]
fn boundary_terms(sum: &mut Sum, world: &World) {
    let (p, radius) = (sum.p, sum.radius);
    if let Some(map) = &world.map {
        // One obstacle through the nearest occupied point: the interpolated distance d and its
        // analytic gradient drive the repulsion; the reported clearance is exact.
        if map.lower_bound(p) - radius < sum.clearance {
            sum.clearance(map.exact_distance(p) - radius, None);
        }
        let (d, dir) = map.distance(p);
        sum.add(d - radius, dir, 1.0);
    }
    if let Some(points) = &world.points {
        // Sensed points: one obstacle through the nearest point (exact, from the grid),
        // looked up only as far as it can repel or be the nearest thing.
        if let Some((d, q)) = points.nearest_within(p, (sum.influence + radius).max(sum.clearance + radius)) {
            let rho = d - radius;
            sum.clearance(rho, None);
            sum.add(rho, (p - q).normalized(), 1.0);
        }
    }
    if world.walls {
        for (d, dir) in world.wall_distances(p) {
            let rho = d - radius;
            sum.clearance(rho, None);
            sum.add(rho, dir, 1.0);
        }
    }
}
