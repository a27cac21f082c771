//! One conformance suite over every planner: every preset on every bundled scene (static,
//! moving, maps) and on generated scenes of every family (proptest over seeds), held to one
//! contract:
//! - an honest status (the catalogue's names are checked through Python, where a binding could
//!   emit another);
//! - no NaN or infinity in any output (an empty world's clearance is the one +∞);
//! - the path inside the workspace, and every step at most one step length;
//! - clearance ≥ 0 unless the status is `collision`;
//! - reached ⇒ the last point is the goal itself;
//! - the same input gives the same output;
//! - a reached length is at least the optimum's lower bound;
//! - `unreachable` ⇒ independent planners (the strictly clear visibility graph, grid A*) find
//!   no path either.

use apfplan::baselines::{grid_astar, GridAstarParams};
use apfplan::generate::{generate, Family};
use apfplan::map::parse_scen;
use apfplan::planner::{plan, PlanResult, Preset, Status};
use apfplan::scenario::MemoryFiles;
use apfplan::shortest_path::{shortest_path, Bound};
use apfplan::{Scenario, Vec2};
use proptest::prelude::*;

const SCENES: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../../python/apfplan/scenarios");

fn read(path: &str) -> Vec<u8> {
    std::fs::read(format!("{SCENES}/{path}")).unwrap_or_else(|e| panic!("{path}: {e}"))
}

/// Every bundled scene: the YAML scenes, the office map with its visitor, and the first
/// problems of the rooms-64 MovingAI set.
fn bundled() -> Vec<Scenario> {
    let mut out = Vec::new();
    for entry in std::fs::read_dir(SCENES).unwrap() {
        let path = entry.unwrap().path();
        if path.extension().is_some_and(|e| e == "yaml") {
            let text = std::fs::read_to_string(&path).unwrap();
            out.push(Scenario::from_text(&text).unwrap_or_else(|e| panic!("{}: {e}", path.display())));
        }
    }
    let mut files = MemoryFiles::default();
    for f in ["office.yaml", "office.pgm", "rooms-64.map"] {
        files.0.insert(f.to_string(), read(&format!("maps/{f}")));
    }
    let office = String::from_utf8(read("maps/office-map.yaml")).unwrap();
    out.push(Scenario::from_text_with(&office, &files).unwrap());
    let scen = String::from_utf8(read("maps/rooms-64.map.scen")).unwrap();
    for pr in parse_scen(&scen).unwrap().iter().step_by(6) {
        let (s, g) = (pr.cell_center(pr.start, 1.0, Vec2::ZERO), pr.cell_center(pr.goal, 1.0, Vec2::ZERO));
        let text = format!(
            "version: 1\nname: rooms-{}\nrobot: {{start: [{}, {}], goal: [{}, {}], radius: 0.3}}\nmap: {{file: rooms-64.map}}\n",
            pr.line, s.x, s.y, g.x, g.y
        );
        out.push(Scenario::from_text_with(&text, &files).unwrap());
    }
    out
}

fn finite(v: Vec2) -> bool {
    v.x.is_finite() && v.y.is_finite()
}

/// The contract of one plan of `preset` on `sc`.
fn check(sc: &Scenario, preset: Preset) -> Result<(), String> {
    let problem = sc.problem(Some(preset), None).map_err(|e| e.to_string())?;
    let r: PlanResult = plan(&problem);
    let (w, p) = (&sc.world, &problem.params);
    let ctx = format!("{} / {}: {:?} after {} steps", sc.spec.name.as_deref().unwrap_or("?"), preset.name(), r.status, r.steps);
    let fail = |what: &str| Err(format!("{ctx}: {what}"));
    if r.reached() != (r.status == Status::Reached) || r.path.len() != r.steps + 1 || r.steps > p.max_steps {
        return fail("steps or status inconsistent");
    }
    if !r.path.iter().all(|&q| finite(q)) || !r.path_length.is_finite() || r.min_clearance.is_nan() || !r.final_goal_distance.is_finite() {
        return fail("a NaN or an infinity in the output");
    }
    if r.min_clearance.is_infinite() && !(w.obstacles.is_empty() && w.map.is_none() && !w.walls) {
        return fail("infinite clearance in a world with obstacles");
    }
    if r.escapes.iter().any(|e| !finite(e.stall_point) || !finite(e.target)) {
        return fail("a NaN in an escape");
    }
    let inside = |q: &Vec2| q.x >= w.lo.x && q.x <= w.hi.x && q.y >= w.lo.y && q.y <= w.hi.y;
    let walked = if r.status == Status::Collision { &r.path[..r.path.len() - 1] } else { &r.path[..] };
    if !walked.iter().all(inside) {
        return fail("the path leaves the workspace");
    }
    if !r.smoothed && walked.windows(2).any(|s| s[0].distance(s[1]) > p.step * (1.0 + 1e-9)) {
        return fail("a step longer than the step length");
    }
    if r.status != Status::Collision && r.min_clearance < 0.0 {
        return fail("negative clearance without a collision");
    }
    if r.reached() && *r.path.last().unwrap() != sc.goal {
        return fail("reached, but the last point is not the goal");
    }
    if plan(&problem) != r {
        return fail("the same input gave another output");
    }
    let statics = w.statics();
    if r.reached() && w.map.is_none() {
        if let Some(lower) = shortest_path(&statics, sc.start, sc.goal, sc.radius, Bound::Lower) {
            if r.path_length < lower.length * (1.0 - 1e-9) {
                return fail(&format!("reached with length {} below the optimum's lower bound {}", r.path_length, lower.length));
            }
        }
    }
    if r.status == Status::Unreachable {
        let upper = w.map.is_none() && shortest_path(&statics, sc.start, sc.goal, sc.radius, Bound::Upper).is_some();
        let cell = w.map.as_ref().map_or(0.0, |m| 0.5 * m.grid().resolution());
        let astar = grid_astar(&statics, sc.start, sc.goal, sc.radius, GridAstarParams { cell }).is_some();
        if upper || astar {
            return fail("unreachable, but an independent planner found a path");
        }
    }
    Ok(())
}

#[test]
fn every_preset_keeps_the_contract_on_every_bundled_scene() {
    let scenes = bundled();
    assert!(scenes.len() >= 13, "{} bundled scenes", scenes.len());
    let failures: Vec<String> = scenes.iter().flat_map(|sc| Preset::ALL.into_iter().filter_map(move |p| check(sc, p).err())).collect();
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 50, failure_persistence: None, ..ProptestConfig::default() })]

    #[test]
    fn every_preset_keeps_the_contract_on_generated_scenes(seed in 0u64..1_000_000, index in 0u64..1000) {
        for family in Family::ALL {
            let sc = generate(family, seed, index).unwrap();
            for preset in Preset::ALL {
                if let Err(e) = check(&sc, preset) {
                    prop_assert!(false, "{}", e);
                }
            }
        }
    }
}
