//! Obstacles from flat arrays (numpy arrays through the bindings): a scenario of a million
//! obstacles without one object per obstacle or a text round trip. The arrays are validated
//! and turned into shapes in one pass (no spec, string or path per obstacle) and kept in the
//! scenario; the specs the file reader would build are made from them only when asked for
//! (`to_yaml`, `to_json`, `with_settings`, [`Scenario::obstacle_specs`]). Validation, its
//! errors (`obstacles[i]...`) and `to_yaml` are those of the specs: a row that fails the fast
//! check is validated through its spec, which gives the file reader's error.

use super::schema::{ObstacleSpec, ScenarioSpec, ShapeKind};
use super::validate::{self, obstacle_shape};
use super::{FileSource, Scenario, ScenarioError};
use crate::geometry::{check_simple, Circle, Polygon, Shape, Vec2, COORDINATE_LIMIT};
use crate::yaml::{Location, Spanned};
use std::sync::Arc;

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

/// The arrays of [`BulkObstacles`], owned (what a scenario built from arrays keeps).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct BulkArrays {
    pub kinds: Vec<u8>,
    pub circles: Vec<f64>,
    pub rectangles: Vec<f64>,
    pub vertices: Vec<f64>,
    pub offsets: Vec<u64>,
    pub names: Vec<(usize, String)>,
}

impl BulkArrays {
    /// The arrays as [`BulkObstacles`].
    pub fn view(&self) -> BulkObstacles<'_> {
        BulkObstacles {
            kinds: &self.kinds,
            circles: &self.circles,
            rectangles: &self.rectangles,
            vertices: &self.vertices,
            offsets: &self.offsets,
            names: &self.names,
        }
    }
}

fn spanned(o: ObstacleSpec) -> Spanned<ObstacleSpec> {
    Spanned::new(o, Location::UNKNOWN, Location::UNKNOWN)
}

fn blank(shape: ShapeKind) -> ObstacleSpec {
    ObstacleSpec { shape, name: None, center: None, radius: None, size: None, angle: None, vertices: None, motion: None }
}

/// Within the coordinate limit (and so finite): what validation's `coordinate` accepts.
#[inline]
fn coordinate_ok(v: f64) -> bool {
    v.abs() <= COORDINATE_LIMIT
}

/// Positive and within the limit: what validation's `length` accepts.
#[inline]
fn length_ok(v: f64) -> bool {
    v > 0.0 && v <= COORDINATE_LIMIT
}

/// A rectangle's angle as its spec gives it (0 and -0 left out, read back as 0).
#[inline]
fn rectangle_angle(a: f64) -> Option<f64> {
    (a != 0.0).then_some(a)
}

impl<'a> BulkObstacles<'a> {
    /// The arrays, owned.
    pub fn to_owned(&self) -> BulkArrays {
        BulkArrays {
            kinds: self.kinds.to_vec(),
            circles: self.circles.to_vec(),
            rectangles: self.rectangles.to_vec(),
            vertices: self.vertices.to_vec(),
            offsets: self.offsets.to_vec(),
            names: self.names.to_vec(),
        }
    }

    /// The array lengths, the kinds, the offsets and the names' indices (the values are
    /// checked by [`BulkObstacles::shapes`]).
    pub fn check(&self) -> Result<(), ScenarioError> {
        let (mut nc, mut nr, mut np) = (0usize, 0usize, 0usize);
        for &k in self.kinds {
            match k {
                BULK_CIRCLE => nc += 1,
                BULK_RECTANGLE => nr += 1,
                BULK_POLYGON | BULK_TRIANGLE => np += 1,
                _ => {}
            }
        }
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
        if let Some((i, _)) = self.names.iter().find(|(i, _)| *i >= self.kinds.len()) {
            return Err(ScenarioError::new("obstacles", format!("a name for obstacle {i}, but there are {} obstacles", self.kinds.len())));
        }
        Ok(())
    }

    /// Each obstacle's rows in order: its kind and its numbers (a circle's 3, a rectangle's
    /// 5, a polygon's vertex pairs). The arrays must have passed [`BulkObstacles::check`].
    fn rows(&self) -> impl Iterator<Item = (u8, &'a [f64])> + 'a {
        let (circles, rectangles, vertices, offsets) = (self.circles, self.rectangles, self.vertices, self.offsets);
        let (mut c, mut r, mut p) = (0, 0, 0);
        self.kinds.iter().map(move |&k| match k {
            BULK_CIRCLE => {
                c += 3;
                (k, &circles[c - 3..c])
            }
            BULK_RECTANGLE => {
                r += 5;
                (k, &rectangles[r - 5..r])
            }
            _ => {
                let (a, b) = (offsets[p] as usize, offsets[p + 1] as usize);
                p += 1;
                (k, &vertices[2 * a..2 * b])
            }
        })
    }

    /// The spec of one obstacle from its rows (without its name).
    fn spec_of(k: u8, v: &[f64]) -> ObstacleSpec {
        match k {
            BULK_CIRCLE => ObstacleSpec { center: Some([v[0], v[1]]), radius: Some(v[2]), ..blank(ShapeKind::Circle) },
            BULK_RECTANGLE => {
                ObstacleSpec { center: Some([v[0], v[1]]), size: Some([v[2], v[3]]), angle: rectangle_angle(v[4]), ..blank(ShapeKind::Rectangle) }
            }
            _ => {
                let vertices = v.chunks_exact(2).map(|q| [q[0], q[1]]).collect();
                ObstacleSpec { vertices: Some(vertices), ..blank(if k == BULK_TRIANGLE { ShapeKind::Triangle } else { ShapeKind::Polygon }) }
            }
        }
    }

    /// The shape of one obstacle when its numbers pass validation's checks (the shape its
    /// spec gives), `None` otherwise.
    fn fast_shape(k: u8, v: &[f64]) -> Option<Shape> {
        match k {
            BULK_CIRCLE => {
                (coordinate_ok(v[0]) && coordinate_ok(v[1]) && length_ok(v[2])).then(|| Shape::Circle(Circle { center: Vec2::new(v[0], v[1]), radius: v[2] }))
            }
            BULK_RECTANGLE => {
                let angle = rectangle_angle(v[4]).unwrap_or(0.0);
                let ok = coordinate_ok(v[0]) && coordinate_ok(v[1]) && length_ok(v[2]) && length_ok(v[3]) && angle.is_finite();
                ok.then(|| Shape::Polygon(Box::new(Polygon::rectangle(Vec2::new(v[0], v[1]), [v[2], v[3]], angle))))
            }
            _ => {
                if (k == BULK_TRIANGLE && v.len() != 6) || !v.iter().all(|&x| coordinate_ok(x)) {
                    return None;
                }
                let pts: Vec<Vec2> = v.chunks_exact(2).map(|q| Vec2::new(q[0], q[1])).collect();
                check_simple(&pts).is_ok().then(|| Shape::Polygon(Box::new(Polygon::new(pts))))
            }
        }
    }

    /// Every obstacle's shape, validated as its spec would be (the first bad obstacle's
    /// error is its spec's). The arrays must have passed [`BulkObstacles::check`].
    pub fn shapes(&self) -> Result<Vec<Shape>, ScenarioError> {
        let mut out = Vec::with_capacity(self.kinds.len());
        for (i, (k, v)) in self.rows().enumerate() {
            let shape = match Self::fast_shape(k, v) {
                Some(s) => s,
                None => obstacle_shape(&format!("obstacles[{i}]"), &Self::spec_of(k, v))?,
            };
            out.push(shape);
        }
        Ok(out)
    }

    /// The obstacles' specs, as a file would give them (a rectangle's angle 0 is left out,
    /// as a file leaves it out); the array lengths are checked here, the values by
    /// validation.
    pub fn specs(&self) -> Result<Vec<Spanned<ObstacleSpec>>, ScenarioError> {
        self.check()?;
        let mut out: Vec<Spanned<ObstacleSpec>> = self.rows().map(|(k, v)| spanned(Self::spec_of(k, v))).collect();
        for (i, name) in self.names {
            out[*i].value.name = Some(name.clone());
        }
        Ok(out)
    }
}

impl Scenario {
    /// A scenario from a spec without obstacles (`header`: workspace, robot, planner, map,
    /// ...) and obstacles from arrays, validated as a file is; map files come from `files`.
    pub fn from_arrays(header: ScenarioSpec, obstacles: &BulkObstacles, files: &dyn FileSource) -> Result<Scenario, ScenarioError> {
        Scenario::from_bulk(header, obstacles.to_owned(), files)
    }

    /// [`Scenario::from_arrays`] from owned arrays (kept in the scenario without a copy).
    pub fn from_bulk(header: ScenarioSpec, obstacles: BulkArrays, files: &dyn FileSource) -> Result<Scenario, ScenarioError> {
        if !header.obstacles.is_empty() {
            return Err(ScenarioError::new("obstacles", "given both in the header and as arrays"));
        }
        let view = obstacles.view();
        view.check()?;
        let world = validate::build_world_with(&header, files, None, || view.shapes())?;
        let bulk = (!obstacles.kinds.is_empty()).then(|| Arc::new(obstacles));
        Scenario::finish(header, world, bulk)
    }
}
