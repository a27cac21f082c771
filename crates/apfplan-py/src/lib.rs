//! Thin PyO3 bindings: the private module `apfplan._core`. Everything else lives in the
//! `apfplan` core crate (logic) and the `apfplan` Python package (facade, CLI, plots).

mod controller;

use apfplan::field::{evaluate_field_batch, FieldTerms};
use apfplan::geometry::Shape;
use apfplan::planner::{plan_robot, PlanResult, PlannerParams, Preset};
use apfplan::scenario::{parse_preset, PlannerSpec};
use apfplan::{Scenario, ScenarioError as CoreError, Vec2};
use numpy::ndarray::Array2;
use numpy::{IntoPyArray, PyReadonlyArray1, PyReadonlyArray2};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::PyList;
use std::time::Instant;

/// A Python `apfplan.errors` exception (`ScenarioError` or `MapError`) with its parts set:
/// the facade never re-parses a message.
fn raise(class: &str, message: &str, file: Option<&str>, line: Option<u64>, path: &str) -> PyErr {
    Python::attach(|py| {
        let made = (|| -> PyResult<PyErr> {
            let cls = py.import("apfplan.errors")?.getattr(class)?;
            let kwargs = pyo3::types::PyDict::new(py);
            kwargs.set_item("file", file)?;
            kwargs.set_item("line", line)?;
            kwargs.set_item("path", if path.is_empty() { None } else { Some(path) })?;
            Ok(PyErr::from_value(cls.call((message,), Some(&kwargs))?))
        })();
        made.unwrap_or_else(|e| e)
    })
}

fn err(e: CoreError) -> PyErr {
    let class = if e.file.is_some() { "MapError" } else { "ScenarioError" };
    raise(class, &e.message, e.file.as_deref(), e.line, &e.path)
}

/// A plain message as a `ScenarioError`.
fn bad(message: impl AsRef<str>) -> PyErr {
    raise("ScenarioError", message.as_ref(), None, None, "")
}

/// Reads map files relative to a base directory (the scenario file's).
struct DirSource {
    base: Option<std::path::PathBuf>,
}

impl DirSource {
    fn resolve(&self, path: &str) -> std::path::PathBuf {
        match &self.base {
            Some(b) if !std::path::Path::new(path).is_absolute() => b.join(path),
            _ => std::path::PathBuf::from(path),
        }
    }
}

/// Largest map file (image or text) read: 1 GiB.
const MAX_MAP_FILE_BYTES: u64 = 1 << 30;

impl apfplan::scenario::FileSource for DirSource {
    fn read(&self, path: &str) -> Result<Vec<u8>, String> {
        let p = self.resolve(path);
        if p.is_dir() {
            return Err("is a directory".to_string());
        }
        // A map is a regular file of bounded size (not /dev/zero, a pipe or a socket).
        match std::fs::metadata(&p) {
            Ok(m) if !m.is_file() => return Err("is not a regular file".to_string()),
            Ok(m) if m.len() > MAX_MAP_FILE_BYTES => return Err(format!("is {} bytes, more than the {MAX_MAP_FILE_BYTES} a map file may have", m.len())),
            _ => {}
        }
        std::fs::read(&p).map_err(|e| match e.kind() {
            std::io::ErrorKind::NotFound => "no such file".to_string(),
            _ => e.to_string(),
        })
    }
    fn display(&self, path: &str) -> String {
        self.resolve(path).display().to_string()
    }
}

fn dir_source(base_dir: Option<&str>) -> DirSource {
    DirSource { base: base_dir.filter(|b| !b.is_empty()).map(std::path::PathBuf::from) }
}

/// A validated scenario (immutable).
#[pyclass(name = "CoreScenario", module = "apfplan._core", frozen)]
struct CoreScenario {
    inner: Scenario,
}

fn pair(v: Vec2) -> (f64, f64) {
    (v.x, v.y)
}

#[pymethods]
impl CoreScenario {
    /// Parse and validate YAML or JSON text; map files are read relative to `base_dir`.
    #[staticmethod]
    #[pyo3(signature = (text, base_dir=None))]
    fn from_text(py: Python<'_>, text: &str, base_dir: Option<&str>) -> PyResult<Self> {
        let files = dir_source(base_dir);
        let inner = py.detach(|| Scenario::from_text_with(text, &files)).map_err(err)?;
        Ok(CoreScenario { inner })
    }

    /// A scenario from a JSON header (every section but `obstacles`) and obstacles as arrays
    /// (`apfplan::scenario::BulkObstacles`: kinds 0 circle, 1 rectangle, 2 polygon, 3
    /// triangle; circles N×3, rectangles N×5, polygon vertices M×2 with offsets), validated as
    /// a file is.
    #[staticmethod]
    #[pyo3(signature = (header, kinds, circles, rectangles, vertices, offsets, names, base_dir=None))]
    #[allow(clippy::too_many_arguments)]
    fn from_arrays(
        py: Python<'_>,
        header: &str,
        kinds: PyReadonlyArray1<'_, u8>,
        circles: PyReadonlyArray2<'_, f64>,
        rectangles: PyReadonlyArray2<'_, f64>,
        vertices: PyReadonlyArray2<'_, f64>,
        offsets: PyReadonlyArray1<'_, u64>,
        names: Vec<(usize, String)>,
        base_dir: Option<&str>,
    ) -> PyResult<Self> {
        let spec: apfplan::scenario::ScenarioSpec = apfplan::scenario::from_yaml_schema(header).map_err(err)?;
        let cols = |a: &PyReadonlyArray2<'_, f64>, n: usize, what: &str| -> PyResult<Vec<f64>> {
            let v = a.as_array();
            if v.ncols() != n && v.nrows() > 0 {
                return Err(PyValueError::new_err(format!("{what} must be an N x {n} array, got {} columns", v.ncols())));
            }
            // One copy (a memcpy of a C-contiguous array), kept by the scenario.
            Ok(a.as_slice().map_or_else(|_| v.iter().copied().collect(), <[f64]>::to_vec))
        };
        let (c, r, v) = (cols(&circles, 3, "circles")?, cols(&rectangles, 5, "rectangles")?, cols(&vertices, 2, "vertices")?);
        let k = kinds.as_slice().map_or_else(|_| kinds.as_array().iter().copied().collect(), <[u8]>::to_vec);
        let o = offsets.as_slice().map_or_else(|_| offsets.as_array().iter().copied().collect(), <[u64]>::to_vec);
        let files = dir_source(base_dir);
        let bulk = apfplan::scenario::BulkArrays { kinds: k, circles: c, rectangles: r, vertices: v, offsets: o, names };
        let inner = py.detach(|| Scenario::from_bulk(spec, bulk, &files)).map_err(err)?;
        Ok(CoreScenario { inner })
    }

    /// Number of obstacles.
    #[getter]
    fn obstacle_count(&self) -> usize {
        self.inner.world.obstacles.len()
    }

    /// `(width, height, resolution, (origin_x, origin_y), yaw, subdivisions)` of the map, or None.
    #[allow(clippy::type_complexity)] // (width, height, resolution, origin, yaw, occupied)
    fn map_info(&self) -> Option<(usize, usize, f64, (f64, f64), f64, usize)> {
        let m = self.inner.world.map.as_ref()?;
        let g = m.grid();
        Some((g.width(), g.height(), g.resolution(), pair(g.origin()), g.yaw(), m.subdivisions()))
    }

    /// The map's cells as a height × width bool array, row 0 at the bottom (or None).
    fn map_occupancy<'py>(&self, py: Python<'py>) -> Option<Bound<'py, numpy::PyArray2<bool>>> {
        let g = self.inner.world.map.as_ref()?.grid();
        Some(Array2::from_shape_vec((g.height(), g.width()), g.cells().to_vec()).expect("h x w").into_pyarray(py))
    }

    /// Exact distances to the occupied cells at the map's lattice points (world units), as
    /// an array of (s·height + 1) × (s·width + 1), row 0 at the bottom (or None).
    fn map_distance<'py>(&self, py: Python<'py>) -> Option<Bound<'py, numpy::PyArray2<f64>>> {
        let (lw, lh, v) = self.inner.world.map.as_ref()?.lattice_distances();
        Some(Array2::from_shape_vec((lh, lw), v).expect("lh x lw").into_pyarray(py))
    }

    /// A copy with `key.path=value` overrides applied.
    fn with_settings(&self, settings: Vec<String>) -> PyResult<Self> {
        Ok(CoreScenario { inner: self.inner.with_settings(&settings).map_err(err)? })
    }

    fn to_yaml(&self) -> String {
        self.inner.to_yaml()
    }

    /// The scenario as JSON; without `obstacles` when `obstacles` is false (cheap for a
    /// million obstacles).
    #[pyo3(signature = (obstacles=true))]
    fn to_json(&self, obstacles: bool) -> String {
        if obstacles {
            self.inner.to_json().to_string()
        } else {
            self.inner.header_json().to_string()
        }
    }

    #[getter]
    fn bounds(&self) -> ((f64, f64), (f64, f64)) {
        (pair(self.inner.world.lo), pair(self.inner.world.hi))
    }
    #[getter]
    fn start(&self) -> (f64, f64) {
        pair(self.inner.start)
    }
    #[getter]
    fn goal(&self) -> (f64, f64) {
        pair(self.inner.goal)
    }
    #[getter]
    fn radius(&self) -> f64 {
        self.inner.radius
    }
    #[getter]
    fn walls(&self) -> bool {
        self.inner.world.walls
    }

    #[getter]
    fn time_step(&self) -> f64 {
        self.inner.world.time_step
    }

    /// Indices of the obstacles that move.
    fn moving(&self) -> Vec<usize> {
        (0..self.inner.world.obstacles.len()).filter(|&i| self.inner.world.motion(i).is_some()).collect()
    }

    /// The obstacles' exact geometry at time `t` (default 0): `("circle", (cx, cy), r)` or
    /// `("polygon", vertices)`.
    #[pyo3(signature = (t=0.0))]
    fn geometry<'py>(&self, py: Python<'py>, t: f64) -> PyResult<Bound<'py, PyList>> {
        let out = PyList::empty(py);
        for s in &self.inner.world.shapes_at(t) {
            match s {
                Shape::Circle(c) => out.append(("circle", pair(c.center), c.radius))?,
                Shape::Polygon(p) => {
                    let v: Vec<(f64, f64)> = p.vertices().iter().map(|&q| pair(q)).collect();
                    out.append(("polygon", v))?
                }
            }
        }
        Ok(out)
    }

    /// The resolved planner parameters as JSON: the core's own `planner:` section that
    /// resolves to exactly them.
    #[pyo3(signature = (planner=None, overrides=None))]
    fn planner_params(&self, planner: Option<&str>, overrides: Option<&str>) -> PyResult<String> {
        let params = params(&self.inner, planner, overrides)?;
        Ok(serde_json::to_string(&PlannerSpec::of(&params)).expect("parameters serialise"))
    }
}

fn overrides_spec(overrides: Option<&str>) -> PyResult<Option<PlannerSpec>> {
    match overrides {
        None => Ok(None),
        Some(text) => {
            let value: serde_json::Value = serde_json::from_str(text).map_err(|e| bad(format!("planner overrides: {e}")))?;
            Ok(Some(apfplan::scenario::from_json_schema(value, "planner").map_err(err)?))
        }
    }
}

fn params(sc: &Scenario, planner: Option<&str>, overrides: Option<&str>) -> PyResult<PlannerParams> {
    let preset = planner.map(parse_preset).transpose().map_err(err)?;
    let spec = overrides_spec(overrides)?;
    sc.planner_params(preset, spec.as_ref()).map_err(err)
}

/// The result of one plan; the Python `PlanResult` wraps it (scalars are read from it; `path()` copies
/// the points into a new array).
#[pyclass(name = "CorePlan", module = "apfplan._core", frozen)]
struct CorePlan {
    r: PlanResult,
    secs: f64,
}

#[pymethods]
impl CorePlan {
    #[getter]
    fn status(&self) -> &'static str {
        self.r.status.as_str()
    }
    #[getter]
    fn steps(&self) -> usize {
        self.r.steps
    }
    #[getter]
    fn path_length(&self) -> f64 {
        self.r.path_length
    }
    #[getter]
    fn min_clearance(&self) -> f64 {
        self.r.min_clearance
    }
    #[getter]
    fn final_goal_distance(&self) -> f64 {
        self.r.final_goal_distance
    }
    #[getter]
    fn compute_time_s(&self) -> f64 {
        self.secs
    }
    #[getter]
    fn time_step(&self) -> f64 {
        self.r.time_step
    }
    /// The headings (rad) at the path points of a non-holonomic robot, or None.
    fn headings<'py>(&self, py: Python<'py>) -> Option<Bound<'py, numpy::PyArray1<f64>>> {
        (!self.r.headings.is_empty()).then(|| numpy::ndarray::Array1::from_vec(self.r.headings.clone()).into_pyarray(py))
    }
    /// The path as a new N×2 float64 array.
    fn path<'py>(&self, py: Python<'py>) -> Bound<'py, numpy::PyArray2<f64>> {
        let flat: Vec<f64> = self.r.path.iter().flat_map(|p| [p.x, p.y]).collect();
        Array2::from_shape_vec((self.r.path.len(), 2), flat).expect("n x 2").into_pyarray(py)
    }
    /// `[(kind, step, stall_point, target, released_step)]`.
    #[allow(clippy::type_complexity)]
    fn escapes(&self) -> Vec<(&'static str, usize, (f64, f64), (f64, f64), Option<usize>)> {
        self.r.escapes.iter().map(|e| (e.kind.name(), e.step, pair(e.stall_point), pair(e.target), e.released_step)).collect()
    }
    #[getter]
    fn smoothed(&self) -> bool {
        self.r.smoothed
    }
    /// The `guided` planner's global path as an N×2 array (0×2 for the other planners).
    fn guide<'py>(&self, py: Python<'py>) -> Bound<'py, numpy::PyArray2<f64>> {
        let flat: Vec<f64> = self.r.guide.iter().flat_map(|p| [p.x, p.y]).collect();
        Array2::from_shape_vec((self.r.guide.len(), 2), flat).expect("n x 2").into_pyarray(py)
    }
    /// `(obstacle index or "workspace", step, time, point)` or None.
    fn collision<'py>(&self, py: Python<'py>) -> PyResult<Option<Bound<'py, PyAny>>> {
        let Some(c) = &self.r.collision else { return Ok(None) };
        let who: Bound<'py, PyAny> = match c.contact {
            apfplan::world::Contact::Obstacle(i) => i.into_pyobject(py)?.into_any(),
            apfplan::world::Contact::Workspace => "workspace".into_pyobject(py)?.into_any(),
            apfplan::world::Contact::Map => "map".into_pyobject(py)?.into_any(),
            apfplan::world::Contact::Points => "points".into_pyobject(py)?.into_any(),
        };
        Ok(Some((who, c.step, c.time, pair(c.point)).into_pyobject(py)?.into_any()))
    }
}

/// Plan one scenario with the GIL released; returns the core result (`CorePlan`).
#[pyfunction]
#[pyo3(signature = (scenario, planner=None, overrides=None))]
fn plan(py: Python<'_>, scenario: &CoreScenario, planner: Option<&str>, overrides: Option<&str>) -> PyResult<CorePlan> {
    let params = params(&scenario.inner, planner, overrides)?;
    let sc = &scenario.inner;
    let (robot, heading) = sc.robot(&params).map_err(err)?;
    let (r, secs) = py.detach(|| {
        let t = Instant::now();
        let r = plan_robot(&sc.world, sc.start, heading, sc.goal, &robot, &params);
        (r, t.elapsed().as_secs_f64())
    });
    Ok(CorePlan { r, secs })
}

/// Plan many scenarios in parallel (rayon, GIL released) on `jobs` threads (0: all cores);
/// results in input order, each with its own compute time.
#[pyfunction]
#[pyo3(signature = (scenarios, planner=None, overrides=None, jobs=0))]
fn plan_many<'py>(
    py: Python<'py>,
    scenarios: Vec<PyRef<'py, CoreScenario>>,
    planner: Option<&str>,
    overrides: Option<&str>,
    jobs: usize,
) -> PyResult<Vec<CorePlan>> {
    use rayon::prelude::*;
    let items = scenarios
        .iter()
        .map(|s| {
            let p = params(&s.inner, planner, overrides)?;
            Ok((&s.inner, p, s.inner.robot(&p).map_err(err)?))
        })
        .collect::<PyResult<Vec<_>>>()?;
    let run = |(sc, p, (robot, heading)): &(&Scenario, PlannerParams, (apfplan::planner::Robot, f64))| {
        let t = Instant::now();
        let r = plan_robot(&sc.world, sc.start, *heading, sc.goal, robot, p);
        CorePlan { r, secs: t.elapsed().as_secs_f64() }
    };
    let pool = rayon::ThreadPoolBuilder::new().num_threads(jobs).build().map_err(|e| PyValueError::new_err(format!("cannot start {jobs} threads: {e}")))?;
    // In chunks, with a look at Ctrl-C between them: a long batch stays interruptible.
    let mut out = Vec::with_capacity(items.len());
    for chunk in items.chunks(PLAN_CHUNK) {
        let done: Vec<CorePlan> = py.detach(|| if jobs == 1 { chunk.iter().map(run).collect() } else { pool.install(|| chunk.par_iter().map(run).collect()) });
        out.extend(done);
        py.check_signals()?;
    }
    Ok(out)
}

/// Plans per chunk of `plan_many` between two checks for Ctrl-C.
const PLAN_CHUNK: usize = 64;

/// Potential (M) and force (M×2).
type PotentialAndForce<'py> = (Bound<'py, numpy::PyArray1<f64>>, Bound<'py, numpy::PyArray2<f64>>);

/// Total potential (M) and force (M×2) of a planner's field at M points, with the obstacles
/// in their poses at time `t`; with `plan` and `step`, the field that plan followed at that
/// step (its virtual target and virtual obstacles included).
#[pyfunction]
#[pyo3(signature = (scenario, points, planner=None, overrides=None, t=0.0, plan=None, step=0))]
#[allow(clippy::too_many_arguments)]
fn field<'py>(
    py: Python<'py>,
    scenario: &CoreScenario,
    points: PyReadonlyArray2<'py, f64>,
    planner: Option<&str>,
    overrides: Option<&str>,
    t: f64,
    plan: Option<&CorePlan>,
    step: usize,
) -> PyResult<PotentialAndForce<'py>> {
    // The scenario's own world, not a copy (`Scenario::problem` clones it: 20 ms at 10⁶
    // circles, per call).
    let sc = &scenario.inner;
    let params = params(sc, planner, overrides)?;
    // The escapes' terms of the field that `plan` followed at `step` (none without a plan).
    let terms = plan.map_or(FieldTerms::NONE, |p| p.r.field_terms_at(step));
    let pts = points.as_array();
    if pts.ncols() != 2 {
        return Err(PyValueError::new_err(format!("points must be an M x 2 array, got {} columns", pts.ncols())));
    }
    let pts: Vec<Vec2> = pts.rows().into_iter().map(|r| Vec2::new(r[0], r[1])).collect();
    let (u, f) = py.detach(|| {
        let mut u = Vec::with_capacity(pts.len());
        let mut f = Vec::with_capacity(pts.len() * 2);
        let mut poses = apfplan::world::PoseCache::at(&sc.world, t);
        // In order; the cells and obstacles of the points a few ahead prefetched (points at
        // random places of a world larger than the caches).
        evaluate_field_batch(&params.field, &sc.world, &mut poses, t, sc.radius, sc.goal, &pts, &terms, |_, s| {
            u.push(s.potential);
            f.push(-s.gradient.x);
            f.push(-s.gradient.y);
        });
        (u, f)
    });
    let n = u.len();
    Ok((numpy::ndarray::Array1::from_vec(u).into_pyarray(py), Array2::from_shape_vec((n, 2), f).expect("m x 2").into_pyarray(py)))
}

fn points_of(a: &PyReadonlyArray2<'_, f64>) -> PyResult<Vec<Vec2>> {
    let v = a.as_array();
    if v.ncols() != 2 {
        return Err(PyValueError::new_err(format!("expected an N x 2 array, got {} columns", v.ncols())));
    }
    Ok(v.rows().into_iter().map(|r| Vec2::new(r[0], r[1])).collect())
}

fn array_of<'py>(py: Python<'py>, pts: &[Vec2]) -> Bound<'py, numpy::PyArray2<f64>> {
    let flat: Vec<f64> = pts.iter().flat_map(|p| [p.x, p.y]).collect();
    Array2::from_shape_vec((pts.len(), 2), flat).expect("n x 2").into_pyarray(py)
}

/// Names of the generated scenario families.
#[pyfunction]
fn families() -> Vec<&'static str> {
    apfplan::generate::Family::ALL.iter().map(|f| f.name()).collect()
}

/// `count` scenarios of `family` with `seed` (generated in parallel, in order).
#[pyfunction]
#[pyo3(signature = (family, seed, count, start=0))]
fn generate(py: Python<'_>, family: &str, seed: u64, count: u64, start: u64) -> PyResult<Vec<CoreScenario>> {
    let fam = apfplan::generate::Family::from_name(family).ok_or_else(|| {
        let names = families();
        let hint = apfplan::scenario::did_you_mean(family, names.iter().copied())
            .map_or_else(|| format!("; families: {}", names.join(", ")), |s| format!(" (did you mean `{s}`?)"));
        bad(format!("unknown family `{family}`{hint}"))
    })?;
    let out = py.detach(|| apfplan::generate::generate_range(fam, seed, start, count)).map_err(err)?;
    Ok(out.into_iter().map(|inner| CoreScenario { inner }).collect())
}

/// The optimal path for the robot radius: `(length, points)` or None; `upper` selects the
/// tangent (upper) bound instead of the chord (lower) bound.
#[pyfunction]
#[pyo3(signature = (scenario, upper=false))]
fn shortest_path<'py>(py: Python<'py>, scenario: &CoreScenario, upper: bool) -> Option<(f64, Bound<'py, numpy::PyArray2<f64>>)> {
    use apfplan::shortest_path::{shortest_path, Bound as B};
    let sc = &scenario.inner;
    let r = py.detach(|| shortest_path(&sc.world, sc.start, sc.goal, sc.radius, if upper { B::Upper } else { B::Lower }))?;
    Some((r.length, array_of(py, &r.points)))
}

/// Grid A* (8-connected, octile), optionally shortcut-smoothed: `(path or None, seconds)`.
#[pyfunction]
#[pyo3(signature = (scenario, smooth=false, cell=0.0))]
fn grid_astar<'py>(py: Python<'py>, scenario: &CoreScenario, smooth: bool, cell: f64) -> (Option<Bound<'py, numpy::PyArray2<f64>>>, f64) {
    use apfplan::baselines::{grid_astar, shortcut, GridAstarParams};
    let sc = &scenario.inner;
    let (path, secs) = py.detach(|| {
        let t = Instant::now();
        let p =
            grid_astar(&sc.world, sc.start, sc.goal, sc.radius, GridAstarParams { cell }).map(|p| if smooth { shortcut(&sc.world, &p, sc.radius) } else { p });
        (p, t.elapsed().as_secs_f64())
    });
    (path.map(|p| array_of(py, &p)), secs)
}

/// Metrics of a path (obstacles at rest): length, min/mean clearance, heading change per
/// length, max curvature, and whether every segment is collision-free (exact swept test).
#[pyfunction]
fn path_metrics<'py>(py: Python<'py>, scenario: &CoreScenario, path: PyReadonlyArray2<'py, f64>) -> PyResult<Bound<'py, pyo3::types::PyDict>> {
    let pts = points_of(&path)?;
    let sc = &scenario.inner;
    let m = apfplan::metrics::path_metrics(&pts, &sc.world, sc.radius);
    let collision_free =
        pts.windows(2).all(|w| sc.world.swept_contact(w[0], w[1], sc.radius).is_none()) && pts.iter().all(|&p| sc.world.contains_disc(p, sc.radius));
    let d = pyo3::types::PyDict::new(py);
    d.set_item("path_length", m.length)?;
    d.set_item("min_clearance", m.min_clearance)?;
    d.set_item("mean_clearance", m.mean_clearance)?;
    d.set_item("heading_change_per_length", m.heading_change_per_length)?;
    d.set_item("max_curvature", m.max_curvature)?;
    d.set_item("collision_free", collision_free)?;
    Ok(d)
}

/// The crowd metrics of `plan` (a plan of `scenario`) with the personal-space radius
/// `personal_space`: a dict (`agents`, `min_separation`, `personal_space`, `intrusion_steps`,
/// `intrusion_time`, `intrusion_fraction`, `time_to_goal`, `path_irregularity`; no value is
/// None), or None in a scenario without moving obstacles.
#[pyfunction]
#[pyo3(signature = (scenario, plan, personal_space=0.5))] // apfplan::metrics::DEFAULT_PERSONAL_SPACE
fn crowd_metrics<'py>(py: Python<'py>, scenario: &CoreScenario, plan: &CorePlan, personal_space: f64) -> PyResult<Option<Bound<'py, pyo3::types::PyDict>>> {
    check_personal_space(personal_space)?;
    let sc = &scenario.inner;
    crowd_dict(py, apfplan::metrics::crowd_metrics(&plan.r, &sc.world, sc.goal, sc.radius, personal_space))
}

/// The crowd metrics of a run given as its points (N×2, point k at time k·`time_step`: a
/// closed-loop simulation) in `scenario`'s world; `reached`: whether it ended at the goal.
/// The dict of `crowd_metrics`, or None in a scenario without moving obstacles.
#[pyfunction]
#[pyo3(signature = (scenario, path, time_step, reached, personal_space=0.5))]
fn path_crowd_metrics<'py>(
    py: Python<'py>,
    scenario: &CoreScenario,
    path: PyReadonlyArray2<'py, f64>,
    time_step: f64,
    reached: bool,
    personal_space: f64,
) -> PyResult<Option<Bound<'py, pyo3::types::PyDict>>> {
    check_personal_space(personal_space)?;
    if !(time_step.is_finite() && time_step > 0.0) {
        return Err(PyValueError::new_err(format!("time_step must be a finite number > 0, got {time_step}")));
    }
    let pts = points_of(&path)?;
    let sc = &scenario.inner;
    crowd_dict(py, apfplan::metrics::path_crowd_metrics(&pts, time_step, reached, &sc.world, sc.goal, sc.radius, personal_space))
}

fn check_personal_space(personal_space: f64) -> PyResult<()> {
    if !(personal_space.is_finite() && personal_space >= 0.0) {
        return Err(PyValueError::new_err(format!("personal_space must be a finite number >= 0, got {personal_space}")));
    }
    Ok(())
}

fn crowd_dict(py: Python<'_>, m: Option<apfplan::metrics::CrowdMetrics>) -> PyResult<Option<Bound<'_, pyo3::types::PyDict>>> {
    let Some(m) = m else { return Ok(None) };
    let d = pyo3::types::PyDict::new(py);
    d.set_item("agents", m.agents)?;
    d.set_item("min_separation", m.min_separation)?;
    d.set_item("personal_space", m.personal_space)?;
    d.set_item("intrusion_steps", m.intrusion_steps)?;
    d.set_item("intrusion_time", m.intrusion_time)?;
    d.set_item("intrusion_fraction", m.intrusion_fraction)?;
    d.set_item("time_to_goal", m.time_to_goal)?;
    d.set_item("path_irregularity", m.path_irregularity)?;
    Ok(Some(d))
}

/// Whether each obstacle exists at time `t` (false only for a recorded trajectory outside
/// its samples with `outside: absent`).
#[pyfunction]
fn present_at(scenario: &CoreScenario, t: f64) -> Vec<bool> {
    scenario.inner.world.present_at(t)
}

/// Whether the robot disc at (x, y) is free by more than `margin` (inside the workspace,
/// clear of every obstacle at rest): the validity check the sampling baselines use. With
/// `margin` half the motion-checking resolution, every point of a motion whose samples pass
/// is truly free.
#[pyfunction]
#[pyo3(signature = (scenario, x, y, margin=0.0))]
fn is_free(scenario: &CoreScenario, x: f64, y: f64, margin: f64) -> bool {
    let sc = &scenario.inner;
    let p = Vec2::new(x, y);
    sc.world.contains_disc(p, sc.radius + margin) && sc.world.clearance(p, sc.radius).0 > margin
}

/// An occupancy grid read from a map file (ROS map_server YAML or MovingAI `.map`).
#[pyclass(name = "CoreGrid", module = "apfplan._core", frozen)]
struct CoreGrid {
    inner: apfplan::map::OccupancyGrid,
}

#[pymethods]
impl CoreGrid {
    /// Read `file` (relative to `base_dir`); `resolution`, `origin` for MovingAI maps,
    /// `unknown` ("occupied" or "free") for ROS maps.
    #[staticmethod]
    #[pyo3(signature = (file, base_dir=None, resolution=None, origin=None, unknown=None))]
    fn load(py: Python<'_>, file: &str, base_dir: Option<&str>, resolution: Option<f64>, origin: Option<(f64, f64)>, unknown: Option<&str>) -> PyResult<Self> {
        use apfplan::scenario::{load_grid, MapSpec, UnknownCells};
        let unknown = match unknown {
            None => None,
            Some("occupied") => Some(UnknownCells::Occupied),
            Some("free") => Some(UnknownCells::Free),
            Some(u) => return Err(bad(format!("unknown: expected occupied or free, got `{u}`"))),
        };
        let spec = MapSpec { file: Some(file.to_string()), resolution, origin: origin.map(|o| [o.0, o.1]), unknown, ..MapSpec::default() };
        let files = dir_source(base_dir);
        let inner = py.detach(|| load_grid(&spec, 0, &files)).map_err(err)?;
        Ok(CoreGrid { inner })
    }
    #[getter]
    fn width(&self) -> usize {
        self.inner.width()
    }
    #[getter]
    fn height(&self) -> usize {
        self.inner.height()
    }
    #[getter]
    fn resolution(&self) -> f64 {
        self.inner.resolution()
    }
    #[getter]
    fn origin(&self) -> (f64, f64) {
        pair(self.inner.origin())
    }
    #[getter]
    fn yaw(&self) -> f64 {
        self.inner.yaw()
    }
    /// `((x_min, y_min), (x_max, y_max))` of the grid in the world.
    fn extent(&self) -> ((f64, f64), (f64, f64)) {
        let (lo, hi) = self.inner.extent();
        (pair(lo), pair(hi))
    }
    /// Height × width bool array, row 0 at the bottom.
    fn occupancy<'py>(&self, py: Python<'py>) -> Bound<'py, numpy::PyArray2<bool>> {
        let g = &self.inner;
        Array2::from_shape_vec((g.height(), g.width()), g.cells().to_vec()).expect("h x w").into_pyarray(py)
    }
    /// World centre of cell (i, j) (column i, row j from the bottom).
    fn cell_center(&self, i: usize, j: usize) -> (f64, f64) {
        pair(self.inner.cell_center(i, j))
    }
    /// Simple polygons covering the occupied cells (Douglas–Peucker within `tolerance`).
    #[pyo3(signature = (tolerance=0.0, max_vertices=256))]
    fn polygons<'py>(&self, py: Python<'py>, tolerance: f64, max_vertices: usize) -> Vec<Bound<'py, numpy::PyArray2<f64>>> {
        let params = apfplan::map::TraceParams { tolerance, max_vertices };
        let polys = py.detach(|| apfplan::map::trace_polygons(&self.inner, params));
        polys.iter().map(|p| array_of(py, p)).collect()
    }
}

/// Problems of a MovingAI `.scen` text: `[(line, bucket, map, width, height, (sx, sy), (gx, gy), optimal)]`.
#[allow(clippy::type_complexity)]
#[pyfunction]
fn parse_scen(text: &str) -> PyResult<Vec<(u64, u32, String, usize, usize, (usize, usize), (usize, usize), f64)>> {
    let ps = apfplan::map::parse_scen(text).map_err(|e| raise("MapError", &e.message, None, (e.line > 0).then_some(e.line), &e.key))?;
    Ok(ps.into_iter().map(|p| (p.line, p.bucket, p.map, p.width, p.height, p.start, p.goal, p.optimal)).collect())
}

/// `[(name, one-line summary)]` of the presets.
#[pyfunction]
fn presets() -> Vec<(&'static str, &'static str)> {
    Preset::ALL.iter().map(|p| (p.name(), p.summary())).collect()
}

/// The core's catalogues as JSON: statuses, escape kinds, presets (with their parameters for
/// a unit diagonal), the default preset, generator families, numeric limits.
#[pyfunction]
fn catalogue() -> String {
    serde_json::to_string(&apfplan::catalogue::catalogue()).expect("the catalogue serialises")
}

#[pymodule]
fn _core(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<CoreScenario>()?;
    m.add_class::<CorePlan>()?;
    m.add_class::<CoreGrid>()?;
    m.add_class::<controller::CoreController>()?;
    m.add_function(wrap_pyfunction!(controller::scan_ranges, m)?)?;
    m.add_function(wrap_pyfunction!(parse_scen, m)?)?;
    m.add_function(wrap_pyfunction!(plan, m)?)?;
    m.add_function(wrap_pyfunction!(plan_many, m)?)?;
    m.add_function(wrap_pyfunction!(field, m)?)?;
    m.add_function(wrap_pyfunction!(presets, m)?)?;
    m.add_function(wrap_pyfunction!(catalogue, m)?)?;
    m.add_function(wrap_pyfunction!(families, m)?)?;
    m.add_function(wrap_pyfunction!(generate, m)?)?;
    m.add_function(wrap_pyfunction!(shortest_path, m)?)?;
    m.add_function(wrap_pyfunction!(grid_astar, m)?)?;
    m.add_function(wrap_pyfunction!(path_metrics, m)?)?;
    m.add_function(wrap_pyfunction!(is_free, m)?)?;
    m.add_function(wrap_pyfunction!(crowd_metrics, m)?)?;
    m.add_function(wrap_pyfunction!(path_crowd_metrics, m)?)?;
    m.add_function(wrap_pyfunction!(present_at, m)?)?;
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    // The largest occupancy grid (cells, and cells a side) a map may have.
    m.add("MAX_MAP_CELLS", apfplan::map::MAX_CELLS)?;
    m.add("MAX_MAP_SIDE", apfplan::map::MAX_SIDE)?;
    // The largest coordinate a scenario may have (points of the field too).
    m.add("COORDINATE_LIMIT", apfplan::geometry::COORDINATE_LIMIT)?;
    Ok(())
}
