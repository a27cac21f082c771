//! The moving obstacles binned for a window of time. Each one's box holds it at every time of
//! the window: its box at the window's middle grown by its greatest point speed times the
//! half-window, cut by the box of everywhere its motion can take it (an orbit's circle, a
//! trajectory's samples) — or, for one translating along a single straight piece through the
//! whole window, the union of its boxes at the window's two ends. A query whose times lie in
//! the window then needs only the moving
//! obstacles of the cells it meets, as the static ones come from the spatial index. The pose
//! cache keeps one and builds the next when a query leaves the window; the window is as long
//! as the typical moving obstacle without a support (a linear motion) takes to cross about one
//! cell, so a planner stepping forward rebuilds it every few dozen steps — never when every
//! motion has a support (orbits, waypoints, trajectories: their boxes hold for all time).

use super::pose_cache::PlacePool;
use super::spatial_index::{cell_side, median};
use super::{Candidates, ItemBox, Pose, SpatialIndex, World};
use crate::geometry::Vec2;
use std::sync::{Arc, Mutex, OnceLock};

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
    /// The window of the moving obstacles `moving` that holds time `t`: window `k` covers
    /// `[k·S − W/10, k·S + 9W/10]` for the window length `W` ([`window_length`]) and the stride
    /// `S = 4W/5`, with `k = ⌊t/S⌋` (so `t` lies at least `W/10` inside it, and a query a little
    /// before `t` is covered too). Windows are a function of the world alone: the world keeps the
    /// ones built ([`WindowCache`]), so a second plan of the same world (a benchmark's repeats,
    /// a sweep's planners) bins nothing again.
    pub fn build(world: &World, moving: &[u32], t: f64) -> Arc<MovingIndex> {
        let cache = &world.windows.0;
        let w = *cache.window.get_or_init(|| window_length(world, moving));
        let stride = 0.8 * w;
        let k = if w.is_finite() { (t / stride).floor() } else { 0.0 };
        // A time too far out for an exact window number: built, not kept.
        let keep = k.is_finite() && k.abs() < 1e15 && cache.count.get().is_none_or(|&n| n == moving.len());
        if keep {
            cache.count.get_or_init(|| moving.len());
            if let Some((_, m)) = cache.lock().iter().find(|(key, _)| *key == k as i64) {
                return Arc::clone(m);
            }
        }
        let (lo, hi, mid, half) = if w.is_finite() {
            (k * stride - 0.1 * w, k * stride + 0.9 * w, k * stride + 0.4 * w, 0.5 * w)
        } else {
            (f64::NEG_INFINITY, f64::INFINITY, 0.0, f64::INFINITY)
        };
        let ids: Vec<usize> = moving.iter().map(|&i| i as usize).collect();
        let boxes: Vec<(Vec2, Vec2)> = ids.iter().map(|&i| window_box(world, i, mid, half)).collect();
        let mut grid = SpatialIndex::of_boxes(&boxes, &ids);
        // The outward search of the nearest one rules most entries out by their window box.
        grid.keep_item_boxes(&boxes, &ids);
        let m = Arc::new(MovingIndex { lo, hi, grid, count: ids.len() });
        if keep {
            let mut built = cache.lock();
            // Bounded: the oldest windows go first.
            while !built.is_empty() && (built.len() >= MAX_WINDOWS_KEPT || (built.len() + 1) * ids.len() > MAX_BINNED_KEPT) {
                built.remove(0);
            }
            built.push((k as i64, Arc::clone(&m)));
        }
        m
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

    /// Every entry of the grid cells meeting the box `[lo, hi]` with its window box (grown by
    /// twice the rounding margin, rounded outward to `f32`), by increasing obstacle, each once,
    /// into `out`; false when [`MovingIndex::box_candidates`] would say `None` for that box.
    pub(crate) fn box_entries(&self, lo: Vec2, hi: Vec2, out: &mut Vec<(u32, ItemBox)>) -> bool {
        if 2 * self.grid.box_incidences(lo, hi) > self.count {
            out.clear();
            return false;
        }
        self.grid.box_entries(lo, hi, out)
    }

    /// The grid (for the outward search of the nearest one).
    #[inline]
    pub fn grid(&self) -> &SpatialIndex {
        &self.grid
    }
}

/// The length of a window of `world`'s moving obstacles `moving`: as long as the median moving
/// obstacle without a support takes to cross one cell of the obstacles at rest (their grid's
/// cell); +∞ when every motion has a support (an orbit, waypoints, a trajectory: the support
/// holds it at every time, however fast) or nothing without one moves.
fn window_length(world: &World, moving: &[u32]) -> f64 {
    let rest: Vec<(Vec2, Vec2)> = moving.iter().map(|&i| world.obstacles[i as usize].aabb()).collect();
    let cell = cell_side(&rest, world.hi - world.lo);
    let speeds = moving
        .iter()
        .filter_map(|&i| world.motion(i as usize))
        .filter(|m| m.support().is_none())
        .map(|m| m.max_point_speed)
        .filter(|&v| v > 0.0)
        .collect::<Vec<_>>();
    let speed = median(speeds);
    if speed > 0.0 && cell > 0.0 {
        cell / speed
    } else {
        f64::INFINITY
    }
}

/// Windows kept per world, at most; and binned obstacles in them, summed, at most (each with
/// an entry of 20 bytes, its id and its window box, per cell it meets: about 60 bytes).
const MAX_WINDOWS_KEPT: usize = 64;
const MAX_BINNED_KEPT: usize = 1_000_000;

/// The windows of a world's moving obstacles built so far, its window length and its poses at
/// t = 0: derived from the obstacles and their motions alone, so equal for any two worlds. Not
/// shared by clones (a clone starts empty: a clone whose motions are then replaced, as the
/// benchmarks' spinning scene does, must not see the original's windows). Build a new world
/// rather than replacing the motions of one that was queried.
#[derive(Default)]
pub struct WindowCache(WindowCacheInner);

impl Clone for WindowCache {
    fn clone(&self) -> Self {
        WindowCache::default()
    }
}

#[derive(Default)]
struct WindowCacheInner {
    window: OnceLock<f64>,
    /// The number of moving obstacles the windows were built for.
    count: OnceLock<usize>,
    built: Mutex<Vec<(i64, Arc<MovingIndex>)>>,
    poses_at_zero: OnceLock<Arc<[(Pose, f64)]>>,
    spins: OnceLock<bool>,
    places: Arc<PlacePool>,
}

impl WindowCacheInner {
    fn lock(&self) -> std::sync::MutexGuard<'_, Vec<(i64, Arc<MovingIndex>)>> {
        // A panic while holding it leaves a valid list (pushes and removes only).
        self.built.lock().unwrap_or_else(std::sync::PoisonError::into_inner)
    }
}

impl WindowCache {
    /// The poses of every obstacle of `world` at t = 0 with the pose cache's stamps (computed
    /// once; every plan's pose cache starts from this copy without copying it).
    pub fn poses_at_zero(&self, world: &World) -> &Arc<[(Pose, f64)]> {
        self.0.poses_at_zero.get_or_init(|| {
            let mut out = Vec::new();
            world.poses_at(0.0, &mut out);
            super::pose_cache::stamped(&out, 0.0)
        })
    }

    /// The spare tables of the world's pose caches.
    pub(crate) fn places(&self) -> &Arc<PlacePool> {
        &self.0.places
    }

    /// Whether some obstacle of `world` spins (computed once).
    pub fn spins(&self, world: &World) -> bool {
        *self.0.spins.get_or_init(|| world.motions.iter().flatten().any(|m| m.angular_velocity != 0.0))
    }
}

impl PartialEq for WindowCache {
    fn eq(&self, _: &Self) -> bool {
        true
    }
}

impl std::fmt::Debug for WindowCache {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "WindowCache({} windows)", self.0.lock().len())
    }
}

/// The box of obstacle `i` over the window `[t0, t1]` when it translates along one straight
/// piece through the whole window without turning (a linear motion between two bounces, a
/// waypoint path's segment, a trajectory between two samples): the union of its boxes at the two ends, which holds it at
/// every time between (each coordinate moves linearly) and is tighter than a box grown by the
/// speed in every direction (by about half, for random headings); `None` otherwise.
fn straight_window_box(world: &World, i: usize, m: &super::ObstacleMotion, t0: f64, t1: f64) -> Option<(Vec2, Vec2)> {
    if m.angular_velocity != 0.0 || !(t0.is_finite() && t1.is_finite()) {
        return None;
    }
    let (_, hi, v) = m.straight_piece(t0)?;
    let p0 = m.pose(t0);
    if hi < t1 || p0.is_absent() || p0.sin != 0.0 || p0.cos != 1.0 {
        return None;
    }
    // The translation at t1 along the piece (the motion model's own differs by rounding, far
    // below the index's margin).
    let (s0, s1) = (p0.translation, p0.translation + v * (t1 - t0));
    let (a, b) = world.obstacles[i].aabb();
    let (a0, a1, b0, b1) = (a + s0, a + s1, b + s0, b + s1);
    Some((Vec2::new(a0.x.min(a1.x), a0.y.min(a1.y)), Vec2::new(b0.x.max(b1.x), b0.y.max(b1.y))))
}

/// A box holding obstacle `i` at every time within `half` of `mid`: its box at `mid` grown by
/// its greatest point speed times `half`, cut by its motion's support. Not finite when
/// nothing bounds it (the grid then lists it for every query).
fn window_box(world: &World, i: usize, mid: f64, half: f64) -> (Vec2, Vec2) {
    let inf = (Vec2::new(f64::NEG_INFINITY, f64::NEG_INFINITY), Vec2::new(f64::INFINITY, f64::INFINITY));
    let Some(m) = world.motion(i) else {
        return world.obstacles[i].aabb();
    };
    if let Some(b) = straight_window_box(world, i, m, mid - half, mid + half) {
        return b;
    }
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
