//! How long the scenario reader takes on large texts, beside the derived `Deserialize` impls
//! through serde-saphyr (its oracle): N circle obstacles, and one mapping of N keys read as JSON
//! (`benchmark.params`) and skipped (`planner.smooth`, refused after it is read). Best of 3.
//! `cargo run --release -p apfplan --example yaml_read -- 200000`

use apfplan::scenario::{from_yaml_schema, from_yaml_str, ScenarioSpec};
use std::time::Instant;

fn best(text: &str, f: impl Fn(&str) -> bool) -> f64 {
    (0..3)
        .map(|_| {
            let t = Instant::now();
            std::hint::black_box(f(text));
            t.elapsed().as_secs_f64()
        })
        .fold(f64::INFINITY, f64::min)
}

fn main() {
    let n: usize = std::env::args().nth(1).and_then(|a| a.parse().ok()).unwrap_or(200_000);
    let head = "workspace: {bounds: [[0, 0], [10000, 10000]]}\nrobot: {start: [1, 1], goal: [9999, 9999], radius: 0.1}\n";
    let mut obstacles = format!("{head}obstacles:\n");
    for i in 0..n {
        let (x, y) = (5.0 + (i % 170) as f64 * 58.0, 5.0 + (i / 170) as f64 * 55.0);
        obstacles.push_str(&format!("  - {{shape: circle, center: [{x}, {y}], radius: 1}}\n"));
    }
    let mut params = format!("{head}benchmark:\n  family: f\n  seed: 1\n  index: 1\n  params:\n");
    let mut smooth = format!("{head}planner:\n  smooth:\n");
    for i in 0..n {
        params.push_str(&format!("    k{i}: 1\n"));
        smooth.push_str(&format!("    k{i}: 1\n"));
    }
    for (name, text) in [("obstacles", &obstacles), ("params keys", &params), ("smooth keys", &smooth)] {
        let ours = best(text, |t| from_yaml_schema::<ScenarioSpec>(t).is_ok());
        let derived = best(text, |t| from_yaml_str::<ScenarioSpec>(t).is_ok());
        println!("{n} {name} ({} bytes): reader {ours:.3} s, derived impls {derived:.3} s", text.len());
    }
}
