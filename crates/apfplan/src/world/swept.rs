//! The swept collision test of one robot step: does a disc of radius `r` moving from `a` (at
//! `t0`) to `b` (at `t0 + dt`) touch anything while the obstacles move too, and when first.
//!
//! * Static obstacles, and obstacles translating at one constant velocity through the whole
//!   step: exact, as a segment–shape test in the obstacle's own frame (where the relative
//!   motion is a segment), with the first contact found by bisection on the prefix.
//! * Recorded trajectories: exact too. The step is cut at the sample times and at the ends of
//!   the obstacle's lifetime; in each piece both the robot and the obstacle move at constant
//!   velocity, so the relative motion in the obstacle's frame is a segment
//!   ([`trajectory_contact`]). Pieces in which the obstacle is absent are skipped.
//! * Anything else (bounces, waypoint corners, orbits, spins, any mix): an adaptive test that
//!   is conservative by construction. Every material point of the obstacle moves at most
//!   `V = max_point_speed` ([`ObstacleMotion::max_point_speed`]), so over a sub-interval of
//!   half-length `h` (in time, `h·dt`) around its midpoint `m` the distance from the robot's
//!   swept segment to the obstacle is at least its distance to the obstacle frozen in its
//!   pose at `m`, less `V·h·dt`. A sub-interval is *proved clear* when
//!   `distance(robot segment over it, obstacle at m) − V·h·dt > r`; the robot's own motion
//!   is exact (a segment), only the obstacle's is bounded. Sub-intervals that are not proved
//!   are halved, earliest first, until either the robot's disc overlaps the obstacle at a
//!   sampled instant (a true contact: distance ≤ r at that actual time) or the sub-interval
//!   is so short that `(robot travel + V·dt)·h` is below [`TOLERANCE`] of the scale (then the
//!   separation there is within that tolerance of `r`, reported as a contact), or the
//!   evaluation budget ([`MAX_EVALUATIONS`]) runs out, which is reported as a contact too: the
//!   test never answers "clear" for a sub-interval it did not prove clear.
//!
//! After a true contact the earlier part of the step is searched again, so the reported time
//! is the earliest instant found where the separation is ≤ r (no earlier instant is
//! unproved, to the tolerance).

use super::{Candidates, Contact, Hit, ObstacleMotion, Path, PoseCache, SpatialIndex, World, MIN_MOVING_INDEXED};
use crate::geometry::{distance_segment_shape, Shape, Vec2};

/// Distance evaluations per moving obstacle and step before the adaptive test gives up and
/// reports a (conservative) contact. A typical step needs one; an obstacle moving 10⁵ times
/// its distance per step needs about 10⁵.
pub const MAX_EVALUATIONS: usize = 1 << 17;

/// Relative distance tolerance of the adaptive test: a sub-interval whose bound cannot get
/// tighter than `TOLERANCE · (r + obstacle radius)` counts as touching.
pub const TOLERANCE: f64 = 1e-9;

/// The earliest fraction τ of the segment `a`–`b` at which a disc of radius `r` moving along
/// it touches `shape` (bisection on the prefix test, which is monotone in τ); the segment
/// must touch it somewhere.
pub(super) fn first_contact(a: Vec2, b: Vec2, shape: &Shape, r: f64) -> f64 {
    let (mut lo, mut hi) = (0.0, 1.0);
    if distance_segment_shape(a, a, shape) <= r {
        return 0.0;
    }
    for _ in 0..40 {
        let mid = 0.5 * (lo + hi);
        if distance_segment_shape(a, a + (b - a) * mid, shape) <= r {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    hi
}

/// The box of a disc of radius `r` swept from `a` to `b`.
#[inline]
fn step_box(a: Vec2, b: Vec2, r: f64) -> (Vec2, Vec2) {
    (Vec2::new(a.x.min(b.x) - r, a.y.min(b.y) - r), Vec2::new(a.x.max(b.x) + r, a.y.max(b.y) + r))
}

/// The exact swept test against static obstacle `i`, skipped cheaply when its lower bound is
/// beyond `reach` (step length + r).
#[allow(clippy::too_many_arguments)]
#[inline]
fn static_hit(i: usize, ob: &Shape, a: Vec2, b: Vec2, r: f64, reach: f64, t0: f64, dt: f64) -> Option<Hit> {
    if ob.distance_lower_bound(a) > reach {
        return None;
    }
    let d = distance_segment_shape(a, b, ob);
    (d <= r).then(|| Hit { contact: Contact::Obstacle(i), time: t0 + dt * first_contact(a, b, ob, r), clearance: d - r })
}

/// The adaptive test of one moving obstacle over one step (see the module doc): the time of
/// the first contact found and the clearance there (distance − r; ≤ 0 for a true contact, 0
/// for a contact reported because the test could not prove the sub-interval clear).
/// `poses` only lends its memos of `sin_cos` (the poses are the motion model's own).
#[allow(clippy::too_many_arguments)]
pub(super) fn moving_contact(ob: &Shape, m: &ObstacleMotion, a: Vec2, b: Vec2, r: f64, t0: f64, dt: f64, poses: &mut PoseCache) -> Option<(f64, f64)> {
    let at = |f: f64| a + (b - a) * f;
    // Distance swept by the obstacle's material (shift) and by the robot over the step.
    let shift = m.max_point_speed * dt.abs();
    let travel = a.distance(b);
    let tol = TOLERANCE * (r + ob.bound_radius()).max(f64::MIN_POSITIVE);
    // The robot at the start of the step.
    let d0 = ob.distance(m.pose_with(t0, &mut |x| poses.sin_cos(x)).to_local(a)).0;
    if d0 <= r {
        return Some((t0, d0 - r));
    }
    // Depth-first, earliest sub-interval first: every interval on the stack lies after the
    // one being looked at, so the first contact found is preceded only by proved ones.
    let mut stack = [(0.0f64, 1.0f64); 64];
    let mut n = 1;
    let mut evaluations = 0usize;
    let mut best: Option<(f64, f64)> = None;
    while n > 0 {
        n -= 1;
        let (f0, f1) = stack[n];
        let fm = 0.5 * (f0 + f1);
        let h = 0.5 * (f1 - f0);
        let pose = m.pose_with(t0 + dt * fm, &mut |x| poses.sin_cos_within(x));
        let lm = pose.to_local(at(fm));
        evaluations += 1;
        // The obstacle's material moves at most `slack` away from its pose at fm within the
        // sub-interval, the robot at most `travel·h` away from at(fm).
        let slack = shift * h;
        if ob.distance_lower_bound(lm) - slack - travel * h > r {
            continue; // proved clear, cheaply
        }
        let dm = ob.distance(lm).0;
        if dm <= r {
            // A true contact at an actual time; look for an earlier one in [f0, fm].
            best = Some((t0 + dt * fm, dm - r));
            n = 0;
            if (travel + shift) * h > tol && h > 1e-15 {
                stack[0] = (f0, fm);
                n = 1;
            }
            continue;
        }
        if distance_segment_shape(pose.to_local(at(f0)), pose.to_local(at(f1)), ob) - slack > r {
            continue; // proved clear
        }
        // Not proved either way: at this size the separation is within `tol` of r, or the
        // budget is spent; a true contact found later in the step is kept, else this one
        // is reported (never "clear" through an unproved sub-interval).
        if (travel + shift) * h <= tol || h <= 1e-15 || evaluations >= MAX_EVALUATIONS || n + 2 > stack.len() {
            return best.or(Some((t0 + dt * fm, (dm - r).min(0.0))));
        }
        stack[n] = (fm, f1);
        stack[n + 1] = (f0, fm);
        n += 2;
    }
    best
}

/// The exact swept test of one step against a recorded trajectory (see the module doc): the
/// time of the first contact and the least clearance (distance − r) on the piece where it
/// is. `clearance_at_a` (at `t0`, which counted the obstacle when it existed then) rules the
/// obstacle out cheaply; `dt = 0` tests the segment `a`–`b` at the instant `t0`.
#[allow(clippy::too_many_arguments)]
pub(super) fn trajectory_contact(
    ob: &Shape,
    m: &ObstacleMotion,
    knots: &[f64],
    a: Vec2,
    b: Vec2,
    r: f64,
    clearance_at_a: f64,
    t0: f64,
    dt: f64,
) -> Option<(f64, f64)> {
    let len = a.distance(b);
    if dt <= 0.0 || dt.is_nan() {
        if !m.present(t0) {
            return None;
        }
        let pose = m.pose(t0);
        let (la, lb) = (pose.to_local(a), pose.to_local(b));
        let d = distance_segment_shape(la, lb, ob);
        return (d <= r).then_some((t0, d - r));
    }
    let t1 = t0 + dt;
    let (life_lo, life_hi) = m.lifetime();
    let (s0, s1) = (t0.max(life_lo), t1.min(life_hi));
    if s0 > s1 {
        return None;
    }
    // Present from t0 on: the clearance at `a` counted it, and neither the robot nor the
    // obstacle's material can close more than `len + speed·dt` of it within the step.
    if s0 == t0 && clearance_at_a > len + m.max_point_speed * dt {
        return None;
    }
    let robot = |s: f64| if s >= t1 { b } else { a + (b - a) * ((s - t0) / dt) };
    let local = |s: f64| m.pose(s).to_local(robot(s));
    let mut k = knots.partition_point(|&u| u <= s0);
    let (mut u0, mut l0) = (s0, local(s0));
    loop {
        // The next sample time inside the step, or the end of what is left of it.
        let u1 = if k < knots.len() && knots[k] < s1 { knots[k] } else { s1 };
        let l1 = local(u1);
        if ob.distance_lower_bound(l0) - l0.distance(l1) <= r {
            let d = distance_segment_shape(l0, l1, ob);
            if d <= r {
                return Some((u0 + (u1 - u0) * first_contact(l0, l1, ob, r), d - r));
            }
        }
        if u1 >= s1 {
            return None;
        }
        (u0, l0) = (u1, l1);
        k += 1;
    }
}

impl World {
    /// The swept test against the obstacles of a world where none moves (the common case,
    /// kept a tight loop).
    /// With the spatial index, only the obstacles whose box meets the step's box inflated by
    /// `r`, in index order (the same first hit as the plain loop).
    fn static_contact(&self, a: Vec2, b: Vec2, r: f64, reach: f64, t0: f64, dt: f64) -> Option<Hit> {
        let mut cands = None;
        let (lo, hi) = step_box(a, b, r);
        match self.spatial_index().and_then(|ix| ix.box_candidates(lo, hi, cands.insert(Candidates::default()))) {
            None => self.obstacles.iter().enumerate().find_map(|(i, ob)| static_hit(i, ob, a, b, r, reach, t0, dt)),
            Some(c) => c.iter().find_map(|&i| static_hit(i as usize, &self.obstacles[i as usize], a, b, r, reach, t0, dt)),
        }
    }

    /// The swept test of one obstacle of a world with moving ones (see
    /// [`World::swept_contact_during`]).
    #[allow(clippy::too_many_arguments)]
    #[inline(always)]
    fn obstacle_hit(
        &self,
        i: usize,
        a: Vec2,
        b: Vec2,
        r: f64,
        len: f64,
        clearance_at_a: f64,
        statics_clear: bool,
        poses: &mut PoseCache,
        t0: f64,
        dt: f64,
    ) -> Option<Hit> {
        let reach = len + r;
        let ob = &self.obstacles[i];
        match self.motion(i) {
            None if statics_clear => None,
            None => static_hit(i, ob, a, b, r, reach, t0, dt),
            Some(m) if m.knots().is_some() => {
                let knots = m.knots().unwrap_or_default();
                trajectory_contact(ob, m, knots, a, b, r, clearance_at_a, t0, dt).map(|(time, clearance)| Hit {
                    contact: Contact::Obstacle(i),
                    time,
                    clearance,
                })
            }
            Some(m) => {
                // How far the obstacle's material can move in this step, at most.
                let shift = m.max_point_speed * dt.abs();
                if clearance_at_a > len + shift {
                    return None;
                }
                let p0 = poses.exact_call(m, i, t0);
                if ob.distance_lower_bound(p0.to_local(a)) > reach + shift {
                    return None;
                }
                // One exact piece when the obstacle translates at constant velocity through
                // the whole step (no bounce, corner or wrap in between), or stands still.
                let straight = shift == 0.0
                    || poses.straight_through(m, i, t0, t0 + dt)
                    || (m.angular_velocity == 0.0 && !matches!(m.path, Path::Orbit { .. }) && m.piece(t0) == m.piece(t0 + dt));
                if straight {
                    let la = p0.to_local(a);
                    let lb = if shift == 0.0 { p0.to_local(b) } else { m.pose(t0 + dt).to_local(b) };
                    let d = distance_segment_shape(la, lb, ob);
                    if d <= r {
                        let tau = first_contact(la, lb, ob, r);
                        return Some(Hit { contact: Contact::Obstacle(i), time: t0 + dt * tau, clearance: d - r });
                    }
                    None
                } else {
                    moving_contact(ob, m, a, b, r, t0, dt, poses).map(|(time, clearance)| Hit { contact: Contact::Obstacle(i), time, clearance })
                }
            }
        }
    }

    /// Something a disc of radius `r` sweeping from `a` to `b` touches, if any: an exact
    /// segment–shape test, so a step cannot jump over a thin obstacle. Obstacles at rest.
    pub fn swept_contact(&self, a: Vec2, b: Vec2, r: f64) -> Option<Contact> {
        let mut poses = PoseCache::at(self, 0.0);
        self.swept_contact_during(a, b, r, f64::NEG_INFINITY, &mut poses, 0.0, 0.0).map(|h| h.contact)
    }

    /// Something a disc of radius `r` touches while it moves from `a` (at time `t0`) to `b`
    /// (at `t0 + dt`) and the obstacles move too, with the time of contact. `poses` caches the
    /// obstacles' poses (evaluated at `t0` where needed).
    ///
    /// Static obstacles: the exact segment–shape test. Moving ones: a translation at constant
    /// velocity through the step is tested exactly in the obstacle's own frame, where the
    /// relative motion is a segment; bounces, waypoint corners, orbits and spins go through
    /// the adaptive test of this module's doc, which is conservative by construction (it
    /// never misses an overlap) and reports only contacts at actual times.
    /// `clearance_at_a`, the clearance at `a` at `t0` (a lower bound will do), skips every
    /// obstacle that cannot close that gap within the step.
    #[allow(clippy::too_many_arguments)]
    pub fn swept_contact_during(&self, a: Vec2, b: Vec2, r: f64, clearance_at_a: f64, poses: &mut PoseCache, t0: f64, dt: f64) -> Option<Hit> {
        if !self.contains_disc(b, r) {
            return Some(Hit { contact: Contact::Workspace, time: t0 + dt, clearance: self.bounds_clearance(b, r) });
        }
        let len = a.distance(b);
        let reach = len + r;
        if let Some(map) = &self.map {
            if clearance_at_a <= len {
                if let Some((clearance, tau)) = map.swept_contact(a, b, r) {
                    return Some(Hit { contact: Contact::Map, time: t0 + dt * tau, clearance });
                }
            }
        }
        if let Some(points) = &self.points {
            if clearance_at_a <= len {
                if let Some((clearance, tau)) = points.swept_contact(a, b, r) {
                    return Some(Hit { contact: Contact::Points, time: t0 + dt * tau, clearance });
                }
            }
        }
        // No static obstacle can be reached within the step when the clearance at `a` exceeds
        // the step's length (loop-invariant: decided once).
        let statics_clear = clearance_at_a > len;
        if self.motions.is_empty() {
            return if statics_clear { None } else { self.static_contact(a, b, r, reach, t0, dt) };
        }
        let Some(ix) = self.spatial_index() else {
            return self.plain_contact_during(a, b, r, len, clearance_at_a, statics_clear, poses, t0, dt);
        };
        // The moving obstacles that may meet the step's box at some time of the step, when
        // the pose cache bins them (`None`: every moving one).
        let mut cands = None;
        let binned = if ix.moving().len() < MIN_MOVING_INDEXED { None } else { self.binned_near_step(ix, a, b, r, poses, t0, dt, &mut cands) };
        if binned.is_none() && !ix.bins_statics() {
            // Few static obstacles and the moving ones not binned: the plain loop.
            return self.plain_contact_during(a, b, r, len, clearance_at_a, statics_clear, poses, t0, dt);
        }
        self.indexed_contact_during(ix, binned.unwrap_or(ix.moving()), a, b, r, len, clearance_at_a, statics_clear, poses, t0, dt)
    }

    /// The moving obstacles binned near the step (the pose cache's window), or `None`.
    #[allow(clippy::too_many_arguments)]
    #[inline(never)]
    fn binned_near_step<'a>(
        &self,
        ix: &SpatialIndex,
        a: Vec2,
        b: Vec2,
        r: f64,
        poses: &mut PoseCache,
        t0: f64,
        dt: f64,
        cands: &'a mut Option<Candidates>,
    ) -> Option<&'a [u32]> {
        let (lo, hi) = step_box(a, b, r);
        poses.moving_candidates(self, ix, lo, hi, t0.min(t0 + dt), t0.max(t0 + dt), cands.insert(Candidates::default()))
    }

    /// [`World::swept_contact_during`] in a small world: every obstacle, a tight loop.
    #[allow(clippy::too_many_arguments)]
    #[inline(always)]
    fn plain_contact_during(
        &self,
        a: Vec2,
        b: Vec2,
        r: f64,
        len: f64,
        clearance_at_a: f64,
        statics_clear: bool,
        poses: &mut PoseCache,
        t0: f64,
        dt: f64,
    ) -> Option<Hit> {
        for i in 0..self.obstacles.len() {
            if let Some(hit) = self.obstacle_hit(i, a, b, r, len, clearance_at_a, statics_clear, poses, t0, dt) {
                return Some(hit);
            }
        }
        None
    }

    /// [`World::swept_contact_during`] with the spatial index: the static obstacles near the
    /// step merged with the moving ones (`moving`: those the pose cache bins near the step,
    /// or all), in index order (the same first hit as the plain loop).
    #[allow(clippy::too_many_arguments)]
    #[inline(never)]
    fn indexed_contact_during(
        &self,
        ix: &SpatialIndex,
        moving: &[u32],
        a: Vec2,
        b: Vec2,
        r: f64,
        len: f64,
        clearance_at_a: f64,
        statics_clear: bool,
        poses: &mut PoseCache,
        t0: f64,
        dt: f64,
    ) -> Option<Hit> {
        let (lo, hi) = step_box(a, b, r);
        let mut test = |i: usize| self.obstacle_hit(i, a, b, r, len, clearance_at_a, statics_clear, poses, t0, dt);
        let mut cands = Candidates::default();
        let statics: &[u32] = if statics_clear {
            &[]
        } else {
            match ix.box_candidates(lo, hi, &mut cands) {
                Some(c) => c,
                None => return (0..self.obstacles.len()).find_map(&mut test),
            }
        };
        let mut m = 0;
        for &s in statics {
            while m < moving.len() && moving[m] < s {
                if let Some(hit) = test(moving[m] as usize) {
                    return Some(hit);
                }
                m += 1;
            }
            if let Some(hit) = test(s as usize) {
                return Some(hit);
            }
        }
        moving[m..].iter().find_map(|&i| test(i as usize))
    }
}
