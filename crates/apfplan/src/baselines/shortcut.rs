//! Greedy shortcut smoothing of a polyline under the exact swept test.

use crate::geometry::Vec2;
use crate::world::World;

/// From each kept point, jump to a far later point that the disc of `radius` reaches in a
/// straight collision-free line (obstacles at rest): the end point if visible, else the
/// farthest visible point found by galloping then bisecting the index (O(n log n) swept
/// tests; visibility along a path is not monotone, so this is greedy, not optimal). The result
/// is never longer than the input and keeps its first and last points.
pub fn shortcut(world: &World, path: &[Vec2], radius: f64) -> Vec<Vec2> {
    if path.len() < 3 {
        return path.to_vec();
    }
    // Only whether the line is clear (no first-contact time is needed).
    let visible = |a: Vec2, b: Vec2| world.segment_is_clear(a, b, radius);
    let last = path.len() - 1;
    let mut out = vec![path[0]];
    let mut i = 0;
    while i < last {
        let j = if visible(path[i], path[last]) {
            last
        } else {
            // Gallop: i+1 is always reachable (it is the path's own step).
            let (mut ok, mut gap) = (i + 1, 2);
            let mut bad = last;
            while i + gap < last {
                if visible(path[i], path[i + gap]) {
                    ok = i + gap;
                    gap *= 2;
                } else {
                    bad = i + gap;
                    break;
                }
            }
            while bad - ok > 1 {
                let mid = ok + (bad - ok) / 2;
                if visible(path[i], path[mid]) {
                    ok = mid;
                } else {
                    bad = mid;
                }
            }
            ok
        };
        out.push(path[j]);
        i = j;
    }
    out
}

/// Points along the polyline at most `step` apart (each segment cut into equal pieces); the
/// polyline's own points are kept exactly.
pub fn resample(path: &[Vec2], step: f64) -> Vec<Vec2> {
    let mut out = Vec::with_capacity(path.len());
    if let Some(&first) = path.first() {
        out.push(first);
    }
    for w in path.windows(2) {
        let n = ((w[0].distance(w[1]) / step).ceil() as usize).max(1);
        for k in 1..n {
            out.push(w[0] + (w[1] - w[0]) * (k as f64 / n as f64));
        }
        out.push(w[1]);
    }
    out
}
