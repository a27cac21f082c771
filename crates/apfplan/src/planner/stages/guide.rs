//! The global guide stage (`guided` planner): a global path from start to goal before the
//! step loop — among shapes, the tangent-graph path ([`tangent_path`], pruned candidates,
//! fast) kept a little off the obstacles where it can be (a quarter step, then a twentieth,
//! then none), and the complete visibility graph (tangent bound, strictly clear) when that
//! finds nothing in a world of at most [`GLOBAL_MAX_OBSTACLES`] obstacles; on a world with an occupancy-grid map, any-angle Lazy Theta*
//! ([`theta_star`]) on the lattice of half the map's resolution (the map's cell centres,
//! corners and edge midpoints), every line of sight exact for the disc, shortcut; grid A* at
//! half the resolution (shortcut under the exact swept test) where Theta* finds nothing (a
//! disc that fits between the lattice's points only, or the search's time bound spent) or
//! where the lattice would be coarser than half a map cell (a workspace far wider than its
//! map). `Unreachable` only with the
//! independent proof ([`provably_disconnected`]).

use crate::baselines::{grid_astar, shortcut, GridAstarParams, MAX_GRID_CELLS};
use crate::geometry::Vec2;
use crate::shortest_path::{provably_disconnected, shortest_path, tangent_path, theta_star, Bound, ThetaStarParams, GLOBAL_MAX_OBSTACLES};
use crate::world::World;

/// What the guide stage found.
#[derive(Clone, Debug, PartialEq)]
pub enum Guide {
    /// A collision-free global path.
    Path(Vec<Vec2>),
    /// Proven: no path exists (the independent connectivity check).
    Unreachable,
    /// No global path found, but none is proven impossible: the field plans alone.
    None,
}

/// The guide for a disc of `radius` from `start` to `goal`.
pub fn global_guide(world: &World, start: Vec2, goal: Vec2, radius: f64, step: f64) -> Guide {
    // Whether the proof already failed (a large world's is tried after the first search).
    let mut unproven = false;
    let found = match &world.map {
        None => {
            let large = world.obstacles.len() > GLOBAL_MAX_OBSTACLES;
            let mut found = None;
            for (k, margin) in [0.25 * step, 0.05 * step, 0.0].into_iter().enumerate() {
                if let Some(tp) = tangent_path(world, start, goal, radius + margin) {
                    found = Some(tp.points);
                    break;
                }
                // In a large world a search that finds nothing has run to its bounds (a
                // second of work at 10⁴ obstacles): an enclosed goal is proved first.
                if k == 0 && large {
                    if provably_disconnected(world, start, goal, radius) {
                        return Guide::Unreachable;
                    }
                    unproven = true;
                }
            }
            found.or_else(|| (!large).then(|| shortest_path(world, start, goal, radius, Bound::Upper)).flatten().map(|sp| sp.points))
        }
        Some(map) => {
            let cell = 0.5 * map.grid().resolution();
            // Theta* where its lattice keeps half the map's resolution (a workspace far wider
            // than its map coarsens the lattice past the map's cells: grid A* as before).
            let size = world.hi - world.lo;
            let fits = ((size.x / cell).floor() + 1.0) * ((size.y / cell).floor() + 1.0) <= MAX_GRID_CELLS as f64;
            fits.then(|| theta_star(world, start, goal, radius, ThetaStarParams { cell }))
                .flatten()
                .or_else(|| grid_astar(world, start, goal, radius, GridAstarParams { cell }).map(|p| shortcut(world, &p, radius)))
        }
    };
    match found {
        Some(points) => Guide::Path(points),
        None if !unproven && provably_disconnected(world, start, goal, radius) => Guide::Unreachable,
        None => Guide::None,
    }
}
