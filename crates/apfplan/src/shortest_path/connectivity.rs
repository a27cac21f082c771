//! An independent proof that a disc cannot get from one point to another: the check behind
//! every `unreachable` status.
//!
//! Only the obstacles at rest count (removing the moving ones only enlarges the free space,
//! so a disconnection without them holds with them). The free space is over-approximated, so
//! "disconnected" is a proof and "connected" is not:
//! - shape worlds: the visibility graph with the inflated shapes' arcs replaced by chords
//!   ([`Bound::Lower`]: each inflated shape shrinks, the free space grows); no path in it ⇒ no
//!   path at all; in a world of more than [`GLOBAL_MAX_OBSTACLES`] obstacles (whose graph
//!   would take minutes: 13 s at 1,000 circles), the same graph over the obstacles nearest
//!   the goal, then the start ([`LOCAL_PROOF_SIZES`] of them): a subset's disconnection
//!   holds with every obstacle, so this proves a goal or start enclosed by obstacles among
//!   the 128 nearest it, and nothing else (a wider enclosure is not proven: `unreachable`
//!   becomes `local_minimum` or another honest status there);
//! - worlds with an occupancy-grid map: an 8-connected flood fill over a lattice of spacing h
//!   (at most half a cell and at most the robot radius)
//!   whose node v counts as possibly free when clearance(v) + h/√2 > 0 (every point of the
//!   h × h square about v is within h/√2 of v, and the clearance is 1-Lipschitz), so the
//!   possibly-free squares cover the free space; a free path crosses only such squares.

use super::{shortest_path, Bound, GLOBAL_MAX_OBSTACLES};
use crate::geometry::Vec2;
use crate::world::World;

/// How many of the obstacles nearest the goal (then the start) the local proofs of a large
/// world take, in turn.
pub const LOCAL_PROOF_SIZES: [usize; 2] = [32, 128];

/// Lattice nodes of the flood fill at most (the spacing grows to fit).
const MAX_NODES: f64 = 4.0e6;

/// Whether it is proven that a disc of radius `r` cannot move from `a` to `b` among the
/// world's static obstacles inside the workspace.
pub fn provably_disconnected(world: &World, a: Vec2, b: Vec2, r: f64) -> bool {
    if world.map.is_none() && world.obstacles.len() > GLOBAL_MAX_OBSTACLES {
        return locally_disconnected(world, a, b, r);
    }
    let statics = world.statics();
    if statics.map.is_none() {
        return shortest_path(&statics, a, b, r, Bound::Lower).is_none();
    }
    flood_fill_disconnected(&statics, a, b, r)
}

/// The proofs over the static obstacles nearest `b`, then `a` (by their distance's lower
/// bound, ties to the lower index), [`LOCAL_PROOF_SIZES`] of them in turn.
fn locally_disconnected(world: &World, a: Vec2, b: Vec2, r: f64) -> bool {
    let statics: Vec<usize> = (0..world.obstacles.len()).filter(|&i| world.motion(i).is_none()).collect();
    [b, a].into_iter().any(|c| {
        let mut near: Vec<(f64, usize)> = statics.iter().map(|&i| (world.obstacles[i].distance_lower_bound(c), i)).collect();
        let by = |x: &(f64, usize), y: &(f64, usize)| x.0.total_cmp(&y.0).then(x.1.cmp(&y.1));
        LOCAL_PROOF_SIZES.into_iter().any(|k| {
            if k < near.len() {
                near.select_nth_unstable_by(k, by);
            }
            let mut ids: Vec<usize> = near.iter().take(k).map(|&(_, i)| i).collect();
            ids.sort_unstable();
            let subset = World::new(world.lo, world.hi, world.walls, ids.iter().map(|&i| world.obstacles[i].clone()).collect());
            shortest_path(&subset, a, b, r, Bound::Lower).is_none()
        })
    })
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
