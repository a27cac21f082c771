//! An independent proof that a disc cannot get from one point to another: the check behind
//! every `unreachable` status.
//!
//! Only the obstacles at rest count (removing the moving ones only enlarges the free space,
//! so a disconnection without them holds with them). The free space is over-approximated, so
//! "disconnected" is a proof and "connected" is not:
//! - shape worlds: the visibility graph with the inflated shapes' arcs replaced by chords
//!   ([`Bound::Lower`]: each inflated shape shrinks, the free space grows); no path in it ⇒ no
//!   path at all;
//! - worlds with an occupancy-grid map: an 8-connected flood fill over a lattice of spacing h
//!   (at most half a cell and at most the robot radius)
//!   whose node v counts as possibly free when clearance(v) + h/√2 > 0 (every point of the
//!   h × h square about v is within h/√2 of v, and the clearance is 1-Lipschitz), so the
//!   possibly-free squares cover the free space; a free path crosses only such squares.

use super::{shortest_path, Bound};
use crate::geometry::Vec2;
use crate::world::World;

/// Lattice nodes of the flood fill at most (the spacing grows to fit).
const MAX_NODES: f64 = 4.0e6;

/// Whether it is proven that a disc of radius `r` cannot move from `a` to `b` among the
/// world's static obstacles inside the workspace.
pub fn provably_disconnected(world: &World, a: Vec2, b: Vec2, r: f64) -> bool {
    let statics = world.statics();
    if statics.map.is_none() {
        return shortest_path(&statics, a, b, r, Bound::Lower).is_none();
    }
    flood_fill_disconnected(&statics, a, b, r)
}

fn flood_fill_disconnected(world: &World, a: Vec2, b: Vec2, r: f64) -> bool {
    let size = world.hi - world.lo;
    if !(size.x > 0.0 && size.y > 0.0) {
        return false;
    }
    // A spacing of at most the robot radius: a node on or inside an occupied cell (distance
    // 0) is then blocked, so a wall one cell thick separates.
    let res = world.map.as_ref().map_or(f64::INFINITY, |m| m.grid().resolution());
    let mut h = (0.5 * res).min(r.max(0.1 * res));
    h = h.max((size.x * size.y / MAX_NODES).sqrt());
    let (nx, ny) = ((size.x / h).ceil() as usize + 1, (size.y / h).ceil() as usize + 1);
    let slack = h * std::f64::consts::FRAC_1_SQRT_2;
    let node = |q: Vec2| (((q.x - world.lo.x) / h).round() as usize).min(nx - 1) + nx * (((q.y - world.lo.y) / h).round() as usize).min(ny - 1);
    let free = |i: usize, j: usize| {
        let q = world.lo + Vec2::new(i as f64 * h, j as f64 * h);
        let bounds = world.wall_distances(q).iter().map(|w| w.0 - r).fold(f64::INFINITY, f64::min);
        world.clearance(q, r).0.min(bounds) + slack > 0.0
    };
    let (start, goal) = (node(a), node(b));
    let mut seen = vec![false; nx * ny];
    let mut stack = vec![start];
    seen[start] = true;
    while let Some(k) = stack.pop() {
        if k == goal {
            return false;
        }
        let (i, j) = ((k % nx) as i64, (k / nx) as i64);
        for (di, dj) in [(-1, -1), (0, -1), (1, -1), (-1, 0), (1, 0), (-1, 1), (0, 1), (1, 1)] {
            let (u, v) = (i + di, j + dj);
            if u < 0 || v < 0 || u >= nx as i64 || v >= ny as i64 {
                continue;
            }
            let n = u as usize + nx * v as usize;
            if !seen[n] {
                seen[n] = true;
                if free(u as usize, v as usize) {
                    stack.push(n);
                }
            }
        }
    }
    true
}
