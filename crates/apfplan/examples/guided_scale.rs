//! The tangent-graph global path (the `guided` planner's guide) in worlds of N circles at one
//! per 400 unit² (radius 1–4, the diagonal kept free as in `benchmarks/bench_scale.py`, robot
//! radius 0.5): best wall clock of R calls on three trips — 10 units along the free diagonal
//! (`short`, one candidate search), its whole length (`diagonal`) and across the clutter
//! between two points half a side apart (`across`, a search of many expansions).
//! `cargo run --release -p apfplan --example guided_scale -- 10000,1000000 5 short,across`
//! (sizes, R, and the trips: all three when left out).
//! Under callgrind, R = 2 minus R = 1 gives one call's instructions (the world built once).

use apfplan::geometry::{Circle, Shape, Vec2};
use apfplan::shortest_path::tangent_path;
use apfplan::World;

#[path = "common/best_of.rs"]
mod best_of;
use best_of::best;

#[path = "../benches/common/xorshift.rs"]
mod xorshift;

fn world(n: usize) -> (World, f64) {
    let side = (400.0 * n as f64).sqrt();
    let mut u = xorshift::uniform(12);
    let shapes = (0..n)
        .map(|_| Circle { center: Vec2::new(u() * side, u() * side), radius: 1.0 + 3.0 * u() })
        .filter(|c| {
            let (x, y, r) = (c.center.x, c.center.y, c.radius);
            (x - y).abs() / std::f64::consts::SQRT_2 > r + 1.5 && x.hypot(y) > 8.0 + r && (side - x).hypot(side - y) > 8.0 + r
        })
        .map(Shape::Circle)
        .collect();
    (World::new(Vec2::new(-5.0, -5.0), Vec2::new(side + 5.0, side + 5.0), false, shapes), side)
}

/// The clear point nearest `p` on a spiral of half-unit steps.
fn clear_near(w: &World, p: Vec2, r: f64) -> Vec2 {
    (0..10_000)
        .map(|k| p + Vec2::new((k as f64 * 0.7).cos(), (k as f64 * 0.7).sin()) * (0.05 * k as f64))
        .find(|&q| w.segment_clearance(q, q, r, &[]) > 0.1)
        .expect("a clear point")
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let sizes: Vec<usize> = args.first().map_or("100,10000,100000,1000000", String::as_str).split(',').map(|s| s.parse().expect("a size")).collect();
    let reps: usize = args.get(1).map_or(5, |s| s.parse().expect("a repetition count"));
    let only: Vec<&str> = args.get(2).map_or("short,diagonal,across", String::as_str).split(',').collect();
    let r = 0.5;
    println!("| circles | trip | best of {reps} | path length | points |\n|---|---|---|---|---|");
    for n in sizes {
        let (w, side) = world(n);
        let _ = w.spatial_index();
        let across = (clear_near(&w, Vec2::new(0.25 * side, 0.75 * side), r), clear_near(&w, Vec2::new(0.75 * side, 0.3 * side), r));
        let trips = [
            ("short", (Vec2::new(2.0, 2.0), Vec2::new(12.0, 12.0))),
            ("diagonal", (Vec2::new(2.0, 2.0), Vec2::new(side - 2.0, side - 2.0))),
            ("across", across),
        ];
        for (name, (a, b)) in trips.into_iter().filter(|(name, _)| only.contains(name)) {
            let (t, path) = best(reps, || tangent_path(&w, a, b, r));
            let (len, pts) = path.map_or((f64::NAN, 0), |p| (p.length, p.points.len()));
            println!("| {} | {name} | {:.1} µs | {len:.2} | {pts} |", w.obstacles.len(), t * 1e6);
        }
    }
}
