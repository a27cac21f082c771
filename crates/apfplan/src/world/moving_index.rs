//! The moving obstacles binned for a window of time. Each one's box holds it at every time of
//! the window: its box at the window's middle grown by its greatest point speed times the
//! half-window, cut by the box of everywhere its motion can take it (an orbit's circle, a
//! trajectory's samples). A query whose times lie in the window then needs only the moving
//! obstacles of the cells it meets, as the static ones come from the spatial index. The pose
//! cache keeps one and builds the next when a query leaves the window; the window is as long
//! as the typical moving obstacle without a support (a linear motion) takes to cross about one
//! cell, so a planner stepping forward rebuilds it every few dozen steps — never when every
//! motion has a support (orbits, waypoints, trajectories: their boxes hold for all time).

use super::spatial_index::{cell_side, median};
use super::{Candidates, SpatialIndex, World};
use crate::geometry::Vec2;

/// Moving obstacles from which they are binned (fewer: every query loops over them).
pub const MIN_MOVING_INDEXED: usize = 64;

/// A grid of the moving obstacles valid for the times `[lo, hi]`.
#[derive(Clone, Debug)]
pub struct MovingIndex {
    lo: f64,
    hi: f64,
    grid: SpatialIndex,
    /// How many moving obstacles are binned.
    count: usize,
}

impl MovingIndex {
    /// The moving obstacles `moving` binned for a window that starts just before `t` (a tenth
    /// of it lies before: the swept test and the escapes look back a little).
    pub fn build(world: &World, moving: &[u32], t: f64) -> MovingIndex {
        let ids: Vec<usize> = moving.iter().map(|&i| i as usize).collect();
        // The cell the obstacles would get at rest sets the window: the median speed crosses
        // about one such cell in a window.
        let rest: Vec<(Vec2, Vec2)> = ids.iter().map(|&i| world.obstacles[i].aabb()).collect();
        let cell = cell_side(&rest, world.hi - world.lo);
        // Only the obstacles that nothing else bounds count: one whose motion has a support
        // (an orbit, waypoints, a trajectory) is held by it at every time, however fast.
        let speeds =
            ids.iter().filter_map(|&i| world.motion(i)).filter(|m| m.support().is_none()).map(|m| m.max_point_speed).filter(|&v| v > 0.0).collect::<Vec<_>>();
        let speed = median(speeds);
        let window = if speed > 0.0 && cell > 0.0 { cell / speed } else { f64::INFINITY };
        let (lo, hi) = if window.is_finite() { (t - 0.1 * window, t + 0.9 * window) } else { (f64::NEG_INFINITY, f64::INFINITY) };
        let (mid, half) = if window.is_finite() { (t + 0.4 * window, 0.5 * window) } else { (t, f64::INFINITY) };
        let boxes: Vec<(Vec2, Vec2)> = ids.iter().map(|&i| window_box(world, i, mid, half)).collect();
        MovingIndex { lo, hi, grid: SpatialIndex::of_boxes(&boxes, &ids), count: ids.len() }
    }

    /// Whether the window holds every time of `[t0, t1]`.
    #[inline]
    pub fn covers(&self, t0: f64, t1: f64) -> bool {
        t0 >= self.lo && t1 <= self.hi
    }

    /// The moving obstacles whose window box may meet the box `[lo, hi]`, increasing, into
    /// `out`; `None`: the cells met list about half the moving obstacles or more (a crowd
    /// around the query: sorting them out costs more than looping over all of them).
    #[inline]
    pub fn box_candidates<'a>(&self, lo: Vec2, hi: Vec2, out: &'a mut Candidates) -> Option<&'a [u32]> {
        if 2 * self.grid.box_incidences(lo, hi) > self.count {
            return None;
        }
        self.grid.box_candidates(lo, hi, out)
    }

    /// The grid (for the outward search of the nearest one).
    #[inline]
    pub fn grid(&self) -> &SpatialIndex {
        &self.grid
    }
}

/// A box holding obstacle `i` at every time within `half` of `mid`: its box at `mid` grown by
/// its greatest point speed times `half`, cut by its motion's support. Not finite when
/// nothing bounds it (the grid then lists it for every query).
fn window_box(world: &World, i: usize, mid: f64, half: f64) -> (Vec2, Vec2) {
    let inf = (Vec2::new(f64::NEG_INFINITY, f64::NEG_INFINITY), Vec2::new(f64::INFINITY, f64::INFINITY));
    let Some(m) = world.motion(i) else {
        return world.obstacles[i].aabb();
    };
    let pose = m.pose(mid);
    let grown = if pose.is_absent() {
        inf
    } else {
        let (a, b) = if pose.sin == 0.0 && pose.cos == 1.0 {
            let (a, b) = world.obstacles[i].aabb();
            (a + pose.translation, b + pose.translation)
        } else {
            let c = m.pivot + pose.translation;
            (c - Vec2::new(m.extent, m.extent), c + Vec2::new(m.extent, m.extent))
        };
        let g = if m.max_point_speed == 0.0 { 0.0 } else { m.max_point_speed * half };
        if g.is_finite() {
            (a - Vec2::new(g, g), b + Vec2::new(g, g))
        } else {
            inf
        }
    };
    match m.support() {
        Some((a, b)) => (Vec2::new(grown.0.x.max(a.x), grown.0.y.max(a.y)), Vec2::new(grown.1.x.min(b.x), grown.1.y.min(b.y))),
        None => grown,
    }
}
