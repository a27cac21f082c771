//! The `cylinders` family: the BARN procedure (Perille et al. 2020). A field of 0.075 m
//! cylinders on a 0.15 m grid is grown by a cellular automaton (fill ratio and smoothing
//! iterations drawn per scene), walls of cylinders line its sides, the rows before and after
//! it are left open; a robot of radius 0.2 m starts below the field and its goal is 10 m
//! ahead. [`super::generate`] keeps a draw only when the robot can get through.

use super::families::{occupied_neighbours, round};
use super::Draw;
use rand::Rng;
use rand_chacha::ChaCha8Rng;
use serde_json::{json, Value};

/// Grid spacing and cylinder radius (m).
const CELL: f64 = 0.15;
const CYLINDER: f64 = 0.075;
/// Columns (5.1 m) and rows (11.4 m) of the workspace; the field is rows `FIELD`.
const COLS: usize = 34;
const ROWS: usize = 76;
const FIELD: std::ops::Range<usize> = 8..68;

#[allow(clippy::needless_range_loop)] // neighbour lookups index the grid
pub(super) fn cylinders(r: &mut ChaCha8Rng) -> Draw {
    let fill = r.random_range(0.15..0.35);
    let iterations = r.random_range(0..5);
    // The field: side columns are walls, the inner cells occupied with probability `fill`.
    let wall = |x: usize| x == 0 || x == COLS - 1;
    let mut grid = vec![vec![false; COLS]; ROWS];
    for row in &mut grid[FIELD] {
        for (x, cell) in row.iter_mut().enumerate() {
            *cell = wall(x) || r.random_bool(fill);
        }
    }
    // Smoothing (the cave rule): a cell lives on with at least 4 occupied neighbours and is
    // born with at least 5; the walls stay.
    for _ in 0..iterations {
        let old = grid.clone();
        for y in FIELD {
            for x in 1..COLS - 1 {
                let k = occupied_neighbours(&old, x, y);
                grid[y][x] = if old[y][x] { k >= 4 } else { k >= 5 };
            }
        }
    }
    let mut obstacles: Vec<Value> = Vec::new();
    for (y, row) in grid.iter().enumerate() {
        for (x, &cell) in row.iter().enumerate() {
            if cell {
                let c = [round((x as f64 + 0.5) * CELL), round((y as f64 + 0.5) * CELL)];
                obstacles.push(json!({"shape": "circle", "center": c, "radius": CYLINDER}));
            }
        }
    }
    let (w, h) = (COLS as f64 * CELL, ROWS as f64 * CELL);
    let x0 = round(r.random_range(1.0..w - 1.0));
    let start = [x0, 0.6];
    let goal = [round(r.random_range(1.0..w - 1.0)), 0.6 + 10.0];
    let n = obstacles.len();
    let spec = super::families::base(w, h, start, goal, 0.2, obstacles);
    (spec, json!({"fill": round(fill), "iterations": iterations, "cylinders": n}))
}
