//! Occupied regions → simple polygons, for running a grid world on the exact-geometry path.
//!
//! Each 4-connected region of occupied cells is traced into its boundary loop (a staircase
//! of cell edges). A region whose boundary is not one simple loop — it has holes (a room's
//! walls) or touches itself at a corner — or whose simplified loop has more than
//! `max_vertices` vertices is cut in two across the longer side of its bounding box, and the
//! halves are traced again; a single cell is a square, so this ends. Each loop is simplified
//! by Douglas–Peucker with the tolerance (every removed corner lies within the tolerance of
//! the simplified outline, so the polygons cover the occupied cells up to the tolerance);
//! when a simplified loop is not simple the tolerance is halved, down to the exact
//! staircase, which always is.

use super::OccupancyGrid;
use crate::geometry::{check_simple, distance_point_segment, Vec2};
use std::collections::HashMap;

/// Parameters of [`trace_polygons`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TraceParams {
    /// Douglas–Peucker tolerance in world units (0: the exact cell outlines).
    pub tolerance: f64,
    /// Most vertices of one polygon (at least 4).
    pub max_vertices: usize,
}

impl Default for TraceParams {
    fn default() -> Self {
        TraceParams { tolerance: 0.0, max_vertices: 256 }
    }
}

/// Simple polygons (world coordinates, counter-clockwise) covering the occupied cells.
pub fn trace_polygons(grid: &OccupancyGrid, params: TraceParams) -> Vec<Vec<Vec2>> {
    let tol = if params.tolerance.is_finite() { params.tolerance.max(0.0) / grid.resolution() } else { 0.0 };
    let max_vertices = params.max_vertices.max(4);
    let (w, h) = (grid.width(), grid.height());
    let mut out = Vec::new();
    let mut seen = vec![false; w * h];
    let cells = grid.cells();
    for start in 0..w * h {
        if cells[start] && !seen[start] {
            let comp = flood(start, w, h, |k| cells[k], &mut seen);
            trace_region(&comp, tol, max_vertices, &mut out);
        }
    }
    out.into_iter().map(|poly| poly.into_iter().map(|g| grid.to_world(g)).collect()).collect()
}

/// The 4-connected cells of `start` (indices into a `w × h` grid) among those `inside`.
fn flood(start: usize, w: usize, h: usize, inside: impl Fn(usize) -> bool, seen: &mut [bool]) -> Vec<(i64, i64)> {
    let mut stack = vec![start];
    seen[start] = true;
    let mut comp = Vec::new();
    while let Some(k) = stack.pop() {
        let (x, y) = (k % w, k / w);
        comp.push((x as i64, y as i64));
        let mut push = |nk: usize| {
            if !seen[nk] && inside(nk) {
                seen[nk] = true;
                stack.push(nk);
            }
        };
        if x > 0 {
            push(k - 1);
        }
        if x + 1 < w {
            push(k + 1);
        }
        if y > 0 {
            push(k - w);
        }
        if y + 1 < h {
            push(k + w);
        }
    }
    comp
}

/// Trace one connected region (cells in grid coordinates), splitting it where needed.
fn trace_region(cells: &[(i64, i64)], tol: f64, max_vertices: usize, out: &mut Vec<Vec<Vec2>>) {
    if let Some(poly) = simple_outline(cells, tol).filter(|p| p.len() <= max_vertices) {
        out.push(poly);
        return;
    }
    let (x0, x1) = (cells.iter().map(|c| c.0).min().unwrap_or(0), cells.iter().map(|c| c.0).max().unwrap_or(0));
    let (y0, y1) = (cells.iter().map(|c| c.1).min().unwrap_or(0), cells.iter().map(|c| c.1).max().unwrap_or(0));
    let vertical = x1 - x0 >= y1 - y0;
    let cut = if vertical { (x0 + x1 + 1) / 2 } else { (y0 + y1 + 1) / 2 };
    for side in [false, true] {
        let half: Vec<(i64, i64)> = cells.iter().copied().filter(|c| ((if vertical { c.0 } else { c.1 }) >= cut) == side).collect();
        // Connected parts of the half, on a local mask of its bounding box.
        let (bx, by) = (half.iter().map(|c| c.0).min().unwrap_or(0), half.iter().map(|c| c.1).min().unwrap_or(0));
        let bw = (half.iter().map(|c| c.0).max().unwrap_or(0) - bx + 1) as usize;
        let bh = (half.iter().map(|c| c.1).max().unwrap_or(0) - by + 1) as usize;
        let mut mask = vec![false; bw * bh];
        for &(x, y) in &half {
            mask[(y - by) as usize * bw + (x - bx) as usize] = true;
        }
        let mut seen = vec![false; bw * bh];
        for k in 0..bw * bh {
            if mask[k] && !seen[k] {
                let part: Vec<(i64, i64)> = flood(k, bw, bh, |q| mask[q], &mut seen).into_iter().map(|(x, y)| (x + bx, y + by)).collect();
                trace_region(&part, tol, max_vertices, out);
            }
        }
    }
}

/// The boundary of a connected set of cells as one simple loop (counter-clockwise, corners
/// only, simplified within `tol` cells), or `None` when the boundary is not one simple loop.
fn simple_outline(cells: &[(i64, i64)], tol: f64) -> Option<Vec<Vec2>> {
    let set: std::collections::HashSet<(i64, i64)> = cells.iter().copied().collect();
    // Directed boundary edges with the interior on the left, keyed by their start vertex.
    let mut next: HashMap<(i64, i64), (i64, i64)> = HashMap::with_capacity(cells.len() * 2);
    let mut edges = 0usize;
    for &(i, j) in cells {
        let sides = [
            ((i, j - 1), (i, j), (i + 1, j)),
            ((i + 1, j), (i + 1, j), (i + 1, j + 1)),
            ((i, j + 1), (i + 1, j + 1), (i, j + 1)),
            ((i - 1, j), (i, j + 1), (i, j)),
        ];
        for (nb, a, b) in sides {
            if !set.contains(&nb) {
                if next.insert(a, b).is_some() {
                    return None; // two boundary edges leave one vertex: the outline touches itself
                }
                edges += 1;
            }
        }
    }
    let start = *next.keys().min()?;
    let mut loop_ = vec![start];
    let mut v = next[&start];
    while v != start {
        loop_.push(v);
        v = *next.get(&v)?;
        if loop_.len() > edges {
            return None;
        }
    }
    if loop_.len() != edges {
        return None; // more than one loop: holes
    }
    // Corners only.
    let n = loop_.len();
    let corners: Vec<Vec2> = (0..n)
        .filter(|&k| {
            let (p, c, q) = (loop_[(k + n - 1) % n], loop_[k], loop_[(k + 1) % n]);
            (c.0 - p.0) * (q.1 - c.1) - (c.1 - p.1) * (q.0 - c.0) != 0
        })
        .map(|k| Vec2::new(loop_[k].0 as f64, loop_[k].1 as f64))
        .collect();
    let mut t = tol;
    while t > 1e-3 {
        let s = simplify_closed(&corners, t);
        if s.len() >= 3 && check_simple(&s).is_ok() {
            return Some(s);
        }
        t *= 0.5;
    }
    Some(corners)
}

/// Douglas–Peucker on a closed loop: split at the first vertex and the vertex farthest from it.
fn simplify_closed(v: &[Vec2], tol: f64) -> Vec<Vec2> {
    if v.len() <= 4 {
        return v.to_vec();
    }
    let far = (1..v.len()).max_by(|&a, &b| v[a].distance(v[0]).total_cmp(&v[b].distance(v[0]))).unwrap_or(1);
    let mut keep = vec![false; v.len()];
    keep[0] = true;
    keep[far] = true;
    let chain_a: Vec<usize> = (0..=far).collect();
    let chain_b: Vec<usize> = (far..v.len()).chain(std::iter::once(0)).collect();
    for chain in [chain_a, chain_b] {
        douglas_peucker(v, &chain, tol, &mut keep);
    }
    v.iter().zip(&keep).filter(|(_, &k)| k).map(|(&p, _)| p).collect()
}

fn douglas_peucker(v: &[Vec2], chain: &[usize], tol: f64, keep: &mut [bool]) {
    if chain.len() < 3 {
        return;
    }
    let (a, b) = (v[chain[0]], v[chain[chain.len() - 1]]);
    let (k, d) = chain[1..chain.len() - 1].iter().enumerate().map(|(k, &i)| (k + 1, distance_point_segment(v[i], a, b))).fold((0, -1.0), |best, x| {
        if x.1 > best.1 {
            x
        } else {
            best
        }
    });
    if d > tol {
        keep[chain[k]] = true;
        douglas_peucker(v, &chain[..=k], tol, keep);
        douglas_peucker(v, &chain[k..], tol, keep);
    }
}
