//! Path metrics: length, clearance, smoothness.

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
