//! A digest of every plan (path bits, steps, clearance, escapes) over the bundled scenes and
//! generated ones, every preset: `cargo run --release --example path_digest` before and after
//! a change to the step rule proves the paths unchanged bit for bit.
use apfplan::generate::{generate, Family};
use apfplan::{plan, Preset, Scenario};
use std::hash::{Hash, Hasher};

fn digest(name: &str, sc: &Scenario) {
    for preset in Preset::ALL {
        let r = plan(&sc.problem(Some(preset), None).expect("valid planner"));
        let mut h = std::collections::hash_map::DefaultHasher::new();
        for q in &r.path {
            (q.x.to_bits(), q.y.to_bits()).hash(&mut h);
        }
        (r.steps, r.min_clearance.to_bits(), r.path_length.to_bits(), r.escapes.len(), r.status.as_str()).hash(&mut h);
        for e in &r.escapes {
            (e.step, e.released_step, e.target.x.to_bits(), e.target.y.to_bits()).hash(&mut h);
        }
        if let Some(c) = r.collision {
            (c.step, c.time.to_bits()).hash(&mut h);
        }
        println!("{name} {} {} {} {:016x}", preset.name(), r.status.as_str(), r.steps, h.finish());
    }
}

fn main() {
    let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/../../python/apfplan/scenarios");
    let mut files: Vec<_> =
        std::fs::read_dir(dir).unwrap().filter_map(|e| e.ok()).map(|e| e.path()).filter(|p| p.extension().is_some_and(|x| x == "yaml")).collect();
    files.sort();
    for f in files {
        let sc = Scenario::from_text(&std::fs::read_to_string(&f).unwrap()).unwrap();
        digest(&f.file_name().unwrap().to_string_lossy(), &sc);
    }
    for family in Family::ALL {
        for index in 0..12 {
            digest(&format!("{}-{index}", family.name()), &generate(family, 7, index).unwrap());
        }
    }
}
