//! Scenario parsing and validation: every error names its field path and, where known, line.

use apfplan::planner::Preset;
use apfplan::scenario::PlannerSpec;
use apfplan::Scenario;

const GOOD: &str = "version: 1
name: t
workspace: {bounds: [[0, 0], [100, 60]]}
robot: {start: [10, 30], goal: [90, 30], radius: 1}
obstacles:
  - {shape: circle, center: [50, 30], radius: 5}
  - {shape: polygon, vertices: [[60, 10], [70, 10], [65, 20]]}
";

fn err(text: &str) -> String {
    Scenario::from_text(text).expect_err("should fail").to_string()
}

#[test]
fn a_good_file_and_its_json_twin() {
    let sc = Scenario::from_text(GOOD).unwrap();
    assert_eq!(sc.world.obstacles.len(), 2);
    let json = sc.to_json().to_string();
    let again = Scenario::from_text(&json).unwrap();
    assert_eq!(again.world, sc.world);
    let yaml = Scenario::from_text(&sc.to_yaml()).unwrap();
    assert_eq!(yaml.world, sc.world);
}

#[test]
fn unknown_keys_suggest_the_right_one_with_the_line() {
    let e = err(&GOOD.replace("radius: 5}", "radus: 5}"));
    assert!(e.contains("line 6"), "{e}");
    assert!(e.contains("`radus`") && e.contains("did you mean `radius`"), "{e}");
    assert!(e.contains("obstacles[0]"), "{e}");
}

#[test]
fn polygon_errors_name_the_obstacle_and_its_line() {
    let e = err(&GOOD.replace("[[60, 10], [70, 10], [65, 20]]", "[[60, 10], [70, 10]]"));
    assert_eq!(e, "line 7: obstacles[1].vertices: a polygon needs at least 3 vertices, got 2");
    let e = err(&GOOD.replace("[[60, 10], [70, 10], [65, 20]]", "[[60, 10], [70, 20], [70, 10], [60, 20]]"));
    assert!(e.starts_with("line 7: obstacles[1].vertices: the polygon is self-intersecting"), "{e}");
}

#[test]
fn numbers_must_be_finite_and_in_range() {
    assert!(err(&GOOD.replace("radius: 5}", "radius: .nan}")).contains("obstacles[0].radius: must be a finite number"));
    assert!(err(&GOOD.replace("[90, 30]", "[.inf, 30]")).contains("robot.goal[0]: must be a finite number"));
    assert!(err(&GOOD.replace("radius: 1}", "radius: -1}")).contains("robot.radius: must be >= 0"));
    assert!(err(&GOOD.replace("radius: 5}", "radius: 0}")).contains("obstacles[0].radius: must be > 0"));
    let e = err(&format!("{GOOD}planner: {{repulsive: {{gain: -3}}}}\n"));
    assert!(e.contains("planner.repulsive.gain: must be > 0"), "{e}");
}

#[test]
fn start_and_goal_must_be_free_and_inside() {
    let e = err(&GOOD.replace("start: [10, 30]", "start: [50, 30]"));
    assert!(e.contains("robot.start") && e.contains("inside or touching obstacles[0]"), "{e}");
    let e = err(&GOOD.replace("goal: [90, 30]", "goal: [100, 30]"));
    assert!(e.contains("robot.goal") && e.contains("outside the workspace"), "{e}");
}

#[test]
fn shape_fields_must_fit_the_shape() {
    let e = err(&GOOD.replace("{shape: circle, center: [50, 30], radius: 5}", "{shape: circle, center: [50, 30], size: [1, 2]}"));
    assert!(e.contains("obstacles[0].size: does not apply to a circle"), "{e}");
    let e = err(&GOOD.replace("{shape: circle, center: [50, 30], radius: 5}", "{shape: circle, center: [50, 30]}"));
    assert!(e.contains("obstacles[0].radius: a circle needs `radius`"), "{e}");
    let e = err(&GOOD.replace("shape: polygon", "shape: triangle").replace("[65, 20]]", "[65, 20], [62, 15]]"));
    assert!(e.contains("a triangle needs exactly 3 vertices"), "{e}");
    let e = err(&GOOD.replace("shape: circle", "shape: cirle"));
    assert!(e.contains("did you mean `circle`"), "{e}");
}

#[test]
fn malformed_yaml_reports_a_line() {
    let e = err("version: 1\nworkspace: {bounds: [[0, 0], [1, 1]]\nrobot: [");
    assert!(e.starts_with("line "), "{e}");
}

#[test]
fn presets_are_defaults_and_overrides_win() {
    let sc = Scenario::from_text(&format!("{GOOD}planner: {{preset: traditional, step: 0.5, repulsive: {{gain: 77}}}}\n")).unwrap();
    let p = sc.planner_params(None, None).unwrap();
    assert_eq!(p.step, 0.5);
    // The tolerance follows the step down, never up: min(0.5, L/300).
    let default_tol = Preset::Traditional.params(sc.world.diagonal()).goal_tolerance;
    assert_eq!(p.goal_tolerance, 0.5f64.min(default_tol));
    assert_eq!(p.field.repulsive.gain, 77.0);
    assert_eq!(p.field.goal_factor, apfplan::field::GoalFactor::None);
    // Choosing another preset keeps the file's numbers.
    let p = sc.planner_params(Some(Preset::Improved), None).unwrap();
    assert_eq!(p.field.repulsive.gain, 77.0);
    assert!(matches!(p.field.goal_factor, apfplan::field::GoalFactor::Exponential { .. }));
    // Call overrides win over the file.
    let over = PlannerSpec { step: Some(2.0), ..Default::default() };
    assert_eq!(sc.planner_params(None, Some(&over)).unwrap().step, 2.0);
    // --set style overrides.
    let sc2 = sc.with_settings(&["planner.repulsive.influence=9", "robot.goal=[80, 40]"]).unwrap();
    assert_eq!(sc2.planner_params(None, None).unwrap().field.repulsive.influence, 9.0);
    assert_eq!(sc2.goal, apfplan::Vec2::new(80.0, 40.0));
    let e = sc.with_settings(&["planner.repulsive.gian=3"]).unwrap_err().to_string();
    assert!(e.contains("planner.repulsive") && e.contains("did you mean `gain`"), "{e}");
    let e = Scenario::from_text(&format!("{GOOD}planner: {{preset: papr}}\n")).unwrap_err().to_string();
    assert!(e.contains("did you mean `paper`"), "{e}");
}

#[test]
fn coordinates_beyond_the_limit_are_rejected() {
    let e = err(&GOOD.replace("[[0, 0], [100, 60]]", "[[0, 0], [1e154, 1e154]]"));
    assert!(e.contains("workspace.bounds[1][0]") || e.contains("workspace.bounds[1]"), "{e}");
    assert!(e.contains("within"), "{e}");
    let e = err(&GOOD.replace("radius: 5}", "radius: 1e13}"));
    assert!(e.contains("obstacles[0].radius: must be within"), "{e}");
}

#[test]
fn defaults_scale_with_the_workspace() {
    let small = Scenario::from_text(GOOD).unwrap();
    let big = Scenario::from_text(&GOOD.replace("[[0, 0], [100, 60]]", "[[0, 0], [1000, 600]]")).unwrap();
    let (ps, pb) = (small.planner_params(None, None).unwrap(), big.planner_params(None, None).unwrap());
    assert!((pb.step / ps.step - 10.0).abs() < 1e-9);
    assert!((pb.field.repulsive.influence / ps.field.repulsive.influence - 10.0).abs() < 1e-9);
}

#[test]
fn planner_errors_point_at_the_fields_line() {
    let head = "version: 1\nworkspace: {bounds: [[0, 0], [100, 60]]}\nrobot: {start: [10, 30], goal: [90, 30], radius: 1}\nobstacles: []\n";
    for (planner, path, line) in [
        ("planner:\n  preset: improved\n  escape:\n    kind: boundary-following\n    clearance: -1\n", "planner.escape.clearance", 9),
        ("planner:\n  preset: improved\n  step: -2\n", "planner.step", 7),
        ("planner:\n  preset: improved\n  escape: {kind: random-walk, walk_growth: 1000}\n", "planner.escape.walk_growth", 7),
        ("planner:\n  preset: improved\n  smooth: -1\n", "planner.smooth", 7),
        ("planner:\n  escape:\n    kind: [virtual-target, none]\n", "planner.escape.kind", 7),
        // An element of a list: its own line, from the YAML spans.
        ("planner:\n  escape:\n    kind:\n      - virtual-target\n      - none\n", "planner.escape.kind[1]", 9),
    ] {
        let e = Scenario::from_text(&format!("{head}{planner}")).unwrap_err();
        assert!(e.path.starts_with(path), "{e}");
        assert_eq!(e.line, Some(line), "{e}");
    }
    // JSON too.
    let json = "{\"version\": 1, \"workspace\": {\"bounds\": [[0, 0], [100, 60]]},\n \"robot\": {\"start\": [10, 30], \"goal\": [90, 30]},\n \"planner\": {\"preset\": \"paper\",\n  \"step\": -1}}";
    assert_eq!(Scenario::from_text(json).unwrap_err().line, Some(4));
}

#[test]
fn the_readers_words_are_said_in_apfplans() {
    // A value of the wrong kind, in the file and through `--set`: no serde or Rust type names.
    let goal = |v: &str| err(&GOOD.replace("goal: [90, 30]", &format!("goal: [90, {v}]")));
    for v in ["\"10\"", "null", "true", "1e309"] {
        let e = goal(v);
        assert!(e.contains("robot.goal[1]: expected a number (as 12.5 or 1e3: finite, unquoted)"), "{v}: {e}");
    }
    let e = goal("[1]");
    assert!(e.contains("robot.goal[1]: expected a single value, got a sequence or a mapping"), "{e}");
    let sc = Scenario::from_text(GOOD).unwrap();
    let set = |s: &str| sc.with_settings(&[s]).unwrap_err().to_string();
    assert_eq!(set("planner.max_steps=-1"), "planner.max_steps: expected a whole number >= 0, got integer `-1`");
    assert_eq!(set("planner=traditional"), "planner: expected a mapping of keys, got string \"traditional\"");
    assert!(set("planner.step=.nan").ends_with("must be a finite number, got `.nan`"), "{}", set("planner.step=.nan"));
    assert_eq!(set("planner.step="), "planner.step: an empty value; give one (or `~` to reset the field to its default)");
    assert_eq!(set("planner.step= "), set("planner.step="));
    assert!(sc.with_settings(&["planner.step=~"]).is_ok());
    // The same from a file.
    let planner = |v: &str| err(&format!("{GOOD}planner: {v}\n"));
    for v in ["{max_steps: -3}", "{max_steps: 1.5}", "{max_steps: \"10\"}", "{max_steps: 99999999999999999999}"] {
        let e = planner(v);
        assert!(e.contains("planner.max_steps: expected a whole number >= 0"), "{v}: {e}");
    }
    assert!(planner("5").contains("planner: expected a mapping of keys"), "{}", planner("5"));
    let obstacles = |v: &str| {
        err(&GOOD.replace(
            "obstacles:\n  - {shape: circle, center: [50, 30], radius: 5}\n  - {shape: polygon, vertices: [[60, 10], [70, 10], [65, 20]]}\n",
            &format!("obstacles: {v}\n"),
        ))
    };
    assert!(obstacles("5").contains("obstacles: expected a sequence"), "{}", obstacles("5"));
    assert!(obstacles("[5]").contains("obstacles[0]: expected a mapping of keys"), "{}", obstacles("[5]"));
    for e in [
        set("planner.max_steps=-1"),
        set("planner=traditional"),
        set("planner.step=.nan"),
        goal("null"),
        goal("[1]"),
        planner("{max_steps: -3}"),
        planner("5"),
        obstacles("5"),
    ] {
        for word in ["u64", "struct ", "Spec", "policy", "scalar", "floating point", " start"] {
            assert!(!e.contains(word), "{e}");
        }
    }
}
