//! The escapes: each gets the robot out of a scene built to trap the plain field, every run
//! terminates, boundary following keeps its clearance, random walks are reproducible, the
//! guided planner follows its global path, and a scene with no path ends honestly.

use apfplan::geometry::{Circle, Polygon, Shape, Vec2};
use apfplan::planner::*;
use apfplan::shortest_path::{shortest_path, Bound};
use apfplan::{Scenario, World};

fn world(obstacles: Vec<Shape>) -> World {
    World::new(Vec2::new(0.0, 0.0), Vec2::new(100.0, 60.0), false, obstacles)
}

fn bar(cx: f64, cy: f64, w: f64, h: f64) -> Shape {
    Shape::Polygon(Box::new(Polygon::rectangle(Vec2::new(cx, cy), [w, h], 0.0)))
}

/// A U opening toward the start, the goal behind it.
fn u_trap() -> (World, Vec2, Vec2) {
    (world(vec![bar(60.0, 30.0, 2.0, 24.0), bar(51.0, 41.0, 18.0, 2.0), bar(51.0, 19.0, 18.0, 2.0)]), Vec2::new(10.0, 30.0), Vec2::new(90.0, 30.0))
}

/// A corridor closed toward the goal, open behind the robot.
fn closed_corridor() -> (World, Vec2, Vec2) {
    (world(vec![bar(55.0, 36.0, 50.0, 2.0), bar(55.0, 24.0, 50.0, 2.0), bar(81.0, 30.0, 2.0, 14.0)]), Vec2::new(40.0, 30.0), Vec2::new(95.0, 30.0))
}

/// Two touching circles straight across the route.
fn touching_circles() -> (World, Vec2, Vec2) {
    let c = |y: f64| Shape::Circle(Circle { center: Vec2::new(50.0, y), radius: 6.0 });
    (world(vec![c(24.0), c(36.0)]), Vec2::new(10.0, 30.0), Vec2::new(90.0, 30.0))
}

fn run(w: &World, s: Vec2, g: Vec2, params: PlannerParams) -> PlanResult {
    plan(&Problem { world: w.clone(), start: s, goal: g, radius: 1.0, params })
}

fn with_chain(w: &World, kinds: &[EscapeKind]) -> PlannerParams {
    let mut p = Preset::Improved.params(w.diagonal());
    p.escape = p.escape.with_chain(kinds);
    p
}

#[test]
fn the_plain_field_is_trapped_in_every_test_scene() {
    for (w, s, g) in [u_trap(), closed_corridor(), touching_circles()] {
        let r = run(&w, s, g, Preset::Improved.params(w.diagonal()));
        assert_eq!(r.status, Status::LocalMinimum);
    }
}

#[test]
fn boundary_following_gets_out_of_every_trap() {
    for (name, (w, s, g)) in [("u", u_trap()), ("corridor", closed_corridor()), ("circles", touching_circles())] {
        for leave in [LeaveRule::Distance, LeaveRule::Bug2] {
            let mut p = with_chain(&w, &[EscapeKind::BoundaryFollowing]);
            p.escape.boundary.leave = leave;
            let r = run(&w, s, g, p);
            assert_eq!(r.status, Status::Reached, "{name} {leave:?}");
            assert!(r.escapes.iter().all(|e| e.kind == EscapeKind::BoundaryFollowing));
            assert!(!r.escapes.is_empty());
        }
    }
}

#[test]
fn the_other_escapes_get_out_of_the_traps_they_can() {
    let (w, s, g) = touching_circles();
    for kind in [EscapeKind::VirtualTarget, EscapeKind::RandomWalk, EscapeKind::VirtualObstacle] {
        let mut p = with_chain(&w, &[kind]);
        // The paper-literal goal offset cannot get round a wall; the lateral placement, far
        // enough out, can.
        p.escape.virtual_target.placement = Placement::Lateral;
        p.escape.virtual_target.lateral = 1.5;
        let r = run(&w, s, g, p);
        assert_eq!(r.status, Status::Reached, "{kind:?}");
        assert!(r.escapes.iter().all(|e| e.kind == kind) && !r.escapes.is_empty(), "{kind:?}");
    }
    // A chain: the virtual target first, boundary following on a repeated stall.
    let (w, s, g) = u_trap();
    let r = run(&w, s, g, with_chain(&w, &[EscapeKind::VirtualTarget, EscapeKind::BoundaryFollowing]));
    assert_eq!(r.status, Status::Reached);
    assert_eq!(r.escapes[0].kind, EscapeKind::VirtualTarget);
    assert!(r.escapes.iter().any(|e| e.kind == EscapeKind::BoundaryFollowing));
}

/// The escape budget: at most `max_escapes` escapes since the last progress (a stall nearer
/// the goal than every earlier one by more than the influence distance), so at most
/// `max_escapes · (1 + first stall's goal distance / influence)` in all.
fn assert_escape_budget(r: &PlanResult, goal: Vec2, p: &PlannerParams) {
    let d0 = p.field.repulsive.influence;
    let (mut best, mut since, mut resets) = (f64::INFINITY, 0usize, 0usize);
    for e in &r.escapes {
        let dg = e.stall_point.distance(goal);
        if best.is_infinite() || dg < best - d0 {
            best = dg;
            since = 0;
            resets += 1;
        }
        since += 1;
        assert!(since <= p.escape.max_escapes, "{since} escapes without progress, the budget is {}", p.escape.max_escapes);
    }
    if let Some(first) = r.escapes.first() {
        assert!(resets as f64 <= 1.0 + first.stall_point.distance(goal) / d0);
    }
}

#[test]
fn every_escape_run_terminates_within_its_budget() {
    for (w, s, g) in [u_trap(), closed_corridor(), touching_circles()] {
        for preset in Preset::ALL {
            let mut p = preset.params(w.diagonal());
            p.max_steps = 1500;
            let r = run(&w, s, g, p);
            assert!(r.steps <= 1500, "{preset:?}");
            assert_eq!(r.path.len(), r.steps + 1);
            assert_escape_budget(&r, g, &p);
            assert_eq!(r.reached(), r.final_goal_distance <= p.goal_tolerance);
        }
    }
}

#[test]
fn boundary_following_never_undercuts_its_clearance() {
    for (w, s, g) in [u_trap(), closed_corridor(), touching_circles()] {
        for setting in [0.5, 1.5, 3.0] {
            let mut p = with_chain(&w, &[EscapeKind::BoundaryFollowing]);
            p.escape.boundary.clearance = setting;
            let r = run(&w, s, g, p);
            assert_eq!(r.status, Status::Reached, "clearance {setting}");
            for e in &r.escapes {
                let end = e.released_step.unwrap();
                let at_stall = w.clearance(e.stall_point, 1.0).0;
                let mut floor = setting.min(0.5 * at_stall);
                for k in e.step..=end {
                    let c = w.clearance(r.path[k], 1.0).0;
                    assert!(c >= floor - 1e-9, "clearance {c} below {floor} at step {k} (setting {setting})");
                    if c >= setting {
                        floor = setting;
                    }
                }
            }
        }
    }
}

#[test]
fn a_fixed_side_goes_round_the_way_it_is_told() {
    let (w, s, g) = touching_circles();
    for (side, sign) in [(TurnSide::Left, -1.0), (TurnSide::Right, 1.0)] {
        let mut p = with_chain(&w, &[EscapeKind::BoundaryFollowing]);
        p.escape.boundary.side = side;
        let r = run(&w, s, g, p);
        assert_eq!(r.status, Status::Reached);
        // Obstacle on the left going left to right: the robot passes below (y < 30).
        let mid = r.path.iter().filter(|q| (q.x - 50.0).abs() < 1.0).map(|q| q.y - 30.0).next().unwrap();
        assert!(mid * sign > 5.0, "{side:?}: {mid}");
    }
}

#[test]
fn the_same_seed_gives_the_same_random_walk() {
    let (w, s, g) = touching_circles();
    let mut p = with_chain(&w, &[EscapeKind::RandomWalk]);
    p.escape.random_walk.seed = 7;
    let a = run(&w, s, g, p);
    let b = run(&w, s, g, p);
    assert_eq!(a, b);
    p.escape.random_walk.seed = 8;
    let c = run(&w, s, g, p);
    assert_ne!(a.path, c.path);
    // The walk's steps are collision-free unit steps.
    for e in &a.escapes {
        for k in e.step..e.released_step.unwrap_or(a.steps) {
            assert!(w.swept_contact(a.path[k], a.path[k + 1], 1.0).is_none());
        }
    }
}

#[test]
fn virtual_obstacles_stay_and_reshape_the_field() {
    let (w, s, g) = touching_circles();
    let r = run(&w, s, g, with_chain(&w, &[EscapeKind::VirtualObstacle]));
    assert_eq!(r.status, Status::Reached);
    for e in &r.escapes {
        assert_eq!(e.released_step, Some(e.step), "placed at once, never removed");
        assert!(e.target.distance(e.stall_point) > 0.0);
    }
    let vo = apfplan::field::VirtualObstacle::place(4.0, 2.0, Vec2::new(0.0, 0.0), Vec2::new(10.0, 0.0), 3.0, 1.0);
    // Analytic gradient against central differences.
    for q in [Vec2::new(0.3, 0.2), Vec2::new(-1.0, 2.0), Vec2::new(2.5, -0.5)] {
        let (_, grad) = vo.evaluate(q);
        let h = 1e-6;
        let fx = (vo.evaluate(q + Vec2::new(h, 0.0)).0 - vo.evaluate(q - Vec2::new(h, 0.0)).0) / (2.0 * h);
        let fy = (vo.evaluate(q + Vec2::new(0.0, h)).0 - vo.evaluate(q - Vec2::new(0.0, h)).0) / (2.0 * h);
        assert!((grad.x - fx).abs() < 1e-5 && (grad.y - fy).abs() < 1e-5, "{grad:?} vs ({fx}, {fy})");
    }
    // Its push at the stall point is `gain` times the attraction.
    let (_, grad) = vo.evaluate(Vec2::new(0.0, 0.0));
    assert!((grad.norm() - 6.0).abs() < 1e-9, "{}", grad.norm());
}

#[test]
fn the_guided_planner_follows_its_global_path() {
    let (w, s, g) = u_trap();
    let p = Preset::Guided.params(w.diagonal());
    let r = run(&w, s, g, p);
    assert_eq!(r.status, Status::Reached);
    let sp = shortest_path(&w, s, g, 1.0, Bound::Upper).unwrap();
    // The guide is the tangent-graph path: from the start to the goal, as short as the
    // visibility graph's (the symmetric U has two optimal sides), clear for the radius.
    assert_eq!((r.guide.first(), r.guide.last()), (Some(&s), Some(&g)));
    let guide_length = apfplan::metrics::path_length(&r.guide);
    assert!(guide_length <= sp.length * (1.0 + 1e-3), "{guide_length} vs {}", sp.length);
    assert!(r.guide.windows(2).all(|q| w.segment_is_clear(q[0], q[1], 1.0)));
    // Never farther from the global path than the carrot's lookahead, and not much longer.
    let d0 = p.field.repulsive.influence;
    for q in &r.path {
        let d = r.guide.windows(2).map(|w| apfplan::geometry::distance_point_segment(*q, w[0], w[1])).fold(f64::INFINITY, f64::min);
        assert!(d <= d0, "{d}");
    }
    assert!(r.path_length < 1.15 * sp.length, "{} vs {}", r.path_length, sp.length);
    // The pure field walks into the U; the guided one does not.
    assert!(r.path.iter().all(|q| !(q.x > 45.0 && q.x < 59.0 && (q.y - 30.0).abs() < 9.0)));
}

#[test]
fn no_path_at_all_ends_with_an_honest_status() {
    let ring = world(vec![bar(50.0, 21.0, 20.0, 2.0), bar(50.0, 39.0, 20.0, 2.0), bar(41.0, 30.0, 2.0, 20.0), bar(59.0, 30.0, 2.0, 20.0)]);
    let (s, g) = (Vec2::new(10.0, 30.0), Vec2::new(50.0, 30.0));
    let r = run(&ring, s, g, Preset::ImprovedBoundary.params(ring.diagonal()));
    assert_eq!(r.status, Status::Unreachable);
    // Two loops at each of the six clearances (the set one and five halvings) prove it.
    assert!(r.steps < 3000, "{}", r.steps);
    let r = run(&ring, s, g, Preset::Guided.params(ring.diagonal()));
    assert_eq!(r.status, Status::Unreachable);
    assert_eq!(r.steps, 0);
}

#[test]
fn smoothing_shortens_a_reached_path_and_keeps_it_valid() {
    let (w, s, g) = u_trap();
    let raw = run(&w, s, g, Preset::PaperBoundary.params(w.diagonal()));
    let p = Preset::PaperBoundarySmooth.params(w.diagonal());
    let smooth = run(&w, s, g, p);
    assert_eq!(smooth.status, Status::Reached);
    assert!(smooth.smoothed && !raw.smoothed);
    assert!(smooth.path_length < 0.8 * raw.path_length, "{} vs {}", smooth.path_length, raw.path_length);
    assert_eq!(smooth.path.first(), raw.path.first());
    assert_eq!(smooth.path.last(), raw.path.last());
    for k in 0..smooth.steps {
        assert!(smooth.path[k].distance(smooth.path[k + 1]) <= p.step * (1.0 + 1e-12));
        assert!(w.swept_contact(smooth.path[k], smooth.path[k + 1], 1.0).is_none());
    }
}

#[test]
fn escape_chains_parse_from_the_scenario_file() {
    let text = "version: 1\nworkspace: {bounds: [[0, 0], [100, 60]]}\nrobot: {start: [10, 30], goal: [90, 30], radius: 1}\nobstacles: []\n";
    let sc = Scenario::from_text(&format!("{text}planner:\n  preset: improved\n  escape:\n    kind: [virtual-target, boundary-following]\n    clearance: 2.5\n    leave: bug2\n    side: right\n    seed: 3\n")).unwrap();
    let p = sc.planner_params(None, None).unwrap();
    assert_eq!(p.escape.chain().collect::<Vec<_>>(), vec![EscapeKind::VirtualTarget, EscapeKind::BoundaryFollowing]);
    assert_eq!(p.escape.boundary.clearance, 2.5);
    assert_eq!(p.escape.boundary.leave, LeaveRule::Bug2);
    assert_eq!(p.escape.boundary.side, TurnSide::Right);
    assert_eq!(p.escape.random_walk.seed, 3);
    let e = Scenario::from_text(&format!("{text}planner:\n  preset: improved\n  escape:\n    kind: boundry-following\n")).unwrap_err().to_string();
    assert!(e.contains("planner.escape.kind") && e.contains("did you mean `boundary-following`"), "{e}");
    let sc = Scenario::from_text(&format!("{text}planner:\n  preset: paper+boundary\n  escape: {{kind: none}}\n")).unwrap();
    assert!(sc.planner_params(None, None).unwrap().escape.is_none());
    let sc = Scenario::from_text(&format!("{text}planner:\n  preset: improved\n  smooth: true\n  guide: {{lookahead: 4}}\n")).unwrap();
    let p = sc.planner_params(None, None).unwrap();
    assert!(p.smooth.is_some());
    assert_eq!(p.guide.unwrap().lookahead, 4.0);
}

/// Issue 11: on three `cylinders` scenes (seed 1) the robot stalled in a free pocket whose exits
/// are narrower than the followed level set; boundary following went round the pocket, left at
/// its tip toward the goal, and the field brought the robot back, about twenty times, until the
/// escape budget ended the plan `local_minimum`. A leave point that led back is not taken
/// again: the plans reach, every piece swept clear.
#[test]
fn boundary_following_does_not_leave_again_where_the_field_brought_it_back() {
    use apfplan::generate::{generate, Family};
    for index in [21, 72, 110] {
        let sc = generate(Family::Cylinders, 1, index).unwrap();
        for preset in [Preset::PaperBoundary, Preset::PaperBoundarySmooth] {
            let problem = sc.problem(Some(preset), None).unwrap();
            let r = plan(&problem);
            let name = format!("cylinders-1-{index:04} {}", preset.name());
            assert_eq!(r.status, Status::Reached, "{name}");
            assert_eq!(*r.path.last().unwrap(), sc.goal, "{name}");
            assert!(r.min_clearance >= 0.0, "{name}");
            for k in 0..r.path.len() - 1 {
                assert!(sc.world.swept_contact(r.path[k], r.path[k + 1], sc.radius).is_none(), "{name}: piece {k}");
            }
            if !r.smoothed {
                assert_escape_budget(&r, sc.goal, &problem.params);
            }
            // Between two stalls nearer the goal (the escape budget's progress), no follower
            // from within d0 of an earlier one's hit point ends where that one ended (the old
            // behaviour: the same false exit every time).
            let (d0, s) = (problem.params.field.repulsive.influence, problem.params.step);
            let (mut best, mut epoch, mut bf) = (f64::INFINITY, 0, Vec::new());
            for e in &r.escapes {
                let dg = e.stall_point.distance(sc.goal);
                if best.is_infinite() || dg < best - d0 {
                    best = dg;
                    epoch += 1;
                }
                if e.kind == EscapeKind::BoundaryFollowing {
                    bf.push((epoch, e));
                }
            }
            for (i, (ea, a)) in bf.iter().enumerate() {
                for (eb, b) in &bf[i + 1..] {
                    let same = ea == eb && a.stall_point.distance(b.stall_point) <= d0 && a.target.distance(b.target) <= s;
                    assert!(!same, "{name}: left at {:?} twice", b.target);
                }
            }
        }
    }
}

/// A random walk hands the robot back to the field a step clear of the obstacles (when it can
/// get there within its extra steps), so the field's first fixed step cannot collide: on
/// generated lattices and clutter (generated lattice 825419/37 once ended its last walk in the
/// wedge between two circles 0.2 apart, and the field's step then entered one of them), no
/// `ImprovedRandomWalk` plan collides and every walk's release point has room for a step.
#[test]
fn a_random_walk_hands_back_a_step_clear_of_the_obstacles() {
    use apfplan::generate::{generate, Family};
    let mut released = 0;
    for (family, seed, count) in [(Family::Lattice, 825419, 40), (Family::Lattice, 1, 40), (Family::Clutter, 1, 40), (Family::Random, 1, 40)] {
        for index in 0..count {
            let sc = generate(family, seed, index).unwrap();
            let problem = sc.problem(Some(Preset::ImprovedRandomWalk), None).unwrap();
            let r = apfplan::plan(&problem);
            let name = format!("{family:?}/{seed}/{index}");
            assert_ne!(r.status, Status::Collision, "{name}");
            for e in r.escapes.iter().filter(|e| e.kind == EscapeKind::RandomWalk) {
                if let Some(k) = e.released_step.filter(|&k| k < r.steps) {
                    let room = sc.world.nearest_boundary(r.path[k], sc.radius, &[]).clearance;
                    assert!(room > problem.params.step, "{name}: walk from step {} released at {k} with clearance {room}", e.step);
                    released += 1;
                }
            }
        }
    }
    assert!(released > 100, "{released} walks released");
}
