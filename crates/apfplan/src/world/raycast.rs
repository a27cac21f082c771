//! Ray casting: the range a 2-D laser beam measures in a world (the simulated scans of
//! `apfplan simulate --sense scan` and of the controller's tests). Exact against circles and
//! polygon edges; the map by sphere tracing on its exact distance (within [`MAP_EPSILON`] of
//! a cell, at most [`MAP_MARCHES`] marches); the workspace bounds only when they are walls.

use super::World;
use crate::geometry::{Shape, Vec2};

/// Sphere tracing on the map stops this close to an occupied cell (world units).
pub const MAP_EPSILON: f64 = 1e-6;
/// Most sphere-tracing steps per beam on the map.
pub const MAP_MARCHES: usize = 512;

/// Distance along the unit ray `o + s·d` (s ≥ 0) to the boundary of `shape`, if it is hit.
pub fn ray_shape(o: Vec2, d: Vec2, shape: &Shape) -> Option<f64> {
    match shape {
        Shape::Circle(c) => {
            let w = o - c.center;
            let (b, cc) = (w.dot(d), w.norm_sq() - c.radius * c.radius);
            if cc <= 0.0 {
                return Some(0.0);
            }
            let disc = b * b - cc;
            (disc >= 0.0 && -b - disc.sqrt() >= 0.0).then(|| -b - disc.sqrt())
        }
        Shape::Polygon(p) => {
            let v = p.vertices();
            let mut best: Option<f64> = None;
            for i in 0..v.len() {
                let (a, b) = (v[i], v[(i + 1) % v.len()]);
                let e = b - a;
                let denom = d.cross(e);
                if denom == 0.0 {
                    continue;
                }
                let ao = a - o;
                let (s, u) = (ao.cross(e) / denom, ao.cross(d) / denom);
                if s >= 0.0 && (0.0..=1.0).contains(&u) {
                    best = Some(best.map_or(s, |x: f64| x.min(s)));
                }
            }
            best
        }
    }
}

impl World {
    /// The range a beam from `o` along the unit direction `d` measures against the obstacles
    /// in their poses at `t` (and the map, and the bounds when they are walls), or `range_max`
    /// when nothing is nearer.
    pub fn ray_range(&self, o: Vec2, d: Vec2, t: f64, range_max: f64) -> f64 {
        let mut best = range_max;
        for (i, shape) in self.obstacles.iter().enumerate() {
            let s = match self.motion(i) {
                None => ray_shape(o, d, shape),
                Some(m) => {
                    let pose = m.pose(t);
                    let (lo, ld) = (pose.to_local(o), pose.to_local(o + d) - pose.to_local(o));
                    ray_shape(lo, ld, shape)
                }
            };
            if let Some(s) = s {
                best = best.min(s);
            }
        }
        if self.walls {
            for (s, n) in [((self.lo.x - o.x) / d.x, d.x), ((self.hi.x - o.x) / d.x, -d.x), ((self.lo.y - o.y) / d.y, d.y), ((self.hi.y - o.y) / d.y, -d.y)] {
                if s >= 0.0 && n < 0.0 {
                    best = best.min(s);
                }
            }
        }
        if let Some(map) = &self.map {
            let mut s = 0.0;
            for _ in 0..MAP_MARCHES {
                if s >= best {
                    break;
                }
                let dist = map.exact_distance(o + d * s);
                if dist <= MAP_EPSILON {
                    best = s;
                    break;
                }
                s += dist;
            }
        }
        best
    }
}
