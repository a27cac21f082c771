//! Plan a scenario file with every preset and print one line each:
//! `cargo run --release --example plan_file -- python/apfplan/scenarios/paper-fig3.yaml`
use apfplan::{plan, Preset, Scenario};

fn main() {
    for path in std::env::args().skip(1) {
        let text = std::fs::read_to_string(&path).expect("readable file");
        let sc = match Scenario::from_text(&text) {
            Ok(s) => s,
            Err(e) => {
                eprintln!("{path}: {e}");
                std::process::exit(2);
            }
        };
        for preset in Preset::ALL {
            let problem = sc.problem(Some(preset), None).expect("valid planner");
            let t = std::time::Instant::now();
            let r = plan(&problem);
            let dt = t.elapsed();
            let last = r.path.last().unwrap();
            println!(
                "{path:40} {:12} {:14} steps {:5} len {:8.1} clear {:7.2} esc {:2} end ({:.1},{:.1}) dist {:.2} {:?}",
                preset.name(),
                r.status.as_str(),
                r.steps,
                r.path_length,
                r.min_clearance,
                r.escapes.len(),
                last.x,
                last.y,
                r.final_goal_distance,
                dt
            );
        }
    }
}
