//! The families: `random`, `gnron`, `u-trap`, `narrow-gap`, `lattice` here; `cylinders` and
//! `clutter` in their own files.

use super::Draw;
use rand::Rng;
use rand_chacha::ChaCha8Rng;
use serde_json::{json, Value};
use std::f64::consts::PI;

/// A generated scenario family.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Family {
    /// 8–16 mixed obstacles (discs, rotated rectangles, triangles, convex polygons) in a
    /// 100 × 100 workspace; start and goal free and at least 60 apart.
    Random,
    /// Goal non-reachable with obstacles nearby: the goal within the influence distance of an
    /// obstacle (its surface 0.2–0.8 d0 away), plus up to 3 other obstacles.
    Gnron,
    /// A U made of three bars between start and goal, opening toward the start (±30°),
    /// random depth, width and thickness.
    UTrap,
    /// A wall across the workspace with one gap of 1.5–4 robot diameters near the route.
    NarrowGap,
    /// Clutter of small cylinders on a lattice grown by a cellular automaton, start and goal
    /// on opposite sides (as in autonomous-navigation benchmarks).
    Lattice,
    /// The BARN procedure: 0.075 m cylinders on a 0.15 m grid grown by a cellular automaton
    /// in a 5 × 10 m field walled by cylinders, robot radius 0.2 m, goal 10 m ahead.
    Cylinders,
    /// Polygon clutter in 450 × 360: 16–25 rectangles, rotated rectangles, triangles and
    /// concave stars.
    Clutter,
}

impl Family {
    pub const ALL: [Family; 7] = [Family::Random, Family::Gnron, Family::UTrap, Family::NarrowGap, Family::Lattice, Family::Cylinders, Family::Clutter];

    pub fn name(self) -> &'static str {
        match self {
            Family::Random => "random",
            Family::Gnron => "gnron",
            Family::UTrap => "u-trap",
            Family::NarrowGap => "narrow-gap",
            Family::Lattice => "lattice",
            Family::Cylinders => "cylinders",
            Family::Clutter => "clutter",
        }
    }

    pub fn from_name(s: &str) -> Option<Family> {
        Family::ALL.into_iter().find(|f| f.name() == s)
    }

    /// One line that says what the family is.
    pub fn summary(self) -> &'static str {
        match self {
            Family::Random => "8-16 mixed obstacles (discs, rotated rectangles, triangles, convex polygons) in 100 x 100",
            Family::Gnron => "goal non-reachable with obstacles nearby: the goal within the influence distance of an obstacle",
            Family::UTrap => "a U of three bars between start and goal, opening toward the start",
            Family::NarrowGap => "a wall across the workspace with one gap of 1.5-4 robot diameters",
            Family::Lattice => "clutter of small cylinders on a lattice grown by a cellular automaton",
            Family::Cylinders => "BARN-like cylinder fields: 0.075 m cylinders on a 0.15 m cellular-automaton grid, walls, robot 0.2 m, goal 10 m ahead",
            Family::Clutter => "polygon clutter in 450 x 360: 16-25 rectangles, rotated rectangles, triangles and concave stars",
        }
    }

    pub(crate) fn draw(self, r: &mut ChaCha8Rng) -> Draw {
        match self {
            Family::Random => random(r),
            Family::Gnron => gnron(r),
            Family::UTrap => u_trap(r),
            Family::NarrowGap => narrow_gap(r),
            Family::Lattice => lattice(r),
            Family::Cylinders => super::cylinders::cylinders(r),
            Family::Clutter => super::clutter::clutter(r),
        }
    }
}

pub(super) fn base(w: f64, h: f64, start: [f64; 2], goal: [f64; 2], radius: f64, obstacles: Vec<Value>) -> Value {
    json!({
        "version": 1,
        "workspace": {"bounds": [[0.0, 0.0], [w, h]]},
        "robot": {"start": start, "goal": goal, "radius": radius},
        "obstacles": obstacles,
    })
}

pub(super) fn round(x: f64) -> f64 {
    (x * 1000.0).round() / 1000.0
}

pub(super) fn pt(x: f64, y: f64) -> [f64; 2] {
    [round(x), round(y)]
}

/// A random obstacle around `c` of typical size `s`.
pub(super) fn shape(r: &mut ChaCha8Rng, c: [f64; 2], s: f64) -> Value {
    match r.random_range(0..4) {
        0 => json!({"shape": "circle", "center": c, "radius": round(s * r.random_range(0.5..1.0))}),
        1 => json!({"shape": "rectangle", "center": c, "size": [round(s * r.random_range(0.6..2.0)), round(s * r.random_range(0.6..2.0))],
                    "angle": round(r.random_range(0.0..180.0))}),
        k => {
            // A triangle (k = 2) or a convex polygon of 5–7 vertices on an ellipse.
            let n = if k == 2 { 3 } else { r.random_range(5..8) };
            let (a, b, phase) = (s * r.random_range(0.7..1.2), s * r.random_range(0.5..1.0), r.random_range(0.0..2.0 * PI));
            let mut angles: Vec<f64> = (0..n).map(|i| (i as f64 + r.random_range(-0.3..0.3)) * 2.0 * PI / n as f64).collect();
            angles.sort_by(f64::total_cmp);
            let v: Vec<[f64; 2]> = angles
                .iter()
                .map(|&t| {
                    let (x, y) = (a * t.cos(), b * t.sin());
                    pt(c[0] + x * phase.cos() - y * phase.sin(), c[1] + x * phase.sin() + y * phase.cos())
                })
                .collect();
            json!({"shape": if k == 2 { "triangle" } else { "polygon" }, "vertices": v})
        }
    }
}

fn random(r: &mut ChaCha8Rng) -> Draw {
    let n = r.random_range(8..17);
    let obstacles: Vec<Value> = (0..n)
        .map(|_| {
            let c = pt(r.random_range(10.0..90.0), r.random_range(10.0..90.0));
            let s = r.random_range(4.0..9.0);
            shape(r, c, s)
        })
        .collect();
    let (mut s, mut g);
    loop {
        s = pt(r.random_range(3.0..97.0), r.random_range(3.0..97.0));
        g = pt(r.random_range(3.0..97.0), r.random_range(3.0..97.0));
        if (s[0] - g[0]).hypot(s[1] - g[1]) >= 60.0 {
            break;
        }
    }
    (base(100.0, 100.0, s, g, 1.0, obstacles), json!({"obstacles": n}))
}

fn gnron(r: &mut ChaCha8Rng) -> Draw {
    let (w, h) = (100.0f64, 60.0f64);
    let d0 = (w * w + h * h).sqrt() / 15.0;
    let start = pt(r.random_range(5.0..15.0), r.random_range(10.0..50.0));
    let goal = pt(r.random_range(70.0..88.0), r.random_range(12.0..48.0));
    let gap = r.random_range(0.2..0.8) * d0;
    let dir = r.random_range(0.0..2.0 * PI);
    let size = r.random_range(3.0..7.0);
    // An obstacle whose surface is `gap` from the goal: a disc, or a square facing it.
    let (u, v) = (dir.cos(), dir.sin());
    let near = if r.random_bool(0.5) {
        let c = pt(goal[0] + u * (gap + size + 1.0), goal[1] + v * (gap + size + 1.0));
        json!({"shape": "circle", "center": c, "radius": round(size)})
    } else {
        let c = pt(goal[0] + u * (gap + 1.0 + size), goal[1] + v * (gap + 1.0 + size));
        json!({"shape": "rectangle", "center": c, "size": [round(2.0 * size), round(2.0 * size)], "angle": round(dir.to_degrees())})
    };
    let mut obstacles = vec![near];
    let extra = r.random_range(0..4);
    for _ in 0..extra {
        let c = pt(r.random_range(25.0..65.0), r.random_range(8.0..52.0));
        let s = r.random_range(3.0..7.0);
        obstacles.push(shape(r, c, s));
    }
    (base(w, h, start, goal, 1.0, obstacles), json!({"gap": round(gap), "d0": round(d0), "extra": extra}))
}

fn bar(c: [f64; 2], len: f64, thick: f64, angle: f64) -> Value {
    json!({"shape": "rectangle", "center": pt(c[0], c[1]), "size": [round(len), round(thick)], "angle": round(angle.to_degrees())})
}

fn u_trap(r: &mut ChaCha8Rng) -> Draw {
    let (w, h) = (100.0, 80.0);
    let start = pt(r.random_range(6.0..16.0), r.random_range(30.0..50.0));
    let goal = pt(r.random_range(84.0..94.0), r.random_range(30.0..50.0));
    let (depth, width, thick) = (r.random_range(10.0..25.0), r.random_range(12.0..30.0), r.random_range(2.0..4.0));
    let c = [r.random_range(45.0..58.0), (start[1] + goal[1]) / 2.0 + r.random_range(-4.0..4.0)];
    // Local frame: the opening faces -x; rotate so it faces the start (±30°).
    let to_start = (start[1] - c[1]).atan2(start[0] - c[0]);
    let theta = to_start + PI + r.random_range(-30f64..30.0).to_radians();
    let (ct, st) = (theta.cos(), theta.sin());
    let at = |x: f64, y: f64| [c[0] + x * ct - y * st, c[1] + x * st + y * ct];
    let obstacles = vec![
        bar(at(depth / 2.0, 0.0), width + thick, thick, theta + PI / 2.0),
        bar(at(0.0, width / 2.0), depth + thick, thick, theta),
        bar(at(0.0, -width / 2.0), depth + thick, thick, theta),
    ];
    (
        base(w, h, start, goal, 1.0, obstacles),
        json!({"depth": round(depth), "width": round(width), "thickness": round(thick), "angle_deg": round(theta.to_degrees())}),
    )
}

fn narrow_gap(r: &mut ChaCha8Rng) -> Draw {
    let (w, h, radius) = (100.0, 60.0, 1.5);
    let start = pt(r.random_range(5.0..20.0), r.random_range(20.0..40.0));
    let goal = pt(r.random_range(80.0..95.0), r.random_range(20.0..40.0));
    let diameters = r.random_range(1.5..4.0);
    let gap = diameters * 2.0 * radius;
    let x = r.random_range(42.0..58.0);
    let thick = r.random_range(3.0..6.0);
    // The gap centre near the straight route at x.
    let t = (x - start[0]) / (goal[0] - start[0]);
    let yc = start[1] + t * (goal[1] - start[1]) + r.random_range(-3.0..3.0);
    let (lo, hi) = (yc - gap / 2.0, yc + gap / 2.0);
    // Walls run past the bounds so the gap is the only way through.
    let obstacles = vec![
        json!({"shape": "rectangle", "center": pt(x, (lo - 5.0) / 2.0), "size": [round(thick), round(lo + 5.0)]}),
        json!({"shape": "rectangle", "center": pt(x, (hi + h + 5.0) / 2.0), "size": [round(thick), round(h + 5.0 - hi)]}),
    ];
    (base(w, h, start, goal, radius, obstacles), json!({"gap": round(gap), "gap_diameters": round(diameters), "thickness": round(thick)}))
}

#[allow(clippy::needless_range_loop)] // neighbour lookups index the grid
/// Occupied cells among the 8 neighbours of cell (x, y) of a row-major grid (cells outside
/// the grid count as free): the cellular automaton of `lattice` and `cylinders`.
pub(super) fn occupied_neighbours(grid: &[Vec<bool>], x: usize, y: usize) -> usize {
    let mut k = 0;
    for ny in y.saturating_sub(1)..(y + 2).min(grid.len()) {
        for nx in x.saturating_sub(1)..(x + 2).min(grid[ny].len()) {
            if (nx, ny) != (x, y) && grid[ny][nx] {
                k += 1;
            }
        }
    }
    k
}

fn lattice(r: &mut ChaCha8Rng) -> Draw {
    let (cols, rows) = (24usize, 16usize);
    let fill = r.random_range(0.15..0.30);
    let iterations = r.random_range(1..4);
    // Obstacle field in columns 3..cols-3; a cell is occupied with probability `fill`, then
    // smoothed: occupied when at least 5 of its 8 neighbours are, freed when at most 1 is.
    let mut grid = vec![vec![false; cols]; rows];
    for (y, row) in grid.iter_mut().enumerate() {
        for (x, cell) in row.iter_mut().enumerate() {
            *cell = (3..cols - 3).contains(&x) && y < rows && r.random_bool(fill);
        }
    }
    for _ in 0..iterations {
        let old = grid.clone();
        for (y, row) in grid.iter_mut().enumerate() {
            for (x, cell) in row.iter_mut().enumerate().take(cols - 3).skip(3) {
                let k = occupied_neighbours(&old, x, y);
                if k >= 5 {
                    *cell = true;
                } else if k <= 1 && r.random_bool(0.5) {
                    *cell = false;
                }
            }
        }
    }
    let mut obstacles = Vec::new();
    for (y, row) in grid.iter().enumerate() {
        for (x, &cell) in row.iter().enumerate() {
            if cell {
                obstacles.push(json!({"shape": "circle", "center": [x as f64 + 0.5, y as f64 + 0.5], "radius": 0.4}));
            }
        }
    }
    let start = pt(1.5, r.random_range(2.0..rows as f64 - 2.0));
    let goal = pt(cols as f64 - 1.5, r.random_range(2.0..rows as f64 - 2.0));
    let n = obstacles.len();
    (base(cols as f64, rows as f64, start, goal, 0.15, obstacles), json!({"fill": round(fill), "iterations": iterations, "cylinders": n}))
}
