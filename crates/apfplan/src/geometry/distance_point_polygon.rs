//! Signed distance from a point to a simple polygon (convex or not, either winding), with
//! the nearest boundary point. One pass over the precomputed edges finds the nearest edge
//! and evaluates the crossing-number inside test, without a division in the loop.

use super::{Polygon, Vec2};

/// Signed distance from `p` to the polygon (negative inside, zero on the boundary) and the
/// nearest point of its boundary (an edge interior point or a vertex).
#[inline]
pub fn distance_point_polygon(p: Vec2, poly: &Polygon) -> (f64, Vec2) {
    let edges = poly.edges();
    let mut best_sq = f64::INFINITY;
    let mut best = 0;
    let mut inside = false;
    for (i, e) in edges.iter().enumerate() {
        let ap = p - e.a;
        let t = (ap.dot(e.ab) * e.inv_len_sq).clamp(0.0, 1.0);
        let d = ap - e.ab * t;
        let d_sq = d.norm_sq();
        if d_sq < best_sq {
            best_sq = d_sq;
            best = i;
        }
        // Crossing number: does the ray from p toward +x cross this edge? The edge straddles
        // the ray's line; the crossing is right of p when (p - a) × ab has the sign of ab.y.
        let by = e.a.y + e.ab.y;
        if (e.a.y > p.y) != (by > p.y) {
            let c = ap.cross(e.ab);
            if (c > 0.0) == (e.ab.y < 0.0) && c != 0.0 {
                inside = !inside;
            }
        }
    }
    let e = &edges[best];
    let t = ((p - e.a).dot(e.ab) * e.inv_len_sq).clamp(0.0, 1.0);
    let q = e.a + e.ab * t;
    let dist = best_sq.sqrt();
    (if inside && dist > 0.0 { -dist } else { dist }, q)
}
