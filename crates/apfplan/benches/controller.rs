//! Criterion benchmarks of one `Controller::update` (a control cycle: the sensed model, the
//! field, stall detection, the command) with 100 sensed shape obstacles and with a 1000-beam
//! laser scan. `cargo bench -p apfplan --bench controller` (targets: ≤ 5 µs and ≤ 20 µs).
//!
//! The robot follows its own commands through a 100 × 100 workspace; a run restarts (outside
//! the timed part) when it ends or after 300 cycles, so the cycles measured are steady-state
//! ones with the model's buffers grown.

use apfplan::geometry::Vec2;
use apfplan::planner::{ControlStatus, Controller, Input, Robot, Scan};
use apfplan::{Preset, World};
use criterion::{criterion_group, criterion_main, Criterion};
use std::hint::black_box;
use std::time::{Duration, Instant};

#[path = "common/controller_scene.rs"]
mod controller_scene;
use controller_scene::discs;

const START: Vec2 = Vec2::new(5.0, 50.0);
const GOAL: Vec2 = Vec2::new(95.0, 50.0);

fn bounds() -> World {
    World::new(Vec2::new(0.0, 0.0), Vec2::new(100.0, 100.0), false, Vec::new())
}

/// Time `iters` cycles of `update` on fresh controllers driven by their own commands.
fn cycles(iters: u64, mut update: impl FnMut(&mut Controller, Vec2, f64) -> (ControlStatus, Vec2)) -> Duration {
    let params = Preset::Paper.params(bounds().diagonal());
    let (mut total, mut done) = (Duration::ZERO, 0);
    while done < iters {
        let mut c = Controller::new(params, Robot::holonomic(0.5), GOAL).with_world(&bounds());
        let mut p = START;
        let t0 = Instant::now();
        for k in 0..300 {
            if done == iters {
                break;
            }
            let (status, next) = update(&mut c, p, k as f64);
            done += 1;
            if status != ControlStatus::Moving {
                break;
            }
            p = next;
        }
        total += t0.elapsed();
    }
    total
}

fn input(p: Vec2, t: f64) -> Input<'static> {
    Input { position: p, heading: 0.0, velocity: Vec2::ZERO, yaw_rate: 0.0, t, obstacles: None, scan: None }
}

fn bench(c: &mut Criterion) {
    let obstacles = discs();
    c.bench_function("update/100 shapes", |b| {
        b.iter_custom(|iters| {
            cycles(iters, |ctl, p, t| {
                let o = ctl.update(black_box(&Input { obstacles: Some(&obstacles), ..input(p, t) })).unwrap();
                (o.status, o.next)
            })
        })
    });
    // A 1000-beam scan of a walled room with the same discs (static), taken at the start.
    let mut room = World::new(Vec2::new(0.0, 0.0), Vec2::new(100.0, 100.0), true, obstacles.iter().map(|o| o.shape.clone()).collect());
    room.walls = true;
    let inc = std::f64::consts::TAU / 1000.0;
    let ranges: Vec<f64> =
        (0..1000).map(|k| -std::f64::consts::PI + k as f64 * inc).map(|a| room.ray_range(START, Vec2::new(a.cos(), a.sin()), 0.0, 200.0)).collect();
    let scan = Scan { ranges: &ranges, angle_min: -std::f64::consts::PI, angle_increment: inc, range_max: 200.0, offset: Vec2::ZERO, offset_yaw: 0.0 };
    c.bench_function("update/1000-point scan", |b| {
        b.iter_custom(|iters| {
            cycles(iters, |ctl, p, t| {
                let o = ctl.update(black_box(&Input { scan: Some(&scan), ..input(p, t) })).unwrap();
                (o.status, o.next)
            })
        })
    });
}

criterion_group!(benches, bench);
criterion_main!(benches);
