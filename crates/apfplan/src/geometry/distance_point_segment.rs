//! Distance from a point to a line segment, with the nearest point.

use super::Vec2;

/// Nearest point to `p` on the segment `a`–`b` (a degenerate segment is its end point).
#[inline]
pub fn nearest_point_segment(p: Vec2, a: Vec2, b: Vec2) -> Vec2 {
    let ab = b - a;
    let len_sq = ab.norm_sq();
    if len_sq == 0.0 {
        return a;
    }
    let t = ((p - a).dot(ab) / len_sq).clamp(0.0, 1.0);
    a + ab * t
}

/// Squared distance from `p` to the segment `a`–`b`.
#[inline]
pub fn distance_sq_point_segment(p: Vec2, a: Vec2, b: Vec2) -> f64 {
    (p - nearest_point_segment(p, a, b)).norm_sq()
}

/// Distance from `p` to the segment `a`–`b`.
#[inline]
pub fn distance_point_segment(p: Vec2, a: Vec2, b: Vec2) -> f64 {
    distance_sq_point_segment(p, a, b).sqrt()
}
