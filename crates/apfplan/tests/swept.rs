//! The swept test against fast moving obstacles: conservative (never `reached` through an
//! overlap) and exact (a reported contact is a real one), checked against dense time sampling;
//! the four review cases (resonant bounce, orbit and spin at 64 turns per step, a fast bar
//! that the chord test reported as a collision).

use apfplan::geometry::{Circle, Polygon, Shape, Vec2};
use apfplan::planner::{plan, Preset, Status};
use apfplan::world::{Contact, ObstacleMotion, Path, PoseCache, World};
use apfplan::Scenario;
use proptest::prelude::*;

fn v(x: f64, y: f64) -> Vec2 {
    Vec2::new(x, y)
}

/// Signed distance between the robot's centre (moving from `a` at `t0` to `b` at `t0 + dt`)
/// and obstacle `i` at time `t`.
fn distance_at(w: &World, i: usize, a: Vec2, b: Vec2, t0: f64, dt: f64, t: f64) -> f64 {
    let f = if dt == 0.0 { 0.0 } else { (t - t0) / dt };
    let p = a + (b - a) * f;
    let pose = w.motion(i).map_or(apfplan::world::Pose::IDENTITY, |m| m.pose(t));
    w.obstacles[i].distance(pose.to_local(p)).0
}

/// Least distance over `n + 1` evenly spaced instants of the step, with its time.
fn dense_min(w: &World, i: usize, a: Vec2, b: Vec2, t0: f64, dt: f64, n: usize) -> (f64, f64) {
    (0..=n)
        .map(|j| t0 + dt * j as f64 / n as f64)
        .map(|t| (distance_at(w, i, a, b, t0, dt, t), t))
        .fold((f64::INFINITY, 0.0), |m, x| if x.0 < m.0 { x } else { m })
}

fn scene(text: &str) -> Scenario {
    Scenario::from_text(text).unwrap_or_else(|e| panic!("{e}\n{text}"))
}

/// Plans with the paper preset; for a collision, checks that the reported time is a real
/// contact (the separation there ≤ r to a tolerance) and returns it.
fn plan_paper(sc: &Scenario) -> apfplan::planner::PlanResult {
    let r = plan(&sc.problem(Some(Preset::Paper), None).unwrap());
    if let Some(c) = r.collision {
        if let Contact::Obstacle(i) = c.contact {
            let k = c.step;
            let (a, b) = (r.path[k - 1], r.path[k]);
            let dt = sc.world.time_step;
            let t0 = (k - 1) as f64 * dt;
            assert!(c.time >= t0 - 1e-12 && c.time <= t0 + dt + 1e-12, "contact time {} outside step {k}", c.time);
            let d = distance_at(&sc.world, i, a, b, t0, dt, c.time);
            assert!(d <= sc.radius + 1e-6, "reported contact at t = {} has separation {} > r = {}", c.time, d, sc.radius);
        }
    }
    r
}

/// The least separation (distance − r) over the planned path, sampled densely in time.
fn dense_separation(sc: &Scenario, path: &[Vec2], per_step: usize) -> f64 {
    let dt = sc.world.time_step;
    path.windows(2)
        .enumerate()
        .map(|(k, s)| (0..sc.world.obstacles.len()).map(|i| dense_min(&sc.world, i, s[0], s[1], k as f64 * dt, dt, per_step).0).fold(f64::INFINITY, f64::min))
        .fold(f64::INFINITY, f64::min)
        - sc.radius
}

// ---------------------------------------------------------------------------------------
// The review's cases
// ---------------------------------------------------------------------------------------

/// A disc of radius 2.5 bouncing in x ∈ [2.5, 147.5] (period 290 units) at 74,240 units/s:
/// 256 round trips per second, 4 between two of the old test's 64 samples, so every sample
/// saw it at x = 10 while it passes through the robot's row hundreds of times per step.
const BOUNCING_DISC: &str = "version: 1
workspace: {bounds: [[0, 0], [150, 100]]}
robot: {start: [40, 50], goal: [140, 50], radius: 1}
obstacles:
  - {shape: circle, center: [10, 50], radius: 2.5, motion: {kind: linear, velocity: [74240, 0], bounce: true}}
";

/// A disc orbiting (50, 50) at radius 20, 64 turns per second (23,040°/s): at the old test's
/// samples it is always at (50, 70); the robot's row y = 50 crosses the orbit twice.
const ORBIT_64: &str = "version: 1
workspace: {bounds: [[0, 0], [100, 100]]}
robot: {start: [10, 50], goal: [90, 50], radius: 1}
obstacles:
  - {shape: circle, center: [50, 70], radius: 2, motion: {kind: orbit, center: [50, 50], angular_speed: 23040}}
";

/// A 40×1 bar spinning 64 turns per second about (50, 50): horizontal at every old sample,
/// 8.5 clear of the robot's row y = 60 then, which it sweeps in between.
const SPIN_64: &str = "version: 1
workspace: {bounds: [[0, 0], [100, 100]]}
robot: {start: [10, 60], goal: [90, 60], radius: 1}
obstacles:
  - {shape: rectangle, center: [50, 50], size: [40, 1], motion: {kind: spin, angular_velocity: 23040}}
";

/// A 40×1 bar spinning 11,520°/s (half a turn between the old test's samples) about
/// (50, 30); the robot's row y = 82.4 stays 52.4 − 20.006 − 1 ≈ 31.4 clear of it at all times,
/// but the chord between two samples in the bar's frame went through the pivot.
const FAST_BAR_CLEAR: &str = "version: 1
workspace: {bounds: [[0, 0], [100, 100]]}
robot: {start: [10, 82.4], goal: [90, 82.4], radius: 1}
obstacles:
  - {shape: rectangle, center: [50, 30], size: [40, 1], motion: {kind: spin, angular_velocity: 11520}}
";

#[test]
fn a_disc_bouncing_at_a_resonant_speed_is_a_collision() {
    let sc = scene(BOUNCING_DISC);
    let r = plan_paper(&sc);
    assert_eq!(r.status, Status::Collision, "min clearance {}", r.min_clearance);
    assert_eq!(r.collision.unwrap().contact, Contact::Obstacle(0));
    assert_eq!(r.collision.unwrap().step, 1);
}

#[test]
fn an_orbit_or_a_spin_at_64_turns_per_step_is_a_collision() {
    for text in [ORBIT_64, SPIN_64] {
        let sc = scene(text);
        let r = plan_paper(&sc);
        assert_eq!(r.status, Status::Collision, "min clearance {}", r.min_clearance);
        assert_eq!(r.collision.unwrap().contact, Contact::Obstacle(0));
        // Dense sampling of the path up to the contact finds no earlier overlap.
        let k = r.collision.unwrap().step;
        assert!(dense_separation(&sc, &r.path[..k], 20_000) > -1e-6);
    }
}

#[test]
fn a_fast_bar_that_stays_clear_is_not_a_collision() {
    let sc = scene(FAST_BAR_CLEAR);
    let r = plan_paper(&sc);
    assert_eq!(r.status, Status::Reached, "{:?}", r.collision);
    let sep = dense_separation(&sc, &r.path, 2_000);
    assert!(sep > 31.0, "dense separation {sep}");
}

#[test]
fn the_resonant_cases_are_caught_by_the_swept_test_directly() {
    // The robot standing still for one step at a point the obstacle sweeps.
    for (text, a) in [(BOUNCING_DISC, v(40.0, 50.0)), (ORBIT_64, v(30.0, 50.0)), (SPIN_64, v(50.0, 60.0))] {
        let sc = scene(text);
        let w = &sc.world;
        let (dmin, _) = dense_min(w, 0, a, a, 0.0, 1.0, 20_000);
        assert!(dmin < 0.0);
        let hit = w.swept_contact_during(a, a, sc.radius, f64::NEG_INFINITY, &mut PoseCache::at(w, 0.0), 0.0, 1.0).expect("a contact");
        assert!(distance_at(w, 0, a, a, 0.0, 1.0, hit.time) <= sc.radius + 1e-6);
        assert!(hit.clearance <= 0.0);
    }
}

// ---------------------------------------------------------------------------------------
// Against dense time sampling
// ---------------------------------------------------------------------------------------

/// One obstacle (a disc, a rectangle or a triangle about `c`) with one of the motions.
fn world_with(kind: u8, c: Vec2, size: f64, motion: u8, speed: f64, spin: f64) -> World {
    let shape = match kind % 3 {
        0 => Shape::Circle(Circle { center: c, radius: size }),
        1 => Shape::Polygon(Box::new(Polygon::rectangle(c, [size * 4.0, size * 0.5], 20.0))),
        _ => Shape::Polygon(Box::new(Polygon::new(vec![c + v(-size, -size), c + v(size * 1.5, -size * 0.5), c + v(0.0, size)]))),
    };
    let pivot = match &shape {
        Shape::Circle(ci) => ci.center,
        Shape::Polygon(p) => p.vertex_centroid(),
    };
    // The reference point's range that keeps the shape inside [0, 100]².
    let (lo, hi) = shape.aabb();
    let range_lo = pivot - lo;
    let range_hi = v(100.0, 100.0) - (hi - pivot);
    let path = match motion % 4 {
        0 => Path::Linear { velocity: v(speed, speed * 0.37), bounce: true },
        1 => Path::Orbit { center: c + v(12.0, -5.0), angular_speed: speed / 13.0 },
        2 => Path::waypoints(vec![c, c + v(15.0, 3.0), c + v(10.0, 18.0), c + v(-4.0, 9.0)], speed, motion % 8 >= 4),
        _ => Path::Linear { velocity: Vec2::ZERO, bounce: false },
    };
    let extent = pivot.distance(shape.bound_center()) + shape.bound_radius();
    let m = ObstacleMotion::new(path, spin, pivot, extent, range_lo, range_hi);
    let mut w = World::new(v(-1000.0, -1000.0), v(1000.0, 1000.0), false, vec![shape]);
    w.motions = vec![Some(m)];
    w
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 400, ..ProptestConfig::default() })]

    #[test]
    fn the_swept_test_agrees_with_dense_time_sampling(
        kind in 0u8..3, cx in 30.0f64..70.0, cy in 30.0f64..70.0, size in 0.5f64..6.0,
        motion in 0u8..8, speed in prop_oneof![0.0f64..50.0, 50.0f64..5000.0, 5000.0f64..80000.0],
        spin in prop_oneof![Just(0.0f64), -20.0f64..20.0, -500.0f64..500.0],
        ax in 20.0f64..80.0, ay in 20.0f64..80.0, step_x in -3.0f64..3.0, step_y in -3.0f64..3.0,
        r in 0.0f64..3.0, t0 in 0.0f64..50.0, dt in prop_oneof![Just(1.0f64), 0.01f64..2.0],
    ) {
        let w = world_with(kind, v(cx, cy), size, motion, speed, spin);
        let (a, b) = (v(ax, ay), v(ax + step_x, ay + step_y));
        let hit = w.swept_contact_during(a, b, r, f64::NEG_INFINITY, &mut PoseCache::at(&w, t0), t0, dt);
        let (dmin, tmin) = dense_min(&w, 0, a, b, t0, dt, 20_000);
        if dmin < r - 1e-9 {
            prop_assert!(hit.is_some(), "dense sampling finds separation {} at t = {tmin}, the swept test nothing", dmin - r);
        }
        if let Some(h) = hit {
            prop_assert!(h.time >= t0 - 1e-12 && h.time <= t0 + dt + 1e-12, "time {} outside the step", h.time);
            prop_assert!(h.clearance <= 0.0);
            let d = distance_at(&w, 0, a, b, t0, dt, h.time);
            prop_assert!(d <= r + 1e-6, "contact reported at t = {} where the separation is {} (dense minimum {} at {tmin})", h.time, d - r, dmin - r);
        }
    }

    /// A world where nothing moves takes its own tight loop, with the start's real clearance
    /// (which lets it skip every obstacle at once): the same answer as dense sampling.
    #[test]
    fn the_static_swept_test_agrees_with_dense_sampling(
        kind in 0u8..3, cx in 30.0f64..70.0, cy in 30.0f64..70.0, size in 0.5f64..6.0,
        ax in 20.0f64..80.0, ay in 20.0f64..80.0, step_x in -3.0f64..3.0, step_y in -3.0f64..3.0, r in 0.0f64..3.0,
    ) {
        let mut w = world_with(kind, v(cx, cy), size, 3, 0.0, 0.0);
        w.motions.clear();
        let (a, b) = (v(ax, ay), v(ax + step_x, ay + step_y));
        let clearance = w.clearance(a, r).0;
        let hit = w.swept_contact_during(a, b, r, clearance, &mut PoseCache::at(&w, 0.0), 0.0, 1.0);
        let (dmin, _) = dense_min(&w, 0, a, b, 0.0, 1.0, 20_000);
        if dmin < r - 1e-9 {
            prop_assert!(hit.is_some(), "dense sampling finds separation {}, the swept test nothing", dmin - r);
        }
        if let Some(h) = hit {
            prop_assert!(dmin <= r + 1e-6, "a contact where dense sampling keeps {} clear", dmin - r);
            prop_assert!(distance_at(&w, 0, a, b, 0.0, 1.0, h.time) <= r + 1e-6);
        }
    }
}
