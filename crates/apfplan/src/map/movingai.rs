//! The MovingAI benchmark formats (Sturtevant, "Benchmarks for Grid-Based Pathfinding",
//! 2012): `.map` (`type octile`, `height H`, `width W`, `map`, then H rows of W characters,
//! row 0 at the TOP) and `.scen` (`version 1`, then one problem per line, 9 tab-separated
//! fields: bucket, map, map width, map height, start x, start y, goal x, goal y, optimal
//! length). `.`, `G` and `S` are passable; `@`, `O`, `T` and `W` (water) are blocked.
//!
//! A cell (x, y) of a map with resolution `res` has its centre at
//! ((x + 0.5)·res, (H − y − 0.5)·res): the grid's lower-left corner is the origin, y up.

use super::{MapError, OccupancyGrid};
use crate::geometry::Vec2;

fn passable(c: u8) -> Option<bool> {
    match c {
        b'.' | b'G' | b'S' => Some(true),
        b'@' | b'O' | b'T' | b'W' => Some(false),
        _ => None,
    }
}

/// Parse a `.map` file into a grid with cells of side `resolution` and its lower-left corner
/// at `origin`.
pub fn parse_movingai_map(text: &str, resolution: f64, origin: Vec2) -> Result<OccupancyGrid, MapError> {
    let mut lines = text.lines().enumerate().map(|(i, l)| (i as u64 + 1, l.trim_end_matches('\r')));
    let mut header = |key: &str| -> Result<(u64, String), MapError> {
        let (n, l) = lines.next().ok_or_else(|| MapError::new(0, "", format!("the file ends before `{key}`")))?;
        let mut parts = l.split_whitespace();
        if parts.next() != Some(key) {
            return Err(MapError::new(n, "", format!("expected `{key}`, got `{}`", l.trim())));
        }
        Ok((n, parts.collect::<Vec<_>>().join(" ")))
    };
    let (n, kind) = header("type")?;
    if kind != "octile" {
        return Err(MapError::new(n, "type", format!("expected `octile`, got `{kind}`")));
    }
    let mut dim = |key: &str| -> Result<usize, MapError> {
        let (n, v) = header(key)?;
        match v.parse::<usize>() {
            Ok(x) if x > 0 && x <= super::MAX_SIDE => Ok(x),
            _ => Err(MapError::new(n, key, format!("must be a whole number from 1 to {}, got `{v}`", super::MAX_SIDE))),
        }
    };
    let height = dim("height")?;
    let width = dim("width")?;
    if width * height > super::MAX_CELLS {
        return Err(MapError::new(0, "", format!("the map is too large ({width} x {height} cells; at most {})", super::MAX_CELLS)));
    }
    header("map")?;
    // Rows are checked as they come; allocate no more than the text can fill.
    let mut cells = Vec::with_capacity((width * height).min(text.len()));
    let mut rows = 0;
    for (n, l) in lines {
        if rows == height {
            if l.trim().is_empty() {
                continue;
            }
            return Err(MapError::new(n, "", format!("more than the {height} rows of the header")));
        }
        let b = l.as_bytes();
        // A non-ASCII character is one unknown cell, not several bytes of a wrong length.
        if let Some((x, c)) = l.chars().enumerate().find(|(_, c)| !c.is_ascii()) {
            return Err(MapError::new(n, "", format!("row {rows}, column {x}: unknown cell `{c}` (passable: . G S; blocked: @ O T W)")));
        }
        if b.len() != width {
            return Err(MapError::new(n, "", format!("row {rows} has {} cells, expected {width}", b.len())));
        }
        for (x, &c) in b.iter().enumerate() {
            match passable(c) {
                Some(free) => cells.push(!free),
                None => {
                    let shown = l.chars().nth(x).unwrap_or('?');
                    return Err(MapError::new(n, "", format!("row {rows}, column {x}: unknown cell `{shown}` (passable: . G S; blocked: @ O T W)")));
                }
            }
        }
        rows += 1;
    }
    if rows < height {
        return Err(MapError::new(0, "", format!("the map has {rows} rows, expected {height}")));
    }
    OccupancyGrid::from_top_down(width, height, resolution, origin, 0.0, &cells)
}

/// One problem of a `.scen` file (cells counted as in the `.map`: x right, y DOWN from the top).
#[derive(Clone, Debug, PartialEq)]
pub struct ScenProblem {
    /// 1-based line in the `.scen` file.
    pub line: u64,
    pub bucket: u32,
    pub map: String,
    pub width: usize,
    pub height: usize,
    pub start: (usize, usize),
    pub goal: (usize, usize),
    /// Optimal octile length in cells (8-connected, no corner cutting).
    pub optimal: f64,
}

impl ScenProblem {
    /// World centre of cell `(x, y)` of the problem's map for a grid of `resolution` with its
    /// lower-left corner at `origin`: ((x + 0.5)·res, (H − y − 0.5)·res) + origin.
    pub fn cell_center(&self, cell: (usize, usize), resolution: f64, origin: Vec2) -> Vec2 {
        origin + Vec2::new((cell.0 as f64 + 0.5) * resolution, (self.height as f64 - cell.1 as f64 - 0.5) * resolution)
    }
}

/// Parse a `.scen` file: an optional `version 1` line (version 1.0 is accepted; a file
/// without a version line is the old version 0 format with the same fields), then problems.
pub fn parse_scen(text: &str) -> Result<Vec<ScenProblem>, MapError> {
    let mut out = Vec::new();
    for (i, raw) in text.lines().enumerate() {
        let n = i as u64 + 1;
        let l = raw.trim_end_matches('\r');
        if l.trim().is_empty() {
            continue;
        }
        if i == 0 && l.starts_with("version") {
            let v = l["version".len()..].trim();
            if v != "1" && v != "1.0" {
                return Err(MapError::new(n, "version", format!("unsupported .scen version `{v}` (this apfplan reads version 1)")));
            }
            continue;
        }
        let f: Vec<&str> = l.split('\t').collect();
        if f.len() != 9 {
            return Err(MapError::new(
                n,
                "",
                format!("expected 9 tab-separated fields (bucket, map, width, height, start x, start y, goal x, goal y, optimal), got {}", f.len()),
            ));
        }
        const NAMES: [&str; 9] = ["bucket", "map", "width", "height", "start x", "start y", "goal x", "goal y", "optimal"];
        let int = |k: usize| -> Result<usize, MapError> {
            f[k].trim().parse::<usize>().map_err(|_| MapError::new(n, NAMES[k], format!("must be a whole number >= 0, got `{}`", f[k])))
        };
        let bucket = u32::try_from(int(0)?).map_err(|_| MapError::new(n, "bucket", "is too large"))?;
        let (width, height) = (int(2)?, int(3)?);
        let start = (int(4)?, int(5)?);
        let goal = (int(6)?, int(7)?);
        let optimal: f64 = f[8].trim().parse().map_err(|_| MapError::new(n, "optimal", format!("must be a number, got `{}`", f[8])))?;
        if !(optimal.is_finite() && optimal >= 0.0) {
            return Err(MapError::new(n, "optimal", format!("must be a finite number >= 0, got {optimal}")));
        }
        for (name, (x, y)) in [("start", start), ("goal", goal)] {
            if x >= width || y >= height {
                return Err(MapError::new(n, name, format!("cell ({x}, {y}) is outside the {width} x {height} map")));
            }
        }
        out.push(ScenProblem { line: n, bucket, map: f[1].trim().to_string(), width, height, start, goal, optimal });
    }
    Ok(out)
}
