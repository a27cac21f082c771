//! The `guided` plan on chosen scenes of a generated family, for callgrind or per-scene
//! timing: `cargo run --release --example tangent_cost -- cylinders 1 3 0-199` (family, seed,
//! repetitions, scene indices `a-b` or `i,j,k`). Prints each scene's obstacles and best time;
//! under callgrind, `--collect-atstart=no --toggle-collect='*tangent_cost*planned*'` counts the
//! plans alone (not the generation).
use apfplan::generate::{generate, Family};
use apfplan::{plan, Preset, Scenario};
use std::time::Instant;

#[inline(never)]
fn planned(sc: &Scenario, reps: usize) -> f64 {
    let problem = sc.problem(Some(Preset::from_name("guided").expect("guided")), None).expect("valid planner");
    let mut best = f64::INFINITY;
    for _ in 0..reps {
        let t = Instant::now();
        std::hint::black_box(plan(&problem));
        best = best.min(t.elapsed().as_secs_f64() * 1e3);
    }
    best
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let family = Family::from_name(&args[0]).expect("a family name");
    let seed: u64 = args[1].parse().expect("a seed");
    let reps: usize = args[2].parse().expect("a repetition count");
    let indices: Vec<u64> = match args[3].split_once('-') {
        Some((a, b)) => (a.parse().expect("an index")..=b.parse().expect("an index")).collect(),
        None => args[3].split(',').map(|i| i.parse().expect("an index")).collect(),
    };
    let mut times = Vec::new();
    for i in indices {
        let sc = generate(family, seed, i).expect("generated");
        let ms = planned(&sc, reps);
        println!("{i} obstacles {} guided best ms {ms:.3}", sc.world.obstacles.len());
        times.push(ms);
    }
    times.sort_by(f64::total_cmp);
    let q = |f: f64| times[((times.len() - 1) as f64 * f).round() as usize];
    println!("best-of-{reps} median {:.3} p95 {:.3}", q(0.5), q(0.95));
}
