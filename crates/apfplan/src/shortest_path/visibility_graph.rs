//! Visibility graph over convex inflated obstacle parts, searched lazily with Dijkstra.
//! The upper bound's parts carry an extra margin of 1e-7·L (L the workspace diagonal), so its
//! path is strictly clear; a gap narrower than the robot by less than that counts as closed.

use crate::geometry::{point_inside_convex, segment_crosses_convex, triangulate, Shape, Vec2};
use crate::world::World;
use std::cmp::Ordering;
use std::collections::BinaryHeap;
use std::f64::consts::PI;

/// Which polygonal replacement of the inflated shapes' arcs to use.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Bound {
    /// Chords: a lower bound of the optimal length (never longer than any feasible path).
    Lower,
    /// Tangents: the path found is collision-free; an upper bound of the optimal length.
    Upper,
}

/// A shortest path: its length and its corner points from start to goal.
#[derive(Clone, Debug, PartialEq)]
pub struct ShortestPath {
    pub length: f64,
    pub points: Vec<Vec2>,
}

/// Segments per half turn of an arc.
const ARC_SEGMENTS: f64 = 16.0;

fn unit(a: f64) -> Vec2 {
    Vec2::new(a.cos(), a.sin())
}

/// Points of the arc around `v` of radius `r` from angle `a0` counter-clockwise by `sweep`.
fn arc(out: &mut Vec<Vec2>, v: Vec2, r: f64, a0: f64, sweep: f64, bound: Bound) {
    let m = ((sweep / (PI / ARC_SEGMENTS)).ceil() as usize).max(1);
    let step = sweep / m as f64;
    match bound {
        Bound::Lower => {
            for j in 0..=m {
                out.push(v + unit(a0 + step * j as f64) * r);
            }
        }
        Bound::Upper => {
            out.push(v + unit(a0) * r);
            let far = r / (0.5 * step).cos();
            for j in 0..m {
                out.push(v + unit(a0 + step * (j as f64 + 0.5)) * far);
            }
            out.push(v + unit(a0 + sweep) * r);
        }
    }
}

/// A convex counter-clockwise polygon inflated by `r` (arcs at the corners).
#[allow(clippy::needless_range_loop)] // corners need their neighbours by index
fn inflate_convex(p: &[Vec2], r: f64, bound: Bound) -> Vec<Vec2> {
    if r <= 0.0 {
        return p.to_vec();
    }
    let n = p.len();
    let normal = |i: usize| {
        let e = p[(i + 1) % n] - p[i];
        Vec2::new(e.y, -e.x).normalized()
    };
    let mut out = Vec::with_capacity(n * 4);
    for i in 0..n {
        let (n1, n2) = (normal((i + n - 1) % n), normal(i));
        let a0 = n1.y.atan2(n1.x);
        let mut sweep = n2.y.atan2(n2.x) - a0;
        while sweep < 0.0 {
            sweep += 2.0 * PI;
        }
        if sweep < 1e-12 {
            out.push(p[i] + n1 * r);
        } else {
            arc(&mut out, p[i], r, a0, sweep, bound);
        }
    }
    out.dedup_by(|a, b| a.distance(*b) < 1e-12);
    out
}

fn ccw(mut v: Vec<Vec2>) -> Vec<Vec2> {
    let area: f64 = (0..v.len()).map(|i| v[i].cross(v[(i + 1) % v.len()])).sum();
    if area < 0.0 {
        v.reverse();
    }
    v
}

fn is_convex(v: &[Vec2]) -> bool {
    let n = v.len();
    (0..n).all(|i| (v[(i + 1) % n] - v[i]).cross(v[(i + 2) % n] - v[(i + 1) % n]) >= 0.0)
}

/// The obstacles inflated by `radius`, as convex counter-clockwise parts. The upper bound
/// adds a margin of 1e-7·L so its path clears every obstacle instead of touching it.
fn parts(world: &World, radius: f64, bound: Bound) -> Vec<Vec<Vec2>> {
    let radius = if bound == Bound::Upper { radius + 1e-7 * world.diagonal().max(1.0) } else { radius };
    let mut out = Vec::new();
    for shape in &world.obstacles {
        match shape {
            Shape::Circle(c) => {
                let mut v = Vec::new();
                arc(&mut v, c.center, c.radius + radius, 0.0, 2.0 * PI, bound);
                v.pop(); // the closing point repeats the first
                if bound == Bound::Upper {
                    v.remove(0); // keep only the tangent polygon's corners
                }
                out.push(v);
            }
            Shape::Polygon(p) => {
                let v = ccw(p.vertices().to_vec());
                if is_convex(&v) {
                    out.push(inflate_convex(&v, radius, bound));
                } else {
                    // The triangles of a non-convex polygon must overlap with some area, or a
                    // segment could slide along an internal diagonal through the polygon.
                    let r = radius.max(1e-7 * world.diagonal().max(1.0));
                    for t in triangulate(&v) {
                        out.push(inflate_convex(&t, r, bound));
                    }
                }
            }
        }
    }
    out
}

#[derive(PartialEq)]
struct Entry(f64, usize);
impl Eq for Entry {}
impl PartialOrd for Entry {
    fn partial_cmp(&self, o: &Self) -> Option<Ordering> {
        Some(self.cmp(o))
    }
}
impl Ord for Entry {
    fn cmp(&self, o: &Self) -> Ordering {
        o.0.total_cmp(&self.0).then(o.1.cmp(&self.1))
    }
}

/// The shortest path from `start` to `goal` for a disc of `radius` among the world's
/// obstacles (at rest), inside the workspace; `None` when there is none.
pub fn shortest_path(world: &World, start: Vec2, goal: Vec2, radius: f64, bound: Bound) -> Option<ShortestPath> {
    if world.map.is_some() {
        return None; // the visibility graph is over shapes; trace a map into polygons first
    }
    let parts = parts(world, radius, bound);
    let scale = world.diagonal().max(1.0);
    let eps = 1e-9 * scale;
    let margin = if bound == Bound::Upper { radius + 1e-7 * scale } else { radius };
    let (lo, hi) = (world.lo + Vec2::new(margin, margin), world.hi - Vec2::new(margin, margin));
    let in_box = |p: Vec2| p.x >= lo.x - eps && p.x <= hi.x + eps && p.y >= lo.y - eps && p.y <= hi.y + eps;
    let boxes: Vec<(Vec2, Vec2)> = parts
        .iter()
        .map(|v| v.iter().fold((v[0], v[0]), |(a, b), &q| (Vec2::new(a.x.min(q.x), a.y.min(q.y)), Vec2::new(b.x.max(q.x), b.y.max(q.y)))))
        .collect();
    let blocked_point = |p: Vec2| parts.iter().any(|v| point_inside_convex(p, v, eps));
    if !in_box(start) || !in_box(goal) || blocked_point(start) || blocked_point(goal) {
        return None;
    }
    // Nodes: start, goal, then free part corners with (part, index in part).
    let mut nodes = vec![start, goal];
    let mut owner: Vec<Option<(usize, usize)>> = vec![None, None];
    for (pi, v) in parts.iter().enumerate() {
        for (k, &q) in v.iter().enumerate() {
            if in_box(q) && !parts.iter().enumerate().any(|(pj, w)| pj != pi && point_inside_convex(q, w, eps)) {
                nodes.push(q);
                owner.push(Some((pi, k)));
            }
        }
    }
    let visible = |a: Vec2, b: Vec2| {
        let (mn, mx) = (Vec2::new(a.x.min(b.x), a.y.min(b.y)), Vec2::new(a.x.max(b.x), a.y.max(b.y)));
        !parts.iter().zip(&boxes).any(|(v, (bl, bh))| !(bh.x < mn.x || bl.x > mx.x || bh.y < mn.y || bl.y > mx.y) && segment_crosses_convex(a, b, v, eps))
    };
    // Only segments tangent to the part at a corner can be on a shortest path.
    let tangent = |from: Vec2, node: usize| match owner[node] {
        None => true,
        Some((pi, k)) => {
            let v = &parts[pi];
            let w = v[k];
            let (a, b) = (v[(k + v.len() - 1) % v.len()], v[(k + 1) % v.len()]);
            let d = w - from;
            let (c1, c2) = (d.cross(a - w), d.cross(b - w));
            c1 * c2 >= -1e-12 * scale * scale
        }
    };
    lazy_dijkstra(&nodes, |u, w| tangent(nodes[w], u) && tangent(nodes[u], w) && visible(nodes[u], nodes[w]))
}

/// Dijkstra from node 0 to node 1 of a complete graph with Euclidean edge lengths whose
/// edges are checked (`edge_ok`, the expensive part) only when they would improve a distance.
fn lazy_dijkstra(nodes: &[Vec2], edge_ok: impl Fn(usize, usize) -> bool) -> Option<ShortestPath> {
    let n = nodes.len();
    let mut dist = vec![f64::INFINITY; n];
    let mut prev = vec![usize::MAX; n];
    let mut done = vec![false; n];
    let mut heap = BinaryHeap::new();
    dist[0] = 0.0;
    heap.push(Entry(0.0, 0));
    while let Some(Entry(d, u)) = heap.pop() {
        if done[u] {
            continue;
        }
        done[u] = true;
        if u == 1 {
            break;
        }
        let pu = nodes[u];
        for w in 0..n {
            if done[w] {
                continue;
            }
            let nd = d + pu.distance(nodes[w]);
            if nd >= dist[w] {
                continue;
            }
            if !edge_ok(u, w) {
                continue;
            }
            dist[w] = nd;
            prev[w] = u;
            heap.push(Entry(nd, w));
        }
    }
    if !dist[1].is_finite() {
        return None;
    }
    let mut points = vec![nodes[1]];
    let mut k = 1;
    while prev[k] != usize::MAX {
        k = prev[k];
        points.push(nodes[k]);
    }
    points.reverse();
    Some(ShortestPath { length: dist[1], points })
}
