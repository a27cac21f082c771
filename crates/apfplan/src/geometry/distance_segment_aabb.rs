//! Distance from a line segment to an axis-aligned box: the swept test of one step against
//! one occupied grid cell.

use super::{distance_point_segment, Vec2};

/// Distance from `p` to the closed box `[lo, hi]` (0 inside).
#[inline]
pub fn distance_point_aabb(p: Vec2, lo: Vec2, hi: Vec2) -> f64 {
    let dx = (lo.x - p.x).max(p.x - hi.x).max(0.0);
    let dy = (lo.y - p.y).max(p.y - hi.y).max(0.0);
    dx.hypot(dy)
}

/// Least distance from any point of the segment `a`–`b` to the closed box `[lo, hi]`: 0 when
/// the segment meets the box (Liang–Barsky clipping), otherwise the least of the endpoint–box
/// and corner–segment distances (for disjoint convex sets one of the two closest points is a
/// vertex of one of them).
pub fn distance_segment_aabb(a: Vec2, b: Vec2, lo: Vec2, hi: Vec2) -> f64 {
    let d = b - a;
    let (mut t0, mut t1) = (0.0f64, 1.0f64);
    let mut meets = true;
    for (p, dp, l, h) in [(a.x, d.x, lo.x, hi.x), (a.y, d.y, lo.y, hi.y)] {
        if dp == 0.0 {
            if p < l || p > h {
                meets = false;
                break;
            }
        } else {
            let (mut e, mut x) = ((l - p) / dp, (h - p) / dp);
            if e > x {
                core::mem::swap(&mut e, &mut x);
            }
            t0 = t0.max(e);
            t1 = t1.min(x);
            if t0 > t1 {
                meets = false;
                break;
            }
        }
    }
    if meets {
        return 0.0;
    }
    let mut best = distance_point_aabb(a, lo, hi).min(distance_point_aabb(b, lo, hi));
    for c in [lo, Vec2::new(hi.x, lo.y), hi, Vec2::new(lo.x, hi.y)] {
        best = best.min(distance_point_segment(c, a, b));
    }
    best
}
