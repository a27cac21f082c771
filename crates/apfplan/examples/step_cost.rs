//! callgrind helper: the criterion `step_moving` step (benches/planner.rs: the field at p and the swept test of its move) N times.
//! `step_cost LAYOUT M LABEL N`: LAYOUT clustered|spread, M hexagons, LABEL static|moving|moving_spinning (docs/performance.md).
use apfplan::field::{evaluate_field_at, FieldTerms};
use apfplan::geometry::Vec2;
use apfplan::world::PoseCache;
use apfplan::Preset;
use std::hint::black_box;

#[path = "../benches/common/step_scene.rs"]
mod step_scene;
use step_scene::{moving_worlds, T};

fn main() {
    let a: Vec<String> = std::env::args().collect();
    let (layout, m, label, n) = (a[1].as_str(), a[2].parse::<usize>().unwrap(), a[3].as_str(), a[4].parse::<u64>().unwrap());
    let (still, moving, spinning) = moving_worlds(layout, m);
    let params = Preset::Paper.params(still.diagonal());
    let (p, goal) = (Vec2::new(200.0, 120.0), Vec2::new(400.0, 300.0));
    let world = match label {
        "static" => &still,
        "moving" => &moving,
        _ => &spinning,
    };
    let mut poses = PoseCache::at(world, T);
    let mut hits = 0u64;
    for k in 0..n {
        let t = if k % 2 == 0 { T } else { T + 0.05 };
        let s = evaluate_field_at(&params.field, world, &mut poses, t, 0.0, goal, black_box(p), &FieldTerms::NONE);
        let f = s.force();
        let next = p + f * (params.step / f.norm());
        if world.swept_contact_during(p, next, 0.0, s.clearance, &mut poses, t, 0.05).is_some() {
            hits += 1;
        }
    }
    println!("{hits}");
}
