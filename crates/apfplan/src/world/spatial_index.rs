//! A uniform grid over the static obstacles' bounding boxes, so that a query touches only
//! the obstacles near it instead of every obstacle of the world.
//!
//! Built once per [`World`] (lazily, at the first query of a world with at least
//! [`MIN_INDEXED`] static obstacles; smaller worlds keep the plain loop, which is faster
//! there) and shared by the world's clones. Each static obstacle is listed in every cell its
//! bounding box (inflated by a rounding margin) overlaps, in compressed rows (`starts`,
//! `items`); obstacles that would span more than [`MAX_CELLS_PER_OBSTACLE`] cells are kept in
//! a short `large` list that every query includes; moving obstacles are not binned (the
//! queries loop over [`SpatialIndex::moving`] as before).
//!
//! The API for other queries (the visibility graph, the guide, the escapes):
//! * [`SpatialIndex::box_candidates`]: the static obstacles whose box may meet a query box,
//!   in increasing index order, each once (so a sum over them adds the same terms in the same
//!   order as a loop over every obstacle); `None` when the box covers most of the grid (then
//!   loop over every obstacle).
//! * [`SpatialIndex::expand`]: visit the static obstacles ring by ring of cells outward from
//!   a query box until the visitor's cutoff distance is proved smaller than anything left
//!   (a nearest-obstacle search: the clearance stays exact). An obstacle may be visited more
//!   than once, in no particular order.
//! * [`SpatialIndex::segment_candidates`]: the static obstacles of the cells along a segment
//!   inflated by a reach (the tangent graph's exact segment and point tests).
//!
//! Exactness: an obstacle that is not a candidate of a box lies farther than the box's
//! half-size from every point in it (its box is binned with a margin larger than the
//! rounding of the distance functions), so skipping it changes no result.

use super::huge_pages::vec_with_capacity;
use super::World;
use crate::geometry::{Circle, Shape, Vec2};

/// Fewest static obstacles for which a world builds the index (below, queries loop).
pub const MIN_INDEXED: usize = 32;

/// Most cells one obstacle is binned into; a larger one joins the list every query checks.
pub const MAX_CELLS_PER_OBSTACLE: usize = 1024;

/// Most cells of a block a prefetch stage covers (a larger block is not prefetched: a query
/// that big reads enough to keep the processor busy).
pub const PREFETCH_MAX_CELLS: i64 = 64;

/// A hint that the cache line holding `*p` will be read soon (x86-64: `prefetcht0`; nothing
/// on other targets). Never faults, changes no result.
#[inline(always)]
pub fn prefetch<T>(p: *const T) {
    #[cfg(target_arch = "x86_64")]
    // SAFETY: a prefetch is a hint; it reads nothing and cannot fault, whatever the address.
    unsafe {
        std::arch::x86_64::_mm_prefetch::<{ std::arch::x86_64::_MM_HINT_T0 }>(p.cast::<i8>());
    }
    #[cfg(not(target_arch = "x86_64"))]
    let _ = p;
}

/// A hint for every cache line of `v[r]` (`r` within `v`, not empty).
#[inline(always)]
fn prefetch_lines<T>(v: &[T], r: std::ops::Range<usize>) {
    let (base, size) = (v.as_ptr().cast::<u8>(), std::mem::size_of::<T>());
    // The addresses of the first and the last byte; the lines from the first's to the last's.
    let (a, b) = (base as usize + r.start * size, base as usize + r.end * size - 1);
    let mut line = a & !63;
    while line <= b {
        prefetch(base.wrapping_add(line.wrapping_sub(base as usize)));
        line += 64;
    }
}

/// The grid.
#[derive(Clone, Debug)]
pub struct SpatialIndex {
    origin: Vec2,
    cell: f64,
    inv_cell: f64,
    nx: i64,
    ny: i64,
    /// `items[starts[c]..starts[c + 1]]`: the obstacles of cell `c = ix + iy·nx`.
    starts: Vec<u32>,
    items: Vec<u32>,
    /// Static obstacles too large to bin (candidates of every query), increasing.
    large: Vec<u32>,
    /// Moving obstacles (not binned), increasing.
    moving: Vec<u32>,
    /// Absolute rounding margin (distances within it of a bound are kept).
    margin: f64,
    /// Obstacle and motion counts the index was built for (a changed world is not indexed).
    built_for: (usize, usize),
    /// Whether the static obstacles are many enough to be binned ([`MIN_INDEXED`]); an index
    /// built for many moving obstacles alone answers for them only when they are binned (the
    /// pose cache's window), and the queries loop over everything otherwise.
    bins_statics: bool,
    /// Per entry of `items` (empty unless [`SpatialIndex::keep_item_boxes`] was called): its
    /// obstacle's box, grown by twice the margin and rounded outward to `f32`, side by side
    /// with the entries, so that a search can rule an entry out without reading its obstacle.
    item_boxes: Vec<ItemBox>,
    /// Per entry of `items` (the static obstacles' index, [`SpatialIndex::build`], when at
    /// least half of them are circles; empty otherwise and in a moving window's grid): its
    /// obstacle's circle as `[centre.x, centre.y, radius]`, radius NaN for any other shape,
    /// side by side with the entries (24 bytes an entry). A circle's term is read from
    /// the cell's own memory instead of the obstacle's: in a world beyond the caches, its
    /// shape is one cache miss (and often a page walk) per candidate, while a cell's entries
    /// and circles are a few consecutive lines ([`SpatialIndex::box_listed`]).
    item_circles: Vec<[f64; 3]>,
}

/// An entry's box as `[lo.x, lo.y, hi.x, hi.y]`.
pub type ItemBox = [f32; 4];

/// `x` rounded to an `f32` no greater (`up`: no smaller).
#[inline]
fn f32_outward(x: f64, up: bool) -> f32 {
    let f = x as f32;
    if up && (f as f64) < x {
        f.next_up()
    } else if !up && (f as f64) > x {
        f.next_down()
    } else {
        f
    }
}

/// The distance from `p` to the box `b` (0 inside), a lower bound of the distance from `p` to
/// anything in it.
#[inline(always)]
pub fn item_box_distance(b: &ItemBox, p: Vec2) -> f64 {
    let dx = (b[0] as f64 - p.x).max(p.x - b[2] as f64).max(0.0);
    let dy = (b[1] as f64 - p.y).max(p.y - b[3] as f64).max(0.0);
    (dx * dx + dy * dy).sqrt()
}

/// What a candidate buffer holds: an obstacle index (`u32`), or an obstacle index and the
/// entry of `items` that listed it (`u64`: `id << 32 | entry`, so that the order is by
/// obstacle; [`SpatialIndex::box_listed`]).
pub trait Candidate: Copy + Ord + Default {
    /// The obstacle index.
    fn id(self) -> u32;
}

impl Candidate for u32 {
    #[inline(always)]
    fn id(self) -> u32 {
        self
    }
}

impl Candidate for u64 {
    #[inline(always)]
    fn id(self) -> u32 {
        (self >> 32) as u32
    }
}

/// The entry of a `u64` candidate ([`SpatialIndex::box_listed`]; `u32::MAX`: a large
/// obstacle, listed in no cell).
#[inline(always)]
pub fn candidate_entry(c: u64) -> u32 {
    c as u32
}

/// Candidate obstacle indices: a short inline buffer that spills to the heap.
pub struct Candidates<T: Candidate = u32> {
    inline: [T; 64],
    len: usize,
    heap: Vec<T>,
}

impl<T: Candidate> Default for Candidates<T> {
    fn default() -> Self {
        Candidates { inline: [T::default(); 64], len: 0, heap: Vec::new() }
    }
}

impl<T: Candidate> Candidates<T> {
    /// `ids` (increasing, each once) as the candidates, replacing any.
    #[inline]
    pub(crate) fn set_sorted(&mut self, ids: impl Iterator<Item = T>) -> &[T] {
        self.clear();
        for i in ids {
            self.push(i);
        }
        self.as_slice()
    }

    #[inline]
    fn clear(&mut self) {
        self.len = 0;
        self.heap.clear();
    }

    #[inline]
    fn push(&mut self, i: T) {
        if self.len < self.inline.len() {
            self.inline[self.len] = i;
            self.len += 1;
        } else {
            if self.heap.is_empty() {
                self.heap.extend_from_slice(&self.inline);
            }
            self.heap.push(i);
        }
    }

    /// The candidates by increasing obstacle, each obstacle once (after
    /// [`SpatialIndex::box_candidates`] or [`SpatialIndex::box_listed`]).
    #[inline]
    pub fn as_slice(&self) -> &[T] {
        if self.heap.is_empty() {
            &self.inline[..self.len]
        } else {
            &self.heap
        }
    }

    fn sort_dedup(&mut self) {
        if self.heap.is_empty() {
            let s = &mut self.inline[..self.len];
            // Few candidates: insertion sort.
            for i in 1..s.len() {
                let mut j = i;
                while j > 0 && s[j - 1] > s[j] {
                    s.swap(j - 1, j);
                    j -= 1;
                }
            }
            let mut w = 0;
            for r in 0..self.len {
                if w == 0 || self.inline[w - 1].id() != self.inline[r].id() {
                    self.inline[w] = self.inline[r];
                    w += 1;
                }
            }
            self.len = w;
        } else {
            self.heap.sort_unstable();
            self.heap.dedup_by_key(|c| c.id());
        }
    }
}

/// Cells farther than this from the grid are this far (so that ring arithmetic cannot
/// overflow).
const FAR: i64 = 1 << 40;

/// `(v.floor() as i64).clamp(-FAR, FAR)` (NaN: 0) without a call to libm's `floor`, which is
/// what `f64::floor` is on x86-64's baseline (no rounding instruction): truncation toward
/// zero (saturating), less one where that rounded up.
#[inline(always)]
fn floor_clamped(v: f64) -> i64 {
    let t = v as i64;
    let t = if (t as f64) > v { t.saturating_sub(1) } else { t };
    t.clamp(-FAR, FAR)
}

/// The typical size of a list of positive numbers: its median (0 when empty).
pub(crate) fn median(mut v: Vec<f64>) -> f64 {
    if v.is_empty() {
        return 0.0;
    }
    let mid = v.len() / 2;
    *v.select_nth_unstable_by(mid, f64::total_cmp).1
}

/// The box the grid covers (every box's, grown by the rounding margin) and the margin.
fn grid_box(boxes: &[(Vec2, Vec2)]) -> (Vec2, Vec2, f64) {
    let (mut lo, mut hi) = (Vec2::new(f64::INFINITY, f64::INFINITY), Vec2::new(f64::NEG_INFINITY, f64::NEG_INFINITY));
    for (a, b) in boxes {
        lo = Vec2::new(lo.x.min(a.x), lo.y.min(a.y));
        hi = Vec2::new(hi.x.max(b.x), hi.y.max(b.y));
    }
    if boxes.is_empty() {
        (lo, hi) = (Vec2::ZERO, Vec2::ZERO);
    }
    // Rounding margin: far above the few ulps by which a computed distance can differ
    // from the exact one at these coordinates, far below any geometric size.
    let scale = lo.x.abs().max(lo.y.abs()).max(hi.x.abs()).max(hi.y.abs()).max(1.0);
    let margin = 1e-9 * scale;
    (lo - Vec2::new(margin, margin), hi + Vec2::new(margin, margin), margin)
}

/// The cells' side for `boxes` in a grid of `size`: about one obstacle per cell (density),
/// no smaller than a typical obstacle (so most sit in one to four cells), and at most about 4
/// cells per obstacle (a degenerate, elongated cloud).
pub(crate) fn cell_side(boxes: &[(Vec2, Vec2)], size: Vec2) -> f64 {
    let (w, h) = (size.x, size.y);
    let extent = median(boxes.iter().map(|(a, b)| (b.x - a.x).max(b.y - a.y)).collect());
    let density = (w * h / boxes.len().max(1) as f64).sqrt();
    let mut cell = extent.max(density);
    if !(cell.is_finite() && cell > 0.0) {
        cell = w.max(h).max(1.0);
    }
    let max_cells = 4.0 * boxes.len() as f64 + 16.0;
    if (w / cell).ceil() * (h / cell).ceil() > max_cells {
        cell = (w * h / max_cells).sqrt().max(w.max(h) / max_cells);
    }
    cell
}

/// Incidences (obstacle, cell) from which [`bin_sorted`] replaces [`bin_counted`]: beyond
/// the caches, counting into cells in the obstacles' order is one cache miss per incidence.
const SORTED_BINNING_MIN: usize = 1 << 16;

/// Cells of each range (`x0, x1, y0, y1`; `None`: not binned) on a grid `nx` wide.
type Ranges = [Option<(i64, i64, i64, i64)>];

/// The compressed rows (`starts`, `items`) of `ranges` (obstacle `ids[k]`'s): a counting
/// pass, then each obstacle written into its cells.
fn bin_counted(ranges: &Ranges, ids: &[usize], nx: i64, ncells: usize) -> (Vec<u32>, Vec<u32>) {
    let mut counts = vec![0u32; ncells + 1];
    for &(x0, x1, y0, y1) in ranges.iter().flatten() {
        for y in y0..=y1 {
            for x in x0..=x1 {
                counts[(x + y * nx) as usize] += 1;
            }
        }
    }
    let mut starts = vec_with_capacity(ncells + 1);
    let mut acc = 0u32;
    for c in &counts[..ncells] {
        starts.push(acc);
        acc += c;
    }
    starts.push(acc);
    let mut fill = starts.clone();
    let mut items = vec_with_capacity(acc as usize);
    items.resize(acc as usize, 0u32);
    for (k, r) in ranges.iter().enumerate() {
        if let Some((x0, x1, y0, y1)) = *r {
            for y in y0..=y1 {
                for x in x0..=x1 {
                    let c = (x + y * nx) as usize;
                    items[fill[c] as usize] = ids[k] as u32;
                    fill[c] += 1;
                }
            }
        }
    }
    (starts, items)
}

/// The same rows as [`bin_counted`] (`total` incidences, `ncells` < 2³²) by a stable LSD
/// radix sort of the (cell, obstacle) pairs, written in the obstacles' order: every pass reads
/// and writes in sequence (or into one of 2¹⁰ streams), so it stays in the caches where the
/// counting into a large grid misses once per incidence; stability keeps each cell's
/// obstacles in their order.
fn bin_sorted(ranges: &Ranges, ids: &[usize], nx: i64, ncells: usize, total: usize) -> (Vec<u32>, Vec<u32>) {
    const BITS: u32 = 10;
    const MASK: u64 = (1 << BITS) - 1;
    let mut pairs: Vec<u64> = Vec::with_capacity(total);
    for (k, r) in ranges.iter().enumerate() {
        if let Some((x0, x1, y0, y1)) = *r {
            let id = ids[k] as u32 as u64;
            for y in y0..=y1 {
                for x in x0..=x1 {
                    pairs.push((((x + y * nx) as u64) << 32) | id);
                }
            }
        }
    }
    let key_bits = u64::BITS - (ncells.max(2) as u64 - 1).leading_zeros();
    let mut sorted = vec![0u64; total];
    let mut shift = 32;
    while shift < 32 + key_bits {
        let mut at = vec![0usize; (1 << BITS) + 1];
        for &p in &pairs {
            at[((p >> shift) & MASK) as usize + 1] += 1;
        }
        for b in 0..1 << BITS {
            at[b + 1] += at[b];
        }
        for &p in &pairs {
            let b = ((p >> shift) & MASK) as usize;
            sorted[at[b]] = p;
            at[b] += 1;
        }
        std::mem::swap(&mut pairs, &mut sorted);
        shift += BITS;
    }
    let mut starts = vec_with_capacity(ncells + 1);
    let mut j = 0;
    for c in 0..ncells as u64 {
        starts.push(j as u32);
        while j < total && pairs[j] >> 32 == c {
            j += 1;
        }
    }
    starts.push(total as u32);
    let mut items = vec_with_capacity(total);
    items.extend(pairs.iter().map(|&p| p as u32));
    (starts, items)
}

impl SpatialIndex {
    /// The index of `world`'s static obstacles (every obstacle whose motion is `None`).
    pub fn build(world: &World) -> SpatialIndex {
        let n = world.obstacles.len();
        let statics: Vec<usize> = (0..n).filter(|&i| world.motion(i).is_none()).collect();
        let boxes: Vec<(Vec2, Vec2)> = statics.iter().map(|&i| world.obstacles[i].aabb()).collect();
        let mut ix = SpatialIndex::of_boxes(&boxes, &statics);
        ix.moving = (0..n).filter(|&i| world.motion(i).is_some()).map(|i| i as u32).collect();
        ix.built_for = (n, world.motions.len());
        ix.bins_statics = statics.len() >= MIN_INDEXED;
        let circles = statics.iter().filter(|&&i| matches!(world.obstacles[i], Shape::Circle(_))).count();
        if ix.bins_statics && 2 * circles >= statics.len() {
            ix.item_circles = vec_with_capacity(ix.items.len());
            ix.item_circles.extend(ix.items.iter().map(|&i| match &world.obstacles[i as usize] {
                Shape::Circle(c) => [c.center.x, c.center.y, c.radius],
                Shape::Polygon(_) => [f64::NAN; 3],
            }));
        }
        ix
    }

    /// A grid over the boxes `boxes` of the obstacles `ids` (no moving list): the static
    /// obstacles' ([`SpatialIndex::build`]) or the moving ones' over a window of time
    /// (`world/moving_index.rs`). A box that is not finite is not binned: its obstacle is a
    /// candidate of every query (`large`).
    pub(crate) fn of_boxes(boxes: &[(Vec2, Vec2)], ids: &[usize]) -> SpatialIndex {
        let finite = |(a, b): &(Vec2, Vec2)| a.x.is_finite() && a.y.is_finite() && b.x.is_finite() && b.y.is_finite();
        let unbounded: Vec<u32> = boxes.iter().zip(ids).filter(|(b, _)| !finite(b)).map(|(_, &i)| i as u32).collect();
        let kept: (Vec<(Vec2, Vec2)>, Vec<usize>);
        let (boxes, ids) = if unbounded.is_empty() {
            (boxes, ids)
        } else {
            kept = boxes.iter().zip(ids).filter(|(b, _)| finite(b)).map(|(b, &i)| (*b, i)).unzip();
            (&kept.0[..], &kept.1[..])
        };
        let (lo, hi, margin) = grid_box(boxes);
        let cell = cell_side(boxes, hi - lo);
        let nx = (((hi.x - lo.x) / cell).ceil() as i64).max(1);
        let ny = (((hi.y - lo.y) / cell).ceil() as i64).max(1);
        let mut ix = SpatialIndex {
            origin: lo,
            cell,
            inv_cell: 1.0 / cell,
            nx,
            ny,
            starts: Vec::new(),
            items: Vec::new(),
            large: Vec::new(),
            moving: Vec::new(),
            margin,
            built_for: (0, 0),
            bins_statics: true,
            item_boxes: Vec::new(),
            item_circles: Vec::new(),
        };
        ix.bin(boxes, ids);
        if !unbounded.is_empty() {
            ix.large.extend(unbounded);
            ix.large.sort_unstable();
        }
        ix
    }

    /// Bin each box (obstacle `ids[k]`'s) into the cells it overlaps (inflated by the margin),
    /// or into `large`; each cell's obstacles in increasing order, as compressed rows.
    fn bin(&mut self, boxes: &[(Vec2, Vec2)], ids: &[usize]) {
        let (nx, ny, margin) = (self.nx, self.ny, self.margin);
        let ncells = (nx * ny) as usize;
        let mut ranges = Vec::with_capacity(boxes.len());
        let mut total = 0usize;
        for (k, (a, b)) in boxes.iter().enumerate() {
            let (x0, y0) = self.cell_of(*a - Vec2::new(margin, margin));
            let (x1, y1) = self.cell_of(*b + Vec2::new(margin, margin));
            let (x0, x1, y0, y1) = (x0.clamp(0, nx - 1), x1.clamp(0, nx - 1), y0.clamp(0, ny - 1), y1.clamp(0, ny - 1));
            let cells = ((x1 - x0 + 1) * (y1 - y0 + 1)) as usize;
            if cells > MAX_CELLS_PER_OBSTACLE {
                self.large.push(ids[k] as u32);
                ranges.push(None);
                continue;
            }
            total += cells;
            ranges.push(Some((x0, x1, y0, y1)));
        }
        (self.starts, self.items) = if total >= SORTED_BINNING_MIN && ncells < u32::MAX as usize {
            bin_sorted(&ranges, ids, nx, ncells, total)
        } else {
            bin_counted(&ranges, ids, nx, ncells)
        };
    }

    /// Whether this index still describes `world` (same obstacle and motion counts).
    #[inline]
    pub fn fits(&self, world: &World) -> bool {
        self.built_for == (world.obstacles.len(), world.motions.len())
    }

    /// The moving obstacles, increasing (not binned here: see the pose cache's window).
    #[inline]
    pub fn moving(&self) -> &[u32] {
        &self.moving
    }

    /// Whether the static obstacles are binned (false for an index of many moving obstacles
    /// and few static ones: a query that cannot bin the moving ones loops over everything).
    #[inline]
    pub fn bins_statics(&self) -> bool {
        self.bins_statics
    }

    /// Whether the entries keep their circles beside them ([`SpatialIndex::item_circle`]: a
    /// static index of mostly circles).
    #[inline]
    pub fn keeps_circles(&self) -> bool {
        !self.item_circles.is_empty()
    }

    /// The rounding margin: distances within it of a bound count as within the bound.
    #[inline]
    pub fn margin(&self) -> f64 {
        self.margin
    }

    /// The box the grid's cells cover: every binned obstacle's box lies in it (the large
    /// ones, [`SpatialIndex::expand`]'s first visits, need not).
    pub fn grid_box(&self) -> (Vec2, Vec2) {
        (self.origin, self.origin + Vec2::new(self.nx as f64 * self.cell, self.ny as f64 * self.cell))
    }

    /// The cells' side.
    #[inline]
    pub fn cell(&self) -> f64 {
        self.cell
    }

    /// Heap bytes held by the index.
    pub fn heap_bytes(&self) -> usize {
        4 * (self.starts.capacity() + self.items.capacity() + self.large.capacity() + self.moving.capacity())
            + std::mem::size_of::<ItemBox>() * self.item_boxes.capacity()
            + std::mem::size_of::<[f64; 3]>() * self.item_circles.capacity()
    }

    /// Keep each entry's box beside it (for [`SpatialIndex::expand_boxed`]): `boxes[k]` is
    /// obstacle `ids[k]`'s, as given to [`SpatialIndex::of_boxes`] (ids distinct). Each box
    /// is grown by twice the margin (the rounding the binning allows) and rounded outward.
    pub(crate) fn keep_item_boxes(&mut self, boxes: &[(Vec2, Vec2)], ids: &[usize]) {
        // Each entry's position in `ids`: through a table by obstacle index where the ids are
        // dense, else by a binary search of them sorted (a window of a few moving obstacles in
        // a world of a million static ones must not pay for a table the size of the world).
        let end = ids.iter().max().map_or(0, |&m| m + 1);
        if end <= 4 * ids.len() + 64 {
            let mut of_id = vec![u32::MAX; end];
            for (k, &i) in ids.iter().enumerate() {
                of_id[i] = k as u32;
            }
            self.fill_item_boxes(boxes, |i| of_id[i as usize] as usize);
        } else {
            let mut by_id: Vec<(u32, u32)> = ids.iter().enumerate().map(|(k, &i)| (i as u32, k as u32)).collect();
            by_id.sort_unstable();
            self.fill_item_boxes(boxes, |i| by_id[by_id.partition_point(|e| e.0 < i)].1 as usize);
        }
    }

    /// [`SpatialIndex::keep_item_boxes`]'s boxes, `position(i)` giving obstacle `i`'s in `boxes`.
    fn fill_item_boxes(&mut self, boxes: &[(Vec2, Vec2)], position: impl Fn(u32) -> usize) {
        let g = 2.0 * self.margin;
        self.item_boxes = self
            .items
            .iter()
            .map(|&i| {
                let (a, b) = boxes[position(i)];
                [f32_outward(a.x - g, false), f32_outward(a.y - g, false), f32_outward(b.x + g, true), f32_outward(b.y + g, true)]
            })
            .collect();
    }

    #[inline]
    fn cell_of(&self, p: Vec2) -> (i64, i64) {
        let c = |v: f64| floor_clamped(v * self.inv_cell);
        (c(p.x - self.origin.x), c(p.y - self.origin.y))
    }

    /// The block of cells meeting the box `[lo, hi]` inflated by the margin, grown by `grow`
    /// cells on every side and clamped to the grid: `(x0, x1, y0, y1)`, empty when `x0 > x1`
    /// or `y0 > y1`.
    #[inline]
    fn cell_block(&self, lo: Vec2, hi: Vec2, grow: i64) -> (i64, i64, i64, i64) {
        let (x0, y0) = self.cell_of(lo - Vec2::new(self.margin, self.margin));
        let (x1, y1) = self.cell_of(hi + Vec2::new(self.margin, self.margin));
        ((x0 - grow).max(0), (x1 + grow).min(self.nx - 1), (y0 - grow).max(0), (y1 + grow).min(self.ny - 1))
    }

    /// Whether the (non-empty) block spans more than a quarter of the grid's cells: a box
    /// query then loops over every obstacle instead.
    #[inline]
    fn spans_quarter(&self, (x0, x1, y0, y1): (i64, i64, i64, i64)) -> bool {
        ((x1 - x0 + 1) as f64) * ((y1 - y0 + 1) as f64) * 4.0 > (self.nx * self.ny) as f64 && self.nx * self.ny > 4
    }

    /// The entries of `items` that row `y`'s cells `x0..=x1` list.
    #[inline]
    fn row_entries(&self, y: i64, x0: i64, x1: i64) -> std::ops::Range<usize> {
        let row = (y * self.nx) as usize;
        self.starts[row + x0 as usize] as usize..self.starts[row + x1 as usize + 1] as usize
    }

    /// Cell `(x, y)`'s entries and where they start in `items`, to `visit`. Always inlined: as
    /// a call, the ring search's loop costs 12 % more in the static nearest search.
    #[inline(always)]
    fn visit_cell(&self, x: i64, y: i64, visit: &mut impl FnMut(&[u32], Option<usize>)) {
        let c = (x + y * self.nx) as usize;
        let r = self.starts[c] as usize..self.starts[c + 1] as usize;
        visit(&self.items[r.clone()], Some(r.start));
    }

    /// Entry `entry`'s circle ([`SpatialIndex::box_listed`]): `None` for another shape, a
    /// large obstacle (`u32::MAX`) or a grid that keeps no circles (then read the obstacle).
    #[inline(always)]
    pub fn item_circle(&self, entry: u32) -> Option<Circle> {
        match self.item_circles.get(entry as usize) {
            Some(&[x, y, r]) if !r.is_nan() => Some(Circle { center: Vec2::new(x, y), radius: r }),
            _ => None,
        }
    }

    #[inline]
    fn cell_items(&self, x: i64, y: i64) -> &[u32] {
        let c = (x + y * self.nx) as usize;
        &self.items[self.starts[c] as usize..self.starts[c + 1] as usize]
    }

    /// How many entries the cells meeting the box `[lo, hi]` list, with the large obstacles
    /// (an obstacle in several cells counts once per cell): what
    /// [`SpatialIndex::box_candidates`] would gather before sorting.
    pub fn box_incidences(&self, lo: Vec2, hi: Vec2) -> usize {
        let (x0, x1, y0, y1) = self.cell_block(lo, hi, 0);
        let mut n = self.large.len();
        if x0 <= x1 {
            for y in y0..=y1 {
                n += self.row_entries(y, x0, x1).len();
            }
        }
        n
    }

    /// The entries of the cells meeting the box `[lo, hi]` with their boxes (kept by
    /// [`SpatialIndex::keep_item_boxes`]; a large obstacle's is the whole plane), by increasing
    /// obstacle, each once, into `out` (cleared first); every other obstacle's box misses
    /// `[lo, hi]` by more than the margin. False (and `out` empty) when the box spans more than a
    /// quarter of the grid's cells, as [`SpatialIndex::box_candidates`] says `None`.
    pub(crate) fn box_entries(&self, lo: Vec2, hi: Vec2, out: &mut Vec<(u32, ItemBox)>) -> bool {
        debug_assert_eq!(self.item_boxes.len(), self.items.len(), "box_entries needs keep_item_boxes");
        out.clear();
        let block @ (x0, x1, y0, y1) = self.cell_block(lo, hi, 0);
        if x0 <= x1 && y0 <= y1 {
            if self.spans_quarter(block) {
                return false;
            }
            for y in y0..=y1 {
                let r = self.row_entries(y, x0, x1);
                out.extend(self.items[r.clone()].iter().copied().zip(self.item_boxes[r].iter().copied()));
            }
        }
        let everywhere = [f32::NEG_INFINITY, f32::NEG_INFINITY, f32::INFINITY, f32::INFINITY];
        out.extend(self.large.iter().map(|&i| (i, everywhere)));
        out.sort_unstable_by_key(|e| e.0);
        out.dedup_by_key(|e| e.0);
        true
    }

    /// The static obstacles whose bounding box may meet the box `[lo, hi]`, increasing, each
    /// once, into `out` (cleared first); every other static obstacle is farther than
    /// `margin` outside it. `None` when the box spans more than a quarter of the grid's
    /// cells: loop over every obstacle instead.
    pub fn box_candidates<'a>(&self, lo: Vec2, hi: Vec2, out: &'a mut Candidates) -> Option<&'a [u32]> {
        self.gather(lo, hi, out, |i, _| i)
    }

    /// [`SpatialIndex::box_candidates`] with the entry of `items` that listed each (one of
    /// them, for an obstacle in several cells): `id << 32 | entry` (entry `u32::MAX` for a
    /// large obstacle; [`candidate_entry`], [`SpatialIndex::item_circle`]), by increasing
    /// obstacle, each once.
    pub fn box_listed<'a>(&self, lo: Vec2, hi: Vec2, out: &'a mut Candidates<u64>) -> Option<&'a [u64]> {
        self.gather(lo, hi, out, |i, entry| (i as u64) << 32 | entry as u64)
    }

    /// The box queries' gathering: `make(obstacle, entry)` for every entry of the cells
    /// meeting the box and every large obstacle (entry `u32::MAX`), sorted, each obstacle once.
    #[inline(always)]
    fn gather<'a, T: Candidate>(&self, lo: Vec2, hi: Vec2, out: &'a mut Candidates<T>, make: impl Fn(u32, u32) -> T) -> Option<&'a [T]> {
        out.clear();
        let block @ (x0, x1, y0, y1) = self.cell_block(lo, hi, 0);
        if x0 <= x1 && y0 <= y1 {
            if self.spans_quarter(block) {
                return None;
            }
            for y in y0..=y1 {
                let r = self.row_entries(y, x0, x1);
                for (k, &i) in self.items[r.clone()].iter().enumerate() {
                    out.push(make(i, (r.start + k) as u32));
                }
            }
        }
        for &i in &self.large {
            out.push(make(i, u32::MAX));
        }
        out.sort_dedup();
        Some(out.as_slice())
    }

    /// Visit the static obstacles outward from the box `[lo, hi]`, ring of cells by ring of
    /// cells (the large ones first), until every obstacle not yet visited is proved farther
    /// from the box than the cutoff: `visit(i)` returns the current cutoff distance (from the
    /// box; +∞ to go on). With `skip_box`, the cells meeting the box itself are not visited
    /// (the caller has seen their obstacles, e.g. through [`SpatialIndex::box_candidates`]);
    /// `cutoff` is the cutoff before the first visit.
    pub fn expand(&self, lo: Vec2, hi: Vec2, skip_box: bool, cutoff: f64, mut visit: impl FnMut(u32) -> f64) {
        let cutoff = std::cell::Cell::new(cutoff);
        self.rings(
            lo,
            hi,
            skip_box,
            |items, _| items.iter().for_each(|&i| cutoff.set(visit(i))),
            |seen_lo, seen_hi| self.unseen_beyond(lo, hi, seen_lo, seen_hi) > cutoff.get(),
        );
    }

    /// How far from the box `[lo, hi]` everything outside the block of cells seen
    /// `[seen_lo, seen_hi]` lies, at least (the margin taken off): the ring searches' stop.
    #[inline]
    fn unseen_beyond(&self, lo: Vec2, hi: Vec2, seen_lo: Vec2, seen_hi: Vec2) -> f64 {
        (lo.x - seen_lo.x).min(seen_hi.x - hi.x).min(lo.y - seen_lo.y).min(seen_hi.y - hi.y) - 2.0 * self.margin
    }

    /// [`SpatialIndex::expand`] with each entry's box ([`SpatialIndex::keep_item_boxes`];
    /// `None` for a large obstacle or when no boxes were kept): `visit(i, box)`.
    pub fn expand_boxed(&self, lo: Vec2, hi: Vec2, skip_box: bool, cutoff: f64, mut visit: impl FnMut(u32, Option<&ItemBox>) -> f64) {
        let cutoff = std::cell::Cell::new(cutoff);
        self.rings(
            lo,
            hi,
            skip_box,
            |items, start| match start.and_then(|s| self.item_boxes.get(s..s + items.len())) {
                Some(boxes) => items.iter().zip(boxes).for_each(|(&i, b)| cutoff.set(visit(i, Some(b)))),
                None => items.iter().for_each(|&i| cutoff.set(visit(i, None))),
            },
            |seen_lo, seen_hi| self.unseen_beyond(lo, hi, seen_lo, seen_hi) > cutoff.get(),
        );
    }

    /// [`SpatialIndex::expand`] with each entry's circle ([`SpatialIndex::item_circle`]; `None`
    /// for another shape or a large obstacle): `visit(i, circle)`.
    pub fn expand_listed(&self, lo: Vec2, hi: Vec2, skip_box: bool, cutoff: f64, mut visit: impl FnMut(u32, Option<Circle>) -> f64) {
        let cutoff = std::cell::Cell::new(cutoff);
        self.rings(
            lo,
            hi,
            skip_box,
            #[inline(always)]
            |items, start| {
                for (k, &i) in items.iter().enumerate() {
                    cutoff.set(visit(i, start.and_then(|s| self.item_circle((s + k) as u32))));
                }
            },
            |seen_lo, seen_hi| self.unseen_beyond(lo, hi, seen_lo, seen_hi) > cutoff.get(),
        );
    }

    /// The ring search behind [`SpatialIndex::expand`] and its variants, its rule to stop
    /// apart: visit the grid's obstacles (each cell's entries with where they start in
    /// `items`; the large ones with `None`) ring of cells by ring of cells outward from the box `[lo, hi]` (the
    /// large ones first, unless `skip_box`, which also skips the cells meeting the box), and
    /// after each ring ask `done(seen_lo, seen_hi)`, the block of cells seen so far (every
    /// obstacle not visited lies outside it, farther than the margin); stops when it says so
    /// or the whole grid is seen. An obstacle may be visited more than once.
    fn rings(&self, lo: Vec2, hi: Vec2, skip_box: bool, mut visit: impl FnMut(&[u32], Option<usize>), mut done: impl FnMut(Vec2, Vec2) -> bool) {
        if !skip_box {
            visit(&self.large, None);
        }
        let (bx0, by0) = self.cell_of(lo - Vec2::new(self.margin, self.margin));
        let (bx1, by1) = self.cell_of(hi + Vec2::new(self.margin, self.margin));
        let (gx, gy) = (self.nx - 1, self.ny - 1);
        // Rings before this one do not meet the grid.
        let k_first = 0.max(bx0 - gx).max(-bx1).max(by0 - gy).max(-by1);
        let mut k = if skip_box { k_first.max(1) } else { k_first };
        loop {
            // The cells of ring k (Chebyshev distance k from the box's cells), within the grid.
            let (rx0, rx1, ry0, ry1) = (bx0 - k, bx1 + k, by0 - k, by1 + k);
            let (cx0, cx1) = (rx0.max(0), rx1.min(gx));
            let mut ring = |x: i64, y: i64| self.visit_cell(x, y, &mut visit);
            if k == 0 {
                for y in ry0.max(0)..=ry1.min(gy) {
                    for x in cx0..=cx1 {
                        ring(x, y);
                    }
                }
            } else {
                for y in [ry0, ry1] {
                    if (0..=gy).contains(&y) {
                        for x in cx0..=cx1 {
                            ring(x, y);
                        }
                    }
                }
                for x in [rx0, rx1] {
                    if (0..=gx).contains(&x) {
                        for y in (ry0 + 1).max(0)..=(ry1 - 1).min(gy) {
                            ring(x, y);
                        }
                    }
                }
            }
            if rx0 <= 0 && ry0 <= 0 && rx1 >= gx && ry1 >= gy {
                return; // the whole grid is seen
            }
            let (o, s) = (self.origin, self.cell);
            let seen_lo = Vec2::new(o.x + rx0 as f64 * s, o.y + ry0 as f64 * s);
            let seen_hi = Vec2::new(o.x + (rx1 + 1) as f64 * s, o.y + (ry1 + 1) as f64 * s);
            if done(seen_lo, seen_hi) {
                return;
            }
            k += 1;
        }
    }

    /// The rows of cells meeting the box `[lo, hi]` (inflated by the margin) grown by `grow`
    /// cells on every side (`grow` taken in 0..=16), clamped to the grid: for each row, where
    /// its cells' entries in `starts` begin and end (`items[starts[b]..starts[e]]` is what the
    /// row's cells list). Nothing when that block misses the grid or has more than
    /// [`PREFETCH_MAX_CELLS`] cells.
    #[inline(always)]
    fn block_rows(&self, lo: Vec2, hi: Vec2, grow: i64) -> impl Iterator<Item = (usize, usize)> + '_ {
        let (x0, x1, y0, y1) = self.cell_block(lo, hi, grow.clamp(0, 16));
        let rows = if x0 <= x1 && y0 <= y1 && (x1 - x0 + 1) * (y1 - y0 + 1) <= PREFETCH_MAX_CELLS { y0..y1 + 1 } else { 0..0 };
        rows.map(move |y| ((y * self.nx + x0) as usize, (y * self.nx + x1) as usize + 1))
    }

    /// The entries of `items` that a row of [`SpatialIndex::block_rows`] lists.
    #[inline]
    fn row_items(&self, (b, e): (usize, usize)) -> std::ops::Range<usize> {
        self.starts[b] as usize..self.starts[e] as usize
    }

    /// Prefetch, stage 1 of 3: hint the processor to load the row starts of the cells of
    /// [`SpatialIndex::block_rows`]`(lo, hi, grow)`. The three stages, issued for a query a few
    /// queries ahead of the one being answered (stage 1 for the third next, 2 for the second,
    /// 3 for the next), let queries at unrelated places of a world larger than the caches
    /// overlap their cache misses (each stage reads only what the one before loaded); they
    /// change no result.
    #[inline]
    pub fn prefetch_rows(&self, lo: Vec2, hi: Vec2, grow: i64) {
        for (b, e) in self.block_rows(lo, hi, grow) {
            prefetch(&self.starts[b]);
            prefetch(&self.starts[e]);
        }
    }

    /// Prefetch, stage 2 of 3 (after [`SpatialIndex::prefetch_rows`] for the same block): hint
    /// the processor to load those cells' lists and the circles kept beside them.
    #[inline]
    pub fn prefetch_lists(&self, lo: Vec2, hi: Vec2, grow: i64) {
        for row in self.block_rows(lo, hi, grow) {
            let r = self.row_items(row);
            if r.is_empty() {
                continue;
            }
            prefetch_lines(&self.items, r.clone());
            if !self.item_circles.is_empty() {
                prefetch_lines(&self.item_circles, r);
            }
        }
    }

    /// Prefetch, stage 3 of 3 (after [`SpatialIndex::prefetch_lists`] for the same block):
    /// every obstacle those cells list, for the caller to hint (an obstacle in several cells
    /// comes once per cell; the large ones, in no cell, are not listed). Not needed for a grid
    /// that keeps its circles ([`SpatialIndex::keeps_circles`]: stage 2 loaded them).
    #[inline]
    pub fn listed(&self, lo: Vec2, hi: Vec2, grow: i64, mut visit: impl FnMut(u32)) {
        for row in self.block_rows(lo, hi, grow) {
            self.items[self.row_items(row)].iter().for_each(|&i| visit(i));
        }
    }

    /// Visit the static obstacles whose box may come within `reach` of the segment `[a, b]`
    /// (the large ones first, then those of every cell meeting the segment's
    /// `reach`-neighbourhood, column of cells by column); `visit(i)` returns false to stop,
    /// and then so does this (false). An obstacle may be visited more than once (once per
    /// cell); every static obstacle not visited is farther than `reach` plus the margin from
    /// the segment.
    pub fn segment_candidates(&self, a: Vec2, b: Vec2, reach: f64, mut visit: impl FnMut(u32) -> bool) -> bool {
        if !self.large.iter().all(|&i| visit(i)) {
            return false;
        }
        let m = reach + 2.0 * self.margin;
        let col = |v: f64| self.cell_of(Vec2::new(v, self.origin.y)).0;
        let row = |v: f64| self.cell_of(Vec2::new(self.origin.x, v)).1;
        let (x0, x1) = (col(a.x.min(b.x) - m).max(0), col(a.x.max(b.x) + m).min(self.nx - 1));
        let d = b - a;
        for x in x0..=x1 {
            // The part of the segment within `m` of the column (in x), then its rows.
            let (u0, u1) = (self.origin.x + x as f64 * self.cell - m, self.origin.x + (x + 1) as f64 * self.cell + m);
            let (t0, t1) = if d.x == 0.0 {
                (0.0, 1.0)
            } else {
                let (u, v) = ((u0 - a.x) / d.x, (u1 - a.x) / d.x);
                (u.min(v).max(0.0), u.max(v).min(1.0))
            };
            if t0 > t1 {
                continue;
            }
            let (ya, yb) = (a.y + d.y * t0, a.y + d.y * t1);
            for y in row(ya.min(yb) - m).max(0)..=row(ya.max(yb) + m).min(self.ny - 1) {
                if !self.cell_items(x, y).iter().all(|&i| visit(i)) {
                    return false;
                }
            }
        }
        true
    }
}

/// The lazily built index of a world, shared by its clones; equal for any two worlds (it is
/// derived from the obstacles, which `World`'s equality compares).
#[derive(Clone, Default)]
pub struct IndexCache(std::sync::Arc<std::sync::OnceLock<Option<SpatialIndex>>>);

impl PartialEq for IndexCache {
    fn eq(&self, _: &Self) -> bool {
        true
    }
}

impl std::fmt::Debug for IndexCache {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(if self.0.get().is_some_and(Option::is_some) { "IndexCache(built)" } else { "IndexCache" })
    }
}

impl IndexCache {
    /// A cache that never builds (the plain loops).
    fn disabled() -> Self {
        let cell = std::sync::OnceLock::new();
        let _ = cell.set(None);
        IndexCache(std::sync::Arc::new(cell))
    }
}

impl World {
    /// The same world queried without the spatial index (every query loops over every
    /// obstacle): the reference the index is tested and measured against.
    pub fn unindexed(mut self) -> World {
        self.index = IndexCache::disabled();
        self
    }

    /// The spatial index of the static obstacles, built at the first call; `None` for a world
    /// of fewer than [`MIN_INDEXED`] static obstacles (loop over them), or one whose obstacles
    /// or motions were replaced after the index was built.
    #[inline]
    pub fn spatial_index(&self) -> Option<&SpatialIndex> {
        if self.obstacles.len() < MIN_INDEXED {
            return None;
        }
        self.index
            .0
            .get_or_init(|| {
                // Many static obstacles, or many moving ones (binned per window of time by the
                // pose cache, through this index's moving list).
                let statics = (0..self.obstacles.len()).filter(|&i| self.motion(i).is_none()).count();
                let moving = self.obstacles.len() - statics;
                (statics >= MIN_INDEXED || moving >= super::MIN_MOVING_INDEXED).then(|| SpatialIndex::build(self))
            })
            .as_ref()
            .filter(|ix| ix.fits(self))
    }
}

#[cfg(test)]
mod tests {
    use super::{bin_counted, bin_sorted, floor_clamped, FAR};

    /// The cell arithmetic's floor is `f64::floor`'s, clamped: random values at every scale,
    /// integers and their neighbours, both zeros, the extremes, NaN.
    #[test]
    fn floor_clamped_is_floor() {
        let mut rng = ChaCha8Rng::seed_from_u64(3);
        let mut values =
            vec![0.0, -0.0, 0.5, -0.5, 1.0, -1.0, f64::MIN_POSITIVE, -f64::MIN_POSITIVE, f64::MAX, f64::MIN, f64::INFINITY, f64::NEG_INFINITY, f64::NAN];
        for e in -60..80 {
            let x = 2f64.powi(e);
            values.extend([x, -x, x.next_up(), x.next_down(), -x.next_up(), -x.next_down(), (FAR as f64) * x]);
        }
        values.extend((0..100_000).map(|_| rng.random_range(-1e6..1e6) * 10f64.powi(rng.random_range(-8..16))));
        values.extend((0..10_000).map(|_| rng.random_range(-1000i64..1000) as f64));
        for v in values {
            assert_eq!(floor_clamped(v), (v.floor() as i64).clamp(-FAR, FAR), "{v:e}");
        }
    }
    use rand::{Rng, SeedableRng};
    use rand_chacha::ChaCha8Rng;

    /// The radix sort gives the counting pass's rows: random ranges (some not binned) on
    /// grids of one to 2²⁰ cells, ids increasing with gaps.
    #[test]
    fn sorted_binning_is_the_counted_binning() {
        let mut rng = ChaCha8Rng::seed_from_u64(12);
        for (nx, ny, n) in [(1i64, 1i64, 5usize), (3, 1, 40), (7, 5, 300), (64, 64, 5000), (1024, 1024, 70_000), (2048, 513, 20_000)] {
            let mut ids = Vec::with_capacity(n);
            let mut ranges = Vec::with_capacity(n);
            let mut total = 0usize;
            for k in 0..n {
                ids.push(3 * k + rng.random_range(0..3));
                if rng.random_range(0..10) == 0 {
                    ranges.push(None);
                    continue;
                }
                let (x0, y0) = (rng.random_range(0..nx), rng.random_range(0..ny));
                let (x1, y1) = ((x0 + rng.random_range(0..3)).min(nx - 1), (y0 + rng.random_range(0..3)).min(ny - 1));
                total += ((x1 - x0 + 1) * (y1 - y0 + 1)) as usize;
                ranges.push(Some((x0, x1, y0, y1)));
            }
            let ncells = (nx * ny) as usize;
            assert_eq!(bin_sorted(&ranges, &ids, nx, ncells, total), bin_counted(&ranges, &ids, nx, ncells), "{nx} x {ny}, {n} boxes");
        }
    }
}
