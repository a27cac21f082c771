//! `PointCloud`: sensed obstacle points (a laser scan's returns) in a uniform grid of buckets,
//! for nearest-point, segment-distance and swept-disc queries without obstacle shapes. The
//! cloud acts as one obstacle through its nearest point (like the occupancy-grid map), so a
//! dense wall of returns repels like one wall, not like a thousand obstacles.
//!
//! The grid spans the points' bounding box with about one point per cell (at most
//! [`MAX_CELLS_PER_AXIS`] cells a side); the points are stored cell by cell (a stable counting
//! sort, scattered backwards through the cells' ends), so a rebuild per control cycle
//! allocates nothing once the buffers have grown.

use crate::geometry::{distance_point_segment, Vec2};

/// Most cells along either axis.
pub const MAX_CELLS_PER_AXIS: usize = 128;

#[derive(Clone, Debug, Default, PartialEq)]
pub struct PointCloud {
    /// The points, cell by cell.
    points: Vec<Vec2>,
    /// `start[c]..start[c + 1]`: the points of cell c (row-major).
    start: Vec<u32>,
    /// Buffers of a rebuild: the points as given, their cells.
    raw: Vec<Vec2>,
    scratch: Vec<u16>,
    lo: Vec2,
    hi: Vec2,
    cell: f64,
    inv_cell: f64,
    nx: i64,
    ny: i64,
}

impl PointCloud {
    /// A cloud of `points` (finite coordinates).
    pub fn new(points: &[Vec2]) -> Self {
        let mut c = PointCloud::default();
        c.rebuild(points.iter().copied());
        c
    }

    /// Replace the points, reusing the buffers.
    pub fn rebuild(&mut self, points: impl Iterator<Item = Vec2>) {
        self.rebuild_with(|raw| raw.extend(points));
    }

    /// Replace the points with those `fill` pushes onto the (emptied) buffer it is given:
    /// [`rebuild`](Self::rebuild) for a caller with its own tight loop (a scan's beams).
    pub fn rebuild_with(&mut self, fill: impl FnOnce(&mut Vec<Vec2>)) {
        let mut raw = std::mem::take(&mut self.raw);
        raw.clear();
        fill(&mut raw);
        self.index(&raw);
        self.raw = raw;
    }

    /// The grid over `raw` (the points as given) and the points cell by cell: a stable
    /// counting sort, so each cell keeps the points in their given order.
    fn index(&mut self, raw: &[Vec2]) {
        let n = raw.len();
        let (mut lo, mut hi) = (Vec2::new(f64::INFINITY, f64::INFINITY), Vec2::new(f64::NEG_INFINITY, f64::NEG_INFINITY));
        for q in raw {
            // Plain comparisons (the points are finite): no NaN-aware min/max.
            lo.x = if q.x < lo.x { q.x } else { lo.x };
            lo.y = if q.y < lo.y { q.y } else { lo.y };
            hi.x = if q.x > hi.x { q.x } else { hi.x };
            hi.y = if q.y > hi.y { q.y } else { hi.y };
        }
        let (w, h) = ((hi.x - lo.x).max(0.0), (hi.y - lo.y).max(0.0));
        // About one point per cell over the box, at most MAX_CELLS_PER_AXIS a side.
        let cell = if n == 0 { 1.0 } else { ((w * h / n as f64).sqrt()).max(w.max(h) / MAX_CELLS_PER_AXIS as f64).max(1e-9 * (1.0 + w.max(h))) };
        let (nx, ny) = if n == 0 { (0, 0) } else { ((w / cell) as i64 + 1, (h / cell) as i64 + 1) };
        (self.lo, self.hi, self.cell, self.inv_cell) = (lo, hi, cell, 1.0 / cell);
        (self.nx, self.ny) = (nx.min(MAX_CELLS_PER_AXIS as i64), ny.min(MAX_CELLS_PER_AXIS as i64));
        let cells = (self.nx * self.ny) as usize;
        // `count[c]`: first the points of cell c, then (prefix sums) the end of cell c, then
        // (the scatter, backwards) its start; the cells fit u16 (128 × 128).
        self.start.clear();
        self.start.resize(cells + 1, 0);
        self.scratch.clear();
        let (inv, nx) = (self.inv_cell, self.nx);
        // The last column and row as floats: clamping before the cast is the same as after
        // it (the offsets are ≥ 0, and truncation is monotone).
        let (last_i, last_j) = ((self.nx - 1) as f64, (self.ny - 1) as f64);
        let count = &mut self.start[..cells];
        for q in raw {
            // Inside the box: the offsets are ≥ 0 and truncation is the floor.
            let (u, v) = ((q.x - lo.x) * inv, (q.y - lo.y) * inv);
            let i = (if u < last_i { u } else { last_i }) as i64;
            let j = (if v < last_j { v } else { last_j }) as i64;
            let c = (j * nx + i) as usize;
            self.scratch.push(c as u16);
            count[c] += 1;
        }
        let mut sum = 0;
        for k in count.iter_mut() {
            sum += *k;
            *k = sum;
        }
        self.start[cells] = n as u32;
        // Every slot is written below: growing zeroes only the new tail.
        self.points.truncate(n);
        self.points.resize(n, Vec2::ZERO);
        for (q, &c) in raw.iter().zip(&self.scratch).rev() {
            let at = &mut self.start[c as usize];
            *at -= 1;
            self.points[*at as usize] = *q;
        }
    }

    /// The cell of `q` (clamped far outside the grid, so ring arithmetic cannot overflow).
    fn coords(&self, q: Vec2) -> (i64, i64) {
        const FAR: f64 = (1u64 << 40) as f64;
        // floor without the libm call: truncate, then step down for a negative fraction.
        let c = |v: f64| {
            let v = if v.is_nan() { 0.0 } else { v.clamp(-FAR, FAR) };
            let i = v as i64;
            i - ((i as f64) > v) as i64
        };
        (c((q.x - self.lo.x) * self.inv_cell), c((q.y - self.lo.y) * self.inv_cell))
    }

    fn bucket(&self, i: i64, j: i64) -> &[Vec2] {
        if i < 0 || j < 0 || i >= self.nx || j >= self.ny {
            return &[];
        }
        let c = (j * self.nx + i) as usize;
        &self.points[self.start[c] as usize..self.start[c + 1] as usize]
    }

    pub fn len(&self) -> usize {
        self.points.len()
    }

    pub fn is_empty(&self) -> bool {
        self.points.is_empty()
    }

    /// The points (in cell order).
    pub fn points(&self) -> &[Vec2] {
        &self.points
    }

    /// A lower bound of the distance from `p` to every point: the distance to their box.
    #[inline]
    pub fn lower_bound(&self, p: Vec2) -> f64 {
        if self.is_empty() {
            return f64::INFINITY;
        }
        let dx = (self.lo.x - p.x).max(p.x - self.hi.x).max(0.0);
        let dy = (self.lo.y - p.y).max(p.y - self.hi.y).max(0.0);
        // The same rounding as `Vec2::distance` (not `hypot`, which can round one ulp above
        // it): the bound never exceeds a point's computed distance.
        (dx * dx + dy * dy).sqrt()
    }

    /// The nearest point to `p` and its distance, if one is within `limit` (exact: rings of
    /// cells around `p`'s cell until no unvisited cell can hold a nearer point).
    pub fn nearest_within(&self, p: Vec2, limit: f64) -> Option<(f64, Vec2)> {
        if self.is_empty() || self.lower_bound(p) > limit {
            return None;
        }
        let (ci, cj) = self.coords(p);
        // Rings nearer than this hold no cell of the grid.
        let k0 = (-ci).max(ci - self.nx + 1).max(-cj).max(cj - self.ny + 1).max(0);
        let k_end = (ci.max(self.nx - 1 - ci)).max(cj.max(self.ny - 1 - cj)).max(0);
        let mut best: Option<(f64, Vec2)> = None;
        let mut best_sq = limit * limit;
        for k in k0..=k_end {
            // Every point outside rings 0..k is at least this far from `p`.
            let (x0, x1) = (self.lo.x + (ci - k) as f64 * self.cell, self.lo.x + (ci + k + 1) as f64 * self.cell);
            let (y0, y1) = (self.lo.y + (cj - k) as f64 * self.cell, self.lo.y + (cj + k + 1) as f64 * self.cell);
            let mut visit = |b: &[Vec2]| {
                for &q in b {
                    let d2 = (q - p).norm_sq();
                    if d2 <= best_sq {
                        best_sq = d2;
                        best = Some((d2, q));
                    }
                }
            };
            if k == 0 {
                visit(self.bucket(ci, cj));
            } else {
                for i in (ci - k).max(0)..=(ci + k).min(self.nx - 1) {
                    visit(self.bucket(i, cj - k));
                    visit(self.bucket(i, cj + k));
                }
                for j in (cj - k + 1).max(0)..=(cj + k - 1).min(self.ny - 1) {
                    visit(self.bucket(ci - k, j));
                    visit(self.bucket(ci + k, j));
                }
            }
            let outside = (p.x - x0).min(x1 - p.x).min(p.y - y0).min(y1 - p.y);
            if outside >= 0.0 && best_sq <= outside * outside {
                break;
            }
        }
        best.map(|(d2, q)| (d2.sqrt(), q))
    }

    /// The nearest point to `p` and its distance (`None` for an empty cloud).
    pub fn nearest(&self, p: Vec2) -> Option<(f64, Vec2)> {
        self.nearest_within(p, f64::INFINITY)
    }

    /// The points in the cells that the box `[a, b]` grown by `r` overlaps.
    fn near_segment(&self, a: Vec2, b: Vec2, r: f64) -> impl Iterator<Item = Vec2> + '_ {
        let (i0, j0) = self.coords(Vec2::new(a.x.min(b.x) - r, a.y.min(b.y) - r));
        let (i1, j1) = self.coords(Vec2::new(a.x.max(b.x) + r, a.y.max(b.y) + r));
        let (i0, i1, j0, j1) = (i0.max(0), i1.min(self.nx - 1), j0.max(0), j1.min(self.ny - 1));
        (j0..=j1).flat_map(move |j| (i0..=i1).flat_map(move |i| self.bucket(i, j).iter().copied()))
    }

    /// Least distance from the segment `[a, b]` to any point (∞ when empty).
    pub fn segment_distance(&self, a: Vec2, b: Vec2) -> f64 {
        self.points.iter().map(|&q| distance_point_segment(q, a, b)).fold(f64::INFINITY, f64::min)
    }

    /// A disc of radius `r` swept from `a` to `b`: when it touches a point, the least
    /// clearance along the sweep (distance − r, ≤ 0) and the first contact as a fraction of the
    /// sweep.
    pub fn swept_contact(&self, a: Vec2, b: Vec2, r: f64) -> Option<(f64, f64)> {
        if self.is_empty() || self.lower_bound(a).min(self.lower_bound(b)) > a.distance(b) + r {
            return None;
        }
        let d = b - a;
        let dd = d.norm_sq();
        let mut first: Option<(f64, f64)> = None;
        for q in self.near_segment(a, b, r) {
            let dist = distance_point_segment(q, a, b);
            if dist > r {
                continue;
            }
            let w = a - q;
            let (wd, ww) = (w.dot(d), w.norm_sq());
            let tau = if ww <= r * r || dd == 0.0 { 0.0 } else { ((-wd - (wd * wd - dd * (ww - r * r)).max(0.0).sqrt()) / dd).clamp(0.0, 1.0) };
            let c = dist - r;
            first = Some(match first {
                None => (c, tau),
                Some((c0, t0)) => (c0.min(c), t0.min(tau)),
            });
        }
        first
    }
}
