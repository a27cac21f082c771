//! Whether a segment passes through the interior of a convex polygon (Cyrus–Beck clipping).
//! Touching the boundary or sliding along an edge does not count.

use super::Vec2;

/// True when the open segment `a`–`b` enters the interior of the counter-clockwise convex
/// polygon `poly` by more than `eps` (a length).
pub fn segment_crosses_convex(a: Vec2, b: Vec2, poly: &[Vec2], eps: f64) -> bool {
    let d = b - a;
    let (mut t0, mut t1) = (0.0f64, 1.0f64);
    let n = poly.len();
    for i in 0..n {
        let (p, q) = (poly[i], poly[(i + 1) % n]);
        let e = q - p;
        let len = e.norm();
        if len == 0.0 {
            continue;
        }
        // Signed distance to the edge's line, positive inside (left of a CCW edge), shrunk by eps.
        let s0 = e.cross(a - p) / len - eps;
        let ds = e.cross(d) / len;
        if ds == 0.0 {
            if s0 <= 0.0 {
                return false; // parallel and outside
            }
            continue;
        }
        let t = -s0 / ds;
        if ds > 0.0 {
            t0 = t0.max(t);
        } else {
            t1 = t1.min(t);
        }
        if t0 >= t1 {
            return false;
        }
    }
    t0 < t1
}

/// True when `p` is inside the counter-clockwise convex polygon by more than `eps`.
pub fn point_inside_convex(p: Vec2, poly: &[Vec2], eps: f64) -> bool {
    let n = poly.len();
    (0..n).all(|i| {
        let (a, b) = (poly[i], poly[(i + 1) % n]);
        let e = b - a;
        let len = e.norm();
        len == 0.0 || e.cross(p - a) / len > eps
    })
}
