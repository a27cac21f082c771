//! Scenarios from arrays (`Scenario::from_arrays`) are the scenarios of their specs: on random
//! rows — good ones and bad ones (NaN, infinities, beyond the coordinate limit, zero or
//! negative sizes, NaN or -0 angles, triangles of the wrong count, self-intersecting or
//! degenerate polygons), named or not — the world, `to_yaml`, `to_json` and the obstacle specs
//! equal those of `Scenario::from_spec` on `BulkObstacles::specs`, and a bad row gives the same
//! error; the header's errors keep coming first.

use apfplan::scenario::{from_yaml_str, BulkArrays, NoFiles, ScenarioSpec, BULK_CIRCLE, BULK_POLYGON, BULK_RECTANGLE, BULK_TRIANGLE};
use apfplan::Scenario;
use proptest::prelude::*;

const HEADER: &str = "{workspace: {bounds: [[0, 0], [200, 200]]}, robot: {start: [1, 1], goal: [199, 199], radius: 0.5}, name: n}";

fn header(text: &str) -> ScenarioSpec {
    from_yaml_str(text).expect("header")
}

/// A number: mostly an ordinary coordinate, sometimes one of the values validation refuses
/// or treats specially.
fn number() -> impl Strategy<Value = f64> {
    prop_oneof![
        12 => 5.0..195.0f64,
        1 => Just(f64::NAN),
        1 => Just(f64::INFINITY),
        1 => Just(f64::NEG_INFINITY),
        1 => Just(0.0),
        1 => Just(-0.0),
        1 => Just(-1.0),
        1 => Just(2e12),
        1 => Just(1e12),
    ]
}

/// A size: mostly positive and small.
fn size() -> impl Strategy<Value = f64> {
    prop_oneof![12 => 0.1..4.0f64, 1 => number()]
}

#[derive(Clone, Debug)]
enum Row {
    Circle([f64; 3]),
    Rectangle([f64; 5]),
    Polygon(u8, Vec<[f64; 2]>),
}

fn row() -> impl Strategy<Value = Row> {
    let circle = (number(), number(), size()).prop_map(|(x, y, r)| Row::Circle([x, y, r]));
    let angle = prop_oneof![Just(0.0), Just(-0.0), Just(30.0), -360.0..360.0f64, Just(f64::NAN), Just(f64::INFINITY)];
    let rect = (number(), number(), size(), size(), angle).prop_map(|(x, y, w, h, a)| Row::Rectangle([x, y, w, h, a]));
    // A small polygon about a point (a square, an L, a bow tie, a repeated vertex, too few).
    let shapes: [&[[f64; 2]]; 6] = [
        &[[0.0, 0.0], [2.0, 0.0], [0.0, 2.5]],
        &[[0.0, 0.0], [3.0, 0.0], [3.0, 1.0], [1.0, 1.0], [1.0, 3.0], [0.0, 3.0]],
        &[[0.0, 0.0], [2.0, 2.0], [2.0, 0.0], [0.0, 2.0]],
        &[[0.0, 0.0], [2.0, 0.0], [2.0, 0.0], [0.0, 2.0]],
        &[[0.0, 0.0], [2.0, 0.0]],
        &[[0.0, 0.0], [2.0, 0.0], [2.0, 2.0], [0.0, 2.0]],
    ];
    let poly = (number(), number(), 0..shapes.len(), any::<bool>(), prop::option::of((0..6usize, number()))).prop_map(move |(x, y, s, triangle, bad)| {
        let mut v: Vec<[f64; 2]> = shapes[s].iter().map(|p| [p[0] + x, p[1] + y]).collect();
        if let Some((k, value)) = bad {
            let n = v.len();
            v[k % n][k % 2] = value;
        }
        Row::Polygon(if triangle { BULK_TRIANGLE } else { BULK_POLYGON }, v)
    });
    prop_oneof![4 => circle, 2 => rect, 2 => poly]
}

/// The core's owned arrays of `rows`.
fn arrays(rows: &[Row], names: &[(usize, String)]) -> BulkArrays {
    let mut a = BulkArrays { offsets: vec![0], names: names.to_vec(), ..BulkArrays::default() };
    for r in rows {
        match r {
            Row::Circle(c) => {
                a.kinds.push(BULK_CIRCLE);
                a.circles.extend(c);
            }
            Row::Rectangle(c) => {
                a.kinds.push(BULK_RECTANGLE);
                a.rectangles.extend(c);
            }
            Row::Polygon(k, v) => {
                a.kinds.push(*k);
                a.vertices.extend(v.iter().flatten());
                a.offsets.push((a.vertices.len() / 2) as u64);
            }
        }
    }
    a
}

/// `from_arrays` against the reference: the specs validated as a file's.
fn check_same(head: &str, a: &BulkArrays) {
    let bulk = a.view();
    let got = Scenario::from_arrays(header(head), &bulk, &NoFiles);
    let reference = bulk.specs().and_then(|specs| Scenario::from_spec(ScenarioSpec { obstacles: specs, ..header(head) }));
    match (got, reference) {
        (Ok(g), Ok(r)) => {
            assert_eq!(g.world, r.world);
            // Bit for bit (the sign of a zero included).
            assert_eq!(format!("{:?}", g.world.obstacles), format!("{:?}", r.world.obstacles));
            assert_eq!((g.start, g.goal, g.radius), (r.start, r.goal, r.radius));
            assert_eq!(g.to_yaml(), r.to_yaml());
            assert_eq!(g.to_json(), r.to_json());
            assert_eq!(g.header_json(), r.header_json());
            assert_eq!(serde_json::to_value(&*g.obstacle_specs()).unwrap(), serde_json::to_value(&*r.obstacle_specs()).unwrap());
            assert_eq!(serde_json::to_value(&*g.full_spec()).unwrap(), serde_json::to_value(&r.spec).unwrap());
            assert!(g.spec.obstacles.is_empty() || a.kinds.is_empty());
            // A clone and an override read the arrays too.
            assert_eq!(g.clone().to_yaml(), r.to_yaml());
            let (gs, rs) = (g.with_settings(&["robot.radius=0.25"]).expect("override"), r.with_settings(&["robot.radius=0.25"]).expect("override"));
            assert_eq!(gs.to_yaml(), rs.to_yaml());
            assert_eq!(gs.world, rs.world);
        }
        (Err(g), Err(r)) => assert_eq!(g, r),
        (g, r) => panic!("from_arrays {:?} but the specs {:?}", g.map(|_| ()), r.map(|_| ())),
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 400, ..ProptestConfig::default() })]

    #[test]
    fn arrays_build_the_scenario_of_their_specs(rows in prop::collection::vec(row(), 0..12), named in prop::collection::vec((0..14usize, "[a-z]{0,3}"), 0..3)) {
        check_same(HEADER, &arrays(&rows, &named));
    }

    #[test]
    fn good_rows_build_the_same_world(rows in prop::collection::vec(row(), 0..40)) {
        // Only the rows that validate alone: the whole scenario mostly builds.
        let good: Vec<Row> = rows
            .into_iter()
            .filter(|r| Scenario::from_arrays(header(HEADER), &arrays(std::slice::from_ref(r), &[]).view(), &NoFiles).is_ok())
            .collect();
        check_same(HEADER, &arrays(&good, &[]));
    }
}

#[test]
fn header_errors_come_before_obstacle_errors() {
    let bad = arrays(&[Row::Circle([10.0, f64::NAN, 1.0])], &[]);
    for head in [
        "{version: 2, workspace: {bounds: [[0, 0], [200, 200]]}, robot: {start: [1, 1], goal: [199, 199]}}",
        "{workspace: {bounds: [[0, 0], [-1, 200]]}, robot: {start: [1, 1], goal: [199, 199]}}",
        "{robot: {start: [1, 1], goal: [199, 199]}}",
        // After the obstacles: the time step, the robot, the endpoints, the planner.
        "{workspace: {bounds: [[0, 0], [200, 200]]}, time_step: -1, robot: {start: [1, 1], goal: [199, 199]}}",
        "{workspace: {bounds: [[0, 0], [200, 200]]}, robot: {start: [1, 1], goal: [199, 199]}, planner: {step: -1}}",
    ] {
        check_same(head, &bad);
        check_same(head, &arrays(&[Row::Circle([10.0, 10.0, 1.0])], &[]));
    }
    // A start inside an obstacle names it.
    let on_start = arrays(&[Row::Circle([100.0, 100.0, 5.0]), Row::Circle([1.0, 1.0, 2.0])], &[]);
    let e = Scenario::from_arrays(header(HEADER), &on_start.view(), &NoFiles).expect_err("start inside");
    assert_eq!((e.path.as_str(), e.message.contains("obstacles[1]")), ("robot.start", true));
    check_same(HEADER, &on_start);
}

#[test]
fn malformed_arrays_are_refused_before_validation() {
    let mut a = arrays(&[Row::Circle([10.0, 10.0, 1.0]), Row::Polygon(BULK_POLYGON, vec![[0.0, 0.0], [1.0, 0.0], [0.0, 1.0]])], &[]);
    a.circles.push(1.0);
    let e = Scenario::from_arrays(header("{robot: {start: [1, 1], goal: [2, 2]}}"), &a.view(), &NoFiles).expect_err("bad length");
    assert_eq!(e.message, "circles (cx, cy, r): 4 numbers for 1 circles");
    a.circles.pop();
    a.offsets = vec![0, 2];
    assert!(Scenario::from_arrays(header(HEADER), &a.view(), &NoFiles).expect_err("offsets").message.starts_with("polygon offsets must rise"));
    a.offsets = vec![0, 3];
    a.kinds[0] = 7;
    assert_eq!(Scenario::from_arrays(header(HEADER), &a.view(), &NoFiles).expect_err("kind").to_string(), "obstacles[0]: unknown obstacle kind 7");
    a.kinds[0] = BULK_CIRCLE;
    a.names = vec![(0, "a".into()), (2, "b".into())];
    assert_eq!(Scenario::from_arrays(header(HEADER), &a.view(), &NoFiles).expect_err("name").message, "a name for obstacle 2, but there are 2 obstacles");
    a.names = vec![(1, "a".into()), (1, "b".into())];
    let sc = Scenario::from_arrays(header(HEADER), &a.view(), &NoFiles).expect("names");
    assert_eq!(sc.obstacle_specs()[1].value.name.as_deref(), Some("b"));
    let text = "{workspace: {bounds: [[0, 0], [200, 200]]}, robot: {start: [1, 1], goal: [199, 199]}, obstacles: [{shape: circle, center: [5, 5], radius: 1}]}";
    assert_eq!(Scenario::from_arrays(header(text), &a.view(), &NoFiles).expect_err("both").message, "given both in the header and as arrays");
    let _ = BULK_RECTANGLE;
}
