"""The benchmark suite: generated scenario families, the optimal length (visibility graph),
path metrics, parallel planning, the streaming sweep (resume, Dask, Parquet), the
``generate`` / ``bench`` / ``bench report`` commands and the Wilson interval.

Independent checks use the numpy geometry oracle of conftest (``geo``) and hand-computed
values; scenario counts are kept small so the file runs in well under a minute.
"""

from __future__ import annotations

import csv
import math
import shutil
import subprocess

import numpy as np
import pytest

import apfplan
from apfplan import Circle, Rectangle, Scenario, ScenarioError, _core, bench
from conftest import assert_usage_error, run

FAMILIES = tuple(_core.families())
DOCUMENTED_FAMILIES = {"random", "gnron", "u-trap", "narrow-gap", "lattice", "cylinders", "clutter"}
SWEEP_PLANNERS = ["traditional", "paper", "astar", "astar-smooth"]


def _gen(family: str, count: int, seed: int) -> list[Scenario]:
    return bench.generate(family, count, seed)


def _bm(sc: Scenario) -> dict:
    return sc.to_dict()["benchmark"]


def _arr(points) -> np.ndarray:
    return np.ascontiguousarray(np.asarray(points, dtype=np.float64))


def _key(rows) -> list[tuple]:
    """Rows as sorted tuples of strings, timing columns left out (order-free comparison)."""
    keep = [c for c in bench.COLUMNS if c not in bench.TIMING_COLUMNS]
    return sorted(tuple(str(r[c]) for c in keep) for r in rows)


def _as_strings(rows) -> list[dict]:
    return [{c: str(r[c]) for c in bench.COLUMNS} for r in rows]


def _interrupt_after_first_chunk(calls: list):
    def progress(done: int, total: int) -> None:
        calls.append((done, total))
        raise KeyboardInterrupt

    return progress






@pytest.fixture(scope="module")
def sample() -> dict[str, list[Scenario]]:
    """Ten generated scenarios of every family (seed 3)."""
    return {f: _gen(f, 10, 3) for f in FAMILIES}


# --------------------------------------------------------------------------------------------
# 1. generators
# --------------------------------------------------------------------------------------------
def test_families_are_the_documented_seven():
    assert set(FAMILIES) == DOCUMENTED_FAMILIES
    assert len(FAMILIES) == len(set(FAMILIES))
    assert bench.families() == list(FAMILIES)


@pytest.mark.parametrize("family", FAMILIES)
def test_generated_scenarios_are_valid(family, sample, geo):
    scs = sample[family]
    assert len(scs) == 10
    for i, sc in enumerate(scs):
        assert isinstance(sc, Scenario)
        # the YAML is a valid scenario file that loads back to the same scenario
        again = Scenario.from_text(sc.to_yaml())
        assert again.to_yaml() == sc.to_yaml()
        assert sc.name == f"{family}-3-{i:04d}"
        assert not sc.moving
        (x0, y0), (x1, y1) = sc.bounds
        r = sc.robot_radius
        for p in (sc.start, sc.goal):
            assert _core.is_free(sc._core, float(p[0]), float(p[1])), (sc.name, p)
            assert x0 + r < p[0] < x1 - r and y0 + r < p[1] < y1 - r
        # independently: the robot disc at start and goal is clear of every obstacle
        assert np.all(geo.clearance(sc, np.array([sc.start, sc.goal])) > 0), sc.name


@pytest.mark.parametrize("family", FAMILIES)
def test_generation_is_deterministic(family):
    a = [s.to_yaml() for s in _gen(family, 5, 42)]
    b = [s.to_yaml() for s in _gen(family, 5, 42)]
    assert a == b


@pytest.mark.parametrize("family", FAMILIES)
def test_different_seeds_give_different_scenarios(family):
    a = [s.to_dict() for s in _gen(family, 5, 1)]
    b = [s.to_dict() for s in _gen(family, 5, 2)]
    for x, y in zip(a, b):
        x.pop("name"), y.pop("name"), x.pop("benchmark"), y.pop("benchmark")
        assert x != y  # not only the name: the scene itself differs


@pytest.mark.parametrize("family", FAMILIES)
def test_scenario_i_does_not_depend_on_count(family):
    five = [s.to_yaml() for s in _gen(family, 5, 9)]
    ten = [s.to_yaml() for s in _gen(family, 10, 9)]
    assert ten[:5] == five
    assert len(set(ten)) == 10


@pytest.mark.parametrize("family", FAMILIES)
def test_benchmark_section(family, sample):
    for i, sc in enumerate(sample[family]):
        b = _bm(sc)
        assert b["family"] == family and b["seed"] == 3 and b["index"] == i
        lo, hi = b["optimal_length"], b["optimal_upper"]
        assert isinstance(lo, float) and isinstance(hi, float) and math.isfinite(lo) and math.isfinite(hi)
        assert lo <= hi * (1 + 1e-9), sc.name
        straight = float(np.linalg.norm(sc.goal - sc.start))
        assert lo >= straight * (1 - 1e-12), sc.name
        # the two bounds are close (a few tenths of a per cent at most)
        assert hi <= lo * 1.01
        assert isinstance(b["params"], dict) and b["params"]


@pytest.mark.parametrize("family", FAMILIES)
def test_generated_scenarios_are_solvable(family, sample, geo):
    for sc in sample[family]:
        b = _bm(sc)
        low = _core.shortest_path(sc._core, False)
        up = _core.shortest_path(sc._core, True)
        assert low is not None and up is not None, sc.name
        assert low[0] == pytest.approx(b["optimal_length"], rel=1e-12)
        assert up[0] == pytest.approx(b["optimal_upper"], rel=1e-12)
        pts = np.asarray(up[1])
        assert np.array_equal(pts[0], sc.start) and np.array_equal(pts[-1], sc.goal)
        assert np.sum(np.linalg.norm(np.diff(pts, axis=0), axis=1)) == pytest.approx(up[0], rel=1e-12)
        # the tangent path stays clear of every obstacle up to rounding (oracle)
        diag = float(np.linalg.norm(sc.bounds[1] - sc.bounds[0]))
        assert geo.path_segment_clearance(sc, pts).min() >= -1e-9 * diag, sc.name
        path, secs = _core.grid_astar(sc._core, False)
        assert path is not None, sc.name
        assert secs >= 0
        assert np.allclose(path[0], sc.start) and np.allclose(path[-1], sc.goal)
        assert _core.path_metrics(sc._core, path)["collision_free"], sc.name


def test_upper_bound_path_passes_the_benchmark_validity_check(sample):
    bad = []
    for sc in sample["u-trap"]:
        up = _core.shortest_path(sc._core, True)
        if not _core.path_metrics(sc._core, _arr(up[1]))["collision_free"]:
            bad.append(sc.name)
    assert bad == []


def test_gnron_goal_within_influence_of_an_obstacle(geo):
    for sc in _gen("gnron", 20, 5):
        params = _bm(sc)["params"]
        gap, d0 = params["gap"], params["d0"]
        influence = sc.planner_params()["repulsive"]["influence"]
        assert d0 == pytest.approx(influence, abs=1e-3)  # d0 of the family is the planner's
        assert 0.2 * d0 - 1e-3 <= gap <= 0.8 * d0 + 1e-3
        assert gap < influence
        # exact: the nearest obstacle's clearance at the goal is the gap (< d0), and even its
        # surface (clearance + robot radius) is inside the influence distance
        c = float(geo.clearance(sc, sc.goal)[0])
        assert 0 < c < influence, sc.name
        assert c <= gap + 2e-3  # the near obstacle, up to the 3-decimal rounding
        surface = min(float(geo.shape_distance(g, sc.goal)[0][0]) for g in sc.obstacle_geometry())
        assert surface < influence
        # and the core agrees: the traditional field at the goal has a repulsive part
        u = apfplan.potential(sc, sc.goal, planner="traditional")[0]
        u_out_of_reach = apfplan.potential(sc, sc.goal, planner="traditional", repulsive={"influence": c / 2})[0]
        assert u > u_out_of_reach


def test_narrow_gap_width(geo):
    for sc in _gen("narrow-gap", 10, 5):
        p = _bm(sc)["params"]
        d = 2 * sc.robot_radius
        assert 1.5 <= p["gap_diameters"] <= 4.0
        assert 1.5 * d - 1e-2 <= p["gap"] <= 4.0 * d + 1e-2
        assert p["gap"] == pytest.approx(p["gap_diameters"] * d, abs=2e-3)
        # the geometry: two wall pieces, the gap between them is the recorded one
        g = sc.obstacle_geometry()
        assert len(g) == 2 and all(s[0] == "polygon" for s in g)
        lower, upper = sorted(g, key=lambda s: min(v[1] for v in s[1]))
        gap = min(v[1] for v in upper[1]) - max(v[1] for v in lower[1])
        assert gap == pytest.approx(p["gap"], abs=2e-3)
        # the walls cut across the whole workspace: the gap is the only way through
        (_, y0), (_, y1) = sc.bounds
        assert min(v[1] for v in lower[1]) < y0 and max(v[1] for v in upper[1]) > y1
        xs = [v[0] for v in lower[1]]
        assert sc.start[0] < min(xs) and max(xs) < sc.goal[0]


def test_lattice_start_left_goal_right():
    for sc in _gen("lattice", 8, 5):
        (x0, _), (x1, _) = sc.bounds
        mid = (x0 + x1) / 2
        xs = [g[1][0] for g in sc.obstacle_geometry()]
        assert xs and all(g[0] == "circle" for g in sc.obstacle_geometry())
        assert sc.start[0] < mid < sc.goal[0]
        # start and goal lie beyond the cylinder field, on opposite sides
        assert sc.start[0] < min(xs) and sc.goal[0] > max(xs)
        assert _bm(sc)["params"]["cylinders"] == len(xs)


def test_generate_rejects_bad_family_and_count():
    with pytest.raises(ScenarioError, match="did you mean `lattice`"):
        bench.generate("latice", 3, 0)
    for n in (0, -3):
        with pytest.raises(ScenarioError, match="--count"):
            bench.generate("lattice", n, 0)


# --------------------------------------------------------------------------------------------
# 2. the optimum
# --------------------------------------------------------------------------------------------
def test_empty_scene_optimum_is_the_straight_line():
    sc = Scenario(bounds=[[0, 0], [100, 60]], start=[10, 20], goal=[85, 50], robot_radius=1.0)
    straight = math.hypot(75, 30)
    for upper in (False, True):
        length, pts = _core.shortest_path(sc._core, upper)
        assert length == pytest.approx(straight, rel=1e-12)
        assert np.allclose(pts, [[10, 20], [85, 50]])


def test_no_optimum_when_the_only_gap_is_too_narrow():
    # a wall across the workspace with a gap of 1.6 < 2 r: no way through for the robot
    sc = Scenario(bounds=[[0, 0], [100, 60]], start=[10, 30], goal=[90, 30], robot_radius=1.0,
                  obstacles=[Rectangle([50, 12], [4, 34.2]), Rectangle([50, 48], [4, 34.2])])
    assert _core.shortest_path(sc._core, False) is None
    assert _core.shortest_path(sc._core, True) is None
    assert _core.grid_astar(sc._core, False)[0] is None
    assert bench.make_item("wall", "file", sc).optimal_length is None


def test_square_detour_point_robot_is_exact():
    # square [45, 55] x [25, 35] on the route from (10, 30) to (90, 30): over a corner, along
    # the side, over the other corner
    sc = Scenario(bounds=[[0, 0], [100, 60]], start=[10, 30], goal=[90, 30],
                  obstacles=[Rectangle([50, 30], [10, 10])], robot_radius=0.0)
    expected = 2 * math.hypot(35, 5) + 10
    for upper in (False, True):
        length, pts = _core.shortest_path(sc._core, upper)
        # the upper bound keeps a margin of 1e-7 * diagonal from the obstacles
        assert length == pytest.approx(expected, rel=1e-12 if not upper else 1e-6)
        assert length >= expected - 1e-9
        assert len(pts) == 4
        assert np.allclose(np.abs(pts[1:3] - [50, 30]), [[5, 5], [5, 5]])


def test_square_detour_disc_robot_between_bounds():
    # robot radius 1: the inflated square has rounded corners; the true optimum is two tangent
    # segments to the corner circles, two arcs and the side
    r = 1.0
    sc = Scenario(bounds=[[0, 0], [100, 60]], start=[10, 30], goal=[90, 30],
                  obstacles=[Rectangle([50, 30], [10, 10])], robot_radius=r)
    d = math.hypot(35, 5)
    beta = math.atan2(5, 35) + math.asin(r / d)  # heading of the tangent; the arc turns it to 0
    true = 2 * (math.sqrt(d * d - r * r) + r * beta) + 10
    lo, _ = _core.shortest_path(sc._core, False)
    hi, pts = _core.shortest_path(sc._core, True)
    assert lo <= true * (1 + 1e-12)
    assert true <= hi * (1 + 1e-12)
    assert lo == pytest.approx(true, rel=2e-4)
    assert hi == pytest.approx(true, rel=2e-4)
    # and make_item records both bounds for a scenario without a benchmark section
    item = bench.make_item("sq", "file", sc)
    assert item.optimal_length == lo and item.optimal_upper == hi
    # the detour goes around the square (above or below), never through it
    assert np.max(np.abs(np.asarray(pts)[:, 1] - 30)) >= 6 - 1e-9


@pytest.mark.parametrize("family", FAMILIES)
def test_optimum_never_longer_than_a_found_path(family, sample):
    checked = 0
    for sc in sample[family]:
        lo = _bm(sc)["optimal_length"]
        for smooth in (False, True):
            path, _ = _core.grid_astar(sc._core, smooth)
            if path is not None and _core.path_metrics(sc._core, path)["collision_free"]:
                assert _core.path_metrics(sc._core, path)["path_length"] >= lo - 1e-6, (sc.name, smooth)
                checked += 1
    for preset, _ in apfplan.presets():
        for sc, r in zip(sample[family], apfplan.plan_many(sample[family], planner=preset, jobs=2)):
            if not r.reached:
                continue
            # a reached APF path ends within goal_tolerance of the goal; with the last leg to the
            # goal itself (when that leg is free) it is a start-goal path like the optimum's
            full = np.vstack([r.path, sc.goal])
            m = _core.path_metrics(sc._core, full)
            if m["collision_free"]:
                assert m["path_length"] >= _bm(sc)["optimal_length"] - 1e-6, (sc.name, preset)
                checked += 1
    assert checked >= 20


def test_optimum_never_longer_than_ompl_paths():
    pytest.importorskip("ompl")
    items = bench.resolve_sets(["narrow-gap"], count=2, seed=1) + bench.resolve_sets(["lattice"], count=1, seed=1)
    for it in items:
        for planner in bench.OMPL_PLANNERS:
            row = bench.run_ompl(it, planner)
            assert row["status"] in ("reached", "collision", "failed")
            if row["status"] == "reached":
                assert row["path_length"] >= it.optimal_length - 1e-6, (it.id, planner)
                assert row["length_ratio"] == row["path_length"] / it.optimal_length


def test_reached_length_ratio_is_at_least_one():
    items = bench.resolve_sets(["narrow-gap"], count=10, seed=3)
    rows = bench.sweep(items, ["traditional"], None).rows
    ratios = [r["length_ratio"] for r in rows if r["reached"]]
    assert ratios
    assert min(ratios) >= 1 - 1e-9


# --------------------------------------------------------------------------------------------
# 3. metrics
# --------------------------------------------------------------------------------------------
@pytest.fixture(scope="module")
def disc_scene() -> Scenario:
    return Scenario(bounds=[[0, 0], [100, 60]], start=[10, 30], goal=[90, 30],
                    obstacles=[Circle([50, 30], 5)], robot_radius=1.0)


def test_metrics_straight_path(disc_scene):
    path = _arr([[10, 10], [20, 10], [30, 10], [45, 10]])
    m = _core.path_metrics(disc_scene._core, path)
    assert m["path_length"] == pytest.approx(35.0, rel=1e-12)
    assert m["heading_change_per_length"] == 0.0
    assert m["max_curvature"] == 0.0
    assert m["collision_free"] is True


def test_metrics_l_shaped_path(disc_scene):
    path = _arr([[10, 10], [11, 10], [11, 11]])
    m = _core.path_metrics(disc_scene._core, path)
    assert m["path_length"] == pytest.approx(2.0, rel=1e-12)
    assert m["heading_change_per_length"] == pytest.approx((math.pi / 2) / 2, rel=1e-12)
    assert m["max_curvature"] == pytest.approx((math.pi / 2) / 1, rel=1e-12)


def test_metrics_curvature_uses_mean_segment_length_and_skips_repeats(disc_scene):
    # segments 1 and 3 with a right angle: curvature (pi/2) / 2; a repeated point changes nothing
    path = _arr([[10, 10], [11, 10], [11, 10], [11, 13]])
    m = _core.path_metrics(disc_scene._core, path)
    assert m["path_length"] == pytest.approx(4.0, rel=1e-12)
    assert m["max_curvature"] == pytest.approx((math.pi / 2) / 2, rel=1e-12)
    assert m["heading_change_per_length"] == pytest.approx((math.pi / 2) / 4, rel=1e-12)
    # two turns: the sharper one (relative to its segments) is the maximum; heading changes add
    zig = _arr([[10, 10], [12, 10], [12, 12], [12.5, 12.5]])
    m = _core.path_metrics(disc_scene._core, zig)
    length = 4 + math.sqrt(0.5)
    assert m["path_length"] == pytest.approx(length, rel=1e-12)
    assert m["heading_change_per_length"] == pytest.approx((math.pi / 2 + math.pi / 4) / length, rel=1e-12)
    k1 = (math.pi / 2) / 2
    k2 = (math.pi / 4) / (0.5 * (2 + math.sqrt(0.5)))
    assert m["max_curvature"] == pytest.approx(max(k1, k2), rel=1e-12)


def test_metrics_clearance_of_points_at_known_distances(disc_scene, geo):
    # disc centre (50, 30) radius 5, robot radius 1: clearance = distance - 6
    path = _arr([[60, 30], [50, 42], [35, 30]])
    m = _core.path_metrics(disc_scene._core, path)
    assert m["min_clearance"] == pytest.approx(4.0, rel=1e-12)
    assert m["mean_clearance"] == pytest.approx((4 + 6 + 9) / 3, rel=1e-12)
    c = geo.clearance(disc_scene, path)
    assert m["min_clearance"] == pytest.approx(c.min(), rel=1e-12)
    assert m["mean_clearance"] == pytest.approx(c.mean(), rel=1e-12)
    assert m["collision_free"] is True  # the segments go around the disc


def test_metrics_collision_of_a_segment_crossing_an_obstacle(disc_scene):
    # both end points are free; the segment between them crosses the disc
    path = _arr([[40, 30], [60, 30]])
    assert _core.is_free(disc_scene._core, 40, 30) and _core.is_free(disc_scene._core, 60, 30)
    m = _core.path_metrics(disc_scene._core, path)
    assert m["collision_free"] is False
    assert m["min_clearance"] == pytest.approx(4.0)
    # grazing within the robot radius is a collision too; passing by is not
    assert _core.path_metrics(disc_scene._core, _arr([[40, 35.5], [60, 35.5]]))["collision_free"] is False
    assert _core.path_metrics(disc_scene._core, _arr([[40, 36.5], [60, 36.5]]))["collision_free"] is True
    # leaving the workspace is invalid
    assert _core.path_metrics(disc_scene._core, _arr([[10, 10], [10, 0.5]]))["collision_free"] is False


# --------------------------------------------------------------------------------------------
# 4. plan_many
# --------------------------------------------------------------------------------------------
def test_plan_many_equals_sequential_plans_in_order():
    scs = [sc for f in FAMILIES for sc in _gen(f, 6, 2)]
    assert len(scs) == 6 * len(FAMILIES) == 42
    for preset in ("traditional", "paper"):
        seq = [apfplan.plan(sc, planner=preset) for sc in scs]
        par = apfplan.plan_many(scs, planner=preset, jobs=2)
        assert len(par) == len(seq)
        for sc, a, b in zip(scs, seq, par):
            assert b.planner == a.planner == preset
            assert (b.status, b.steps) == (a.status, a.steps), sc.name
            assert np.array_equal(b.path, a.path), sc.name
            assert np.array_equal(b.path[0], sc.start)
            assert b.path_length == a.path_length and b.min_clearance == a.min_clearance
        # the results differ between scenarios, so equal lists mean the order is kept
        assert len({(r.steps, r.path_length) for r in par}) > 20
    rev = apfplan.plan_many(scs[::-1], planner="paper", jobs=2)
    assert [r.path_length for r in rev] == [r.path_length for r in apfplan.plan_many(scs, planner="paper", jobs=2)][::-1]


# --------------------------------------------------------------------------------------------
# 5. sweep
# --------------------------------------------------------------------------------------------
@pytest.fixture(scope="module")
def sweep_items() -> list[bench.Item]:
    return bench.resolve_sets(["narrow-gap", "gnron"], count=6, seed=1)


@pytest.fixture(scope="module")
def full_sweep(sweep_items, tmp_path_factory):
    out = tmp_path_factory.mktemp("sweep") / "full.csv"
    rows = bench.sweep(sweep_items, SWEEP_PLANNERS, out, jobs=2, chunk=5).rows
    return out, rows


def _last_leg(it, planner):
    """Distance from a run's last path point to the goal (APF stops within the tolerance)."""
    if planner in bench.GRID_PLANNERS or planner in bench.OMPL_PLANNERS:
        return 0.0
    return apfplan.plan(it.scenario, planner=planner).final_goal_distance


def test_resolve_sets_items(sweep_items):
    assert len(sweep_items) == 12
    for it in sweep_items[:6]:
        assert it.family == "narrow-gap"
    for k, it in enumerate(sweep_items):
        b = _bm(it.scenario)
        assert it.id == it.scenario.name
        assert (it.seed, it.index) == (1, k % 6)
        assert it.optimal_length == b["optimal_length"] and it.optimal_upper == b["optimal_upper"]


def test_sweep_rows_are_complete_and_consistent(full_sweep, sweep_items):
    out, rows = full_sweep
    with open(out, newline="", encoding="utf-8") as f:
        assert next(csv.reader(f)) == bench.COLUMNS
    assert len(rows) == len(sweep_items) * len(SWEEP_PLANNERS)
    by_id = {it.id: it for it in sweep_items}
    assert {(r["scenario"], r["planner"]) for r in rows} == {(i, p) for i in by_id for p in SWEEP_PLANNERS}
    statuses = set(apfplan.STATUSES) | {"failed"}
    for r in rows:
        assert set(r) == set(bench.COLUMNS)
        it = by_id[r["scenario"]]
        assert r["family"] == it.family and r["seed"] == it.seed and r["index"] == it.index
        assert r["optimal_length"] == it.optimal_length and r["optimal_upper"] == it.optimal_upper
        assert r["status"] in statuses
        if r["planner"] in bench.GRID_PLANNERS:
            assert r["status"] in ("reached", "collision", "failed")
            assert r["escapes"] == 0
        assert r["reached"] is (r["status"] == "reached")
        assert r["collision"] is (r["status"] == "collision")
        assert r["compute_time_s"] >= 0
        if r["reached"]:
            # the ratio counts the last leg to the goal (APF stops within the goal tolerance)
            leg = _last_leg(it, r["planner"])
            assert r["length_ratio"] == pytest.approx((r["path_length"] + leg) / r["optimal_length"], rel=1e-9)
            assert r["length_ratio"] >= r["path_length"] / r["optimal_length"] - 1e-12
            assert r["min_clearance"] > 0
        else:
            assert r["length_ratio"] == ""
        if r["planner"] in bench.GRID_PLANNERS and r["reached"]:
            assert r["length_ratio"] >= 1 - 1e-9
    # the file holds the same rows as the return value
    assert _as_strings(rows) == bench.read_rows(out)
    assert sum(r["reached"] for r in rows) > 0


def test_sweep_rows_match_direct_plans(full_sweep, sweep_items):
    _, rows = full_sweep
    it = sweep_items[0]
    r = next(r for r in rows if r["scenario"] == it.id and r["planner"] == "paper")
    p = apfplan.plan(it.scenario, planner="paper")
    assert (r["status"], r["steps"], r["escapes"]) == (p.status, p.steps, len(p.escapes))
    assert r["path_length"] == pytest.approx(p.path_length, rel=1e-12)
    assert r["min_clearance"] == pytest.approx(p.min_clearance, rel=1e-12)


def test_sweep_interrupted_and_resumed_equals_uninterrupted(full_sweep, sweep_items, tmp_path):
    out_full, _ = full_sweep
    out = tmp_path / "part.csv"
    calls: list = []
    with pytest.raises(KeyboardInterrupt):
        bench.sweep(sweep_items, SWEEP_PLANNERS, out, chunk=5, progress=_interrupt_after_first_chunk(calls))
    total = len(sweep_items) * len(SWEEP_PLANNERS)
    assert calls == [(5, total)]
    assert len(bench.read_rows(out)) == 5  # the finished chunk is on disk
    seen: list = []
    rows = bench.sweep(sweep_items, SWEEP_PLANNERS, out, chunk=5, resume=True,
                       progress=lambda d, n: seen.append((d, n))).rows
    assert seen and seen[-1] == (total - 5, total - 5)  # only the missing runs were run
    full = bench.read_rows(out_full)
    assert _key(bench.read_rows(out)) == _key(full)
    assert _key(rows) == _key(full)
    assert len(bench.read_rows(out)) == total
    # resuming a complete file runs nothing and changes nothing
    before = out.read_bytes()
    again = bench.sweep(sweep_items, SWEEP_PLANNERS, out, resume=True, progress=lambda d, n: pytest.fail("ran")).rows
    assert out.read_bytes() == before and _key(again) == _key(full)


def test_sweep_resumed_with_more_planners(full_sweep, sweep_items, tmp_path):
    out_full, _ = full_sweep
    out = tmp_path / "grow.csv"
    bench.sweep(sweep_items, ["traditional", "astar"], out)
    bench.sweep(sweep_items, SWEEP_PLANNERS, out, resume=True)
    assert _key(bench.read_rows(out)) == _key(bench.read_rows(out_full))


def test_sweep_existing_output_without_resume_is_an_error(full_sweep, sweep_items):
    out, _ = full_sweep
    before = out.read_bytes()
    with pytest.raises(ScenarioError, match="resume"):
        bench.sweep(sweep_items, SWEEP_PLANNERS, out)
    assert out.read_bytes() == before


def test_sweep_unknown_planner(sweep_items, tmp_path):
    with pytest.raises(ScenarioError, match="did you mean `astar`"):
        bench.sweep(sweep_items, ["astr"], tmp_path / "x.csv")
    assert not (tmp_path / "x.csv").exists()
    assert bench.check_planners(["apf"]) == bench.apf_planners()
    assert bench.check_planners(["astar", "apf", "astar"]) == ["astar"] + bench.apf_planners()


def test_sweep_on_dask_equals_local(full_sweep, sweep_items, tmp_path):
    pytest.importorskip("dask.distributed")
    out_full, _ = full_sweep
    out = tmp_path / "dask.csv"
    rows = bench.sweep(sweep_items, SWEEP_PLANNERS, out, chunk=5, dask="local:2").rows
    full = bench.read_rows(out_full)
    assert _key(rows) == _key(full)
    assert _key(bench.read_rows(out)) == _key(full)


def test_sweep_parquet_round_trip(full_sweep, sweep_items, tmp_path):
    pytest.importorskip("pyarrow")
    out_full, _ = full_sweep
    out = tmp_path / "r.parquet"
    rows = bench.sweep(sweep_items, SWEEP_PLANNERS, out, chunk=5).rows
    assert out.exists() and not (tmp_path / "r.parquet.partial.csv").exists()
    back = bench.read_rows(out)
    assert back == _as_strings(rows)  # timings included: the same run
    assert _key(back) == _key(bench.read_rows(out_full))


def test_sweep_parquet_interrupted_and_resumed(full_sweep, sweep_items, tmp_path):
    pytest.importorskip("pyarrow")
    out_full, _ = full_sweep
    out = tmp_path / "r.parquet"
    with pytest.raises(KeyboardInterrupt):
        bench.sweep(sweep_items, SWEEP_PLANNERS, out, chunk=5, progress=_interrupt_after_first_chunk([]))
    assert len(bench.read_rows(out)) == 5
    bench.sweep(sweep_items, SWEEP_PLANNERS, out, chunk=5, resume=True)
    assert not (tmp_path / "r.parquet.partial.csv").exists()
    assert _key(bench.read_rows(out)) == _key(bench.read_rows(out_full))


def test_sweep_parquet_resume_after_hard_crash(full_sweep, sweep_items, tmp_path):
    pytest.importorskip("pyarrow")
    out_full, _ = full_sweep
    # the state a killed Parquet sweep leaves: the streamed CSV with its first chunk, no .parquet
    part = tmp_path / "part.csv"
    with pytest.raises(KeyboardInterrupt):
        bench.sweep(sweep_items, SWEEP_PLANNERS, part, chunk=5, progress=_interrupt_after_first_chunk([]))
    out = tmp_path / "r.parquet"
    shutil.copy(part, tmp_path / "r.parquet.partial.csv")
    bench.sweep(sweep_items, SWEEP_PLANNERS, out, chunk=5, resume=True)
    assert _key(bench.read_rows(out)) == _key(bench.read_rows(out_full))


def test_sweep_with_ompl_baselines():
    pytest.importorskip("ompl")
    items = bench.resolve_sets(["narrow-gap"], count=2, seed=4)
    result = bench.sweep(items, list(bench.OMPL_PLANNERS), None)
    rows = result.rows
    assert result.skipped == ()
    assert len(rows) == 4
    for r in rows:
        assert r["status"] in ("reached", "collision", "failed")
        assert r["reached"] is (r["status"] == "reached")
        if r["reached"]:
            # OMPL paths end at the goal: the ratio is the plain one, and never below 1
            assert r["length_ratio"] == pytest.approx(r["path_length"] / r["optimal_length"], rel=1e-9)
            assert r["length_ratio"] >= 1 - 1e-9


def test_summarize_counts(full_sweep):
    _, rows = full_sweep
    summary = bench.summarize(rows)
    assert {(s["planner"], s["family"]) for s in summary} == {(p, f) for p in SWEEP_PLANNERS for f in ("narrow-gap", "gnron")}
    for s in summary:
        rs = [r for r in rows if r["planner"] == s["planner"] and r["family"] == s["family"]]
        ok = sum(r["reached"] for r in rs)
        assert s["runs"] == len(rs) == 6 and s["reached"] == ok
        assert s["success"] == ok / 6
        assert (s["ci_low"], s["ci_high"]) == bench.wilson(ok, 6)
        assert s["collisions"] == sum(r["collision"] for r in rs)
    # the summary of the file (strings) is the summary of the rows (values)
    out, _ = full_sweep
    from_file = bench.summarize(bench.read_rows(out))
    strip = lambda ss: [{k: v for k, v in s.items() if k != "median_time_s"} for s in ss]
    assert strip(from_file) == strip(summary)


# --------------------------------------------------------------------------------------------
# 6. CLI
# --------------------------------------------------------------------------------------------
def test_cli_generate_writes_valid_files(capsys, tmp_path):
    d = tmp_path / "gen"
    rc, out, err = run(capsys, "generate", "lattice", "--count", 3, "--seed", 7, "-o", d)
    assert rc == 0, err
    files = sorted(d.iterdir())
    assert [p.name for p in files] == [f"lattice-7-{i:04d}.yaml" for i in range(3)]
    mem = _gen("lattice", 3, 7)
    for p, sc in zip(files, mem):
        rc, out, err = run(capsys, "validate", p)
        assert rc == 0 and out.startswith("ok: "), err
        assert p.read_text(encoding="utf-8") == sc.to_yaml()
        assert apfplan.load(p).to_yaml() == sc.to_yaml()


def test_cli_bench_and_report(capsys, tmp_path):
    results = tmp_path / "r.csv"
    rc, out, err = run(capsys, "bench", "lattice", "--count", 5, "--planner", "traditional,astar", "-o", results)
    assert rc == 0, err
    assert "benchmark summary" in out
    assert "traditional" in out and "astar" in out and "lattice" in out
    assert "10 rows" in out
    rows = bench.read_rows(results)
    assert len(rows) == 10
    assert sorted({r["planner"] for r in rows}) == ["astar", "traditional"]
    assert len({r["scenario"] for r in rows}) == 5
    rep = tmp_path / "rep"
    rc, out, err = run(capsys, "bench", "report", results, "-o", rep)
    assert rc == 0, err
    for name in ("success.png", "length_ratio.png", "compute_time.png", "summary.md"):
        p = rep / name
        assert p.is_file() and p.stat().st_size > 0, name
    for name in ("success.png", "length_ratio.png", "compute_time.png"):
        assert (rep / name).read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    md = (rep / "summary.md").read_text(encoding="utf-8").splitlines()
    assert md[0].startswith("| family | planner |") and set(md[1]) <= set("|-")
    body = [line.split("|")[1:-1] for line in md[2:]]
    assert sorted((c[0].strip(), c[1].strip(), c[2].strip()) for c in body) == [
        ("lattice", "astar", "5"), ("lattice", "traditional", "5")]


@pytest.mark.parametrize("args, needle", [
    (("bench", "latice", "--count", "2"), "did you mean `lattice`"),
    (("generate", "latice", "-o", "{tmp}/g"), "did you mean `lattice`"),
    (("bench", "lattice", "--count", "2", "--planner", "tradtional"), "did you mean `traditional`"),
    (("bench", "lattice", "--count", "0"), "--count"),
    (("bench", "lattice", "--count", "-3"), "--count"),
    (("generate", "lattice", "--count", "0", "-o", "{tmp}/g"), "--count"),
    (("generate", "lattice", "--count", "-3", "-o", "{tmp}/g"), "--count"),
    (("bench", "lattice", "--count", "2", "-o", "{tmp}/r.txt"), ".csv or .parquet"),
    (("bench", "report", "{tmp}/r.csv"), "-o"),
    (("bench", "lattice", "--count", "2", "--jobs", "-1"), "--jobs"),
])
def test_cli_bad_arguments(capsys, tmp_path, args, needle):
    (tmp_path / "r.csv").write_text(",".join(bench.COLUMNS) + "\n", encoding="utf-8")
    args = [a.replace("{tmp}", str(tmp_path)) for a in args]
    line = assert_usage_error(*run(capsys, *args))
    assert needle in line
    assert "internal error" not in line
    assert not (tmp_path / "g").exists() and not (tmp_path / "r.txt").exists()


def test_cli_existing_output_without_resume(capsys, tmp_path):
    results = tmp_path / "r.csv"
    assert run(capsys, "bench", "lattice", "--count", 2, "--planner", "astar", "-o", results)[0] == 0
    before = results.read_bytes()
    line = assert_usage_error(*run(capsys, "bench", "lattice", "--count", 2, "--planner", "astar", "-o", results))
    assert "--resume" in line
    assert results.read_bytes() == before
    rc, out, err = run(capsys, "bench", "lattice", "--count", 3, "--planner", "astar", "-o", results, "--resume")
    assert rc == 0, err
    assert len(bench.read_rows(results)) == 3


def test_cli_console_script_usage_error(console_script, tmp_path):
    p = subprocess.run([str(console_script), "bench", "latice", "--count", "2"], capture_output=True, text=True,
                       timeout=60, cwd=tmp_path)
    assert p.returncode == 2
    assert p.stdout == ""
    assert p.stderr.splitlines() == [p.stderr.strip()] and p.stderr.startswith("apfplan: error: ")
    assert "did you mean `lattice`" in p.stderr


def test_cli_negative_seed_is_a_clean_error_or_accepted(capsys, tmp_path):
    rc, out, err = run(capsys, "generate", "lattice", "--count", 2, "--seed", -1, "-o", tmp_path / "g")
    assert rc in (0, 2)
    assert "internal error" not in err


# --------------------------------------------------------------------------------------------
# 7. wilson
# --------------------------------------------------------------------------------------------
def _wilson_roots(k: int, n: int, z: float = 1.959964) -> tuple[float, float]:
    """Independently: the bounds are the roots in p of n (k/n - p)^2 = z^2 p (1 - p)."""
    ph = k / n
    a, b, c = n + z * z, -(2 * n * ph + z * z), n * ph * ph
    disc = math.sqrt(b * b - 4 * a * c)
    return ((-b - disc) / (2 * a), (-b + disc) / (2 * a))


def test_wilson_known_values():
    lo, hi = bench.wilson(0, 10)
    assert lo == pytest.approx(0.0, abs=1e-12) and hi == pytest.approx(0.27753, abs=1e-4)
    lo, hi = bench.wilson(10, 10)
    assert lo == pytest.approx(0.72247, abs=1e-4) and hi == pytest.approx(1.0, abs=1e-12)
    lo, hi = bench.wilson(5, 10)
    assert (lo + hi) / 2 == pytest.approx(0.5, abs=1e-12)
    assert lo == pytest.approx(0.23659, abs=1e-4)
    assert bench.wilson(0, 0) == (0.0, 1.0)


@pytest.mark.parametrize("n", [1, 2, 7, 10, 33, 200])
def test_wilson_matches_the_quadratic_and_contains_the_proportion(n):
    for k in range(n + 1):
        lo, hi = bench.wilson(k, n)
        r_lo, r_hi = _wilson_roots(k, n)
        assert lo == pytest.approx(max(0.0, r_lo), abs=1e-12)
        assert hi == pytest.approx(min(1.0, r_hi), abs=1e-12)
        assert 0.0 <= lo <= hi <= 1.0
        assert lo - 1e-12 <= k / n <= hi + 1e-12
        # symmetric: k failures mirror k successes
        m_lo, m_hi = bench.wilson(n - k, n)
        assert lo == pytest.approx(1 - m_hi, abs=1e-12) and hi == pytest.approx(1 - m_lo, abs=1e-12)
    # more runs, narrower interval at the same proportion
    if n % 2 == 0:
        a, b = bench.wilson(n // 2, n), bench.wilson(n, 2 * n)
        assert b[1] - b[0] < a[1] - a[0]


def test_wilson_contains_the_proportion_exactly():
    bad = [(k, n) for n in range(1, 101) for k in range(n + 1)
           if not bench.wilson(k, n)[0] <= k / n <= bench.wilson(k, n)[1]]
    assert bad == []


def test_report_with_full_success(tmp_path):
    items = bench.resolve_sets(["narrow-gap"], count=4, seed=0)
    results = tmp_path / "r.csv"
    rows = bench.sweep(items, ["astar"], results).rows
    assert [r["reached"] for r in rows] == [True] * 4  # the precondition: 4 of 4 reached
    md = bench.report(results, tmp_path / "rep")
    assert md.is_file() and (tmp_path / "rep" / "success.png").is_file()


def test_sweep_on_dask_reads_map_files(tmp_path):
    """Scenarios with a `map:` file travel to the workers with the directory it is read from."""
    pytest.importorskip("dask.distributed")
    from apfplan.scenario import bundled_map_dir

    items = bench.resolve_sets([str(bundled_map_dir() / "office-map.yaml")], count=1, seed=1)
    local = bench.sweep(items, ["paper"], tmp_path / "local.csv").rows
    remote = bench.sweep(items, ["paper"], tmp_path / "dask.csv", dask="local:1").rows
    assert [r["status"] for r in remote] == [r["status"] for r in local] == ["reached"]
    assert remote[0]["path_length"] == local[0]["path_length"]


def test_user_files_are_reported_per_scenario(tmp_path):
    """A directory of a user's files: each file its own set (name, else file stem), a generated
    scene keeps its family."""
    named = Scenario(bounds=((0, 0), (10, 10)), start=(1, 1), goal=(9, 9), name="corridor")
    (tmp_path / "a.yaml").write_text(named.to_yaml(), encoding="utf-8")
    text = Scenario(bounds=((0, 0), (10, 10)), start=(1, 1), goal=(9, 2)).to_yaml()
    (tmp_path / "b.yaml").write_text(text, encoding="utf-8")
    (tmp_path / "c.yaml").write_text(_gen("clutter", 1, 2)[0].to_yaml(), encoding="utf-8")
    items = bench.resolve_sets([str(tmp_path)])
    assert [it.family for it in items] == ["corridor", "b", "clutter"]
