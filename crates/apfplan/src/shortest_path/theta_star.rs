//! Lazy Theta* (Nash, Koenig & Tovey 2010): any-angle search for a disc robot on a lattice
//! over the workspace — the global path of the `guided` planner on maps.
//!
//! The vertices are the lattice points `lo + (i, j)·cell` (on a map with its extent as the
//! workspace and a cell of half the resolution: the map's cell corners, edge midpoints and
//! centres, so one-cell corridors keep a vertex on their centre line). A vertex is free when
//! the disc fits there (exact clearance of the obstacles at rest, the map and the workspace
//! bounds); each is evaluated lazily, when the search first touches it. A vertex's parent is
//! any earlier vertex it sees, not only a neighbour: when a vertex is generated it takes its
//! neighbour's parent, assuming line of sight, and the sight line is checked once, when the
//! vertex is expanded (falling back to the best expanded neighbour it sees). Every line of
//! sight and every neighbour move is exact for the disc — a segment shorter than the
//! clearance at one of its ends is clear (the clearance is 1-Lipschitz), any other segment
//! goes through [`World::segment_is_clear`] — so the path is collision-free for the radius.
//! The result is shortcut ([`crate::baselines::shortcut`]), never longer than the search's.
//!
//! Memory: 21 bytes a vertex, at most [`MAX_GRID_CELLS`] vertices (the cell is coarsened on
//! a workspace too large for it, as in grid A*). Time: the exact line-of-sight tests, whose cost grows with the line's length, are
//! bounded by their total length, [`MAX_SIGHT_LENGTH`] lattice spacings (long lines through a
//! wide open workspace around a small map are each expensive); past it the search gives up
//! (`None`, and the guide stage falls back to grid A*).

use crate::baselines::{shortcut, Node, MAX_GRID_CELLS};
use crate::geometry::Vec2;
use crate::world::World;
use std::collections::BinaryHeap;

/// The most total length, in lattice spacings, of the exact line-of-sight tests (those that
/// the clearance at an end does not settle) a search makes before it gives up.
pub const MAX_SIGHT_LENGTH: f64 = (1u64 << 24) as f64;

/// Theta* parameters.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ThetaStarParams {
    /// Lattice spacing; 0 picks the workspace diagonal / 400. Coarsened to keep the lattice
    /// within [`MAX_GRID_CELLS`] points.
    pub cell: f64,
}

/// The search state: lattice vertices `0..n`, then the start (`n`) and the goal (`n + 1`).
struct Search<'a> {
    world: &'a World,
    radius: f64,
    cell: f64,
    nx: usize,
    ny: usize,
    start: Vec2,
    goal: Vec2,
    /// Clearance of each vertex (NaN: not evaluated yet).
    clearance: Vec<f64>,
    g: Vec<f64>,
    parent: Vec<u32>,
    closed: Vec<bool>,
    /// The lattice vertices that see the start / the goal.
    start_set: Vec<u32>,
    goal_set: Vec<u32>,
    /// Length (lattice spacings) of exact line-of-sight tests left; at 0 the search gives up.
    tests_left: f64,
}

impl Search<'_> {
    fn n(&self) -> u32 {
        (self.nx * self.ny) as u32
    }

    fn pos(&self, k: u32) -> Vec2 {
        let n = self.n();
        if k == n {
            self.start
        } else if k == n + 1 {
            self.goal
        } else {
            let k = k as usize;
            self.world.lo + Vec2::new((k % self.nx) as f64, (k / self.nx) as f64) * self.cell
        }
    }

    /// Exact clearance of the disc at vertex `k`: obstacles at rest, the map, the bounds.
    fn clear_at(&mut self, k: u32) -> f64 {
        let c = self.clearance[k as usize];
        if !c.is_nan() {
            return c;
        }
        let p = self.pos(k);
        let (lo, hi) = (self.world.lo, self.world.hi);
        let bounds = (p.x - lo.x).min(hi.x - p.x).min(p.y - lo.y).min(hi.y - p.y) - self.radius;
        let c = self.world.clearance(p, self.radius).0.min(bounds);
        // NaN (a NaN position) would be re-evaluated forever: blocked instead.
        let c = if c.is_nan() { f64::NEG_INFINITY } else { c };
        self.clearance[k as usize] = c;
        c
    }

    /// Whether the disc moves from vertex `a` to vertex `b` in a straight line without
    /// touching anything at rest (exact).
    fn sees(&mut self, a: u32, b: u32) -> bool {
        if a == b {
            return true;
        }
        let (pa, pb) = (self.pos(a), self.pos(b));
        let d = pa.distance(pb) + 1e-9 * self.cell;
        // Within the clearance of an end the whole segment is clear (1-Lipschitz).
        if self.clear_at(a) > d || self.clear_at(b) > d {
            return true;
        }
        if self.tests_left <= 0.0 {
            return false;
        }
        self.tests_left -= 1.0 + d / self.cell;
        self.world.segment_is_clear(pa, pb, self.radius)
    }

    /// The free lattice vertices within two spacings of `p` that it sees.
    fn attach(&mut self, p: Vec2) -> Vec<u32> {
        let (x0, y0) = (((p.x - self.world.lo.x) / self.cell).round(), ((p.y - self.world.lo.y) / self.cell).round());
        let mut out = Vec::new();
        if !(x0.is_finite() && y0.is_finite()) {
            return out;
        }
        let (x0, y0) = (x0 as isize, y0 as isize);
        let own = if p == self.start { self.n() } else { self.n() + 1 };
        for dy in -2..=2 {
            for dx in -2..=2 {
                if let Some(k) = self.vertex(x0 + dx, y0 + dy) {
                    if self.clear_at(k) > 0.0 && self.sees(own, k) {
                        out.push(k);
                    }
                }
            }
        }
        out
    }

    /// The lattice vertex at column `x`, row `y`, if inside the lattice.
    #[inline]
    fn vertex(&self, x: isize, y: isize) -> Option<u32> {
        (x >= 0 && y >= 0 && x < self.nx as isize && y < self.ny as isize).then(|| (y as usize * self.nx + x as usize) as u32)
    }

    /// The vertices one move from `u` that it sees: the free lattice neighbours, and the
    /// start or the goal where `u` is attached to them.
    fn neighbours(&mut self, u: u32, out: &mut Vec<u32>) {
        out.clear();
        let n = self.n();
        if u == n {
            out.extend_from_slice(&self.start_set);
            return;
        }
        if u == n + 1 {
            out.extend_from_slice(&self.goal_set);
            return;
        }
        let (ux, uy) = ((u as usize % self.nx) as isize, (u as usize / self.nx) as isize);
        for (dx, dy) in [(-1, 0), (1, 0), (0, -1), (0, 1), (-1, -1), (-1, 1), (1, -1), (1, 1)] {
            if let Some(v) = self.vertex(ux + dx, uy + dy) {
                if self.clear_at(v) > 0.0 && self.sees(u, v) {
                    out.push(v);
                }
            }
        }
        if self.start_set.contains(&u) {
            out.push(n);
        }
        if self.goal_set.contains(&u) {
            out.push(n + 1);
        }
    }

    /// Lazy Theta*'s check at expansion: when `s` does not see its parent, the best expanded
    /// neighbour it sees becomes its parent.
    fn set_vertex(&mut self, s: u32, scratch: &mut Vec<u32>) {
        let p = self.parent[s as usize];
        if self.sees(p, s) {
            return;
        }
        self.neighbours(s, scratch);
        let ps = self.pos(s);
        let mut best = (f64::INFINITY, u32::MAX);
        for &v in scratch.iter() {
            if self.closed[v as usize] {
                let c = self.g[v as usize] + self.pos(v).distance(ps);
                if c < best.0 {
                    best = (c, v);
                }
            }
        }
        // The neighbour that generated `s` is expanded and sees it, so `best` is set.
        self.g[s as usize] = best.0;
        self.parent[s as usize] = best.1;
    }
}

/// An any-angle path from `start` to `goal` for a disc of `radius` (obstacles at rest), the
/// start and goal joined to the lattice vertices near them that they see, or `None` when the
/// lattice holds none (which proves nothing: see
/// [`crate::shortest_path::provably_disconnected`]).
pub fn theta_star(world: &World, start: Vec2, goal: Vec2, radius: f64, params: ThetaStarParams) -> Option<Vec<Vec2>> {
    if world.segment_is_clear(start, goal, radius) {
        return Some(if start == goal { vec![start] } else { vec![start, goal] });
    }
    let mut cell = if params.cell > 0.0 { params.cell } else { world.diagonal() / 400.0 };
    let size = world.hi - world.lo;
    if !(cell.is_finite() && cell > 0.0 && size.x.is_finite() && size.y.is_finite()) {
        return None;
    }
    // Bounded memory: at most MAX_GRID_CELLS lattice points (and two more).
    let count = |cell: f64| ((size.x / cell).floor() + 1.0) * ((size.y / cell).floor() + 1.0);
    let least = (size.x * size.y / MAX_GRID_CELLS as f64).sqrt();
    if cell < least {
        cell = least;
    }
    while count(cell) > MAX_GRID_CELLS as f64 {
        cell *= 1.001;
    }
    let (nx, ny) = ((size.x / cell).floor() as usize + 1, (size.y / cell).floor() as usize + 1);
    let m = nx * ny + 2;
    let mut s = Search {
        world,
        radius,
        cell,
        nx,
        ny,
        start,
        goal,
        clearance: vec![f64::NAN; m],
        g: vec![f64::INFINITY; m],
        parent: vec![u32::MAX; m],
        closed: vec![false; m],
        start_set: Vec::new(),
        goal_set: Vec::new(),
        tests_left: MAX_SIGHT_LENGTH,
    };
    let (sn, gn) = (s.n(), s.n() + 1);
    for k in [sn, gn] {
        s.clear_at(k);
    }
    s.start_set = s.attach(start);
    s.goal_set = s.attach(goal);
    if s.start_set.is_empty() || s.goal_set.is_empty() {
        return None;
    }
    let h = |p: Vec2| p.distance(goal);
    let mut heap = BinaryHeap::new();
    s.g[sn as usize] = 0.0;
    s.parent[sn as usize] = sn;
    s.closed[sn as usize] = true;
    for &v in &s.start_set.clone() {
        let pv = s.pos(v);
        let c = start.distance(pv);
        if c < s.g[v as usize] {
            s.g[v as usize] = c;
            s.parent[v as usize] = sn;
            heap.push(Node(c + h(pv), v));
        }
    }
    let (mut nbrs, mut scratch) = (Vec::with_capacity(10), Vec::with_capacity(10));
    let mut found = false;
    while let Some(Node(_, u)) = heap.pop() {
        if s.closed[u as usize] {
            continue;
        }
        s.set_vertex(u, &mut scratch);
        if s.tests_left <= 0.0 {
            return None;
        }
        s.closed[u as usize] = true;
        if u == gn {
            found = true;
            break;
        }
        s.neighbours(u, &mut nbrs);
        let p = s.parent[u as usize];
        let (gp, pp) = (s.g[p as usize], s.pos(p));
        for &v in &nbrs {
            if s.closed[v as usize] {
                continue;
            }
            let pv = s.pos(v);
            let c = gp + pp.distance(pv);
            if c < s.g[v as usize] {
                s.g[v as usize] = c;
                s.parent[v as usize] = p;
                heap.push(Node(c + h(pv), v));
            }
        }
    }
    if !found {
        return None;
    }
    let mut path = vec![goal];
    let mut k = gn;
    while k != sn {
        k = s.parent[k as usize];
        path.push(s.pos(k));
    }
    path.reverse();
    path.dedup();
    Some(shortcut(world, &path, radius))
}
