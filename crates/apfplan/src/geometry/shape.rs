//! Obstacle shapes: discs and simple polygons (rectangles and triangles are polygons).

use super::{distance_point_circle, distance_point_polygon, Vec2};

/// A disc.
#[derive(Clone, Debug, PartialEq)]
pub struct Circle {
    pub center: Vec2,
    pub radius: f64,
}

/// A simple polygon (no self-intersections), convex or not, in either winding.
/// Construct it through [`Polygon::new`] after validating with
/// [`super::simple_polygon::check_simple`].
#[derive(Clone, Debug, PartialEq)]
pub struct Polygon {
    vertices: Vec<Vec2>,
    /// Edge i runs from vertex i to vertex i+1 (cyclically), precomputed for the queries and
    /// stored as an array (small polygons) or in chunks of four as structures of arrays (the
    /// lanes of the nearest-edge kernel).
    edges: Edges,
    /// Bounding circle, for the cheap lower bound of the distance.
    bound_center: Vec2,
    bound_radius: f64,
    /// `bound_radius` grown by a rounding margin of the coordinates' size, so that the lower
    /// bound never exceeds the distance the edges' arithmetic computes (it did by a few hundred
    /// ulps on the ray from the centre through a vertex).
    bound_reach: f64,
}

impl Polygon {
    /// A polygon from at least three vertices (not checked for simplicity here).
    pub fn new(vertices: Vec<Vec2>) -> Self {
        assert!(vertices.len() >= 3, "a polygon needs at least 3 vertices");
        let (mut lo, mut hi) = (vertices[0], vertices[0]);
        for v in &vertices {
            lo = Vec2::new(lo.x.min(v.x), lo.y.min(v.y));
            hi = Vec2::new(hi.x.max(v.x), hi.y.max(v.y));
        }
        let c = (lo + hi) * 0.5;
        let r = vertices.iter().map(|v| v.distance(c)).fold(0.0, f64::max);
        let edges = Edges::new(&vertices);
        let bound_reach = r + 8.0 * f64::EPSILON * (r + c.x.abs() + c.y.abs());
        Polygon { vertices, edges, bound_center: c, bound_radius: r, bound_reach }
    }

    /// The edges, with their start point, direction and 1/|ab|².
    #[inline]
    pub fn edges(&self) -> &Edges {
        &self.edges
    }

    /// A rectangle of `size` (width, height) centred at `center`, rotated counter-clockwise
    /// by `angle_deg` degrees.
    pub fn rectangle(center: Vec2, size: [f64; 2], angle_deg: f64) -> Self {
        let (hw, hh) = (size[0] * 0.5, size[1] * 0.5);
        let a = angle_deg.to_radians();
        let corners = [Vec2::new(-hw, -hh), Vec2::new(hw, -hh), Vec2::new(hw, hh), Vec2::new(-hw, hh)];
        Polygon::new(corners.iter().map(|&c| center + c.rotated(a)).collect())
    }

    pub fn vertices(&self) -> &[Vec2] {
        &self.vertices
    }

    /// Signed area (positive for counter-clockwise winding).
    pub fn signed_area(&self) -> f64 {
        let v = &self.vertices;
        let mut s = 0.0;
        for i in 0..v.len() {
            s += v[i].cross(v[(i + 1) % v.len()]);
        }
        0.5 * s
    }

    /// Centroid of the vertices (the pivot for rotation).
    pub fn vertex_centroid(&self) -> Vec2 {
        let s = self.vertices.iter().fold(Vec2::ZERO, |a, &v| a + v);
        s / self.vertices.len() as f64
    }
}

/// One polygon edge from `a` to `a + ab`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Edge {
    pub a: Vec2,
    pub ab: Vec2,
    /// 1/|ab|² (0 for a degenerate edge).
    pub inv_len_sq: f64,
}

impl Edge {
    /// The edge from `a` to `b`.
    #[inline]
    pub fn new(a: Vec2, b: Vec2) -> Self {
        let ab = b - a;
        let len_sq = ab.norm_sq();
        Edge { a, ab, inv_len_sq: if len_sq > 0.0 { 1.0 / len_sq } else { 0.0 } }
    }
}

/// Edges per [`EdgeChunk`]: the lanes of the nearest-edge kernel (4 f64: one AVX2 register,
/// two SSE2 or wasm128 ones).
pub const LANES: usize = 4;

/// [`LANES`] consecutive edges as a structure of arrays: the columns a.x, a.y, ab.x, ab.y and
/// 1/|ab|² of edges 4k … 4k+3.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct EdgeChunk {
    pub ax: [f64; LANES],
    pub ay: [f64; LANES],
    pub abx: [f64; LANES],
    pub aby: [f64; LANES],
    pub inv_len_sq: [f64; LANES],
}

impl EdgeChunk {
    /// The edges of a polygon of `vertices` in chunks, the last one padded with lanes at
    /// a = (+∞, +∞), ab = 0: their squared distance is NaN (never the least) and they never
    /// straddle the ray.
    pub fn chunks_of(vertices: &[Vec2]) -> Box<[EdgeChunk]> {
        let n = vertices.len();
        let zero = [0.0; LANES];
        let mut chunks = vec![EdgeChunk { ax: zero, ay: zero, abx: zero, aby: zero, inv_len_sq: zero }; n.div_ceil(LANES)].into_boxed_slice();
        for i in 0..chunks.len() * LANES {
            let e = if i < n {
                Edge::new(vertices[i], vertices[(i + 1) % n])
            } else {
                Edge { a: Vec2::new(f64::INFINITY, f64::INFINITY), ab: Vec2::ZERO, inv_len_sq: 0.0 }
            };
            let (c, l) = (&mut chunks[i / LANES], i % LANES);
            (c.ax[l], c.ay[l], c.abx[l], c.aby[l], c.inv_len_sq[l]) = (e.a.x, e.a.y, e.ab.x, e.ab.y, e.inv_len_sq);
        }
        chunks
    }

    /// Lane `l` as an [`Edge`].
    #[inline]
    pub fn edge(&self, l: usize) -> Edge {
        Edge { a: Vec2::new(self.ax[l], self.ay[l]), ab: Vec2::new(self.abx[l], self.aby[l]), inv_len_sq: self.inv_len_sq[l] }
    }
}

/// Polygons with at least this many edges keep them in [`EdgeChunk`]s, for the vectorised
/// kernel; smaller ones (triangles, rectangles, hexagons) as an array of [`Edge`]s, for the
/// scalar loop (there the kernel's set-up and reduction cost more than they save).
pub const CHUNKED_MIN_EDGES: usize = 2 * LANES;

/// A polygon's edges, edge i from vertex i to vertex i+1 (cyclically): as many bytes as n
/// [`Edge`]s (rounded up to a whole chunk).
#[derive(Clone, Debug, PartialEq)]
pub enum Edges {
    Array(Box<[Edge]>),
    Chunks(Box<[EdgeChunk]>),
}

impl Edges {
    fn new(vertices: &[Vec2]) -> Self {
        let n = vertices.len();
        if n < CHUNKED_MIN_EDGES {
            Edges::Array((0..n).map(|i| Edge::new(vertices[i], vertices[(i + 1) % n])).collect())
        } else {
            Edges::Chunks(EdgeChunk::chunks_of(vertices))
        }
    }

    /// Edge `i`.
    #[inline]
    pub fn get(&self, i: usize) -> Edge {
        match self {
            Edges::Array(e) => e[i],
            Edges::Chunks(c) => c[i / LANES].edge(i % LANES),
        }
    }
}

/// The shape of an obstacle. A polygon is boxed: a circle then takes 32 bytes, not the 72 of
/// the polygon inline — half the memory of a world of circles, and one cache line per circle
/// for a query among millions of them.
#[derive(Clone, Debug, PartialEq)]
pub enum Shape {
    Circle(Circle),
    Polygon(Box<Polygon>),
}

impl From<Polygon> for Shape {
    fn from(p: Polygon) -> Shape {
        Shape::Polygon(Box::new(p))
    }
}

impl Shape {
    /// Signed distance from `p` to the shape (negative inside) and the nearest boundary point.
    #[inline]
    pub fn distance(&self, p: Vec2) -> (f64, Vec2) {
        match self {
            Shape::Circle(c) => distance_point_circle(p, c),
            Shape::Polygon(poly) => distance_point_polygon(p, poly),
        }
    }

    /// A lower bound of the distance from `p`, cheap to compute (exact for a disc).
    #[inline]
    pub fn distance_lower_bound(&self, p: Vec2) -> f64 {
        match self {
            Shape::Circle(c) => p.distance(c.center) - c.radius,
            // The centre distance shrunk by its own rounding (relative), the radius grown by the
            // edges' (absolute, `bound_reach`).
            Shape::Polygon(poly) => p.distance(poly.bound_center) * (1.0 - 4.0 * f64::EPSILON) - poly.bound_reach,
        }
    }

    /// Centre of the bounding circle.
    pub fn bound_center(&self) -> Vec2 {
        match self {
            Shape::Circle(c) => c.center,
            Shape::Polygon(p) => p.bound_center,
        }
    }

    /// Radius of a circle about the shape's bounding centre that contains it.
    pub fn bound_radius(&self) -> f64 {
        match self {
            Shape::Circle(c) => c.radius,
            Shape::Polygon(p) => p.bound_radius,
        }
    }

    /// The shape moved by `pose`.
    pub fn posed(&self, pose: &super::Pose) -> Shape {
        match self {
            Shape::Circle(c) => Shape::Circle(Circle { center: pose.to_world(c.center), radius: c.radius }),
            Shape::Polygon(p) => Shape::Polygon(Box::new(Polygon::new(p.vertices.iter().map(|&v| pose.to_world(v)).collect()))),
        }
    }

    /// Number of boundary edges (a disc counts as one).
    pub fn edge_count(&self) -> usize {
        match self {
            Shape::Circle(_) => 1,
            Shape::Polygon(p) => p.vertices.len(),
        }
    }

    /// Axis-aligned bounding box as (min, max).
    pub fn aabb(&self) -> (Vec2, Vec2) {
        match self {
            Shape::Circle(c) => (c.center - Vec2::new(c.radius, c.radius), c.center + Vec2::new(c.radius, c.radius)),
            Shape::Polygon(p) => {
                let (mut lo, mut hi) = (p.vertices[0], p.vertices[0]);
                for v in &p.vertices {
                    lo = Vec2::new(lo.x.min(v.x), lo.y.min(v.y));
                    hi = Vec2::new(hi.x.max(v.x), hi.y.max(v.y));
                }
                (lo, hi)
            }
        }
    }
}
