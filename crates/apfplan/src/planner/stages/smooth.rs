//! The smoothing stage after the step loop: a reached path in a static world shortcut under
//! the exact swept test with an extra clearance margin and resampled at the step length —
//! path simplification, as OMPL applies to its sampling planners' solutions.

use crate::baselines::{resample, shortcut};
use crate::geometry::Vec2;
use crate::world::World;

/// The smoothed path, when it has fewer points than `path`; keeps the first and last points.
pub fn smooth(world: &World, path: &[Vec2], radius: f64, margin: f64, step: f64) -> Option<Vec<Vec2>> {
    if world.is_dynamic() {
        return None;
    }
    let fine = resample(&shortcut(world, path, radius + margin), step);
    (fine.len() < path.len()).then_some(fine)
}
