//! Path metrics: length, clearance, smoothness; the crowd metrics among moving agents
//! ([`crowd`]).

mod crowd;
pub use crowd::{crowd_metrics, path_crowd_metrics, path_irregularity, CrowdMetrics, DEFAULT_PERSONAL_SPACE};

use crate::geometry::Vec2;
use crate::world::World;

/// Sum of segment lengths.
pub fn path_length(path: &[Vec2]) -> f64 {
    path.windows(2).fold(0.0, |acc, w| acc + w[0].distance(w[1]))
}

/// Least and mean clearance (distance minus `radius`) of the path points.
pub fn clearance_stats(path: &[Vec2], world: &World, radius: f64) -> (f64, f64) {
    if path.is_empty() {
        return (f64::INFINITY, f64::INFINITY);
    }
    let mut min = f64::INFINITY;
    let mut sum = 0.0;
    for &p in path {
        let c = world.clearance(p, radius).0;
        min = min.min(c);
        sum += c;
    }
    (min, sum / path.len() as f64)
}

/// Total absolute heading change (radians) along the path, skipping zero-length segments.
pub fn total_heading_change(path: &[Vec2]) -> f64 {
    let dirs: Vec<Vec2> = path.windows(2).map(|w| w[1] - w[0]).filter(|d| d.norm_sq() > 0.0).collect();
    dirs.windows(2).map(|w| w[0].cross(w[1]).atan2(w[0].dot(w[1])).abs()).sum()
}

/// Largest curvature along a polyline: at each interior vertex, the turning angle divided
/// by the mean length of its two segments (zero-length segments skipped).
pub fn max_curvature(path: &[Vec2]) -> f64 {
    let pts: Vec<Vec2> = {
        let mut v: Vec<Vec2> = Vec::with_capacity(path.len());
        for &p in path {
            if v.last() != Some(&p) {
                v.push(p);
            }
        }
        v
    };
    pts.windows(3)
        .map(|w| {
            let (a, b) = (w[1] - w[0], w[2] - w[1]);
            let turn = a.cross(b).atan2(a.dot(b)).abs();
            turn / (0.5 * (a.norm() + b.norm()))
        })
        .fold(0.0, f64::max)
}

/// Every path metric of the benchmark.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PathMetrics {
    pub length: f64,
    pub min_clearance: f64,
    pub mean_clearance: f64,
    /// Total absolute heading change per unit length (rad per length unit).
    pub heading_change_per_length: f64,
    pub max_curvature: f64,
}

/// The metrics of `path` in `world` (obstacles at rest) for a robot of `radius`.
pub fn path_metrics(path: &[Vec2], world: &World, radius: f64) -> PathMetrics {
    let length = path_length(path);
    let (min_clearance, mean_clearance) = clearance_stats(path, world, radius);
    let turn = total_heading_change(path);
    PathMetrics {
        length,
        min_clearance,
        mean_clearance,
        heading_change_per_length: if length > 0.0 { turn / length } else { 0.0 },
        max_curvature: max_curvature(path),
    }
}
