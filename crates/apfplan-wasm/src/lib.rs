//! The apfplan core for the browser (`web/`), as a minimal C ABI over linear memory.
//!
//! Glue only: every answer comes from the core (`apfplan`), exactly as the Python bindings
//! get it. The protocol (see `web/apfplan.js`):
//!
//! * `apf_alloc(len) -> ptr` / `apf_free(ptr, len)`: the caller writes a UTF-8 JSON request
//!   into memory it allocated here, calls a function with `(ptr, len)` and frees it.
//! * each `apf_*` function returns 0 on success or 1 on an error; the answer (a JSON value
//!   on success, `{"error": "line 7: obstacles[1].vertices: ..."}` on an error) is read from
//!   `apf_out_ptr()` / `apf_out_len()` until the next call.
//! * `apf_field` also leaves its numbers as f64 in `apf_field_ptr()` (`3·nx·ny` of them:
//!   potential, force x, force y per cell, row-major from the bottom row), so a heat map of
//!   32 000 cells costs no JSON.
//!
//! The loaded scenario is kept between calls (`apf_load`), so a re-plan, a field or the
//! obstacles at time t do not parse it again.

use apfplan::field::evaluate_field_at;
use apfplan::geometry::Shape;
use apfplan::planner::{plan_robot, PlannerParams, Preset};
use apfplan::scenario::{parse_preset, FileSource, MemoryFiles, PlannerSpec};
use apfplan::{Scenario, ScenarioError, Vec2};
use serde_json::{json, Value};
use std::cell::RefCell;

include!(concat!(env!("OUT_DIR"), "/scenes.rs"));

thread_local! {
    static OUT: RefCell<Vec<u8>> = const { RefCell::new(Vec::new()) };
    static FIELD: RefCell<Vec<f64>> = const { RefCell::new(Vec::new()) };
    static SCENARIO: RefCell<Option<Scenario>> = const { RefCell::new(None) };
    /// The map files the page has given (`apf_file`), by the path the scenario names.
    static FILES: RefCell<MemoryFiles> = RefCell::new(MemoryFiles::default());
    /// The files the last `apf_load` asked for and was not given (`apf_missing`).
    static MISSING: RefCell<Vec<String>> = const { RefCell::new(Vec::new()) };
}

/// The page's files, noting each one asked for that is not there.
struct Recorded<'a>(&'a MemoryFiles);

impl FileSource for Recorded<'_> {
    fn read(&self, path: &str) -> Result<Vec<u8>, String> {
        self.0.read(path).inspect_err(|_| MISSING.with(|m| m.borrow_mut().push(path.to_string())))
    }
}

// --- memory -----------------------------------------------------------------------------

/// Allocate `len` bytes for a request (never null; `len` 0 gives a dangling, valid pointer).
#[no_mangle]
pub extern "C" fn apf_alloc(len: usize) -> *mut u8 {
    let mut v = Vec::<u8>::with_capacity(len.max(1));
    let p = v.as_mut_ptr();
    std::mem::forget(v);
    p
}

/// Free what `apf_alloc(len)` gave.
///
/// # Safety
/// `ptr` must come from `apf_alloc(len)` with the same `len`, and be freed once.
#[no_mangle]
pub unsafe extern "C" fn apf_free(ptr: *mut u8, len: usize) {
    drop(Vec::from_raw_parts(ptr, 0, len.max(1)));
}

#[no_mangle]
pub extern "C" fn apf_out_ptr() -> *const u8 {
    OUT.with(|o| o.borrow().as_ptr())
}

#[no_mangle]
pub extern "C" fn apf_out_len() -> usize {
    OUT.with(|o| o.borrow().len())
}

#[no_mangle]
pub extern "C" fn apf_field_ptr() -> *const f64 {
    FIELD.with(|f| f.borrow().as_ptr())
}

/// Run `f` on the request at `(ptr, len)` and store its answer.
///
/// # Safety
/// `(ptr, len)` must be readable memory of this module.
unsafe fn call(ptr: *const u8, len: usize, f: impl FnOnce(Value) -> Result<Value, String>) -> u32 {
    let bytes = if len == 0 { &[][..] } else { std::slice::from_raw_parts(ptr, len) };
    let result = match std::str::from_utf8(bytes) {
        Err(e) => Err(format!("request is not UTF-8: {e}")),
        Ok("") => f(Value::Null),
        Ok(text) => serde_json::from_str(text).map_err(|e| format!("request is not JSON: {e}")).and_then(f),
    };
    let (code, answer) = match result {
        Ok(v) => (0, v),
        Err(e) => (1, json!({ "error": e })),
    };
    OUT.with(|o| *o.borrow_mut() = serde_json::to_vec(&answer).unwrap_or_default());
    code
}

/// The pure functions, callable from Rust (tests) as from JS.
pub mod api {
    use super::*;

    fn msg(e: ScenarioError) -> String {
        e.to_string()
    }

    fn pair(v: Vec2) -> Value {
        json!([v.x, v.y])
    }

    fn num(x: f64) -> Value {
        // JSON has no infinity: a clearance with no obstacle at all is `null`.
        if x.is_finite() {
            json!(x)
        } else {
            Value::Null
        }
    }

    fn str_field<'a>(req: &'a Value, key: &str) -> Result<Option<&'a str>, String> {
        match req.get(key) {
            None | Some(Value::Null) => Ok(None),
            Some(Value::String(s)) => Ok(Some(s)),
            Some(v) => Err(format!("{key}: expected a string, got {v}")),
        }
    }

    fn f64_field(req: &Value, key: &str, default: f64) -> Result<f64, String> {
        match req.get(key) {
            None | Some(Value::Null) => Ok(default),
            Some(v) => v.as_f64().ok_or_else(|| format!("{key}: expected a number, got {v}")),
        }
    }

    /// The core's catalogues (statuses, escape kinds, presets, default preset, families,
    /// limits), with the bundled scene names and the version.
    pub fn catalog() -> Value {
        let mut c = serde_json::to_value(apfplan::catalogue::catalogue()).expect("the catalogue serialises");
        c["version"] = json!(env!("CARGO_PKG_VERSION"));
        c["scenes"] = json!(SCENES.iter().map(|(n, _, _)| *n).collect::<Vec<_>>());
        c
    }

    /// `{"path", "bytes"}` (bytes as a list of numbers): a file for the scenarios' `map:`
    /// sections (a ROS map YAML, its image, a MovingAI `.map`), kept for every later load.
    pub fn add_file(req: &Value) -> Result<Value, String> {
        let path = str_field(req, "path")?.ok_or("path: missing")?;
        let bytes = match req.get("bytes") {
            Some(Value::Array(a)) => a.iter().map(|b| b.as_u64().filter(|&b| b < 256).map(|b| b as u8)).collect::<Option<Vec<u8>>>(),
            _ => None,
        }
        .ok_or("bytes: expected a list of numbers 0..=255")?;
        let n = bytes.len();
        FILES.with(|f| f.borrow_mut().0.insert(path.to_string(), bytes));
        Ok(json!({"path": path, "bytes": n}))
    }

    /// The files the last load asked for and was not given (fetch them, `apf_file`, load again).
    pub fn missing() -> Value {
        MISSING.with(|m| json!(*m.borrow()))
    }

    /// `{"name"}` → `{"name", "dir", "text"}`: a bundled scenario's YAML, and the folder
    /// (relative to the page) its map files are fetched from (`"maps/"`; `""` without a map).
    pub fn scene(req: &Value) -> Result<Value, String> {
        let name = str_field(req, "name")?.ok_or("name: missing")?;
        match SCENES.iter().find(|(n, _, _)| *n == name) {
            Some((n, dir, text)) => Ok(json!({"name": n, "dir": dir, "text": text})),
            None => {
                let hint = apfplan::scenario::did_you_mean(name, SCENES.iter().map(|(n, _, _)| *n)).map_or_else(
                    || format!("; bundled scenarios: {}", SCENES.iter().map(|(n, _, _)| *n).collect::<Vec<_>>().join(", ")),
                    |s| format!(" (did you mean `{s}`?)"),
                );
                Err(format!("{name}: no such bundled scenario{hint}"))
            }
        }
    }

    /// Parse and validate `text` (YAML or JSON) with the core's parser and apply `settings`
    /// (`key.path=value`, as `--set`) with the core's `Scenario::with_settings`, as the
    /// Python bindings do.
    pub fn load_scenario(text: &str, settings: &[String]) -> Result<Scenario, String> {
        MISSING.with(|m| m.borrow_mut().clear());
        let sc = FILES.with(|f| Scenario::from_text_with(text, &Recorded(&f.borrow()))).map_err(msg)?;
        if settings.is_empty() {
            Ok(sc)
        } else {
            sc.with_settings(settings).map_err(|e| format!("--set {e}"))
        }
    }

    /// The planner as the Python bindings resolve it: `overrides` (a partial `planner:`
    /// section, as JSON) read by the core's `from_json_schema`, then
    /// `Scenario::planner_params` (`preset` replaces the file's preset, the file's
    /// `planner:` fields and then the overrides override it).
    pub fn planner_params(sc: &Scenario, preset: Option<Preset>, overrides: Option<&Value>) -> Result<PlannerParams, ScenarioError> {
        let spec: Option<PlannerSpec> = overrides.map(|o| apfplan::scenario::from_json_schema(o.clone(), "planner")).transpose()?;
        sc.planner_params(preset, spec.as_ref())
    }

    fn settings_of(req: &Value) -> Result<Vec<String>, String> {
        match req.get("settings") {
            None | Some(Value::Null) => Ok(Vec::new()),
            Some(Value::Array(a)) => a.iter().map(|v| v.as_str().map(str::to_string).ok_or_else(|| format!("settings: expected strings, got {v}"))).collect(),
            Some(v) => Err(format!("settings: expected a list of key.path=value, got {v}")),
        }
    }

    /// `{"text", "settings"?}` → the scenario's description (see [`describe`]).
    pub fn load(req: &Value) -> Result<Value, String> {
        let text = str_field(req, "text")?.ok_or("text: missing")?;
        let sc = load_scenario(text, &settings_of(req)?)?;
        let d = describe(&sc);
        SCENARIO.with(|s| *s.borrow_mut() = Some(sc));
        Ok(d)
    }

    /// The obstacles' shapes at `t`; one that does not exist then (a recorded trajectory
    /// outside its samples) is marked `"absent": true` (drawn nowhere, never picked).
    fn shapes_json(sc: &Scenario, t: f64) -> Value {
        let present = sc.world.present_at(t);
        sc.world
            .shapes_at(t)
            .iter()
            .zip(present)
            .map(|(s, here)| {
                let mut v = match s {
                    Shape::Circle(c) => json!({"kind": "circle", "center": pair(c.center), "radius": c.radius}),
                    Shape::Polygon(p) => json!({"kind": "polygon", "vertices": p.vertices().iter().map(|&q| pair(q)).collect::<Vec<_>>()}),
                };
                if !here {
                    v["absent"] = json!(true);
                }
                v
            })
            .collect()
    }

    /// The validated scenario: its spec as JSON (the file's schema, for editing and saving),
    /// bounds, start, goal, radius, time step, moving obstacles, shapes at t = 0, the map grid.
    pub fn describe(sc: &Scenario) -> Value {
        let w = &sc.world;
        let map = w.map.as_ref().map(|m| {
            let g = m.grid();
            let cells: String = g.cells().iter().map(|&c| if c { '1' } else { '0' }).collect();
            json!({"width": g.width(), "height": g.height(), "resolution": g.resolution(), "origin": pair(g.origin()), "yaw": g.yaw(), "cells": cells})
        });
        json!({
            "spec": sc.to_json(),
            "bounds": [pair(w.lo), pair(w.hi)],
            "walls": w.walls,
            "start": pair(sc.start),
            "goal": pair(sc.goal),
            "radius": sc.radius,
            "time_step": w.time_step,
            "moving": (0..w.obstacles.len()).filter(|&i| w.motion(i).is_some()).collect::<Vec<_>>(),
            "shapes": shapes_json(sc, 0.0),
            "map": map,
        })
    }

    fn with_current<T>(f: impl FnOnce(&Scenario) -> Result<T, String>) -> Result<T, String> {
        SCENARIO.with(|s| match s.borrow().as_ref() {
            Some(sc) => f(sc),
            None => Err("no scenario loaded".to_string()),
        })
    }

    /// `preset` (a name) and `overrides` (a partial `planner:` section, as JSON) → parameters.
    pub fn params(sc: &Scenario, req: &Value) -> Result<(Option<Preset>, PlannerParams), String> {
        let preset = str_field(req, "preset")?.map(parse_preset).transpose().map_err(msg)?;
        let overrides = req.get("overrides").filter(|v| !v.is_null());
        Ok((preset, planner_params(sc, preset, overrides).map_err(msg)?))
    }

    /// The name the CLI prints for the planner: the given preset, the file's, or the default.
    fn planner_name(sc: &Scenario, preset: Option<Preset>) -> String {
        preset
            .map(|p| p.name().to_string())
            .or_else(|| sc.spec.planner.as_ref().and_then(|p| p.preset.clone()))
            .unwrap_or_else(|| Preset::DEFAULT.name().to_string())
    }

    /// `{"preset"?, "overrides"?}` → the plan on the current scenario (see [`plan_on`]).
    pub fn plan(req: &Value) -> Result<Value, String> {
        with_current(|sc| plan_on(sc, req))
    }

    /// Plan `sc`: status, steps, length, clearance, the path, escapes, collision, guide, and
    /// the resolved parameters (for the sliders).
    pub fn plan_on(sc: &Scenario, req: &Value) -> Result<Value, String> {
        let (preset, p) = params(sc, req)?;
        // The robot as the Python bindings plan it: its kinematics and initial heading.
        let (robot, heading) = sc.robot(&p).map_err(msg)?;
        let r = plan_robot(&sc.world, sc.start, heading, sc.goal, &robot, &p);
        let collision = r.collision.as_ref().map(|c| {
            let who = match c.contact {
                apfplan::world::Contact::Obstacle(i) => json!(i),
                apfplan::world::Contact::Workspace => json!("workspace"),
                apfplan::world::Contact::Map => json!("map"),
                apfplan::world::Contact::Points => json!("points"),
            };
            json!({"obstacle": who, "step": c.step, "time": c.time, "point": pair(c.point)})
        });
        Ok(json!({
            "planner": planner_name(sc, preset),
            "status": r.status.as_str(),
            "reached": r.reached(),
            "steps": r.steps,
            "path_length": r.path_length,
            "min_clearance": num(r.min_clearance),
            "final_goal_distance": r.final_goal_distance,
            "time_step": r.time_step,
            "smoothed": r.smoothed,
            "path": r.path.iter().map(|&q| pair(q)).collect::<Vec<_>>(),
            // A unicycle's heading (rad) at every path point; empty for a holonomic robot.
            "headings": r.headings,
            "escapes": r.escapes.iter().map(|e| json!({
                "kind": e.kind.name(), "step": e.step, "stall_point": pair(e.stall_point),
                "target": pair(e.target), "released_step": e.released_step,
            })).collect::<Vec<_>>(),
            "collision": collision,
            "guide": r.guide.iter().map(|&q| pair(q)).collect::<Vec<_>>(),
            "params": serde_json::to_value(PlannerSpec::of(&p)).map_err(|e| e.to_string())?,
        }))
    }

    /// `{"preset"?, "overrides"?, "repeat"}`: plan the current scenario `repeat` times with
    /// no output (the caller times it; the module has no clock) → `{"steps"}`.
    pub fn time_plan(req: &Value) -> Result<Value, String> {
        let repeat = req.get("repeat").and_then(Value::as_u64).unwrap_or(1).clamp(1, 10_000);
        with_current(|sc| {
            let (_, p) = params(sc, req)?;
            let (robot, heading) = sc.robot(&p).map_err(msg)?;
            let mut steps = 0;
            for _ in 0..repeat {
                steps = plan_robot(&sc.world, sc.start, heading, sc.goal, &robot, &p).steps;
            }
            Ok(json!({"steps": steps}))
        })
    }

    /// `{"preset"?, "overrides"?}` → the resolved parameters only.
    pub fn resolved(req: &Value) -> Result<Value, String> {
        with_current(|sc| {
            Ok(
                json!({"planner": planner_name(sc, params(sc, req)?.0), "params": serde_json::to_value(PlannerSpec::of(&params(sc, req)?.1)).map_err(|e| e.to_string())?}),
            )
        })
    }

    /// `{"t"}` → the obstacles' shapes at time t.
    pub fn shapes(req: &Value) -> Result<Value, String> {
        let t = f64_field(req, "t", 0.0)?;
        with_current(|sc| Ok(shapes_json(sc, t)))
    }

    /// `{"preset"?, "overrides"?, "nx", "ny", "t"?}`: potential and force at the centres of an
    /// nx × ny grid over the workspace, written to `out` (3 per cell); → `{nx, ny, lo, hi,
    /// potential_min, potential_max}` (the range over the finite values).
    pub fn field_into(sc: &Scenario, req: &Value, out: &mut Vec<f64>) -> Result<Value, String> {
        let (_, p) = params(sc, req)?;
        let dim = |k: &str| {
            req.get(k).and_then(Value::as_u64).filter(|&n| (1..=4096).contains(&n)).map(|n| n as usize).ok_or(format!("{k}: expected an integer in 1..=4096"))
        };
        let (nx, ny) = (dim("nx")?, dim("ny")?);
        let t = f64_field(req, "t", 0.0)?;
        let (lo, hi) = (sc.world.lo, sc.world.hi);
        let (dx, dy) = ((hi.x - lo.x) / nx as f64, (hi.y - lo.y) / ny as f64);
        out.clear();
        out.reserve(3 * nx * ny);
        let mut poses = apfplan::world::PoseCache::at(&sc.world, t);
        let (mut umin, mut umax) = (f64::INFINITY, f64::NEG_INFINITY);
        for j in 0..ny {
            for i in 0..nx {
                let q = Vec2::new(lo.x + (i as f64 + 0.5) * dx, lo.y + (j as f64 + 0.5) * dy);
                let s = evaluate_field_at(&p.field, &sc.world, &mut poses, t, sc.radius, sc.goal, q, &apfplan::field::FieldTerms::NONE);
                if s.potential.is_finite() {
                    umin = umin.min(s.potential);
                    umax = umax.max(s.potential);
                }
                out.extend([s.potential, -s.gradient.x, -s.gradient.y]);
            }
        }
        Ok(json!({"nx": nx, "ny": ny, "lo": pair(lo), "hi": pair(hi), "potential_min": num(umin), "potential_max": num(umax)}))
    }

    pub fn field(req: &Value) -> Result<Value, String> {
        with_current(|sc| FIELD.with(|f| field_into(sc, req, &mut f.borrow_mut())))
    }

    /// The current scenario as YAML (the same schema; points in flow style) and JSON.
    pub fn export() -> Result<Value, String> {
        with_current(|sc| Ok(json!({"yaml": sc.to_yaml(), "json": sc.to_json()})))
    }

    /// `{"text"?}` (or the current scenario) → `{"yaml"}`: a spec round-tripped through the
    /// core, for saving an edited scene.
    pub fn to_yaml(req: &Value) -> Result<Value, String> {
        match str_field(req, "text")? {
            Some(text) => Ok(json!({"yaml": load_scenario(text, &settings_of(req)?)?.to_yaml()})),
            None => export(),
        }
    }
}

macro_rules! export {
    ($($name:ident => $f:expr;)*) => {$(
        /// # Safety
        /// `(ptr, len)` must be a request written into memory from `apf_alloc`.
        #[no_mangle]
        pub unsafe extern "C" fn $name(ptr: *const u8, len: usize) -> u32 {
            call(ptr, len, $f)
        }
    )*};
}

export! {
    apf_catalog => |_| Ok(api::catalog());
    apf_scene => |r| api::scene(&r);
    apf_load => |r| api::load(&r);
    apf_plan => |r| api::plan(&r);
    apf_params => |r| api::resolved(&r);
    apf_time_plan => |r| api::time_plan(&r);
    apf_shapes => |r| api::shapes(&r);
    apf_field => |r| api::field(&r);
    apf_to_yaml => |r| api::to_yaml(&r);
    apf_file => |r| api::add_file(&r);
    apf_missing => |_| Ok(api::missing());
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_bundled_scene_loads_and_plans() {
        assert!(!SCENES.is_empty());
        let maps = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../python/apfplan/scenarios/maps");
        for (name, dir, text) in SCENES {
            if !dir.is_empty() {
                // A scene on a map loads once the files it asks for are given, as the page
                // does it: load, fetch what is missing, load again (the map YAML, then its image).
                let mut given = 0;
                while api::load(&json!({"text": text})).is_err() {
                    let missing = api::missing().as_array().unwrap().clone();
                    assert!(!missing.is_empty(), "{name}");
                    for path in missing {
                        let bytes = std::fs::read(maps.join(path.as_str().unwrap())).unwrap();
                        api::add_file(&json!({"path": path, "bytes": bytes})).unwrap();
                        given += 1;
                    }
                }
                assert_eq!(given, 2, "{name}: the map YAML and its image");
            }
            api::load(&json!({"text": text})).unwrap_or_else(|e| panic!("{name}: {e}"));
            let r = api::plan(&json!({"preset": "paper"})).unwrap();
            assert!(r["steps"].as_u64().unwrap() > 0, "{name}");
        }
    }

    #[test]
    fn errors_are_the_cores_lines() {
        let text = "version: 1\nworkspace: {bounds: [[0, 0], [10, 10]]}\nrobot: {start: [1, 1], goal: [9, 9]}\nobstacles:\n  - {shape: polygon, vertices: [[2, 2], [3, 3]]}\n";
        let e = api::load(&json!({"text": text})).unwrap_err();
        assert_eq!(e, Scenario::from_text(text).unwrap_err().to_string());
        assert!(e.starts_with("line 5: obstacles[0].vertices: "), "{e}");
    }

    fn scene(name: &str) -> Scenario {
        Scenario::from_text(SCENES.iter().find(|(n, _, _)| *n == name).unwrap().2).unwrap()
    }

    #[test]
    fn settings_are_the_cores() {
        let text = SCENES.iter().find(|(n, _, _)| *n == "paper-fig3").unwrap().2;
        let sc = scene("paper-fig3");
        let ok = ["planner.repulsive.gain=5e4", "robot.goal=[390, 290]"].map(String::from);
        assert_eq!(api::load_scenario(text, &ok).unwrap().to_json(), sc.with_settings(&ok).unwrap().to_json());
        let bad = ["obstacles.0.name=x".to_string()];
        assert_eq!(api::load_scenario(text, &bad).unwrap_err(), format!("--set {}", sc.with_settings(&bad).unwrap_err()));
    }

    #[test]
    fn overrides_are_the_python_bindings() {
        let sc = scene("paper-fig3");
        let cases = [
            json!({"step": 2.5, "repulsive": {"gain": 1e5, "influence": 30.0}, "goal_factor": {"scale": 20.0}}),
            json!({"escape": {"max_escapes": 3, "offset": 2.0, "hold_steps": 40}, "attractive": {"gain": 0.5}}),
            json!({"escape": {"kind": ["virtual-target", "boundary-following"], "clearance": 3.0}}),
        ];
        for preset in [None, Some(Preset::Traditional), Some(Preset::Paper), Some(Preset::Guided)] {
            for o in &cases {
                let spec: PlannerSpec = apfplan::scenario::from_json_schema(o.clone(), "planner").unwrap();
                let core = sc.planner_params(preset, Some(&spec)).unwrap();
                let ours = api::planner_params(&sc, preset, Some(o)).unwrap();
                assert_eq!(format!("{ours:?}"), format!("{core:?}"), "{preset:?} {o}");
            }
        }
        // The same one-line errors as `apfplan.plan(..., overrides)` raises.
        for (bad, want) in [
            (json!({"stepp": 1}), "planner.stepp: unknown key `stepp` (did you mean `step`?)"),
            (json!({"repulsive": {"gain": "x"}}), "planner.repulsive.gain: expected a number, got string \"x\""),
        ] {
            let ours = api::planner_params(&sc, None, Some(&bad)).unwrap_err();
            assert_eq!(ours.to_string(), want);
            assert!(ours.line.is_none(), "{ours}");
        }
    }

    #[test]
    fn a_unicycle_plans_with_its_kinematics_and_headings() {
        let sc = scene("paper-fig3").with_settings(&["robot.kinematics=diff-drive", "robot.max_yaw_rate=60"]).unwrap();
        let r = api::plan_on(&sc, &json!({"preset": "paper"})).unwrap();
        let p = sc.planner_params(Some(Preset::Paper), None).unwrap();
        let (robot, heading) = sc.robot(&p).unwrap();
        let core = plan_robot(&sc.world, sc.start, heading, sc.goal, &robot, &p);
        assert_eq!(r["steps"], json!(core.steps));
        assert_eq!(r["headings"], json!(core.headings));
        assert_eq!(core.headings.len(), core.path.len());
        let holonomic = api::plan_on(&scene("paper-fig3"), &json!({"preset": "paper"})).unwrap();
        assert_eq!(holonomic["headings"], json!([]));
        assert_ne!(holonomic["path"], r["path"]);
    }

    #[test]
    fn field_has_three_numbers_per_cell() {
        api::load(&json!({"text": SCENES[0].2})).unwrap();
        let mut out = Vec::new();
        let h = SCENARIO.with(|s| api::field_into(s.borrow().as_ref().unwrap(), &json!({"nx": 20, "ny": 10}), &mut out)).unwrap();
        assert_eq!(out.len(), 600);
        assert_eq!(h["nx"], 20);
    }
}
