//! The online controller's bindings: `CoreController` (one `update` per control cycle).

use super::{err, pair, params, CoreScenario};
use apfplan::geometry::{check_simple, Circle, Polygon, Shape};
use apfplan::planner::{Controller, Input, Obstacle, Scan};
use apfplan::Vec2;
use numpy::{PyReadonlyArray1, PyReadonlyArray2};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;

/// One cycle's output: `(status, velocity, speed, yaw_rate, next, next_heading, target, escape,
/// clearance)`.
type Out = (&'static str, (f64, f64), f64, f64, (f64, f64), f64, (f64, f64), Option<&'static str>, f64);

/// A scan: `(ranges, angle_min, angle_increment, range_max, (offset_x, offset_y), offset_yaw)`.
type ScanArgs<'py> = (PyReadonlyArray1<'py, f64>, f64, f64, f64, (f64, f64), f64);

/// A sensed polygon: `(vertices M×2, (vx, vy))`.
type PolygonArgs<'py> = (PyReadonlyArray2<'py, f64>, (f64, f64));

/// The APF controller of a scenario's robot and planner (`unsendable`: one thread drives it).
#[pyclass(name = "CoreController", module = "apfplan._core", unsendable)]
pub struct CoreController {
    inner: Controller,
    obstacles: Vec<Obstacle>,
}

#[pymethods]
impl CoreController {
    /// The controller toward the scenario's goal; `known` ("world", "bounds" or "none"): what
    /// of the scenario's world it knows beside what it senses (the whole static world; the
    /// bounds, walls and map; nothing).
    #[new]
    #[pyo3(signature = (scenario, planner=None, overrides=None, known="bounds"))]
    fn new(scenario: &CoreScenario, planner: Option<&str>, overrides: Option<&str>, known: &str) -> PyResult<Self> {
        let sc = &scenario.inner;
        let p = params(sc, planner, overrides)?;
        let (robot, _) = sc.robot(&p).map_err(err)?;
        let c = Controller::new(p, robot, sc.goal).with_period(sc.world.time_step);
        if p.guide.is_some() && known != "world" {
            return Err(PyValueError::new_err(format!(
                "planner `{}`: its global path is planned on the known world; use known=\"world\" (got known=\"{known}\")",
                planner.unwrap_or("guided")
            )));
        }
        let inner = match known {
            "world" => c
                .with_guide(&sc.world, sc.start)
                .map_err(|_| {
                    PyValueError::new_err("planner `guided`: no path from the start to the goal for the robot radius (proven by the connectivity check)")
                })?
                .with_world(&sc.world),
            "bounds" => {
                let mut w = sc.world.statics();
                w.obstacles.clear();
                c.with_world(&w)
            }
            "none" => c,
            k => return Err(PyValueError::new_err(format!("known: expected world, bounds or none, got `{k}`"))),
        };
        Ok(CoreController { inner, obstacles: Vec::new() })
    }

    #[getter]
    fn period(&self) -> f64 {
        self.inner.period()
    }

    #[getter]
    fn kinematics(&self) -> &'static str {
        self.inner.robot().kinematics.name()
    }

    /// `(max_speed, max_yaw_rate, max_accel, max_yaw_accel)` of a unicycle (rad for angles), or None.
    fn limits(&self) -> Option<(f64, f64, f64, f64)> {
        match self.inner.robot().kinematics {
            apfplan::planner::Kinematics::DiffDrive(d) => Some((d.max_speed, d.max_yaw_rate, d.max_accel, d.max_yaw_accel)),
            apfplan::planner::Kinematics::Holonomic => None,
        }
    }

    #[getter]
    fn steps(&self) -> usize {
        self.inner.steps()
    }

    /// `[(kind, step, stall_point, target, released_step)]`.
    #[allow(clippy::type_complexity)]
    fn escapes(&self) -> Vec<(&'static str, usize, (f64, f64), (f64, f64), Option<usize>)> {
        self.inner.escapes().iter().map(|e| (e.kind.name(), e.step, pair(e.stall_point), pair(e.target), e.released_step)).collect()
    }

    /// One control cycle. `circles`: N×3 (x, y, r) or N×5 (x, y, r, vx, vy); `polygons`:
    /// `[(vertices M×2, (vx, vy))]`; `scan`: see `ScanArgs`.
    #[pyo3(signature = (position, heading=0.0, velocity=(0.0, 0.0), yaw_rate=0.0, t=0.0, circles=None, polygons=None, scan=None))]
    #[allow(clippy::too_many_arguments)]
    fn update<'py>(
        &mut self,
        position: (f64, f64),
        heading: f64,
        velocity: (f64, f64),
        yaw_rate: f64,
        t: f64,
        circles: Option<PyReadonlyArray2<'py, f64>>,
        polygons: Option<Vec<PolygonArgs<'py>>>,
        scan: Option<ScanArgs<'py>>,
    ) -> PyResult<Out> {
        self.obstacles.clear();
        let sensed = circles.is_some() || polygons.is_some();
        if let Some(c) = &circles {
            let a = c.as_array();
            if a.ncols() != 3 && a.ncols() != 5 {
                return Err(PyValueError::new_err(format!("circles: expected an N x 3 or N x 5 array, got {} columns", a.ncols())));
            }
            for (i, r) in a.rows().into_iter().enumerate() {
                if !(r[2] >= 0.0 && r[2].is_finite()) {
                    return Err(PyValueError::new_err(format!("circles[{i}]: radius must be >= 0 and finite, got {}", r[2])));
                }
                let velocity = if a.ncols() == 5 { Vec2::new(r[3], r[4]) } else { Vec2::ZERO };
                self.obstacles.push(Obstacle { shape: Shape::Circle(Circle { center: Vec2::new(r[0], r[1]), radius: r[2] }), velocity });
            }
        }
        for (i, (v, vel)) in polygons.iter().flatten().enumerate() {
            let a = v.as_array();
            if a.ncols() != 2 || a.nrows() < 3 {
                return Err(PyValueError::new_err(format!("polygons[{i}]: expected an M x 2 array with M >= 3")));
            }
            let pts: Vec<Vec2> = a.rows().into_iter().map(|r| Vec2::new(r[0], r[1])).collect();
            if !pts.iter().all(|p| p.is_finite()) {
                return Err(PyValueError::new_err(format!("polygons[{i}]: vertices must be finite")));
            }
            check_simple(&pts).map_err(|d| PyValueError::new_err(format!("polygons[{i}]: {d}")))?;
            self.obstacles.push(Obstacle { shape: Shape::Polygon(Box::new(Polygon::new(pts))), velocity: Vec2::new(vel.0, vel.1) });
        }
        let ranges = scan.as_ref().map(|s| s.0.as_slice().map(<[f64]>::to_vec).unwrap_or_else(|_| s.0.as_array().to_vec()));
        let scan = match (&scan, &ranges) {
            (Some(s), Some(r)) => {
                Some(Scan { ranges: r, angle_min: s.1, angle_increment: s.2, range_max: s.3, offset: Vec2::new(s.4 .0, s.4 .1), offset_yaw: s.5 })
            }
            _ => None,
        };
        let input = Input {
            position: Vec2::new(position.0, position.1),
            heading,
            velocity: Vec2::new(velocity.0, velocity.1),
            yaw_rate,
            t,
            obstacles: sensed.then_some(self.obstacles.as_slice()),
            scan: scan.as_ref(),
        };
        let o = self.inner.update(&input).map_err(|e| PyValueError::new_err(e.to_string()))?;
        let c = o.command;
        Ok((o.status.as_str(), pair(c.velocity), c.speed, c.yaw_rate, pair(o.next), o.next_heading, pair(o.target), o.escape.map(|k| k.name()), o.clearance))
    }
}

/// The ranges a laser at `origin` measures at time `t` along `angles` (rad, world frame) in
/// the scenario's world, `range_max` where nothing is nearer (GIL released).
#[pyfunction]
pub fn scan_ranges<'py>(
    py: Python<'py>,
    scenario: &CoreScenario,
    t: f64,
    origin: (f64, f64),
    angles: PyReadonlyArray1<'py, f64>,
    range_max: f64,
) -> PyResult<Bound<'py, numpy::PyArray1<f64>>> {
    use numpy::IntoPyArray;
    if !(range_max > 0.0 && range_max.is_finite() && t.is_finite() && origin.0.is_finite() && origin.1.is_finite()) {
        return Err(PyValueError::new_err("scan: origin, t and range_max must be finite, range_max > 0"));
    }
    let angles = angles.as_array().to_vec();
    let w = &scenario.inner.world;
    let o = Vec2::new(origin.0, origin.1);
    let r: Vec<f64> = py.detach(|| angles.iter().map(|&a| w.ray_range(o, Vec2::new(a.cos(), a.sin()), t, range_max)).collect());
    Ok(numpy::ndarray::Array1::from_vec(r).into_pyarray(py))
}
