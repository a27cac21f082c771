//! The benchmarks' fixed pseudo-random numbers (xorshift64, uniform in [0, 1)), shared by the
//! scenes through `#[path]`: a layout that never changes between runs or machines.

/// A generator of uniform numbers in [0, 1) seeded with `seed` (non-zero).
pub fn uniform(seed: u64) -> impl FnMut() -> f64 {
    let mut x = seed;
    move || {
        x ^= x << 13;
        x ^= x >> 7;
        x ^= x << 17;
        (x >> 11) as f64 / (1u64 << 53) as f64
    }
}
