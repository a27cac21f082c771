//! Scenarios: the file schema, parsing with field paths and lines, validation into a
//! [`World`], planner resolution and `--set key.path=value` overrides.

mod bulk;
mod error;
mod locate;
mod map_source;
mod parse;
mod resolve;
mod resolve_robot;
pub mod schema;
mod spec_of;
mod validate;

pub use crate::yaml::{did_you_mean, humanize_serde_message};
pub use bulk::{BulkArrays, BulkObstacles, BULK_CIRCLE, BULK_POLYGON, BULK_RECTANGLE, BULK_TRIANGLE};
pub use error::ScenarioError;
pub use map_source::{join_relative, load_grid, map_format, FileSource, MapFormat, MemoryFiles, NoFiles};
pub use parse::{from_json_schema, from_json_value, from_yaml_schema, from_yaml_str, MAX_ALIASES, MAX_DEPTH, MAX_NODES, MAX_REPLAYED_EVENTS, MAX_TEXT_BYTES};
pub use resolve::{parse_preset, GAIN_FACTOR_LIMIT, MAX_ESCAPES_LIMIT, MAX_STEPS_LIMIT, STALL_WINDOW_LIMIT};
pub use schema::{MapSpec, ObstacleSpec, PlannerSpec, ScenarioSpec, ShapeKind, UnknownCells};
pub use validate::obstacle_shape;
/// A number as error messages show it (scientific notation when huge or tiny).
pub use validate::show as show_number;
pub use validate::COORDINATE_LIMIT;

use crate::geometry::Vec2;
use crate::map::DistanceMap;
use crate::planner::{PlannerParams, Preset, Problem, Robot};
use crate::world::World;
use crate::yaml::Spanned;
use std::borrow::Cow;
use std::sync::Arc;

/// A validated scenario: its spec (kept for round trips) and the world built from it.
#[derive(Clone, Debug)]
pub struct Scenario {
    /// The spec; for a scenario built from arrays ([`Scenario::from_arrays`]) its
    /// `obstacles` are empty and the obstacles' specs come from
    /// [`Scenario::obstacle_specs`] (or [`Scenario::full_spec`]).
    pub spec: ScenarioSpec,
    pub world: World,
    pub start: Vec2,
    pub goal: Vec2,
    pub radius: f64,
    /// The obstacle arrays of a scenario built from arrays (shared by clones).
    bulk: Option<Arc<BulkArrays>>,
}

impl Scenario {
    /// Parse and validate YAML or JSON text (without map files: see [`Scenario::from_text_with`]).
    pub fn from_text(text: &str) -> Result<Scenario, ScenarioError> {
        Scenario::from_text_with(text, &NoFiles)
    }

    /// Parse and validate YAML or JSON text, reading the map files it refers to from `files`.
    pub fn from_text_with(text: &str, files: &dyn FileSource) -> Result<Scenario, ScenarioError> {
        Scenario::from_spec_with(from_yaml_schema(text)?, files, None).map_err(|e| {
            // Errors found after parsing (planner fields after the merge with the preset,
            // `version`): the line of the field itself, from the text's spans.
            if e.line.is_none() && (e.path.starts_with("planner") || e.path == "version") {
                if let Some(line) = locate::key_line(text, &e.path) {
                    return e.at_line(line);
                }
            }
            e
        })
    }

    /// Validate a spec (without map files).
    pub fn from_spec(spec: ScenarioSpec) -> Result<Scenario, ScenarioError> {
        Scenario::from_spec_with(spec, &NoFiles, None)
    }

    /// Validate a spec, reading map files from `files`; `reuse` is an already built map for
    /// the spec's `map:` section (it is not read again).
    pub fn from_spec_with(spec: ScenarioSpec, files: &dyn FileSource, reuse: Option<Arc<DistanceMap>>) -> Result<Scenario, ScenarioError> {
        let world = validate::build_world(&spec, files, reuse)?;
        Scenario::finish(spec, world, None)
    }

    /// The scenario of a spec and its validated world: the planner and the robot checked.
    fn finish(spec: ScenarioSpec, world: World, bulk: Option<Arc<BulkArrays>>) -> Result<Scenario, ScenarioError> {
        // Check the planner section now so a bad file fails at load time.
        if let Some(p) = &spec.planner {
            p.resolve(world.diagonal())?;
        }
        let r = &spec.robot;
        r.resolve(&spec.planner.clone().unwrap_or_default().resolve(world.diagonal())?, world.time_step, world.diagonal())?;
        Ok(Scenario { start: Vec2::from(r.start.value), goal: Vec2::from(r.goal.value), radius: r.radius.as_ref().map_or(0.0, |s| s.value), world, spec, bulk })
    }

    /// The obstacles' specs: the spec's, or those of the arrays the scenario was built from
    /// (made now, as the file reader would give them).
    pub fn obstacle_specs(&self) -> Cow<'_, [Spanned<ObstacleSpec>]> {
        match &self.bulk {
            None => Cow::Borrowed(&self.spec.obstacles),
            Some(b) => Cow::Owned(b.view().specs().expect("checked when the scenario was built")),
        }
    }

    /// The whole spec, obstacles included (see [`Scenario::obstacle_specs`]).
    pub fn full_spec(&self) -> Cow<'_, ScenarioSpec> {
        match &self.bulk {
            None => Cow::Borrowed(&self.spec),
            Some(_) => Cow::Owned(ScenarioSpec { obstacles: self.obstacle_specs().into_owned(), ..self.header() }),
        }
    }

    /// The spec without its obstacles.
    fn header(&self) -> ScenarioSpec {
        let s = &self.spec;
        ScenarioSpec {
            version: s.version,
            name: s.name.clone(),
            description: s.description.clone(),
            workspace: s.workspace.clone(),
            robot: s.robot.clone(),
            map: s.map.clone(),
            time_step: s.time_step.clone(),
            planner: s.planner.clone(),
            obstacles: Vec::new(),
            benchmark: s.benchmark.clone(),
        }
    }

    /// The scenario as YAML (points and vertex lists in flow style: `[x, y]`).
    pub fn to_yaml(&self) -> String {
        serde_saphyr::to_string(&FlowPoints(&self.to_json())).unwrap_or_default()
    }

    /// The scenario as a JSON value.
    pub fn to_json(&self) -> serde_json::Value {
        serde_json::to_value(&*self.full_spec()).unwrap_or_default()
    }

    /// The scenario as a JSON value without its `obstacles` (cheap whatever their number).
    pub fn header_json(&self) -> serde_json::Value {
        let mut v = serde_json::to_value(self.header()).unwrap_or_default();
        if let Some(m) = v.as_object_mut() {
            m.remove("obstacles");
        }
        v
    }

    /// Apply `key.path=value` overrides (`planner.repulsive.gain=1e5`, `robot.goal=[400,300]`);
    /// values are read as YAML scalars or flow collections.
    pub fn with_settings<S: AsRef<str>>(&self, settings: &[S]) -> Result<Scenario, ScenarioError> {
        let mut root = self.to_json();
        for s in settings {
            let s = s.as_ref();
            let (key, raw) = s.split_once('=').ok_or_else(|| ScenarioError::new(s, "an override must look like key.path=value"))?;
            let key = key.trim();
            // An empty value is YAML's null, which resets the field to its default: almost
            // always a value left out by mistake, so it must be written (`~`).
            if raw.trim().is_empty() {
                return Err(ScenarioError::new(key, "an empty value; give one (or `~` to reset the field to its default)"));
            }
            let value: serde_json::Value =
                crate::yaml::from_yaml_schema(raw.trim()).map_err(|e| ScenarioError::new(key, format!("bad value `{raw}`: {}", e.message)))?;
            let mut node = &mut root;
            let parts: Vec<&str> = key.split('.').collect();
            for (i, part) in parts.iter().enumerate() {
                let obj = match node {
                    serde_json::Value::Object(m) => m,
                    _ => return Err(ScenarioError::new(key, format!("`{}` is not a section", parts[..i].join(".")))),
                };
                if i + 1 == parts.len() {
                    obj.insert(part.to_string(), value.clone());
                    break;
                }
                node = obj.entry(part.to_string()).or_insert_with(|| serde_json::Value::Object(Default::default()));
            }
        }
        let spec: ScenarioSpec = from_json_schema(root, "")?;
        // The map is static data: an unchanged `map:` section keeps the map already built.
        let same_map = spec.map.as_ref().map(|m| &m.value) == self.spec.map.as_ref().map(|m| &m.value);
        let reuse = if same_map { self.world.map.clone() } else { None };
        Scenario::from_spec_with(spec, &NoFiles, reuse)
    }

    /// Resolve the planner: `preset` (if given) replaces the file's preset; the file's
    /// `planner:` fields and then `overrides` (a partial `planner:` section) override it.
    pub fn planner_params(&self, preset: Option<Preset>, overrides: Option<&PlannerSpec>) -> Result<PlannerParams, ScenarioError> {
        let mut spec = self.spec.planner.clone().unwrap_or_default();
        if let Some(p) = preset {
            spec.preset = Some(p.name().to_string());
        }
        if let Some(o) = overrides {
            let mut merged = serde_json::to_value(&spec).unwrap_or_default();
            deep_merge(&mut merged, serde_json::to_value(o).unwrap_or_default());
            spec = from_json_schema(merged, "planner")?;
        }
        spec.resolve(self.world.diagonal())
    }

    /// The robot (radius and kinematics; a unicycle's limit defaults follow `params`' step)
    /// and its initial heading (rad).
    pub fn robot(&self, params: &PlannerParams) -> Result<(Robot, f64), ScenarioError> {
        self.spec.robot.resolve(params, self.world.time_step, self.world.diagonal())
    }

    /// The planning problem for a planner.
    pub fn problem(&self, preset: Option<Preset>, overrides: Option<&PlannerSpec>) -> Result<Problem, ScenarioError> {
        Ok(Problem { world: self.world.clone(), start: self.start, goal: self.goal, radius: self.radius, params: self.planner_params(preset, overrides)? })
    }
}

fn deep_merge(into: &mut serde_json::Value, from: serde_json::Value) {
    match (into, from) {
        (serde_json::Value::Object(a), serde_json::Value::Object(b)) => {
            for (k, v) in b {
                deep_merge(a.entry(k).or_insert(serde_json::Value::Null), v);
            }
        }
        (slot, v) => *slot = v,
    }
}

/// Serializes a JSON value with numeric lists (and lists of them) as YAML flow sequences.
struct FlowPoints<'a>(&'a serde_json::Value);

impl serde::Serialize for FlowPoints<'_> {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        use serde::ser::{SerializeMap, SerializeSeq};
        use serde_json::Value;
        let numeric = |v: &Value| v.as_array().is_some_and(|a| a.iter().all(Value::is_number));
        match self.0 {
            Value::Array(a) if a.iter().all(|v| v.is_number() || numeric(v)) && !a.is_empty() => serde_saphyr::FlowSeq(a).serialize(s),
            Value::Array(a) => {
                let mut seq = s.serialize_seq(Some(a.len()))?;
                for v in a {
                    seq.serialize_element(&FlowPoints(v))?;
                }
                seq.end()
            }
            Value::Object(m) => {
                let mut map = s.serialize_map(Some(m.len()))?;
                for (k, v) in m {
                    map.serialize_entry(k, &FlowPoints(v))?;
                }
                map.end()
            }
            v => v.serialize(s),
        }
    }
}
