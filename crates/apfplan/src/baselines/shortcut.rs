//! Greedy shortcut smoothing of a polyline under the exact swept test.

use crate::geometry::Vec2;
use crate::world::World;

/// From each kept point, jump to the farthest later point that the disc of `radius` reaches
/// in a straight collision-free line. The result is never longer than the input.
pub fn shortcut(world: &World, path: &[Vec2], radius: f64) -> Vec<Vec2> {
    if path.len() < 3 {
        return path.to_vec();
    }
    let mut out = vec![path[0]];
    let mut i = 0;
    while i + 1 < path.len() {
        let mut j = path.len() - 1;
        while j > i + 1 && world.swept_contact(path[i], path[j], radius).is_some() {
            j -= 1;
        }
        out.push(path[j]);
        i = j;
    }
    out
}
