//! Issue 12's moving comparison in the core alone (as `benchmarks/bench_scale.py --moving N`):
//! N circles of radius 1–4 at one per 400 unit², those near the diagonal removed, all static,
//! all `linear` (0.3 units a time unit, bouncing) or all `orbit` (radius 3, 10°/s); the robot
//! runs the diagonal with `traditional`, influence 10, step 1, repulsive gain 1. Prints each
//! kind's status, steps and time per step (best of 3 plans after a first one, which pays for
//! the world's windows of moving obstacles and its poses at t = 0; the first printed too):
//! `cargo run --release -p apfplan --example moving_cost -- 10000 [static,linear,orbit]`
//! (`PLANS=N`: N plans of each world instead of 4, for a profiler); or scenario files
//! (`moving_cost a.yaml b.yaml`: the same measurement of each).

use apfplan::{plan, Scenario};
use std::fmt::Write;
use std::time::Instant;

#[path = "../benches/common/xorshift.rs"]
mod xorshift;

fn main() {
    // Scenario files instead (e.g. the worlds of bench_scale.py, written with `to_yaml`).
    let files: Vec<String> = std::env::args().skip(1).filter(|a| a.ends_with(".yaml")).collect();
    if !files.is_empty() {
        for f in &files {
            let sc = Scenario::from_text(&std::fs::read_to_string(f).expect("a readable file")).expect("a valid scenario");
            measure(f, &sc);
        }
        return;
    }
    let n: u64 = std::env::args().nth(1).map_or(10_000, |s| s.parse().expect("a count"));
    let kinds: Vec<String> =
        std::env::args().nth(2).map_or(vec!["static".into(), "linear".into(), "orbit".into()], |s| s.split(',').map(String::from).collect());
    let side = (400.0 * n as f64).sqrt();
    for kind in &kinds {
        let mut u = xorshift::uniform(12);
        let mut yaml = format!(
            "workspace: {{bounds: [[-5, -5], [{e}, {e}]]}}\nrobot: {{start: [2, 2], goal: [{g}, {g}], radius: 0.5}}\n\
             planner: {{preset: traditional, step: 1.0, max_steps: 10000000, repulsive: {{influence: 10.0, gain: 1.0}}}}\nobstacles:\n",
            e = side + 5.0,
            g = side - 2.0
        );
        for _ in 0..n {
            let (x, y, r) = (u() * side, u() * side, 1.0 + 3.0 * u());
            let a = u() * std::f64::consts::TAU;
            // Off the diagonal (distance from the line y = x more than r + 1).
            if (x - y).abs() / std::f64::consts::SQRT_2 <= r + 1.0 {
                continue;
            }
            let motion = match kind.as_str() {
                "linear" => format!(", motion: {{kind: linear, velocity: [{}, {}], bounce: true}}", 0.3 * a.cos(), 0.3 * a.sin()),
                "orbit" => format!(", motion: {{kind: orbit, center: [{}, {y}], angular_speed: 10.0}}", x + 3.0),
                _ => String::new(),
            };
            writeln!(yaml, "  - {{shape: circle, center: [{x}, {y}], radius: {r}{motion}}}").expect("a string");
        }
        let sc = Scenario::from_text(&yaml).expect("a valid scenario");
        measure(kind, &sc);
    }
}

/// Plan `sc` and print its line.
fn measure(kind: &str, sc: &Scenario) {
    {
        let problem = sc.problem(None, None).expect("valid planner");
        let (mut first, mut best) = (f64::NAN, f64::INFINITY);
        let mut last = None;
        let plans: usize = std::env::var("PLANS").ok().and_then(|s| s.parse().ok()).unwrap_or(4);
        for k in 0..plans {
            let t = Instant::now();
            let r = plan(&problem);
            let per_step = t.elapsed().as_secs_f64() / r.steps.max(1) as f64;
            if k == 0 {
                first = per_step;
            } else {
                best = best.min(per_step);
            }
            last = Some(r);
        }
        let r = last.expect("planned");
        println!(
            "{kind:8} {} circles: {} after {} steps, {:.0} ns a step (best of the 3 plans after the first; the first plan of the world: {:.0} ns)",
            sc.world.obstacles.len(),
            r.status.as_str(),
            r.steps,
            best * 1e9,
            first * 1e9
        );
    }
}
