//! The vectorised nearest-edge kernel against the scalar loop, its reference: the same
//! nearest edge (the first one on a tie), the same squared distance and parity, bit for bit —
//! for the AVX2 build (where the CPU has it) and the baseline build, on every polygon size
//! (full chunks, a padded last chunk, fewer edges than a chunk), with ties (integer staircases
//! and integer points) and degenerate (zero-length) edges; and `distance_point_polygon`
//! against the loop over an array of `Edge`s it used before the chunks.

use apfplan::geometry::nearest_edge::{nearest_edge, nearest_edge_scalar};
use apfplan::geometry::*;
use proptest::prelude::*;

/// A random star-shaped polygon of `n` vertices around the origin; `repeat` duplicates some
/// vertices (zero-length edges).
fn star(n: usize, radii: &[f64], phase: f64, repeat: &[bool]) -> Polygon {
    let mut v = Vec::new();
    for i in 0..n {
        let a = phase + i as f64 * std::f64::consts::TAU / n as f64;
        let q = Vec2::new(radii[i % radii.len()] * a.cos(), radii[i % radii.len()] * a.sin());
        v.push(q);
        if repeat[i % repeat.len()] {
            v.push(q);
        }
    }
    Polygon::new(v)
}

/// An axis-aligned staircase of `steps` unit steps (integer vertices): many edges at exactly
/// the same distance from an integer point.
fn staircase(steps: usize) -> Polygon {
    let mut v = vec![Vec2::new(0.0, 0.0)];
    for k in 0..steps {
        v.push(Vec2::new(k as f64 + 1.0, k as f64));
        v.push(Vec2::new(k as f64 + 1.0, k as f64 + 1.0));
    }
    v.push(Vec2::new(0.0, steps as f64));
    Polygon::new(v)
}

/// The polygon query before the chunks (the scalar loop over an array of `Edge`s), verbatim:
/// an oracle kept apart from the code it checks (the core's `distance_point_edges` is that loop).
fn old_distance_point_polygon(p: Vec2, edges: &[Edge]) -> (f64, Vec2) {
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

fn same(p: Vec2, poly: &Polygon) -> Result<(), TestCaseError> {
    let v = poly.vertices();
    let n = v.len();
    // The kernel on chunks of any polygon (the world chunks only the larger ones).
    let chunks = EdgeChunk::chunks_of(v);
    let r = nearest_edge_scalar(p.x, p.y, &chunks, n);
    for k in [nearest_edge(p.x, p.y, &chunks, false), nearest_edge(p.x, p.y, &chunks, true)] {
        prop_assert_eq!(k.dist_sq.to_bits(), r.dist_sq.to_bits());
        prop_assert_eq!(k.index, r.index);
        prop_assert_eq!(k.inside, r.inside);
    }
    let old: Vec<Edge> = (0..n).map(|i| Edge::new(v[i], v[(i + 1) % n])).collect();
    let (d0, q0) = old_distance_point_polygon(p, &old);
    prop_assert_eq!(r.dist_sq.sqrt().to_bits(), d0.abs().to_bits());
    for (d, q) in [distance_point_polygon(p, poly), distance_point_polygon_scalar(p, poly)] {
        prop_assert!((d - d0).abs() <= 1e-12 * d0.abs());
        prop_assert_eq!((d.to_bits(), q.x.to_bits(), q.y.to_bits()), (d0.to_bits(), q0.x.to_bits(), q0.y.to_bits()));
    }
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(400))]

    #[test]
    fn kernel_equals_scalar_on_stars(
        n in 3usize..150,
        radii in prop::collection::vec(0.3f64..30.0, 1..16),
        phase in 0.0f64..std::f64::consts::TAU,
        repeat in prop::collection::vec(prop::bool::weighted(0.1), 1..8),
        x in -40.0f64..40.0,
        y in -40.0f64..40.0,
    ) {
        let poly = star(n, &radii, phase, &repeat);
        same(Vec2::new(x, y), &poly)?;
        // On a vertex and on an edge's midpoint: distance zero, ties between neighbours.
        let v = poly.vertices();
        same(v[n / 2], &poly)?;
        same((v[0] + v[1]) * 0.5, &poly)?;
    }

    #[test]
    fn kernel_equals_scalar_with_ties(steps in 1usize..60, x in -3i32..64, y in -3i32..64) {
        let poly = staircase(steps);
        same(Vec2::new(x as f64, y as f64), &poly)?;
        same(Vec2::new(x as f64 + 0.5, y as f64 + 0.5), &poly)?;
    }
}

#[test]
fn far_points_and_every_size() {
    for n in 3..40 {
        let radii: Vec<f64> = (0..n).map(|i| 1.0 + (i % 3) as f64).collect();
        let poly = star(n, &radii, 0.1, &[false]);
        for p in [Vec2::new(0.0, 0.0), Vec2::new(1e6, -1e6), Vec2::new(-1e11, 3.0), Vec2::new(2.0, 0.0)] {
            same(p, &poly).unwrap();
        }
    }
}
