//! The scenario schema's readers (`apfplan::yaml`: the YAML reader on the parser's events, what
//! `Scenario::from_text` uses, and the JSON walk, what the Python bindings and the browser build
//! use) against the derived `Deserialize` impls read through serde-saphyr's deserializer and
//! serde_json's `Value` deserializer with `serde_path_to_error` (what they replaced, kept as the
//! oracle): the same value, or the same error (field path, line and message), on the bundled
//! scenes, every one-value mutation of them (YAML text and JSON values) and a list of odd inputs.

use apfplan::scenario::{PlannerSpec, ScenarioSpec};
use apfplan::yaml::{from_json_schema, from_json_value, from_yaml_schema, from_yaml_str};
use serde_json::{json, Value};

fn scenes() -> Vec<(String, String)> {
    let root = concat!(env!("CARGO_MANIFEST_DIR"), "/../../python/apfplan/scenarios");
    let mut out = Vec::new();
    for dir in [root.to_string(), format!("{root}/maps"), concat!(env!("CARGO_MANIFEST_DIR"), "/../../python/apfplan/sim/worlds").to_string()] {
        for e in std::fs::read_dir(&dir).unwrap() {
            let p = e.unwrap().path();
            if p.extension().is_some_and(|x| x == "yaml") {
                out.push((p.display().to_string(), std::fs::read_to_string(&p).unwrap()));
            }
        }
    }
    out.sort();
    assert!(out.len() >= 10, "the bundled scenes");
    out
}

/// Both readers give the same answer for `text`; true when it is a scenario.
fn same_yaml(text: &str) -> bool {
    let old = from_yaml_str::<ScenarioSpec>(text);
    let new = from_yaml_schema::<ScenarioSpec>(text);
    match (&old, &new) {
        (Ok(a), Ok(b)) => assert_eq!(format!("{a:?}"), format!("{b:?}"), "{text}"),
        (Err(a), Err(b)) => assert_eq!(a, b, "{text}"),
        _ => panic!("one reader failed:\n{text}\nold {old:?}\nnew {new:?}"),
    }
    let scenario = old.is_ok();
    let old = from_yaml_str::<PlannerSpec>(text);
    let new = from_yaml_schema::<PlannerSpec>(text);
    match (&old, &new) {
        (Ok(a), Ok(b)) => assert_eq!(a, b, "{text}"),
        (Err(a), Err(b)) => assert_eq!(a, b, "{text}"),
        _ => panic!("one reader failed (planner):\n{text}\nold {old:?}\nnew {new:?}"),
    }
    scenario
}

fn same_json(value: &Value) {
    for context in ["", "planner"] {
        let old = from_json_value::<ScenarioSpec>(value.clone(), context);
        let new = from_json_schema::<ScenarioSpec>(value.clone(), context);
        match (&old, &new) {
            (Ok(a), Ok(b)) => assert_eq!(format!("{a:?}"), format!("{b:?}"), "{value}"),
            (Err(a), Err(b)) => assert_eq!(a, b, "{value}"),
            _ => panic!("one reader failed:\n{value}\nold {old:?}\nnew {new:?}"),
        }
    }
    let old = from_json_value::<PlannerSpec>(value.clone(), "planner");
    let new = from_json_schema::<PlannerSpec>(value.clone(), "planner");
    match (&old, &new) {
        (Ok(a), Ok(b)) => assert_eq!(a, b, "{value}"),
        (Err(a), Err(b)) => assert_eq!(a, b, "{value}"),
        _ => panic!("one reader failed (planner):\n{value}\nold {old:?}\nnew {new:?}"),
    }
}

/// Values put in place of each value of a file.
const TOKENS: &[&str] = &[
    "x",
    "'1'",
    "\"2.5\"",
    "1",
    "-1",
    "1.5",
    "1e400",
    ".nan",
    "true",
    "null",
    "~",
    "",
    "[]",
    "[1]",
    "[1, 2]",
    "[1, 2, 3]",
    "[[1, 2], [3, 4]]",
    "[[1, 2, 3], [4, 5, 6]]",
    "[x, y]",
    "[x, 1]",
    "{}",
    "{a: 1}",
    "{circle: 1}",
    "{value: 1}",
    "!tag 1",
    "18446744073709551616",
    "4294967296",
    "-9223372036854775809",
    "0x10",
    "[1, [2, {a: [x, 1, {b: c}]}]]",
    "&a [1, 2]",
    "*nope",
    "[1, 2",
    "{a: 1, a: 2}",
    "virtual-target",
    "[virtual-target, random-walk]",
    "[virtual-target, 1]",
    "circle",
    "diff-drive",
    "Circle",
    "circl",
];

#[test]
fn every_one_value_mutation_of_the_scenes_reads_the_same() {
    let mut cases = 0;
    let mut good = 0;
    for (name, text) in scenes() {
        assert!(same_yaml(&text) || name.contains("worlds") || name.ends_with("office.yaml"), "{name} reads");
        let lines: Vec<&str> = text.lines().collect();
        if lines.len() > 200 {
            // The crowd (a thousand obstacles alike): read whole only, its mutations cost
            // minutes in a debug build and add nothing the small scenes do not have.
            continue;
        }
        for (i, line) in lines.iter().enumerate() {
            let Some(colon) = line.find(": ").or_else(|| line.ends_with(':').then(|| line.len() - 1)) else { continue };
            let (head, _) = line.split_at(colon);
            for token in TOKENS {
                let mut l = lines.clone();
                let new = format!("{head}: {token}");
                l[i] = &new;
                good += usize::from(same_yaml(&l.join("\n")));
                cases += 1;
            }
            // An unknown key, a misspelt one, the line twice, the line dropped.
            let key = head.trim_start().trim_start_matches("- ");
            for replaced in
                [head.replace(key, "bogus"), head.replace(key, &format!("{key}x")), head.replace(key, "1"), head.replace(key, "true"), head.replace(key, "[a]")]
            {
                let mut l = lines.clone();
                let new = format!("{replaced}{}", &line[colon..]);
                l[i] = &new;
                same_yaml(&l.join("\n"));
                cases += 1;
            }
            let mut l = lines.clone();
            l.insert(i, line);
            same_yaml(&l.join("\n"));
            let mut l = lines.clone();
            l.remove(i);
            same_yaml(&l.join("\n"));
            cases += 2;
        }
    }
    assert!(cases > 5000 && good > 100, "{cases} cases, {good} good");
}

/// Each value of `v` replaced by each of `with`, one at a time.
fn mutations(v: &Value, with: &[Value], out: &mut Vec<Value>) {
    fn walk(root: &Value, at: &mut Vec<PathPart>, v: &Value, with: &[Value], out: &mut Vec<Value>) {
        for w in with {
            out.push(replace(root, at, w.clone()));
        }
        match v {
            Value::Object(m) => {
                for (k, x) in m {
                    at.push(PathPart::Key(k.clone()));
                    walk(root, at, x, with, out);
                    at.pop();
                }
                // An unknown key first and last.
                let mut first = serde_json::Map::new();
                first.insert("bogus".into(), json!(1));
                first.extend(m.clone());
                out.push(replace(root, at, Value::Object(first)));
                let mut last = m.clone();
                last.insert("bogus".into(), json!(1));
                out.push(replace(root, at, Value::Object(last)));
                // Fields as a sequence.
                out.push(replace(root, at, Value::Array(m.values().cloned().collect())));
            }
            Value::Array(a) => {
                for (i, x) in a.iter().enumerate() {
                    at.push(PathPart::Index(i));
                    walk(root, at, x, with, out);
                    at.pop();
                }
            }
            _ => {}
        }
    }
    walk(v, &mut Vec::new(), v, with, out);
}

#[derive(Clone)]
enum PathPart {
    Key(String),
    Index(usize),
}

fn replace(root: &Value, at: &[PathPart], w: Value) -> Value {
    let mut r = root.clone();
    let mut node = &mut r;
    for p in at {
        node = match p {
            PathPart::Key(k) => node.get_mut(k).unwrap(),
            PathPart::Index(i) => node.get_mut(*i).unwrap(),
        };
    }
    *node = w;
    r
}

#[test]
fn every_one_value_mutation_of_the_scenes_as_json_reads_the_same() {
    let with = [
        json!(null),
        json!(true),
        json!("x"),
        json!("circle"),
        json!(-1),
        json!(2),
        json!(1.5),
        json!(u64::MAX),
        json!([]),
        json!([1]),
        json!([1, 2]),
        json!([1.5, 2, 3]),
        json!([[1, 2], [3, 4]]),
        json!(["virtual-target", "random-walk"]),
        json!(["virtual-target", 1]),
        json!({}),
        json!({"a": 1}),
        json!({"circle": null}),
        json!({"circle": 1}),
        json!({"value": 1, "referenced": 2}),
        json!({"__serde_saphyr_private_spanned": true, "value": 1}),
    ];
    let mut cases = 0;
    for (name, text) in scenes() {
        let Ok(spec) = from_yaml_str::<ScenarioSpec>(&text) else { continue };
        let v = serde_json::to_value(&spec).unwrap();
        same_json(&v);
        if text.lines().count() > 200 {
            continue; // the crowd: whole only (as above)
        }
        let mut out = Vec::new();
        mutations(&v, &with, &mut out);
        assert!(!out.is_empty(), "{name}");
        for m in &out {
            same_json(m);
            cases += 1;
        }
    }
    assert!(cases > 3000, "{cases} cases");
}

#[test]
fn odd_inputs_read_the_same() {
    let base = "workspace: {bounds: [[0, 0], [100, 60]]}\nrobot: {start: [10, 30], goal: [90, 30]}\n";
    let tails = [
        "",
        "planner: {smooth: true}",
        "planner: {smooth: 2}",
        "planner: {smooth: -2.5}",
        "planner: {smooth: '2'}",
        "planner: {smooth: [1]}",
        "planner: {smooth: {a: 1}}",
        "planner: {smooth: null}",
        "planner: {smooth: !x 1}",
        "planner: {smooth: [1, [2, {a: *b}]]}",
        "planner: {smooth: {1: 2, true: 3, 1.5: 4, null: 5, [a]: 6}}",
        "planner: {escape: {kind: virtual-target}}",
        "planner: {escape: {kind: [virtual-target, boundary-following]}}",
        "planner: {escape: {kind: []}}",
        "planner: {escape: {kind: [1, 2]}}",
        "planner: {escape: {kind: 3}}",
        "planner: {escape: {kind: {a: b}}}",
        "planner: {escape: {kind: [a, [b]]}}",
        "planner: {escape: {kind: ~}}",
        "planner: {escape: {placement: lateral, leave: bug2, side: right}}",
        "planner: {escape: {placement: 1}}",
        "planner: {escape: {placement: {lateral: 1}}}",
        "planner: {escape: {placement: [lateral]}}",
        "planner: {repulsive: {kind: khatib, gain: 1e5}}",
        "planner: [1, 2]",
        "planner: {max_steps: -1}",
        "planner: {max_steps: 1.5}",
        "planner: {max_steps: 99999999999999999999999}",
        "planner: {stall: {window: 3, window: 4}}",
        "version: 2",
        "version: -1",
        "version: 4294967296",
        "version: '1'",
        "time_step: 0.1",
        "time_step: x",
        "time_step: [1]",
        "time_step: {value: 1}",
        "map: {rows: ['..', '@.'], resolution: 2, origin: [1, 2], unknown: free}",
        "map: {rows: [1, 2]}",
        "map: {unknown: maybe}",
        "map: [a]",
        "map: x",
        "benchmark: {family: f, seed: 1, index: 2, params: {a: 1, b: [1, x, {c: null}], 'd': {e: 1.5}}}",
        "benchmark: {family: f, seed: 1, index: 2, params: ~}",
        "benchmark: {family: f, seed: 1, index: 2, params: [1]}",
        "benchmark: {family: f, seed: 1, index: 2, params: {1: a}}",
        "benchmark: {family: f, seed: 1, index: 2, params: {a: 1, a: 2}}",
        "benchmark: {family: f, seed: 1, index: 2, params: {a: [1, [2, *q]]}}",
        "benchmark: {family: f, seed: -1, index: 2}",
        "benchmark: {family: f, index: 2}",
        "obstacles: [{shape: circle, center: [1, 2], radius: 3, motion: {kind: linear, velocity: [1, 0], bounce: true}}]",
        "obstacles: [{shape: circle, center: [1, 2], radius: 3, motion: {kind: trajectory, samples: [[0, 1, 2], [1, 2, 3]], outside: hold}}]",
        "obstacles: [{shape: circle, center: [1, 2], radius: 3, motion: {kind: trajectory, samples: [[0, 1], [1, 2, 3]]}}]",
        "obstacles: [{shape: circle, center: [1, 2], radius: 3, motion: {kind: trajectory, samples: [[0, 1, 2, 3]]}}]",
        "obstacles: [{shape: circle, center: [1, 2], radius: 3, motion: {kind: waypoints, points: [[0, 1]], mode: pingpong, speed: 1}}]",
        "obstacles: [{shape: circle, center: [1, 2], radius: 3, motion: {kind: orbit, center: [0, 0], angular_speed: 1, angular_velocity: 2}}]",
        "obstacles: [{shape: circle, motion: {kind: jump}}]",
        "obstacles: [{shape: circle, motion: {velocity: [1, 0]}}]",
        "obstacles: [{shape: hexagon}]",
        "obstacles: [{shape: 1}]",
        "obstacles: [{shape: [circle]}]",
        "obstacles: [{shape: {circle: 1}}]",
        "obstacles: [{shape: {circle: ~}}]",
        "obstacles: [{shape: !circle ~}]",
        "obstacles: [{shape: !circle 1}]",
        "obstacles: [{center: [1, 2]}]",
        "obstacles: [[circle, x]]",
        "obstacles: [[circle]]",
        "obstacles: [{shape: polygon, vertices: [[1, 2], [3], [4, 5]]}]",
        "obstacles: [{shape: polygon, vertices: [[1, 2], [3, x], [4, 5]]}]",
        "obstacles: [{shape: polygon, vertices: [[1, 2], [3, 4, 5]]}]",
        "obstacles: [{shape: polygon, vertices: {a: 1}}]",
        "obstacles: [{shape: circle, name: 1}]",
        "obstacles: [{shape: circle, name: [a]}]",
        "obstacles: [{shape: circle, 1: 2}]",
        "obstacles: [{shape: circle, true: 2}]",
        "obstacles: [{shape: circle, ~: 2}]",
        "obstacles: [{shape: circle, [a]: 2}]",
        "obstacles: [{shape: circle, 1.5: 2}]",
        "obstacles: [{shape: circle, center: [1, 2], center: [3, 4]}]",
        "obstacles: {a: 1}",
        "obstacles: x",
        "obstacles: ~",
        "obstacles:\n  - &o {shape: circle, center: [1, 2], radius: 3}\n  - *o\n  - <<: *o\n    radius: 4",
        "obstacles:\n  - {shape: circle, center: [1, 2], radius: 3\n  - {shape: circle}",
        "obstacles:\n  - {shape: circle, center: [1, 2], radius: 3}\n  - {shape: circle, center: [1, 2], radius: 3, center: [1, 2]}",
        "obstacles:\n  - shape: circle\n    center: [1, 2]\n   radius: 3",
        "bogus: 1",
        "robot: {start: [0, 0], goal: [1, 1]}",
        "---\na: 1",
        "name: [a]",
        "description: 1",
    ];
    for tail in tails {
        same_yaml(&format!("{base}{tail}\n"));
        same_yaml(&format!("{tail}\n{base}"));
    }
    for text in [
        "",
        "~",
        "1",
        "[1, 2]",
        "x",
        "{}",
        "robot: 1",
        "robot: {start: [1, 2]}",
        "robot: [[1, 2], [3, 4]]",
        "robot: [[1, 2]]",
        "robot: {start: {value: [1, 2]}, goal: [1, 2]}",
        "robot: {start: [1, 2], goal: [1, 2], kinematics: diff-drive, heading: 90, max_speed: 1, max_yaw_rate: 2, max_accel: 3, max_yaw_accel: 4}",
        "robot: {start: [1, 2], goal: [1, 2], kinematics: tank}",
        "robot: {start: [1, 2], goal: [1, 2], radius: x}",
        "workspace: {bounds: [[0, 0]]}\nrobot: {start: [1, 2], goal: [1, 2]}",
        "workspace: {bounds: [[0, 0], [1]], walls: 1}\nrobot: {start: [1, 2], goal: [1, 2]}",
        "\t",
        "a: b: c",
        "[",
        "{a: [}",
    ] {
        same_yaml(text);
    }
    // JSON values the YAML text cannot give: integers over i64, nested odd maps.
    for v in [
        json!(null),
        json!([]),
        json!({"robot": {"start": [1, 2], "goal": [1, 2]}, "obstacles": [{"bogus": 1, "shape": "circle"}]}),
        json!({"robot": {"start": [1, 2], "goal": [1, 2]}, "map": {"bogus": 1}}),
        json!({"robot": {"start": [1, 2], "goal": [1, 2]}, "map": {"file": 1, "bogus": 1}}),
        json!({"robot": {"start": [1, 2], "goal": [1, 2]}, "map": {"rows": ["."], "file": "x"}}),
        json!({"robot": {"start": [1, 2], "goal": [1, 2], "kinematics": {"holonomic": 1}}}),
        json!({"robot": {"start": [1, 2], "goal": [1, 2], "kinematics": {"tank": null}}}),
        json!({"robot": {"start": [1, 2], "goal": [1, 2], "kinematics": {}}}),
        json!({"robot": {"start": {"x": 1}, "goal": [1, 2]}}),
        json!({"robot": {"start": [1, "x"], "goal": [1, 2]}}),
        json!({"robot": {"start": [1, 2], "goal": [1, 2]}, "planner": {"escape": {"kind": ["virtual-target", null]}, "smooth": "x"}}),
        json!({"robot": {"start": [1, 2], "goal": [1, 2]}, "benchmark": {"family": "f", "seed": 1, "index": 1, "params": {"a": [1, {"b": null}]}}}),
        json!({"robot": {"start": [1, 2], "goal": [1, 2]}, "obstacles": [["circle", null, [1, 2], 3]]}),
        json!({"robot": {"start": [1, 2], "goal": [1, 2]}, "obstacles": [[]]}),
        json!({"robot": {"start": [1, 2], "goal": [1, 2]}, "time_step": [1]}),
        json!({"robot": {"start": [1, 2], "goal": [1, 2]}, "time_step": {}}),
    ] {
        same_json(&v);
    }
}

/// The inputs of the reader's review (2026-12-24): bare `!` tags, merge keys in every kind of
/// mapping (null, nested, with duplicates and bad keys), tags on keys and on collections,
/// duplicate keys by value (`~` and `null`; `1` and `'1'`), tagged enums with payloads,
/// `!!binary` strings, verbatim tags, the spans of merged fields, over-long arrays, errors
/// through aliases (at the alias's line), untagged values over several lines, syntax errors at
/// a key, recursive aliases, integers beyond 64 bits as keys. A line starting with `=` is a
/// whole text; the others follow a workspace and a robot.
#[test]
fn the_review_inputs_read_the_same() {
    let base = "workspace: {bounds: [[0, 0], [100, 60]]}\nrobot: {start: [10, 30], goal: [90, 30]}\n";
    for case in [
        "planner: {step: ! 1}",
        "benchmark: {family: f, seed: 1, index: 1, params: {a: ! 1}}",
        "name: !",
        "obstacles: [{shape: ! circle}]",
        "planner: {escape: {kind: ! 1}}",
        "benchmark: {family: f, seed: 1, index: 1, params: {<<: {a: 1}, b: 2}}",
        "benchmark: {family: f, seed: 1, index: 1, params: {x: {<<: {a: 1}}}}",
        "benchmark: {family: f, seed: 1, index: 1, params: {<<: 1}}",
        "planner:\n  <<: ~\n  step: 3",
        "planner:\n  <<:\n  step: 3",
        "planner:\n  <<: [~]\n  step: 3",
        "planner:\n  <<: [[]]\n  step: 3",
        "planner:\n  <<: {<<: {step: 1}}",
        "planner:\n  <<: {name: x, name: z}",
        "obstacles: [{<<: [{shape: circle, shape: rectangle}]}]",
        "planner:\n  <<: {[a]: 1}",
        "planner:\n  <<: {!!int step: 1}",
        "planner:\n  <<: {~: 1}",
        "=workspace: {bounds: [[0, 0], [100, 60]]}\n!x robot: {start: [10, 30], goal: [90, 30]}",
        "planner: {!!value step: 1}",
        "planner: {!!merge step: {step: 1}}",
        "planner: !!seq {step: 1}",
        "planner: !!str {step: 1}",
        "planner: {escape: {kind: !!map [x]}}",
        "planner: {escape: {kind: !!str [x]}}",
        "benchmark: {family: f, seed: 1, index: 1, params: {a: !!seq [1]}}",
        "planner: {step: !!seq 1}",
        "planner: {step: !!map 1}",
        "benchmark: {family: f, seed: 1, index: 1, params: {1: 1, '1': 2}}",
        "planner: {smooth: {~: 1, null: 2}}",
        "planner: {smooth: {[a]: 1, [a]: 2}}",
        "obstacles: [{shape: !circle ''}]",
        "name: !!binary aGk=",
        "planner: {escape: {kind: !!binary aGk=}}",
        "obstacles: [{shape: !<!circle> ~}]",
        "=workspace: {bounds: [[0, 0], [100, 60]]}\nrobot:\n  <<: {start: [1, 2], goal: [3, 4]}",
        "=workspace: {bounds: [[0, 0], [100, 60]]}\n<<: {robot: {start: [1, 2], goal: [3, 4]}}",
        "<<: {time_step: 1}",
        "map: {origin: [1, 2, 3, [4]]}",
        "map: {origin: [1, 2, 3, x]}",
        "map: {origin: [1, 2, 3, *zz]}",
        "map: {origin: [1, 2, {a: 1, a: 1}]}",
        "planner: &p {step: 1}\nobstacles:\n  - *p",
        "planner: &p {stall: {window: x}}\nobstacles:\n  - {shape: circle, motion: *p}",
        "x: &n abc\nplanner:\n  step: *n",
        "planner:\n  smooth:\n    a: 1\n    b: 2",
        "planner:\n  escape:\n    kind:\n      - a\n      - 1\n      - b",
        "planner:\n  escape:\n    kind: [a,\n      1,\n      b]",
        "=workspace: {bounds: [[0, 0], [100, 60]]}\nrobot:\n  start: [1, 2]\n  goal [1, 2]",
        "=workspace: {bounds: [[0, 0], [100, 60]]}\nrobot:\n  start: [1, 2]\n   goal: [1, 2]",
        "planner: {escape: {kind: x}",
        "*x: 1",
        "planner:\n  <<: {step: *zz}",
        "obstacles: [{shape: {circle: ~, x: 1}}]",
        "obstacles: [{shape: !circle {}}]",
        "obstacles: [{shape: !circle []}]",
        "planner: &p {smooth: *p}",
        "planner: {smooth: !!int 1.5}",
        "planner: {smooth: {18446744073709551616: 1}}",
        "planner:\n  <<: 1",
        "planner:\n  <<: [1]",
        "planner:\n  <<: *zz",
    ] {
        match case.strip_prefix('=') {
            Some(text) => same_yaml(text),
            None => same_yaml(&format!("{base}{case}\n")),
        };
    }
}

/// serde-saphyr's limits on aliases and merge keys, which a text's end or count trips: a
/// hundred aliases of one anchor, more than 10,000 merge keys, and texts just under them.
#[test]
fn alias_and_merge_limits_read_the_same() {
    let head = "workspace: {bounds: [[0, 0], [100, 60]]}\nrobot: {start: [10, 30], goal: [90, 30]}\nbenchmark:\n  family: f\n  seed: 1\n  index: 1\n  params:\n    x: &a {k: 1}\n";
    for aliases in [99, 100, 150] {
        let mut text = head.to_string();
        for i in 0..aliases {
            text.push_str(&format!("    y{i}: *a\n"));
        }
        same_yaml(&text);
    }
    for merges in [1000, 10_001] {
        let mut text = format!("{head}    z: &b {{m: 1}}\n");
        for i in 0..merges {
            text.push_str(&format!("    y{i}: {{<<: {}}}\n", if i % 2 == 0 { "{q: 1}" } else { "*b" }));
        }
        same_yaml(&text);
    }
}
