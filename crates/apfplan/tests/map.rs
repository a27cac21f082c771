//! Occupancy-grid maps: the distance transform and field against brute force, the exact
//! swept test, the file formats and their errors, polygon tracing, plans on maps.

use apfplan::geometry::{check_simple, distance_point_aabb, distance_segment_aabb, Circle, Shape, Vec2};
use apfplan::map::*;
use apfplan::planner::{plan, Preset, Status};
use apfplan::scenario::MemoryFiles;
use apfplan::world::Contact;
use apfplan::{Scenario, World};
use proptest::prelude::*;
use std::sync::Arc;

fn grid_strategy() -> impl Strategy<Value = (usize, usize, Vec<bool>)> {
    (1usize..19, 1usize..19, 0u32..4).prop_flat_map(|(w, h, kind)| {
        let density = [0.0, 0.08, 0.35, 1.0][kind as usize];
        (Just(w), Just(h), proptest::collection::vec(proptest::bool::weighted(density), w * h))
    })
}

/// Exact distance from `g` (grid coordinates) to the union of occupied cells, brute force.
fn brute(grid: &OccupancyGrid, g: Vec2) -> f64 {
    let (w, h) = (grid.width(), grid.height());
    let mut best = f64::INFINITY;
    for j in 0..h {
        for i in 0..w {
            if grid.cells()[j * w + i] {
                let lo = Vec2::new(i as f64, j as f64);
                best = best.min(distance_point_aabb(g, lo, lo + Vec2::new(1.0, 1.0)));
            }
        }
    }
    best * grid.resolution()
}

fn brute_segment(grid: &OccupancyGrid, a: Vec2, b: Vec2) -> f64 {
    let (ga, gb) = (grid.to_grid(a), grid.to_grid(b));
    let w = grid.width();
    let mut best = f64::INFINITY;
    for (k, &o) in grid.cells().iter().enumerate() {
        if o {
            let lo = Vec2::new((k % w) as f64, (k / w) as f64);
            best = best.min(distance_segment_aabb(ga, gb, lo, lo + Vec2::new(1.0, 1.0)));
        }
    }
    best * grid.resolution()
}

fn placed(w: usize, h: usize, cells: Vec<bool>) -> OccupancyGrid {
    OccupancyGrid::new(w, h, 0.5, Vec2::new(-3.0, 2.0), 0.3, cells).unwrap()
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 96, .. ProptestConfig::default() })]

    #[test]
    fn edt_equals_brute_force((w, h, cells) in grid_strategy()) {
        let fast = squared_edt(w, h, |x, y| cells[y * w + x]);
        prop_assert_eq!(fast, squared_edt_brute_force(w, h, &cells));
    }

    #[test]
    fn lattice_distances_are_exact((w, h, cells) in grid_strategy(), s in 1usize..3) {
        let grid = placed(w, h, cells);
        let map = DistanceMap::with_subdivisions(grid.clone(), s);
        let (lw, lh, d) = map.lattice_distances();
        prop_assert_eq!((lw, lh), (s * w + 1, s * h + 1));
        for j in 0..lh {
            for i in 0..lw {
                let g = Vec2::new(i as f64 / s as f64, j as f64 / s as f64);
                let b = brute(&grid, g);
                let v = d[j * lw + i];
                prop_assert!((v == b) || (v - b).abs() <= 1e-12 * (1.0 + b), "lattice ({i}, {j}): {v} vs {b}");
            }
        }
    }

    #[test]
    fn exact_distance_and_bounds((w, h, cells) in grid_strategy(), pts in proptest::collection::vec((-0.3f64..1.3, -0.3f64..1.3), 12)) {
        let grid = placed(w, h, cells);
        let map = DistanceMap::new(grid.clone());
        let slack = grid.resolution() * std::f64::consts::SQRT_2 / (2.0 * map.subdivisions() as f64) + 1e-9;
        for (u, v) in pts {
            let p = grid.to_world(Vec2::new(u * w as f64, v * h as f64));
            let b = brute(&grid, grid.to_grid(p));
            let e = map.exact_distance(p);
            prop_assert!((e == b) || (e - b).abs() <= 1e-9, "exact {e} vs brute {b}");
            prop_assert!(map.lower_bound(p) <= b + 1e-9);
            let (d, _) = map.distance(p);
            // The bilinear field is within res·√2/(2s) of the exact distance inside the grid.
            let inside = (0.0..=1.0).contains(&u) && (0.0..=1.0).contains(&v);
            if inside && b.is_finite() {
                prop_assert!((d - b).abs() <= slack, "interpolated {d} vs exact {b}");
            }
        }
    }

    #[test]
    fn interpolated_gradient_equals_finite_differences((w, h, cells) in grid_strategy(), pts in proptest::collection::vec((0.0f64..1.0, 0.0f64..1.0), 12)) {
        let grid = placed(w, h, cells);
        let map = DistanceMap::new(grid.clone());
        let s = map.subdivisions() as f64;
        for (u, v) in pts {
            let g = Vec2::new(u * w as f64, v * h as f64);
            // away from the lattice lines, where the bilinear field is smooth
            let frac = |x: f64| (x * s - (x * s).floor()).min((x * s).ceil() - x * s);
            if frac(g.x) < 1e-3 || frac(g.y) < 1e-3 {
                continue;
            }
            let p = grid.to_world(g);
            let (d, grad) = map.distance(p);
            if !d.is_finite() {
                continue;
            }
            let hstep = 1e-7 * grid.resolution();
            for dir in [Vec2::new(1.0, 0.0), Vec2::new(0.0, 1.0)] {
                let fd = (map.distance(p + dir * hstep).0 - map.distance(p - dir * hstep).0) / (2.0 * hstep);
                prop_assert!((fd - grad.dot(dir)).abs() <= 1e-5, "fd {fd} vs analytic {}", grad.dot(dir));
            }
        }
    }

    #[test]
    fn swept_test_equals_brute_force((w, h, cells) in grid_strategy(), a in (-0.2f64..1.2, -0.2f64..1.2), step in (-0.4f64..0.4, -0.4f64..0.4), r in 0.0f64..0.6) {
        let grid = placed(w, h, cells);
        let map = DistanceMap::new(grid.clone());
        let pa = grid.to_world(Vec2::new(a.0 * w as f64, a.1 * h as f64));
        let pb = pa + Vec2::new(step.0 * w as f64, step.1 * h as f64) * grid.resolution();
        let brute_d = brute_segment(&grid, pa, pb);
        let hit = map.swept_contact(pa, pb, r);
        // Away from a tie, the exact test agrees with brute force.
        if (brute_d - r).abs() > 1e-9 {
            prop_assert_eq!(hit.is_some(), brute_d <= r, "segment distance {} vs r {}", brute_d, r);
        }
        if let Some((c, tau)) = hit {
            prop_assert!((c - (brute_d - r)).abs() <= 1e-9);
            prop_assert!((0.0..=1.0).contains(&tau));
            // the prefix up to τ touches, a clearly shorter one does not
            let e = pa + (pb - pa) * tau;
            prop_assert!(brute_segment(&grid, pa, e) <= r + 1e-6);
            if tau > 1e-6 {
                let e = pa + (pb - pa) * (tau - 1e-6);
                prop_assert!(brute_segment(&grid, pa, e) >= r - 1e-6);
            }
        }
        prop_assert!((map.segment_distance(pa, pb) - brute_d).abs() <= 1e-9 || (brute_d.is_infinite() && map.segment_distance(pa, pb).is_infinite()));
    }

    #[test]
    fn segment_aabb_distance_matches_sampling(a in (-3.0f64..3.0, -3.0f64..3.0), b in (-3.0f64..3.0, -3.0f64..3.0)) {
        let (lo, hi) = (Vec2::new(-0.5, -0.25), Vec2::new(0.75, 1.0));
        let (a, b) = (Vec2::new(a.0, a.1), Vec2::new(b.0, b.1));
        let d = distance_segment_aabb(a, b, lo, hi);
        let sampled = (0..=4000).map(|k| distance_point_aabb(a + (b - a) * (k as f64 / 4000.0), lo, hi)).fold(f64::INFINITY, f64::min);
        prop_assert!(d <= sampled + 1e-12);
        prop_assert!(sampled - d <= a.distance(b) / 4000.0 + 1e-9);
    }

    #[test]
    fn traced_polygons_are_simple_and_cover((w, h, cells) in grid_strategy(), tol in prop_oneof![Just(0.0), 0.0f64..1.0]) {
        let grid = OccupancyGrid::new(w, h, 1.0, Vec2::new(1.0, -2.0), 0.0, cells.clone()).unwrap();
        let polys = trace_polygons(&grid, TraceParams { tolerance: tol, max_vertices: 24 });
        let shapes: Vec<Shape> = polys.iter().map(|p| {
            assert!(check_simple(p).is_ok(), "not simple: {p:?}");
            assert!(p.len() <= 24);
            Shape::Polygon(Box::new(apfplan::geometry::Polygon::new(p.clone())))
        }).collect();
        // every occupied cell centre is covered (within the tolerance); with tolerance 0 the
        // pieces tile exactly the occupied cells
        for (k, &o) in cells.iter().enumerate() {
            let c = grid.cell_center(k % w, k / w);
            let d = shapes.iter().map(|s| s.distance(c).0).fold(f64::INFINITY, f64::min);
            if o {
                prop_assert!(d <= tol + 1e-9, "occupied cell {k} uncovered (distance {d})");
            } else if tol == 0.0 {
                prop_assert!(d >= 0.5 - 1e-9, "free cell {k} covered");
            }
        }
        if tol == 0.0 {
            let area: f64 = polys.iter().map(|p| {
                (0..p.len()).map(|i| p[i].cross(p[(i + 1) % p.len()])).sum::<f64>() * 0.5
            }).sum();
            prop_assert!((area - cells.iter().filter(|&&o| o).count() as f64).abs() < 1e-9, "area {area}");
        }
    }
}

#[test]
fn edt_of_empty_and_full_grids() {
    assert!(squared_edt(5, 3, |_, _| false).iter().all(|&v| v == UNREACHED));
    assert!(squared_edt(5, 3, |_, _| true).iter().all(|&v| v == 0));
    // one occupied point in a corner of a 4 x 3 grid
    let d = squared_edt(4, 3, |x, y| x == 0 && y == 0);
    assert_eq!(d, vec![0, 1, 4, 9, 1, 2, 5, 10, 4, 5, 8, 13]);
}

#[test]
fn empty_map_is_free_everywhere() {
    let map = DistanceMap::new(OccupancyGrid::new(3, 2, 1.0, Vec2::ZERO, 0.0, vec![false; 6]).unwrap());
    assert!(map.exact_distance(Vec2::new(1.0, 1.0)).is_infinite());
    assert!(map.swept_contact(Vec2::new(0.0, 0.0), Vec2::new(3.0, 2.0), 5.0).is_none());
}

// ------------------------------------------------------------------------------------------
// MovingAI
// ------------------------------------------------------------------------------------------
const MAZE: &str = "type octile\nheight 3\nwidth 4\nmap\n..@.\n.TG.\nS..W\n";

#[test]
fn movingai_map_cells_and_coordinates() {
    let g = parse_movingai_map(MAZE, 2.0, Vec2::ZERO).unwrap();
    assert_eq!((g.width(), g.height()), (4, 3));
    // row 0 of the file is the top row: (x=2, y=0) is `@`, the core's row j = H − 1 − y = 2
    assert!(g.is_occupied(2, 2));
    assert!(g.is_occupied(1, 1)); // T
    assert!(g.is_occupied(3, 0)); // W
    assert!(!g.is_occupied(2, 1)); // G
    assert!(!g.is_occupied(0, 0)); // S
    assert_eq!(g.occupied_count(), 3);
    // MovingAI cell (x, y) has its centre at ((x + 0.5)·res, (H − y − 0.5)·res)
    assert_eq!(g.cell_center(2, 2), Vec2::new(5.0, 5.0));
    let p = ScenProblem { line: 2, bucket: 0, map: "m".into(), width: 4, height: 3, start: (2, 0), goal: (0, 2), optimal: 1.0 };
    assert_eq!(p.cell_center(p.start, 2.0, Vec2::ZERO), Vec2::new(5.0, 5.0));
    assert_eq!(p.cell_center(p.goal, 2.0, Vec2::ZERO), Vec2::new(1.0, 1.0));
    assert_eq!(g.extent(), (Vec2::ZERO, Vec2::new(8.0, 6.0)));
}

#[test]
fn movingai_map_errors_name_the_line() {
    let e = parse_movingai_map("type octile\nheight 3\nwidth 4\nmap\n....\n...\n....\n", 1.0, Vec2::ZERO).unwrap_err();
    assert_eq!((e.line, e.message.as_str()), (6, "row 1 has 3 cells, expected 4"));
    let e = parse_movingai_map("type grid\nheight 3\n", 1.0, Vec2::ZERO).unwrap_err();
    assert_eq!(e.line, 1);
    assert!(e.message.contains("octile"), "{e}");
    let e = parse_movingai_map("type octile\nwidth 3\n", 1.0, Vec2::ZERO).unwrap_err();
    assert_eq!((e.line, e.message.as_str()), (2, "expected `height`, got `width 3`"));
    let e = parse_movingai_map("type octile\nheight x\n", 1.0, Vec2::ZERO).unwrap_err();
    assert_eq!((e.line, e.key.as_str()), (2, "height"));
    let e = parse_movingai_map("type octile\nheight 2\nwidth 2\nmap\n..\n.?\n", 1.0, Vec2::ZERO).unwrap_err();
    assert_eq!(e.line, 6);
    assert!(e.message.contains("unknown cell `?`"), "{e}");
    // A non-ASCII cell is one unknown cell (not a row of the wrong length in bytes).
    let e = parse_movingai_map("type octile\nheight 1\nwidth 5\nmap\n..\u{e9}..\n", 1.0, Vec2::ZERO).unwrap_err();
    assert_eq!((e.line, e.message.as_str()), (5, "row 0, column 2: unknown cell `\u{e9}` (passable: . G S; blocked: @ O T W)"));
    let e = parse_movingai_map("type octile\nheight 3\nwidth 2\nmap\n..\n..\n", 1.0, Vec2::ZERO).unwrap_err();
    assert!(e.message.contains("2 rows, expected 3"), "{e}");
    assert_eq!(e.to_string(), "the map has 2 rows, expected 3");
}

#[test]
fn scen_parsing() {
    let text = "version 1\n0\tmaps/maze.map\t4\t3\t0\t2\t3\t1\t3.82842712\n3\tmaze.map\t4\t3\t1\t0\t0\t0\t1\n";
    let ps = parse_scen(text).unwrap();
    assert_eq!(ps.len(), 2);
    assert_eq!(ps[0], ScenProblem { line: 2, bucket: 0, map: "maps/maze.map".into(), width: 4, height: 3, start: (0, 2), goal: (3, 1), optimal: 3.82842712 });
    assert_eq!((ps[1].bucket, ps[1].line), (3, 3));
    assert_eq!(parse_scen("version 1.0\n").unwrap(), vec![]);
    let e = parse_scen("version 2\n").unwrap_err();
    assert_eq!((e.line, e.key.as_str()), (1, "version"));
    let e = parse_scen("version 1\n0\tm.map\t4\t3\t0\t2\t3\t1\n").unwrap_err();
    assert_eq!(e.line, 2);
    assert!(e.message.contains("9 tab-separated fields") && e.message.ends_with("got 8"), "{e}");
    let e = parse_scen("version 1\n0\tm.map\t4\t3\t0\t2\t3\t1\t1\n0\tm.map\t4\t3\t0\t9\t3\t1\t1\n").unwrap_err();
    assert_eq!((e.line, e.key.as_str()), (3, "start"));
    let e = parse_scen("version 1\n0\tm.map\t4\t3\tx\t2\t3\t1\t1\n").unwrap_err();
    assert_eq!((e.line, e.key.as_str()), (2, "start x"));
    // spaces are not tabs
    assert!(parse_scen("version 1\n0 m.map 4 3 0 2 3 1 1\n").is_err());
}

// ------------------------------------------------------------------------------------------
// ROS map_server
// ------------------------------------------------------------------------------------------
const ROS_YAML: &str = "image: room.pgm\nresolution: 0.5\norigin: [-1.0, 2.0, 0.0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n";

#[test]
fn ros_yaml_metadata_and_errors() {
    let m = parse_ros_yaml(ROS_YAML).unwrap();
    assert_eq!((m.image.as_str(), m.resolution, m.origin, m.yaw, m.negate, m.mode), ("room.pgm", 0.5, Vec2::new(-1.0, 2.0), 0.0, false, RosMode::Trinary));
    let bad = ROS_YAML.replace("occupied_thresh: 0.65", "occupied_thresh: 1.5");
    let e = parse_ros_yaml(&bad).unwrap_err();
    assert_eq!(e.to_string(), "line 5: occupied_thresh: must be in [0, 1], got 1.5");
    let e = parse_ros_yaml(&ROS_YAML.replace("free_thresh: 0.196", "free_thresh: 0.9")).unwrap_err();
    assert_eq!((e.line, e.key.as_str()), (6, "free_thresh"));
    let e = parse_ros_yaml(&ROS_YAML.replace("resolution: 0.5\n", "")).unwrap_err();
    assert!(e.message.contains("resolution"), "{e}");
    let e = parse_ros_yaml(&ROS_YAML.replace("[-1.0, 2.0, 0.0]", "[1, 2]")).unwrap_err();
    assert_eq!((e.line, e.key.as_str()), (3, "origin"));
    let e = parse_ros_yaml(&ROS_YAML.replace("negate: 0", "negate: 3")).unwrap_err();
    assert_eq!((e.line, e.key.as_str()), (4, "negate"));
    let m = parse_ros_yaml(&format!("{ROS_YAML}mode: scale\n").replace("negate: 0", "negate: true")).unwrap();
    assert!(m.negate && m.mode == RosMode::Scale);
    let e = parse_ros_yaml(&format!("{ROS_YAML}mode: fancy\n")).unwrap_err();
    assert_eq!((e.line, e.key.as_str()), (7, "mode"));
}

fn png_bytes(w: u32, h: u32, color: png::ColorType, data: &[u8], palette: Option<&[u8]>) -> Vec<u8> {
    let mut out = Vec::new();
    {
        let mut enc = png::Encoder::new(&mut out, w, h);
        enc.set_color(color);
        enc.set_depth(png::BitDepth::Eight);
        if let Some(p) = palette {
            enc.set_palette(p.to_vec());
        }
        let mut wr = enc.write_header().unwrap();
        wr.write_image_data(data).unwrap();
    }
    out
}

#[test]
fn image_decoding() {
    // P5 and P2 of the same 3 x 2 image, maxval 255 and 15
    let p5 = [b"P5\n# a comment\n3 2\n255\n".as_slice(), &[0, 128, 255, 255, 0, 10]].concat();
    let img = decode_image(&p5).unwrap();
    assert_eq!((img.width, img.height, img.channels, img.data.clone()), (3, 2, 1, vec![0, 128, 255, 255, 0, 10]));
    let p2 = b"P2\n3 2\n15\n0 15 7\n# c\n15 0 1\n";
    assert_eq!(decode_image(p2).unwrap().data, vec![0, 255, 119, 255, 0, 17]);
    let p5_16 = [b"P5 2 1 65535\n".as_slice(), &[0xff, 0xff, 0, 0]].concat();
    assert_eq!(decode_image(&p5_16).unwrap().data, vec![255, 0]);
    assert!(decode_image(b"P5\n3 2\n255\n\x00\x01").unwrap_err().message.contains("truncated"));
    assert!(decode_image(b"P5\n3\n").unwrap_err().message.contains("height"));
    assert!(decode_image(b"GIF89a").is_err());
    // PNG: grey, grey + alpha, RGBA, palette
    let g = decode_image(&png_bytes(2, 1, png::ColorType::Grayscale, &[0, 255], None)).unwrap();
    assert_eq!((g.channels, g.has_alpha, g.data), (1, false, vec![0, 255]));
    let ga = decode_image(&png_bytes(2, 1, png::ColorType::GrayscaleAlpha, &[0, 255, 255, 0], None)).unwrap();
    assert_eq!((ga.channels, ga.has_alpha, ga.data), (2, true, vec![0, 255, 255, 0]));
    let rgba = decode_image(&png_bytes(1, 2, png::ColorType::Rgba, &[10, 20, 30, 255, 1, 2, 3, 4], None)).unwrap();
    assert_eq!((rgba.width, rgba.height, rgba.channels, rgba.data), (1, 2, 4, vec![10, 20, 30, 255, 1, 2, 3, 4]));
    let pal = decode_image(&png_bytes(2, 1, png::ColorType::Indexed, &[1, 0], Some(&[0, 0, 0, 255, 255, 255]))).unwrap();
    assert_eq!((pal.channels, pal.data), (3, vec![255, 255, 255, 0, 0, 0]));
}

#[test]
fn ros_pixel_rules() {
    let meta = parse_ros_yaml(ROS_YAML).unwrap();
    let grey = DecodedImage { width: 4, height: 1, channels: 1, has_alpha: false, data: vec![0, 254, 205, 100] };
    // black occupied, white free, 205 (occ 0.196..0.65) unknown, 100 (occ 0.61) unknown
    assert_eq!(ros_occupancy(&meta, &grey, false), vec![true, false, true, true]);
    assert_eq!(ros_occupancy(&meta, &grey, true), vec![true, false, false, false]);
    let neg = RosMapMeta { negate: true, ..meta.clone() };
    // negated: 0 → 255 free, 254 → 1 occupied, 205 → 50 (occ 0.80) occupied, 100 → 155 unknown
    assert_eq!(ros_occupancy(&neg, &grey, true), vec![false, true, true, false]);
    // trinary mode averages alpha in (map_server's quirk): opaque black is (0+0+0+255)/4 → occ 0.75
    let rgba = DecodedImage { width: 2, height: 1, channels: 4, has_alpha: true, data: vec![0, 0, 0, 255, 255, 255, 255, 255] };
    assert_eq!(ros_occupancy(&meta, &rgba, true), vec![true, false]);
    // scale mode ignores alpha in the mean
    let scale = RosMapMeta { mode: RosMode::Scale, ..meta.clone() };
    let rgba = DecodedImage { width: 2, height: 1, channels: 4, has_alpha: true, data: vec![0, 0, 0, 0, 255, 255, 255, 0] };
    assert_eq!(ros_occupancy(&scale, &rgba, true), vec![true, false]);
    // raw: the value is the occupancy in percent; above 100 unknown
    let raw = RosMapMeta { mode: RosMode::Raw, ..meta };
    let g = DecodedImage { width: 4, height: 1, channels: 1, has_alpha: false, data: vec![0, 100, 50, 255] };
    assert_eq!(ros_occupancy(&raw, &g, true), vec![false, true, false, false]);
    assert_eq!(ros_occupancy(&raw, &g, false), vec![false, true, true, true]);
}

fn files(entries: &[(&str, &[u8])]) -> MemoryFiles {
    MemoryFiles(entries.iter().map(|(k, v)| (k.to_string(), v.to_vec())).collect())
}

#[test]
fn scenario_with_a_ros_map() {
    // 3 x 2 image, top row first: the top-left pixel is black (occupied)
    let pgm = [b"P5 3 2 255\n".as_slice(), &[0, 254, 254, 254, 254, 254]].concat();
    let fs = files(&[("maps/room.yaml", ROS_YAML.as_bytes()), ("maps/room.pgm", &pgm)]);
    let text = "version: 1\nrobot: {start: [0.0, 2.3], goal: [0.2, 2.8], radius: 0.05}\nmap: {file: maps/room.yaml}\n";
    let sc = Scenario::from_text_with(text, &fs).unwrap();
    let map = sc.world.map.as_ref().unwrap();
    assert!(map.grid().is_occupied(0, 1) && map.grid().occupied_count() == 1);
    // no workspace: the map's extent, from the origin (-1, 2), 3 x 2 cells of 0.5
    assert_eq!((sc.world.lo, sc.world.hi), (Vec2::new(-1.0, 2.0), Vec2::new(0.5, 3.0)));
    assert!((map.exact_distance(Vec2::new(0.0, 2.75)) - 0.5).abs() < 1e-12);
    // the map reference survives a round trip and an override
    assert!(sc.to_yaml().contains("file: maps/room.yaml"), "{}", sc.to_yaml());
    let sc2 = sc.with_settings(&["robot.radius=0.1"]).unwrap();
    assert!(Arc::ptr_eq(sc2.world.map.as_ref().unwrap(), map));
    // a start in the occupied cell
    let e = Scenario::from_text_with(&text.replace("[0.0, 2.3]", "[-0.75, 2.75]"), &fs).unwrap_err();
    assert_eq!(e.to_string(), "line 2: robot.start: (-0.75, 2.75) is inside or touching an occupied map cell");
    // errors inside the map file name it and its line
    let bad = ROS_YAML.replace("free_thresh: 0.196", "free_thresh: -1");
    let e = Scenario::from_text_with(text, &files(&[("maps/room.yaml", bad.as_bytes()), ("maps/room.pgm", &pgm)])).unwrap_err();
    assert_eq!(e.to_string(), "maps/room.yaml:6: free_thresh: must be in [0, 1], got -1");
    let e = Scenario::from_text_with(text, &files(&[("maps/room.yaml", ROS_YAML.as_bytes())])).unwrap_err();
    assert_eq!(e.to_string(), "maps/room.yaml:1: image: cannot read maps/room.pgm: no such file");
    let e = Scenario::from_text_with(text, &files(&[])).unwrap_err();
    assert_eq!(e.to_string(), "line 3: map.file: cannot read maps/room.yaml: no such file");
    let e = Scenario::from_text_with(&text.replace("room.yaml}", "room.yaml, resolution: 2}"), &fs).unwrap_err();
    assert!(e.to_string().starts_with("line 3: map.resolution: does not apply to a ROS map"), "{e}");
    let e = Scenario::from_text("version: 1\nrobot: {start: [0, 0], goal: [1, 1]}\n").unwrap_err();
    assert!(e.to_string().starts_with("workspace: missing"), "{e}");
}

#[test]
fn scenario_with_a_movingai_map_and_inline_rows() {
    let fs = files(&[("maze.map", MAZE.as_bytes())]);
    let text = "version: 1\nrobot: {start: [1, 5], goal: [5, 1], radius: 0.2}\nmap: {file: maze.map, resolution: 2.0}\n";
    let sc = Scenario::from_text_with(text, &fs).unwrap();
    assert_eq!(sc.world.hi, Vec2::new(8.0, 6.0));
    let inline = "version: 1\nrobot: {start: [1, 5], goal: [5, 1], radius: 0.2}\nmap: {rows: ['..@.', '.TG.', 'S..W'], resolution: 2.0}\n";
    let sc2 = Scenario::from_text(inline).unwrap();
    assert_eq!(sc2.world.map.as_ref().unwrap().grid(), sc.world.map.as_ref().unwrap().grid());
    let bad = MAZE.replace(".TG.\n", ".TG\n");
    let e = Scenario::from_text_with(text, &files(&[("maze.map", bad.as_bytes())])).unwrap_err();
    assert_eq!(e.to_string(), "maze.map:6: row 1 has 3 cells, expected 4");
    let e = Scenario::from_text(&inline.replace("'.TG.'", "'.TG'")).unwrap_err();
    assert_eq!(e.to_string(), "line 3: map.rows: rows[1]: row 1 has 3 cells, expected 4");
}

// ------------------------------------------------------------------------------------------
// the world and the planner on maps
// ------------------------------------------------------------------------------------------

/// A 40 x 30 grid of unit cells with a 6 x 10 block in the middle.
fn block_grid() -> OccupancyGrid {
    let (w, h) = (40, 30);
    let cells = (0..w * h).map(|k| (17..23).contains(&(k % w)) && (10..20).contains(&(k / w))).collect();
    OccupancyGrid::new(w, h, 1.0, Vec2::ZERO, 0.0, cells).unwrap()
}

#[test]
fn map_and_polygons_give_the_same_plan_outcome() {
    let grid = block_grid();
    let polys = trace_polygons(&grid, TraceParams::default());
    assert_eq!(polys.len(), 1);
    let shapes: Vec<Shape> = polys.into_iter().map(|p| Shape::Polygon(Box::new(apfplan::geometry::Polygon::new(p)))).collect();
    let (lo, hi) = (Vec2::ZERO, Vec2::new(40.0, 30.0));
    let map_world = World::new(lo, hi, false, vec![]).with_map(Arc::new(DistanceMap::new(grid)));
    let poly_world = World::new(lo, hi, false, shapes);
    for (start, goal) in
        [(Vec2::new(3.0, 14.0), Vec2::new(37.0, 16.5)), (Vec2::new(3.0, 3.0), Vec2::new(37.0, 27.0)), (Vec2::new(5.0, 15.0), Vec2::new(35.0, 15.0))]
    {
        for preset in [Preset::Traditional, Preset::Paper] {
            let params = preset.params(lo.distance(hi));
            let a = plan(&apfplan::Problem { world: map_world.clone(), start, goal, radius: 0.5, params });
            let b = plan(&apfplan::Problem { world: poly_world.clone(), start, goal, radius: 0.5, params });
            assert_eq!(a.status, b.status, "{preset:?} {start:?} -> {goal:?}");
            // clearances agree (exact on both sides, up to the path's own differences)
            assert!(a.min_clearance > 0.0 || a.status == Status::Collision);
            if a.status == Status::Reached {
                assert!((a.path_length - b.path_length).abs() < 0.05 * b.path_length, "{} vs {}", a.path_length, b.path_length);
            }
        }
    }
    // the exact clearance equals the polygon world's at any point
    for p in [Vec2::new(10.0, 15.0), Vec2::new(20.0, 25.0), Vec2::new(30.5, 5.5)] {
        let (a, _) = map_world.clearance(p, 0.5);
        let (b, _) = poly_world.clearance(p, 0.5);
        assert!((a - b).abs() < 1e-12, "{a} vs {b}");
    }
}

#[test]
fn a_step_into_the_map_is_a_map_collision() {
    let world = World::new(Vec2::ZERO, Vec2::new(40.0, 30.0), false, vec![Shape::Circle(Circle { center: Vec2::new(5.0, 5.0), radius: 1.0 })])
        .with_map(Arc::new(DistanceMap::new(block_grid())));
    assert_eq!(world.swept_contact(Vec2::new(15.0, 15.0), Vec2::new(18.0, 15.0), 0.5), Some(Contact::Map));
    assert_eq!(world.swept_contact(Vec2::new(15.0, 15.0), Vec2::new(16.0, 15.0), 0.5), None);
    assert_eq!(world.swept_contact(Vec2::new(2.0, 5.0), Vec2::new(8.0, 5.0), 0.5), Some(Contact::Obstacle(0)));
    // a thin wall is not jumped over
    let mut cells = vec![false; 10 * 10];
    for j in 0..10 {
        cells[j * 10 + 5] = true;
    }
    let thin = World::new(Vec2::ZERO, Vec2::new(10.0, 10.0), false, vec![])
        .with_map(Arc::new(DistanceMap::new(OccupancyGrid::new(10, 10, 1.0, Vec2::ZERO, 0.0, cells).unwrap())));
    assert_eq!(thin.swept_contact(Vec2::new(4.5, 5.0), Vec2::new(6.5, 5.0), 0.0), Some(Contact::Map));
    // the planner reports it
    let mut params = Preset::Traditional.params(14.0);
    params.field.repulsive.gain = 0.0;
    let r = plan(&apfplan::Problem { world: thin, start: Vec2::new(2.0, 5.0), goal: Vec2::new(8.0, 5.0), radius: 0.2, params });
    assert_eq!(r.status, Status::Collision);
    assert_eq!(r.collision.unwrap().contact, Contact::Map);
}
