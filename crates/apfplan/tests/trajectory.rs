//! Recorded trajectories (`motion: {kind: trajectory, samples, outside}`): interpolation,
//! absence outside the samples (field, clearance and swept test ignore the obstacle then),
//! validation errors with the sample's line, and the exact swept test against dense time
//! sampling.

use apfplan::field::{evaluate_field_at, FieldTerms};
use apfplan::geometry::{Circle, Polygon, Shape, Vec2};
use apfplan::planner::{plan, Preset, Status};
use apfplan::world::{Contact, ObstacleMotion, Path, Pose, PoseCache, World};
use apfplan::Scenario;
use proptest::prelude::*;

fn v(x: f64, y: f64) -> Vec2 {
    Vec2::new(x, y)
}

fn scene(text: &str) -> Scenario {
    Scenario::from_text(text).unwrap_or_else(|e| panic!("{e}\n{text}"))
}

fn error(text: &str) -> String {
    match Scenario::from_text(text) {
        Ok(_) => panic!("accepted:\n{text}"),
        Err(e) => e.to_string(),
    }
}

/// A disc of radius 1 walking (10, 50) → (50, 50) → (50, 90) from t = 2 to t = 6 (speed 20,
/// then 10), in a 100 × 100 workspace.
fn walker(outside: &str) -> String {
    format!(
        "version: 1
workspace: {{bounds: [[0, 0], [100, 100]]}}
robot: {{start: [90, 10], goal: [95, 95], radius: 0.5}}
obstacles:
  - shape: circle
    center: [10, 50]
    radius: 1
    motion:
      kind: trajectory
      outside: {outside}
      samples:
        - [2, 10, 50]
        - [4, 50, 50]
        - [6, 50, 70]
"
    )
}

fn centre(w: &World, t: f64) -> Vec2 {
    let m = w.motion(0).expect("moves");
    m.pose(t).to_world(m.pivot)
}

#[test]
fn samples_are_hit_exactly_and_interpolated_linearly() {
    let sc = scene(&walker("hold"));
    let w = &sc.world;
    assert_eq!(centre(w, 2.0), v(10.0, 50.0));
    assert_eq!(centre(w, 4.0), v(50.0, 50.0));
    assert_eq!(centre(w, 6.0), v(50.0, 70.0));
    assert_eq!(centre(w, 3.0), v(30.0, 50.0));
    assert_eq!(centre(w, 5.5), v(50.0, 65.0));
    // Held outside.
    assert_eq!(centre(w, 0.0), v(10.0, 50.0));
    assert_eq!(centre(w, 100.0), v(50.0, 70.0));
    let m = w.motion(0).unwrap();
    assert_eq!(m.reference(3.0).1, v(20.0, 0.0));
    assert_eq!(m.reference(5.0).1, v(0.0, 10.0));
    assert_eq!(m.reference(7.0).1, Vec2::ZERO);
    assert_eq!(m.max_speed(), 20.0);
    assert_eq!(m.max_point_speed, 20.0);
    assert!(w.present_at(0.0)[0] && w.present_at(100.0)[0]);
}

#[test]
fn an_absent_trajectory_exists_only_between_its_first_and_last_sample() {
    let sc = scene(&walker("absent"));
    let w = &sc.world;
    let m = w.motion(0).unwrap();
    for (t, there) in [(0.0, false), (1.999, false), (2.0, true), (4.0, true), (6.0, true), (6.001, false), (50.0, false)] {
        assert_eq!(m.present(t), there, "t = {t}");
        assert_eq!(m.pose(t).is_absent(), !there, "t = {t}");
        assert_eq!(w.present_at(t), vec![there]);
    }
    // Drawn at the end sample when absent.
    assert_eq!(w.shapes_at(0.0)[0].distance(v(10.0, 50.0)).0, -1.0);
    assert_eq!(w.shapes_at(9.0)[0].distance(v(50.0, 70.0)).0, -1.0);
    // Default `outside` is absent.
    let default = scene(&walker("absent").replace("      outside: absent\n", ""));
    assert!(!default.world.motion(0).unwrap().present(0.0));
}

#[test]
fn clearance_and_field_ignore_an_absent_obstacle() {
    let sc = scene(&walker("absent"));
    let w = &sc.world;
    let p = v(10.0, 52.0);
    let params = sc.problem(Some(Preset::Paper), None).unwrap().params.field;
    let empty = World::new(w.lo, w.hi, w.walls, Vec::new());
    for t in [0.0, 1.0, 7.0] {
        let mut poses = Vec::new();
        w.poses_at(t, &mut poses);
        assert_eq!(w.clearance_posed(p, 0.5, &poses), (f64::INFINITY, None));
        assert_eq!(w.distance_posed(0, p, &poses), (f64::INFINITY, p));
        assert_eq!(w.segment_clearance(p, v(12.0, 50.0), 0.5, &poses), empty.segment_clearance(p, v(12.0, 50.0), 0.5, &[]));
        let s = evaluate_field_at(&params, w, &mut PoseCache::at(w, t), t, 0.5, sc.goal, p, &FieldTerms::NONE);
        let e = evaluate_field_at(&params, &empty, &mut PoseCache::at(&empty, t), t, 0.5, sc.goal, p, &FieldTerms::NONE);
        assert_eq!((s.potential, s.gradient, s.clearance, s.nearest), (e.potential, e.gradient, e.clearance, e.nearest), "t = {t}");
    }
    // Present at t = 2: 2 − 1 − 0.5 = 0.5 clear.
    let s = evaluate_field_at(&params, w, &mut PoseCache::at(w, 2.0), 2.0, 0.5, sc.goal, p, &FieldTerms::NONE);
    assert_eq!(s.clearance, 0.5);
    assert_eq!(s.nearest, Some(0));
}

#[test]
fn a_stale_absent_pose_does_not_hide_the_obstacle_once_it_appears() {
    let sc = scene(&walker("absent"));
    let w = &sc.world;
    let params = sc.problem(Some(Preset::Paper), None).unwrap().params.field;
    let p = v(10.0, 52.0);
    let mut cache = PoseCache::at(w, 0.0);
    for t in [0.0, 0.0, 1.0, 1.5, 2.0, 2.05, 3.0, 7.0, 7.0, 3.0, 2.0] {
        let s = evaluate_field_at(&params, w, &mut cache, t, 0.5, sc.goal, p, &FieldTerms::NONE);
        let fresh = evaluate_field_at(&params, w, &mut PoseCache::at(w, t), t, 0.5, sc.goal, p, &FieldTerms::NONE);
        assert_eq!(s.clearance, fresh.clearance, "t = {t}");
        assert_eq!(s.gradient, fresh.gradient, "t = {t}");
    }
}

#[test]
fn the_swept_test_sees_an_obstacle_appear_and_disappear() {
    let sc = scene(&walker("absent"));
    let w = &sc.world;
    // The robot stands at the first sample from t = 1 to t = 3: the disc appears on it at t = 2.
    let a = v(10.0, 50.0);
    let hit = w.swept_contact_during(a, a, 0.5, f64::NEG_INFINITY, &mut PoseCache::at(w, 1.0), 1.0, 2.0).expect("appears on the robot");
    assert_eq!(hit.contact, Contact::Obstacle(0));
    assert_eq!(hit.time, 2.0);
    // Before it appears, nothing; after it disappeared, nothing (the held version is hit).
    assert!(w.swept_contact_during(a, a, 0.5, f64::NEG_INFINITY, &mut PoseCache::at(w, 0.0), 0.0, 1.9).is_none());
    let end = v(50.0, 70.0);
    assert!(w.swept_contact_during(end, end, 0.5, f64::NEG_INFINITY, &mut PoseCache::at(w, 6.5), 6.5, 1.0).is_none());
    let held = scene(&walker("hold"));
    assert!(held.world.swept_contact_during(end, end, 0.5, f64::NEG_INFINITY, &mut PoseCache::at(&held.world, 6.5), 6.5, 1.0).is_some());
    // Crossing its path between two samples: the disc passes x = 30 at t = 3 exactly.
    let hit = w.swept_contact_during(v(30.0, 40.0), v(30.0, 60.0), 0.0, f64::NEG_INFINITY, &mut PoseCache::at(w, 2.0), 2.0, 2.0).expect("crossing");
    // Robot y(t) = 40 + 10 (t − 2), disc x(t) = 10 + 20 (t − 2): first within 1 at t ≈ 2.95.
    let f = |t: f64| v(10.0 + 20.0 * (t - 2.0), 50.0).distance(v(30.0, 40.0 + 10.0 * (t - 2.0))) - 1.0;
    assert!(f(hit.time).abs() < 1e-9, "separation {} at {}", f(hit.time), hit.time);
    assert!(f(hit.time - 1e-6) > 0.0);
}

#[test]
fn bad_samples_are_one_line_errors_with_the_sample_and_its_line() {
    let base = walker("absent");
    let cases = [
        ("        - [4, 50, 50]\n", "        - [1, 50, 50]\n", "line 13: obstacles[0].motion.samples[1][0]: times must increase strictly: 1 follows 2"),
        ("        - [4, 50, 50]\n", "        - [2, 50, 50]\n", "line 13: obstacles[0].motion.samples[1][0]: times must increase strictly"),
        ("        - [6, 50, 70]\n", "        - [6, .nan, 70]\n", "line 14: obstacles[0].motion.samples[2][1]: must be a finite number"),
        ("        - [6, 50, 70]\n", "        - [.inf, 50, 70]\n", "line 14: obstacles[0].motion.samples[2][0]: must be a finite number"),
        ("        - [6, 50, 70]\n", "        - [6, 50, 1e13]\n", "line 14: obstacles[0].motion.samples[2][2]: must be within"),
        ("        - [6, 50, 70]\n", "        - [4.000000000001, 50, 70]\n", "line 14: obstacles[0].motion.samples[2]: moves at"),
        ("        - [6, 50, 70]\n", "        - [6, 50]\n", "obstacles[0].motion.samples[2]"),
        ("      outside: absent\n", "      outside: sometimes\n", "obstacles[0].motion.outside"),
        ("      outside: absent\n", "      angular_velocity: 10\n", "obstacles[0].motion.angular_velocity: does not apply to `trajectory` motion"),
    ];
    for (from, to, want) in cases {
        assert!(base.contains(from));
        let e = error(&base.replacen(from, to, 1));
        assert!(e.contains(want), "got `{e}`, want `{want}`");
        assert!(!e.contains('\n'));
    }
    let none = base.split("      samples:").next().unwrap().to_string() + "      samples: []\n";
    assert!(error(&none).contains("obstacles[0].motion.samples: a trajectory needs at least 1 sample"));
    let missing = base.split("      samples:").next().unwrap().to_string();
    assert!(error(&missing).contains("obstacles[0].motion.samples: `trajectory` motion needs `samples`"));
    let wrong = base.replace("kind: trajectory", "kind: linear\n      velocity: [1, 0]");
    assert!(error(&wrong).contains("obstacles[0].motion.samples: does not apply to `linear` motion"));
}

#[test]
fn one_sample_is_a_standing_obstacle_that_exists_only_at_that_instant_when_absent() {
    let text = "version: 1
workspace: {bounds: [[0, 0], [100, 100]]}
robot: {start: [90, 10], goal: [95, 95]}
obstacles:
  - {shape: circle, center: [0, 0], radius: 1, motion: {kind: trajectory, samples: [[3, 20, 20]], outside: hold}}
  - {shape: circle, center: [0, 0], radius: 1, motion: {kind: trajectory, samples: [[3, 40, 40]]}}
";
    let sc = scene(text);
    let w = &sc.world;
    assert_eq!(centre(w, 0.0), v(20.0, 20.0));
    assert_eq!(w.present_at(2.0), vec![true, false]);
    assert_eq!(w.present_at(3.0), vec![true, true]);
    assert_eq!(w.motion(1).unwrap().max_speed(), 0.0);
    let a = v(40.0, 40.0);
    assert_eq!(w.swept_contact_during(a, a, 0.0, f64::NEG_INFINITY, &mut PoseCache::at(w, 2.0), 2.0, 2.0).map(|h| h.time), Some(3.0));
}

#[test]
fn the_start_is_checked_against_the_obstacles_at_t_0() {
    // Written on the start, but the trajectory is elsewhere at t = 0: accepted.
    let text = "version: 1
workspace: {bounds: [[0, 0], [100, 100]]}
robot: {start: [10, 10], goal: [95, 95]}
obstacles:
  - {shape: circle, center: [10, 10], radius: 2, motion: {kind: trajectory, samples: [[0, 50, 50], [10, 60, 50]]}}
";
    scene(text);
    // A trajectory on the start at t = 0: refused.
    let e = error(&text.replace("[0, 50, 50]", "[0, 10, 11]"));
    assert!(e.contains("robot.start") && e.contains("obstacles[0]"), "{e}");
    // Absent at t = 0 (first sample later): accepted even where it will be.
    scene(&text.replace("[0, 50, 50]", "[1, 10, 11]"));
}

#[test]
fn a_trajectory_round_trips_through_yaml() {
    let sc = scene(&walker("hold"));
    let again = scene(&sc.to_yaml());
    assert_eq!(again.world, sc.world);
    let json = sc.to_json();
    assert_eq!(json["obstacles"][0]["motion"]["samples"][1], serde_json::json!([4.0, 50.0, 50.0]));
    assert_eq!(json["obstacles"][0]["motion"]["outside"], "hold");
}

#[test]
fn a_plan_among_recorded_walkers_never_passes_through_one() {
    // Pedestrians crossing the robot's row at different times, some appearing mid-way.
    let mut text = String::from("version: 1\nworkspace: {bounds: [[0, 0], [20, 10]]}\nrobot: {start: [1, 5], goal: [19, 5], radius: 0.3}\ntime_step: 0.1\nplanner: {step: 0.12}\nobstacles:\n");
    for j in 0..8 {
        let x = 3.0 + 2.0 * j as f64;
        let t0 = 0.4 * j as f64;
        text += &format!(
            "  - {{shape: circle, center: [{x}, 0.5], radius: 0.3, motion: {{kind: trajectory, samples: [[{t0}, {x}, 0.5], [{}, {}, 9.5], [{}, {x}, 9.5]]}}}}\n",
            t0 + 6.0,
            x + 0.5,
            t0 + 9.0
        );
    }
    let sc = scene(&text);
    for preset in Preset::ALL {
        let r = plan(&sc.problem(Some(preset), None).unwrap());
        let dt = sc.world.time_step;
        let upto = if r.status == Status::Collision { r.path.len() - 1 } else { r.path.len() };
        // Dense separation along the path up to the step that collided (if any).
        for (k, s) in r.path[..upto].windows(2).enumerate() {
            for j in 0..=50 {
                let t = (k as f64 + j as f64 / 50.0) * dt;
                let p = s[0] + (s[1] - s[0]) * (j as f64 / 50.0);
                for i in 0..sc.world.obstacles.len() {
                    let m = sc.world.motion(i).unwrap();
                    if m.present(t) {
                        let d = sc.world.obstacles[i].distance(m.pose(t).to_local(p)).0 - sc.radius;
                        assert!(d > -1e-9, "{preset:?}: step {k} passes through walker {i} at t = {t} ({d})");
                    }
                }
            }
        }
        assert!(r.min_clearance.is_finite());
    }
}

// ---------------------------------------------------------------------------------------
// Against dense time sampling
// ---------------------------------------------------------------------------------------

/// Signed distance between the robot's centre (moving from `a` at `t0` to `b` at `t0 + dt`)
/// and the obstacle at time `t` (+∞ while it is absent).
fn distance_at(w: &World, a: Vec2, b: Vec2, t0: f64, dt: f64, t: f64) -> f64 {
    let m = w.motion(0).unwrap();
    if !m.present(t) {
        return f64::INFINITY;
    }
    let p = a + (b - a) * ((t - t0) / dt);
    w.obstacles[0].distance(m.pose(t).to_local(p)).0
}

fn dense_min(w: &World, a: Vec2, b: Vec2, t0: f64, dt: f64, n: usize) -> (f64, f64) {
    // The step's own instants plus the lifetime's ends and the knots inside it (where an
    // obstacle appears on the robot, or a contact is only touched at a corner).
    let m = w.motion(0).unwrap();
    let mut ts: Vec<f64> = (0..=n).map(|j| t0 + dt * j as f64 / n as f64).collect();
    ts.extend(m.knots().unwrap().iter().copied().filter(|&k| k >= t0 && k <= t0 + dt));
    ts.into_iter().map(|t| (distance_at(w, a, b, t0, dt, t), t)).fold((f64::INFINITY, 0.0), |m, x| if x.0 < m.0 { x } else { m })
}

fn trajectory_world(kind: u8, c: Vec2, size: f64, times: &[f64], offsets: &[(f64, f64)], hold: bool) -> World {
    let shape = match kind % 3 {
        0 => Shape::Circle(Circle { center: c, radius: size }),
        1 => Shape::Polygon(Box::new(Polygon::rectangle(c, [size * 4.0, size * 0.5], 20.0))),
        _ => Shape::Polygon(Box::new(Polygon::new(vec![c + v(-size, -size), c + v(size * 1.5, -size * 0.5), c + v(0.0, size)]))),
    };
    let pivot = match &shape {
        Shape::Circle(ci) => ci.center,
        Shape::Polygon(p) => p.vertex_centroid(),
    };
    let points: Vec<Vec2> = offsets.iter().map(|&(x, y)| c + v(x, y)).collect();
    let extent = pivot.distance(shape.bound_center()) + shape.bound_radius();
    let m = ObstacleMotion::new(Path::Trajectory { times: times.to_vec(), points, hold }, 0.0, pivot, extent, v(-1e3, -1e3), v(1e3, 1e3));
    let mut w = World::new(v(-1000.0, -1000.0), v(1000.0, 1000.0), false, vec![shape]);
    w.motions = vec![Some(m)];
    w
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 500, ..ProptestConfig::default() })]

    /// Conservative (dense sampling's overlap is always found) and exact (the reported time
    /// is a contact, and no earlier instant overlaps), with the step anywhere relative to the
    /// samples: before, across the first or last, spanning many.
    #[test]
    fn the_trajectory_swept_test_agrees_with_dense_time_sampling(
        kind in 0u8..3, cx in 40.0f64..60.0, cy in 40.0f64..60.0, size in 0.3f64..4.0,
        gaps in prop::collection::vec(0.01f64..3.0, 1..8),
        first in -2.0f64..4.0,
        offsets in prop::collection::vec((-15.0f64..15.0, -15.0f64..15.0), 8),
        hold in any::<bool>(),
        ax in 35.0f64..65.0, ay in 35.0f64..65.0, step_x in -4.0f64..4.0, step_y in -4.0f64..4.0,
        r in 0.0f64..2.0, t0 in -3.0f64..10.0, dt in prop_oneof![Just(1.0f64), 0.01f64..5.0],
    ) {
        let mut times = vec![first];
        for g in &gaps {
            times.push(times.last().unwrap() + g);
        }
        let w = trajectory_world(kind, v(cx, cy), size, &times, &offsets[..times.len()], hold);
        let (a, b) = (v(ax, ay), v(ax + step_x, ay + step_y));
        let hit = w.swept_contact_during(a, b, r, f64::NEG_INFINITY, &mut PoseCache::at(&w, t0), t0, dt);
        let (dmin, tmin) = dense_min(&w, a, b, t0, dt, 20_000);
        if dmin < r - 1e-9 {
            prop_assert!(hit.is_some(), "dense sampling finds separation {} at t = {tmin}, the swept test nothing", dmin - r);
        }
        if let Some(h) = hit {
            prop_assert_eq!(h.contact, Contact::Obstacle(0));
            prop_assert!(h.time >= t0 - 1e-12 && h.time <= t0 + dt + 1e-12, "time {} outside the step", h.time);
            prop_assert!(h.clearance <= 0.0);
            let d = distance_at(&w, a, b, t0, dt, h.time);
            prop_assert!(d <= r + 1e-6, "contact reported at t = {} where the separation is {} (dense minimum {} at {tmin})", h.time, d - r, dmin - r);
            // The first contact: dense sampling finds no overlap clearly before it.
            prop_assert!(!(dmin < r - 1e-6 && tmin < h.time - 1e-6 * dt.max(1.0)), "overlap {} at t = {tmin} before the reported {}", dmin - r, h.time);
        }
        // The cheap rejection with the real clearance at a gives the same answer.
        let mut poses = Vec::new();
        w.poses_at(t0, &mut poses);
        let c = w.clearance_posed(a, r, &poses).0;
        let again = w.swept_contact_during(a, b, r, c, &mut PoseCache::at(&w, t0), t0, dt);
        prop_assert_eq!(again.is_some(), hit.is_some());
    }

    /// The pose cache (pieces, stale bounds) gives the exact poses whatever the order of times.
    #[test]
    fn cached_poses_equal_exact_poses(
        gaps in prop::collection::vec(0.05f64..3.0, 1..6),
        offsets in prop::collection::vec((-15.0f64..15.0, -15.0f64..15.0), 6),
        hold in any::<bool>(),
        ts in prop::collection::vec(-2.0f64..15.0, 1..30),
    ) {
        let mut times = vec![0.0];
        for g in &gaps {
            times.push(times.last().unwrap() + g);
        }
        let w = trajectory_world(0, v(50.0, 50.0), 1.0, &times, &offsets[..times.len()], hold);
        let mut cache = PoseCache::at(&w, ts[0]);
        for &t in &ts {
            let exact = w.motion(0).unwrap().pose(t);
            let cached = cache.exact(&w, 0, t);
            prop_assert_eq!(cached.is_absent(), exact.is_absent());
            if !exact.is_absent() {
                prop_assert!(cached.translation.distance(exact.translation) < 1e-9, "t = {}: {:?} vs {:?}", t, cached, exact);
            }
            prop_assert!(exact != Pose::IDENTITY || !exact.is_absent());
        }
    }
}
