//! Peak memory of a map's distance field: builds the field of an `N × N` map (default 4096)
//! and prints the process's peak resident set (VmHWM, Linux) before and after.
//! `cargo run --release -p apfplan --example map_memory -- 4096`

use apfplan::geometry::Vec2;
use apfplan::map::{DistanceMap, OccupancyGrid};
use std::time::Instant;

fn hwm() -> String {
    std::fs::read_to_string("/proc/self/status")
        .ok()
        .and_then(|s| s.lines().find(|l| l.starts_with("VmHWM")).map(|l| l.split_whitespace().skip(1).collect::<Vec<_>>().join(" ")))
        .unwrap_or_else(|| "n/a".to_string())
}

fn main() {
    let n: usize = std::env::args().nth(1).and_then(|a| a.parse().ok()).unwrap_or(4096);
    let cells: Vec<bool> = (0..n * n).map(|k| (k % n).is_multiple_of(97) || (k / n).is_multiple_of(131)).collect();
    let grid = OccupancyGrid::new(n, n, 0.05, Vec2::ZERO, 0.0, cells).unwrap();
    println!("{n} x {n} grid built; peak RSS {}", hwm());
    let t = Instant::now();
    let map = DistanceMap::new(grid);
    println!(
        "distance field: {:.0} ms, {} lattice points per cell side, {:.0} MB held; peak RSS {}",
        t.elapsed().as_secs_f64() * 1e3,
        map.subdivisions(),
        map.memory_bytes() as f64 / 1e6,
        hwm()
    );
}
