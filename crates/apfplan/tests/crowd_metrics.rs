//! Crowd metrics (`metrics::crowd_metrics`): min separation, intrusions into the personal
//! space, time to goal, path irregularity — by hand on small cases and as properties.

use apfplan::geometry::Vec2;
use apfplan::metrics::{crowd_metrics, path_irregularity, total_heading_change, DEFAULT_PERSONAL_SPACE};
use apfplan::planner::{plan, PlanResult, Preset, Status};
use apfplan::Scenario;
use proptest::prelude::*;
use std::f64::consts::PI;

fn v(x: f64, y: f64) -> Vec2 {
    Vec2::new(x, y)
}

fn scene(text: &str) -> Scenario {
    Scenario::from_text(text).unwrap_or_else(|e| panic!("{e}\n{text}"))
}

/// One agent, a disc of radius 0.25 standing at (5, 1) from t = 1 to t = 3 (absent otherwise).
const ONE_AGENT: &str = "version: 1
workspace: {bounds: [[0, -5], [10, 5]]}
robot: {start: [0.5, 0], goal: [9.5, 0], radius: 0.25}
obstacles:
  - {shape: circle, center: [5, 1], radius: 0.25, motion: {kind: trajectory, samples: [[1, 5, 1], [3, 5, 1]]}}
";

/// The plan of `sc` with its path, status and clock replaced.
fn result_with(sc: &Scenario, path: Vec<Vec2>, status: Status, time_step: f64) -> PlanResult {
    let mut r = plan(&sc.problem(Some(Preset::Paper), None).unwrap());
    r.path = path;
    r.status = status;
    r.time_step = time_step;
    r
}

#[test]
fn separation_and_intrusions_by_hand() {
    let sc = scene(ONE_AGENT);
    // Points at t = 0, 1, 2, 3, 4 along y = 0 at x = 3, 4, 5, 6, 7.
    let path: Vec<Vec2> = (0..5).map(|k| v(3.0 + k as f64, 0.0)).collect();
    let r = result_with(&sc, path, Status::Reached, 1.0);
    let m = crowd_metrics(&r, &sc.world, sc.goal, sc.radius, DEFAULT_PERSONAL_SPACE).expect("one agent");
    assert_eq!(m.agents, 1);
    // t = 2: centre distance 1, separation 1 − 0.25 − 0.25 = 0.5; t = 1, 3: √2 − 0.5; t = 0, 4 absent.
    assert_eq!(m.min_separation, Some(0.5));
    assert_eq!(m.intrusion_steps, 0, "0.5 is not inside a personal space of 0.5");
    let m = crowd_metrics(&r, &sc.world, sc.goal, sc.radius, 0.51).unwrap();
    assert_eq!((m.intrusion_steps, m.intrusion_time, m.intrusion_fraction), (1, 1.0, 0.2));
    let m = crowd_metrics(&r, &sc.world, sc.goal, sc.radius, 2.0).unwrap();
    assert_eq!(m.intrusion_steps, 3);
    assert_eq!(m.time_to_goal, Some(4.0));
    // A half-second clock: the same points at t = 0 … 2 (absent at t = 0, 0.5; at t = 1 the
    // robot is at x = 5, under the agent).
    let r = result_with(&sc, r.path.clone(), Status::Collision, 0.5);
    let m = crowd_metrics(&r, &sc.world, sc.goal, sc.radius, 2.0).unwrap();
    assert_eq!(m.time_to_goal, None);
    assert_eq!(m.intrusion_steps, 3);
    assert_eq!(m.intrusion_time, 1.5);
    assert_eq!(m.min_separation, Some(0.5));
    let m = crowd_metrics(&r, &sc.world, sc.goal, sc.radius, 0.6).unwrap();
    assert_eq!(m.intrusion_steps, 1);
}

#[test]
fn no_agents_is_none_and_an_agent_never_present_has_no_separation() {
    let statics = scene("version: 1\nworkspace: {bounds: [[0, 0], [10, 10]]}\nrobot: {start: [1, 1], goal: [9, 9]}\nobstacles:\n  - {shape: circle, center: [5, 5], radius: 1}\n");
    let r = plan(&statics.problem(None, None).unwrap());
    assert_eq!(crowd_metrics(&r, &statics.world, statics.goal, statics.radius, 0.5), None);
    let sc = scene(ONE_AGENT);
    let r = result_with(&sc, vec![v(1.0, 0.0), v(2.0, 0.0)], Status::MaxSteps, 0.1);
    let m = crowd_metrics(&r, &sc.world, sc.goal, sc.radius, 0.5).unwrap();
    assert_eq!(m.min_separation, None);
    assert_eq!((m.intrusion_steps, m.intrusion_time, m.intrusion_fraction, m.time_to_goal), (0, 0.0, 0.0, None));
    let r = result_with(&sc, vec![], Status::MaxSteps, 0.1);
    let m = crowd_metrics(&r, &sc.world, sc.goal, sc.radius, 0.5).unwrap();
    assert_eq!((m.intrusion_fraction, m.path_irregularity), (0.0, 0.0));
}

#[test]
fn path_irregularity_by_hand() {
    assert_eq!(path_irregularity(&[v(0.0, 0.0), v(1.0, 0.0), v(3.0, 0.0)], v(3.0, 0.0)), 0.0);
    // An L to (1, 1): 45° off the goal direction at the start, then a right angle, over length 2.
    let l = path_irregularity(&[v(0.0, 0.0), v(1.0, 0.0), v(1.0, 0.0), v(1.0, 1.0)], v(1.0, 1.0));
    assert!((l - (PI / 4.0 + PI / 2.0) / 2.0).abs() < 1e-12, "{l}");
    // Straight but away from the goal: the initial turn counts.
    assert!((path_irregularity(&[v(0.0, 0.0), v(0.0, 2.0)], v(1.0, 0.0)) - PI / 4.0).abs() < 1e-12);
    assert_eq!(path_irregularity(&[v(1.0, 1.0)], v(0.0, 0.0)), 0.0);
}

proptest! {
    /// At least the total heading change per length, invariant under rotation and
    /// translation, and scaled by 1/s when the path is scaled by s.
    #[test]
    fn path_irregularity_properties(
        pts in prop::collection::vec((-10.0f64..10.0, -10.0f64..10.0), 2..12),
        goal in (-10.0f64..10.0, -10.0f64..10.0),
        angle in -3.0f64..3.0, s in 0.1f64..10.0, shift in (-5.0f64..5.0, -5.0f64..5.0),
    ) {
        let path: Vec<Vec2> = pts.iter().map(|&(x, y)| v(x, y)).collect();
        let g = v(goal.0, goal.1);
        let pi = path_irregularity(&path, g);
        let length = apfplan::metrics::path_length(&path);
        prop_assume!(length > 1e-6);
        prop_assert!(pi.is_finite() && pi >= 0.0);
        prop_assert!(pi + 1e-12 >= total_heading_change(&path) / length);
        let (c, sn) = (angle.cos(), angle.sin());
        let tf = |p: Vec2| v(c * p.x - sn * p.y, sn * p.x + c * p.y) * s + v(shift.0, shift.1);
        let moved: Vec<Vec2> = path.iter().map(|&p| tf(p)).collect();
        let pm = path_irregularity(&moved, tf(g));
        prop_assert!((pm * s - pi).abs() <= 1e-6 * (1.0 + pi), "{pm} × {s} vs {pi}");
    }
}
