//! Many plans at once; in parallel with rayon when the `parallel` feature is on.

use crate::planner::{plan, PlanResult, Problem};

/// Plan every problem; results in input order. `threads = 0` uses all cores.
pub fn plan_many(problems: &[Problem], threads: usize) -> Vec<PlanResult> {
    #[cfg(feature = "parallel")]
    {
        use rayon::prelude::*;
        if threads != 1 {
            let run = || problems.par_iter().map(plan).collect();
            return match rayon::ThreadPoolBuilder::new().num_threads(threads).build() {
                Ok(pool) => pool.install(run),
                Err(_) => run(),
            };
        }
    }
    let _ = threads;
    problems.iter().map(plan).collect()
}
