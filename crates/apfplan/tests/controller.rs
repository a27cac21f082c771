//! The online controller: `update()` in a loop against the scenario's world is `plan()` (one
//! step rule), a unicycle keeps its limits every cycle and its path integrates its commands
//! exactly, arcs are covered by their chords, the point cloud's queries are exact, a
//! scan-only robot escapes the U trap, and bad inputs are one-line errors.

use apfplan::generate::{generate, Family};
use apfplan::geometry::{distance_point_segment, Vec2};
use apfplan::planner::{
    arc_chords, integrate, plan_robot, wrap_angle, ControlStatus, Controller, DiffDrive, Input, Kinematics, PlannerParams, Preset, Robot, Scan, Status,
};
use apfplan::world::PointCloud;
use apfplan::{plan, Scenario, World};
use proptest::prelude::*;

const SCENES: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../../python/apfplan/scenarios");

fn bundled_static() -> Vec<(String, Scenario)> {
    let mut out = Vec::new();
    for entry in std::fs::read_dir(SCENES).unwrap() {
        let path = entry.unwrap().path();
        if path.extension().is_some_and(|e| e == "yaml") {
            let sc = Scenario::from_text(&std::fs::read_to_string(&path).unwrap()).unwrap();
            if !sc.world.is_dynamic() {
                out.push((path.file_name().unwrap().to_string_lossy().into_owned(), sc));
            }
        }
    }
    out.sort_by(|a, b| a.0.cmp(&b.0));
    out
}

fn input(p: Vec2, heading: f64, speed: f64, yaw_rate: f64, t: f64) -> Input<'static> {
    Input { position: p, heading, velocity: Vec2::new(heading.cos(), heading.sin()) * speed, yaw_rate, t, obstacles: None, scan: None }
}

/// The path of `update()` run in a loop on the scenario's world (nothing sensed).
fn update_loop(sc: &Scenario, params: PlannerParams) -> (Vec<Vec2>, ControlStatus) {
    let (robot, _) = sc.robot(&params).unwrap();
    let mut c = Controller::new(params, robot, sc.goal).with_period(sc.world.time_step).with_world(&sc.world);
    let mut p = sc.start;
    let mut path = vec![p];
    for k in 0..=params.max_steps + 1 {
        let o = c.update(&input(p, 0.0, 0.0, 0.0, k as f64 * sc.world.time_step)).unwrap();
        if o.status != ControlStatus::Moving {
            if o.status == ControlStatus::Reached && o.next != p {
                path.push(o.next);
            }
            return (path, o.status);
        }
        p = o.next;
        path.push(p);
    }
    panic!("the controller did not end within max_steps");
}

fn same_as_plan(name: &str, sc: &Scenario, preset: Preset) {
    let params = sc.planner_params(Some(preset), None).unwrap();
    let r = plan(&sc.problem(Some(preset), None).unwrap());
    let (path, status) = update_loop(sc, params);
    assert_eq!(path, r.path, "{name} {preset:?}");
    // A plan that ends in a collision: the controller says so as its own status.
    let want = match r.status {
        Status::Reached => ControlStatus::Reached,
        Status::Collision => ControlStatus::Collision,
        s => ControlStatus::Failed(s),
    };
    assert_eq!(status, want, "{name} {preset:?}");
}

/// Presets whose plan is the controller alone (`guided` adds its guide stage's carrot and the
/// smoothing preset shortcuts the path afterwards: both are plan()'s stages).
fn loop_presets() -> impl Iterator<Item = Preset> {
    Preset::ALL.into_iter().filter(|&p| p != Preset::Guided && p != Preset::PaperBoundarySmooth)
}

/// A plan that ends in a collision: two circles 0.5 apart across the route of a robot of
/// radius 0.1 whose fixed step (0.5) is longer than its clearance in the gap; the plain field
/// steps into the lower circle at step 9. (The random property test below once met such a
/// scene, generated lattice 825419/37 with `ImprovedRandomWalk`, and failed on the status
/// mapping, not the drivers; that walk no longer ends where the field's step collided.)
#[test]
fn update_in_a_loop_is_plan_when_the_plan_ends_in_a_collision() {
    let text = "version: 1\nworkspace:\n  bounds: [[0, -5], [10, 5]]\nrobot:\n  start: [0.5, 0.3]\n  goal: [9.5, -0.3]\n  radius: 0.1\n\
                planner:\n  step: 0.5\nobstacles:\n- {shape: circle, center: [5, 1.25], radius: 1}\n- {shape: circle, center: [5, -1.25], radius: 1}\n";
    let sc = Scenario::from_text(text).unwrap();
    let r = plan(&sc.problem(Some(Preset::Traditional), None).unwrap());
    assert_eq!((r.status, r.steps, r.collision.map(|c| c.contact)), (Status::Collision, 9, Some(apfplan::world::Contact::Obstacle(1))));
    same_as_plan("two circles 0.5 apart", &sc, Preset::Traditional);
}

/// A plan that leaves the workspace (no walls): `plan()`'s swept test ends it in a collision
/// with the workspace, and the controller, fed its own moves, stops with `Collision` at the
/// next cycle, outside the bounds (before, it went on steering outside the workspace).
#[test]
fn update_in_a_loop_is_plan_when_the_plan_leaves_the_workspace() {
    let sc = generate(Family::Lattice, 1, 18).unwrap();
    for preset in [Preset::Paper, Preset::Traditional] {
        let r = plan(&sc.problem(Some(preset), None).unwrap());
        assert_eq!((r.status, r.steps, r.collision.map(|c| c.contact)), (Status::Collision, 57, Some(apfplan::world::Contact::Workspace)), "{preset:?}");
        same_as_plan("lattice/1/18", &sc, preset);
    }
    let params = sc.planner_params(Some(Preset::Paper), None).unwrap();
    let (robot, _) = sc.robot(&params).unwrap();
    let mut c = Controller::new(params, robot, sc.goal).with_world(&sc.world);
    let outside = Vec2::new(sc.world.lo.x - 1.0, sc.start.y);
    let o = c.update(&input(outside, 0.0, 0.0, 0.0, 0.0)).unwrap();
    assert_eq!(o.status, ControlStatus::Collision);
    assert_eq!(o.clearance, -1.0 - sc.radius);
    assert_eq!(o.next, outside);
}

#[test]
fn update_in_a_loop_is_plan_on_every_static_bundled_scene() {
    for (name, sc) in bundled_static() {
        for preset in loop_presets() {
            same_as_plan(&name, &sc, preset);
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 12, ..ProptestConfig::default() })]
    #[test]
    fn update_in_a_loop_is_plan_on_generated_scenes(seed in 0u64..1_000_000, index in 0u64..100, f in 0usize..5) {
        let sc = generate(Family::ALL[f], seed, index).unwrap();
        for preset in [Preset::Paper, Preset::ImprovedBoundary, Preset::ImprovedRandomWalk, Preset::ImprovedVirtualObstacle] {
            same_as_plan(&format!("{f}/{seed}/{index}"), &sc, preset);
        }
    }
}

fn diff_drive(sc: &Scenario) -> Scenario {
    sc.with_settings(&["robot.kinematics=diff-drive"]).unwrap()
}

fn fig3() -> Scenario {
    Scenario::from_text(&std::fs::read_to_string(format!("{SCENES}/paper-fig3.yaml")).unwrap()).unwrap()
}

#[test]
fn a_unicycle_keeps_its_limits_every_cycle_and_moves_exactly_as_commanded() {
    for limits in [(1.5, 90.0, 1.5, 90.0), (1.0, 30.0, 0.5, 20.0), (3.0, 180.0, 10.0, 360.0)] {
        let sc = fig3()
            .with_settings(&[
                "robot.kinematics=diff-drive".to_string(),
                format!("robot.max_speed={}", limits.0),
                format!("robot.max_yaw_rate={}", limits.1),
                format!("robot.max_accel={}", limits.2),
                format!("robot.max_yaw_accel={}", limits.3),
            ])
            .unwrap();
        let params = sc.planner_params(None, None).unwrap();
        let (robot, h0) = sc.robot(&params).unwrap();
        let Kinematics::DiffDrive(dd) = robot.kinematics else { panic!("diff-drive") };
        let dt = sc.world.time_step;
        let mut c = Controller::new(params, robot, sc.goal).with_period(dt).with_world(&sc.world);
        let (mut p, mut h, mut v, mut w) = (sc.start, h0, 0.0, 0.0);
        let mut status = ControlStatus::Moving;
        for k in 0..params.max_steps {
            let o = c.update(&input(p, h, v, w, k as f64 * dt)).unwrap();
            status = o.status;
            if status != ControlStatus::Moving {
                break;
            }
            let (nv, nw) = (o.command.speed, o.command.yaw_rate);
            let eps = 1e-12;
            assert!((0.0..=dd.max_speed + eps).contains(&nv), "{limits:?} cycle {k}: v {nv}");
            assert!(nw.abs() <= dd.max_yaw_rate + eps, "{limits:?} cycle {k}: w {nw}");
            assert!((nv - v).abs() <= dd.max_accel * dt + eps, "{limits:?} cycle {k}: dv {}", nv - v);
            assert!((nw - w).abs() <= dd.max_yaw_accel * dt + eps, "{limits:?} cycle {k}: dw {}", nw - w);
            assert_eq!((o.next, o.next_heading), integrate(p, h, nv, nw, dt), "{limits:?} cycle {k}");
            (p, h, v, w) = (o.next, o.next_heading, nv, nw);
        }
        assert_eq!(status, ControlStatus::Reached, "{limits:?}");
        assert!(p.distance(sc.goal) <= params.goal_tolerance);
    }
}

#[test]
fn plan_with_a_unicycle_reaches_fig3_with_headings_and_feasible_arcs() {
    let sc = diff_drive(&fig3());
    let params = sc.planner_params(None, None).unwrap();
    let (robot, h0) = sc.robot(&params).unwrap();
    let Kinematics::DiffDrive(dd) = robot.kinematics else { panic!("diff-drive") };
    let r = plan_robot(&sc.world, sc.start, h0, sc.goal, &robot, &params);
    assert_eq!(r.status, Status::Reached);
    assert_eq!(r.headings.len(), r.path.len());
    assert!(r.final_goal_distance <= params.goal_tolerance);
    let dt = sc.world.time_step;
    for k in 1..r.path.len() {
        let turn = wrap_angle(r.headings[k] - r.headings[k - 1]).abs();
        assert!(turn <= dd.max_yaw_rate * dt + 1e-9, "step {k}: turn {turn}");
        assert!(r.path[k].distance(r.path[k - 1]) <= dd.max_speed * dt + 1e-9, "step {k}");
        assert!(r.path[k].is_finite() && r.headings[k].is_finite());
    }
    // A holonomic plan has no headings.
    assert!(plan(&fig3().problem(None, None).unwrap()).headings.is_empty());
}

/// Found by the proptest below: one chord for an arc of 1.7 turns (k from the tolerance alone)
/// with the half-turn sagitta formula, which bounds nothing past a half turn.
#[test]
fn an_arc_of_more_than_a_half_turn_is_cut_into_chords_of_at_most_a_half_turn() {
    let (v, w, tau, tol) = (0.1236, -5.658, 1.918, 0.4167);
    let (k, sag) = arc_chords(v, w, tau, tol);
    assert!(k as f64 >= (w * tau).abs() / std::f64::consts::PI, "{k} chords");
    let p0 = Vec2::new(1.0, -2.0);
    for j in 0..k {
        let (a, _) = integrate(p0, 0.0, v, w, tau * j as f64 / k as f64);
        let (b, _) = integrate(p0, 0.0, v, w, tau * (j + 1) as f64 / k as f64);
        for m in 0..=200 {
            let (q, _) = integrate(p0, 0.0, v, w, tau * (j as f64 + m as f64 / 200.0) / k as f64);
            assert!(distance_point_segment(q, a, b) <= sag + 1e-12, "chord {j}");
        }
    }
}

proptest! {
    #[test]
    fn the_chords_of_an_arc_grown_by_the_sagitta_cover_it(v in 0.0f64..10.0, w in -6.0f64..6.0, tau in 0.01f64..2.0, h in -4.0f64..4.0, tol in 1e-4f64..1.0) {
        let (k, sag) = arc_chords(v, w, tau, tol);
        prop_assert!((1..=apfplan::planner::MAX_CHORDS).contains(&k));
        if k < apfplan::planner::MAX_CHORDS {
            prop_assert!(sag <= tol * (1.0 + 1e-9) + 1e-15, "sagitta {} > tolerance {}", sag, tol);
        }
        let p0 = Vec2::new(1.0, -2.0);
        for j in 0..k {
            let (a, _) = integrate(p0, h, v, w, tau * j as f64 / k as f64);
            let (b, _) = integrate(p0, h, v, w, tau * (j + 1) as f64 / k as f64);
            for m in 0..=20 {
                let s = tau * (j as f64 + m as f64 / 20.0) / k as f64;
                let (q, _) = integrate(p0, h, v, w, s);
                let d = distance_point_segment(q, a, b);
                prop_assert!(d <= sag + 1e-9 * (1.0 + v * tau), "chord {}: {} > {}", j, d, sag);
            }
        }
    }

    #[test]
    fn integrate_is_the_unicycle_arc(v in 0.0f64..10.0, w in -6.0f64..6.0, tau in 0.0f64..2.0, h in -4.0f64..4.0) {
        let (q, h1) = integrate(Vec2::ZERO, h, v, w, tau);
        prop_assert!((h1 - (h + w * tau)).abs() < 1e-12);
        // Fine Euler sums of the same motion converge to the closed form.
        let n = 20_000;
        let (mut e, mut th) = (Vec2::ZERO, h);
        for _ in 0..n {
            let d = tau / n as f64;
            e += Vec2::new((th + 0.5 * w * d).cos(), (th + 0.5 * w * d).sin()) * (v * d);
            th += w * d;
        }
        prop_assert!(q.distance(e) <= 1e-6 * (1.0 + v * tau), "{:?} vs {:?}", q, e);
    }

    #[test]
    fn point_cloud_queries_are_exact(pts in prop::collection::vec((-50.0f64..50.0, -50.0f64..50.0), 0..300),
                                      qx in -80.0f64..80.0, qy in -80.0f64..80.0, bx in -80.0f64..80.0, by in -80.0f64..80.0, r in 0.0f64..5.0) {
        let pts: Vec<Vec2> = pts.into_iter().map(|(x, y)| Vec2::new(x, y)).collect();
        let cloud = PointCloud::new(&pts);
        let (q, b) = (Vec2::new(qx, qy), Vec2::new(bx, by));
        let brute = pts.iter().map(|&p| p.distance(q)).fold(f64::INFINITY, f64::min);
        match cloud.nearest(q) {
            None => prop_assert!(pts.is_empty()),
            Some((d, at)) => {
                prop_assert_eq!(d, brute);
                prop_assert_eq!(at.distance(q), d);
            }
        }
        prop_assert!(cloud.lower_bound(q) <= brute);
        let limited = cloud.nearest_within(q, 10.0);
        prop_assert_eq!(limited.is_some(), brute <= 10.0);
        let seg = pts.iter().map(|&p| distance_point_segment(p, q, b)).fold(f64::INFINITY, f64::min);
        prop_assert_eq!(cloud.segment_distance(q, b), seg);
        match cloud.swept_contact(q, b, r) {
            None => prop_assert!(seg > r),
            Some((c, tau)) => {
                prop_assert!(seg <= r);
                prop_assert!((c - (seg - r)).abs() < 1e-9);
                // The first contact: the disc at tau touches a point, before it none does.
                let at = q + (b - q) * tau;
                let touch = pts.iter().map(|&p| p.distance(at)).fold(f64::INFINITY, f64::min);
                prop_assert!(touch <= r * (1.0 + 1e-9) + 1e-9, "{} > {}", touch, r);
                let before = q + (b - q) * (tau * (1.0 - 1e-6));
                if tau > 1e-6 {
                    let clear = pts.iter().map(|&p| p.distance(before)).fold(f64::INFINITY, f64::min);
                    prop_assert!(clear >= r * (1.0 - 1e-6) - 1e-9);
                }
            }
        }
    }
}

/// The grid order of a point cloud as the first implementation computed it (kept here as the
/// reference of the faster rebuild): bounding box, about one point per cell (at most 128 a
/// side), cells row-major, each cell's points in their given order.
fn reference_cell_order(pts: &[Vec2]) -> Vec<Vec2> {
    let n = pts.len();
    if n == 0 {
        return Vec::new();
    }
    let (mut lo, mut hi) = (Vec2::new(f64::INFINITY, f64::INFINITY), Vec2::new(f64::NEG_INFINITY, f64::NEG_INFINITY));
    for q in pts {
        lo.x = if q.x < lo.x { q.x } else { lo.x };
        lo.y = if q.y < lo.y { q.y } else { lo.y };
        hi.x = if q.x > hi.x { q.x } else { hi.x };
        hi.y = if q.y > hi.y { q.y } else { hi.y };
    }
    let (w, h) = ((hi.x - lo.x).max(0.0), (hi.y - lo.y).max(0.0));
    let cell = ((w * h / n as f64).sqrt()).max(w.max(h) / 128.0).max(1e-9 * (1.0 + w.max(h)));
    let (nx, ny) = (((w / cell) as i64 + 1).min(128), ((h / cell) as i64 + 1).min(128));
    let inv = 1.0 / cell;
    let key = |q: &Vec2| {
        let i = (((q.x - lo.x) * inv) as i64).min(nx - 1);
        let j = (((q.y - lo.y) * inv) as i64).min(ny - 1);
        j * nx + i
    };
    let mut out = pts.to_vec();
    out.sort_by_key(key); // stable: a cell keeps the given order
    out
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(256))]

    /// The rebuild (one cell per point, stable counting sort, buffers reused across
    /// rebuilds of different sizes) gives the reference grid order bit for bit, and a reused
    /// cloud equals a fresh one.
    #[test]
    fn point_cloud_rebuild_is_the_reference_grid_order(
        sets in prop::collection::vec(
            (prop::collection::vec((-50.0f64..50.0, -50.0f64..50.0), 0..400), 0u8..4),
            1..5,
        ),
    ) {
        let mut reused = PointCloud::default();
        for (pts, kind) in sets {
            let pts: Vec<Vec2> = pts
                .into_iter()
                .map(|(x, y)| match kind {
                    // Clustered (many points per cell), collinear (a flat box), duplicated.
                    0 => Vec2::new(x, y),
                    1 => Vec2::new(x * 1e-3, y * 1e-3),
                    2 => Vec2::new(x, 7.0),
                    _ => Vec2::new((x / 10.0).round(), (y / 10.0).round() * -0.0),
                })
                .collect();
            reused.rebuild(pts.iter().copied());
            let fresh = PointCloud::new(&pts);
            prop_assert_eq!(&reused, &fresh);
            let want = reference_cell_order(&pts);
            prop_assert_eq!(fresh.points().len(), want.len());
            for (a, b) in fresh.points().iter().zip(&want) {
                prop_assert!(a.x.to_bits() == b.x.to_bits() && a.y.to_bits() == b.y.to_bits(), "{:?} vs {:?}", a, b);
            }
            let mut with = PointCloud::default();
            with.rebuild_with(|raw| raw.extend_from_slice(&pts));
            prop_assert_eq!(&with, &fresh);
        }
    }
}

/// A 360-beam scan of `world` from `p` (heading 0, no offset).
fn scan_of(world: &World, p: Vec2, range_max: f64) -> Vec<f64> {
    (0..360).map(|k| (k as f64).to_radians() - std::f64::consts::PI).map(|a| world.ray_range(p, Vec2::new(a.cos(), a.sin()), 0.0, range_max)).collect()
}

fn scan_only(sc: &Scenario, preset: Preset) -> (ControlStatus, Vec2, usize) {
    let params = sc.planner_params(Some(preset), None).unwrap();
    let (robot, _) = sc.robot(&params).unwrap();
    let mut known = sc.world.statics();
    known.obstacles.clear();
    let mut c = Controller::new(params, robot, sc.goal).with_period(sc.world.time_step).with_world(&known);
    let range_max = 0.25 * sc.world.diagonal();
    let mut p = sc.start;
    for k in 0..params.max_steps {
        let ranges = scan_of(&sc.world, p, range_max);
        let scan =
            Scan { ranges: &ranges, angle_min: -std::f64::consts::PI, angle_increment: 1f64.to_radians(), range_max, offset: Vec2::ZERO, offset_yaw: 0.0 };
        let o = c.update(&Input { scan: Some(&scan), ..input(p, 0.0, 0.0, 0.0, k as f64) }).unwrap();
        assert!(sc.world.clearance(p, sc.radius).0 > 0.0, "cycle {k}: the robot at {p:?} touches an obstacle");
        if o.status != ControlStatus::Moving {
            return (o.status, p, c.escapes().len());
        }
        assert!(sc.world.swept_contact(p, o.next, sc.radius).is_none(), "cycle {k}: the move {p:?} -> {:?} hits", o.next);
        p = o.next;
    }
    (ControlStatus::Failed(Status::MaxSteps), p, c.escapes().len())
}

#[test]
fn a_scan_only_robot_escapes_the_u_trap_and_the_paper_method_says_why_not() {
    let sc = Scenario::from_text(&std::fs::read_to_string(format!("{SCENES}/u-trap.yaml")).unwrap()).unwrap();
    let (status, p, escapes) = scan_only(&sc, Preset::ImprovedBoundary);
    assert_eq!(status, ControlStatus::Reached, "ended at {p:?}");
    assert!(escapes >= 1, "boundary following ran");
    // The paper's own method stalls in the trap with the scan as with the shapes: the goal
    // factor and the virtual target act on the scan's field, and it says so.
    let (status, _, escapes) = scan_only(&sc, Preset::Paper);
    assert_eq!(status, ControlStatus::Failed(Status::LocalMinimum));
    assert!(escapes >= 1, "the virtual target was tried");
}

#[test]
fn bad_inputs_are_one_line_errors() {
    let sc = fig3();
    let params = sc.planner_params(None, None).unwrap();
    let mut c = Controller::new(params, Robot::holonomic(sc.radius), sc.goal);
    let e = c.update(&input(Vec2::new(f64::NAN, 1.0), 0.0, 0.0, 0.0, 0.0)).unwrap_err().to_string();
    assert_eq!(e, "position.x: must be finite, got NaN");
    c.update(&input(sc.start, 0.0, 0.0, 0.0, 5.0)).unwrap();
    let e = c.update(&input(sc.start, 0.0, 0.0, 0.0, 4.0)).unwrap_err().to_string();
    assert!(e.starts_with("t: must not decrease"), "{e}");
    let ranges = [1.0, 2.0];
    let scan = Scan { ranges: &ranges, angle_min: 0.0, angle_increment: 0.1, range_max: -1.0, offset: Vec2::ZERO, offset_yaw: 0.0 };
    let e = c.update(&Input { scan: Some(&scan), ..input(sc.start, 0.0, 0.0, 0.0, 6.0) }).unwrap_err().to_string();
    assert!(e.starts_with("scan.range_max:"), "{e}");
    for (setting, path) in [
        ("robot.max_speed=-1", "robot.max_speed"),
        ("robot.max_yaw_rate=.inf", "robot.max_yaw_rate"),
        ("robot.heading=1000", "robot.heading"),
        ("robot.kinematics=tank", "robot.kinematics"),
    ] {
        let settings = ["robot.kinematics=diff-drive", setting];
        let e = sc.with_settings(&settings).unwrap_err();
        assert_eq!(e.path, path, "{setting}: {e}");
        assert!(!e.to_string().contains('\n'), "{e}");
    }
    let e = sc.with_settings(&["robot.max_accel=2"]).unwrap_err();
    assert_eq!((e.path.as_str(), e.message.as_str()), ("robot.max_accel", "applies only to `kinematics: diff-drive`"));
    let text = std::fs::read_to_string(format!("{SCENES}/paper-fig3.yaml")).unwrap().replace("radius: 0}", "radius: 0, kinematics: diff-drive, max_speed: 0}");
    let e = Scenario::from_text(&text).unwrap_err();
    assert_eq!(e.path, "robot.max_speed");
    assert_eq!(e.line, Some(6), "{e}");
    let _ = DiffDrive { max_speed: 1.0, max_yaw_rate: 1.0, max_accel: 1.0, max_yaw_accel: 1.0 };
}
