//! Validation of a parsed scenario into the world model: every number finite, every shape
//! well formed, start and goal free and inside the workspace.

use super::schema::{MotionModelKind, MotionModelSpec, ObstacleSpec, RobotSpec, ScenarioSpec, ShapeKind, TrajectoryOutside, WaypointMode};
use super::{load_grid, FileSource, ScenarioError};
use crate::geometry::{check_simple, Circle, Polygon, Shape, Vec2};
use crate::map::DistanceMap;
use crate::world::{ObstacleMotion, Path, World};
use std::sync::Arc;

pub use crate::yaml::show_number as show;

pub use crate::geometry::COORDINATE_LIMIT;

/// Largest `time_step` (seconds of world time per step): with at most 10⁷ steps, every time and
/// every moving obstacle's displacement (speeds within ±1e12) stays finite.
pub const MAX_TIME_STEP: f64 = 1e6;

/// Most samples one recorded trajectory may have.
pub const MAX_TRAJECTORY_SAMPLES: usize = 1 << 20;

/// Fastest a recorded trajectory may move between two samples (the limit of every other
/// model's speeds): every displacement and bound stays finite.
pub const MAX_TRAJECTORY_SPEED: f64 = COORDINATE_LIMIT;

fn coordinate(path: &str, v: f64) -> Result<f64, ScenarioError> {
    if finite(path, v)?.abs() > COORDINATE_LIMIT {
        return Err(ScenarioError::new(path, format!("must be within ±{COORDINATE_LIMIT:e}, got {v:e}")));
    }
    Ok(v)
}

fn length(path: &str, v: f64) -> Result<f64, ScenarioError> {
    coordinate(path, positive(path, v)?)
}

pub(crate) fn finite(path: &str, v: f64) -> Result<f64, ScenarioError> {
    if v.is_finite() {
        Ok(v)
    } else {
        Err(ScenarioError::new(path, format!("must be a finite number, got {}", show(v))))
    }
}

pub(crate) fn positive(path: &str, v: f64) -> Result<f64, ScenarioError> {
    if finite(path, v)? > 0.0 {
        Ok(v)
    } else {
        Err(ScenarioError::new(path, format!("must be > 0, got {}", show(v))))
    }
}

fn point(path: &str, p: [f64; 2]) -> Result<Vec2, ScenarioError> {
    coordinate(&format!("{path}[0]"), p[0])?;
    coordinate(&format!("{path}[1]"), p[1])?;
    Ok(Vec2::from(p))
}

/// Build the shape of one obstacle entry, rejecting fields that do not apply to its shape.
pub fn obstacle_shape(path: &str, o: &ObstacleSpec) -> Result<Shape, ScenarioError> {
    let kind = o.shape.as_str();
    let present = [
        ("center", o.center.is_some()),
        ("radius", o.radius.is_some()),
        ("size", o.size.is_some()),
        ("angle", o.angle.is_some()),
        ("vertices", o.vertices.is_some()),
    ];
    let allowed: &[&str] = match o.shape {
        ShapeKind::Circle => &["center", "radius"],
        ShapeKind::Rectangle => &["center", "size", "angle"],
        ShapeKind::Triangle | ShapeKind::Polygon => &["vertices"],
    };
    for (field, is_set) in present {
        if is_set && !allowed.contains(&field) {
            return Err(ScenarioError::new(format!("{path}.{field}"), format!("does not apply to a {kind} (it takes {})", allowed.join(", "))));
        }
    }
    let need = |field: &str| ScenarioError::new(format!("{path}.{field}"), format!("a {kind} needs `{field}`"));
    Ok(match o.shape {
        ShapeKind::Circle => {
            let center = point(&format!("{path}.center"), o.center.ok_or_else(|| need("center"))?)?;
            let radius = length(&format!("{path}.radius"), o.radius.ok_or_else(|| need("radius"))?)?;
            Shape::Circle(Circle { center, radius })
        }
        ShapeKind::Rectangle => {
            let center = point(&format!("{path}.center"), o.center.ok_or_else(|| need("center"))?)?;
            let size = o.size.ok_or_else(|| need("size"))?;
            length(&format!("{path}.size[0]"), size[0])?;
            length(&format!("{path}.size[1]"), size[1])?;
            let angle = finite(&format!("{path}.angle"), o.angle.unwrap_or(0.0))?;
            Shape::Polygon(Box::new(Polygon::rectangle(center, size, angle)))
        }
        ShapeKind::Triangle | ShapeKind::Polygon => {
            let vpath = format!("{path}.vertices");
            let raw = o.vertices.as_ref().ok_or_else(|| need("vertices"))?;
            if o.shape == ShapeKind::Triangle && raw.len() != 3 {
                return Err(ScenarioError::new(vpath, format!("a triangle needs exactly 3 vertices, got {}", raw.len())));
            }
            let mut v = Vec::with_capacity(raw.len());
            for (i, &p) in raw.iter().enumerate() {
                v.push(point(&format!("{vpath}[{i}]"), p)?);
            }
            check_simple(&v).map_err(|d| ScenarioError::new(vpath, d.to_string()))?;
            Shape::Polygon(Box::new(Polygon::new(v)))
        }
    })
}

/// The reference point of a shape: the centre of a disc, the vertex centroid of a polygon.
pub fn reference_point(shape: &Shape) -> Vec2 {
    match shape {
        Shape::Circle(c) => c.center,
        Shape::Polygon(p) => p.vertex_centroid(),
    }
}

/// Validate one motion model and bind it to its obstacle.
pub fn obstacle_motion(path: &str, m: &MotionModelSpec, shape: &Shape, world: &World) -> Result<ObstacleMotion, ScenarioError> {
    let kind = motion_fields(path, m)?;
    let need = |field: &str| ScenarioError::new(format!("{path}.{field}"), format!("`{kind}` motion needs `{field}`"));
    let angular_velocity = coordinate(&format!("{path}.angular_velocity"), m.angular_velocity.unwrap_or(0.0))?.to_radians();
    if m.kind == MotionModelKind::Spin && m.angular_velocity.is_none() {
        return Err(need("angular_velocity"));
    }
    let pivot = reference_point(shape);
    // The range of the reference point that keeps the obstacle inside the bounds.
    let (lo_b, hi_b) = shape.aabb();
    let (ext_lo, ext_hi) = if angular_velocity != 0.0 {
        let r = pivot.distance(shape.bound_center()) + shape.bound_radius();
        (Vec2::new(r, r), Vec2::new(r, r))
    } else {
        (pivot - lo_b, hi_b - pivot)
    };
    let (lo, hi) = (world.lo + ext_lo, world.hi - ext_hi);
    let path_model = path_model(path, m, kind, pivot, lo, hi)?;
    let extent = pivot.distance(shape.bound_center()) + shape.bound_radius();
    Ok(ObstacleMotion::new(path_model, angular_velocity, pivot, extent, lo, hi))
}

/// The motion's kind name, after checking that only its own fields are set.
fn motion_fields(path: &str, m: &MotionModelSpec) -> Result<&'static str, ScenarioError> {
    let kind = match m.kind {
        MotionModelKind::Linear => "linear",
        MotionModelKind::Waypoints => "waypoints",
        MotionModelKind::Orbit => "orbit",
        MotionModelKind::Spin => "spin",
        MotionModelKind::Trajectory => "trajectory",
    };
    let present = [
        ("velocity", m.velocity.is_some()),
        ("bounce", m.bounce.is_some()),
        ("points", m.points.is_some()),
        ("speed", m.speed.is_some()),
        ("mode", m.mode.is_some()),
        ("center", m.center.is_some()),
        ("angular_speed", m.angular_speed.is_some()),
        ("samples", m.samples.is_some()),
        ("outside", m.outside.is_some()),
        ("angular_velocity", m.angular_velocity.is_some() && m.kind == MotionModelKind::Trajectory),
    ];
    let allowed: &[&str] = match m.kind {
        MotionModelKind::Linear => &["velocity", "bounce"],
        MotionModelKind::Waypoints => &["points", "speed", "mode"],
        MotionModelKind::Orbit => &["center", "angular_speed"],
        MotionModelKind::Spin => &[],
        MotionModelKind::Trajectory => &["samples", "outside"],
    };
    for (field, is_set) in present {
        if is_set && !allowed.contains(&field) {
            return Err(ScenarioError::new(format!("{path}.{field}"), format!("does not apply to `{kind}` motion")));
        }
    }
    Ok(kind)
}

/// The path of the reference point (`lo`..`hi`: where it keeps the obstacle inside the bounds).
fn path_model(path: &str, m: &MotionModelSpec, kind: &str, pivot: Vec2, lo: Vec2, hi: Vec2) -> Result<Path, ScenarioError> {
    let need = |field: &str| ScenarioError::new(format!("{path}.{field}"), format!("`{kind}` motion needs `{field}`"));
    Ok(match m.kind {
        MotionModelKind::Linear => {
            let v = m.velocity.ok_or_else(|| need("velocity"))?;
            let velocity = point(&format!("{path}.velocity"), v)?;
            if !(pivot.x >= lo.x && pivot.x <= hi.x && pivot.y >= lo.y && pivot.y <= hi.y) {
                return Err(ScenarioError::new(path, "a linearly moving obstacle must start inside the workspace (it bounces or stops at the bounds)"));
            }
            Path::Linear { velocity, bounce: m.bounce.unwrap_or(true) }
        }
        MotionModelKind::Waypoints => {
            let raw = m.points.as_ref().ok_or_else(|| need("points"))?;
            if raw.len() < 2 {
                return Err(ScenarioError::new(format!("{path}.points"), format!("waypoints need at least 2 points, got {}", raw.len())));
            }
            let mut pts = Vec::with_capacity(raw.len());
            for (k, &q) in raw.iter().enumerate() {
                pts.push(point(&format!("{path}.points[{k}]"), q)?);
            }
            if pts.windows(2).any(|w| w[0] == w[1]) {
                return Err(ScenarioError::new(format!("{path}.points"), "consecutive waypoints must differ"));
            }
            let speed = length(&format!("{path}.speed"), m.speed.ok_or_else(|| need("speed"))?)?;
            Path::waypoints(pts, speed, m.mode.unwrap_or(WaypointMode::Loop) == WaypointMode::Pingpong)
        }
        MotionModelKind::Orbit => {
            let center = point(&format!("{path}.center"), m.center.ok_or_else(|| need("center"))?)?;
            let w = coordinate(&format!("{path}.angular_speed"), m.angular_speed.ok_or_else(|| need("angular_speed"))?)?;
            Path::Orbit { center, angular_speed: w.to_radians() }
        }
        MotionModelKind::Spin => Path::Linear { velocity: Vec2::ZERO, bounce: false },
        MotionModelKind::Trajectory => trajectory(path, m.samples.as_deref().ok_or_else(|| need("samples"))?, m.outside)?,
    })
}

/// A trajectory's samples: at least one, at most [`MAX_TRAJECTORY_SAMPLES`], finite
/// coordinates, strictly increasing finite times, speeds within [`MAX_TRAJECTORY_SPEED`];
/// an error names the sample and its line.
fn trajectory(path: &str, samples: &[crate::yaml::Spanned<[f64; 3]>], outside: Option<TrajectoryOutside>) -> Result<Path, ScenarioError> {
    let spath = format!("{path}.samples");
    if samples.is_empty() {
        return Err(ScenarioError::new(spath, "a trajectory needs at least 1 sample [t, x, y]"));
    }
    if samples.len() > MAX_TRAJECTORY_SAMPLES {
        return Err(ScenarioError::new(spath, format!("has {} samples, more than the {MAX_TRAJECTORY_SAMPLES} a trajectory may have", samples.len())));
    }
    let (mut times, mut points): (Vec<f64>, Vec<Vec2>) = (Vec::with_capacity(samples.len()), Vec::with_capacity(samples.len()));
    for (k, s) in samples.iter().enumerate() {
        let here = format!("{spath}[{k}]");
        let at = |e: ScenarioError| e.at_line(s.referenced.line());
        let [t, x, y] = s.value;
        let t = coordinate(&format!("{here}[0]"), t).map_err(at)?;
        let p = Vec2::new(coordinate(&format!("{here}[1]"), x).map_err(at)?, coordinate(&format!("{here}[2]"), y).map_err(at)?);
        if let (Some(&t0), Some(&p0)) = (times.last(), points.last()) {
            if t <= t0 {
                return Err(at(ScenarioError::new(format!("{here}[0]"), format!("times must increase strictly: {} follows {}", show(t), show(t0)))));
            }
            let speed = p0.distance(p) / (t - t0);
            // Finite distance over a positive gap: never NaN (+∞ for a gap too small to divide by).
            if speed > MAX_TRAJECTORY_SPEED {
                return Err(at(ScenarioError::new(
                    here,
                    format!("moves at {} units/s from the sample before, faster than {MAX_TRAJECTORY_SPEED:e}", show(speed)),
                )));
            }
        }
        times.push(t);
        points.push(p);
    }
    Ok(Path::Trajectory { times, points, hold: outside == Some(TrajectoryOutside::Hold) })
}

/// Validate the whole scenario and build its world.
pub fn build_world(spec: &ScenarioSpec, files: &dyn FileSource, reuse: Option<Arc<DistanceMap>>) -> Result<World, ScenarioError> {
    build_world_with(spec, files, reuse, || {
        let mut obstacles = Vec::with_capacity(spec.obstacles.len());
        for (i, o) in spec.obstacles.iter().enumerate() {
            let shape = obstacle_shape(&format!("obstacles[{i}]"), &o.value).map_err(|e| e.at_line(o.referenced.line()))?;
            obstacles.push(shape);
        }
        Ok(obstacles)
    })
}

/// [`build_world`] with the obstacles' shapes from `obstacles` (validated by it; called
/// where the spec's obstacles are validated, after the workspace and before the rest).
pub(crate) fn build_world_with(
    spec: &ScenarioSpec,
    files: &dyn FileSource,
    reuse: Option<Arc<DistanceMap>>,
    obstacles: impl FnOnce() -> Result<Vec<Shape>, ScenarioError>,
) -> Result<World, ScenarioError> {
    if spec.version != 1 {
        return Err(ScenarioError::new("version", format!("unsupported version {} (this apfplan reads version 1)", spec.version)));
    }
    let map = match (&spec.map, reuse) {
        (None, _) => None,
        (Some(_), Some(m)) => Some(m),
        (Some(m), None) => Some(Arc::new(DistanceMap::new(load_grid(&m.value, m.referenced.line(), files)?))),
    };
    let (lo, hi, walls) = workspace_of(spec, map.as_deref())?;
    let mut world = World::new(lo, hi, walls, obstacles()?);
    world.map = map;
    if let Some(dt) = &spec.time_step {
        let v = positive("time_step", dt.value).map_err(|e| e.at_line(dt.referenced.line()))?;
        if v > MAX_TIME_STEP {
            return Err(ScenarioError::new("time_step", format!("must be at most {MAX_TIME_STEP:e} s, got {}", show(v))).at_line(dt.referenced.line()));
        }
        world.time_step = v;
    }
    if spec.obstacles.iter().any(|o| o.value.motion.is_some()) {
        world.motions = world_motions(spec, &world)?;
    }
    let radius = robot_radius(&spec.robot)?;
    check_endpoints(&spec.robot, &world, radius)?;
    Ok(world)
}

/// The workspace's corners and walls: written, or the map's extent.
fn workspace_of(spec: &ScenarioSpec, map: Option<&DistanceMap>) -> Result<(Vec2, Vec2, bool), ScenarioError> {
    match (&spec.workspace, map) {
        (Some(ws), _) => {
            let b = &ws.bounds;
            let line = b.referenced.line();
            let lo = point("workspace.bounds[0]", b.value[0]).map_err(|e| e.at_line(line))?;
            let hi = point("workspace.bounds[1]", b.value[1]).map_err(|e| e.at_line(line))?;
            if !(lo.x < hi.x && lo.y < hi.y) {
                return Err(
                    ScenarioError::new("workspace.bounds", "must be [[x_min, y_min], [x_max, y_max]] with x_min < x_max and y_min < y_max").at_line(line)
                );
            }
            Ok((lo, hi, ws.walls))
        }
        (None, Some(m)) => {
            let (lo, hi) = m.grid().extent();
            Ok((lo, hi, false))
        }
        (None, None) => Err(ScenarioError::new("workspace", "missing: a scenario needs `workspace` (or a `map`, whose extent is then the workspace)")),
    }
}

/// Every obstacle's motion (`None` for a static one), checked against its built shape.
fn world_motions(spec: &ScenarioSpec, world: &World) -> Result<Vec<Option<ObstacleMotion>>, ScenarioError> {
    let mut motions = Vec::with_capacity(spec.obstacles.len());
    for (i, o) in spec.obstacles.iter().enumerate() {
        let m = match &o.value.motion {
            None => None,
            Some(m) => {
                // The obstacle's line unless the error has its own (a trajectory sample's).
                let line = |e: ScenarioError| if e.line.is_some() { e } else { e.at_line(o.referenced.line()) };
                Some(obstacle_motion(&format!("obstacles[{i}].motion"), m, &world.obstacles[i], world).map_err(line)?)
            }
        };
        motions.push(m);
    }
    Ok(motions)
}

fn robot_radius(r: &RobotSpec) -> Result<f64, ScenarioError> {
    match &r.radius {
        Some(s) => {
            let v = coordinate("robot.radius", s.value).map_err(|e| e.at_line(s.referenced.line()))?;
            if v < 0.0 {
                return Err(ScenarioError::new("robot.radius", format!("must be >= 0, got {}", show(v))).at_line(s.referenced.line()));
            }
            Ok(v)
        }
        None => Ok(0.0),
    }
}

/// Start and goal inside the workspace and clear of every obstacle (moving ones in their
/// poses at t = 0: a trajectory's first sample need not be where its shape is written, and
/// it may not exist yet).
fn check_endpoints(r: &RobotSpec, world: &World, radius: f64) -> Result<(), ScenarioError> {
    let mut poses0 = Vec::new();
    world.poses_at(0.0, &mut poses0);
    for (name, s) in [("robot.start", &r.start), ("robot.goal", &r.goal)] {
        let line = s.referenced.line();
        let p = point(name, s.value).map_err(|e| e.at_line(line))?;
        if !world.contains_disc(p, radius) {
            return Err(ScenarioError::new(name, format!("({}, {}) is outside the workspace (with the robot radius {radius})", p.x, p.y)).at_line(line));
        }
        let (c, which) = world.clearance_posed(p, radius, &poses0);
        if c <= 0.0 {
            let what = match which {
                Some(i) => format!("obstacles[{i}]"),
                None => "an occupied map cell".to_string(),
            };
            return Err(ScenarioError::new(name, format!("({}, {}) is inside or touching {what}", p.x, p.y)).at_line(line));
        }
    }
    Ok(())
}
