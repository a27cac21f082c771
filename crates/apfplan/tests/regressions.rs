//! Wrong results found in reviews, kept fixed.

use apfplan::generate::{generate, Family};
use apfplan::geometry::{Circle, Shape, Vec2};
use apfplan::planner::{plan, plan_in, Preset, Status};
use apfplan::shortest_path::{provably_disconnected, shortest_path, Bound};
use apfplan::World;

#[test]
fn a_reached_path_ends_on_the_goal_and_is_never_shorter_than_the_optimum() {
    // `apfplan generate random --count 30 --seed 424242` benched with traditional and paper
    // reported 8 of 60 reached paths shorter than the optimum (random-424242-0004: 74.95
    // against 75.23): the path stopped up to the goal tolerance short of the goal.
    for index in 0..30 {
        let sc = generate(Family::Random, 424242, index).unwrap();
        let lower = shortest_path(&sc.world, sc.start, sc.goal, sc.radius, Bound::Lower).unwrap().length;
        for preset in [Preset::Traditional, Preset::Paper] {
            let r = plan(&sc.problem(Some(preset), None).unwrap());
            if r.reached() {
                assert_eq!(*r.path.last().unwrap(), sc.goal, "index {index} {preset:?}");
                assert_eq!(r.final_goal_distance, 0.0);
                assert!(r.path_length >= lower, "index {index} {preset:?}: {} < {lower}", r.path_length);
            }
        }
    }
}

/// A ring of touching-but-one circles around the goal with a gap of `gap` between two of them.
fn ring_with_gap(gap: f64) -> (World, Vec2, Vec2) {
    let (c, big, n) = (Vec2::new(50.0, 50.0), 12.0, 24);
    // Circles on a ring of radius `big`, each of radius a bit more than half their spacing,
    // except between the last and the first: there the gap is `gap` wide.
    let spacing = 2.0 * std::f64::consts::PI * big / n as f64;
    let radius = 0.5 * spacing + 0.2;
    let mut obstacles = Vec::new();
    for k in 0..n {
        let a = 2.0 * std::f64::consts::PI * k as f64 / n as f64;
        let mut r = radius;
        if k == 0 || k == n - 1 {
            // Shrink the two circles at the gap so that the gap between them is `gap`.
            r = 0.5 * (spacing - gap);
        }
        obstacles.push(Shape::Circle(Circle { center: c + Vec2::new(a.cos(), a.sin()) * big, radius: r }));
    }
    (World::new(Vec2::ZERO, Vec2::new(100.0, 100.0), false, obstacles), Vec2::new(50.0, 5.0), c)
}

#[test]
fn a_closed_boundary_loop_is_unreachable_only_when_the_connectivity_check_proves_it() {
    // A robot of radius 0.5 fits through a gap of 1.02 with 0.01 to spare: boundary following
    // at its default clearance (halved three times) goes round the ring without a leave point,
    // which used to be reported as `unreachable` — a false status.
    let (w, s, g) = ring_with_gap(1.02);
    let r = 0.5;
    assert!(!provably_disconnected(&w, s, g, r));
    for preset in [Preset::ImprovedBoundary, Preset::PaperBoundary, Preset::Guided] {
        let p = preset.params(w.diagonal());
        let result = plan_in(&w, s, g, r, &p);
        assert_ne!(result.status, Status::Unreachable, "{preset:?}");
    }
    // Closed for the robot: now `unreachable` is proven.
    let (w, s, g) = ring_with_gap(0.98);
    assert!(provably_disconnected(&w, s, g, r));
    let result = plan_in(&w, s, g, r, &Preset::ImprovedBoundary.params(w.diagonal()));
    assert_eq!(result.status, Status::Unreachable);
}

#[test]
fn huge_numbers_are_refused_with_their_range_and_never_reach_a_plan_as_nan() {
    let base = "version: 1\nrobot: {start: [10, 10], goal: [90, 90]}\nworkspace: {bounds: [[0, 0], [100, 100]]}\n";
    for (extra, field) in [
        ("time_step: 1e308\n", "time_step"),
        ("planner: {attractive: {gain: 1e308}}\n", "planner.attractive.gain"),
        ("planner: {motion: {kind: gradient, alpha: 1e308}}\n", "planner.motion.alpha"),
        ("planner: {escape: {offset: 1e308}}\n", "planner.escape.offset"),
        ("planner: {repulsive: {velocity_gain: 1e308}}\n", "planner.repulsive.velocity_gain"),
        ("planner: {goal_tolerance: 1e9}\n", "planner.goal_tolerance"),
        ("obstacles:\n  - {shape: circle, center: [50, 50], radius: 2, motion: {kind: waypoints, points: [[50, 50], [60, 60]], speed: 1e300}}\n", "speed"),
    ] {
        let e = apfplan::Scenario::from_text(&format!("{base}{extra}")).and_then(|s| s.problem(None, None).map(|_| ())).unwrap_err();
        assert!(e.to_string().contains(field), "{extra}: {e}");
    }
    // At the largest accepted values the plan stays finite.
    let text = format!("{base}planner: {{motion: {{kind: gradient, alpha: 1e9}}, attractive: {{gain: 1e9}}}}\n");
    let r = plan(&apfplan::Scenario::from_text(&text).unwrap().problem(None, None).unwrap());
    assert!(r.path.iter().all(|q| q.x.is_finite() && q.y.is_finite()) && r.path_length.is_finite(), "{:?}", r.status);
}

#[test]
fn escapes_that_never_move_the_robot_end_the_plan_within_a_bounded_count() {
    // A robot between a disc and the workspace bound (no walls): every field step would leave
    // the workspace, a stall; each virtual obstacle placed there leaves it so, and the bumps
    // piled up at step 0 until `max_escapes` (quadratic work: 1e5 escapes took 34 s). Now at
    // most a few escapes a step, and the plan ends `local_minimum`.
    let w = World::new(Vec2::ZERO, Vec2::new(100.0, 100.0), false, vec![Shape::Circle(Circle { center: Vec2::new(3.0, 50.0), radius: 1.5 })]);
    let mut p = Preset::ImprovedVirtualObstacle.params(w.diagonal());
    p.escape.max_escapes = 10_000;
    let r = plan_in(&w, Vec2::new(0.6, 50.0), Vec2::new(90.0, 50.0), 0.5, &p);
    assert_eq!(r.status, Status::LocalMinimum);
    assert_eq!(r.steps, 0);
    assert_eq!(r.escapes.len(), apfplan::planner::escape::MAX_ESCAPES_PER_STEP, "all at step 0, then the cap");
}

/// Smoothing once doubled a path's points every round where nothing could be shortcut and
/// returned 33,416 steps for a plan of at most 5,000 (found by the conformance suite).
#[test]
fn a_smoothed_path_never_has_more_steps_than_were_walked() {
    let sc = generate(Family::Cylinders, 158117, 617).unwrap();
    let problem = sc.problem(Some(Preset::PaperBoundarySmooth), None).unwrap();
    let r = plan(&problem);
    assert_eq!(r.path.len(), r.steps + 1);
    assert!(r.steps <= problem.params.max_steps, "{} steps", r.steps);
    let walked = plan(&sc.problem(Some(Preset::PaperBoundary), None).unwrap());
    assert_eq!(walked.status, r.status);
    if r.smoothed {
        assert!(r.steps <= walked.steps && r.path_length <= walked.path_length * (1.0 + 1e-12));
    }
}

#[test]
fn a_long_way_through_a_cylinder_field_is_not_cut_off_by_the_escape_budget() {
    // `paper+boundary` on `cylinders` seed 1 index 5 (`apfplan generate cylinders --seed 1`):
    // boundary following crossed the first band of cylinders and stalled again 5 m further
    // on, where the 21st escape of the plan was refused (`local_minimum` after 1180 steps).
    // The budget now counts escapes since the last progress toward the goal, and the first
    // band's gaps (clearance 0.029 m) are passed at the narrowed clearance. Since boundary
    // following no longer leaves twice where the field brought it back, the way takes 16
    // escapes, so the budget is set below that here.
    let sc = generate(Family::Cylinders, 1, 5).unwrap();
    let mut problem = sc.problem(Some(Preset::PaperBoundary), None).unwrap();
    problem.params.escape.max_escapes = 10;
    let r = plan(&problem);
    assert_eq!(r.status, Status::Reached, "{} escapes, {} steps", r.escapes.len(), r.steps);
    assert!(r.escapes.len() > 10, "the way takes more escapes than the budget: {}", r.escapes.len());
}

#[test]
fn a_plan_within_the_goal_tolerance_at_its_last_step_does_not_walk_past_the_step_budget() {
    // The conformance suite's proptest (seed 718655, index 88 of `lattice`,
    // `improved+random-walk`) found a plan `reached` after 5001 steps of 5000: the robot came
    // within the goal tolerance at its last step and the final leg to the goal went on.
    let sc = generate(Family::Lattice, 718655, 88).unwrap();
    let problem = sc.problem(Some(Preset::from_name("improved+random-walk").unwrap()), None).unwrap();
    let r = plan(&problem);
    assert!(r.steps <= problem.params.max_steps, "{:?} after {} steps of {}", r.status, r.steps, problem.params.max_steps);
    assert_eq!(r.path.len(), r.steps + 1);
    if r.reached() {
        assert_eq!(*r.path.last().unwrap(), sc.goal);
    } else {
        assert_eq!(r.status, Status::MaxSteps);
    }
}
