//! A fast global any-angle path for a disc robot among shapes: the reduced visibility
//! (tangent) graph. The obstacles inflated by the robot radius are bounded by circular arcs —
//! each disc inflated, and each convex polygon corner rounded — joined by straight pieces, so
//! a shortest path is made of bitangents between those circles and arcs along them. The
//! search (A*, Euclidean heuristic) runs over directed bitangents `(disc i, side) → (disc k,
//! side)`; each one is checked lazily, when it is popped: its tangent points clear, then the
//! arc on `i` from the arrival point to the departure point and the segment to `k`, under the
//! exact segment–shape test against the obstacles near it (the world's
//! [`SpatialIndex`](crate::world::SpatialIndex)). Candidates are pruned to the nearest circles
//! of each circle in each of [`SECTORS`] directions (a Yao graph, cached for the search) and
//! the goal from every one, so the path is near-optimal rather than optimal; when that finds
//! nothing in a world of at most [`GLOBAL_MAX_OBSTACLES`] obstacles, every circle is a
//! candidate of every other (complete). In a world of many
//! obstacles the circles are made as the search reaches them and each one's candidates come
//! from a ring search of the spatial index that stops once nothing farther can enter a
//! sector, so a plan costs what the obstacles near its search cost, whatever the world's size;
//! in a smaller one, every circle is made at once and scanned. The two give the same
//! candidates, so the same path, bit for bit.
//!
//! The path's points are strictly clear: the circles carry a margin (1e-6 of the workspace
//! diagonal) and every segment is tested against the robot radius plus half of it; arcs are
//! replaced by the tangent polygon around them (points at `R / cos(h/2)`), which is what is
//! tested.

use super::GLOBAL_MAX_OBSTACLES;
use crate::geometry::{segment_within_shape, Shape, Vec2};
use crate::world::{SpatialIndex, World};
use std::cmp::Ordering;
use std::collections::{BinaryHeap, HashMap, HashSet};
use std::f64::consts::{PI, TAU};
use std::hash::{BuildHasherDefault, Hasher};

/// Candidate circles of a circle: the nearest `PER_SECTOR` in each of `SECTORS` directions.
pub const SECTORS: usize = 24;
pub const PER_SECTOR: usize = 3;
/// Largest angle of one piece of an arc's tangent polygon.
const ARC_STEP: f64 = PI / 32.0;
/// Expansions before the search gives up (a bound on the work, far above what clutter needs).
const MAX_EXPANSIONS: usize = 200_000;
/// Nodes a search may open before it gives up (a bound on its memory: 72 bytes a node and
/// 24 in the open heap, about 200 MB, beside the successors cached per circle side; a search
/// towards an enclosed goal opens every bitangent it can reach).
const MAX_NODES: usize = 1 << 21;

/// A circle of the inflated boundary: centre, radius (the robot's plus the obstacle's plus
/// the margin).
#[derive(Clone, Copy, Debug)]
struct Disc {
    c: Vec2,
    r: f64,
}

/// A global path and its length (arcs counted as arcs).
#[derive(Clone, Debug, PartialEq)]
pub struct TangentPath {
    pub points: Vec<Vec2>,
    pub length: f64,
}

fn left(v: Vec2) -> Vec2 {
    Vec2::new(-v.y, v.x)
}

/// The bitangent leaving circle `a` with the circle on side `sa` (+1: on the left, moving
/// counter-clockwise around it; −1: on the right) and arriving at circle `b` on side `sb`:
/// the departure and arrival points, or `None` when the circles overlap too much for one.
fn bitangent(a: Disc, sa: f64, b: Disc, sb: f64) -> Option<(Vec2, Vec2)> {
    let d = b.c - a.c;
    let dist = d.norm();
    if dist <= 0.0 {
        return None;
    }
    let u = d / dist;
    let k = (sb * b.r - sa * a.r) / dist;
    if k.abs() >= 1.0 {
        return None;
    }
    let dir = u * (1.0 - k * k).sqrt() - left(u) * k;
    let n = left(dir);
    Some((a.c - n * (sa * a.r), b.c - n * (sb * b.r)))
}

/// The angle swept on circle `d` moving on side `s` from point `p` to point `q`, in [0, 2π).
fn sweep(d: Disc, s: f64, p: Vec2, q: Vec2) -> f64 {
    sweep_from(d, s, angle(d, p), q)
}

/// The angle of point `p` around circle `d`'s centre.
fn angle(d: Disc, p: Vec2) -> f64 {
    let a = p - d.c;
    a.y.atan2(a.x)
}

/// [`sweep`] from the point at angle `from` (its [`angle`]).
fn sweep_from(d: Disc, s: f64, from: f64, q: Vec2) -> f64 {
    sweep_to(s, from, angle(d, q))
}

/// [`sweep`] from the point at angle `from` to the point at angle `to` (their [`angle`]s).
fn sweep_to(s: f64, from: f64, to: f64) -> f64 {
    let t = to - from;
    let t = if s > 0.0 { t } else { -t };
    let t = t.rem_euclid(TAU);
    if t > TAU - 1e-9 {
        0.0
    } else {
        t
    }
}

/// The tangent polygon of the arc on `d` (side `s`) from `p` through the angle `theta`: the
/// points after `p`, the last one the arc's end.
fn arc_points(d: Disc, s: f64, p: Vec2, theta: f64, out: &mut Vec<Vec2>) {
    if theta <= 0.0 || d.r <= 0.0 {
        return;
    }
    let m = (theta / ARC_STEP).ceil().max(1.0) as usize;
    let h = theta / m as f64;
    let a0 = (p - d.c).y.atan2((p - d.c).x);
    let far = d.r / (0.5 * h).cos();
    for j in 0..m {
        let a = a0 + s * h * (j as f64 + 0.5);
        out.push(d.c + Vec2::new(a.cos(), a.sin()) * far);
    }
    let a = a0 + s * theta;
    out.push(d.c + Vec2::new(a.cos(), a.sin()) * d.r);
}

#[derive(PartialEq)]
struct Open {
    f: f64,
    g: f64,
    /// Index into the node arena.
    node: usize,
}
impl Eq for Open {}
impl PartialOrd for Open {
    fn partial_cmp(&self, o: &Self) -> Option<Ordering> {
        Some(self.cmp(o))
    }
}
impl Ord for Open {
    fn cmp(&self, o: &Self) -> Ordering {
        o.f.total_cmp(&self.f).then(o.node.cmp(&self.node))
    }
}

/// A bitangent of the search: from circle `from` (or the start, `usize::MAX`) on side `side`
/// to circle `to` (or the goal, `GOAL`) on side `to_side`, leaving at `dep` and arriving at
/// `arr`; `parent` is the node it continues (whose arrival is on `from`).
#[derive(Clone, Copy)]
struct Node {
    parent: usize,
    from: usize,
    to: usize,
    to_side: f64,
    dep: Vec2,
    arr: Vec2,
    checked: bool,
}

const START: usize = usize::MAX;
const GOAL: usize = usize::MAX - 1;

/// The tangent-graph path for a disc of `radius` from `start` to `goal` among the world's
/// obstacles (at rest; a world with a map gives `None`), strictly clear; `None` when the
/// search finds none (which proves nothing). The search with pruned candidates first, then,
/// when it finds nothing and the world has at most [`GLOBAL_MAX_OBSTACLES`] obstacles, every
/// circle as a candidate of every other. Each search gives up after [`MAX_EXPANSIONS`]
/// expansions or [`MAX_NODES`] nodes.
pub fn tangent_path(world: &World, start: Vec2, goal: Vec2, radius: f64) -> Option<TangentPath> {
    if world.map.is_some() {
        return None;
    }
    let margin = 1e-6 * world.diagonal().max(1.0);
    let mut clear = Clear::new(world, radius + 0.5 * margin);
    if !clear.point(start) || !clear.point(goal) {
        return None;
    }
    let mut circles = Circles::new(world, radius + margin, &mut clear);
    search(&mut circles, &mut clear, start, goal, false)
        .or_else(|| (world.obstacles.len() <= GLOBAL_MAX_OBSTACLES).then(|| search(&mut circles, &mut clear, start, goal, true)).flatten())
}

/// The exact tests of the search for a disc of radius `r` against the world's obstacles at
/// rest and its bounds: through the world's spatial index (the obstacles near a point or a
/// segment, and the moving ones) where it has one, every obstacle otherwise.
struct Clear<'a> {
    world: &'a World,
    index: Option<&'a SpatialIndex>,
    r: f64,
    /// The box a disc centre must stay in (the bounds shrunk by `r`).
    inner: (Vec2, Vec2),
    /// Obstacles already tested by the current query (`stamp[o] == tick`).
    stamp: Vec<u32>,
    tick: u32,
    /// Scratch: the obstacles near a circle.
    near: Vec<u32>,
}

thread_local! {
    /// [`Clear`]'s stamps and the last tick they were given, kept between plans: a stamp
    /// table zeroed per plan would cost a plan in a large world its obstacle count (4 MB for
    /// 10⁶), whatever its path. A stamp equals the current tick only when set by the current
    /// query, since ticks only grow (the table is zeroed when they wrap).
    static STAMPS: std::cell::RefCell<(Vec<u32>, u32)> = const { std::cell::RefCell::new((Vec::new(), 0)) };
}

impl<'a> Clear<'a> {
    fn new(world: &'a World, r: f64) -> Self {
        let inner = (world.lo + Vec2::new(r, r), world.hi - Vec2::new(r, r));
        let (mut stamp, tick) = STAMPS.try_with(|s| std::mem::take(&mut *s.borrow_mut())).unwrap_or_default();
        if stamp.len() < world.obstacles.len() {
            stamp.resize(world.obstacles.len(), 0);
        }
        Clear { world, index: world.spatial_index(), r, inner, stamp, tick, near: Vec::new() }
    }

    fn inside(&self, p: Vec2) -> bool {
        let (a, b) = self.inner;
        p.x > a.x && p.x < b.x && p.y > a.y && p.y < b.y
    }

    /// Whether the disc at `p` is clear of every obstacle and inside the workspace.
    fn point(&mut self, p: Vec2) -> bool {
        let r = self.r;
        self.inside(p) && self.none_near(p, p, |s| point_hits(s, p, r))
    }

    /// Whether the disc moving from `a` to `b` in a straight line touches nothing.
    fn segment(&mut self, a: Vec2, b: Vec2) -> bool {
        let r = self.r;
        self.inside(a) && self.inside(b) && self.none_near(a, b, |s| segment_within_shape(a, b, s, r))
    }

    /// Whether any of the points `c + u·rad` (for `u` in `dirs`) passes [`Clear::point`]: the
    /// same tests, against the obstacles near the circle gathered once (every obstacle within
    /// `r` of one of the points is within `rad + r` of `c`), the one that covered the last
    /// point tested first (neighbouring points are mostly covered by the same obstacle).
    fn any_on_circle(&mut self, c: Vec2, rad: f64, dirs: &[Vec2]) -> bool {
        let (r, shapes) = (self.r, &self.world.obstacles);
        let mut near = std::mem::take(&mut self.near);
        near.clear();
        match self.index {
            None => near.extend(0..shapes.len() as u32),
            Some(ix) => {
                self.tick = self.tick.wrapping_add(1);
                if self.tick == 0 {
                    self.stamp.iter_mut().for_each(|s| *s = 0);
                    self.tick = 1;
                }
                let (stamp, tick) = (&mut self.stamp, self.tick);
                near.extend_from_slice(ix.moving());
                ix.segment_candidates(c, c, rad + r, |o| {
                    if stamp[o as usize] != tick {
                        stamp[o as usize] = tick;
                        near.push(o);
                    }
                    true
                });
            }
        }
        let mut last = 0;
        let found = dirs.iter().any(|&u| {
            let p = c + u * rad;
            if !self.inside(p) {
                return false;
            }
            let covers = |o: u32| point_hits(&shapes[o as usize], p, r);
            if near.get(last).is_some_and(|&o| covers(o)) {
                return false;
            }
            match near.iter().position(|&o| covers(o)) {
                Some(k) => {
                    last = k;
                    false
                }
                None => true,
            }
        });
        self.near = near;
        found
    }

    /// Whether no obstacle within `r` of the segment `[a, b]` is `hit` (each tested once).
    fn none_near(&mut self, a: Vec2, b: Vec2, hit: impl Fn(&Shape) -> bool) -> bool {
        let shapes = &self.world.obstacles;
        let Some(ix) = self.index else {
            return !shapes.iter().any(hit);
        };
        self.tick = self.tick.wrapping_add(1);
        if self.tick == 0 {
            self.stamp.iter_mut().for_each(|s| *s = 0);
            self.tick = 1;
        }
        let (stamp, tick) = (&mut self.stamp, self.tick);
        ix.moving().iter().all(|&o| !hit(&shapes[o as usize]))
            && ix.segment_candidates(a, b, self.r, |o| {
                let o = o as usize;
                if stamp[o] == tick {
                    return true;
                }
                stamp[o] = tick;
                !hit(&shapes[o])
            })
    }
}

impl Drop for Clear<'_> {
    fn drop(&mut self) {
        let kept = (std::mem::take(&mut self.stamp), self.tick);
        let _ = STAMPS.try_with(|s| *s.borrow_mut() = kept);
    }
}

/// Whether the disc of radius `r > 0` at `p` touches `s` (`s.distance(p).0 <= r`; a circle's
/// distance without its nearest point, the same number).
#[inline]
fn point_hits(s: &Shape, p: Vec2, r: f64) -> bool {
    match s {
        Shape::Circle(_) => s.distance_lower_bound(p) <= r,
        Shape::Polygon(_) => s.distance(p).0 <= r,
    }
}

/// A circle's rank: its obstacle and its place among that obstacle's circles (0 for a disc,
/// the vertex of a polygon's corner) — the order of the list of every circle, in which ties
/// between candidates go to the lower one.
fn rank(o: usize, k: usize) -> u64 {
    ((o as u64) << 32) | k as u64
}

/// [`Circles::ids`]' mark of a circle whose boundary is covered.
const COVERED: u32 = u32::MAX;

/// The circles of the search, found as the search needs them, and the Yao-graph candidates
/// among them. A circle is made, and tested for a covered boundary, only when it would be a
/// candidate; the candidates of a point come from a ring search of the world's spatial index
/// outward from it, which stops once no obstacle beyond can change them, so a plan's cost
/// follows the obstacles near its path, not the world's size. The candidates are exactly
/// those of a scan over every circle (the unit tests below compare the two: candidates and
/// whole paths).
struct Circles<'w> {
    world: &'w World,
    rr: f64,
    /// The grid of the static obstacles, for the ring searches (`None` in a world of fewer
    /// than [`RING_SEARCH_MIN`] obstacles or whose statics are not binned: a scan over
    /// every circle, all made at once in rank order, so that a circle's rank is its id).
    index: Option<&'w SpatialIndex>,
    /// The circles made so far (a circle's id is its place here) and, with ring searches,
    /// their ranks.
    discs: Vec<Disc>,
    ranks: Vec<u64>,
    /// Each circle classified so far, by rank: its id, or [`COVERED`].
    ids: HashMap<u64, u32, BuildHasherDefault<KeyHasher>>,
    /// The directions of the coverage test (32 around a circle).
    dirs: [Vec2; 32],
    /// The directions of the Yao sectors' edges, each sector widened by [`WIDEN`]
    /// ([`sector_reach`]; zero without ring searches).
    edges: [(Vec2, Vec2); SECTORS],
}

/// The fewest obstacles for which the candidates come from ring searches of the spatial
/// index (fewer: a scan over every circle, made at once, is cheaper; measured with
/// `examples/guided_scale.rs` under callgrind: the two cost the same near 1,000 obstacles).
const RING_SEARCH_MIN: usize = 1024;
const _: () = assert!(GLOBAL_MAX_OBSTACLES < RING_SEARCH_MIN, "the complete search runs in scanned worlds only");

/// How much [`sector_reach`] widens a Yao sector on each side (radians), far above the
/// rounding of [`sector_of`].
const WIDEN: f64 = 1e-6;

impl<'w> Circles<'w> {
    /// The circles of `world`'s obstacles for radius `rr`: none made yet with ring searches,
    /// every one without.
    fn new(world: &'w World, rr: f64, clear: &mut Clear) -> Self {
        let index = world.spatial_index().filter(|ix| ix.bins_statics() && world.obstacles.len() >= RING_SEARCH_MIN);
        let dirs = std::array::from_fn(|k| Vec2::new((k as f64 * TAU / 32.0).cos(), (k as f64 * TAU / 32.0).sin()));
        let width = TAU / SECTORS as f64;
        let unit = |a: f64| Vec2::new(a.cos(), a.sin());
        let edges = match index {
            Some(_) => std::array::from_fn(|s| (unit(-PI + s as f64 * width - WIDEN), unit(-PI + (s + 1) as f64 * width + WIDEN))),
            None => [(Vec2::ZERO, Vec2::ZERO); SECTORS],
        };
        let mut circles = Circles { world, rr, index, discs: Vec::new(), ranks: Vec::new(), ids: HashMap::default(), dirs, edges };
        if index.is_none() {
            circles.make_all(clear);
        }
        circles
    }

    /// Every circle not covered, in rank order (without ring searches; the complete search
    /// runs only there: `GLOBAL_MAX_OBSTACLES < RING_SEARCH_MIN`).
    fn make_all(&mut self, clear: &mut Clear) {
        for s in &self.world.obstacles {
            for (_, d) in discs_of(s, self.rr) {
                if d.r <= 0.0 || clear.any_on_circle(d.c, d.r, &self.dirs) {
                    self.discs.push(d);
                }
            }
        }
    }

    fn len(&self) -> usize {
        self.discs.len()
    }

    /// The id of the circle `d` of rank `r`, made at its first call, or `None` when its whole
    /// boundary is covered (inside a cluster of discs: it never carries a path).
    fn id(&mut self, r: u64, d: Disc, clear: &mut Clear) -> Option<usize> {
        let id = match self.ids.get(&r) {
            Some(&id) => id,
            None => {
                let id = if d.r <= 0.0 || clear.any_on_circle(d.c, d.r, &self.dirs) {
                    self.discs.push(d);
                    self.ranks.push(r);
                    (self.discs.len() - 1) as u32
                } else {
                    COVERED
                };
                self.ids.insert(r, id);
                id
            }
        };
        (id != COVERED).then_some(id as usize)
    }

    /// The candidates of a point `p` (circle `skip`'s centre, or `usize::MAX`): every other
    /// circle when `complete`; otherwise, in each of [`SECTORS`] directions around `p`, the
    /// [`PER_SECTOR`] circles whose surface is nearest (ties to the lower rank), sector by
    /// sector, nearest first.
    fn near(&mut self, p: Vec2, skip: usize, complete: bool, clear: &mut Clear) -> Vec<usize> {
        if complete {
            debug_assert!(self.index.is_none());
            return (0..self.discs.len()).filter(|&i| i != skip).collect();
        }
        let skip = match self.index {
            Some(_) => self.ranks.get(skip).copied().unwrap_or(u64::MAX),
            None => skip as u64,
        };
        let mut yao = Yao::new(p, skip);
        let world: &'w World = self.world;
        let shapes = &world.obstacles;
        let mut offer = |this: &mut Self, yao: &mut Yao, o: usize| {
            for (k, d) in discs_of(&shapes[o], this.rr) {
                let (r, key) = (rank(o, k), (d.c - p).norm() - d.r);
                if let Some(sector) = yao.takes(key, r, d) {
                    if let Some(id) = this.id(r, d, clear) {
                        yao.insert(sector, key, r, id);
                    }
                }
            }
        };
        match self.index {
            None => {
                // Every circle made, in rank order: a circle's rank is its id.
                for (i, &d) in self.discs.iter().enumerate() {
                    let key = (d.c - p).norm() - d.r;
                    if let Some(sector) = yao.takes(key, i as u64, d) {
                        yao.insert(sector, key, i as u64, i);
                    }
                }
            }
            Some(ix) => {
                ix.moving().iter().for_each(|&o| offer(self, &mut yao, o as usize));
                let reach = sector_reach(p, ix.grid_box(), &self.edges);
                let rr = self.rr;
                ix.expand(p, p, false, yao.cutoff(&reach, rr), |o| {
                    offer(self, &mut yao, o as usize);
                    yao.cutoff(&reach, rr)
                });
            }
        }
        yao.best.iter().flatten().filter(|e| e.1 != u64::MAX).map(|e| e.2).collect()
    }
}

/// The circles of one obstacle for radius `rr`, each with its place among them: a disc
/// inflated (0), each convex corner of a polygon (`rr` around it; the vertex's index).
fn discs_of(s: &Shape, rr: f64) -> impl Iterator<Item = (usize, Disc)> + '_ {
    let (circle, corners) = match s {
        Shape::Circle(c) => (Some((0, Disc { c: c.center, r: c.radius + rr })), None),
        Shape::Polygon(p) => {
            let v = p.vertices();
            let n = v.len();
            let orient = if p.signed_area() >= 0.0 { 1.0 } else { -1.0 };
            let convex = move |i: usize| orient * (v[i] - v[(i + n - 1) % n]).cross(v[(i + 1) % n] - v[i]) > 0.0;
            (None, Some((0..n).filter(move |&i| convex(i)).map(move |i| (i, Disc { c: v[i], r: rr }))))
        }
    };
    circle.into_iter().chain(corners.into_iter().flatten())
}

/// How far from `p` a circle's centre can lie in each Yao sector, the centres being in the
/// box `b`: the farthest point of the sector's wedge (widened by 1e-6 rad) within the box,
/// with a relative 1e-9 to spare; negative when the wedge misses the box.
fn sector_reach(p: Vec2, (lo, hi): (Vec2, Vec2), edges: &[(Vec2, Vec2); SECTORS]) -> [f64; SECTORS] {
    // The farthest point of the box along the ray from `p` in direction `u` (negative: missed).
    let exit = |u: Vec2| {
        let (mut t0, mut t1) = (0.0f64, f64::INFINITY);
        for (pc, uc, l, h) in [(p.x, u.x, lo.x, hi.x), (p.y, u.y, lo.y, hi.y)] {
            if uc == 0.0 {
                if pc < l || pc > h {
                    return -1.0;
                }
            } else {
                let (a, b) = ((l - pc) / uc, (h - pc) / uc);
                t0 = t0.max(a.min(b));
                t1 = t1.min(a.max(b));
            }
        }
        if t1 >= t0 && t1.is_finite() {
            t1
        } else {
            -1.0
        }
    };
    let mut reach: [f64; SECTORS] = std::array::from_fn(|s| exit(edges[s].0).max(exit(edges[s].1)));
    // A corner of the box counts for its sector, and for a neighbour whose widened sector
    // holds it (within twice the widening of their edge).
    let width = TAU / SECTORS as f64;
    let tol = 2.0 * WIDEN / width;
    for q in [lo, Vec2::new(hi.x, lo.y), hi, Vec2::new(lo.x, hi.y)] {
        let v = q - p;
        let x = (v.y.atan2(v.x) + PI) / width;
        let s = (x as usize).min(SECTORS - 1);
        let f = x - s as f64;
        for (t, near) in [(s + SECTORS - 1, f < tol), (s, true), (s + 1, f > 1.0 - tol)] {
            if near {
                reach[t % SECTORS] = reach[t % SECTORS].max(v.norm());
            }
        }
    }
    reach.map(|far| if far < 0.0 { far } else { far * (1.0 + 1e-9) + 1e-9 })
}

/// The best circles of each sector around a point, as they are offered.
struct Yao {
    p: Vec2,
    /// The rank of the circle at `p` (not a candidate of its own centre).
    skip: u64,
    /// Per sector: (surface distance, rank, id), increasing by distance, then rank;
    /// `(∞, u64::MAX, _)` when empty.
    best: [[(f64, u64, usize); PER_SECTOR]; SECTORS],
    /// The largest of the sectors' worst distances (+∞ while a sector is not full): a circle
    /// farther than this enters no sector.
    worst: f64,
    /// [`Yao::cutoff`]'s last answer, while no circle entered since.
    cutoff: Option<f64>,
}

impl Yao {
    fn new(p: Vec2, skip: u64) -> Self {
        Yao { p, skip, best: [[(f64::INFINITY, u64::MAX, usize::MAX); PER_SECTOR]; SECTORS], worst: f64::INFINITY, cutoff: None }
    }

    /// Whether circle `d` of rank `r` at surface distance `key` would enter its sector, by
    /// (distance, rank) (the order of a scan in rank order; a circle offered twice enters
    /// once).
    /// Its sector when it would.
    #[inline]
    fn takes(&self, key: f64, r: u64, d: Disc) -> Option<usize> {
        if r == self.skip || key > self.worst {
            return None;
        }
        let sector = sector_of(d.c - self.p);
        let slot = &self.best[sector];
        let last = slot[PER_SECTOR - 1];
        ((key < last.0 || (key == last.0 && r < last.1)) && slot.iter().all(|e| e.1 != r)).then_some(sector)
    }

    /// Put circle `id` (rank `r`, distance `key`) into `sector` ([`Yao::takes`]' answer).
    #[inline]
    fn insert(&mut self, sector: usize, key: f64, r: u64, id: usize) {
        let slot = &mut self.best[sector];
        let last = slot[PER_SECTOR - 1];
        let before = |e: &(f64, u64, usize)| key.total_cmp(&e.0).then(r.cmp(&e.1)) == Ordering::Less;
        let mut j = PER_SECTOR - 1;
        while j > 0 && before(&slot[j - 1]) {
            slot[j] = slot[j - 1];
            j -= 1;
        }
        slot[j] = (key, r, id);
        // The largest worst only falls when this sector held it.
        if last.0 == self.worst {
            self.worst = self.best.iter().map(|s| s[PER_SECTOR - 1].0).fold(f64::NEG_INFINITY, f64::max);
        }
        self.cutoff = None;
    }

    /// The distance from the point beyond which no obstacle can change the sectors: in a
    /// full sector, its worst surface distance plus `rr` (a circle's surface is at most `rr`
    /// nearer than its obstacle's box), with a relative 1e-9 to spare; in another, how far
    /// centres can lie in it (`reach`).
    fn cutoff(&mut self, reach: &[f64; SECTORS], rr: f64) -> f64 {
        *self.cutoff.get_or_insert_with(|| {
            self.best.iter().zip(reach).fold(f64::NEG_INFINITY, |m, (s, &far)| {
                let last = s[PER_SECTOR - 1];
                let need = if last.1 == u64::MAX { far } else { (last.0 + rr) + 1e-9 * (1.0 + last.0.abs() + rr) };
                m.max(need)
            })
        })
    }
}

/// The Yao sector of direction `v`, [`sector_atan2`]'s index without its `atan2` where `v`
/// is clear of every sector boundary: the quadrant of `−v` by signs and the sub-sector by the
/// signs of cross products with the boundaries' directions (15°, 30°, …, 75°). Within a
/// relative `1e-9` of a boundary (the axes and diagonals included), of zero or not finite, it
/// is [`sector_atan2`] itself, whose rounding errors (a few ulps of the angle) are far below
/// that margin, so the two agree everywhere (the unit test checks it, boundaries included).
#[inline]
fn sector_of(v: Vec2) -> usize {
    debug_assert_eq!(SECTORS, 24);
    // Directions of the boundaries inside a quadrant: (cos, sin) of 15°, 30°, 45°, 60°, 75°.
    const B: [(f64, f64); 5] = [
        (0.965_925_826_289_068_3, 0.258_819_045_102_520_76),
        (0.866_025_403_784_438_6, 0.5),
        (std::f64::consts::FRAC_1_SQRT_2, std::f64::consts::FRAC_1_SQRT_2),
        (0.5, 0.866_025_403_784_438_6),
        (0.258_819_045_102_520_76, 0.965_925_826_289_068_3),
    ];
    // atan2(v) + π is the angle of −v in (0, 2π]: rotate −v into the first quadrant.
    let (wx, wy) = (-v.x, -v.y);
    let (q, a, b) = if wy >= 0.0 {
        if wx > 0.0 {
            (0, wx, wy)
        } else {
            (1, wy, -wx)
        }
    } else if wx <= 0.0 {
        (2, -wx, -wy)
    } else {
        (3, -wy, wx)
    };
    let tol = 1e-9 * (a + b);
    // Not finite, zero or tiny (products near the subnormals), or near an axis: the formula.
    if !(a > tol && b > tol && tol > 1e-200) {
        return sector_atan2(v);
    }
    let mut j = 0;
    for (c, s) in B {
        // Finite here (a, b and a + b are).
        let side = b * c - a * s;
        if side.abs() <= tol {
            return sector_atan2(v);
        }
        j += usize::from(side > 0.0);
    }
    6 * q + j
}

/// The Yao sector of direction `v` by its angle: `⌊(atan2(v) + π) / 2π · SECTORS⌋`, at most
/// `SECTORS − 1` (the reference of [`sector_of`]).
fn sector_atan2(v: Vec2) -> usize {
    (((v.y.atan2(v.x) + PI) / TAU * SECTORS as f64) as usize).min(SECTORS - 1)
}

/// One A* search over the bitangents of `circles` (pruned candidates, or every circle when
/// `complete`): the path and its length, or `None`.
fn search(circles: &mut Circles, clear: &mut Clear, start: Vec2, goal: Vec2, complete: bool) -> Option<TangentPath> {
    let mut s = Search::new(circles, clear, start, goal, complete);
    let (node, length) = s.run(clear)?;
    Some(TangentPath { points: s.points(node, start), length })
}

/// A successor of a circle side, the same at every expansion of that side: the bitangent to
/// circle `to` (or the goal) on side `to_side`, and the angle of its departure point around
/// the circle (the [`sweep_from`] target, computed once).
#[derive(Clone, Copy)]
struct Succ {
    to: usize,
    to_side: f64,
    dep: Vec2,
    arr: Vec2,
    dep_angle: f64,
}

/// The state of one search: the node arena, the open heap, the closed set of
/// `(departure side, circle, side)`, each circle's candidates (computed at its first
/// expansion) and each circle side's successors (at that side's first expansion).
struct Search<'c, 'w> {
    circles: &'c mut Circles<'w>,
    goal: Vec2,
    complete: bool,
    neighbours: Vec<Option<Vec<usize>>>,
    /// Per circle side (`2 · circle + (side < 0)`): the goal's bitangent, if any, first, then
    /// the candidates' in candidate order, both sides each (`+1` first).
    succs: Vec<Option<Vec<Succ>>>,
    nodes: Vec<Node>,
    heap: BinaryHeap<Open>,
    closed: HashSet<(usize, usize, i8), BuildHasherDefault<KeyHasher>>,
    /// Scratch: an arc's tangent polygon.
    arc: Vec<Vec2>,
}

fn point(p: Vec2) -> Disc {
    Disc { c: p, r: 0.0 }
}

impl<'c, 'w> Search<'c, 'w> {
    /// The search with its first nodes: from the start to the goal, and to both sides of the
    /// start's candidates.
    fn new(circles: &'c mut Circles<'w>, clear: &mut Clear, start: Vec2, goal: Vec2, complete: bool) -> Self {
        let near = circles.near(start, usize::MAX, complete, clear);
        let mut s = Search {
            circles,
            goal,
            complete,
            neighbours: Vec::new(),
            succs: Vec::new(),
            nodes: Vec::new(),
            heap: BinaryHeap::new(),
            closed: HashSet::default(),
            arc: Vec::new(),
        };
        s.push(Node { parent: START, from: START, to: GOAL, to_side: 1.0, dep: start, arr: goal, checked: false }, start.distance(goal));
        for k in near {
            for sk in [1.0, -1.0] {
                if let Some((dep, arr)) = bitangent(point(start), 1.0, s.circles.discs[k], sk) {
                    s.push(Node { parent: START, from: START, to: k, to_side: sk, dep, arr, checked: false }, start.distance(arr));
                }
            }
        }
        s
    }

    /// Open node `n` reached at cost `g` (not when its estimate is not finite).
    fn push(&mut self, n: Node, g: f64) {
        let f = g + n.arr.distance(self.goal);
        if f < f64::INFINITY {
            self.nodes.push(n);
            self.heap.push(Open { f, g, node: self.nodes.len() - 1 });
        }
    }

    /// Pop nodes until the goal is reached: the goal's node and the path's length; `None`
    /// when the open set runs out or after [`MAX_EXPANSIONS`] expansions.
    fn run(&mut self, clear: &mut Clear) -> Option<(usize, f64)> {
        let mut expansions = 0;
        while let Some(Open { g, node, .. }) = self.heap.pop() {
            let n = self.nodes[node];
            let key = (node_key(&self.nodes, node), n.to, n.to_side as i8);
            if self.closed.contains(&key) {
                continue;
            }
            if !n.checked {
                if !self.edge_clear(node, clear) {
                    continue;
                }
                self.nodes[node].checked = true;
            }
            self.closed.insert(key);
            if n.to == GOAL {
                return Some((node, g));
            }
            expansions += 1;
            if expansions > MAX_EXPANSIONS || self.nodes.len() > MAX_NODES {
                return None;
            }
            self.expand(node, g, clear);
        }
        None
    }

    /// The lazy check of a node: its arrival point, the arc on its departure circle (from the
    /// parent's arrival) and the bitangent itself.
    fn edge_clear(&mut self, node: usize, clear: &mut Clear) -> bool {
        let n = self.nodes[node];
        if n.to != GOAL && !clear.point(n.arr) {
            return false;
        }
        if n.from != START {
            let p = self.nodes[n.parent];
            let d = self.circles.discs[n.from];
            self.arc.clear();
            arc_points(d, p.to_side, p.arr, sweep(d, p.to_side, p.arr, n.dep), &mut self.arc);
            let mut prev = p.arr;
            for &q in &self.arc {
                if !clear.segment(prev, q) {
                    return false;
                }
                prev = q;
            }
        }
        clear.segment(n.dep, n.arr)
    }

    /// Open the successors of a node reached at cost `g`: along its circle to the goal, and
    /// to both sides of each of the circle's candidates not closed from this side.
    fn expand(&mut self, node: usize, g: f64, clear: &mut Clear) {
        let n = self.nodes[node];
        let (d, s) = (self.circles.discs[n.to], n.to_side);
        let side = n.to * 2 + usize::from(s < 0.0);
        if self.succs.len() <= side {
            self.succs.resize(2 * self.circles.len(), None);
        }
        let succs = match self.succs[side].take() {
            Some(succs) => succs,
            None => self.successors(n.to, s, clear),
        };
        let from = angle(d, n.arr);
        for e in &succs {
            if e.to != GOAL && self.closed.contains(&(side, e.to, e.to_side as i8)) {
                continue;
            }
            let step = d.r * sweep_to(s, from, e.dep_angle) + e.dep.distance(e.arr);
            self.push(Node { parent: node, from: n.to, to: e.to, to_side: e.to_side, dep: e.dep, arr: e.arr, checked: false }, g + step);
        }
        self.succs[side] = Some(succs);
    }

    /// The successors of circle `i`'s side `s` (see [`Search::succs`]), its candidates found
    /// at the circle's first expansion.
    fn successors(&mut self, i: usize, s: f64, clear: &mut Clear) -> Vec<Succ> {
        let d = self.circles.discs[i];
        if self.neighbours.len() <= i {
            self.neighbours.resize(self.circles.len(), None);
        }
        let near = match self.neighbours[i].take() {
            Some(near) => near,
            None => self.circles.near(d.c, i, self.complete, clear),
        };
        let mut out = Vec::with_capacity(1 + 2 * near.len());
        let mut add = |to: usize, to_side: f64, (dep, arr): (Vec2, Vec2)| out.push(Succ { to, to_side, dep, arr, dep_angle: angle(d, dep) });
        if let Some(t) = bitangent(d, s, point(self.goal), 1.0) {
            add(GOAL, 1.0, t);
        }
        for &k in &near {
            for sk in [1.0, -1.0] {
                if let Some(t) = bitangent(d, s, self.circles.discs[k], sk) {
                    add(k, sk, t);
                }
            }
        }
        self.neighbours[i] = Some(near);
        out
    }

    /// The path's points, from `start` to the goal node `node`: each bitangent's departure and
    /// arrival, and the tangent polygon of the arc before it.
    fn points(&mut self, mut node: usize, start: Vec2) -> Vec<Vec2> {
        let mut rev = vec![self.goal];
        loop {
            let n = self.nodes[node];
            rev.push(n.dep);
            if n.from == START {
                break;
            }
            let p = self.nodes[n.parent];
            let d = self.circles.discs[n.from];
            self.arc.clear();
            arc_points(d, p.to_side, p.arr, sweep(d, p.to_side, p.arr, n.dep), &mut self.arc);
            self.arc.pop(); // the departure point itself
            rev.extend(self.arc.iter().rev());
            node = n.parent;
        }
        rev.reverse();
        rev.dedup_by(|a, b| a.distance(*b) <= 1e-12 * (1.0 + a.norm()));
        rev[0] = start;
        rev
    }
}

/// The closed set's hasher: a multiply-rotate mix of its small integer keys (the default
/// SipHash guards against chosen keys, which these are not; the set's contents are the same).
#[derive(Default)]
struct KeyHasher(u64);

impl KeyHasher {
    fn add(&mut self, v: u64) {
        self.0 = (self.0.rotate_left(5) ^ v).wrapping_mul(0x517c_c1b7_2722_0a95);
    }
}

impl Hasher for KeyHasher {
    fn finish(&self) -> u64 {
        self.0
    }
    fn write(&mut self, bytes: &[u8]) {
        bytes.iter().for_each(|&b| self.add(u64::from(b)));
    }
    fn write_usize(&mut self, n: usize) {
        self.add(n as u64);
    }
    fn write_u64(&mut self, n: u64) {
        self.add(n);
    }
    fn write_i8(&mut self, n: i8) {
        self.add(n as u8 as u64);
    }
}

/// The closed-set key of a node's departure side: its circle and side (start: `START`).
fn node_key(nodes: &[Node], node: usize) -> usize {
    let n = nodes[node];
    if n.from == START {
        return START;
    }
    let p = nodes[n.parent];
    n.from * 2 + usize::from(p.to_side < 0.0)
}

#[cfg(test)]
mod tests {
    use super::{sector_atan2, sector_of, tangent_path, Circles, Clear, SECTORS};
    use crate::geometry::{Circle, Polygon, Shape};
    use crate::world::World;

    /// A seeded world of `n` circles and rectangles at one per 400 unit², and its side.
    fn world(n: usize, seed: u64) -> (World, f64) {
        let mut state = seed.wrapping_mul(0x9e37_79b9_7f4a_7c15) | 1;
        let mut u = move || {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            (state >> 11) as f64 / (1u64 << 53) as f64
        };
        let side = (400.0 * n as f64).sqrt();
        let shapes = (0..n)
            .map(|i| {
                let c = Vec2::new(u() * side, u() * side);
                if i % 4 == 3 {
                    Shape::Polygon(Box::new(Polygon::rectangle(c, [2.0 + 6.0 * u(), 1.0 + 3.0 * u()], 360.0 * u())))
                } else {
                    Shape::Circle(Circle { center: c, radius: 1.0 + 3.0 * u() })
                }
            })
            .collect();
        (World::new(Vec2::new(-5.0, -5.0), Vec2::new(side + 5.0, side + 5.0), false, shapes), side)
    }

    proptest! {
        /// No point of the box lies farther from `p`, in its sector, than that sector's
        /// reach: the box's corners (beyond both edges' exits in a wedge that holds one) and
        /// points all over it, `p` inside, on the edge of or outside the box.
        #[test]
        fn sector_reach_bounds_every_point_of_the_box(x0 in -100.0f64..100.0, y0 in -100.0f64..100.0, w in 0.1f64..300.0, h in 0.1f64..300.0, px in -1.5f64..2.5, py in -1.5f64..2.5, fs in proptest::collection::vec((0.0f64..=1.0, 0.0f64..=1.0), 64)) {
            let (lo, hi) = (Vec2::new(x0, y0), Vec2::new(x0 + w, y0 + h));
            let p = lo + Vec2::new(px * w, py * h);
            let width = TAU / SECTORS as f64;
            let unit = |a: f64| Vec2::new(a.cos(), a.sin());
            let edges = std::array::from_fn(|s| (unit(-PI + s as f64 * width - super::WIDEN), unit(-PI + (s + 1) as f64 * width + super::WIDEN)));
            let reach = super::sector_reach(p, (lo, hi), &edges);
            let corners = [lo, Vec2::new(hi.x, lo.y), hi, Vec2::new(lo.x, hi.y)];
            for q in corners.into_iter().chain(fs.iter().map(|&(a, b)| lo + Vec2::new(a * w, b * h))) {
                let v = q - p;
                prop_assert!(reach[sector_of(v)] >= v.norm(), "{q:?} from {p:?}: {} > reach {}", v.norm(), reach[sector_of(v)]);
            }
        }
    }

    /// The candidates the ring searches of the spatial index find are exactly those of a scan
    /// over every circle: the same path, bit for bit, as the same world without its index (whose
    /// tests loop over every obstacle) — between corners, along an edge (where the outward
    /// sectors never fill and the search stops by the world's extent) and across the middle.
    #[test]
    fn ring_searched_candidates_give_the_scanned_path() {
        for (n, seed) in [(1100, 1), (1100, 2), (2000, 3)] {
            let (world, side) = world(n, seed);
            assert!(world.spatial_index().is_some_and(|ix| ix.bins_statics()));
            let plain = world.clone().unindexed();
            let trips = [
                (Vec2::new(0.5, 0.5), Vec2::new(side - 0.5, side - 0.5)),
                (Vec2::new(-3.0, 0.3 * side), Vec2::new(-3.0, 0.7 * side)),
                (Vec2::new(0.1 * side, 0.5 * side), Vec2::new(0.9 * side, 0.45 * side)),
                (Vec2::new(side + 3.0, side + 3.0), Vec2::new(0.5 * side, 0.2 * side)),
            ];
            let mut found = 0;
            for (start, goal) in trips {
                for r in [0.3, 1.5] {
                    let (a, b) = (tangent_path(&world, start, goal, r), tangent_path(&plain, start, goal, r));
                    assert_eq!(a, b, "{n} obstacles (seed {seed}), {start:?} -> {goal:?}, radius {r}");
                    found += usize::from(a.is_some());
                }
            }
            assert!(found >= 5, "{n} obstacles (seed {seed}): {found} of 8 paths");
        }
    }

    proptest! {
        #![proptest_config(ProptestConfig { cases: 16, failure_persistence: None, ..ProptestConfig::default() })]

        #[test]
        fn ring_searched_candidates_give_the_scanned_path_anywhere(seed in 0u64..1_000_000, sx in 0.0f64..1.0, sy in 0.0f64..1.0, gx in 0.0f64..1.0, gy in 0.0f64..1.0, r in 0.1f64..2.0) {
            let (world, side) = world(1100, seed);
            let plain = world.clone().unindexed();
            let (start, goal) = (Vec2::new(sx * side, sy * side), Vec2::new(gx * side, gy * side));
            prop_assert_eq!(tangent_path(&world, start, goal, r), tangent_path(&plain, start, goal, r));
        }
    }

    /// The candidates of a point from the ring search are those of the scan over every circle
    /// (as ranks), at points inside, on the edges and corners of the world and outside it,
    /// and at circles' centres.
    #[test]
    fn ring_searched_candidates_are_the_scanned_ones() {
        for (n, seed, rr) in [(1100, 1, 0.5), (1500, 2, 0.5), (1500, 3, 12.0)] {
            let (w, side) = world(n, seed);
            let mut clear = Clear::new(&w, rr);
            let (mut ring, mut scan) = (Circles::new(&w, rr, &mut clear), Circles::new(&w, rr, &mut clear));
            assert!(ring.index.is_some());
            scan.index = None;
            scan.make_all(&mut clear);
            let mut points =
                vec![Vec2::new(0.0, 0.0), Vec2::new(side, 0.0), Vec2::new(-40.0, 0.5 * side), Vec2::new(side + 100.0, side + 3.0), Vec2::new(0.5 * side, -2.0)];
            for k in 0..40 {
                let t = k as f64 / 40.0;
                points.push(Vec2::new(t * side, (1.0 - t * t) * side));
                points.push(Vec2::new(0.0, t * side));
                points.push(Vec2::new(side * (0.5 + 0.5 * t), side));
            }
            let bits = |d: super::Disc| [d.c.x.to_bits(), d.c.y.to_bits(), d.r.to_bits()];
            let discs = |c: &Circles, ids: Vec<usize>| ids.into_iter().map(|i| bits(c.discs[i])).collect::<Vec<_>>();
            let scanned: std::collections::HashMap<[u64; 3], usize> = scan.discs.iter().enumerate().map(|(j, &d)| (bits(d), j)).collect();
            assert_eq!(scanned.len(), scan.discs.len(), "distinct circles");
            for p in points {
                let a = ring.near(p, usize::MAX, false, &mut clear);
                let b = scan.near(p, usize::MAX, false, &mut clear);
                assert_eq!(discs(&ring, a.clone()), discs(&scan, b), "{n} obstacles, at {p:?}");
                for i in a {
                    let (d, j) = (ring.discs[i], scanned[&bits(ring.discs[i])]);
                    let a = ring.near(d.c, i, false, &mut clear);
                    let b = scan.near(d.c, j, false, &mut clear);
                    assert_eq!(discs(&ring, a), discs(&scan, b), "{n} obstacles, at circle {:x}", ring.ranks[i]);
                }
            }
        }
    }
    use crate::geometry::Vec2;
    use proptest::prelude::*;
    use std::f64::consts::{PI, TAU};

    /// Directions on and next to every sector boundary, the axes and diagonals, signed zeros,
    /// scales from tiny to huge, and the degenerate ones.
    #[test]
    fn sector_equals_atan2_on_boundaries() {
        let mut vs = vec![Vec2::new(0.0, 0.0), Vec2::new(-0.0, 0.0), Vec2::new(0.0, -0.0), Vec2::new(-0.0, -0.0)];
        for x in [-1.0, -0.0, 0.0, 1.0] {
            for y in [-1.0, -0.0, 0.0, 1.0] {
                vs.push(Vec2::new(x, y));
            }
        }
        vs.push(Vec2::new(f64::NAN, 1.0));
        vs.push(Vec2::new(f64::INFINITY, 1.0));
        vs.push(Vec2::new(f64::INFINITY, f64::NEG_INFINITY));
        for k in 0..(4 * SECTORS) {
            let t = k as f64 * TAU / (4 * SECTORS) as f64;
            for scale in [1e-300, 1e-9, 1.0, 3.7, 1e9, 1e300] {
                let v = Vec2::new(t.cos(), t.sin()) * scale;
                for (dx, dy) in [(0.0, 0.0), (1e-17, 0.0), (0.0, -1e-17), (1e-12, 1e-12), (-1e-9, 0.0), (0.0, 1e-6)] {
                    vs.push(Vec2::new(v.x + dx * scale, v.y + dy * scale));
                }
            }
        }
        for v in vs {
            let x = f64::from_bits(v.x.to_bits().wrapping_add(1));
            for w in [v, Vec2::new(x, v.y), Vec2::new(v.y, v.x), Vec2::new(-v.x, v.y)] {
                assert_eq!(sector_of(w), sector_atan2(w), "{w:?}");
            }
        }
    }

    /// The search's touch tests against the distances they stand for: a circle and a concave
    /// polygon, discs and swept discs of every size around them, ends inside, outside and on
    /// the boundary's neighbourhood.
    #[test]
    fn touch_tests_equal_the_distances() {
        use super::point_hits;
        use crate::geometry::{distance_segment_shape, segment_within_shape, Circle, Polygon, Shape};
        let shapes = [
            Shape::Circle(Circle { center: Vec2::new(3.0, -2.0), radius: 1.5 }),
            Shape::Polygon(Box::new(Polygon::new(vec![
                Vec2::new(0.0, 0.0),
                Vec2::new(4.0, 0.0),
                Vec2::new(4.0, 3.0),
                Vec2::new(2.0, 1.0),
                Vec2::new(0.0, 3.0),
            ]))),
        ];
        let mut state = 0x9e3779b97f4a7c15u64;
        let mut unit = || {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            (state >> 11) as f64 / (1u64 << 53) as f64
        };
        let (mut hits, mut misses) = (0, 0);
        for s in &shapes {
            for _ in 0..20_000 {
                let r = 1e-6 + 2.0 * unit();
                let a = Vec2::new(-4.0 + 12.0 * unit(), -6.0 + 12.0 * unit());
                let b = if unit() < 0.2 { a } else { Vec2::new(-4.0 + 12.0 * unit(), -6.0 + 12.0 * unit()) };
                assert_eq!(point_hits(s, a, r), s.distance(a).0 <= r, "{s:?} {a:?} {r}");
                let hit = distance_segment_shape(a, b, s) <= r;
                assert_eq!(segment_within_shape(a, b, s, r), hit, "{s:?} {a:?} {b:?} {r}");
                if hit {
                    hits += 1;
                } else {
                    misses += 1;
                }
            }
        }
        assert!(hits > 5_000 && misses > 5_000, "{hits} hits, {misses} misses");
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(20_000))]
        #[test]
        fn sector_equals_atan2(x in -1e6f64..1e6, y in -1e6f64..1e6) {
            prop_assert_eq!(sector_of(Vec2::new(x, y)), sector_atan2(Vec2::new(x, y)));
        }

        #[test]
        fn sector_equals_atan2_by_angle(t in 0.0f64..TAU, r in 1e-6f64..1e6) {
            let v = Vec2::new(t.cos(), t.sin()) * r;
            prop_assert_eq!(sector_of(v), sector_atan2(v));
        }
    }
}
