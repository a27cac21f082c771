//! An occupancy grid placed in the world: `width × height` square cells of side
//! `resolution`, row 0 at the BOTTOM (y up). In the map frame cell (i, j) covers
//! `[i·res, (i+1)·res] × [j·res, (j+1)·res]`; the map frame is the world frame rotated by
//! `yaw` about `origin` (the lower-left corner of the grid) — ROS map_server's convention.

use super::{MapError, MAX_RESOLUTION};
use crate::geometry::Vec2;
use crate::geometry::COORDINATE_LIMIT;

/// Largest number of cells on a side.
pub const MAX_SIDE: usize = 32_768;
/// Largest number of cells (the distance field takes 4 bytes per cell corner).
pub const MAX_CELLS: usize = 1 << 27;

/// Occupied / free cells and their placement.
#[derive(Clone, PartialEq)]
pub struct OccupancyGrid {
    width: usize,
    height: usize,
    resolution: f64,
    origin: Vec2,
    yaw: f64,
    /// Row-major, row 0 at the bottom.
    occupied: Vec<bool>,
    cos: f64,
    sin: f64,
}

impl core::fmt::Debug for OccupancyGrid {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        write!(
            f,
            "OccupancyGrid({}x{}, resolution {}, origin ({}, {}), yaw {}, {} occupied)",
            self.width,
            self.height,
            self.resolution,
            self.origin.x,
            self.origin.y,
            self.yaw,
            self.occupied_count()
        )
    }
}

impl OccupancyGrid {
    /// A grid from its cells (row-major, row 0 at the bottom). Errors on an empty or
    /// oversized grid, a cell count that does not match, or a bad resolution or placement.
    pub fn new(width: usize, height: usize, resolution: f64, origin: Vec2, yaw: f64, occupied: Vec<bool>) -> Result<Self, MapError> {
        Self::checked(width, height, resolution, origin, yaw, occupied).map_err(|message| MapError::new(0, "", message))
    }

    fn checked(width: usize, height: usize, resolution: f64, origin: Vec2, yaw: f64, occupied: Vec<bool>) -> Result<Self, String> {
        if width == 0 || height == 0 {
            return Err(format!("the grid is empty ({width} x {height} cells)"));
        }
        if width > MAX_SIDE || height > MAX_SIDE || width.saturating_mul(height) > MAX_CELLS {
            return Err(format!("the grid is too large ({width} x {height} cells; at most {MAX_SIDE} a side and {MAX_CELLS} cells)"));
        }
        if occupied.len() != width * height {
            return Err(format!("{} cells given for a {width} x {height} grid", occupied.len()));
        }
        if !(resolution.is_finite() && resolution > 0.0 && resolution <= MAX_RESOLUTION) {
            return Err(format!("resolution must be a finite number > 0, got {resolution}"));
        }
        if !(origin.is_finite() && origin.x.abs() <= COORDINATE_LIMIT && origin.y.abs() <= COORDINATE_LIMIT) {
            return Err(format!("origin must be finite (within ±{COORDINATE_LIMIT:e})"));
        }
        if !yaw.is_finite() {
            return Err(format!("yaw must be finite, got {yaw}"));
        }
        let (sin, cos) = if yaw == 0.0 { (0.0, 1.0) } else { yaw.sin_cos() };
        Ok(OccupancyGrid { width, height, resolution, origin, yaw, occupied, cos, sin })
    }

    /// A grid from rows written top row first (image order), as in image and MovingAI files.
    pub fn from_top_down(width: usize, height: usize, resolution: f64, origin: Vec2, yaw: f64, top_down: &[bool]) -> Result<Self, MapError> {
        if top_down.len() != width.saturating_mul(height) {
            return Err(MapError::new(0, "", format!("{} cells given for a {width} x {height} grid", top_down.len())));
        }
        let mut cells = Vec::with_capacity(top_down.len());
        for j in 0..height {
            let row = height - 1 - j;
            cells.extend_from_slice(&top_down[row * width..(row + 1) * width]);
        }
        OccupancyGrid::new(width, height, resolution, origin, yaw, cells)
    }

    #[inline]
    pub fn width(&self) -> usize {
        self.width
    }
    #[inline]
    pub fn height(&self) -> usize {
        self.height
    }
    #[inline]
    pub fn resolution(&self) -> f64 {
        self.resolution
    }
    #[inline]
    pub fn origin(&self) -> Vec2 {
        self.origin
    }
    /// Rotation of the map frame (radians, counter-clockwise).
    #[inline]
    pub fn yaw(&self) -> f64 {
        self.yaw
    }
    /// The cells, row-major, row 0 at the bottom.
    #[inline]
    pub fn cells(&self) -> &[bool] {
        &self.occupied
    }

    /// Whether cell (i, j) (column i, row j from the bottom) is occupied; outside is free.
    #[inline]
    pub fn is_occupied(&self, i: i64, j: i64) -> bool {
        i >= 0 && j >= 0 && (i as usize) < self.width && (j as usize) < self.height && self.occupied[j as usize * self.width + i as usize]
    }

    pub fn occupied_count(&self) -> usize {
        self.occupied.iter().filter(|&&o| o).count()
    }

    /// World point → grid coordinates in cell units (cell (i, j) is `[i, i+1] × [j, j+1]`).
    #[inline]
    pub fn to_grid(&self, p: Vec2) -> Vec2 {
        let d = p - self.origin;
        Vec2::new(self.cos * d.x + self.sin * d.y, -self.sin * d.x + self.cos * d.y) * (1.0 / self.resolution)
    }

    /// Grid coordinates (cell units) → world point.
    #[inline]
    pub fn to_world(&self, g: Vec2) -> Vec2 {
        let l = g * self.resolution;
        self.origin + Vec2::new(self.cos * l.x - self.sin * l.y, self.sin * l.x + self.cos * l.y)
    }

    /// A direction in grid coordinates → the same direction in the world (rotation only).
    #[inline]
    pub fn rotate_to_world(&self, v: Vec2) -> Vec2 {
        Vec2::new(self.cos * v.x - self.sin * v.y, self.sin * v.x + self.cos * v.y)
    }

    /// World centre of cell (i, j).
    pub fn cell_center(&self, i: usize, j: usize) -> Vec2 {
        self.to_world(Vec2::new(i as f64 + 0.5, j as f64 + 0.5))
    }

    /// The grid's four world corners, counter-clockwise from the origin.
    pub fn corners(&self) -> [Vec2; 4] {
        let (w, h) = (self.width as f64, self.height as f64);
        [Vec2::new(0.0, 0.0), Vec2::new(w, 0.0), Vec2::new(w, h), Vec2::new(0.0, h)].map(|g| self.to_world(g))
    }

    /// Axis-aligned world bounding box of the grid: the default workspace.
    pub fn extent(&self) -> (Vec2, Vec2) {
        let c = self.corners();
        let lo = c.iter().fold(Vec2::new(f64::INFINITY, f64::INFINITY), |a, p| Vec2::new(a.x.min(p.x), a.y.min(p.y)));
        let hi = c.iter().fold(Vec2::new(f64::NEG_INFINITY, f64::NEG_INFINITY), |a, p| Vec2::new(a.x.max(p.x), a.y.max(p.y)));
        (lo, hi)
    }
}
