//! Cost per polygon edge when every edge is in range (issue 12): 10 polygons × 100 edges,
//! influence 1000, 64 robot points between them. Prints nanoseconds per edge (the least of
//! 30 rounds, the measurements interleaved) for
//! - `old`: the nearest-point + gradient work through the scalar loop over an array of
//!   `Edge` structs (`geometry::distance_point_edges`, the code before the chunks of edges),
//! - `scalar`: the same through `distance_point_polygon_scalar` (the kernel's reference),
//! - `kernel`: the same through `distance_point_polygon` (the vectorised kernel),
//! - `field`: a whole `evaluate_field` (attraction, every obstacle, the sums).
//!
//! `cargo run --release -p apfplan --example edge_cost [rounds]`;
//! `benchmarks/bench_edges.py` runs it beside the C reference loop `benchmarks/edge_loop.c`.
use apfplan::field::{evaluate_field, FieldTerms};
use apfplan::geometry::{distance_point_edges, distance_point_polygon, distance_point_polygon_scalar, Edge, Polygon, Shape, Vec2};
use apfplan::{Preset, World};
use std::hint::black_box;
use std::time::Instant;

pub const POLYGONS: usize = 10;
pub const EDGES: usize = 100;

/// Polygon j: a star of 100 vertices, radius 40 + 8 sin(7i), two rows of five (the C loop
/// builds the same ones).
fn polygons() -> Vec<Vec<Vec2>> {
    (0..POLYGONS)
        .map(|j| {
            let c = Vec2::new(60.0 + 120.0 * (j % 5) as f64, 100.0 + 200.0 * (j / 5) as f64);
            (0..EDGES)
                .map(|i| {
                    let a = i as f64 * std::f64::consts::TAU / EDGES as f64;
                    let r = 40.0 + 8.0 * (7.0 * i as f64).sin();
                    c + Vec2::new(r * a.cos(), r * a.sin())
                })
                .collect()
        })
        .collect()
}

/// The robot's points, in the free band between the rows.
fn points() -> Vec<Vec2> {
    (0..64).map(|k| Vec2::new(10.0 + 580.0 * k as f64 / 64.0, 200.0 + 40.0 * (k as f64).sin())).collect()
}

/// Khatib's repulsion of every polygon at `p` through `query` (the C loop's work).
#[inline(always)]
fn repulsion<T>(p: Vec2, shapes: &[T], query: impl Fn(Vec2, &T) -> (f64, Vec2)) -> Vec2 {
    let (eta, d0) = (1.0, 1000.0);
    let mut grad = Vec2::ZERO;
    for s in shapes {
        let (d, q) = query(p, s);
        if d > 0.0 && d <= d0 {
            let dir = (p - q) / d;
            grad += dir * (-eta * (1.0 / d - 1.0 / d0) / (d * d));
        }
    }
    grad
}

fn main() {
    let rounds: usize = std::env::args().nth(1).map(|s| s.parse().expect("rounds")).unwrap_or(30);
    let verts = polygons();
    let polys: Vec<Polygon> = verts.iter().map(|v| Polygon::new(v.clone())).collect();
    let old: Vec<Vec<Edge>> = verts.iter().map(|v| (0..v.len()).map(|i| Edge::new(v[i], v[(i + 1) % v.len()])).collect()).collect();
    let world = World::new(Vec2::new(-100.0, -100.0), Vec2::new(700.0, 500.0), false, polys.iter().cloned().map(Shape::from).collect());
    let mut params = Preset::Traditional.params(world.diagonal());
    params.field.repulsive.influence = 1000.0;
    let pts = points();
    let goal = Vec2::new(650.0, 450.0);
    // The three queries agree bit for bit.
    for &p in &pts {
        for (poly, e) in polys.iter().zip(&old) {
            let a = distance_point_edges(p, e);
            for b in [distance_point_polygon_scalar(p, poly), distance_point_polygon(p, poly)] {
                assert_eq!((a.0.to_bits(), a.1.x.to_bits(), a.1.y.to_bits()), (b.0.to_bits(), b.1.x.to_bits(), b.1.y.to_bits()));
            }
        }
    }
    let reps = 20;
    let per_edge = |t: std::time::Duration| t.as_nanos() as f64 / (reps * pts.len() * POLYGONS * EDGES) as f64;
    let mut best = [f64::INFINITY; 4];
    let mut sink = Vec2::ZERO;
    for _ in 0..rounds {
        let t = Instant::now();
        for _ in 0..reps {
            for &p in &pts {
                sink += repulsion(black_box(p), &old, |p, e| distance_point_edges(p, e));
            }
        }
        best[0] = best[0].min(per_edge(t.elapsed()));
        let t = Instant::now();
        for _ in 0..reps {
            for &p in &pts {
                sink += repulsion(black_box(p), &polys, distance_point_polygon_scalar);
            }
        }
        best[1] = best[1].min(per_edge(t.elapsed()));
        let t = Instant::now();
        for _ in 0..reps {
            for &p in &pts {
                sink += repulsion(black_box(p), &polys, distance_point_polygon);
            }
        }
        best[2] = best[2].min(per_edge(t.elapsed()));
        let t = Instant::now();
        for _ in 0..reps {
            for &p in &pts {
                sink += evaluate_field(&params.field, &world, 0.5, goal, black_box(p), &FieldTerms::NONE).gradient;
            }
        }
        best[3] = best[3].min(per_edge(t.elapsed()));
    }
    black_box(sink);
    for (name, ns) in ["old", "scalar", "kernel", "field"].iter().zip(best) {
        println!("{name} {ns:.3} ns/edge");
    }
}
