//! The smoothing stage after the step loop: a reached path in a static world shortcut under
//! the exact swept test for the robot radius plus a clearance margin, then tightened — each
//! piece longer than four steps halved and every inner point pulled toward the chord of its neighbours as far as the
//! swept test allows (halving the pull until both pieces are clear), shortcut again, for a few
//! rounds — so the path contracts toward the shortest one around the same obstacles while its
//! clearance stays at least the margin; resampled at the step length. Path simplification, as
//! OMPL applies to its sampling planners' solutions.

use crate::baselines::{resample, shortcut};
use crate::geometry::{nearest_point_segment, Vec2};
use crate::metrics::path_length;
use crate::world::World;

/// Rounds of halving, pulling and shortcutting.
const ROUNDS: usize = 6;

/// The smoothed path, when it is shorter than `path` and has no more points (so no more steps
/// than were walked); keeps the first and last points.
pub fn smooth(world: &World, path: &[Vec2], radius: f64, margin: f64, step: f64) -> Option<Vec<Vec2>> {
    if world.is_dynamic() {
        return None;
    }
    let r = radius + margin;
    let mut pts = shortcut(world, path, r);
    for _ in 0..ROUNDS {
        let before = path_length(&pts);
        pts = shortcut(world, &tighten(world, &halved(&pts, 4.0 * step), r), r);
        if path_length(&pts) > before * (1.0 - 1e-6) {
            break;
        }
    }
    let fine = resample(&pts, step);
    (fine.len() <= path.len() && (path_length(&fine) < path_length(path) * (1.0 - 1e-12) || fine.len() < path.len())).then_some(fine)
}

/// Every piece longer than `longer` cut in two (room for a corner to slide).
fn halved(pts: &[Vec2], longer: f64) -> Vec<Vec2> {
    let mut out = Vec::with_capacity(2 * pts.len());
    for w in pts.windows(2) {
        out.push(w[0]);
        if w[0].distance(w[1]) > longer {
            out.push((w[0] + w[1]) * 0.5);
        }
    }
    out.extend(pts.last());
    out
}

/// One pass: each inner point moved toward the nearest point of its neighbours' chord, the
/// whole way if both new pieces are clear for radius `r`, else a half, a quarter, an eighth.
fn tighten(world: &World, pts: &[Vec2], r: f64) -> Vec<Vec2> {
    let mut out = pts.to_vec();
    for i in 1..out.len().saturating_sub(1) {
        let (a, v, b) = (out[i - 1], out[i], out[i + 1]);
        let target = nearest_point_segment(v, a, b);
        let mut t = 1.0;
        for _ in 0..4 {
            let q = v + (target - v) * t;
            if world.segment_is_clear(a, q, r) && world.segment_is_clear(q, b, r) {
                out[i] = q;
                break;
            }
            t *= 0.5;
        }
    }
    out
}
