//! Distance from a line segment (a robot's step) to a shape: the swept collision test.

use super::{distance_point_segment, segments_intersect, Shape, Vec2};

/// Least signed distance from any point of the segment `a`–`b` to the shape: negative when
/// some point of the segment lies inside, zero when it touches or crosses the boundary.
pub fn distance_segment_shape(a: Vec2, b: Vec2, shape: &Shape) -> f64 {
    let (da, _) = shape.distance(a);
    let (db, _) = shape.distance(b);
    let end = da.min(db);
    if end <= 0.0 {
        return end;
    }
    match shape {
        Shape::Circle(c) => distance_point_segment(c.center, a, b) - c.radius,
        Shape::Polygon(poly) => {
            let v = poly.vertices();
            let mut best = end;
            let mut prev = v[v.len() - 1];
            for &cur in v {
                if segments_intersect(a, b, prev, cur) {
                    return 0.0;
                }
                best = best.min(distance_point_segment(cur, a, b));
                prev = cur;
            }
            best
        }
    }
}

/// Whether the segment `a`–`b` comes within `r ≥ 0` of the shape — exactly
/// `distance_segment_shape(a, b, shape) <= r` — with the cheap tests first: the bounding
/// circle (shapes out of reach by more than a slack far above rounding are out), and a circle
/// by its centre's distance alone when that proves it (the exact distance equals it, or an
/// end lies inside).
#[inline]
pub fn segment_within_shape(a: Vec2, b: Vec2, shape: &Shape, r: f64) -> bool {
    let (c, rad) = (shape.bound_center(), shape.bound_radius());
    let reach = distance_point_segment(c, a, b) - rad;
    if reach - r > 1e-9 * (1.0 + c.x.abs().max(c.y.abs()) + rad + r) {
        return false;
    }
    match shape {
        Shape::Circle(_) if reach <= r => true,
        _ => distance_segment_shape(a, b, shape) <= r,
    }
}
