//! Seeded generators of benchmark scenario families. The same family, seed and index give
//! the same scenario on every platform (ChaCha8). Every generated scenario is checked
//! solvable (a collision-free path exists for the robot radius, by the tangent visibility
//! graph) and carries its optimal length.

mod clutter;
mod cylinders;
mod families;

pub use families::Family;

use crate::scenario::{Scenario, ScenarioError};
use crate::shortest_path::{shortest_path, Bound};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use serde_json::{json, Value};

/// The random stream of scenario `index` of `family` with `seed`.
pub(crate) fn rng(family: Family, seed: u64, index: u64) -> ChaCha8Rng {
    let mut r = ChaCha8Rng::seed_from_u64(seed ^ (family as u64).wrapping_mul(0x9E37_79B9_7F4A_7C15));
    r.set_stream(index);
    r
}

/// Scenario `index` of `family` with `seed`: tries random draws until one is valid and
/// solvable (at most 200), then records its optimum.
pub fn generate(family: Family, seed: u64, index: u64) -> Result<Scenario, ScenarioError> {
    let mut r = rng(family, seed, index);
    for _ in 0..200 {
        let (mut spec, params) = family.draw(&mut r);
        spec["name"] = json!(format!("{}-{seed}-{index:04}", family.name()));
        let Ok(sc) = Scenario::from_text(&spec.to_string()) else { continue };
        let Some(upper) = shortest_path(&sc.world, sc.start, sc.goal, sc.radius, Bound::Upper) else { continue };
        let lower = shortest_path(&sc.world, sc.start, sc.goal, sc.radius, Bound::Lower).map_or(upper.length, |p| p.length);
        spec["benchmark"] = json!({
            "family": family.name(), "seed": seed, "index": index,
            "optimal_length": lower, "optimal_upper": upper.length, "params": params,
        });
        return Scenario::from_text(&spec.to_string());
    }
    Err(ScenarioError::new("generate", format!("no solvable {} scenario after 200 draws (seed {seed}, index {index})", family.name())))
}

/// `count` scenarios of a family, in order (in parallel with the `parallel` feature).
pub fn generate_many(family: Family, seed: u64, count: u64) -> Result<Vec<Scenario>, ScenarioError> {
    generate_range(family, seed, 0, count)
}

/// Scenarios `start .. start + count` of a family, in order: the same scenarios as those
/// indices of [`generate_many`], so a long series can be made in bounded memory, a chunk at a
/// time.
pub fn generate_range(family: Family, seed: u64, start: u64, count: u64) -> Result<Vec<Scenario>, ScenarioError> {
    let end = start.saturating_add(count);
    #[cfg(feature = "parallel")]
    {
        use rayon::prelude::*;
        (start..end).into_par_iter().map(|i| generate(family, seed, i)).collect()
    }
    #[cfg(not(feature = "parallel"))]
    {
        (start..end).map(|i| generate(family, seed, i)).collect()
    }
}

pub(crate) type Draw = (Value, Value);
