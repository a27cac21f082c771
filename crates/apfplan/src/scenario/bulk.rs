//! Obstacles from flat arrays (numpy arrays through the bindings): a scenario of a million
//! obstacles without one object per obstacle or a text round trip. The specs built here are
//! the ones the file reader would build, so validation, its errors (`obstacles[i]...`) and
//! `to_yaml` are the same.

use super::schema::{ObstacleSpec, ScenarioSpec, ShapeKind};
use super::{FileSource, Scenario, ScenarioError};
use serde_saphyr::{Location, Spanned};

/// Obstacle kinds in [`BulkObstacles::kinds`].
pub const BULK_CIRCLE: u8 = 0;
pub const BULK_RECTANGLE: u8 = 1;
pub const BULK_POLYGON: u8 = 2;
pub const BULK_TRIANGLE: u8 = 3;

/// Obstacles as flat arrays, in the order of `kinds` (one entry per obstacle): the k-th
/// circle is `circles[3k..3k + 3]` (cx, cy, r), the k-th rectangle `rectangles[5k..5k + 5]`
/// (cx, cy, width, height, angle in degrees), the k-th polygon or triangle has the vertices
/// `vertices[2·offsets[k]..2·offsets[k + 1]]` (x, y pairs; `offsets` starts at 0 and has one
/// entry more than there are polygons and triangles).
#[derive(Clone, Copy, Debug, Default)]
pub struct BulkObstacles<'a> {
    pub kinds: &'a [u8],
    pub circles: &'a [f64],
    pub rectangles: &'a [f64],
    pub vertices: &'a [f64],
    pub offsets: &'a [u64],
    /// `(obstacle index, name)` of the named obstacles.
    pub names: &'a [(usize, String)],
}

fn spanned(o: ObstacleSpec) -> Spanned<ObstacleSpec> {
    Spanned::new(o, Location::UNKNOWN, Location::UNKNOWN)
}

fn blank(shape: ShapeKind) -> ObstacleSpec {
    ObstacleSpec { shape, name: None, center: None, radius: None, size: None, angle: None, vertices: None, motion: None }
}

impl BulkObstacles<'_> {
    /// The obstacles' specs, as a file would give them (a rectangle's angle 0 is left out,
    /// as a file leaves it out); the array lengths are checked here, the values by
    /// validation.
    pub fn specs(&self) -> Result<Vec<Spanned<ObstacleSpec>>, ScenarioError> {
        let count = |k: u8| self.kinds.iter().filter(|&&x| x == k).count();
        let (nc, nr, np) = (count(BULK_CIRCLE), count(BULK_RECTANGLE), count(BULK_POLYGON) + count(BULK_TRIANGLE));
        if let Some(i) = self.kinds.iter().position(|&k| k > BULK_TRIANGLE) {
            return Err(ScenarioError::new(format!("obstacles[{i}]"), format!("unknown obstacle kind {}", self.kinds[i])));
        }
        if self.circles.len() != 3 * nc {
            return Err(ScenarioError::new("obstacles", format!("circles (cx, cy, r): {} numbers for {nc} circles", self.circles.len())));
        }
        if self.rectangles.len() != 5 * nr {
            return Err(ScenarioError::new("obstacles", format!("rectangles (cx, cy, w, h, angle): {} numbers for {nr} rectangles", self.rectangles.len())));
        }
        let nv = self.vertices.len() / 2;
        let offsets_ok = self.offsets.len() == np + 1
            && self.offsets[0] == 0
            && self.offsets.windows(2).all(|w| w[0] <= w[1])
            && self.offsets[np] as usize == nv
            && self.vertices.len().is_multiple_of(2);
        if !offsets_ok {
            return Err(ScenarioError::new(
                "obstacles",
                format!("polygon offsets must rise from 0 to the {nv} vertices, one more than the {np} polygons; got {} offsets", self.offsets.len()),
            ));
        }
        let (mut c, mut r, mut p) = (0, 0, 0);
        let mut out = Vec::with_capacity(self.kinds.len());
        for &k in self.kinds {
            let spec = match k {
                BULK_CIRCLE => {
                    let v = &self.circles[3 * c..3 * c + 3];
                    c += 1;
                    ObstacleSpec { center: Some([v[0], v[1]]), radius: Some(v[2]), ..blank(ShapeKind::Circle) }
                }
                BULK_RECTANGLE => {
                    let v = &self.rectangles[5 * r..5 * r + 5];
                    r += 1;
                    ObstacleSpec { center: Some([v[0], v[1]]), size: Some([v[2], v[3]]), angle: (v[4] != 0.0).then_some(v[4]), ..blank(ShapeKind::Rectangle) }
                }
                _ => {
                    let (a, b) = (self.offsets[p] as usize, self.offsets[p + 1] as usize);
                    p += 1;
                    let vertices = self.vertices[2 * a..2 * b].chunks_exact(2).map(|q| [q[0], q[1]]).collect();
                    ObstacleSpec { vertices: Some(vertices), ..blank(if k == BULK_TRIANGLE { ShapeKind::Triangle } else { ShapeKind::Polygon }) }
                }
            };
            out.push(spanned(spec));
        }
        for (i, name) in self.names {
            match out.get_mut(*i) {
                Some(o) => o.value.name = Some(name.clone()),
                None => return Err(ScenarioError::new("obstacles", format!("a name for obstacle {i}, but there are {} obstacles", out.len()))),
            }
        }
        Ok(out)
    }
}

impl Scenario {
    /// A scenario from a spec without obstacles (`header`: workspace, robot, planner, map,
    /// ...) and obstacles from arrays, validated as a file is; map files come from `files`.
    pub fn from_arrays(mut header: ScenarioSpec, obstacles: &BulkObstacles, files: &dyn FileSource) -> Result<Scenario, ScenarioError> {
        if !header.obstacles.is_empty() {
            return Err(ScenarioError::new("obstacles", "given both in the header and as arrays"));
        }
        header.obstacles = obstacles.specs()?;
        Scenario::from_spec_with(header, files, None)
    }
}
