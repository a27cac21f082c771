//! 8-connected grid A* with octile costs on a conservative occupancy grid.

use crate::geometry::Vec2;
use crate::world::World;
use std::cmp::Ordering;
use std::collections::BinaryHeap;

/// Grid A* parameters.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GridAstarParams {
    /// Cell size; 0 picks the workspace diagonal / 400. Coarsened to keep the grid within
    /// [`MAX_GRID_CELLS`].
    pub cell: f64,
}

/// An open-list entry of a best-first search over integer vertices: (estimated total
/// length, vertex), popped from a [`std::collections::BinaryHeap`] smallest length first, then
/// lowest vertex (a deterministic order; grid A* and Theta* share it).
#[derive(PartialEq)]
pub(crate) struct Node<I>(pub f64, pub I);
impl<I: Ord> Eq for Node<I> {}
impl<I: Ord> PartialOrd for Node<I> {
    fn partial_cmp(&self, o: &Self) -> Option<Ordering> {
        Some(self.cmp(o))
    }
}
impl<I: Ord> Ord for Node<I> {
    fn cmp(&self, o: &Self) -> Ordering {
        o.0.total_cmp(&self.0).then(o.1.cmp(&self.1))
    }
}

/// Most cells of the grid: a finer cell asked for on a larger workspace is coarsened.
pub const MAX_GRID_CELLS: usize = 1 << 21;

/// A path from `start` to `goal` for a disc of `radius` (obstacles at rest), through the
/// centres of free cells, or `None`. A cell is free when the clearance at its centre exceeds
/// half its diagonal, so every move between neighbouring free cells is collision-free.
pub fn grid_astar(world: &World, start: Vec2, goal: Vec2, radius: f64, params: GridAstarParams) -> Option<Vec<Vec2>> {
    let mut cell = if params.cell > 0.0 { params.cell } else { world.diagonal() / 400.0 };
    let size = world.hi - world.lo;
    // Bounded memory (17 bytes a cell) and time: on a workspace too large for the cell size
    // (a fine map in wide bounds), coarser cells, at most MAX_GRID_CELLS of them.
    let least = (size.x * size.y / MAX_GRID_CELLS as f64).sqrt();
    if cell < least {
        cell = least;
    }
    if !(cell.is_finite() && cell > 0.0) {
        return None;
    }
    let (nx, ny) = (((size.x / cell).ceil() as usize).max(1), ((size.y / cell).ceil() as usize).max(1));
    let centre = |i: usize| world.lo + Vec2::new((i % nx) as f64 + 0.5, (i / nx) as f64 + 0.5) * cell;
    let margin = cell * std::f64::consts::FRAC_1_SQRT_2;
    let free: Vec<bool> = (0..nx * ny)
        .map(|i| {
            let c = centre(i);
            world.contains_disc(c, radius + margin) && world.clearance(c, radius).0 > margin
        })
        .collect();
    let index = |p: Vec2| {
        let x = (((p.x - world.lo.x) / cell).floor() as isize).clamp(0, nx as isize - 1) as usize;
        let y = (((p.y - world.lo.y) / cell).floor() as isize).clamp(0, ny as isize - 1) as usize;
        y * nx + x
    };
    // Start and goal join the grid at the nearest free cell they can see.
    let attach = |p: Vec2| -> Option<usize> {
        let i0 = index(p);
        let (x0, y0) = ((i0 % nx) as isize, (i0 / nx) as isize);
        let mut best: Option<(f64, usize)> = None;
        for dy in -2..=2 {
            for dx in -2..=2 {
                let (x, y) = (x0 + dx, y0 + dy);
                if x < 0 || y < 0 || x >= nx as isize || y >= ny as isize {
                    continue;
                }
                let i = y as usize * nx + x as usize;
                if free[i] && world.swept_contact(p, centre(i), radius).is_none() {
                    let d = p.distance(centre(i));
                    if best.is_none_or(|(bd, _)| d < bd) {
                        best = Some((d, i));
                    }
                }
            }
        }
        best.map(|(_, i)| i)
    };
    let (s, g) = (attach(start)?, attach(goal)?);
    let cells = astar_cells(&free, nx, s, g, cell)?;
    let mut path = vec![start];
    path.extend(cells.iter().rev().map(|&i| centre(i)));
    path.push(goal);
    path.dedup();
    Some(path)
}

/// Octile A* from cell `s` to cell `g` over the free cells of a grid `nx` cells wide: the
/// cells of the path from `g` back to `s`.
fn astar_cells(free: &[bool], nx: usize, s: usize, g: usize, cell: f64) -> Option<Vec<usize>> {
    let ny = free.len() / nx;
    let h = |i: usize| {
        let (dx, dy) = (((i % nx) as f64 - (g % nx) as f64).abs(), ((i / nx) as f64 - (g / nx) as f64).abs());
        cell * (dx.max(dy) + (std::f64::consts::SQRT_2 - 1.0) * dx.min(dy))
    };
    let mut cost = vec![f64::INFINITY; nx * ny];
    let mut prev = vec![usize::MAX; nx * ny];
    let mut heap = BinaryHeap::new();
    cost[s] = 0.0;
    heap.push(Node(h(s), s));
    while let Some(Node(_, u)) = heap.pop() {
        if u == g {
            break;
        }
        let (ux, uy) = ((u % nx) as isize, (u / nx) as isize);
        for (dx, dy) in [(-1, 0), (1, 0), (0, -1), (0, 1), (-1, -1), (-1, 1), (1, -1), (1, 1)] {
            let (x, y) = (ux + dx, uy + dy);
            if x < 0 || y < 0 || x >= nx as isize || y >= ny as isize {
                continue;
            }
            let v = y as usize * nx + x as usize;
            if !free[v] {
                continue;
            }
            let step = if dx != 0 && dy != 0 { cell * std::f64::consts::SQRT_2 } else { cell };
            let c = cost[u] + step;
            if c < cost[v] {
                cost[v] = c;
                prev[v] = u;
                heap.push(Node(c + h(v), v));
            }
        }
    }
    if !cost[g].is_finite() {
        return None;
    }
    let mut cells = vec![g];
    while *cells.last().unwrap() != s {
        cells.push(prev[*cells.last().unwrap()]);
    }
    Some(cells)
}
