//! The timing examples' measurement (`bulk_cost.rs`, `index_compare.rs`), shared through
//! `#[path]`.

use std::time::Instant;

/// Run `f` `repeat` times (at least once); the least wall-clock seconds and the last result.
pub fn best<T>(repeat: usize, mut f: impl FnMut() -> T) -> (f64, T) {
    let mut out = None;
    let mut t_best = f64::INFINITY;
    for _ in 0..repeat.max(1) {
        let t = Instant::now();
        let v = f();
        t_best = t_best.min(t.elapsed().as_secs_f64());
        out = Some(v);
    }
    (t_best, out.expect("run at least once"))
}
