//! Ear-clipping triangulation of a simple polygon (either winding), O(n²): splits a
//! non-convex obstacle into convex parts for the visibility graph.

use super::Vec2;

fn inside_triangle(p: Vec2, a: Vec2, b: Vec2, c: Vec2) -> bool {
    let (d1, d2, d3) = ((b - a).cross(p - a), (c - b).cross(p - b), (a - c).cross(p - c));
    d1 >= 0.0 && d2 >= 0.0 && d3 >= 0.0
}

/// Triangles (counter-clockwise) whose union is the polygon `v`.
pub fn triangulate(v: &[Vec2]) -> Vec<[Vec2; 3]> {
    let mut idx: Vec<usize> = (0..v.len()).collect();
    let area: f64 = (0..v.len()).map(|i| v[i].cross(v[(i + 1) % v.len()])).sum();
    if area < 0.0 {
        idx.reverse();
    }
    let mut out = Vec::with_capacity(v.len().saturating_sub(2));
    let mut guard = 0;
    while idx.len() > 3 && guard < 10 * v.len() * v.len() {
        guard += 1;
        let n = idx.len();
        let mut clipped = false;
        for i in 0..n {
            let (ia, ib, ic) = (idx[(i + n - 1) % n], idx[i], idx[(i + 1) % n]);
            let (a, b, c) = (v[ia], v[ib], v[ic]);
            if (b - a).cross(c - b) <= 0.0 {
                continue; // reflex or flat: not an ear
            }
            let blocked = idx.iter().any(|&j| j != ia && j != ib && j != ic && inside_triangle(v[j], a, b, c));
            if !blocked {
                out.push([a, b, c]);
                idx.remove(i);
                clipped = true;
                break;
            }
        }
        if !clipped {
            break; // numerically degenerate remainder
        }
    }
    if idx.len() == 3 {
        out.push([v[idx[0]], v[idx[1]], v[idx[2]]]);
    }
    out
}
