//! The `robot:` section's kinematics → [`Robot`] and the initial heading: every number in a
//! documented finite range, each error one line naming the field (and its line).
//!
//! Ranges (L: the workspace diagonal): `max_speed` in (0, 10⁶·L] units/s, `max_accel` in
//! (0, 10⁹·L] units/s², `max_yaw_rate` in (0, 10⁶] deg/s, `max_yaw_accel` in (0, 10⁹] deg/s²,
//! `heading` in [−360, 360] degrees. The limits apply only to `kinematics: diff-drive`.

use super::schema::{KinematicsKind, RobotSpec};
use super::validate::show;
use super::ScenarioError;
use crate::planner::{DiffDrive, Kinematics, PlannerParams, Robot};
use crate::yaml::Spanned;

/// `v` in (0, `hi`] (or [lo, hi] with `closed`), with the line of the field.
fn ranged(path: &str, s: &Spanned<f64>, lo: f64, hi: f64, closed: bool) -> Result<f64, ScenarioError> {
    let v = s.value;
    let ok = v.is_finite() && v <= hi && if closed { v >= lo } else { v > lo };
    if !ok {
        let open = if closed { "[" } else { "(" };
        return Err(ScenarioError::new(path, format!("must be in {open}{}, {}], got {}", show(lo), show(hi), show(v))).at_line(s.referenced.line()));
    }
    Ok(v)
}

impl RobotSpec {
    /// The robot for the planner `params` (a unicycle's defaults follow its step) in a world
    /// of diagonal `diagonal` and `time_step`, and the initial heading in radians.
    pub fn resolve(&self, params: &PlannerParams, time_step: f64, diagonal: f64) -> Result<(Robot, f64), ScenarioError> {
        let radius = self.radius.as_ref().map_or(0.0, |s| s.value);
        let heading = match &self.heading {
            Some(h) => ranged("robot.heading", h, -360.0, 360.0, true)?.to_radians(),
            None => {
                let d = [self.goal.value[0] - self.start.value[0], self.goal.value[1] - self.start.value[1]];
                d[1].atan2(d[0])
            }
        };
        let kind = self.kinematics.as_ref().map_or(KinematicsKind::Holonomic, |k| k.value);
        let limits =
            [("max_speed", &self.max_speed), ("max_yaw_rate", &self.max_yaw_rate), ("max_accel", &self.max_accel), ("max_yaw_accel", &self.max_yaw_accel)];
        if kind == KinematicsKind::Holonomic {
            if let Some((name, Some(s))) = limits.iter().find(|(_, s)| s.is_some()) {
                return Err(ScenarioError::new(format!("robot.{name}"), "applies only to `kinematics: diff-drive`").at_line(s.referenced.line()));
            }
            return Ok((Robot::holonomic(radius), heading));
        }
        let get = |path: &str, s: &Option<Spanned<f64>>, hi: f64| s.as_ref().map(|s| ranged(path, s, 0.0, hi, false)).transpose();
        let max_speed = get("robot.max_speed", &self.max_speed, 1e6 * diagonal)?.unwrap_or(params.step / time_step);
        let max_yaw_rate = get("robot.max_yaw_rate", &self.max_yaw_rate, 1e6)?.unwrap_or(90.0).to_radians();
        let max_accel = get("robot.max_accel", &self.max_accel, 1e9 * diagonal)?.unwrap_or(max_speed / time_step);
        let max_yaw_accel = get("robot.max_yaw_accel", &self.max_yaw_accel, 1e9)?.map_or(max_yaw_rate / time_step, f64::to_radians);
        Ok((Robot { radius, kinematics: Kinematics::DiffDrive(DiffDrive { max_speed, max_yaw_rate, max_accel, max_yaw_accel }) }, heading))
    }
}
