//! Plan generated scenes of a family with some presets and print, per preset, the reached
//! share, collisions, the median and worst length over the optimum and the median and p95 plan
//! time: `cargo run --release --example plan_family -- cylinders 200 1 guided,paper-boundary`
//! (family, count, seed, presets). Single-threaded; wall-clock times.
use apfplan::generate::{generate, Family};
use apfplan::metrics::path_length;
use apfplan::shortest_path::tangent_path;
use apfplan::{plan, Preset, Status};
use std::time::Instant;

fn quantile(v: &mut [f64], q: f64) -> f64 {
    if v.is_empty() {
        return f64::NAN;
    }
    v.sort_by(f64::total_cmp);
    v[((v.len() - 1) as f64 * q).round() as usize]
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let family = Family::from_name(args.first().map_or("cylinders", |s| s.as_str())).expect("a family name");
    let count: u64 = args.get(1).map_or(20, |s| s.parse().expect("a count"));
    let seed: u64 = args.get(2).map_or(1, |s| s.parse().expect("a seed"));
    let names = args.get(3).map_or("guided", |s| s.as_str());
    let presets: Vec<Preset> = names.split(',').filter(|p| *p != "tangent").map(|p| Preset::from_name(p).expect("a preset name")).collect();
    let t = Instant::now();
    let scenes: Vec<_> = (0..count).map(|i| generate(family, seed, i).expect("generated")).collect();
    println!("{} x {count} (seed {seed}) generated in {:.2} s", family.name(), t.elapsed().as_secs_f64());
    if names.split(',').any(|p| p == "tangent") {
        // The guide's global path alone (the tangent graph).
        let (mut ratios, mut times, mut found) = (Vec::new(), Vec::new(), 0);
        for sc in &scenes {
            let t = Instant::now();
            let p = tangent_path(&sc.world, sc.start, sc.goal, sc.radius);
            times.push(t.elapsed().as_secs_f64() * 1e3);
            let opt = sc.spec.benchmark.as_ref().and_then(|b| b.optimal_length).unwrap_or(f64::NAN);
            if std::env::var_os("VERBOSE").is_some() {
                let b = sc.spec.benchmark.as_ref().unwrap();
                println!("  {} {:?} tangent {:?}", sc.spec.name.as_deref().unwrap_or("?"), b.params, p.as_ref().map(|p| path_length(&p.points) / opt));
            }
            if let Some(p) = p {
                found += 1;
                ratios.push(path_length(&p.points) / opt);
            }
        }
        let worst = ratios.iter().copied().fold(f64::NAN, f64::max);
        println!(
            "{:24} found {found}/{count} length/opt median {:.4} worst {:.4} ms median {:.3} p95 {:.3}",
            "tangent-graph",
            quantile(&mut ratios, 0.5),
            worst,
            quantile(&mut times.clone(), 0.5),
            quantile(&mut times, 0.95)
        );
    }
    for preset in presets {
        let (mut ratios, mut times, mut reached, mut collisions, mut others) = (Vec::new(), Vec::new(), 0, 0, Vec::new());
        for sc in &scenes {
            let problem = sc.problem(Some(preset), None).expect("valid planner");
            let t = Instant::now();
            let r = plan(&problem);
            times.push(t.elapsed().as_secs_f64() * 1e3);
            let opt = sc.spec.benchmark.as_ref().and_then(|b| b.optimal_length).unwrap_or(f64::NAN);
            if std::env::var_os("VERBOSE").is_some() {
                let ms = times.last().copied().unwrap_or(f64::NAN);
                println!(
                    "  {} {} {} obstacles {} steps {} {ms:.3} ms",
                    sc.spec.name.as_deref().unwrap_or("?"),
                    preset.name(),
                    r.status.as_str(),
                    sc.world.obstacles.len(),
                    r.steps
                );
            }
            match r.status {
                Status::Reached => {
                    reached += 1;
                    ratios.push(r.path_length / opt);
                }
                Status::Collision => collisions += 1,
                s => others.push(format!("{}:{}", sc.spec.name.as_deref().unwrap_or("?"), s.as_str())),
            }
        }
        let worst = ratios.iter().copied().fold(f64::NAN, f64::max);
        println!(
            "{:24} reached {reached}/{count} collisions {collisions} length/opt median {:.4} worst {:.4} plan ms median {:.3} p95 {:.3}",
            preset.name(),
            quantile(&mut ratios, 0.5),
            worst,
            quantile(&mut times.clone(), 0.5),
            quantile(&mut times, 0.95)
        );
        if !others.is_empty() {
            println!("    not reached: {}", others.iter().take(12).cloned().collect::<Vec<_>>().join(" "));
        }
    }
}
