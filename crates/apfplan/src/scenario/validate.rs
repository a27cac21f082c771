//! Validation of a parsed scenario into the world model: every number finite, every shape
//! well formed, start and goal free and inside the workspace.

use super::schema::{ObstacleSpec, ScenarioSpec, ShapeKind};
use super::ScenarioError;
use crate::geometry::{check_simple, Circle, Polygon, Shape, Vec2};
use crate::world::World;

pub(crate) fn finite(path: &str, v: f64) -> Result<f64, ScenarioError> {
    if v.is_finite() {
        Ok(v)
    } else {
        Err(ScenarioError::new(path, format!("must be a finite number, got {v}")))
    }
}

pub(crate) fn positive(path: &str, v: f64) -> Result<f64, ScenarioError> {
    if finite(path, v)? > 0.0 {
        Ok(v)
    } else {
        Err(ScenarioError::new(path, format!("must be > 0, got {v}")))
    }
}

fn point(path: &str, p: [f64; 2]) -> Result<Vec2, ScenarioError> {
    finite(&format!("{path}[0]"), p[0])?;
    finite(&format!("{path}[1]"), p[1])?;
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
            let radius = positive(&format!("{path}.radius"), o.radius.ok_or_else(|| need("radius"))?)?;
            Shape::Circle(Circle { center, radius })
        }
        ShapeKind::Rectangle => {
            let center = point(&format!("{path}.center"), o.center.ok_or_else(|| need("center"))?)?;
            let size = o.size.ok_or_else(|| need("size"))?;
            positive(&format!("{path}.size[0]"), size[0])?;
            positive(&format!("{path}.size[1]"), size[1])?;
            let angle = finite(&format!("{path}.angle"), o.angle.unwrap_or(0.0))?;
            Shape::Polygon(Polygon::rectangle(center, size, angle))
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
            Shape::Polygon(Polygon::new(v))
        }
    })
}

/// Validate the whole scenario and build its world.
pub fn build_world(spec: &ScenarioSpec) -> Result<World, ScenarioError> {
    if spec.version != 1 {
        return Err(ScenarioError::new("version", format!("unsupported version {} (this apfplan reads version 1)", spec.version)));
    }
    let b = &spec.workspace.bounds;
    let line = b.referenced.line();
    let lo = point("workspace.bounds[0]", b.value[0]).map_err(|e| e.at_line(line))?;
    let hi = point("workspace.bounds[1]", b.value[1]).map_err(|e| e.at_line(line))?;
    if !(lo.x < hi.x && lo.y < hi.y) {
        return Err(ScenarioError::new("workspace.bounds", "must be [[x_min, y_min], [x_max, y_max]] with x_min < x_max and y_min < y_max").at_line(line));
    }
    let mut obstacles = Vec::with_capacity(spec.obstacles.len());
    for (i, o) in spec.obstacles.iter().enumerate() {
        let shape = obstacle_shape(&format!("obstacles[{i}]"), &o.value).map_err(|e| e.at_line(o.referenced.line()))?;
        obstacles.push(shape);
    }
    let world = World { lo, hi, walls: spec.workspace.walls, obstacles };
    let r = &spec.robot;
    let radius = match &r.radius {
        Some(s) => {
            let v = finite("robot.radius", s.value).map_err(|e| e.at_line(s.referenced.line()))?;
            if v < 0.0 {
                return Err(ScenarioError::new("robot.radius", format!("must be >= 0, got {v}")).at_line(s.referenced.line()));
            }
            v
        }
        None => 0.0,
    };
    for (name, s) in [("robot.start", &r.start), ("robot.goal", &r.goal)] {
        let line = s.referenced.line();
        let p = point(name, s.value).map_err(|e| e.at_line(line))?;
        if !world.contains_disc(p, radius) {
            return Err(ScenarioError::new(name, format!("({}, {}) is outside the workspace (with the robot radius {radius})", p.x, p.y)).at_line(line));
        }
        let (c, which) = world.clearance(p, radius);
        if c <= 0.0 {
            let i = which.unwrap_or(0);
            return Err(ScenarioError::new(name, format!("({}, {}) is inside or touching obstacles[{i}]", p.x, p.y)).at_line(line));
        }
    }
    Ok(world)
}
