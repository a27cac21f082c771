//! Validation of simple polygons: at least three distinct vertices, non-zero area, and no two
//! non-adjacent edges that touch or cross.

use super::{segments_intersect, Vec2};

/// Why a vertex list is not a simple polygon.
#[derive(Clone, Debug, PartialEq)]
pub enum PolygonDefect {
    TooFewVertices(usize),
    RepeatedVertex(usize),
    ZeroArea,
    SelfIntersection { edge_a: usize, edge_b: usize },
}

impl core::fmt::Display for PolygonDefect {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        match self {
            PolygonDefect::TooFewVertices(n) => write!(f, "a polygon needs at least 3 vertices, got {n}"),
            PolygonDefect::RepeatedVertex(i) => write!(f, "vertex {i} repeats the vertex before it"),
            PolygonDefect::ZeroArea => write!(f, "the polygon has zero area (its vertices are collinear)"),
            PolygonDefect::SelfIntersection { edge_a, edge_b } => {
                write!(f, "the polygon is self-intersecting (edges {edge_a} and {edge_b} cross)")
            }
        }
    }
}

/// Check that `v` describes a simple polygon. O(n²) in the number of vertices.
pub fn check_simple(v: &[Vec2]) -> Result<(), PolygonDefect> {
    let n = v.len();
    if n < 3 {
        return Err(PolygonDefect::TooFewVertices(n));
    }
    for i in 0..n {
        if v[i] == v[(i + n - 1) % n] {
            return Err(PolygonDefect::RepeatedVertex(i));
        }
    }
    let mut area2 = 0.0;
    let mut scale: f64 = 0.0;
    for i in 0..n {
        area2 += v[i].cross(v[(i + 1) % n]);
        scale = scale.max(v[i].x.abs()).max(v[i].y.abs());
    }
    if area2.abs() <= 1e-12 * scale * scale.max(1.0) {
        return Err(PolygonDefect::ZeroArea);
    }
    for i in 0..n {
        let (a, b) = (v[i], v[(i + 1) % n]);
        for j in (i + 1)..n {
            // Adjacent edges share a vertex; they may only meet there.
            let adjacent = j == i + 1 || (i == 0 && j == n - 1);
            let (c, d) = (v[j], v[(j + 1) % n]);
            if adjacent {
                // Adjacent edges overlap only if they fold back onto each other.
                let (shared, p, q) = if j == i + 1 { (b, a, d) } else { (a, b, c) };
                let (u, w) = (p - shared, q - shared);
                if u.cross(w) == 0.0 && u.dot(w) > 0.0 {
                    return Err(PolygonDefect::SelfIntersection { edge_a: i, edge_b: j });
                }
            } else if segments_intersect(a, b, c, d) {
                return Err(PolygonDefect::SelfIntersection { edge_a: i, edge_b: j });
            }
        }
    }
    Ok(())
}
