//! The core's uniform grid (`SpatialIndex`) against an R*-tree (georust `rstar`, a
//! dev-dependency only) on worlds of N circles, uniform (one circle of radius 1–4 per
//! 400 unit², as `benchmarks/bench_scale.py`) and clustered (Gaussian blobs of about 500
//! circles, σ = 40, in the same square: dense blobs, empty space between), same seeds for both:
//! (a) build time (`SpatialIndex::build`, what `World::spatial_index()` runs, vs
//! `RTree::bulk_load` of the circles), (b) the field's box query (half-size influence +
//! radius = 10.5) around points along a path (the diagonal, step 1) and at uniformly random
//! points: candidates per query and time per query (`box_candidates` vs
//! `locate_in_envelope_intersecting`, the latter also sorted into index order, which the
//! field's sums need), (c) the nearest obstacle (`expand` with the exact distance as its
//! cutoff vs `nearest_neighbor` with the exact point distance), (d) heap bytes (counting
//! allocator; `heap_bytes()` for the grid). Every answer is checked: each obstacle whose box
//! meets a query box is a candidate of both (the grid may return more), and both nearest
//! distances are equal.
//!
//! `cargo run --release -p apfplan --example index_compare -- 1000,10000,100000,1000000`
//! Instruction counts: run it for one size, `LAYOUT=uniform|clustered` and
//! `POINTS=path|random`, with `QUERIES=2000 REPEAT=1`, under callgrind with
//! `--toggle-collect='*index_compare*phase_*'`; each `phase_*` function's inclusive count
//! (`callgrind_annotate --inclusive=yes`) is one build or `QUERIES` queries
//! (`benchmarks/index_compare_callgrind.sh`, docs/performance.md).

use apfplan::geometry::{Circle, Shape, Vec2};
use apfplan::world::{Candidates, SpatialIndex};
use apfplan::World;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use rstar::{PointDistance, RTree, RTreeObject, AABB};
use std::hint::black_box;

#[path = "common/best_of.rs"]
mod best_of;
use best_of::best;

#[path = "common/counting_alloc.rs"]
mod counting_alloc;
use counting_alloc::live;

/// Half-size of the field's box query: influence 10 + robot radius 0.5.
const REACH: f64 = 10.5;

/// One circle in the R-tree: its geometry (the envelope is its box, as `Shape::aabb`) and its
/// index in the world.
#[derive(Clone, Copy, Debug)]
struct Disc {
    c: [f64; 2],
    r: f64,
    i: u32,
}

impl RTreeObject for Disc {
    type Envelope = AABB<[f64; 2]>;
    #[inline]
    fn envelope(&self) -> Self::Envelope {
        AABB::from_corners([self.c[0] - self.r, self.c[1] - self.r], [self.c[0] + self.r, self.c[1] + self.r])
    }
}

/// The exact distance from `p` to a circle's boundary (negative inside), one formula for both.
#[inline]
fn circle_distance(p: Vec2, c: Vec2, r: f64) -> f64 {
    p.distance(c) - r
}

impl PointDistance for Disc {
    /// Squared distance to the disc (0 inside), as rstar's contract asks.
    #[inline]
    fn distance_2(&self, p: &[f64; 2]) -> f64 {
        let d = circle_distance(Vec2::new(p[0], p[1]), Vec2::new(self.c[0], self.c[1]), self.r).max(0.0);
        d * d
    }
}

/// N circles in a square of 400·N unit², uniform or in Gaussian blobs; seeded.
fn circles(n: usize, clustered: bool, seed: u64) -> (f64, Vec<Shape>) {
    let side = (400.0 * n as f64).sqrt();
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let blobs: Vec<Vec2> = (0..n.div_ceil(500)).map(|_| Vec2::new(rng.random_range(0.0..side), rng.random_range(0.0..side))).collect();
    let gauss = |rng: &mut ChaCha8Rng| {
        // Box–Muller.
        let (u, v): (f64, f64) = (rng.random_range(f64::EPSILON..1.0), rng.random_range(0.0..std::f64::consts::TAU));
        let m = (-2.0 * u.ln()).sqrt();
        Vec2::new(m * v.cos(), m * v.sin())
    };
    let shapes = (0..n)
        .map(|_| {
            let center = if clustered {
                let b = blobs[rng.random_range(0..blobs.len())];
                b + gauss(&mut rng) * 40.0
            } else {
                Vec2::new(rng.random_range(0.0..side), rng.random_range(0.0..side))
            };
            Shape::Circle(Circle { center, radius: rng.random_range(1.0..4.0) })
        })
        .collect();
    (side, shapes)
}

fn discs(world: &World) -> Vec<Disc> {
    world
        .obstacles
        .iter()
        .enumerate()
        .map(|(i, s)| match s {
            Shape::Circle(c) => Disc { c: [c.center.x, c.center.y], r: c.radius, i: i as u32 },
            Shape::Polygon(_) => unreachable!("circles only"),
        })
        .collect()
}

#[inline(never)]
fn phase_build_grid(world: &World) -> SpatialIndex {
    SpatialIndex::build(world)
}

#[inline(never)]
fn phase_build_rtree(world: &World) -> RTree<Disc> {
    RTree::bulk_load(discs(world))
}

/// Candidates of every query box (the grid's, in index order); their total.
#[inline(never)]
fn phase_box_grid(ix: &SpatialIndex, points: &[Vec2], n: usize) -> usize {
    let mut cands = Candidates::default();
    let mut total = 0;
    for &p in points {
        let r = Vec2::new(REACH, REACH);
        total += ix.box_candidates(p - r, p + r, &mut cands).map_or(n, <[u32]>::len);
    }
    total
}

#[inline(never)]
fn phase_box_rtree(tree: &RTree<Disc>, points: &[Vec2]) -> usize {
    let mut total = 0;
    for &p in points {
        let env = AABB::from_corners([p.x - REACH, p.y - REACH], [p.x + REACH, p.y + REACH]);
        total += tree.locate_in_envelope_intersecting(env).count();
    }
    total
}

/// The R-tree's candidates collected and sorted into index order (what the field's sums need).
#[inline(never)]
fn phase_box_rtree_sorted(tree: &RTree<Disc>, points: &[Vec2]) -> usize {
    let mut buf: Vec<u32> = Vec::with_capacity(64);
    let mut total = 0;
    for &p in points {
        let env = AABB::from_corners([p.x - REACH, p.y - REACH], [p.x + REACH, p.y + REACH]);
        buf.clear();
        buf.extend(tree.locate_in_envelope_intersecting(env).map(|d| d.i));
        buf.sort_unstable();
        total += black_box(&buf).len();
    }
    total
}

/// The grid's nearest obstacle of `p`: the ring search with the exact distance as its cutoff.
#[inline]
fn grid_nearest(ix: &SpatialIndex, world: &World, p: Vec2) -> (f64, u32) {
    let mut best = (f64::INFINITY, u32::MAX);
    ix.expand(p, p, false, f64::INFINITY, |i| {
        if let Shape::Circle(c) = &world.obstacles[i as usize] {
            let d = circle_distance(p, c.center, c.radius);
            if d < best.0 {
                best = (d, i);
            }
        }
        best.0
    });
    best
}

#[inline(never)]
fn phase_nearest_grid(ix: &SpatialIndex, world: &World, points: &[Vec2]) -> f64 {
    points.iter().map(|&p| grid_nearest(ix, world, p).0).sum()
}

#[inline]
fn rtree_nearest(tree: &RTree<Disc>, p: Vec2) -> (f64, u32) {
    let d = tree.nearest_neighbor([p.x, p.y]).expect("not empty");
    (circle_distance(p, Vec2::new(d.c[0], d.c[1]), d.r), d.i)
}

#[inline(never)]
fn phase_nearest_rtree(tree: &RTree<Disc>, points: &[Vec2]) -> f64 {
    points.iter().map(|&p| rtree_nearest(tree, p).0).sum()
}

/// Every answer of both indices checked: each obstacle whose box meets a query box is a
/// candidate of both (the R-tree's set is exactly those, every `brute`-th query against the
/// loop over every circle; the grid's holds it); the nearest distances are equal (both
/// exact; a point inside circles only needs both inside one).
fn check(world: &World, ix: &SpatialIndex, tree: &RTree<Disc>, points: &[Vec2], brute: usize) -> (usize, usize) {
    let mut cands = Candidates::default();
    let (mut extra, mut exact) = (0, 0);
    for (k, &p) in points.iter().enumerate() {
        let r = Vec2::new(REACH, REACH);
        let env = AABB::from_corners([p.x - REACH, p.y - REACH], [p.x + REACH, p.y + REACH]);
        let mut rt: Vec<u32> = tree.locate_in_envelope_intersecting(env).map(|d| d.i).collect();
        rt.sort_unstable();
        let grid: Vec<u32> = match ix.box_candidates(p - r, p + r, &mut cands) {
            Some(c) => c.to_vec(),
            None => (0..world.obstacles.len() as u32).collect(),
        };
        let mut g = grid.iter().peekable();
        for i in &rt {
            while g.next_if(|&&j| j < *i).is_some() {}
            assert_eq!(g.next(), Some(i), "obstacle {i} meets the box at {p:?} but is not a grid candidate");
        }
        extra += grid.len() - rt.len();
        if k % brute == 0 {
            let lo = p - r;
            let hi = p + r;
            let truth: Vec<u32> = (0..world.obstacles.len())
                .filter(|&i| {
                    let (a, b) = world.obstacles[i].aabb();
                    a.x <= hi.x && b.x >= lo.x && a.y <= hi.y && b.y >= lo.y
                })
                .map(|i| i as u32)
                .collect();
            assert_eq!(rt, truth, "the R-tree's candidates at {p:?}");
            exact += 1;
        }
        let (dg, _) = grid_nearest(ix, world, p);
        let (dr, _) = rtree_nearest(tree, p);
        assert!(dg == dr || (dg <= 0.0 && dr <= 0.0), "nearest at {p:?}: grid {dg}, R-tree {dr}");
    }
    (extra, exact)
}

fn main() {
    let sizes: Vec<usize> = std::env::args().nth(1).unwrap_or_else(|| "1000,10000,100000".into()).split(',').map(|s| s.parse().expect("a count")).collect();
    let repeat: usize = std::env::var("REPEAT").ok().map_or(3, |s| s.parse().expect("a count"));
    let queries: usize = std::env::var("QUERIES").ok().map_or(20_000, |s| s.parse().expect("a count"));
    // `LAYOUT=uniform|clustered`, `POINTS=path|random`: one of each only (one callgrind run each).
    let layout = std::env::var("LAYOUT").unwrap_or_default();
    let only_points = std::env::var("POINTS").unwrap_or_default();
    println!(
        "{:>8} {:>9} | {:>9} {:>9} | {:>9} {:>9} | query {:>6} {:>6} {:>6} {:>6} {:>7} {:>7} | nearest {:>6} {:>6}",
        "N", "layout", "grid ms", "rtree ms", "grid B/o", "rtree B/o", "pts", "cand g", "cand r", "ns g", "ns r", "ns r+s", "ns g", "ns r"
    );
    for &n in &sizes {
        for clustered in [false, true] {
            if !layout.is_empty() && layout != if clustered { "clustered" } else { "uniform" } {
                continue;
            }
            let (side, shapes) = circles(n, clustered, 12);
            let world = World::new(Vec2::new(-5.0, -5.0), Vec2::new(side + 5.0, side + 5.0), false, shapes);

            let before = live();
            let (t_grid, ix) = best(repeat, || phase_build_grid(&world));
            let grid_bytes = live() - before;
            assert_eq!(ix.heap_bytes(), grid_bytes, "heap_bytes() vs the allocator");
            let before = live();
            let (t_tree, tree) = best(repeat, || phase_build_rtree(&world));
            let tree_bytes = live() - before;

            let mut rng = ChaCha8Rng::seed_from_u64(7);
            let random: Vec<Vec2> = (0..queries).map(|_| Vec2::new(rng.random_range(0.0..side), rng.random_range(0.0..side))).collect();
            // Along a path: the diagonal at step 1 (repeated from the start when shorter).
            let along: Vec<Vec2> = (0..queries).map(|k| Vec2::new(1.0, 1.0) * ((k as f64 / std::f64::consts::SQRT_2) % side)).collect();

            let brute = (n * queries / 20_000_000).max(1);
            for (label, points) in [("path", &along), ("random", &random)] {
                if !only_points.is_empty() && only_points != label {
                    continue;
                }
                let (extra, exact) = check(&world, &ix, &tree, points, brute);
                let q = points.len() as f64;
                let (tg, cg) = best(repeat, || phase_box_grid(&ix, points, n));
                let (tr, cr) = best(repeat, || phase_box_rtree(&tree, points));
                let (ts, cs) = best(repeat, || phase_box_rtree_sorted(&tree, points));
                assert_eq!(cr, cs);
                assert_eq!(cg - cr, extra);
                let (tng, sg) = best(repeat, || phase_nearest_grid(&ix, &world, points));
                let (tnr, sr) = best(repeat, || phase_nearest_rtree(&tree, points));
                black_box((sg, sr));
                println!(
                    "{n:>8} {:>9} | {:>9.2} {:>9.2} | {:>9.1} {:>9.1} | {label:>11} {:>6.2} {:>6.2} {:>6.0} {:>7.0} {:>7.0} |         {:>6.0} {:>6.0}   ({exact} brute-force checked)",
                    if clustered { "clustered" } else { "uniform" },
                    t_grid * 1e3,
                    t_tree * 1e3,
                    grid_bytes as f64 / n as f64,
                    tree_bytes as f64 / n as f64,
                    cg as f64 / q,
                    cr as f64 / q,
                    tg / q * 1e9,
                    tr / q * 1e9,
                    ts / q * 1e9,
                    tng / q * 1e9,
                    tnr / q * 1e9,
                );
            }
            drop(tree);
        }
    }
    println!(
        "(B/o: heap bytes per obstacle, counted by the allocator; the R-tree's leaves hold a {}-byte copy of each circle, the grid u32 indices into the world and, for a world of mostly circles, a 24-byte copy of each circle beside each entry; size_of RTreeNode<Disc> = {} B)",
        std::mem::size_of::<Disc>(),
        std::mem::size_of::<rstar::RTreeNode<Disc>>()
    );
}
