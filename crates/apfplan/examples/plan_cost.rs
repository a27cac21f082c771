//! Instruction-count comparison helper (callgrind): plans one bundled scene N times.
use apfplan::planner::{plan, Preset};
use apfplan::scenario::MemoryFiles;
use apfplan::Scenario;

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let (name, preset, n) = (&args[1], Preset::from_name(&args[2]).unwrap(), args[3].parse::<usize>().unwrap());
    let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/../../python/apfplan/scenarios");
    let mut files = MemoryFiles::default();
    for f in ["office.yaml", "office.pgm", "rooms-64.map"] {
        files.0.insert(f.to_string(), std::fs::read(format!("{dir}/maps/{f}")).unwrap());
    }
    let text = if name == "rooms" {
        "version: 1\nname: rooms\nrobot: {start: [48.5, 34.5], goal: [47.5, 23.5], radius: 0.3}\nmap: {file: rooms-64.map}\n".to_string()
    } else if name == "office-map" {
        std::fs::read_to_string(format!("{dir}/maps/office-map.yaml")).unwrap()
    } else {
        std::fs::read_to_string(format!("{dir}/{name}.yaml")).unwrap()
    };
    let sc = Scenario::from_text_with(&text, &files).unwrap();
    let pb = sc.problem(Some(preset), None).unwrap();
    let mut steps = 0;
    for _ in 0..n {
        let r = plan(&pb);
        steps += r.steps;
        std::hint::black_box(&r);
    }
    println!("{name} {} {:?} steps/plan {}", preset.name(), plan(&pb).status, steps / n);
}
