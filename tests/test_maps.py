"""Occupancy-grid maps through the Python API and the CLI: maps written by the tests in both
formats, plans on a map vs the same world as polygons, the `scen` and `map polygons`
commands, pictures, and one-line errors naming the file and line."""

from __future__ import annotations

import csv
import json
from pathlib import Path

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

import apfplan
from apfplan.maps import is_map_file, map_scenario, read_scen
from conftest import assert_usage_error, run


def write_movingai(path: Path, occ_top_down: np.ndarray) -> Path:
    rows = ["".join("@" if o else "." for o in r) for r in occ_top_down]
    h, w = occ_top_down.shape
    path.write_text(f"type octile\nheight {h}\nwidth {w}\nmap\n" + "\n".join(rows) + "\n", encoding="utf-8")
    return path


def write_ros(dirpath: Path, name: str, pixels: np.ndarray, resolution: float = 0.1, origin=(0.0, 0.0, 0.0),
              negate: int = 0, fmt: str = "pgm", extra: str = "") -> Path:
    """pixels: uint8 image, top row first (grey, or H×W×C for PNG)."""
    img = f"{name}.{fmt}"
    if fmt == "pgm":
        h, w = pixels.shape
        (dirpath / img).write_bytes(f"P5\n{w} {h}\n255\n".encode() + pixels.astype(np.uint8).tobytes())
    else:
        from PIL import Image

        Image.fromarray(pixels.astype(np.uint8)).save(dirpath / img)
    y = dirpath / f"{name}.yaml"
    y.write_text(f"image: {img}\nresolution: {resolution}\norigin: [{origin[0]}, {origin[1]}, {origin[2]}]\n"
                 f"negate: {negate}\noccupied_thresh: 0.65\nfree_thresh: 0.196\n{extra}", encoding="utf-8")
    return y


def block_world(w: int = 41, h: int = 29) -> np.ndarray:
    """Top-down occupancy: a 7 x 11 block in the middle (odd sizes)."""
    occ = np.zeros((h, w), dtype=bool)
    occ[9:20, 17:24] = True
    return occ


# --------------------------------------------------------------------------------------------
# formats and coordinates
# --------------------------------------------------------------------------------------------
def test_movingai_cells_and_coordinates(tmp_path):
    occ = block_world()
    p = write_movingai(tmp_path / "block.map", occ)
    assert is_map_file(p)
    sc = map_scenario(p, (1.25, 1.25), (19.0, 13.0), resolution=0.5)
    info = sc.map_info
    assert (info.width, info.height, info.resolution, info.origin) == (41, 29, 0.5, (0.0, 0.0))
    assert np.array_equal(sc.bounds, [[0, 0], [20.5, 14.5]])
    # the core's grid is bottom-up: row j = H - 1 - y of the file
    assert np.array_equal(sc.map_occupancy(), occ[::-1])
    assert sc.robot_radius == 0.125  # a quarter of a cell
    # MovingAI cell (x, y) -> centre ((x + 0.5)·res, (H − y − 0.5)·res): (17, 9) is the block's top-left cell
    x, y = 17, 9
    centre = ((x + 0.5) * 0.5, (29 - y - 0.5) * 0.5)
    with pytest.raises(apfplan.ScenarioError, match="occupied map cell"):
        map_scenario(p, centre, (19.0, 13.0), resolution=0.5)
    map_scenario(p, (centre[0] - 0.5, centre[1]), (19.0, 13.0), resolution=0.5)  # the free cell to its left


@pytest.mark.parametrize("negate", [0, 1])
def test_ros_pgm_with_origin_and_negate(tmp_path, negate):
    occ = block_world(23, 17)
    px = np.where(occ, 0, 254).astype(np.uint8)
    if negate:
        px = 255 - px
    y = write_ros(tmp_path, "room", px, 0.1, (-1.0, 2.5, 0.0), negate)
    sc = map_scenario(y, (-0.8, 2.7), (1.1, 4.0))
    assert sc.map_info.origin == (-1.0, 2.5)
    assert np.allclose(sc.bounds, [[-1.0, 2.5], [1.3, 4.2]])
    assert np.array_equal(sc.map_occupancy(), occ[::-1])


def test_ros_png_with_alpha_and_unknown(tmp_path):
    occ = block_world(15, 11)
    rgba = np.zeros(occ.shape + (4,), dtype=np.uint8)
    rgba[..., :3] = np.where(occ, 0, 255)[..., None]
    rgba[..., 3] = 255
    # an unknown pixel, top-left: in trinary mode map_server averages alpha in, so grey 120 with
    # alpha 255 has the mean 153.75, occ 0.40, between the thresholds
    rgba[0, 0, :3] = 120
    y = write_ros(tmp_path, "alpha", rgba, 1.0, fmt="png")
    sc = map_scenario(y, (2.5, 2.5), (12.5, 8.5))
    expect = occ.copy()
    expect[0, 0] = True  # unknown is occupied by default
    assert np.array_equal(sc.map_occupancy(), expect[::-1])
    free = map_scenario(y, (2.5, 2.5), (12.5, 8.5), unknown="free")
    assert not free.map_occupancy()[-1, 0]
    # grey + alpha too
    la = np.stack([np.where(occ, 0, 255), np.full(occ.shape, 255)], axis=-1).astype(np.uint8)
    y2 = write_ros(tmp_path, "la", la, 1.0, fmt="png")
    assert np.array_equal(map_scenario(y2, (2.5, 2.5), (12.5, 8.5)).map_occupancy(), occ[::-1])


def test_scenario_file_with_map_resolves_relative_paths(tmp_path):
    (tmp_path / "maps").mkdir()
    write_movingai(tmp_path / "maps" / "block.map", block_world())
    f = tmp_path / "scene.yaml"
    f.write_text("version: 1\nrobot: {start: [2.5, 14.5], goal: [38.5, 14.5], radius: 0.5}\n"
                 "map: {file: maps/block.map}\nobstacles:\n  - {shape: circle, center: [10, 5], radius: 1}\n", encoding="utf-8")
    sc = apfplan.load(f)
    assert sc.has_map and len(sc.obstacles) == 1
    assert sc.map_spec == {"file": "maps/block.map"}
    # round trip keeps the reference; overrides keep the map
    assert "file: maps/block.map" in sc.to_yaml()
    assert sc.with_settings(["robot.radius=0.25"]).has_map


def test_numpy_grid_map():
    occ = block_world()[::-1]  # bottom-up, as GridMap takes it
    sc = apfplan.Scenario(None, (7.5, 11.5), (43.5, 11.5), robot_radius=0.5,
                          map=apfplan.GridMap(occ, resolution=1.0, origin=(5.0, -3.0)))
    assert np.array_equal(sc.map_occupancy(), occ)
    assert np.array_equal(sc.bounds, [[5, -3], [46, 26]])


@given(st.integers(1, 9), st.integers(1, 9), st.integers(0, 2**32 - 1))
def test_map_distance_field_matches_exact_at_lattice(w, h, seed):
    occ = np.random.default_rng(seed).random((h, w)) < 0.3
    sc = apfplan.Scenario([[-1, -1], [w + 1, h + 1]], (-0.5, -0.5), (w + 0.5, h + 0.5), map=apfplan.GridMap(occ))
    d = sc.map_distance()
    s = sc.map_info.subdivisions
    assert d.shape == (s * h + 1, s * w + 1)
    cells = np.argwhere(occ)
    if len(cells) == 0:
        assert np.all(np.isinf(d))
        return
    js, is_ = np.mgrid[0:s * h + 1, 0:s * w + 1] / s
    best = np.full(d.shape, np.inf)
    for j, i in cells:
        dx = np.maximum.reduce([i - is_, is_ - (i + 1), np.zeros_like(is_)])
        dy = np.maximum.reduce([j - js, js - (j + 1), np.zeros_like(js)])
        best = np.minimum(best, np.hypot(dx, dy))
    assert np.allclose(d, best, atol=1e-12)


# --------------------------------------------------------------------------------------------
# planning: map vs the same world as polygons
# --------------------------------------------------------------------------------------------
@pytest.mark.parametrize("planner", ["traditional", "paper"])
@pytest.mark.parametrize("start,goal", [((3.0, 14.0), (37.0, 15.5)), ((3.0, 3.0), (37.0, 25.0))])
def test_map_and_polygons_give_the_same_outcome(tmp_path, planner, start, goal):
    p = write_movingai(tmp_path / "block.map", block_world())
    on_map = map_scenario(p, start, goal, radius=0.5)
    rc, out, err = run_cli("map", "polygons", p, "--tolerance", "0", "--start", f"{start[0]},{start[1]}",
                           "--goal", f"{goal[0]},{goal[1]}", "--radius", "0.5", "-o", tmp_path / "poly.yaml")
    assert rc == 0, err
    poly = apfplan.load(tmp_path / "poly.yaml")
    assert not poly.has_map and len(poly.obstacles) == 1
    a, b = apfplan.plan(on_map, planner=planner), apfplan.plan(poly, planner=planner)
    assert a.status == b.status
    if a.reached:
        assert abs(a.path_length - b.path_length) < 0.05 * b.path_length
    assert a.min_clearance > 0 and b.min_clearance > 0


def test_collision_with_the_map_is_reported(tmp_path):
    occ = np.zeros((10, 10), dtype=bool)
    occ[:, 5] = True
    p = write_movingai(tmp_path / "wall.map", occ)
    sc = map_scenario(p, (2.0, 5.0), (8.0, 5.0), radius=0.2)
    r = apfplan.plan(sc, planner="traditional", repulsive={"gain": 1e-12})
    assert r.status == "collision"
    assert r.collision.obstacle == "map"
    assert r.path[-1][0] + 0.2 >= 5.0 - 1e-9 or r.path[-2][0] <= 5.0


# --------------------------------------------------------------------------------------------
# CLI
# --------------------------------------------------------------------------------------------
_CAPSYS = None


@pytest.fixture(autouse=True)
def _capsys(capsys):
    global _CAPSYS
    _CAPSYS = capsys
    yield


def run_cli(*args):
    return run(_CAPSYS, *args)


def test_cli_plan_and_plot_on_a_ros_map(tmp_path):
    y = write_ros(tmp_path, "office", np.where(block_world(), 0, 254).astype(np.uint8), 0.1, (1.0, 1.0, 0.0))
    rc, out, err = run_cli("plan", y, "--start", "1.3,2.4", "--goal", "4.8,2.5", "-p", "paper", "--json")
    assert rc in (0, 1), err
    d = json.loads(out)
    assert d["status"] in apfplan.STATUSES and d["scenario"] == "office"
    rc, out, err = run_cli("plot", y, "--start", "1.3,2.4", "--goal", "4.8,2.5", "--field", "-o", tmp_path / "o.png")
    assert rc == 0, err
    assert (tmp_path / "o.png").stat().st_size > 5000
    rc, out, err = run_cli("validate", y)
    assert rc == 0 and "41 x 29 cells" in out


def test_cli_map_needs_start_and_goal(tmp_path):
    p = write_movingai(tmp_path / "block.map", block_world())
    line = assert_usage_error(*run_cli("plan", p))
    assert "--start" in line and "--goal" in line
    line = assert_usage_error(*run_cli("plan", p, "--start", "20,15", "--goal", "2,2"))
    assert "--start: (20, 15) is inside or touching an occupied map cell" in line


def test_cli_scen(tmp_path):
    write_movingai(tmp_path / "block.map", block_world())
    scen = tmp_path / "block.map.scen"
    scen.write_text("version 1\n0\tmaps/block.map\t41\t29\t2\t14\t38\t14\t37.5\n1\tblock.map\t41\t29\t2\t2\t38\t26\t42.0\n"
                    "1\tblock.map\t41\t29\t3\t3\t6\t6\t4.24264069\n", encoding="utf-8")
    assert len(read_scen(scen)) == 3
    out_csv = tmp_path / "r.csv"
    rc, out, err = run_cli("scen", scen, "-p", "paper,traditional", "-o", out_csv)
    assert rc == 0, err
    assert "bucket 000" in out and "bucket 001" in out
    rows = list(csv.DictReader(out_csv.open()))
    assert len(rows) == 6
    assert {r["family"] for r in rows} == {"bucket 000", "bucket 001"}
    assert all(float(r["optimal_length"]) > 0 for r in rows)
    rc, out, err = run_cli("scen", scen, "--bucket", "1", "--limit", "1", "-p", "paper")
    assert rc == 0 and "bucket 001" in out and "bucket 000" not in out


def test_cli_map_polygons(tmp_path):
    occ = np.zeros((21, 33), dtype=bool)
    occ[3:18, 4] = True
    occ[3, 4:29] = True
    occ[3:18, 28] = True
    occ[17, 4:29] = True  # a closed room: a region with a hole
    occ[9:12, 12:20] = True
    p = write_movingai(tmp_path / "room.map", occ)
    rc, out, err = run_cli("map", "polygons", p, "--tolerance", "0.5", "-o", tmp_path / "room.yaml")
    assert rc == 0, err
    sc = apfplan.load(tmp_path / "room.yaml")  # every polygon passes the core's validation
    assert len(sc.obstacles) >= 3  # the ring is split into hole-free pieces
    from conftest import clearance

    # the polygons cover the occupied cells (within the tolerance)
    j, i = np.nonzero(occ[::-1])
    centres = np.column_stack([i + 0.5, j + 0.5])
    assert np.all(clearance(sc, centres) + sc.robot_radius <= 0.5 + 1e-9)


@pytest.mark.parametrize("case,expect", [
    ("missing_image", "office.yaml:1: image: cannot read"),
    ("threshold", "office.yaml:5: occupied_thresh: must be in [0, 1], got 1.5"),
    ("missing_key", "office.yaml"),
    ("bad_row", "maze.map:6: row 1 has 4 cells, expected 5"),
    ("bad_header", "maze.map:1: type: expected `octile`, got `grid`"),
    ("bad_scen", "maze.map.scen:2: expected 9 tab-separated fields"),
])
def test_malformed_files_are_one_line_errors(tmp_path, case, expect):
    px = np.full((5, 5), 254, dtype=np.uint8)
    maze = tmp_path / "maze.map"
    maze.write_text("type octile\nheight 3\nwidth 5\nmap\n.....\n.....\n.....\n", encoding="utf-8")
    if case == "missing_image":
        y = write_ros(tmp_path, "office", px)
        (tmp_path / "office.pgm").unlink()
        args = ("plan", y, "--start", "0.1,0.1", "--goal", "0.4,0.4")
    elif case == "threshold":
        y = write_ros(tmp_path, "office", px)
        y.write_text(y.read_text().replace("occupied_thresh: 0.65", "occupied_thresh: 1.5"))
        args = ("plan", y, "--start", "0.1,0.1", "--goal", "0.4,0.4")
    elif case == "missing_key":
        y = write_ros(tmp_path, "office", px)
        y.write_text(y.read_text().replace("resolution: 0.1\n", ""))
        args = ("validate", y)
    elif case == "bad_row":
        maze.write_text("type octile\nheight 3\nwidth 5\nmap\n.....\n....\n.....\n", encoding="utf-8")
        args = ("plan", maze, "--start", "0.5,0.5", "--goal", "4.5,2.5")
    elif case == "bad_header":
        maze.write_text("type grid\nheight 3\nwidth 5\nmap\n", encoding="utf-8")
        args = ("validate", maze)
    else:
        scen = tmp_path / "maze.map.scen"
        scen.write_text("version 1\n0\tmaze.map\t5\t3\t0\t0\t4\n", encoding="utf-8")
        args = ("scen", scen)
    line = assert_usage_error(*run_cli(*args))
    assert expect in line, line
    assert str(tmp_path) in line  # the full path of the file at fault


def test_console_script_map_error_has_no_traceback(tmp_path, console_script):
    import subprocess

    maze = tmp_path / "maze.map"
    maze.write_text("type octile\nheight 2\nwidth 3\nmap\n...\n..\n", encoding="utf-8")
    p = subprocess.run([str(console_script), "plan", str(maze), "--start", "0.5,0.5", "--goal", "2.5,1.5"],
                       capture_output=True, text=True)
    assert p.returncode == 2 and p.stdout == ""
    assert p.stderr.strip() == f"apfplan: error: {maze}:6: row 1 has 2 cells, expected 3"


def test_bundled_maps():
    sc = apfplan.load("office-map")
    assert sc.has_map and sc.moving == [0]
    assert apfplan.plan(sc, planner="paper").reached
    from apfplan.scenario import bundled_map_dir

    d = bundled_map_dir()
    for f in ("office.yaml", "office.pgm", "rooms-64.map", "rooms-64.map.scen"):
        assert (d / f).stat().st_size < 100_000
    assert len(read_scen(d / "rooms-64.map.scen")) == 24


def test_resolution_out_of_range_is_a_one_line_error(capsys, tmp_path):
    m = tmp_path / "tiny.map"
    m.write_text("type octile\nheight 2\nwidth 2\nmap\n..\n..\n")
    for res in ("1e-300", "1e12"):
        p = tmp_path / f"s{res}.yaml"
        p.write_text(f"version: 1\nmap: {{file: tiny.map, resolution: {res}}}\nrobot: {{start: [0.5, 0.5], goal: [1.5, 1.5]}}\n")
        line = assert_usage_error(*run(capsys, "validate", p))
        assert f"{p.name}:2: map.resolution: must be in [1e-6, 1e9]" in line, line


def test_a_blocked_scen_problem_names_its_line(capsys, tmp_path):
    (tmp_path / "b.map").write_text("type octile\nheight 2\nwidth 3\nmap\n@..\n...\n")
    scen = tmp_path / "b.map.scen"
    scen.write_text("version 1\n0\tb.map\t3\t2\t0\t0\t2\t1\t2.5\n")
    line = assert_usage_error(*run(capsys, "scen", scen))
    assert "b.map.scen:2: start:" in line and "--start" not in line, line


def test_an_image_given_as_the_map_file_says_what_to_give(capsys, tmp_path):
    from PIL import Image

    Image.new("L", (4, 3), 255).save(tmp_path / "plain.pgm")
    p = tmp_path / "s.yaml"
    p.write_text("version: 1\nmap: {file: plain.pgm}\nrobot: {start: [0.5, 0.5], goal: [2.5, 1.5]}\n")
    line = assert_usage_error(*run(capsys, "validate", p))
    assert "s.yaml:2: map.file:" in line and "is an image; give the ROS map YAML" in line, line
