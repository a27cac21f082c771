//! Signed distance from a point to a simple polygon (convex or not, either winding), with
//! the nearest boundary point. One pass over the edges computes both the nearest point and
//! the crossing-number inside test.

use super::{Polygon, Vec2};

/// Signed distance from `p` to the polygon (negative inside, zero on the boundary) and the
/// nearest point of its boundary (an edge interior point or a vertex).
#[inline]
pub fn distance_point_polygon(p: Vec2, poly: &Polygon) -> (f64, Vec2) {
    let v = poly.vertices();
    let n = v.len();
    let mut best_sq = f64::INFINITY;
    let mut best_a = v[0];
    let mut best_ab = Vec2::ZERO;
    let mut best_t = 0.0;
    let mut inside = false;
    let mut a = v[n - 1];
    for &b in v {
        // Nearest point on edge a-b, kept as (a, b - a, t) to avoid work in the loop.
        let ab = b - a;
        let ap = p - a;
        let len_sq = ab.norm_sq();
        let t = if len_sq > 0.0 { (ap.dot(ab) / len_sq).clamp(0.0, 1.0) } else { 0.0 };
        let d = ap - ab * t;
        let d_sq = d.norm_sq();
        if d_sq < best_sq {
            best_sq = d_sq;
            best_a = a;
            best_ab = ab;
            best_t = t;
        }
        // Crossing number: does a horizontal ray from p to +x cross edge a-b?
        if (a.y > p.y) != (b.y > p.y) {
            let x_cross = a.x + (p.y - a.y) / (b.y - a.y) * ab.x;
            if p.x < x_cross {
                inside = !inside;
            }
        }
        a = b;
    }
    let dist = best_sq.sqrt();
    let q = best_a + best_ab * best_t;
    (if inside && dist > 0.0 { -dist } else { dist }, q)
}
