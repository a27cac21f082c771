//! Signed distance from a point to a disc, with the nearest boundary point.

use super::{Circle, Vec2};

/// Signed distance from `p` to the disc (negative inside) and the nearest point of its
/// boundary. At the exact centre every boundary point is nearest; the one in +x is returned.
#[inline]
pub fn distance_point_circle(p: Vec2, c: &Circle) -> (f64, Vec2) {
    let d = p - c.center;
    let n = d.norm();
    let dir = if n > 0.0 { d / n } else { Vec2::new(1.0, 0.0) };
    (n - c.radius, c.center + dir * c.radius)
}
