//! The robot's kinematics: holonomic (it moves along any displacement, today's planner), or a
//! unicycle / differential drive with limits on the forward speed v, the yaw rate ω and their
//! accelerations; the heading controller that turns the field's displacement into (v, ω); the
//! exact integration of a command over one period (an arc) and the chords that the swept
//! collision test checks it as.
//!
//! Heading controller (docs/theory.md, "The online controller"): with the heading error
//! e = wrap(atan2(d) − θ) toward the wanted displacement d over the period T,
//! ω* = sign(e)·min(|e|/T, √(2·α_max·|e|)) (turn onto the heading within a period, braking so
//! that the yaw stops there), and v* = min(v_max, |d|/T, √(2·a_max·ρ_g))·max(0, cos e) (slow for
//! sharp turns, turn in place beyond 90°, brake to stop at the goal). Both are then clipped to
//! their limits and to what the accelerations allow from the current (v, ω).

use crate::geometry::Vec2;

/// Limits of a differential-drive (unicycle) robot; all positive and finite.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DiffDrive {
    /// Forward speed v ∈ [0, max_speed] (it does not reverse).
    pub max_speed: f64,
    /// |ω| ≤ max_yaw_rate (rad/s).
    pub max_yaw_rate: f64,
    /// |Δv| ≤ max_accel·T per period.
    pub max_accel: f64,
    /// |Δω| ≤ max_yaw_accel·T per period.
    pub max_yaw_accel: f64,
}

/// How the robot moves.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Kinematics {
    /// Any displacement (the planner's step along the field).
    Holonomic,
    /// A unicycle: forward speed and yaw rate only.
    DiffDrive(DiffDrive),
}

impl Kinematics {
    pub fn name(&self) -> &'static str {
        match self {
            Kinematics::Holonomic => "holonomic",
            Kinematics::DiffDrive(_) => "diff-drive",
        }
    }
}

/// A disc robot.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Robot {
    pub radius: f64,
    pub kinematics: Kinematics,
}

impl Robot {
    pub fn holonomic(radius: f64) -> Self {
        Robot { radius, kinematics: Kinematics::Holonomic }
    }
}

/// A velocity command for one period: the world-frame velocity, and for a unicycle its forward
/// speed and yaw rate (a holonomic robot: speed |velocity|, yaw rate 0).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Command {
    pub velocity: Vec2,
    pub speed: f64,
    pub yaw_rate: f64,
}

/// `a` wrapped into (−π, π].
pub fn wrap_angle(a: f64) -> f64 {
    let t = std::f64::consts::TAU;
    let w = a - t * ((a + std::f64::consts::PI) / t).floor();
    if w <= -std::f64::consts::PI {
        w + t
    } else {
        w
    }
}

/// `v` clipped to [lo, hi] ∩ [−bound, bound] where lo..hi is what the acceleration allows from
/// `current`; when the two do not meet (a measured value beyond the bound) the bound wins.
fn limited(v: f64, current: f64, step: f64, lo_bound: f64, bound: f64) -> f64 {
    let lo = (current - step).max(lo_bound);
    let hi = (current + step).min(bound);
    if lo > hi {
        return if current > bound { bound } else { lo_bound };
    }
    v.clamp(lo, hi)
}

impl DiffDrive {
    /// The heading controller (module doc): the command toward the displacement `d` over the
    /// period `period` from heading `heading` at speed `speed` and yaw rate `yaw_rate`, with the
    /// goal `goal_distance` away.
    pub fn command(&self, d: Vec2, heading: f64, speed: f64, yaw_rate: f64, period: f64, goal_distance: f64) -> (f64, f64) {
        let len = d.norm();
        let e = if len > 0.0 { wrap_angle(d.y.atan2(d.x) - heading) } else { 0.0 };
        let w_want = e.signum() * (e.abs() / period).min((2.0 * self.max_yaw_accel * e.abs()).sqrt());
        let v_want = (len / period).min(self.max_speed).min((2.0 * self.max_accel * goal_distance).sqrt()) * e.cos().max(0.0);
        let v = limited(v_want, speed, self.max_accel * period, 0.0, self.max_speed);
        let w = limited(w_want, yaw_rate, self.max_yaw_accel * period, -self.max_yaw_rate, self.max_yaw_rate);
        (v, w)
    }
}

/// sin(x)/x, exact at 0.
fn sinc(x: f64) -> f64 {
    if x.abs() < 1e-4 {
        1.0 - x * x / 6.0
    } else {
        x.sin() / x
    }
}

/// The pose after `tau` at constant (v, ω) from `p`, `heading`: the exact unicycle arc
/// (chord v·τ·sinc(φ/2) along θ + φ/2, φ = ω·τ; a straight line when ω = 0).
pub fn integrate(p: Vec2, heading: f64, v: f64, w: f64, tau: f64) -> (Vec2, f64) {
    let phi = w * tau;
    let chord = v * tau * sinc(0.5 * phi);
    let a = heading + 0.5 * phi;
    (Vec2::new(p.x + chord * a.cos(), p.y + chord * a.sin()), heading + phi)
}

/// Most chords an arc is checked as.
pub const MAX_CHORDS: usize = 64;

/// How the swept test sees one period's arc: `k` chords (equal time slices) and the sagitta
/// bound `s` (the farthest any arc point is from its chord, R·(1 − cos(φ/2k))); sweeping
/// each chord with the robot radius grown by `s` covers the real motion (conservative by at
/// most `s`). `k` is the least count with s ≤ `tol` and no chord turning more than π (the
/// sagitta bounds an arc's distance from its chord only up to a half turn), at most
/// [`MAX_CHORDS`]; past that (more than 64 half turns in one period) `s` is the diameter 2R.
pub fn arc_chords(v: f64, w: f64, tau: f64, tol: f64) -> (usize, f64) {
    let (len, phi) = ((v * tau).abs(), (w * tau).abs());
    if phi == 0.0 || len == 0.0 {
        return (1, 0.0);
    }
    // s_k ≈ len·φ/(8k²) for small angles.
    let by_tol = (len * phi / (8.0 * tol.max(f64::MIN_POSITIVE))).sqrt().ceil();
    let k = (by_tol.max((phi / std::f64::consts::PI).ceil()) as usize).clamp(1, MAX_CHORDS);
    if phi > std::f64::consts::PI * k as f64 {
        return (k, 2.0 * len / phi);
    }
    let half = phi / (4.0 * k as f64);
    // R·(1 − cos(φ/2k)) = (len/φ)·2·sin²(φ/4k), stable for small φ.
    (k, (len / phi) * 2.0 * half.sin() * half.sin())
}
