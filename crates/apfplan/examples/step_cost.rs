//! callgrind helper: the criterion `step_moving` step (benches/planner.rs: the field at p and the swept test of its move) N times.
//! `step_cost LAYOUT M LABEL N`: LAYOUT clustered|spread, M hexagons, LABEL static|moving|moving_spinning (docs/performance.md).
use apfplan::field::{evaluate_field_at, FieldTerms};
use apfplan::geometry::{Polygon, Shape, Vec2};
use apfplan::world::{ObstacleMotion, Path, PoseCache};
use apfplan::{Preset, World};
use std::hint::black_box;

fn ngon(c: Vec2, r: f64, n: usize) -> Shape {
    let v: Vec<Vec2> = (0..n)
        .map(|k| {
            let a = 2.0 * std::f64::consts::PI * k as f64 / n as f64;
            c + Vec2::new(a.cos(), a.sin()) * r
        })
        .collect();
    Shape::Polygon(Polygon::new(v))
}

fn main() {
    const T: f64 = 3.0;
    let a: Vec<String> = std::env::args().collect();
    let (layout, m, label, n) = (a[1].as_str(), a[2].parse::<usize>().unwrap(), a[3].as_str(), a[4].parse::<u64>().unwrap());
    let obstacles: Vec<Shape> = (0..m)
        .map(|i| {
            let (x, y) = if layout == "clustered" {
                (190.0 + (i % 10) as f64 * 4.0, 130.0 + (i / 10) as f64 * 4.0)
            } else {
                let k = (m as f64).sqrt().ceil() as usize;
                (10.0 + (i % k) as f64 * 430.0 / k as f64, 10.0 + (i / k) as f64 * 340.0 / k as f64)
            };
            ngon(Vec2::new(x, y), 1.0, 6)
        })
        .collect();
    let motion = |spin: f64| -> Vec<Option<ObstacleMotion>> {
        obstacles
            .iter()
            .map(|s| {
                Some(ObstacleMotion::new(
                    Path::Linear { velocity: Vec2::new(0.6, -0.4), bounce: true },
                    spin,
                    s.bound_center(),
                    s.bound_radius(),
                    Vec2::new(5.0, 5.0),
                    Vec2::new(445.0, 355.0),
                ))
            })
            .collect()
    };
    let mut moving = World::new(Vec2::new(0.0, 0.0), Vec2::new(450.0, 360.0), false, obstacles.clone());
    moving.motions = motion(0.0);
    let mut spinning = moving.clone();
    spinning.motions = motion(0.2);
    let still = World::new(Vec2::new(0.0, 0.0), Vec2::new(450.0, 360.0), false, moving.shapes_at(T));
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
