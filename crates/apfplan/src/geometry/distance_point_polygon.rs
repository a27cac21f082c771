//! Signed distance from a point to a simple polygon (convex or not, either winding), with
//! the nearest boundary point. One pass over the precomputed edges finds the nearest edge
//! and evaluates the crossing-number inside test, without a division in the loop: the scalar
//! loop over an array of edges for small polygons, the vectorised kernel of
//! `nearest_edge.rs` over chunks of edges for the others.

use super::nearest_edge::{nearest_edge, nearest_edge_scalar, NearestEdge};
use super::{Edge, EdgeChunk, Edges, Polygon, Vec2};

/// Signed distance from `p` to the polygon (negative inside, zero on the boundary) and the
/// nearest point of its boundary (an edge interior point or a vertex).
#[inline]
pub fn distance_point_polygon(p: Vec2, poly: &Polygon) -> (f64, Vec2) {
    match poly.edges() {
        Edges::Array(edges) => distance_point_edges(p, edges),
        Edges::Chunks(chunks) => distance_point_chunks(p, poly, chunks),
    }
}

/// The kernel's side, out of line: its call (to the AVX2 build) would make every caller of
/// [`distance_point_polygon`] save registers, the discs' and small polygons' too.
#[inline(never)]
fn distance_point_chunks(p: Vec2, poly: &Polygon, chunks: &[EdgeChunk]) -> (f64, Vec2) {
    finish(p, poly, nearest_edge(p.x, p.y, chunks, false))
}

/// [`distance_point_polygon`] through the scalar loop only: the reference of the kernel (the
/// same result bit for bit).
pub fn distance_point_polygon_scalar(p: Vec2, poly: &Polygon) -> (f64, Vec2) {
    match poly.edges() {
        Edges::Array(edges) => distance_point_edges(p, edges),
        Edges::Chunks(chunks) => finish(p, poly, nearest_edge_scalar(p.x, p.y, chunks, poly.vertices().len())),
    }
}

/// The scalar loop over an array of edges (what polygons of fewer than 8 edges use; the
/// reference the edge benchmark times for every size).
#[inline(always)]
pub fn distance_point_edges(p: Vec2, edges: &[Edge]) -> (f64, Vec2) {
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
    nearest_point(p, &edges[best], best_sq, inside)
}

/// The signed distance and the nearest point on edge `r.index` of the chunks.
#[inline(always)]
fn finish(p: Vec2, poly: &Polygon, r: NearestEdge) -> (f64, Vec2) {
    nearest_point(p, &poly.edges().get(r.index), r.dist_sq, r.inside)
}

#[inline(always)]
fn nearest_point(p: Vec2, e: &Edge, best_sq: f64, inside: bool) -> (f64, Vec2) {
    let t = ((p - e.a).dot(e.ab) * e.inv_len_sq).clamp(0.0, 1.0);
    let q = e.a + e.ab * t;
    let dist = best_sq.sqrt();
    (if inside && dist > 0.0 { -dist } else { dist }, q)
}
