//! Instruction-count helper (callgrind) for `Controller::update`: N cycles on the scene of
//! `benches/controller.rs` (100 sensed discs, or a 1000-beam scan of them in a walled room),
//! the robot following its own commands, restarting every 300 cycles or when a run ends
//! (`scan-turning`: the same scan from a robot whose heading changes every cycle).
//! `valgrind --tool=callgrind target/release/examples/update_cost shapes 2001` minus the run
//! with 1, divided by 2000: instructions per update.
use apfplan::geometry::Vec2;
use apfplan::planner::{ControlStatus, Controller, Input, Robot, Scan};
use apfplan::{Preset, World};

#[path = "../benches/common/controller_scene.rs"]
mod controller_scene;
use controller_scene::discs;

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let (mode, n) = (args[1].as_str(), args[2].parse::<usize>().unwrap());
    let bounds = World::new(Vec2::new(0.0, 0.0), Vec2::new(100.0, 100.0), false, Vec::new());
    let obstacles = discs();
    let room = World::new(Vec2::new(0.0, 0.0), Vec2::new(100.0, 100.0), true, obstacles.iter().map(|o| o.shape.clone()).collect());
    let (start, goal) = (Vec2::new(5.0, 50.0), Vec2::new(95.0, 50.0));
    let inc = std::f64::consts::TAU / 1000.0;
    let ranges: Vec<f64> =
        (0..1000).map(|k| -std::f64::consts::PI + k as f64 * inc).map(|a| room.ray_range(start, Vec2::new(a.cos(), a.sin()), 0.0, 200.0)).collect();
    let scan = Scan { ranges: &ranges, angle_min: -std::f64::consts::PI, angle_increment: inc, range_max: 200.0, offset: Vec2::ZERO, offset_yaw: 0.0 };
    let params = Preset::Paper.params(bounds.diagonal());
    let (mut done, mut moving) = (0, 0);
    let t0 = std::time::Instant::now();
    while done < n {
        let mut c = Controller::new(params, Robot::holonomic(0.5), goal).with_world(&bounds);
        let mut p = start;
        for k in 0..300 {
            if done == n {
                break;
            }
            let mut input = Input { position: p, heading: 0.0, velocity: Vec2::ZERO, yaw_rate: 0.0, t: k as f64, obstacles: None, scan: None };
            match mode {
                "shapes" => input.obstacles = Some(&obstacles),
                // The scan from a robot that turns every cycle (its beams' directions anew).
                "scan-turning" => (input.scan, input.heading) = (Some(&scan), k as f64 * 1e-3),
                _ => input.scan = Some(&scan),
            }
            let o = c.update(&input).unwrap();
            done += 1;
            if o.status != ControlStatus::Moving {
                break;
            }
            moving += 1;
            p = o.next;
        }
    }
    println!("{mode}: {done} updates ({moving} moving), {:?} per update", t0.elapsed() / n.max(1) as u32);
}
