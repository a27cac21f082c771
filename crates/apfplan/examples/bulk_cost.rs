//! Where the build of a scenario from arrays goes (issue 12's target: 10⁶ circles in ≤ 0.5 s):
//! N circles of radius 1–4 at one per 400 unit², none on the diagonal (as
//! `benchmarks/bench_scale.py`), timed by phase — the obstacle specs a file would give, each
//! shape validated from its spec, the shapes validated from the arrays in one pass, the world
//! and its spatial index, then the whole
//! `Scenario::from_arrays` and dropping it; best of `REPEAT` (default 3).
//! `cargo run --release -p apfplan --example bulk_cost -- 1000000`

use apfplan::geometry::Vec2;
use apfplan::scenario::{from_yaml_str, obstacle_shape, BulkObstacles, NoFiles, ScenarioSpec};
use apfplan::world::SpatialIndex;
use apfplan::{Scenario, World};
use std::hint::black_box;
use std::time::Instant;

#[path = "common/best_of.rs"]
mod best_of;
use best_of::best;

/// Uniform numbers in [0, 1) (a hash of the index, used before, put the circles on a few
/// hundred lines: y − x mod 1 took ~850 values).
#[path = "../benches/common/xorshift.rs"]
mod xorshift;

fn main() {
    let n: usize = std::env::args().nth(1).map_or(1_000_000, |s| s.parse().expect("a count"));
    let repeat: usize = std::env::var("REPEAT").ok().map_or(3, |s| s.parse().expect("a count"));
    let side = (400.0 * n as f64).sqrt();
    let mut circles = Vec::with_capacity(3 * n);
    let mut u = xorshift::uniform(12);
    for _ in 0..n {
        let (x, y, r) = (u() * side, u() * side, 1.0 + 3.0 * u());
        let corner = 8.0 + r;
        if (x - y).abs() / std::f64::consts::SQRT_2 > r + 1.5 && x.hypot(y) > corner && (side - x).hypot(side - y) > corner {
            circles.extend([x, y, r]);
        }
    }
    let m = circles.len() / 3;
    let header = format!(
        "{{\"workspace\": {{\"bounds\": [[-5, -5], [{hi}, {hi}]]}}, \"robot\": {{\"start\": [2, 2], \"goal\": [{g}, {g}], \"radius\": 0.5}}, \
         \"planner\": {{\"preset\": \"traditional\", \"step\": 1.0, \"max_steps\": 10000000, \"repulsive\": {{\"influence\": 10.0, \"gain\": 1.0}}}}}}",
        hi = side + 5.0,
        g = side - 2.0
    );
    let spec: ScenarioSpec = from_yaml_str(&header).expect("header");
    let kinds = vec![0u8; m];
    let offsets = [0u64];
    let bulk = BulkObstacles { kinds: &kinds, circles: &circles, rectangles: &[], vertices: &[], offsets: &offsets, names: &[] };
    println!("{m} circles (of {n} drawn), best of {repeat}:");

    let (t, specs) = best(repeat, || bulk.specs().expect("specs"));
    println!("  specs (one ObstacleSpec each)      {:8.3} s", t);
    let (t, shapes) =
        best(repeat, || specs.iter().enumerate().map(|(i, o)| obstacle_shape(&format!("obstacles[{i}]"), &o.value).expect("valid")).collect::<Vec<_>>());
    println!("  shapes validated from the specs    {:8.3} s", t);
    let (t, _) = best(repeat, || black_box(specs.clone()));
    println!("  (a clone of the specs              {:8.3} s)", t);
    let (t, _) = best(repeat, || black_box(bulk.shapes().expect("valid")));
    println!("  shapes validated from the arrays   {:8.3} s", t);
    let (t, _) = best(repeat, || black_box(shapes.clone()));
    println!("  (a clone of the shapes             {:8.3} s)", t);
    let world = World::new(Vec2::new(-5.0, -5.0), Vec2::new(side + 5.0, side + 5.0), false, shapes.clone());
    let (t, _) = best(repeat, || black_box(SpatialIndex::build(&world)));
    println!("  its spatial index alone            {:8.3} s", t);
    drop(world);
    let (t, _) = best(repeat, || {
        let w = World::new(Vec2::new(-5.0, -5.0), Vec2::new(side + 5.0, side + 5.0), false, shapes.clone());
        let _ = w.spatial_index();
        w
    });
    println!("  world (shapes cloned) + its index  {:8.3} s", t);
    let (t, _) = best(repeat, || drop(black_box(specs.clone())));
    println!("  clone + drop of the specs          {:8.3} s", t);
    drop(specs);
    drop(shapes);
    let mut total = f64::INFINITY;
    let mut dropped = f64::INFINITY;
    for _ in 0..repeat {
        let t = Instant::now();
        let sc = Scenario::from_arrays(spec.clone(), &bulk, &NoFiles).expect("valid");
        total = total.min(t.elapsed().as_secs_f64());
        assert_eq!(sc.world.obstacles.len(), m);
        let t = Instant::now();
        drop(sc);
        dropped = dropped.min(t.elapsed().as_secs_f64());
    }
    println!("  Scenario::from_arrays              {:8.3} s", total);
    println!("  drop of that scenario              {:8.3} s", dropped);
}
