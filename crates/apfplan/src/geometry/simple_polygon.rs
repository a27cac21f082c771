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
    // Crossing edges first: a bow-tie is reported as self-intersecting, even when its
    // signed area happens to cancel.
    for i in 0..n {
        let (a, b) = (v[i], v[(i + 1) % n]);
        for j in (i + 2)..n {
            if i == 0 && j == n - 1 {
                continue; // adjacent through the closing vertex
            }
            if segments_intersect(a, b, v[j], v[(j + 1) % n]) {
                return Err(PolygonDefect::SelfIntersection { edge_a: i, edge_b: j });
            }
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
    // Adjacent edges may only meet at their shared vertex: they must not fold back.
    for i in 0..n {
        let (prev, shared, next) = (v[(i + n - 1) % n], v[i], v[(i + 1) % n]);
        let (u, w) = (prev - shared, next - shared);
        if u.cross(w) == 0.0 && u.dot(w) > 0.0 {
            return Err(PolygonDefect::SelfIntersection { edge_a: (i + n - 1) % n, edge_b: i });
        }
    }
    Ok(())
}
