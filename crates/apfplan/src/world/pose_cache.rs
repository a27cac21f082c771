//! Poses of the moving obstacles, computed lazily: a pose is evaluated only for an obstacle
//! that a query cannot rule out from its last known pose. Between evaluations every material
//! point of an obstacle moves at most `max_point_speed · Δt`, so a stale pose with that slack
//! still gives a valid lower bound of the distance.

use super::{Candidates, ItemBox, MovingIndex, ObstacleMotion, Pose, SpatialIndex, World, MIN_MOVING_INDEXED};
use crate::geometry::Vec2;
use std::sync::{Arc, Mutex};

/// Per-obstacle poses with the time each was evaluated at (empty for a static world), and
/// for obstacles translating on a straight piece, that piece: within it a pose is the cached
/// one moved by velocity × elapsed time (no reflection arithmetic per step).
///
/// A cache starts from the poses at its start time (`base`, shared: at t = +0 the world's own
/// copy, so a plan in a world of 10⁴ moving obstacles does not copy 10⁴ poses to start); an
/// obstacle gets a slot of its own (`place`) when its pose is first evaluated again, so the
/// cost of a cache is that of the obstacles its queries evaluate.
#[derive(Clone, Debug, Default)]
pub struct PoseCache {
    /// Each obstacle's pose at the start time and its stamp ([`stamp`]).
    base: Arc<[(Pose, f64)]>,
    /// Per obstacle: 0 while its pose is the base's, else 1 + its slot; empty when `dense`.
    /// Taken from the world's pool of them and given back, cleared, when the cache is dropped:
    /// a plan among 10⁴ moving obstacles does not zero 40 KB to start.
    place: Vec<u32>,
    /// Per slot (not `dense`): its obstacle (the entries of `place` to clear).
    owners: Vec<u32>,
    /// Where `place` goes back to.
    pool: Option<Arc<PlacePool>>,
    /// Every obstacle has its slot from the start, slot `i` for obstacle `i` (a world of fewer
    /// than [`DENSE_MAX`] obstacles: no indirection in the queries' loops).
    dense: bool,
    /// The slots: each obstacle's pose as last evaluated and the time it was evaluated at,
    /// side by side ([`PoseCache::stale_of`] reads both for every moving candidate at every step:
    /// one cache line).
    slots: Vec<(Pose, f64)>,
    /// [`PoseCache::all_exact`]'s answer (the poses alone, as the escapes take them).
    exact: Vec<Pose>,
    /// Per slot: the straight piece through its pose, if any.
    pieces: Vec<Option<Piece>>,
    /// Per slot, when an obstacle of the world spins (`turning`; empty otherwise): the rotation
    /// over the last time difference |Δt| as `(|Δt|, cos ωΔt, sin ωΔt)`, and how many poses
    /// were rotated incrementally since the last exact one (a robot steps at a constant Δt, so
    /// one `sin_cos` serves every step; an exact angle every [`EXACT_EVERY`] poses bounds the
    /// rounding drift).
    turns: Vec<(f64, f64, f64, u32)>,
    turning: bool,
    /// The moving obstacles binned for a window of time (built when a query needs it, for
    /// worlds of [`MIN_MOVING_INDEXED`] moving obstacles or more).
    movers: Option<Arc<MovingIndex>>,
    /// Windows built and queries asked of them: a caller jumping about in time (a window
    /// per query or two) is given the plain list instead.
    windows: u32,
    window_queries: u32,
    /// Never bin the moving obstacles (the tests' oracle: the plain loop).
    unbinned: bool,
    /// The moving obstacles of the window near the last queries (boxed: only worlds that bin
    /// moving obstacles make one, and a larger cache costs every plan its copies).
    near: Option<Box<NearList>>,
    /// The last angles' sines and cosines: the orbits (and spins) of one angular speed share
    /// the angle ω·t at a step's time, so one `sin_cos` serves all of them.
    sin_cos: SinCosMemo,
    sin_cos_within: SinCosMemo,
}

/// `f64::sin_cos` of the last two arguments (matched bit for bit: the same values).
#[derive(Clone, Copy, Debug)]
struct SinCosMemo {
    x: [u64; 2],
    sc: [(f64, f64); 2],
    next: usize,
}

impl Default for SinCosMemo {
    fn default() -> Self {
        // A NaN argument's entry holds NaNs, what `sin_cos` gives for it.
        SinCosMemo { x: [f64::NAN.to_bits(); 2], sc: [(f64::NAN, f64::NAN); 2], next: 0 }
    }
}

impl SinCosMemo {
    #[inline]
    fn sin_cos(&mut self, x: f64) -> (f64, f64) {
        let bits = x.to_bits();
        if self.x[0] == bits {
            return self.sc[0];
        }
        if self.x[1] == bits {
            return self.sc[1];
        }
        let sc = x.sin_cos();
        (self.x[self.next], self.sc[self.next]) = (bits, sc);
        self.next ^= 1;
        sc
    }
}

impl Drop for PoseCache {
    fn drop(&mut self) {
        if let Some(pool) = self.pool.take() {
            let mut place = std::mem::take(&mut self.place);
            for &i in &self.owners {
                place[i as usize] = 0;
            }
            pool.give(place);
        }
    }
}

/// A world's spare `place` tables of its pose caches, all zero: at most [`PLACES_KEPT`] (a
/// plan takes one and gives it back; plans in parallel beyond that make their own).
#[derive(Debug, Default)]
pub struct PlacePool(Mutex<Vec<Vec<u32>>>);

const PLACES_KEPT: usize = 2;

impl PlacePool {
    fn lock(&self) -> std::sync::MutexGuard<'_, Vec<Vec<u32>>> {
        // A panic while holding it leaves a valid list (pushes and pops only).
        self.0.lock().unwrap_or_else(std::sync::PoisonError::into_inner)
    }

    /// A table of `n` zeros.
    fn take(&self, n: usize) -> Vec<u32> {
        let kept = self.lock().pop();
        match kept {
            Some(v) if v.len() == n => v,
            _ => vec![0; n],
        }
    }

    fn give(&self, place: Vec<u32>) {
        let mut kept = self.lock();
        if kept.len() < PLACES_KEPT {
            kept.push(place);
        }
    }
}

/// A neighbour list, as molecular dynamics keeps a Verlet list: the moving obstacles of the
/// window grid's cells that meet a box (`bounds`, grown by the grid's margin) larger than the
/// query that built it, with their window boxes, by increasing obstacle (so every moving
/// obstacle not listed lies outside `bounds` at every time of the window). A later query of
/// the same window whose box lies inside `bounds` takes its candidates from the list (a linear
/// filter of a few dozen boxes) instead of gathering and sorting the window grid's cells — a
/// robot stepping forward rebuilds it every few steps.
#[derive(Clone, Debug)]
pub struct NearList {
    pub(crate) entries: Vec<(u32, ItemBox)>,
    /// The box the list is complete for; `None`: no list (none built for this window yet).
    pub(crate) bounds: Option<(Vec2, Vec2)>,
    /// The largest query box side seen (the field's box and the swept test's smaller one share
    /// a list).
    side: f64,
    /// How far `bounds` reaches beyond the query box that builds it, in `side`s: 2 at first
    /// (fewer instructions a plan than ½, 1 or 3 among 10⁴ movers at one per 400 unit² and an
    /// influence of 10: docs/performance.md), halved while a list would have
    /// more than [`NEAR_MAX`] entries or its box would meet a crowd (a denser world), down to
    /// 1/8.
    reach: f64,
    /// No list for this window: even the smallest would meet a crowd, or its box is not finite.
    off: bool,
    /// The last query's box and its entries (those of the list whose box meets it).
    last_box: Option<(Vec2, Vec2)>,
    last: Vec<(u32, ItemBox)>,
}

/// Entries of a neighbour list above which its reach is halved.
const NEAR_MAX: usize = 128;

impl Default for NearList {
    fn default() -> Self {
        NearList { entries: Vec::new(), bounds: None, side: 0.0, reach: 2.0, off: false, last_box: None, last: Vec::new() }
    }
}

/// Whether the box `outer` holds the box `[lo, hi]`.
#[inline]
fn holds_box(outer: Option<(Vec2, Vec2)>, lo: Vec2, hi: Vec2) -> bool {
    outer.is_some_and(|(a, b)| a.x <= lo.x && a.y <= lo.y && b.x >= hi.x && b.y >= hi.y)
}

impl NearList {
    fn holds(&self, lo: Vec2, hi: Vec2) -> bool {
        holds_box(self.bounds, lo, hi)
    }

    /// The candidates of the box `[lo, hi]` from the list (rebuilt around it if it does not
    /// hold it); `m.box_candidates` when no list can be built.
    fn candidates<'a>(&mut self, m: &MovingIndex, lo: Vec2, hi: Vec2, out: &'a mut Candidates) -> Option<&'a [u32]> {
        if !self.holds(lo, hi) {
            let side = (hi.x - lo.x).max(hi.y - lo.y);
            if side.is_finite() {
                self.side = self.side.max(side);
            }
            loop {
                let g = Vec2::new(self.reach * self.side, self.reach * self.side);
                let (a, b) = (lo - g, hi + g);
                let finite = a.x.is_finite() && a.y.is_finite() && b.x.is_finite() && b.y.is_finite();
                // A box the grid calls a crowd (or too large) is tried smaller, as is a list
                // longer than NEAR_MAX; at the least reach, a crowd turns the list off.
                self.last_box = None;
                let built = !self.off && finite && m.box_entries(a, b, &mut self.entries);
                if built && (self.entries.len() <= NEAR_MAX || self.reach <= 0.125) {
                    self.bounds = Some((a, b));
                    break;
                }
                if !finite || self.off || (!built && self.reach <= 0.125) {
                    self.off = true;
                    self.bounds = None;
                    return m.box_candidates(lo, hi, out);
                }
                self.reach *= 0.5;
            }
        }
        let meets = |b: &ItemBox| b[0] as f64 <= hi.x && b[1] as f64 <= hi.y && b[2] as f64 >= lo.x && b[3] as f64 >= lo.y;
        if holds_box(self.last_box, lo, hi) {
            // A box inside the last query's (the swept test's after the field's at the same
            // point): its candidates are among that query's.
            return Some(out.set_sorted(self.last.iter().filter(|e| meets(&e.1)).map(|e| e.0)));
        }
        self.last.clear();
        self.last.extend(self.entries.iter().filter(|e| meets(&e.1)));
        self.last_box = Some((lo, hi));
        Some(out.set_sorted(self.last.iter().map(|e| e.0)))
    }
}

/// A straight piece: `(t_lo, t_hi, velocity, time of the base pose, base translation)`.
type Piece = (f64, f64, Vec2, f64, Vec2);

/// The stamp of a pose evaluated at `t`: `t`, or NaN for an absent obstacle — it may appear
/// at any later time anywhere, so its cached pose bounds nothing and is evaluated again at
/// every query (absent obstacles are rare: recorded trajectories outside their samples). This
/// keeps the check for absence out of [`PoseCache::stale_of`], which runs for every moving
/// obstacle at every step.
#[inline]
fn stamp(pose: &Pose, t: f64) -> f64 {
    if pose.is_absent() {
        f64::NAN
    } else {
        t
    }
}

/// `poses` at time `t` with their stamps (a cache's base).
pub(crate) fn stamped(poses: &[Pose], t: f64) -> Arc<[(Pose, f64)]> {
    poses.iter().map(|pose| (*pose, stamp(pose, t))).collect()
}

/// Obstacles from which a cache gives slots only to the obstacles its queries evaluate.
const DENSE_MAX: usize = 2048;

/// Incremental rotations between two exact ones.
const EXACT_EVERY: u32 = 32;

impl PoseCache {
    /// Poses at time `t` for every obstacle, all exact.
    pub fn at(world: &World, t: f64) -> Self {
        let mut c = PoseCache::default();
        if world.is_dynamic() {
            // At t = +0 (every plan's start) the world's own copy of its poses, shared.
            let at_zero = if t.to_bits() == 0 { Some(world.windows.poses_at_zero(world)).filter(|p| p.len() == world.obstacles.len()) } else { None };
            c.base = match at_zero {
                Some(p) => Arc::clone(p),
                None => {
                    world.poses_at(t, &mut c.exact);
                    stamped(&c.exact, t)
                }
            };
            // Only a world with a spinning obstacle turns poses.
            c.turning = world.windows.spins(world);
            let n = c.base.len();
            c.dense = n < DENSE_MAX;
            if c.dense {
                c.slots = c.base.to_vec();
                c.pieces = vec![None; n];
                if c.turning {
                    c.turns = vec![(f64::NAN, 1.0, 0.0, EXACT_EVERY); n];
                }
            } else {
                let pool = world.windows.places();
                c.place = pool.take(n);
                c.pool = Some(Arc::clone(pool));
            }
        }
        c
    }

    /// Obstacle `i`'s slot, if it has one (every obstacle has one in a dense cache).
    #[inline(always)]
    fn slot_of(&self, i: usize) -> Option<usize> {
        if self.dense {
            return Some(i);
        }
        match self.place.get(i) {
            Some(&k) if k > 0 => Some(k as usize - 1),
            _ => None,
        }
    }

    /// Obstacle `i`'s pose as last evaluated and its stamp.
    #[inline(always)]
    fn get(&self, i: usize) -> (Pose, f64) {
        match self.slot_of(i) {
            Some(k) => self.slots[k],
            None => self.base[i],
        }
    }

    /// Obstacle `i`'s slot, made (from its base pose) if it has none yet.
    #[inline]
    fn slot(&mut self, i: usize) -> usize {
        match self.slot_of(i) {
            Some(k) => k,
            None => {
                self.slots.push(self.base[i]);
                self.pieces.push(None);
                if self.turning {
                    self.turns.push((f64::NAN, 1.0, 0.0, EXACT_EVERY));
                }
                self.place[i] = self.slots.len() as u32;
                self.owners.push(i as u32);
                self.slots.len() - 1
            }
        }
    }

    /// The same cache that never bins the moving obstacles: every query loops over them
    /// (the oracle of the tests of [`MovingIndex`]).
    pub fn unbinned(mut self) -> Self {
        self.unbinned = true;
        self
    }

    /// The moving obstacles that may meet the box `[lo, hi]` at some time of `[t0, t1]`,
    /// increasing, from the window's neighbour list (or its grid; the window built or rebuilt if
    /// the times leave it); `None`:
    /// not binned, every moving obstacle of `ix` is a candidate — they are few, the times are
    /// not ordered, the box meets a crowd of them, or windows are rebuilt about as often as
    /// they are asked. Out of line: the callers' loops (the field's, the swept test's) stay
    /// as they were for the worlds that never bin.
    #[allow(clippy::too_many_arguments)]
    #[inline(never)]
    pub fn moving_candidates<'a>(
        &mut self,
        world: &World,
        ix: &SpatialIndex,
        lo: Vec2,
        hi: Vec2,
        t0: f64,
        t1: f64,
        out: &'a mut Candidates,
    ) -> Option<&'a [u32]> {
        let all = ix.moving();
        if all.len() < MIN_MOVING_INDEXED || self.unbinned || t0.partial_cmp(&t1).is_none_or(|o| o.is_gt()) {
            return None;
        }
        if !self.movers.as_ref().is_some_and(|m| m.covers(t0, t1)) {
            if self.windows > 8 && self.windows.saturating_mul(4) > self.window_queries {
                return None;
            }
            self.movers = Some(MovingIndex::build(world, all, t0));
            self.windows += 1;
            if let Some(near) = &mut self.near {
                // A new window: no list yet, its reach and query side found again (one long
                // swept step must not shrink every later window's list); the allocations kept.
                let (entries, last) = (std::mem::take(&mut near.entries), std::mem::take(&mut near.last));
                **near = NearList { entries, last, ..NearList::default() };
            }
        }
        self.window_queries = self.window_queries.saturating_add(1);
        match &self.movers {
            Some(m) if m.covers(t0, t1) => self.near.get_or_insert_with(Box::default).candidates(m, lo, hi, out),
            _ => None,
        }
    }

    /// The neighbour list of the window in use at `t`, if its box holds `[lo, hi]` — so that
    /// [`PoseCache::moving_candidates`] for that box answered from it (taken out, for a search
    /// that evaluates poses; put it back with [`PoseCache::put_near`]). The candidates it gave
    /// are the listed obstacles whose window box meets the query box, not every obstacle of
    /// the grid cells the box meets: a search outward from the box must go through the list.
    #[inline]
    pub fn take_near(&mut self, lo: Vec2, hi: Vec2, t: f64) -> Option<Box<NearList>> {
        match &self.movers {
            Some(m) if m.covers(t, t) && !self.unbinned && self.near.as_ref().is_some_and(|n| n.holds(lo, hi)) => self.near.take(),
            _ => None,
        }
    }

    #[inline]
    pub fn put_near(&mut self, near: Box<NearList>) {
        self.near = Some(near);
    }

    /// The window's index if the last [`PoseCache::moving_candidates`] used it for time `t`
    /// (taken out, for a search that evaluates poses; put it back with
    /// [`PoseCache::put_movers`]).
    #[inline]
    pub fn take_movers(&mut self, t: f64) -> Option<Arc<MovingIndex>> {
        match &self.movers {
            Some(m) if m.covers(t, t) && !self.unbinned => self.movers.take(),
            _ => None,
        }
    }

    #[inline]
    pub fn put_movers(&mut self, m: Arc<MovingIndex>) {
        self.movers = Some(m);
    }

    /// How many windows of binned moving obstacles were built, and how many queries they
    /// answered (a diagnostic: the tests check that the grid is used).
    pub fn windows(&self) -> (u32, u32) {
        (self.windows, self.window_queries)
    }

    /// The neighbour list's state: its reach (in query sides) and entries, or `None` when no
    /// list answers now (a diagnostic: the tests check that the list is used and shrinks).
    pub fn near_list(&self) -> Option<(f64, usize)> {
        self.near.as_ref().filter(|n| n.bounds.is_some()).map(|n| (n.reach, n.entries.len()))
    }

    /// The pose of moving obstacle `i` (of motion `m`) as last evaluated, and how far it may
    /// have moved since, at `t`. An obstacle absent when last evaluated may have appeared
    /// anywhere since: its stamp is NaN (see [`stamp`]), so the slack is NaN and no bound
    /// computed from it rules the obstacle out (every comparison with NaN is false);
    /// [`PoseCache::exact`] evaluates it.
    #[inline(always)]
    pub fn stale_of(&self, m: &ObstacleMotion, i: usize, t: f64) -> (Pose, f64) {
        let (pose, stamp) = self.get(i);
        (pose, m.max_point_speed * (t - stamp).abs())
    }

    /// The exact pose of obstacle `i` at `t` (identity for a static one), evaluated if needed.
    /// Inlined into the callers' loops: the pose already evaluated at `t`, or moved along the
    /// cached straight piece (and turned by the cached rotation); the motion model itself is
    /// evaluated out of line ([`PoseCache::evaluate`]).
    #[inline(always)]
    pub fn exact(&mut self, world: &World, i: usize, t: f64) -> Pose {
        match world.motion(i) {
            Some(m) => self.exact_of(m, i, t),
            None => Pose::IDENTITY,
        }
    }

    /// [`PoseCache::exact`] for a moving obstacle `i` whose motion `m` the caller holds.
    #[inline(always)]
    pub fn exact_of(&mut self, m: &ObstacleMotion, i: usize, t: f64) -> Pose {
        let Some(k) = self.slot_of(i) else {
            // Still at its base pose: no piece yet, the motion model.
            let (old, t_old) = self.base[i];
            return if t_old == t { old } else { self.evaluate(m, i, t) };
        };
        let (old, t_old) = self.slots[k];
        if t_old == t {
            return old;
        }
        let mut pose = match self.pieces[k] {
            Some((lo, hi, v, t0, at)) if t >= lo && t <= hi => Pose { translation: at + v * (t - t0), ..old },
            _ => return self.evaluate(m, i, t),
        };
        let w = m.angular_velocity;
        if w != 0.0 {
            let d = t - t_old;
            if !self.turning {
                // No turns kept (the world's motions changed after it was asked whether one
                // spins): the motion model itself.
                return self.evaluate(m, i, t);
            }
            let (key, c, s, n) = &mut self.turns[k];
            if *n < EXACT_EVERY && *key == d.abs() {
                // cos/sin(θ + ωΔt) from the cached angle and the cached turn.
                let s = if d < 0.0 { -*s } else { *s };
                pose.cos = old.cos * *c - old.sin * s;
                pose.sin = old.sin * *c + old.cos * s;
                *n += 1;
            } else {
                let (sn, cs) = (w * t).sin_cos();
                pose.cos = cs;
                pose.sin = sn;
                let (ts, tc) = (w * d.abs()).sin_cos();
                self.turns[k] = (d.abs(), tc, ts, 0);
            }
        }
        self.slots[k] = (pose, t);
        pose
    }

    /// [`PoseCache::exact`] as a call, for callers outside a tight loop (the swept test's
    /// per-obstacle check: inlined there, the loop's registers spill).
    #[inline(never)]
    pub fn exact_call(&mut self, m: &ObstacleMotion, i: usize, t: f64) -> Pose {
        self.exact_of(m, i, t)
    }

    /// `f64::sin_cos(x)` through the cache's memo of the last two angles (the same values):
    /// the orbits and spins of one angular speed share the angle ω·t at a time.
    #[inline]
    pub(crate) fn sin_cos(&mut self, x: f64) -> (f64, f64) {
        self.sin_cos.sin_cos(x)
    }

    /// [`PoseCache::sin_cos`] through a memo of its own, for the times within a step (the
    /// swept test's halvings of it), which would evict the steps' angles from the other.
    #[inline]
    pub(crate) fn sin_cos_within(&mut self, x: f64) -> (f64, f64) {
        self.sin_cos_within.sin_cos(x)
    }

    /// The motion model evaluated at `t` (off the cached straight piece), and the piece
    /// through `t` cached.
    #[inline(never)]
    fn evaluate(&mut self, m: &ObstacleMotion, i: usize, t: f64) -> Pose {
        let pose = m.pose_with(t, &mut |x| self.sin_cos(x));
        let k = self.slot(i);
        self.pieces[k] = m.straight_piece(t).map(|(lo, hi, v)| (lo, hi, v, t, pose.translation));
        if let Some(turn) = self.turns.get_mut(k) {
            turn.3 = 0;
        }
        self.slots[k] = (pose, stamp(&pose, t));
        pose
    }

    /// Whether obstacle `i` (of motion `m`) moves at constant velocity (one straight piece, no
    /// spin) through the whole interval [t0, t1], as far as the cache knows (false when it
    /// does not know).
    #[inline]
    pub fn straight_through(&self, m: &ObstacleMotion, i: usize, t0: f64, t1: f64) -> bool {
        m.angular_velocity == 0.0
            && matches!(self.slot_of(i).and_then(|k| self.pieces.get(k)), Some(Some((lo, hi, ..))) if t0.min(t1) >= *lo && t0.max(t1) <= *hi)
    }

    /// Every pose exact at `t` (for the rare queries that look at the whole world).
    pub fn all_exact(&mut self, world: &World, t: f64) -> &[Pose] {
        self.exact.clear();
        for i in 0..self.base.len() {
            let pose = self.exact(world, i, t);
            self.exact.push(pose);
        }
        &self.exact
    }
}
