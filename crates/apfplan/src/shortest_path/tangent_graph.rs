//! A fast global any-angle path for a disc robot among shapes: the reduced visibility
//! (tangent) graph. The obstacles inflated by the robot radius are bounded by circular arcs —
//! each disc inflated, and each convex polygon corner rounded — joined by straight pieces, so
//! a shortest path is made of bitangents between those circles and arcs along them. The
//! search (A*, Euclidean heuristic) runs over directed bitangents `(disc i, side) → (disc k,
//! side)`; each one is checked lazily, when it is popped: its tangent points clear, then the
//! arc on `i` from the arrival point to the departure point and the segment to `k`, under the
//! exact segment–shape test through [`ObstacleGrid`]. Candidates are pruned to the
//! nearest circles of each circle in each of [`SECTORS`] directions (a Yao graph) (and the goal from every one), so the path is
//! near-optimal rather than optimal; [`tangent_path`] then shortcuts it.
//!
//! The path's points are strictly clear: the circles carry a margin (1e-6 of the workspace
//! diagonal) and every segment is tested against the robot radius plus half of it; arcs are
//! replaced by the tangent polygon around them (points at `R / cos(h/2)`), which is what is
//! tested.

use super::obstacle_grid::ObstacleGrid;
use crate::geometry::{Shape, Vec2};
use crate::world::World;
use std::cmp::Ordering;
use std::collections::{BinaryHeap, HashSet};
use std::f64::consts::{PI, TAU};

/// Candidate circles of a circle: the nearest `PER_SECTOR` in each of `SECTORS` directions.
pub const SECTORS: usize = 24;
pub const PER_SECTOR: usize = 3;
/// Largest angle of one piece of an arc's tangent polygon.
const ARC_STEP: f64 = PI / 32.0;
/// Expansions before the search gives up (a bound on the work, far above what clutter needs).
const MAX_EXPANSIONS: usize = 200_000;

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
    let (a, b) = (p - d.c, q - d.c);
    let t = b.y.atan2(b.x) - a.y.atan2(a.x);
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

/// The circles: each disc inflated, each convex corner of a polygon (the robot radius around
/// it).
fn discs(world: &World, r: f64) -> Vec<Disc> {
    let mut out = Vec::new();
    for s in &world.obstacles {
        match s {
            Shape::Circle(c) => out.push(Disc { c: c.center, r: c.radius + r }),
            Shape::Polygon(p) => {
                let v = p.vertices();
                let n = v.len();
                let orient = if p.signed_area() >= 0.0 { 1.0 } else { -1.0 };
                for i in 0..n {
                    let (a, b, c) = (v[(i + n - 1) % n], v[i], v[(i + 1) % n]);
                    if orient * (b - a).cross(c - b) > 0.0 {
                        out.push(Disc { c: b, r });
                    }
                }
            }
        }
    }
    out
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
/// when it finds nothing, every circle as a candidate of every other.
pub fn tangent_path(world: &World, start: Vec2, goal: Vec2, radius: f64) -> Option<TangentPath> {
    search(world, start, goal, radius, false, f64::INFINITY).or_else(|| search(world, start, goal, radius, true, f64::INFINITY))
}

fn search(world: &World, start: Vec2, goal: Vec2, radius: f64, complete: bool, bound: f64) -> Option<TangentPath> {
    if world.map.is_some() {
        return None;
    }
    let margin = 1e-6 * world.diagonal().max(1.0);
    let test = radius + 0.5 * margin;
    let mut grid = ObstacleGrid::new(world, test);
    if !grid.point_clear(start, test) || !grid.point_clear(goal, test) {
        return None;
    }
    // Circles whose whole boundary is covered (inside a cluster of discs) never carry a path.
    let discs: Vec<Disc> = discs(world, radius + margin)
        .into_iter()
        .filter(|d| d.r <= 0.0 || (0..32).any(|k| grid.point_clear(d.c + Vec2::new((k as f64 * TAU / 32.0).cos(), (k as f64 * TAU / 32.0).sin()) * d.r, test)))
        .collect();
    // Candidates (a Yao graph): in each of `SECTORS` directions around a point, the
    // `PER_SECTOR` circles whose surface is nearest; every circle when `complete`.
    let near = |p: Vec2, skip: usize| -> Vec<usize> {
        if complete {
            return (0..discs.len()).filter(|&i| i != skip).collect();
        }
        let mut best = [[(f64::INFINITY, usize::MAX); PER_SECTOR]; SECTORS];
        for (i, d) in discs.iter().enumerate() {
            if i == skip {
                continue;
            }
            let v = d.c - p;
            let key = v.norm() - d.r;
            let sector = (((v.y.atan2(v.x) + PI) / TAU * SECTORS as f64) as usize).min(SECTORS - 1);
            let slot = &mut best[sector];
            if key < slot[PER_SECTOR - 1].0 {
                slot[PER_SECTOR - 1] = (key, i);
                slot.sort_by(|a, b| a.0.total_cmp(&b.0));
            }
        }
        best.iter().flatten().filter(|e| e.1 != usize::MAX).map(|e| e.1).collect()
    };
    let mut neighbours: Vec<Option<Vec<usize>>> = vec![None; discs.len()];
    let point = |p: Vec2| Disc { c: p, r: 0.0 };
    let mut nodes: Vec<Node> = Vec::new();
    let mut heap = BinaryHeap::new();
    let mut closed: HashSet<(usize, usize, i8)> = HashSet::new();
    let push = |nodes: &mut Vec<Node>, heap: &mut BinaryHeap<Open>, n: Node, g: f64| {
        let f = g + n.arr.distance(goal);
        if f < bound {
            nodes.push(n);
            heap.push(Open { f, g, node: nodes.len() - 1 });
        }
    };
    // From the start: to the goal, and to both sides of the nearest circles.
    push(&mut nodes, &mut heap, Node { parent: START, from: START, to: GOAL, to_side: 1.0, dep: start, arr: goal, checked: false }, start.distance(goal));
    for k in near(start, usize::MAX) {
        for sk in [1.0, -1.0] {
            if let Some((dep, arr)) = bitangent(point(start), 1.0, discs[k], sk) {
                push(&mut nodes, &mut heap, Node { parent: START, from: START, to: k, to_side: sk, dep, arr, checked: false }, start.distance(arr));
            }
        }
    }
    let mut expansions = 0;
    let mut arc = Vec::new();
    let mut found = None;
    while let Some(Open { g, node, .. }) = heap.pop() {
        let n = nodes[node];
        let key = (node_key(&nodes, node), n.to, n.to_side as i8);
        if closed.contains(&key) {
            continue;
        }
        // Check lazily: the arc on `from` (from the parent's arrival), the tangent points and
        // the segment.
        if !n.checked {
            if n.to != GOAL && !grid.point_clear(n.arr, test) {
                continue;
            }
            if n.from != START {
                let p = nodes[n.parent];
                let d = discs[n.from];
                arc.clear();
                arc_points(d, p.to_side, p.arr, sweep(d, p.to_side, p.arr, n.dep), &mut arc);
                let mut prev = p.arr;
                let mut ok = true;
                for &q in &arc {
                    if !grid.segment_clear(prev, q, test) {
                        ok = false;
                        break;
                    }
                    prev = q;
                }
                if !ok {
                    continue;
                }
            }
            if !grid.segment_clear(n.dep, n.arr, test) {
                continue;
            }
            nodes[node].checked = true;
        }
        closed.insert(key);
        if n.to == GOAL {
            found = Some((node, g));
            break;
        }
        expansions += 1;
        if expansions > MAX_EXPANSIONS {
            break;
        }
        let (d, s) = (discs[n.to], n.to_side);
        if neighbours[n.to].is_none() {
            neighbours[n.to] = Some(near(d.c, n.to));
        }
        let arc_to = |q: Vec2| d.r * sweep(d, s, n.arr, q);
        if let Some((dep, arr)) = bitangent(d, s, point(goal), 1.0) {
            let step = arc_to(dep) + dep.distance(arr);
            push(&mut nodes, &mut heap, Node { parent: node, from: n.to, to: GOAL, to_side: 1.0, dep, arr, checked: false }, g + step);
        }
        for &k in neighbours[n.to].as_ref().into_iter().flatten() {
            for sk in [1.0, -1.0] {
                if closed.contains(&(n.to * 2 + usize::from(s < 0.0), k, sk as i8)) {
                    continue;
                }
                if let Some((dep, arr)) = bitangent(d, s, discs[k], sk) {
                    let step = arc_to(dep) + dep.distance(arr);
                    push(&mut nodes, &mut heap, Node { parent: node, from: n.to, to: k, to_side: sk, dep, arr, checked: false }, g + step);
                }
            }
        }
    }
    let (mut node, length) = found?;
    // The points, goal first: each bitangent's arrival and departure, and the arc before it.
    let mut rev = vec![goal];
    loop {
        let n = nodes[node];
        rev.push(n.dep);
        if n.from == START {
            break;
        }
        let p = nodes[n.parent];
        let d = discs[n.from];
        arc.clear();
        arc_points(d, p.to_side, p.arr, sweep(d, p.to_side, p.arr, n.dep), &mut arc);
        arc.pop(); // the departure point itself
        rev.extend(arc.iter().rev());
        node = n.parent;
    }
    rev.reverse();
    rev.dedup_by(|a, b| a.distance(*b) <= 1e-12 * (1.0 + a.norm()));
    rev[0] = start;
    Some(TangentPath { points: rev, length })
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
