//! Criterion benchmarks: one planner step against the number of obstacle edges, and whole
//! plans on the paper's scenes. `cargo bench -p apfplan --bench planner`

use apfplan::field::{evaluate_field, FieldTerms};
use apfplan::geometry::Vec2;
use apfplan::{plan, Preset, Scenario, World};
use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion, Throughput};
use std::hint::black_box;

#[path = "common/step_scene.rs"]
mod step_scene;
use step_scene::{moving_worlds, ngon};

/// One step as the planner does it: the field at p (all distance queries) and the swept
/// collision test of the move.
fn step(world: &World, params: &apfplan::PlannerParams, p: Vec2, goal: Vec2) -> Vec2 {
    let s = evaluate_field(&params.field, world, 0.0, goal, p, &FieldTerms::NONE);
    let f = s.force();
    let next = p + f * (params.step / f.norm());
    black_box(world.swept_contact_during(p, next, 0.0, s.clearance, &mut apfplan::world::PoseCache::default(), 0.0, 1.0));
    next
}

fn bench_step(c: &mut Criterion) {
    let mut g = c.benchmark_group("step_vs_edges");
    let goal = Vec2::new(400.0, 300.0);
    let p = Vec2::new(200.0, 150.0);
    for &n in &[1usize, 3, 10, 100, 1000, 10_000] {
        // One polygon within influence of the robot: every edge is visited every step.
        let world = World::new(Vec2::new(0.0, 0.0), Vec2::new(450.0, 360.0), false, vec![ngon(Vec2::new(235.0, 150.0), 20.0, n)]);
        let params = Preset::Paper.params(world.diagonal());
        g.throughput(Throughput::Elements(n as u64));
        g.bench_with_input(BenchmarkId::new("one_polygon", n), &n, |b, _| b.iter(|| step(&world, &params, black_box(p), goal)));
    }
    for &m in &[10usize, 100, 1000] {
        // m triangles spread over the workspace: the broad phase skips most of them.
        let obstacles = (0..m)
            .map(|i| {
                let x = 20.0 + (i % 40) as f64 * 10.5;
                let y = 20.0 + (i / 40) as f64 * 12.0 % 320.0;
                ngon(Vec2::new(x, y), 2.0, 3)
            })
            .collect();
        let world = World::new(Vec2::new(0.0, 0.0), Vec2::new(450.0, 360.0), false, obstacles);
        let params = Preset::Paper.params(world.diagonal());
        g.throughput(Throughput::Elements(3 * m as u64));
        g.bench_with_input(BenchmarkId::new("many_triangles", m), &m, |b, _| b.iter(|| step(&world, &params, black_box(Vec2::new(203.0, 157.0)), goal)));
    }
    g.finish();
}

/// The same step with the obstacles static and with every obstacle moving (linear, bouncing
/// and spinning): the cost of moving obstacles per step.
fn bench_moving(c: &mut Criterion) {
    use apfplan::field::evaluate_field_at;
    use apfplan::world::PoseCache;
    use step_scene::T;
    let mut g = c.benchmark_group("step_moving");
    // `clustered`: every hexagon within a few steps of the robot (each needs the exact swept
    // test); `spread`: hexagons over the whole workspace, a few near the robot.
    for (layout, m) in [("clustered", 10usize), ("clustered", 100), ("spread", 100), ("spread", 1000)] {
        // The static reference: the same obstacles frozen where they are at t = T.
        let (still, moving, spinning) = moving_worlds(layout, m);
        let params = Preset::Paper.params(still.diagonal());
        let (p, goal) = (Vec2::new(200.0, 120.0), Vec2::new(400.0, 300.0));
        for (label, world) in [("static", &still), ("moving", &moving), ("moving_spinning", &spinning)] {
            // As in a plan: the cache persists and the world time moves one step (0.05 s)
            // between calls (alternating T, T + 0.05 so the scene stays the same).
            let mut poses = PoseCache::at(world, T);
            let mut k = 0u64;
            g.bench_function(format!("{layout}/{label}/{m}"), |b| {
                b.iter(|| {
                    k += 1;
                    let t = if k.is_multiple_of(2) { T } else { T + 0.05 };
                    let s = evaluate_field_at(&params.field, world, &mut poses, t, 0.0, goal, black_box(p), &FieldTerms::NONE);
                    let f = s.force();
                    let next = p + f * (params.step / f.norm());
                    black_box(world.swept_contact_during(p, next, 0.0, s.clearance, &mut poses, t, 0.05))
                })
            });
        }
    }
    g.finish();
}

fn bench_plan(c: &mut Criterion) {
    let mut g = c.benchmark_group("plan");
    for (name, text) in [
        ("paper-fig2", include_str!("../../../python/apfplan/scenarios/paper-fig2.yaml")),
        ("paper-fig3", include_str!("../../../python/apfplan/scenarios/paper-fig3.yaml")),
    ] {
        let sc = Scenario::from_text(text).unwrap();
        for preset in [Preset::Traditional, Preset::Paper] {
            let problem = sc.problem(Some(preset), None).unwrap();
            g.bench_function(format!("{name}/{}", preset.name()), |b| b.iter(|| plan(black_box(&problem))));
        }
    }
    // The escapes on a trap the field cannot leave: the bundled U and a generated lattice.
    let lattice = apfplan::generate::generate(apfplan::generate::Family::Lattice, 1, 0).unwrap();
    for (name, sc) in [("u-trap", Scenario::from_text(include_str!("../../../python/apfplan/scenarios/u-trap.yaml")).unwrap()), ("lattice-1-0", lattice)] {
        for preset in [Preset::ImprovedBoundary, Preset::PaperBoundary, Preset::PaperBoundarySmooth, Preset::Guided] {
            let problem = sc.problem(Some(preset), None).unwrap();
            g.bench_function(format!("{name}/{}", preset.name()), |b| b.iter(|| plan(black_box(&problem))));
        }
    }
    g.finish();
}

criterion_group!(benches, bench_step, bench_moving, bench_plan);
criterion_main!(benches);
