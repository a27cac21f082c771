//! Moving obstacles: the motion models (linear with bounce or stop, waypoints loop and
//! ping-pong, orbit, spin), world time, posed distances, planning among moving obstacles,
//! the swept test against fast obstacles, determinism, input validation and the
//! velocity-aware repulsion.

use apfplan::field::{evaluate_field_at, FieldParams, FieldTerms};
use apfplan::geometry::{Shape, Vec2};
use apfplan::planner::{plan, PlanResult, Preset, Status};
use apfplan::scenario::PlannerSpec;
use apfplan::world::{Contact, Pose, PoseCache, World};
use apfplan::Scenario;
use proptest::prelude::*;

// ---------------------------------------------------------------------------------------
// Helpers
// ---------------------------------------------------------------------------------------

const EPS: f64 = 1e-9;

/// A 100×100 workspace with the robot in a corner (out of the way of the obstacles) and the
/// given `obstacles:` entries (YAML lines, each starting with `  - `).
fn corner_scene(obstacles: &str) -> Scenario {
    let text = format!(
        "version: 1
workspace: {{bounds: [[0, 0], [100, 100]]}}
robot: {{start: [1.5, 98.5], goal: [98.5, 98.5], radius: 0.5}}
obstacles:
{obstacles}"
    );
    Scenario::from_text(&text).unwrap_or_else(|e| panic!("{e}\n{text}"))
}

/// The robot crosses a 100×100 workspace from (10, 50) to (90, 50), radius 1.
fn crossing_text(extra: &str, obstacles: &str) -> String {
    format!(
        "version: 1
workspace: {{bounds: [[0, 0], [100, 100]]}}
robot: {{start: [10, 50], goal: [90, 50], radius: 1}}
{extra}obstacles:
{obstacles}"
    )
}

fn crossing(extra: &str, obstacles: &str) -> Scenario {
    let text = crossing_text(extra, obstacles);
    Scenario::from_text(&text).unwrap_or_else(|e| panic!("{e}\n{text}"))
}

fn err(text: &str) -> String {
    Scenario::from_text(text).expect_err("should fail").to_string()
}

#[track_caller]
fn assert_close(a: Vec2, b: Vec2, tol: f64) {
    assert!(a.distance(b) <= tol, "{a:?} != {b:?} (tolerance {tol})");
}

#[track_caller]
fn assert_near(a: f64, b: f64, tol: f64) {
    assert!((a - b).abs() <= tol, "{a} != {b} (tolerance {tol})");
}

fn v(x: f64, y: f64) -> Vec2 {
    Vec2::new(x, y)
}

fn reference(sc: &Scenario, i: usize, t: f64) -> (Vec2, Vec2) {
    sc.world.motion(i).expect("obstacle moves").reference(t)
}

fn circle_center(s: &Shape) -> Vec2 {
    match s {
        Shape::Circle(c) => c.center,
        Shape::Polygon(_) => panic!("expected a circle"),
    }
}

fn polygon_vertices(s: &Shape) -> Vec<Vec2> {
    match s {
        Shape::Polygon(p) => p.vertices().to_vec(),
        Shape::Circle(_) => panic!("expected a polygon"),
    }
}

fn poses(world: &World, t: f64) -> Vec<Pose> {
    let mut out = Vec::new();
    world.poses_at(t, &mut out);
    out
}

fn run(sc: &Scenario, preset: Preset, over: Option<&PlannerSpec>) -> PlanResult {
    plan(&sc.problem(Some(preset), over).unwrap())
}

/// Least clearance over the path points, point k with the obstacles at time k·dt
/// (materialized shapes; the bounds too when they are walls).
fn clearance_along(world: &World, path: &[Vec2], radius: f64, dt: f64) -> f64 {
    path.iter()
        .enumerate()
        .map(|(k, &p)| {
            let obstacles = world.shapes_at(k as f64 * dt).iter().map(|s| s.distance(p).0 - radius).fold(f64::INFINITY, f64::min);
            let walls = if world.walls {
                [p.x - world.lo.x, world.hi.x - p.x, p.y - world.lo.y, world.hi.y - p.y].into_iter().fold(f64::INFINITY, f64::min) - radius
            } else {
                f64::INFINITY
            };
            obstacles.min(walls)
        })
        .fold(f64::INFINITY, f64::min)
}

// ---------------------------------------------------------------------------------------
// 1. Motion models
// ---------------------------------------------------------------------------------------

#[test]
fn linear_motion_inside_the_bounds_is_x0_plus_vt() {
    let sc = corner_scene("  - {shape: circle, center: [30, 40], radius: 2, motion: {kind: linear, velocity: [3, -2]}}\n");
    assert!(sc.world.is_dynamic());
    assert_eq!(sc.world.motions.len(), 1);
    for t in [0.0, 0.5, 2.0, 5.0, 10.0] {
        let (p, vel) = reference(&sc, 0, t);
        assert_close(p, v(30.0 + 3.0 * t, 40.0 - 2.0 * t), EPS);
        assert_close(vel, v(3.0, -2.0), EPS);
    }
    let shapes = sc.world.shapes_at(5.0);
    assert_close(circle_center(&shapes[0]), v(45.0, 30.0), EPS);
    let Shape::Circle(c) = &shapes[0] else { unreachable!() };
    assert_eq!(c.radius, 2.0);
    // The pose is a pure translation; the shape as written is the pose at t = 0.
    let pose = sc.world.motion(0).unwrap().pose(5.0);
    assert_close(pose.translation, v(15.0, -10.0), EPS);
    assert_near(pose.angle(), 0.0, EPS);
    assert_eq!(sc.world.shapes_at(0.0), sc.world.obstacles);
    // Max speed is |v|.
    assert_near(sc.world.motion(0).unwrap().max_speed(), 13f64.sqrt(), EPS);
}

#[test]
fn linear_motion_bounces_off_the_bounds() {
    let sc = corner_scene("  - {shape: circle, center: [50, 50], radius: 5, motion: {kind: linear, velocity: [10, 0]}}\n");
    let m = sc.world.motion(0).unwrap();
    // The reference range keeps the circle inside: x in [5, 95].
    assert_close(m.lo, v(5.0, 5.0), EPS);
    assert_close(m.hi, v(95.0, 95.0), EPS);
    let (p, vel) = m.reference(4.5);
    assert_close(p, v(95.0, 50.0), EPS);
    assert_near(vel.x, 10.0, EPS);
    let (p, vel) = m.reference(5.5);
    assert_close(p, v(85.0, 50.0), EPS);
    assert_near(vel.x, -10.0, EPS);
    assert_near(vel.y, 0.0, EPS);
    // Down to the lower bound and back up again.
    assert_close(m.reference(13.5).0, v(5.0, 50.0), EPS);
    let (p, vel) = m.reference(13.0);
    assert_close(p, v(10.0, 50.0), EPS);
    assert_near(vel.x, -10.0, EPS);
    let (p, vel) = m.reference(14.5);
    assert_close(p, v(15.0, 50.0), EPS);
    assert_near(vel.x, 10.0, EPS);
    // One full period (2·90/10 = 18 s) later it is back where it started.
    let (p, vel) = m.reference(18.0);
    assert_close(p, v(50.0, 50.0), 1e-9);
    assert_near(vel.x, 10.0, EPS);
    // The materialized circle never leaves the workspace.
    for k in 0..400 {
        let t = k as f64 * 0.137;
        let c = circle_center(&sc.world.shapes_at(t)[0]);
        assert!(c.x >= 5.0 - EPS && c.x <= 95.0 + EPS, "t={t}: {c:?}");
    }
}

#[test]
fn linear_bounds_of_a_rectangle_come_from_its_aabb() {
    // A 20×10 rectangle: its centre stays in x ∈ [10, 90], y ∈ [5, 95].
    let sc = corner_scene("  - {shape: rectangle, center: [50, 50], size: [20, 10], motion: {kind: linear, velocity: [10, -10]}}\n");
    let m = sc.world.motion(0).unwrap();
    assert_close(m.lo, v(10.0, 5.0), EPS);
    assert_close(m.hi, v(90.0, 95.0), EPS);
    // x: 50 → 90 at t = 4, then back to 80 at t = 5; y: 50 → 5 at t = 4.5, back to 10 at 5.
    let (p, vel) = m.reference(5.0);
    assert_close(p, v(80.0, 10.0), EPS);
    assert_close(vel, v(-10.0, 10.0), EPS);
    let verts = polygon_vertices(&sc.world.shapes_at(5.0)[0]);
    assert_close(verts[0], v(70.0, 5.0), EPS);
    assert_close(verts[2], v(90.0, 15.0), EPS);
}

#[test]
fn linear_motion_without_bounce_stops_at_the_bound() {
    let sc = corner_scene("  - {shape: circle, center: [50, 50], radius: 5, motion: {kind: linear, velocity: [10, 0], bounce: false}}\n");
    let m = sc.world.motion(0).unwrap();
    let (p, vel) = m.reference(4.0);
    assert_close(p, v(90.0, 50.0), EPS);
    assert_near(vel.x, 10.0, EPS);
    for t in [5.5, 10.0, 1000.0] {
        let (p, vel) = m.reference(t);
        assert_close(p, v(95.0, 50.0), EPS);
        assert_close(vel, Vec2::ZERO, 0.0);
    }
    // Bounce defaults to true.
    let bouncing = corner_scene("  - {shape: circle, center: [50, 50], radius: 5, motion: {kind: linear, velocity: [10, 0]}}\n");
    assert_ne!(bouncing.world.motion(0).unwrap().reference(5.5), m.reference(5.5));
}

#[test]
fn waypoints_loop_around_a_closed_square_and_translate_the_obstacle() {
    // The circle's centre (25, 50) is not points[0] = (20, 20): it keeps its offset (5, 30).
    let sc = corner_scene(
        "  - {shape: circle, center: [25, 50], radius: 2, motion: {kind: waypoints, points: [[20, 20], [30, 20], [30, 30], [20, 30]], speed: 5}}\n",
    );
    let off = v(5.0, 30.0);
    let cases = [
        (0.0, v(20.0, 20.0), v(5.0, 0.0)),
        (1.0, v(25.0, 20.0), v(5.0, 0.0)),
        (2.0, v(30.0, 20.0), v(0.0, 5.0)), // the 2nd point, turning
        (3.0, v(30.0, 25.0), v(0.0, 5.0)),
        (5.0, v(25.0, 30.0), v(-5.0, 0.0)),
        (7.0, v(20.0, 25.0), v(0.0, -5.0)), // on the closing edge back to the start
        (8.0, v(20.0, 20.0), v(5.0, 0.0)),  // back at the start after 40 / 5 s
        (9.0, v(25.0, 20.0), v(5.0, 0.0)),
        (17.0, v(25.0, 20.0), v(5.0, 0.0)),
    ];
    for (t, at, vel) in cases {
        let (p, pv) = reference(&sc, 0, t);
        assert_close(p, at + off, 1e-9);
        assert_close(pv, vel, 1e-9);
        assert_close(circle_center(&sc.world.shapes_at(t)[0]), at + off, 1e-9);
    }
    assert_near(sc.world.motion(0).unwrap().max_speed(), 5.0, EPS);
}

#[test]
fn waypoints_pingpong_returns_along_the_same_path() {
    // Collinear points: total length 30, speed 10.
    let sc = corner_scene(
        "  - {shape: circle, center: [10, 10], radius: 2, motion: {kind: waypoints, points: [[10, 10], [20, 10], [40, 10]], speed: 10, mode: pingpong}}\n",
    );
    let cases = [
        (1.5, v(25.0, 10.0), v(10.0, 0.0)),
        (3.0, v(40.0, 10.0), v(10.0, 0.0)), // total / speed: the last point
        (4.0, v(30.0, 10.0), v(-10.0, 0.0)),
        (5.5, v(15.0, 10.0), v(-10.0, 0.0)),
        (6.0, v(10.0, 10.0), v(10.0, 0.0)), // 2·total / speed: the first point
        (9.0, v(40.0, 10.0), v(10.0, 0.0)),
    ];
    for (t, at, vel) in cases {
        let (p, pv) = reference(&sc, 0, t);
        assert_close(p, at, 1e-9);
        assert_close(pv, vel, 1e-9);
    }
    // An L-shaped open polyline: ping-pong retraces the L, a loop would cut the corner.
    let l = "  - {shape: circle, center: [10, 10], radius: 2, motion: {kind: waypoints, points: [[10, 10], [30, 10], [30, 30]], speed: 10, mode: MODE}}\n";
    let pp = corner_scene(&l.replace("MODE", "pingpong"));
    let cases = [(4.0, v(30.0, 30.0)), (5.0, v(30.0, 20.0)), (6.0, v(30.0, 10.0)), (7.0, v(20.0, 10.0)), (8.0, v(10.0, 10.0))];
    for (t, at) in cases {
        assert_close(reference(&pp, 0, t).0, at, 1e-9);
    }
    assert_close(reference(&pp, 0, 5.0).1, v(0.0, -10.0), 1e-9);
    let lp = corner_scene(&l.replace("MODE", "loop"));
    // The loop closes (30, 30) → (10, 10): at t = 5 it is 10 along that diagonal.
    let d = 10.0 / 2f64.sqrt();
    assert_close(reference(&lp, 0, 5.0).0, v(30.0 - d, 30.0 - d), 1e-9);
}

#[test]
fn orbit_turns_a_quarter_in_one_second_at_90_degrees_per_second() {
    let sc = corner_scene("  - {shape: circle, center: [60, 50], radius: 2, motion: {kind: orbit, center: [50, 50], angular_speed: 90}}\n");
    let w = std::f64::consts::FRAC_PI_2;
    let (p, vel) = reference(&sc, 0, 1.0);
    assert_close(p, v(50.0, 60.0), 1e-9);
    assert_close(vel, v(-10.0 * w, 0.0), 1e-9); // counter-clockwise, |v| = ω·r
    assert_close(reference(&sc, 0, 2.0).0, v(40.0, 50.0), 1e-9);
    assert_close(reference(&sc, 0, 3.0).0, v(50.0, 40.0), 1e-9);
    assert_close(reference(&sc, 0, 4.0).0, v(60.0, 50.0), 1e-9);
    assert_near(sc.world.motion(0).unwrap().max_speed(), 10.0 * w, 1e-9);
    // The orbit is a translation: the shape does not turn.
    assert_near(sc.world.motion(0).unwrap().pose(1.0).angle(), 0.0, EPS);
    // Clockwise with a negative speed.
    let cw = corner_scene("  - {shape: circle, center: [60, 50], radius: 2, motion: {kind: orbit, center: [50, 50], angular_speed: -90}}\n");
    assert_close(reference(&cw, 0, 1.0).0, v(50.0, 40.0), 1e-9);
}

#[test]
fn spin_rotates_a_rectangle_about_its_centre() {
    let sc = corner_scene("  - {shape: rectangle, center: [50, 50], size: [20, 10], motion: {kind: spin, angular_velocity: 90}}\n");
    let w = std::f64::consts::FRAC_PI_2;
    let m = sc.world.motion(0).unwrap();
    assert_near(m.angular_velocity, w, EPS); // degrees in the file, radians inside
    assert_close(m.pivot, v(50.0, 50.0), EPS);
    let before = polygon_vertices(&sc.world.obstacles[0]);
    assert_close(before[0], v(40.0, 45.0), EPS);
    let after = polygon_vertices(&sc.world.shapes_at(1.0)[0]);
    let expect = [v(55.0, 40.0), v(55.0, 60.0), v(45.0, 60.0), v(45.0, 40.0)];
    for (a, e) in after.iter().zip(expect) {
        assert_close(*a, e, 1e-9);
    }
    // Each corner is its t = 0 corner rotated by 90° about the centre.
    for (a, b) in after.iter().zip(&before) {
        assert_close(*a, v(50.0, 50.0) + (*b - v(50.0, 50.0)).perp(), 1e-9);
    }
    // Half a turn after 2 s; the reference point stays put.
    let half = polygon_vertices(&sc.world.shapes_at(2.0)[0]);
    assert_close(half[0], v(60.0, 55.0), 1e-9);
    let (p, vel) = m.reference(2.0);
    assert_close(p, v(50.0, 50.0), EPS);
    assert_close(vel, Vec2::ZERO, EPS);
    // The velocity of a material point is ω × r.
    assert_close(m.point_velocity(1.0, v(55.0, 60.0)), v(-10.0, 5.0) * w, 1e-9);
    // Spinning, the reference range keeps the bounding circle (radius √125) inside.
    let r = 125f64.sqrt();
    assert_close(m.lo, v(r, r), 1e-9);
    assert_close(m.hi, v(100.0 - r, 100.0 - r), 1e-9);
    // max_point_speed bounds the corners' speed ω·√125.
    assert!(m.max_point_speed >= w * r - 1e-9, "{}", m.max_point_speed);
}

#[test]
fn spin_and_translation_combine_about_the_moving_centre() {
    let sc = corner_scene("  - {shape: rectangle, center: [40, 50], size: [20, 10], motion: {kind: linear, velocity: [5, 0], angular_velocity: 90}}\n");
    let after = polygon_vertices(&sc.world.shapes_at(1.0)[0]);
    // Centre (45, 50), rotated a quarter turn.
    let expect = [v(50.0, 40.0), v(50.0, 60.0), v(40.0, 60.0), v(40.0, 40.0)];
    for (a, e) in after.iter().zip(expect) {
        assert_close(*a, e, 1e-9);
    }
    let m = sc.world.motion(0).unwrap();
    assert_close(m.point_velocity(1.0, v(50.0, 60.0)), v(5.0, 0.0) + v(-10.0, 5.0) * std::f64::consts::FRAC_PI_2, 1e-9);
}

#[test]
fn a_polygon_spins_about_its_vertex_centroid() {
    // Vertex centroid (51, 47.5) (not the area centroid).
    let sc = corner_scene("  - {shape: polygon, vertices: [[40, 40], [60, 40], [60, 50], [44, 60]], motion: {kind: spin, angular_velocity: 180}}\n");
    let c = v(51.0, 47.5);
    assert_close(sc.world.motion(0).unwrap().pivot, c, EPS);
    let before = polygon_vertices(&sc.world.obstacles[0]);
    let after = polygon_vertices(&sc.world.shapes_at(1.0)[0]);
    for (a, b) in after.iter().zip(&before) {
        assert_close(*a, c * 2.0 - *b, 1e-9);
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(500))]

    #[test]
    fn pose_to_local_inverts_to_world(
        tx in -1e3f64..1e3, ty in -1e3f64..1e3, px in -1e3f64..1e3, py in -1e3f64..1e3,
        angle in -20.0f64..20.0, qx in -1e3f64..1e3, qy in -1e3f64..1e3,
    ) {
        let pose = Pose::new(v(tx, ty), v(px, py), angle);
        let q = v(qx, qy);
        let back = pose.to_local(pose.to_world(q));
        prop_assert!(back.distance(q) <= 1e-9, "{back:?} != {q:?}");
        let fwd = pose.to_world(pose.to_local(q));
        prop_assert!(fwd.distance(q) <= 1e-9, "{fwd:?} != {q:?}");
        // A rigid motion: distances are kept; the pivot moves by the translation only.
        let q2 = v(qy, qx);
        prop_assert!((pose.to_world(q).distance(pose.to_world(q2)) - q.distance(q2)).abs() <= 1e-9);
        prop_assert!(pose.to_world(v(px, py)).distance(v(px + tx, py + ty)) <= 1e-9);
        // angle() recovers the angle modulo a turn.
        let d = (pose.angle() - angle).rem_euclid(std::f64::consts::TAU);
        prop_assert!(d < 1e-9 || (std::f64::consts::TAU - d) < 1e-9);
    }
}

// ---------------------------------------------------------------------------------------
// 2. World time
// ---------------------------------------------------------------------------------------

/// A circle coming down across the robot's straight route.
const DESCENDING: &str = "  - {shape: circle, center: [50, 90], radius: 5, motion: {kind: linear, velocity: [0, -VY]}}\n";

#[test]
fn time_step_sets_the_world_time_of_path_points() {
    let sc = crossing("time_step: 0.5\n", &DESCENDING.replace("VY", "1"));
    assert_eq!(sc.world.time_step, 0.5);
    // The default is one second per step.
    let default = crossing("", &DESCENDING.replace("VY", "1"));
    assert_eq!(default.world.time_step, 1.0);
    let r = run(&sc, Preset::Paper, None);
    assert_eq!(r.time_step, 0.5);
    assert_eq!(run(&default, Preset::Paper, None).time_step, 1.0);
    // min_clearance is over path point k with the obstacle at t = 0.5·k...
    let with_half = clearance_along(&sc.world, &r.path, sc.radius, 0.5);
    assert_near(r.min_clearance, with_half, 1e-9);
    // ...and not at t = k.
    let with_one = clearance_along(&sc.world, &r.path, sc.radius, 1.0);
    assert!((with_one - with_half).abs() > 1e-6, "{with_one} vs {with_half}");
}

#[test]
fn halving_the_time_step_equals_halving_the_speed() {
    // Positions at step k: 90 − 2·(0.5·k) = 90 − 1·k: the same world at every step.
    let half = crossing("time_step: 0.5\n", &DESCENDING.replace("VY", "2"));
    let one = crossing("", &DESCENDING.replace("VY", "1"));
    for k in 0..50 {
        assert_eq!(half.world.shapes_at(k as f64 * 0.5), one.world.shapes_at(k as f64), "k = {k}");
    }
    let (a, b) = (run(&half, Preset::Paper, None), run(&one, Preset::Paper, None));
    assert_eq!(a.path, b.path);
    assert_eq!(a.status, b.status);
    assert_eq!(a.min_clearance, b.min_clearance);
    assert_eq!((a.time_step, b.time_step), (0.5, 1.0));
}

#[test]
fn a_collision_time_is_inside_its_step_at_the_scenario_time_step() {
    // A thin wall sweeping across the robot's route, ignored by the field.
    let sc = crossing(
        "time_step: 0.5\nplanner: {repulsive: {influence: 0.001}}\n",
        "  - {shape: rectangle, center: [60, 50], size: [1, 30], motion: {kind: linear, velocity: [-100, 0], bounce: false}}\n",
    );
    let r = run(&sc, Preset::Paper, None);
    assert_eq!(r.status, Status::Collision);
    let c = r.collision.expect("collision info");
    assert_eq!(c.contact, Contact::Obstacle(0));
    // It reaches the robot (x ≈ 10) at t ≈ (60 − 10 − 1.5) / 100 = 0.485 s: during step 1
    // (t ∈ [0, 0.5]).
    assert_eq!(c.step, 1);
    assert!(c.time > 0.0 && c.time <= 0.5 + EPS, "{}", c.time);
    assert_eq!(c.point, *r.path.last().unwrap());
    assert_eq!(r.path.len(), 2);
}

// ---------------------------------------------------------------------------------------
// 3. Posed distance
// ---------------------------------------------------------------------------------------

fn mixed_world() -> Scenario {
    corner_scene(
        "  - {shape: rectangle, center: [30, 30], size: [12, 4], angle: 20, motion: {kind: linear, velocity: [3, 2], angular_velocity: 47}}
  - {shape: circle, center: [70, 50], radius: 6, motion: {kind: orbit, center: [55, 55], angular_speed: -33}}
  - {shape: polygon, vertices: [[40, 70], [55, 68], [50, 80], [45, 76]], motion: {kind: waypoints, points: [[0, 0], [20, -30], [-10, -20]], speed: 4, angular_velocity: -120}}
  - {shape: triangle, vertices: [[80, 10], [90, 12], [84, 20]]}
  - {shape: rectangle, center: [20, 75], size: [8, 8], motion: {kind: spin, angular_velocity: 200}}
",
    )
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(300))]

    #[test]
    fn distance_posed_equals_distance_to_the_materialized_shapes(x in -10.0f64..110.0, y in -10.0f64..110.0, t in 0.0f64..60.0) {
        let sc = mixed_world();
        let w = &sc.world;
        let ps = poses(w, t);
        prop_assert_eq!(ps.len(), w.obstacles.len());
        let shapes = w.shapes_at(t);
        let p = v(x, y);
        let mut best = f64::INFINITY;
        for (i, shape) in shapes.iter().enumerate() {
            let (d, q) = w.distance_posed(i, p, &ps);
            let (d2, _) = shape.distance(p);
            prop_assert!((d - d2).abs() <= 1e-9, "obstacle {} at t={}: posed {} vs materialized {}", i, t, d, d2);
            // The nearest point is at that distance and on the materialized boundary.
            prop_assert!((q.distance(p) - d.abs()).abs() <= 1e-9);
            prop_assert!(shape.distance(q).0.abs() <= 1e-9, "obstacle {}: {:?} is not on the boundary", i, q);
            // The cheap bound is a lower bound.
            prop_assert!(w.lower_bound_posed(i, p, &ps) <= d + 1e-9);
            best = best.min(d2 - 0.5);
        }
        prop_assert!((w.clearance_posed(p, 0.5, &ps).0 - best).abs() <= 1e-9);
    }
}

#[test]
fn a_static_world_has_no_poses_and_is_not_dynamic() {
    let sc = crossing("", "  - {shape: circle, center: [50, 20], radius: 5}\n");
    assert!(!sc.world.is_dynamic());
    assert!(sc.world.motions.is_empty());
    assert!(poses(&sc.world, 3.0).is_empty());
    assert_eq!(sc.world.shapes_at(123.0), sc.world.obstacles);
    // A mix: the static obstacle's pose is the identity.
    let mixed = crossing(
        "",
        "  - {shape: circle, center: [50, 20], radius: 5}\n  - {shape: circle, center: [50, 80], radius: 5, motion: {kind: linear, velocity: [1, 0]}}\n",
    );
    let ps = poses(&mixed.world, 3.0);
    assert_eq!(ps[0], Pose::IDENTITY);
    assert!(mixed.world.motion(0).is_none());
    assert_close(ps[1].translation, v(3.0, 0.0), EPS);
}

// ---------------------------------------------------------------------------------------
// 4. Avoiding a moving obstacle
// ---------------------------------------------------------------------------------------

/// A circle of radius 5 rising from (50, 10) so that it crosses y = 50 when a robot that
/// ignored it would be at x = 50. The bounds are walls: without them the rising circle
/// pushes the robot ahead of it up into the top bound (a workspace collision at step 177;
/// nothing repels the robot from a bound that is not a wall).
fn interceptor(frozen: bool) -> (Scenario, f64, f64) {
    let probe = crossing("", "  - {shape: circle, center: [50, 10], radius: 5}\n");
    let step = probe.planner_params(Some(Preset::Paper), None).unwrap().step;
    // The robot reaches x = 50 after 40 / step steps (t = k · 1 s); the circle covers 40 in
    // that time.
    let t_cross = 40.0 / step;
    let vy = 40.0 / t_cross;
    let motion = if frozen { String::new() } else { format!(", motion: {{kind: linear, velocity: [0, {vy}]}}") };
    let text = crossing_text("", &format!("  - {{shape: circle, center: [50, 10], radius: 5{motion}}}\n"))
        .replace("bounds: [[0, 0], [100, 100]]}", "bounds: [[0, 0], [100, 100]], walls: true}");
    let sc = Scenario::from_text(&text).unwrap();
    assert!(sc.world.walls);
    (sc, step, t_cross)
}

#[test]
fn a_robot_that_ignored_the_moving_obstacle_would_collide() {
    let (sc, step, _) = interceptor(false);
    let dt = sc.world.time_step;
    let dir = (sc.goal - sc.start).normalized();
    let n = (sc.start.distance(sc.goal) / step).ceil() as usize;
    let mut least = f64::INFINITY;
    for k in 0..=n {
        let p = sc.start + dir * (step * k as f64).min(sc.start.distance(sc.goal));
        let d = sc.world.shapes_at(k as f64 * dt)[0].distance(p).0;
        least = least.min(d);
    }
    assert!(least <= sc.radius, "the straight walk keeps {least} from the obstacle");
    // Frozen at its start, the obstacle is nowhere near the route.
    let (frozen, _, _) = interceptor(true);
    assert!(frozen.world.obstacles[0].distance(v(50.0, 50.0)).0 > 30.0);
}

#[test]
fn the_paper_planner_avoids_a_crossing_obstacle() {
    let (sc, _, _) = interceptor(false);
    let r = run(&sc, Preset::Paper, None);
    assert_eq!(r.status, Status::Reached, "{:?}", r.collision);
    assert!(r.collision.is_none());
    assert!(r.min_clearance > 0.0, "{}", r.min_clearance);
    // The recorded clearance is the moving one, and it really is positive at every point.
    assert_near(r.min_clearance, clearance_along(&sc.world, &r.path, sc.radius, sc.world.time_step), 1e-9);
    // Frozen at its start, the obstacle is far from the route: a different plan.
    let (frozen, _, _) = interceptor(true);
    let f = run(&frozen, Preset::Paper, None);
    assert_eq!(f.status, Status::Reached);
    assert_ne!(f.path, r.path);
    assert!(f.min_clearance > r.min_clearance, "{} vs {}", f.min_clearance, r.min_clearance);
    // Without the obstacle in the way the robot walks the straight line.
    assert!(f.path.iter().all(|p| (p.y - 50.0).abs() < 1e-9));
    assert!(r.path.iter().any(|p| (p.y - 50.0).abs() > 0.1));
}

// ---------------------------------------------------------------------------------------
// 5. Fast obstacles and the swept test
// ---------------------------------------------------------------------------------------

/// A 1-wide, 30-tall wall at x = `x0` moving at `vx` per second; tiny influence so the
/// field ignores it.
fn fast_wall(x0: f64, vx: f64, bounce: bool, time_step: f64) -> Scenario {
    crossing(
        &format!("time_step: {time_step}\nplanner: {{repulsive: {{influence: 0.001}}}}\n"),
        &format!("  - {{shape: rectangle, center: [{x0}, 50], size: [1, 30], motion: {{kind: linear, velocity: [{vx}, 0], bounce: {bounce}}}}}\n"),
    )
}

#[test]
fn a_fast_obstacle_crossing_between_two_steps_is_a_collision() {
    // 200 per second from x = 1: it passes the robot (x ≈ 10) at t ≈ 0.04 s and stops at
    // the far bound; at both ends of step 1 it is far from the robot.
    let sc = fast_wall(1.0, 200.0, false, 1.0);
    let p1 = sc.start + v(sc.planner_params(Some(Preset::Paper), None).unwrap().step, 0.0);
    assert!(sc.world.shapes_at(0.0)[0].distance(sc.start).0 > 8.0);
    assert!(sc.world.shapes_at(1.0)[0].distance(p1).0 > 80.0);
    let r = run(&sc, Preset::Paper, None);
    assert_eq!(r.status, Status::Collision);
    let c = r.collision.unwrap();
    assert_eq!(c.contact, Contact::Obstacle(0));
    assert_eq!(c.step, 1);
    assert!(c.time > 0.0 && c.time <= 1.0, "{}", c.time);
    assert!(r.min_clearance <= 0.0);
    // One bounce inside the step (100 per second from x = 1, back from 99.5).
    let sc = fast_wall(1.0, 100.0, true, 1.0);
    let r = run(&sc, Preset::Paper, None);
    assert_eq!(r.status, Status::Collision);
    assert_eq!(r.collision.unwrap().contact, Contact::Obstacle(0));
    assert_eq!(r.collision.unwrap().step, 1);
}

#[test]
fn a_fast_obstacle_without_bounces_in_the_step_is_a_collision() {
    // Exactly a constant velocity across the step: the exact relative-motion test.
    let sc = fast_wall(1.0, 50.0, true, 1.0);
    let r = run(&sc, Preset::Paper, None);
    assert_eq!(r.status, Status::Collision);
    let c = r.collision.unwrap();
    assert_eq!((c.contact, c.step), (Contact::Obstacle(0), 1));
    assert!(c.time > 0.0 && c.time <= 1.0, "{}", c.time);
}

#[test]
fn swept_contact_during_catches_an_obstacle_jumping_over_a_still_robot() {
    // From x = 20 to x = 80 in one second; the robot stays at (50, 50).
    let sc = fast_wall(20.0, 60.0, true, 1.0);
    let w = &sc.world;
    let a = v(50.0, 50.0);
    let ps = poses(w, 0.0);
    // At both ends of the second the robot is clear.
    assert!(w.shapes_at(0.0)[0].distance(a).0 > 25.0);
    assert!(w.shapes_at(1.0)[0].distance(a).0 > 25.0);
    let hit = w.swept_contact_during(a, a, 1.0, w.clearance_posed(a, 1.0, &ps).0, &mut PoseCache::at(w, 0.0), 0.0, 1.0).expect("a hit");
    assert_eq!(hit.contact, Contact::Obstacle(0));
    assert!(hit.time >= 0.0 && hit.time <= 1.0, "{}", hit.time);
    assert!(hit.clearance <= 0.0);
    // Next second, t ∈ [1, 2]: the wall goes on to the bound (99.5), bounces and comes back
    // to x = 59 only: no contact.
    assert_near(w.motion(0).unwrap().reference(2.0).0.x, 59.0, 1e-9);
    assert!(w.swept_contact_during(a, a, 1.0, f64::NEG_INFINITY, &mut PoseCache::at(w, 1.0), 1.0, 1.0).is_none());
    // A robot far above the wall is not hit.
    let top = v(50.0, 90.0);
    assert!(w.swept_contact_during(top, top, 1.0, f64::NEG_INFINITY, &mut PoseCache::at(w, 0.0), 0.0, 1.0).is_none());
    // Slow (10 per second): the wall only gets to x = 30 within the second.
    let slow = fast_wall(20.0, 10.0, true, 1.0);
    assert!(slow.world.swept_contact_during(a, a, 1.0, f64::NEG_INFINITY, &mut PoseCache::at(&slow.world, 0.0), 0.0, 1.0).is_none());
}

#[test]
fn swept_contact_during_catches_a_spinning_bar() {
    // A 40×1 bar spinning 180°/s about (50, 50); a still robot at (50, 65), clear at t = 0
    // and t = 1 (the bar is horizontal then), is swept at t = 0.5.
    let sc = corner_scene("  - {shape: rectangle, center: [50, 50], size: [40, 1], motion: {kind: spin, angular_velocity: 180}}\n");
    let w = &sc.world;
    let a = v(50.0, 65.0);
    assert!(w.shapes_at(0.0)[0].distance(a).0 > 10.0);
    assert!(w.shapes_at(1.0)[0].distance(a).0 > 10.0);
    assert!(w.shapes_at(0.5)[0].distance(a).0 < 0.0);
    let hit = w.swept_contact_during(a, a, 0.5, f64::NEG_INFINITY, &mut PoseCache::at(w, 0.0), 0.0, 1.0).expect("a hit");
    assert_eq!(hit.contact, Contact::Obstacle(0));
    assert!(hit.time > 0.0 && hit.time <= 1.0);
}

/// Whether a disc of radius `r` moving from `a` (t0) to `b` (t0 + dt) touches obstacle `i`
/// at any of `n` sampled instants.
#[allow(clippy::too_many_arguments)]
fn sampled_contact(w: &World, i: usize, a: Vec2, b: Vec2, r: f64, t0: f64, dt: f64, n: usize) -> Option<f64> {
    (0..=n).map(|j| j as f64 / n as f64).find_map(|f| {
        let t = t0 + dt * f;
        (w.shapes_at(t)[i].distance(a + (b - a) * f).0 <= r).then_some(t)
    })
}

#[test]
fn a_fast_obstacle_bouncing_twice_in_one_step_is_a_collision() {
    // 200 per second in a reference range of 99 (x ∈ [0.5, 99.5]): from x = 1 it goes to
    // 99.5, back to 0.5 and on to 3 within the first second, passing the robot twice; the
    // velocity is +200 at t = 0 and at t = 1.
    let sc = fast_wall(1.0, 200.0, true, 1.0);
    let w = &sc.world;
    let m = w.motion(0).unwrap();
    assert_eq!(m.reference(0.0).1, m.reference(1.0).1);
    let step = sc.planner_params(Some(Preset::Paper), None).unwrap().step;
    let (a, b) = (sc.start, sc.start + v(step, 0.0));
    let touched = sampled_contact(w, 0, a, b, sc.radius, 0.0, 1.0, 10_000);
    assert!(touched.is_some(), "the wall passes through the robot during the step");
    let hit = w.swept_contact_during(a, b, sc.radius, f64::NEG_INFINITY, &mut PoseCache::at(w, 0.0), 0.0, 1.0);
    assert_eq!(hit.map(|h| h.contact), Some(Contact::Obstacle(0)), "contact at t ≈ {touched:?} missed");
    // And so the plan walks through it: today the collision is only reported at step 5.
    let r = run(&sc, Preset::Paper, None);
    assert_eq!(r.status, Status::Collision);
    assert_eq!(r.collision.unwrap().step, 1);
}

#[test]
fn a_waypoint_obstacle_turning_two_corners_in_one_step_is_a_collision() {
    // A staircase (20, 20) → (40, 20) → (40, 30) → (60, 30) at 15 per second: from t = 1 to
    // t = 2 the circle goes (35, 20) → (40, 20) → (40, 30), heading +x at both ends, and
    // passes the still robot at (42, 22) on the vertical edge.
    let sc = corner_scene(
        "  - {shape: circle, center: [20, 20], radius: 1, motion: {kind: waypoints, points: [[20, 20], [40, 20], [40, 30], [60, 30]], speed: 15, mode: pingpong}}\n",
    );
    let w = &sc.world;
    let m = w.motion(0).unwrap();
    assert_close(m.reference(1.0).0, v(35.0, 20.0), 1e-9);
    assert_close(m.reference(2.0).0, v(40.0, 30.0), 1e-9);
    assert_eq!(m.reference(1.0).1, m.reference(2.0).1);
    let (a, r) = (v(42.0, 22.0), 1.5);
    assert!(w.shapes_at(1.0)[0].distance(a).0 > r && w.shapes_at(2.0)[0].distance(a).0 > r);
    let touched = sampled_contact(w, 0, a, a, r, 1.0, 1.0, 10_000);
    assert!(touched.is_some(), "the circle passes the robot during the step");
    let hit = w.swept_contact_during(a, a, r, f64::NEG_INFINITY, &mut PoseCache::at(w, 1.0), 1.0, 1.0);
    assert_eq!(hit.map(|h| h.contact), Some(Contact::Obstacle(0)), "contact at t ≈ {touched:?} missed");
}

#[test]
fn a_waypoint_obstacle_looping_once_per_step_is_a_collision() {
    // A circle going around a 40×40 square (perimeter 160) at 160 per second: at t = 0 and
    // t = 1 it is at the same place with the same velocity, and it passes the still robot
    // at (50, 32) in between.
    let sc = corner_scene(
        "  - {shape: circle, center: [30, 30], radius: 2, motion: {kind: waypoints, points: [[30, 30], [70, 30], [70, 70], [30, 70]], speed: 160}}\n",
    );
    let w = &sc.world;
    let (a, r) = (v(50.0, 32.0), 0.5);
    assert_eq!(w.motion(0).unwrap().reference(0.0), w.motion(0).unwrap().reference(1.0));
    assert!(w.shapes_at(0.0)[0].distance(a).0 > 10.0);
    assert!(sampled_contact(w, 0, a, a, r, 0.0, 1.0, 10_000).is_some());
    let hit = w.swept_contact_during(a, a, r, f64::NEG_INFINITY, &mut PoseCache::at(w, 0.0), 0.0, 1.0);
    assert_eq!(hit.map(|h| h.contact), Some(Contact::Obstacle(0)));
}

// ---------------------------------------------------------------------------------------
// 6. Determinism
// ---------------------------------------------------------------------------------------

#[test]
fn the_same_dynamic_scenario_gives_the_same_result() {
    let text = crossing_text(
        "time_step: 0.7\nplanner: {repulsive: {velocity_gain: 0.3}}\n",
        "  - {shape: circle, center: [50, 20], radius: 6, motion: {kind: linear, velocity: [0.3, 0.9]}}
  - {shape: rectangle, center: [70, 70], size: [10, 4], motion: {kind: orbit, center: [65, 55], angular_speed: 12, angular_velocity: 30}}
  - {shape: triangle, vertices: [[30, 60], [38, 62], [33, 70]], motion: {kind: waypoints, points: [[0, 0], [0, -20], [5, -25]], speed: 0.8, mode: pingpong}}
",
    );
    for preset in [Preset::Paper, Preset::Traditional, Preset::GeCui] {
        let a = run(&Scenario::from_text(&text).unwrap(), preset, None);
        let b = run(&Scenario::from_text(&text).unwrap(), preset, None);
        assert_eq!(a, b, "{preset:?}");
        assert!(a.steps > 0);
    }
}

// ---------------------------------------------------------------------------------------
// 7. Bad motion input
// ---------------------------------------------------------------------------------------

fn with_motion(motion: &str) -> String {
    crossing_text("", &format!("  - {{shape: circle, center: [50, 20], radius: 5, motion: {motion}}}\n"))
}

#[test]
fn bad_motion_numbers_name_the_field() {
    let e = err(&with_motion("{kind: waypoints, points: [[0, 0], [10, 0]], speed: -1}"));
    assert!(e.contains("obstacles[0].motion.speed: must be > 0"), "{e}");
    let e = err(&with_motion("{kind: waypoints, points: [[0, 0], [10, 0]], speed: 0}"));
    assert!(e.contains("obstacles[0].motion.speed: must be > 0"), "{e}");
    let e = err(&with_motion("{kind: waypoints, points: [[0, 0]], speed: 1}"));
    assert!(e.contains("obstacles[0].motion.points") && e.contains("waypoints need at least 2 points"), "{e}");
    let e = err(&with_motion("{kind: waypoints, points: [[0, 0], [0, 0]], speed: 1}"));
    assert!(e.contains("obstacles[0].motion.points: consecutive waypoints must differ"), "{e}");
    let e = err(&with_motion("{kind: waypoints, points: [[0, 0], [1, .inf]], speed: 1}"));
    assert!(e.contains("obstacles[0].motion.points[1][1]: must be a finite number"), "{e}");
    let e = err(&with_motion("{kind: linear, velocity: [.nan, 0]}"));
    assert!(e.contains("obstacles[0].motion.velocity[0]: must be a finite number"), "{e}");
    let e = err(&with_motion("{kind: orbit, center: [50, 50], angular_speed: .nan}"));
    assert!(e.contains("obstacles[0].motion.angular_speed: must be a finite number"), "{e}");
    let e = err(&with_motion("{kind: spin, angular_velocity: .inf}"));
    assert!(e.contains("obstacles[0].motion.angular_velocity: must be a finite number"), "{e}");
    // The error carries the obstacle's line.
    let e = err(&with_motion("{kind: linear, velocity: [.nan, 0]}"));
    assert!(e.starts_with("line 5: "), "{e}");
}

#[test]
fn unknown_motion_kinds_and_keys_suggest_the_right_one() {
    let e = err(&with_motion("{kind: lineer, velocity: [1, 0]}"));
    assert!(e.contains("obstacles[0].motion.kind"), "{e}");
    assert!(e.contains("`lineer`") && e.contains("did you mean `linear`"), "{e}");
    let e = err(&with_motion("{kind: waypoints, points: [[0, 0], [10, 0]], speed: 1, mode: pingpnog}"));
    assert!(e.contains("did you mean `pingpong`"), "{e}");
    let e = err(&with_motion("{kind: linear, velocty: [1, 0]}"));
    assert!(e.contains("obstacles[0].motion") && e.contains("did you mean `velocity`"), "{e}");
}

#[test]
fn motion_fields_must_fit_the_kind() {
    let e = err(&with_motion("{kind: linear, velocity: [1, 0], speed: 3}"));
    assert!(e.contains("obstacles[0].motion.speed: does not apply to `linear` motion"), "{e}");
    let e = err(&with_motion("{kind: orbit, center: [50, 50], angular_speed: 10, bounce: true}"));
    assert!(e.contains("obstacles[0].motion.bounce: does not apply"), "{e}");
    let e = err(&with_motion("{kind: spin, angular_velocity: 10, velocity: [1, 0]}"));
    assert!(e.contains("obstacles[0].motion.velocity: does not apply"), "{e}");
    let e = err(&with_motion("{kind: linear}"));
    assert!(e.contains("obstacles[0].motion.velocity: `linear` motion needs `velocity`"), "{e}");
    let e = err(&with_motion("{kind: waypoints, points: [[0, 0], [10, 0]]}"));
    assert!(e.contains("obstacles[0].motion.speed") && e.contains("needs `speed`"), "{e}");
    let e = err(&with_motion("{kind: waypoints, speed: 2}"));
    assert!(e.contains("obstacles[0].motion.points") && e.contains("needs `points`"), "{e}");
    let e = err(&with_motion("{kind: orbit, angular_speed: 10}"));
    assert!(e.contains("obstacles[0].motion.center") && e.contains("needs `center`"), "{e}");
    let e = err(&with_motion("{kind: orbit, center: [50, 50]}"));
    assert!(e.contains("obstacles[0].motion.angular_speed") && e.contains("needs `angular_speed`"), "{e}");
    let e = err(&with_motion("{kind: spin}"));
    assert!(e.contains("obstacles[0].motion.angular_velocity") && e.contains("needs `angular_velocity`"), "{e}");
}

#[test]
fn a_linear_obstacle_must_start_inside_its_range() {
    // Radius 5 at x = 3: its AABB sticks out of the workspace.
    let e = err(&crossing_text("", "  - {shape: circle, center: [3, 20], radius: 5, motion: {kind: linear, velocity: [1, 0]}}\n"));
    assert!(e.contains("obstacles[0].motion") && e.contains("must start inside the workspace"), "{e}");
}

#[test]
fn time_step_must_be_positive_and_finite() {
    let ok = with_motion("{kind: linear, velocity: [1, 0]}");
    for bad in ["-1", "0", ".nan", ".inf"] {
        let e = err(&ok.replace("obstacles:", &format!("time_step: {bad}\nobstacles:")));
        assert!(e.contains("time_step: must be"), "{bad}: {e}");
    }
    let e = err(&ok.replace("obstacles:", "time_step: -0.5\nobstacles:"));
    assert!(e.contains("time_step: must be > 0, got -0.5"), "{e}");
    let e = err(&ok.replace("obstacles:", "time_step: .nan\nobstacles:"));
    assert!(e.contains("time_step: must be a finite number"), "{e}");
}

#[test]
fn velocity_gain_must_be_non_negative() {
    let ok = with_motion("{kind: linear, velocity: [1, 0]}");
    let e = err(&format!("{ok}planner: {{repulsive: {{velocity_gain: -1}}}}\n"));
    assert!(e.contains("planner.repulsive.velocity_gain: must be in [0, "), "{e}");
    let sc = Scenario::from_text(&format!("{ok}planner: {{repulsive: {{velocity_gain: 0.25}}}}\n")).unwrap();
    assert_eq!(sc.planner_params(None, None).unwrap().field.repulsive.velocity_gain, 0.25);
    assert_eq!(Scenario::from_text(&ok).unwrap().planner_params(None, None).unwrap().field.repulsive.velocity_gain, 0.0);
}

#[test]
fn a_motion_block_round_trips_through_json_and_yaml() {
    let sc = mixed_world();
    let again = Scenario::from_text(&sc.to_json().to_string()).unwrap();
    assert_eq!(again.world, sc.world);
    let yaml = Scenario::from_text(&sc.to_yaml()).unwrap();
    assert_eq!(yaml.world, sc.world);
    let t = crossing("time_step: 0.25\n", &DESCENDING.replace("VY", "1"));
    assert_eq!(Scenario::from_text(&t.to_yaml()).unwrap().world.time_step, 0.25);
}

// ---------------------------------------------------------------------------------------
// 8. Velocity-aware repulsion
// ---------------------------------------------------------------------------------------

/// The field at (40, 50) of a circle of radius 5 whose centre is at (48, 50) at t = 1,
/// moving at `vx` along x, with κ = `kappa`; the goal is the robot's position so only the
/// repulsion remains (traditional preset: no goal factor).
fn field_from(vx: f64, kappa: f64) -> (apfplan::field::FieldSample, FieldParams) {
    let x0 = 48.0 - vx;
    let sc = crossing("", &format!("  - {{shape: circle, center: [{x0}, 50], radius: 5, motion: {{kind: linear, velocity: [{vx}, 0]}}}}\n"));
    let mut field = sc.planner_params(Some(Preset::Traditional), None).unwrap().field;
    field.repulsive.velocity_gain = kappa;
    let p = v(40.0, 50.0);
    assert_close(sc.world.shapes_at(1.0)[0].distance(p).1, v(43.0, 50.0), 1e-9);
    (evaluate_field_at(&field, &sc.world, &mut PoseCache::at(&sc.world, 1.0), 1.0, 1.0, p, p, &FieldTerms::NONE), field)
}

#[test]
fn velocity_gain_strengthens_the_repulsion_of_an_approaching_obstacle() {
    // Approaching at 2 per second along the normal: scaled by 1 + κ·2.
    let (plain, field) = field_from(-2.0, 0.0);
    assert!(field.repulsive.influence > 2.0, "the robot is within the influence");
    let (aware, _) = field_from(-2.0, 0.5);
    assert!(plain.force().norm() > 0.0);
    assert!(plain.force().x < 0.0, "pushed away from the obstacle: {:?}", plain.force());
    assert!(aware.force().norm() > plain.force().norm());
    assert_close(aware.force(), plain.force() * 2.0, 1e-9 * plain.force().norm());
    assert_near(aware.potential, plain.potential * 2.0, 1e-9 * plain.potential.abs());
    // The clearance does not depend on κ.
    assert_eq!(aware.clearance, plain.clearance);
    assert_near(plain.clearance, 2.0, 1e-9);
}

#[test]
fn velocity_gain_leaves_a_receding_or_tangential_obstacle_alone() {
    let (plain, _) = field_from(2.0, 0.0);
    let (aware, _) = field_from(2.0, 0.5);
    assert!(plain.force().norm() > 0.0);
    assert_eq!(aware.force(), plain.force());
    assert_eq!(aware.potential, plain.potential);
    // A static obstacle is never scaled.
    let sc = crossing("", "  - {shape: circle, center: [48, 50], radius: 5}\n");
    let mut field = sc.planner_params(Some(Preset::Traditional), None).unwrap().field;
    let p = v(40.0, 50.0);
    let a = evaluate_field_at(&field, &sc.world, &mut PoseCache::at(&sc.world, 1.0), 1.0, 1.0, p, p, &FieldTerms::NONE);
    field.repulsive.velocity_gain = 3.0;
    let b = evaluate_field_at(&field, &sc.world, &mut PoseCache::at(&sc.world, 1.0), 1.0, 1.0, p, p, &FieldTerms::NONE);
    assert_eq!(a, b);
}

#[test]
fn velocity_gain_uses_the_normal_component_only() {
    // Moving diagonally toward the robot at (-2, 2): only the normal component 2 counts.
    let sc = corner_scene("  - {shape: circle, center: [50, 48], radius: 5, motion: {kind: linear, velocity: [-2, 2]}}\n");
    let world = &sc.world;
    // At t = 1 the centre is at (48, 50); the robot at (40, 50).
    assert_close(world.shapes_at(1.0)[0].distance(v(40.0, 50.0)).1, v(43.0, 50.0), 1e-9);
    let mut field = sc.planner_params(Some(Preset::Traditional), None).unwrap().field;
    let p = v(40.0, 50.0);
    let plain = evaluate_field_at(&field, world, &mut PoseCache::at(world, 1.0), 1.0, 1.0, p, p, &FieldTerms::NONE);
    field.repulsive.velocity_gain = 0.25;
    let aware = evaluate_field_at(&field, world, &mut PoseCache::at(world, 1.0), 1.0, 1.0, p, p, &FieldTerms::NONE);
    assert_close(aware.force(), plain.force() * 1.5, 1e-9 * plain.force().norm());
}

proptest::proptest! {
    /// The pose cache's straight pieces (poses moved by velocity × time within a piece) and
    /// incremental rotations give the motion model's own poses, through bounces and spins,
    /// for a robot's sequence of step times.
    #[test]
    fn cached_straight_pieces_equal_the_motion_model(vx in -30.0f64..30.0, vy in -30.0f64..30.0, x in 6.0f64..94.0, y in 6.0f64..54.0,
                                                     bounce in proptest::bool::ANY, dt in 0.01f64..0.5, spin in -3.0f64..3.0,
                                                     back in proptest::bool::ANY) {
        use apfplan::world::{ObstacleMotion, Path};
        let shape = Shape::Circle(apfplan::geometry::Circle { center: Vec2::new(x, y), radius: 2.0 });
        let mut world = World::new(Vec2::new(0.0, 0.0), Vec2::new(100.0, 60.0), false, vec![shape]);
        let m = ObstacleMotion::new(Path::Linear { velocity: Vec2::new(vx, vy), bounce }, spin, Vec2::new(x, y), 2.0, Vec2::new(2.0, 2.0), Vec2::new(98.0, 58.0));
        world.motions = vec![Some(m.clone())];
        let mut cache = PoseCache::at(&world, 0.0);
        for k in 0..400 {
            // Forward at a constant step, or back and forth (as a benchmark does).
            let t = if back { (k % 2) as f64 * dt + 3.0 } else { k as f64 * dt };
            let a = cache.exact(&world, 0, t);
            let b = m.pose(t);
            proptest::prop_assert!(a.translation.distance(b.translation) < 1e-9 * (1.0 + t), "t = {}: {:?} vs {:?}", t, a, b);
            proptest::prop_assert!((a.cos - b.cos).abs() < 1e-12 && (a.sin - b.sin).abs() < 1e-12, "t = {}: {:?} vs {:?}", t, a, b);
        }
    }

    /// The same for waypoints (ping-pong or a closed loop, a repeated point among them): the
    /// cache's straight pieces along the polyline's segments give the motion model's poses
    /// through corners, turns and laps, and no piece reaches across a corner.
    #[test]
    fn cached_waypoint_pieces_equal_the_motion_model(pts in proptest::collection::vec((6.0f64..94.0, 6.0f64..54.0), 2..6), repeat in proptest::bool::ANY,
                                                     speed in 0.1f64..20.0, pingpong in proptest::bool::ANY, dt in 0.01f64..0.5, back in proptest::bool::ANY) {
        use apfplan::world::{ObstacleMotion, Path};
        let mut points: Vec<Vec2> = pts.iter().map(|&(x, y)| Vec2::new(x, y)).collect();
        if repeat {
            points.insert(1, points[0]);
        }
        let (x, y) = pts[0];
        let shape = Shape::Circle(apfplan::geometry::Circle { center: Vec2::new(x, y), radius: 2.0 });
        let mut world = World::new(Vec2::new(0.0, 0.0), Vec2::new(100.0, 60.0), false, vec![shape]);
        // The polyline's length (closed unless ping-pong) and a ping-pong's period.
        let n = points.len();
        let total: f64 = (0..if pingpong { n - 1 } else { n }).map(|i| points[i].distance(points[(i + 1) % n])).sum();
        let m = ObstacleMotion::new(Path::waypoints(points, speed, pingpong), 0.0, Vec2::new(x, y), 2.0, Vec2::new(2.0, 2.0), Vec2::new(98.0, 58.0));
        world.motions = vec![Some(m.clone())];
        let mut cache = PoseCache::at(&world, 0.0);
        // Times in each direction of the path, and how many of them had a piece: a piece is
        // missing only within a rounding margin of a corner, so almost every one has one.
        let (mut there, mut back_again) = ((0, 0), (0, 0));
        for k in 0..400 {
            let t = if back { (k % 2) as f64 * dt + 3.0 } else { k as f64 * dt };
            let a = cache.exact(&world, 0, t);
            let b = m.pose(t);
            proptest::prop_assert!(a.translation.distance(b.translation) < 1e-9 * (1.0 + t) * (1.0 + speed), "t = {}: {:?} vs {:?}", t, a, b);
            let u = (speed * t).rem_euclid(if pingpong { 2.0 * total } else { total });
            let tally = if pingpong && u > total { &mut back_again } else { &mut there };
            tally.0 += 1;
            tally.1 += usize::from(m.straight_piece(t).is_some());
            if let Some((lo, hi, vel)) = m.straight_piece(t) {
                // The piece holds t, and the model moves at its velocity from end to end.
                proptest::prop_assert!(lo <= t && t <= hi);
                let (p0, p1) = (m.pose(lo).translation, m.pose(hi).translation);
                proptest::prop_assert!(p1.distance(p0 + vel * (hi - lo)) < 1e-9 * (1.0 + hi) * (1.0 + speed), "piece [{}, {}] at {}: {:?} -> {:?}, v {:?}", lo, hi, t, p0, p1, vel);
            }
        }
        if total > 1e-6 {
            for (what, (times, pieces)) in [("there", there), ("back", back_again)] {
                proptest::prop_assert!(times < 3 || 2 * pieces >= times, "{}: {} of {} times had a piece", what, pieces, times);
            }
        }
    }
}

/// The pose cache's exact poses of orbiting (and orbiting, spinning) obstacles are the motion
/// model's own bit for bit, whatever times were asked before: its memo of `sin_cos` (the
/// angle ω·t shared by every orbit of one angular speed) gives the values `sin_cos` gives.
#[test]
fn orbit_poses_through_the_cache_are_the_motion_models_bit_for_bit() {
    use apfplan::geometry::Circle;
    use apfplan::world::{ObstacleMotion, Path};
    let mut shapes = Vec::new();
    let mut motions = Vec::new();
    for k in 0..12 {
        let c = v(10.0 + 7.0 * k as f64, 40.0 + (k % 3) as f64);
        shapes.push(Shape::Circle(Circle { center: c, radius: 1.0 }));
        // Three angular speeds, each shared by four obstacles in a row; every fourth one
        // spins too.
        let w = [0.7, -1.3, 2.0][k / 4];
        let spin = if k % 4 == 0 { 0.9 } else { 0.0 };
        motions.push(Some(ObstacleMotion::new(Path::Orbit { center: c + v(2.0, 0.5), angular_speed: w }, spin, c, 1.0, v(0.0, 0.0), v(100.0, 100.0))));
    }
    let mut world = World::new(v(0.0, 0.0), v(100.0, 100.0), false, shapes);
    world.motions = motions;
    let mut cache = PoseCache::at(&world, 0.0);
    let bits = |p: &Pose| [p.translation.x, p.translation.y, p.cos, p.sin].map(f64::to_bits);
    // Steps forward, the same times again, halves of a step, a jump back and far ahead.
    let times: Vec<f64> = (0..40).map(|k| 0.1 * k as f64).chain([0.05, 1.25, 1.2, 0.35, 1e3, 3.3, 3.3]).collect();
    let check = |cache: &mut PoseCache, i: usize, t: f64| {
        let m = world.motion(i).unwrap();
        assert_eq!(bits(&cache.exact(&world, i, t)), bits(&m.pose(t)), "obstacle {i} at t = {t}");
    };
    for &t in &times {
        for i in (0..12).rev().chain(0..12) {
            check(&mut cache, i, t);
        }
    }
    // Two obstacles (one spinning) at times 10⁻⁹ apart: angles that a memo keyed on fewer
    // bits (an f32's) would confuse.
    for i in [1, 4] {
        for t in [5.0, 5.0 + 1e-9, 5.0 - 1e-9, 5.0] {
            check(&mut cache, i, t);
        }
    }
}
