//! The nearest edge of a polygon and the crossing-number parity of a point, in one pass over
//! the edges' chunks ([`EdgeChunk`]s, polygons of at least [`CHUNKED_MIN_EDGES`] edges): the
//! scalar loop (the reference) and a kernel over whole
//! chunks of [`LANES`] edges without a branch in its loop (a minimum per lane with the chunk it
//! came from, resolved into the first nearest edge after the loop; the parity as an exclusive
//! or; the last chunk's padding lanes give NaN distances, never the least, and no crossing),
//! which the compiler vectorises. On x86_64 the kernel is compiled a second time for AVX2 and
//! chosen at run time when the CPU has it; elsewhere (wasm32 included) the baseline build of
//! the same code runs.
//!
//! Exactness: every edge's squared distance and crossing are computed by the same operations
//! in the same order as the scalar loop (no fused multiply-add: Rust never contracts), and the
//! minimum, the first index where it is reached and the parity do not depend on the order the
//! edges are visited in, so the kernel returns the scalar loop's result bit for bit.

#[cfg(doc)]
use super::shape::CHUNKED_MIN_EDGES;
use super::{EdgeChunk, LANES};

/// The result of the pass: the least squared distance to an edge, the first edge reaching it
/// and whether the point is inside (the crossing number is odd).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct NearestEdge {
    pub dist_sq: f64,
    pub index: usize,
    pub inside: bool,
}

const START: NearestEdge = NearestEdge { dist_sq: f64::INFINITY, index: 0, inside: false };

/// Lane `l` of chunk `c`: (p − a) and the squared distance from p to the edge.
#[inline(always)]
fn lane_distance(px: f64, py: f64, c: &EdgeChunk, l: usize) -> (f64, f64, f64) {
    let (apx, apy) = (px - c.ax[l], py - c.ay[l]);
    // Two selects (NaN passes through), which vectorise.
    let t = ((apx * c.abx[l] + apy * c.aby[l]) * c.inv_len_sq[l]).clamp(0.0, 1.0);
    let (dx, dy) = (apx - c.abx[l] * t, apy - c.aby[l] * t);
    (apx, apy, dx * dx + dy * dy)
}

/// Does the ray from p toward +x cross the edge? It straddles the ray's line, and the
/// crossing is right of p when (p − a) × ab has the sign of ab.y.
#[inline(always)]
fn lane_straddles(py: f64, c: &EdgeChunk, l: usize) -> bool {
    (c.ay[l] > py) != (c.ay[l] + c.aby[l] > py)
}

#[inline(always)]
fn lane_crosses_right(apx: f64, apy: f64, c: &EdgeChunk, l: usize) -> bool {
    let cr = apx * c.aby[l] - apy * c.abx[l];
    (cr > 0.0) == (c.aby[l] < 0.0) && cr != 0.0
}

/// The scalar loop, one edge after the other (the first `n` lanes): the reference of the
/// kernel.
#[inline]
pub fn nearest_edge_scalar(px: f64, py: f64, chunks: &[EdgeChunk], n: usize) -> NearestEdge {
    let mut r = START;
    for (k, c) in chunks.iter().enumerate() {
        for l in 0..(n - k * LANES).min(LANES) {
            let (apx, apy, d_sq) = lane_distance(px, py, c, l);
            if d_sq < r.dist_sq {
                r.dist_sq = d_sq;
                r.index = k * LANES + l;
            }
            if lane_straddles(py, c, l) && lane_crosses_right(apx, apy, c, l) {
                r.inside = !r.inside;
            }
        }
    }
    r
}

/// The kernel: every chunk whole, the lanes side by side.
#[inline(always)]
fn lanes(px: f64, py: f64, chunks: &[EdgeChunk]) -> NearestEdge {
    let mut best = [f64::INFINITY; LANES];
    // The chunk where each lane's minimum was found, as a float (exact below 2^53; a float so
    // that its select has the width and kind of the minimum's).
    let mut chunk = [0.0f64; LANES];
    let mut parity = [0u64; LANES];
    for (k, c) in chunks.iter().enumerate() {
        let kf = k as f64;
        for l in 0..LANES {
            let (apx, apy, d_sq) = lane_distance(px, py, c, l);
            let nearer = d_sq < best[l];
            best[l] = if nearer { d_sq } else { best[l] };
            chunk[l] = if nearer { kf } else { chunk[l] };
            parity[l] ^= (lane_straddles(py, c, l) & lane_crosses_right(apx, apy, c, l)) as u64;
        }
    }
    // The first edge of least distance: the least value, on a tie the least index (a lane
    // that never found a finite distance holds +∞ and index l, which only wins when every
    // lane did so: then edge 0, as in the scalar loop).
    let mut r = START;
    for l in 0..LANES {
        let i = chunk[l] as usize * LANES + l;
        if best[l] < r.dist_sq || (best[l] == r.dist_sq && i < r.index) {
            r.dist_sq = best[l];
            r.index = i;
        }
        r.inside ^= parity[l] != 0;
    }
    r
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
fn lanes_avx2(px: f64, py: f64, chunks: &[EdgeChunk]) -> NearestEdge {
    lanes(px, py, chunks)
}

#[inline(never)]
fn lanes_baseline(px: f64, py: f64, chunks: &[EdgeChunk]) -> NearestEdge {
    lanes(px, py, chunks)
}

/// The nearest edge and the parity through the kernel: its AVX2 build where the CPU has it,
/// the baseline build otherwise (`baseline_only`: whatever the CPU has, for the property test
/// and the benchmark); the scalar loop's result either way.
#[inline]
pub fn nearest_edge(px: f64, py: f64, chunks: &[EdgeChunk], baseline_only: bool) -> NearestEdge {
    #[cfg(target_arch = "x86_64")]
    if !baseline_only && std::arch::is_x86_feature_detected!("avx2") {
        // SAFETY: the CPU has AVX2 (checked at run time just above).
        return unsafe { lanes_avx2(px, py, chunks) };
    }
    let _ = baseline_only;
    lanes_baseline(px, py, chunks)
}
