//! Motion models of moving obstacles (paper §4.2): linear with bounce or stop at the
//! workspace bounds, waypoints (loop or ping-pong), and orbit; any of them may also spin.
//! Recorded trajectories (linear interpolation between timed samples, e.g. pedestrians of the
//! ETH/UCY data sets) do not spin and may be absent before their first and after their last
//! sample. A model maps time to a [`Pose`] of the obstacle's shape as written in the scenario
//! (the pose at t = 0 is the identity, except for a trajectory, whose samples are absolute
//! positions of the reference point), and gives the velocity of any point of the obstacle.

use super::Pose;
use crate::geometry::Vec2;

/// How the obstacle's reference point moves.
#[derive(Clone, Debug, PartialEq)]
pub enum Path {
    /// Constant velocity; at the workspace bounds it bounces (reflects) or stops.
    Linear { velocity: Vec2, bounce: bool },
    /// Along a polyline at constant speed, starting at its first point; the obstacle is
    /// translated by P(t) − P(0). `pingpong` goes back and forth, otherwise the polyline is
    /// closed and looped.
    Waypoints { points: Vec<Vec2>, speed: f64, pingpong: bool, cumulative: Vec<f64> },
    /// The reference point circles `center` at `angular_speed` (rad/s, counter-clockwise).
    Orbit { center: Vec2, angular_speed: f64 },
    /// Recorded samples: the reference point is at `points[k]` at `times[k]` (strictly
    /// increasing) and moves in a straight line at constant velocity between two samples.
    /// Outside `[times[0], times[n−1]]` the obstacle stays at the end sample (`hold`) or does
    /// not exist ([`Pose::ABSENT`]).
    Trajectory { times: Vec<f64>, points: Vec<Vec2>, hold: bool },
}

/// A motion model bound to one obstacle.
#[derive(Clone, Debug, PartialEq)]
pub struct ObstacleMotion {
    pub path: Path,
    /// Spin about the reference point (rad/s, counter-clockwise).
    pub angular_velocity: f64,
    /// Reference point: the centre of a circle or rectangle, the vertex centroid of a polygon.
    pub pivot: Vec2,
    /// For bouncing/stopping: the range the reference point may take, per axis.
    pub lo: Vec2,
    pub hi: Vec2,
    /// Upper bound of the speed of any point of the obstacle (precomputed by
    /// [`ObstacleMotion::new`]).
    pub max_point_speed: f64,
    /// Largest distance from `pivot` to any point of the obstacle (a rotation-free bound).
    pub extent: f64,
}

/// Position along [a, b] of a point that started at `x0` and moves at `v`, reflecting at the
/// ends (`bounce`) or stopping there; with the current velocity.
fn reflect(x0: f64, v: f64, t: f64, a: f64, b: f64, bounce: bool) -> (f64, f64) {
    let len = b - a;
    if len <= 0.0 || v == 0.0 {
        return (x0, 0.0);
    }
    if !bounce {
        let x = x0 + v * t;
        return if x < a {
            (a, 0.0)
        } else if x > b {
            (b, 0.0)
        } else {
            (x, v)
        };
    }
    let period = 2.0 * len;
    let w = x0 - a + v * t;
    // rem_euclid without the slow fmod.
    let u = w - period * (w / period).floor();
    if u <= len {
        (a + u, v)
    } else {
        (a + 2.0 * len - u, -v)
    }
}

impl Path {
    /// Waypoints with their cumulative lengths precomputed (closed when not ping-pong).
    pub fn waypoints(points: Vec<Vec2>, speed: f64, pingpong: bool) -> Path {
        let mut cumulative = vec![0.0];
        let n = points.len();
        let segs = if pingpong { n - 1 } else { n };
        for i in 0..segs {
            let d = points[i].distance(points[(i + 1) % n]);
            cumulative.push(cumulative[i] + d);
        }
        Path::Waypoints { points, speed, pingpong, cumulative }
    }

    /// A trajectory's position and velocity at `t` (held at the end samples outside them),
    /// and the number of samples at or before `t` (0 before the first, n at or after the last).
    fn sample(times: &[f64], points: &[Vec2], t: f64) -> (Vec2, Vec2, usize) {
        let n = times.len();
        let k = times.partition_point(|&s| s <= t);
        if k == 0 {
            return (points[0], Vec2::ZERO, 0);
        }
        if k == n {
            return (points[n - 1], Vec2::ZERO, n);
        }
        let (t0, t1, p0, p1) = (times[k - 1], times[k], points[k - 1], points[k]);
        let span = t1 - t0;
        // Exactly points[k−1] at times[k−1].
        (p0 + (p1 - p0) * ((t - t0) / span), (p1 - p0) / span, k)
    }
}

impl ObstacleMotion {
    /// Bind a path (and a spin) to an obstacle whose reference point is `pivot`, with
    /// `extent` the largest distance from `pivot` to any point of the obstacle; `lo`/`hi` is
    /// the range of the reference point for bouncing or stopping.
    pub fn new(path: Path, angular_velocity: f64, pivot: Vec2, extent: f64, lo: Vec2, hi: Vec2) -> Self {
        let mut m = ObstacleMotion { path, angular_velocity, pivot, lo, hi, max_point_speed: 0.0, extent };
        m.max_point_speed = m.max_speed() + angular_velocity.abs() * extent;
        m
    }

    /// Whether the obstacle exists at time `t` (false only outside a trajectory's samples
    /// with `outside: absent`).
    #[inline]
    pub fn present(&self, t: f64) -> bool {
        let (lo, hi) = self.lifetime();
        t >= lo && t <= hi
    }

    /// The closed time interval in which the obstacle exists: everything but a trajectory
    /// with `outside: absent` exists always (−∞, +∞).
    #[inline]
    pub fn lifetime(&self) -> (f64, f64) {
        match &self.path {
            Path::Trajectory { times, hold: false, .. } => (times[0], times[times.len() - 1]),
            _ => (f64::NEG_INFINITY, f64::INFINITY),
        }
    }

    /// A trajectory's sample times (the knots between its straight pieces); `None` for the
    /// other models.
    pub fn knots(&self) -> Option<&[f64]> {
        match &self.path {
            Path::Trajectory { times, .. } => Some(times),
            _ => None,
        }
    }

    /// Position and velocity of the reference point at time `t` (a trajectory outside its
    /// samples: the end sample's position, at rest, whether held or absent).
    pub fn reference(&self, t: f64) -> (Vec2, Vec2) {
        self.reference_with(t, &mut f64::sin_cos)
    }

    /// [`ObstacleMotion::reference`] with the sine and cosine of an orbit's angle from
    /// `sin_cos` (a memo of `f64::sin_cos`: the same values).
    #[inline]
    fn reference_with(&self, t: f64, sin_cos: &mut impl FnMut(f64) -> (f64, f64)) -> (Vec2, Vec2) {
        match &self.path {
            Path::Trajectory { times, points, .. } => {
                let (p, v, _) = Path::sample(times, points, t);
                (p, v)
            }
            Path::Linear { velocity, bounce } => {
                let (x, vx) = reflect(self.pivot.x, velocity.x, t, self.lo.x, self.hi.x, *bounce);
                let (y, vy) = reflect(self.pivot.y, velocity.y, t, self.lo.y, self.hi.y, *bounce);
                (Vec2::new(x, y), Vec2::new(vx, vy))
            }
            Path::Waypoints { points, speed, pingpong, cumulative } => {
                let total = *cumulative.last().unwrap_or(&0.0);
                if total <= 0.0 {
                    return (self.pivot, Vec2::ZERO);
                }
                let travelled = speed * t;
                let (s, sign) = if *pingpong {
                    let u = travelled.rem_euclid(2.0 * total);
                    if u <= total {
                        (u, 1.0)
                    } else {
                        (2.0 * total - u, -1.0)
                    }
                } else {
                    (travelled.rem_euclid(total), 1.0)
                };
                // The segment containing arc length s.
                let i = cumulative.partition_point(|&c| c <= s).saturating_sub(1).min(cumulative.len() - 2);
                let (a, b) = (points[i], points[(i + 1) % points.len()]);
                let seg = cumulative[i + 1] - cumulative[i];
                let dir = if seg > 0.0 { (b - a) / seg } else { Vec2::ZERO };
                let here = a + dir * (s - cumulative[i]);
                (self.pivot + (here - points[0]), dir * (speed * sign))
            }
            Path::Orbit { center, angular_speed } => {
                let (s, c) = sin_cos(angular_speed * t);
                let r = (self.pivot - *center).rotated_by(s, c);
                (*center + r, r.perp() * *angular_speed)
            }
        }
    }

    /// Which piece of constant velocity the motion is in at time `t`: two times with the
    /// same piece are joined by a straight motion at constant velocity (no bounce, waypoint
    /// corner or wrap in between). Orbits and spins are never straight; see the swept test.
    pub fn piece(&self, t: f64) -> (i64, i64) {
        fn axis(x0: f64, v: f64, t: f64, a: f64, b: f64, bounce: bool) -> i64 {
            let len = b - a;
            if len <= 0.0 || v == 0.0 {
                return 0;
            }
            let w = x0 - a + v * t;
            if bounce {
                (w / len).floor() as i64
            } else if w < 0.0 {
                -1
            } else if w > len {
                1
            } else {
                0
            }
        }
        match &self.path {
            Path::Linear { velocity, bounce } => {
                (axis(self.pivot.x, velocity.x, t, self.lo.x, self.hi.x, *bounce), axis(self.pivot.y, velocity.y, t, self.lo.y, self.hi.y, *bounce))
            }
            Path::Waypoints { speed, pingpong, cumulative, .. } => {
                let total = *cumulative.last().unwrap_or(&0.0);
                if total <= 0.0 {
                    return (0, 0);
                }
                let travelled = speed * t;
                let lap = (travelled / total).floor();
                let mut s = travelled - lap * total;
                if *pingpong && (lap as i64).rem_euclid(2) == 1 {
                    s = total - s;
                }
                let seg = cumulative.partition_point(|&c| c <= s) as i64;
                (lap as i64, seg)
            }
            Path::Orbit { .. } => (0, 0),
            Path::Trajectory { times, .. } => (times.partition_point(|&s| s <= t) as i64, 0),
        }
    }

    /// For a linear motion, waypoints and a trajectory: the time interval `[t_lo, t_hi]` of
    /// the straight piece at time `t` and its velocity, so that the pose's translation at t′
    /// is the one at t plus velocity·(t′ − t) for every t′ in it (a spin, if any, comes on
    /// top). `None` for orbits (their poses are evaluated each time).
    pub fn straight_piece(&self, t: f64) -> Option<(f64, f64, Vec2)> {
        // Keep a margin from the piece's ends, where rounding could put t′ in the next piece.
        let eps = 1e-9 * (1.0 + t.abs());
        if let Path::Waypoints { points, speed, pingpong, cumulative } = &self.path {
            // The segment of the polyline the reference point is on at `t` (as `reference`
            // finds it) and the times at which it enters and leaves it on this lap.
            let total = *cumulative.last().unwrap_or(&0.0);
            if !(total > 0.0 && *speed > 0.0 && t.is_finite()) || cumulative.len() < 2 {
                return None;
            }
            let travelled = speed * t;
            let period = if *pingpong { 2.0 * total } else { total };
            let lap = (travelled / period).floor() * period;
            let u = travelled - lap;
            let (s, sign) = if *pingpong && u > total { (2.0 * total - u, -1.0) } else { (u, 1.0) };
            let i = cumulative.partition_point(|&c| c <= s).saturating_sub(1).min(cumulative.len() - 2);
            let (a, b) = (points[i], points[(i + 1) % points.len()]);
            let seg = cumulative[i + 1] - cumulative[i];
            if seg <= 0.0 {
                return None;
            }
            // Arc lengths travelled (from the lap's start) at the segment's two ends.
            let (u0, u1) = if sign > 0.0 { (cumulative[i], cumulative[i + 1]) } else { (2.0 * total - cumulative[i + 1], 2.0 * total - cumulative[i]) };
            let (lo, hi) = ((lap + u0) / speed, (lap + u1) / speed);
            let v = (b - a) / seg * (speed * sign);
            return (lo + eps < hi - eps && t >= lo + eps && t <= hi - eps).then_some((lo + eps, hi - eps, v));
        }
        if let Path::Trajectory { times, points, hold } = &self.path {
            // Between two samples, or before the first / after the last when held there; an
            // absent obstacle has no pose to move.
            let n = times.len();
            let (_, v, k) = Path::sample(times, points, t);
            let (lo, hi) = match k {
                0 if *hold => (f64::NEG_INFINITY, times[0]),
                k if k == n && *hold => (times[n - 1], f64::INFINITY),
                k if k == 0 || k == n => return None,
                k => (times[k - 1], times[k]),
            };
            return (lo + eps < hi - eps && t >= lo && t <= hi).then_some((lo + eps, hi - eps, v));
        }
        let Path::Linear { velocity, bounce } = &self.path else { return None };
        // One axis: the interval of t in which the coordinate moves at a constant velocity.
        fn axis(x0: f64, v: f64, t: f64, a: f64, b: f64, bounce: bool) -> (f64, f64, f64) {
            let len = b - a;
            if len <= 0.0 || v == 0.0 {
                return (f64::NEG_INFINITY, f64::INFINITY, 0.0);
            }
            let off = x0 - a;
            if bounce {
                let k = ((off + v * t) / len).floor();
                let (t1, t2) = ((k * len - off) / v, ((k + 1.0) * len - off) / v);
                let vel = if (k as i64).rem_euclid(2) == 0 { v } else { -v };
                (t1.min(t2), t1.max(t2), vel)
            } else {
                let stop = if v > 0.0 { (len - off) / v } else { -off / v };
                if t < stop {
                    (f64::NEG_INFINITY, stop, v)
                } else {
                    (stop, f64::INFINITY, 0.0)
                }
            }
        }
        let (xl, xh, vx) = axis(self.pivot.x, velocity.x, t, self.lo.x, self.hi.x, *bounce);
        let (yl, yh, vy) = axis(self.pivot.y, velocity.y, t, self.lo.y, self.hi.y, *bounce);
        let (lo, hi) = (xl.max(yl), xh.min(yh));
        (lo + eps < hi - eps && t >= lo && t <= hi).then_some((lo + eps, hi - eps, Vec2::new(vx, vy)))
    }

    /// A box holding every point of the obstacle at every time, where the motion bounds it:
    /// the reference point's reach grown by `extent` (an orbit's circle, a polyline's or a
    /// trajectory's samples' box); `None` for a linear motion (bounded only by its bounce
    /// range, usually the whole workspace).
    pub fn support(&self) -> Option<(Vec2, Vec2)> {
        let bbox = |points: &[Vec2], shift: Vec2| {
            points.iter().fold((Vec2::new(f64::INFINITY, f64::INFINITY), Vec2::new(f64::NEG_INFINITY, f64::NEG_INFINITY)), |(lo, hi), &q| {
                let q = q + shift;
                (Vec2::new(lo.x.min(q.x), lo.y.min(q.y)), Vec2::new(hi.x.max(q.x), hi.y.max(q.y)))
            })
        };
        let (lo, hi) = match &self.path {
            Path::Linear { .. } => return None,
            Path::Orbit { center, .. } => {
                let r = self.pivot.distance(*center);
                (*center - Vec2::new(r, r), *center + Vec2::new(r, r))
            }
            Path::Waypoints { points, .. } => match points.first() {
                Some(&first) => bbox(points, self.pivot - first),
                None => (self.pivot, self.pivot),
            },
            Path::Trajectory { points, .. } if !points.is_empty() => bbox(points, Vec2::ZERO),
            Path::Trajectory { .. } => return None,
        };
        let e = Vec2::new(self.extent, self.extent);
        Some((lo - e, hi + e))
    }

    /// An upper bound of the speed of the reference point (for the swept test's cheap
    /// rejection).
    pub fn max_speed(&self) -> f64 {
        match &self.path {
            Path::Linear { velocity, .. } => velocity.norm(),
            Path::Waypoints { speed, .. } => *speed,
            Path::Orbit { center, angular_speed } => angular_speed.abs() * self.pivot.distance(*center),
            Path::Trajectory { times, points, .. } => {
                times.windows(2).zip(points.windows(2)).map(|(t, p)| p[0].distance(p[1]) / (t[1] - t[0])).fold(0.0, f64::max)
            }
        }
    }

    /// The pose of the obstacle's shape at time `t` ([`Pose::ABSENT`] when it does not exist
    /// then).
    pub fn pose(&self, t: f64) -> Pose {
        self.pose_with(t, &mut f64::sin_cos)
    }

    /// [`ObstacleMotion::pose`] with the sines and cosines of its angles from `sin_cos` (a
    /// memo of `f64::sin_cos`: the same pose).
    #[inline]
    pub fn pose_with(&self, t: f64, sin_cos: &mut impl FnMut(f64) -> (f64, f64)) -> Pose {
        if !self.present(t) {
            return Pose::ABSENT;
        }
        self.pose_held_with(t, sin_cos)
    }

    /// The pose at time `t`, an absent trajectory held at its end sample (for drawing).
    pub fn pose_held(&self, t: f64) -> Pose {
        self.pose_held_with(t, &mut f64::sin_cos)
    }

    #[inline]
    fn pose_held_with(&self, t: f64, sin_cos: &mut impl FnMut(f64) -> (f64, f64)) -> Pose {
        let (p, _) = self.reference_with(t, sin_cos);
        let turn = if self.angular_velocity == 0.0 { (0.0, 1.0) } else { sin_cos(self.angular_velocity * t) };
        Pose::from_sin_cos(p - self.pivot, self.pivot, turn)
    }

    /// Velocity at time `t` of the obstacle's material point that is at `q` (world frame).
    pub fn point_velocity(&self, t: f64, q: Vec2) -> Vec2 {
        let (p, v) = self.reference(t);
        v + (q - p).perp() * self.angular_velocity
    }
}
