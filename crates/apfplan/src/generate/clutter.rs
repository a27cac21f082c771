//! The `clutter` family: polygon clutter like the paper's workspace (450 × 360): 16–25
//! obstacles, each an axis-aligned rectangle, a rotated rectangle, a triangle or a concave
//! star, start near one corner and goal near the opposite one.

use super::families::{base, pt, round};
use super::Draw;
use rand::Rng;
use rand_chacha::ChaCha8Rng;
use serde_json::{json, Value};
use std::f64::consts::PI;

const W: f64 = 450.0;
const H: f64 = 360.0;
const RADIUS: f64 = 3.0;

/// Vertices of a polygon of `n` points at angles `2πk/n + phase` with the radii `radius(k)`.
fn ring(c: [f64; 2], n: usize, phase: f64, radius: impl Fn(usize) -> f64) -> Vec<[f64; 2]> {
    (0..n)
        .map(|k| {
            let a = phase + 2.0 * PI * k as f64 / n as f64;
            pt(c[0] + radius(k) * a.cos(), c[1] + radius(k) * a.sin())
        })
        .collect()
}

/// One obstacle around `c` of typical size `s`, and its kind.
fn obstacle(r: &mut ChaCha8Rng, c: [f64; 2], s: f64) -> (Value, &'static str) {
    match r.random_range(0..4) {
        0 => (json!({"shape": "rectangle", "center": c, "size": [round(s * r.random_range(0.6..2.0)), round(s * r.random_range(0.6..2.0))]}), "rectangle"),
        1 => {
            let size = [round(s * r.random_range(0.4..2.2)), round(s * r.random_range(0.4..1.0))];
            (json!({"shape": "rectangle", "center": c, "size": size, "angle": round(r.random_range(1.0..179.0))}), "rotated")
        }
        2 => {
            let phase = r.random_range(0.0..2.0 * PI);
            let radii = [s * r.random_range(0.6..1.2), s * r.random_range(0.6..1.2), s * r.random_range(0.6..1.2)];
            let jitter: Vec<f64> = (0..3).map(|_| r.random_range(-0.3..0.3)).collect();
            let v: Vec<[f64; 2]> = (0..3)
                .map(|k| {
                    let a = phase + (k as f64 + jitter[k]) * 2.0 * PI / 3.0;
                    pt(c[0] + radii[k] * a.cos(), c[1] + radii[k] * a.sin())
                })
                .collect();
            (json!({"shape": "triangle", "vertices": v}), "triangle")
        }
        _ => {
            // A star: 4-6 points, inner radius 0.35-0.6 of the outer (concave pockets).
            let points = r.random_range(4..7);
            let (outer, inner) = (s * r.random_range(0.8..1.3), r.random_range(0.35..0.6));
            let v = ring(c, 2 * points, r.random_range(0.0..PI), |k| if k % 2 == 0 { outer } else { outer * inner });
            (json!({"shape": "polygon", "vertices": v}), "star")
        }
    }
}

pub(super) fn clutter(r: &mut ChaCha8Rng) -> Draw {
    let n = r.random_range(16..26);
    let start = pt(r.random_range(15.0..45.0), r.random_range(15.0..45.0));
    let goal = pt(r.random_range(W - 45.0..W - 15.0), r.random_range(H - 45.0..H - 15.0));
    let mut obstacles = Vec::with_capacity(n);
    let mut kinds = [0u32; 4];
    while obstacles.len() < n {
        let c = pt(r.random_range(30.0..W - 30.0), r.random_range(30.0..H - 30.0));
        let s = r.random_range(12.0..30.0);
        // Keep start and goal clear with room to turn.
        if [start, goal].iter().any(|q| (q[0] - c[0]).hypot(q[1] - c[1]) < 2.6 * s + 3.0 * RADIUS) {
            continue;
        }
        let (o, kind) = obstacle(r, c, s);
        kinds[["rectangle", "rotated", "triangle", "star"].iter().position(|k| *k == kind).unwrap_or(0)] += 1;
        obstacles.push(o);
    }
    let params = json!({"obstacles": n, "rectangles": kinds[0], "rotated": kinds[1], "triangles": kinds[2], "stars": kinds[3]});
    (base(W, H, start, goal, RADIUS, obstacles), params)
}
