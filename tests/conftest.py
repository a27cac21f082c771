"""Shared fixtures and an independent (pure numpy) geometry oracle for the apfplan tests.

The oracle recomputes distances, clearances and swept-segment distances from the exact
obstacle geometry the core reports (``Scenario.obstacle_geometry()``), so the tests can check
the core's numbers without trusting the core's own geometry code.
"""

from __future__ import annotations

import math
import os
import sys
import textwrap
from pathlib import Path
from types import SimpleNamespace

os.environ.setdefault("MPLBACKEND", "Agg")

import numpy as np
import pytest
from hypothesis import HealthCheck, settings

import apfplan

settings.register_profile(
    "apfplan",
    deadline=None,
    database=None,
    suppress_health_check=[HealthCheck.too_slow, HealthCheck.filter_too_much],
)
settings.load_profile("apfplan")

BUNDLED = ("gnron", "narrow-gap", "paper-fig2", "paper-fig3", "symmetric-pair", "u-trap")
PRESETS = ("traditional", "improved", "paper", "paper-lateral", "khatib", "ge-cui", "improved+boundary", "paper+boundary",
           "paper+boundary+smooth", "improved+random-walk", "improved+virtual-obstacle", "guided")


# --------------------------------------------------------------------------------------------
# geometry oracle
# --------------------------------------------------------------------------------------------
def _edges(vertices: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(a, b) arrays of the polygon's edges, edge i from vertex i-1 to vertex i."""
    v = np.asarray(vertices, dtype=float)
    return np.roll(v, 1, axis=0), v


def _nearest_on_segments(pts: np.ndarray, a: np.ndarray, b: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Distances (M, E) and nearest points (M, E, 2) from M points to E segments."""
    ab = b - a  # (E, 2)
    ap = pts[:, None, :] - a[None, :, :]  # (M, E, 2)
    len_sq = np.einsum("ij,ij->i", ab, ab)
    t = np.clip(np.einsum("mej,ej->me", ap, ab) / np.where(len_sq > 0, len_sq, 1.0), 0.0, 1.0)
    q = a[None, :, :] + t[:, :, None] * ab[None, :, :]
    d = np.linalg.norm(pts[:, None, :] - q, axis=2)
    return d, q


def _inside_polygon(pts: np.ndarray, vertices: np.ndarray) -> np.ndarray:
    a, b = _edges(vertices)
    px, py = pts[:, 0:1], pts[:, 1:2]
    cond = (a[None, :, 1] > py) != (b[None, :, 1] > py)
    with np.errstate(divide="ignore", invalid="ignore"):
        xc = a[None, :, 0] + (py - a[None, :, 1]) / (b[None, :, 1] - a[None, :, 1]) * (b[None, :, 0] - a[None, :, 0])
    crossings = np.sum(cond & (px < xc), axis=1)
    return crossings % 2 == 1


def region_margin(g: tuple, pts) -> np.ndarray:
    """How far each point is from the boundaries between the edge and vertex regions of a
    polygon's nearest features (the lines through a vertex perpendicular to its edges), where
    the distance is C¹ but not C²; +inf for a disc."""
    pts = np.atleast_2d(np.asarray(pts, dtype=float))
    if g[0] == "circle":
        return np.full(len(pts), np.inf)
    v = np.asarray(g[1], dtype=float)
    a, b = _edges(v)
    d, _ = _nearest_on_segments(pts, a, b)
    ab = b - a
    length = np.linalg.norm(ab, axis=1)
    s = np.einsum("mej,ej->me", pts[:, None, :] - a[None, :, :], ab) / length  # position along the edge
    margin = np.minimum(np.abs(s), np.abs(s - length))
    dmin = d.min(axis=1, keepdims=True)
    active = d <= dmin * (1 + 1e-9) + 1e-12
    return np.where(active, margin, np.inf).min(axis=1)


def shape_distance(g: tuple, pts) -> tuple[np.ndarray, np.ndarray]:
    """Signed distance (negative inside) from points to one obstacle of
    ``obstacle_geometry()``, and the "medial gap": how much farther the nearest boundary point
    of another edge is than the nearest one (small gap = near the medial axis, where the
    distance is not differentiable)."""
    pts = np.atleast_2d(np.asarray(pts, dtype=float))
    if g[0] == "circle":
        c, r = np.asarray(g[1], dtype=float), float(g[2])
        return np.linalg.norm(pts - c, axis=1) - r, np.full(len(pts), np.inf)
    v = np.asarray(g[1], dtype=float)
    a, b = _edges(v)
    d, q = _nearest_on_segments(pts, a, b)
    i = np.argmin(d, axis=1)
    rows = np.arange(len(pts))
    dmin = d[rows, i]
    qmin = q[rows, i]
    distinct = np.linalg.norm(q - qmin[:, None, :], axis=2) > 1e-9 * (1.0 + np.abs(v).max())
    d2 = np.where(distinct, d, np.inf).min(axis=1)
    sign = np.where(_inside_polygon(pts, v) & (dmin > 0), -1.0, 1.0)
    return sign * dmin, d2 - dmin


def clearance(sc: apfplan.Scenario, pts) -> np.ndarray:
    """Least clearance (signed distance minus robot radius) of the points to any obstacle,
    the workspace walls included when the scenario has ``walls: true``."""
    pts = np.atleast_2d(np.asarray(pts, dtype=float))
    out = np.full(len(pts), np.inf)
    for g in sc.obstacle_geometry():
        out = np.minimum(out, shape_distance(g, pts)[0] - sc.robot_radius)
    if sc.walls:
        out = np.minimum(out, wall_distances(sc, pts).min(axis=1) - sc.robot_radius)
    return out


def wall_distances(sc: apfplan.Scenario, pts) -> np.ndarray:
    (x0, y0), (x1, y1) = sc.bounds
    pts = np.atleast_2d(np.asarray(pts, dtype=float))
    return np.column_stack([pts[:, 0] - x0, x1 - pts[:, 0], pts[:, 1] - y0, y1 - pts[:, 1]])


def _orient(a, b, c):
    return (b[..., 0] - a[..., 0]) * (c[..., 1] - a[..., 1]) - (b[..., 1] - a[..., 1]) * (c[..., 0] - a[..., 0])


def segment_distance(g: tuple, p0: np.ndarray, p1: np.ndarray) -> np.ndarray:
    """Distance from each segment [p0[k], p1[k]] to one obstacle (<= 0 when it enters it)."""
    p0 = np.atleast_2d(np.asarray(p0, dtype=float))
    p1 = np.atleast_2d(np.asarray(p1, dtype=float))
    if g[0] == "circle":
        c, r = np.asarray(g[1], dtype=float), float(g[2])
        d, _ = _nearest_on_segments(c[None, :], p0, p1)
        return d[0] - r
    v = np.asarray(g[1], dtype=float)
    e0 = shape_distance(g, p0)[0]
    e1 = shape_distance(g, p1)[0]
    ends = np.minimum(e0, e1)
    # vertex-to-step distances
    dv, _ = _nearest_on_segments(v, p0, p1)  # (V, N)
    best = np.minimum(ends, dv.min(axis=0))
    # a step that crosses an edge touches the obstacle
    a, b = _edges(v)
    P0, P1 = p0[:, None, :], p1[:, None, :]
    A, B = a[None, :, :], b[None, :, :]
    o1, o2 = _orient(P0, P1, A), _orient(P0, P1, B)
    o3, o4 = _orient(A, B, P0), _orient(A, B, P1)
    crosses = ((o1 * o2) <= 0) & ((o3 * o4) <= 0)
    best = np.where(crosses.any(axis=1), np.minimum(best, 0.0), best)
    return np.where(ends <= 0, ends, best)


def path_segment_clearance(sc: apfplan.Scenario, path: np.ndarray) -> np.ndarray:
    """Clearance (distance minus robot radius) of every step of a path to the obstacles."""
    if len(path) < 2:
        return np.array([])
    out = np.full(len(path) - 1, np.inf)
    for g in sc.obstacle_geometry():
        out = np.minimum(out, segment_distance(g, path[:-1], path[1:]) - sc.robot_radius)
    return out


GEO = SimpleNamespace(
    shape_distance=shape_distance,
    region_margin=region_margin,
    clearance=clearance,
    wall_distances=wall_distances,
    segment_distance=segment_distance,
    path_segment_clearance=path_segment_clearance,
)


# --------------------------------------------------------------------------------------------
# result invariants, shared by the API, outcome and property tests
# --------------------------------------------------------------------------------------------
def check_result_invariants(sc: apfplan.Scenario, r: apfplan.PlanResult, planner=None, **overrides) -> None:
    params = sc.planner_params(planner, **overrides)
    tol = params["goal_tolerance"]
    assert isinstance(r, apfplan.PlanResult)
    assert r.status in apfplan.STATUSES
    assert isinstance(r.path, np.ndarray)
    assert r.path.dtype == np.float64
    assert r.path.ndim == 2 and r.path.shape[1] == 2
    assert np.array_equal(r.path[0], sc.start)
    assert r.steps == len(r.path) - 1
    assert 0 <= r.steps <= params["max_steps"]
    seg = np.linalg.norm(np.diff(r.path, axis=0), axis=1)
    assert np.allclose(r.path_length, seg.sum(), rtol=1e-12, atol=1e-12)
    # the robot never moves more than one step
    assert np.all(seg <= params["step"] * (1 + 1e-9))
    assert np.isclose(r.final_goal_distance, np.linalg.norm(r.path[-1] - sc.goal), rtol=1e-12, atol=1e-12)
    assert r.reached == (r.status == "reached")
    assert r.reached == (r.final_goal_distance <= tol)
    if params["escape"]["kind"] == "none":
        assert r.escapes == []
    else:
        # The budget: at most max_escapes escapes since the last progress (a stall nearer the
        # goal than every earlier one by more than the influence distance).
        d0 = params["repulsive"]["influence"]
        best, since = math.inf, 0
        for e in r.escapes:
            dg = float(np.linalg.norm(np.asarray(e.stall_point) - sc.goal))
            if math.isinf(best) or dg < best - d0:
                best, since = dg, 0
            since += 1
            assert since <= params["escape"]["max_escapes"]
    last = -1
    esc = params["escape"]
    chain = [esc["kind"]] if isinstance(esc["kind"], str) else esc["kind"]
    for i, e in enumerate(r.escapes):
        assert e.kind in chain
        assert e.step >= last
        last = e.step
        assert e.released_step is None or e.step <= e.released_step
        if r.smoothed:
            continue  # escape steps refer to the path as walked, before smoothing
        assert e.released_step is None or e.released_step <= r.steps
        assert np.array_equal(r.path[e.step], np.asarray(e.stall_point))
        if e.released_step is None:
            assert i == len(r.escapes) - 1  # only the last escape can still be running
            continue
        if e.kind == "virtual-obstacle":
            assert e.released_step == e.step  # placed at once, never removed
        if e.kind in ("boundary-following", "random-walk"):
            assert np.array_equal(r.path[e.released_step], np.asarray(e.target))  # handed back there
        if e.kind != "virtual-target":
            continue
        # a target is released at the first step that is `hold_steps` after its placement or
        # farther than `release_distance` from the stall point, or when the next stall replaces it
        vt = esc

        def due(k: int, e=e, vt=vt) -> bool:
            return k - e.step >= vt["hold_steps"] or np.linalg.norm(r.path[k] - e.stall_point) > vt["release_distance"]

        replaced = i + 1 < len(r.escapes) and e.released_step == r.escapes[i + 1].step
        assert replaced or due(e.released_step)
        assert not any(due(k) for k in range(e.step + 1, e.released_step))
    if r.status == "collision":
        assert r.collision is not None
        assert r.collision.step == r.steps
        assert np.array_equal(np.asarray(r.collision.point), r.path[-1])
        if r.collision.obstacle != "workspace":
            i = r.collision.obstacle
            g = sc.obstacle_geometry()[i]
            d = segment_distance(g, r.path[-2:-1], r.path[-1:])[0] - sc.robot_radius
            assert d <= 1e-9
        else:
            (x0, y0), (x1, y1) = sc.bounds
            p, rr = r.path[-1], sc.robot_radius
            assert not (p[0] - rr > x0 and p[0] + rr < x1 and p[1] - rr > y0 and p[1] + rr < y1)
    else:
        assert r.collision is None
        # collision-free: every step stays clear of every obstacle and inside the workspace
        assert np.all(path_segment_clearance(sc, r.path) > -1e-9)
        (x0, y0), (x1, y1) = sc.bounds
        rr = sc.robot_radius
        assert np.all((r.path[:, 0] - rr > x0) & (r.path[:, 0] + rr < x1))
        assert np.all((r.path[:, 1] - rr > y0) & (r.path[:, 1] + rr < y1))
    # min_clearance is the least clearance over the path points; on a collision it also takes
    # the swept contact into account, so it is <= 0 and at most the points' minimum
    c = clearance(sc, r.path)
    full = c.min()
    if r.status == "collision":
        assert r.min_clearance <= 1e-9
        assert r.min_clearance <= full + 1e-9
    else:
        assert np.isclose(r.min_clearance, full, rtol=1e-9, atol=1e-9)


# --------------------------------------------------------------------------------------------
# fixtures
# --------------------------------------------------------------------------------------------
@pytest.fixture(scope="session")
def geo() -> SimpleNamespace:
    return GEO


@pytest.fixture(scope="session")
def invariants():
    return check_result_invariants


@pytest.fixture(scope="session")
def bundled() -> dict[str, apfplan.Scenario]:
    return {n: apfplan.load(n) for n in apfplan.bundled_names()}


class _PlanCache:
    """Plans of bundled scenarios, computed once per session (plans are deterministic)."""

    def __init__(self, scenarios: dict[str, apfplan.Scenario]) -> None:
        self.scenarios = scenarios
        self._cache: dict[tuple[str, str | None], apfplan.PlanResult] = {}

    def __call__(self, name: str, planner: str | None = None) -> apfplan.PlanResult:
        key = (name, planner)
        if key not in self._cache:
            self._cache[key] = apfplan.plan(self.scenarios[name], planner=planner)
        return self._cache[key]


@pytest.fixture(scope="session")
def planned(bundled) -> _PlanCache:
    return _PlanCache(bundled)


@pytest.fixture
def write(tmp_path: Path):
    """``write("name.yaml", text)`` → path of a dedented file in tmp_path."""

    def _write(name: str, text: str | bytes) -> Path:
        p = tmp_path / name
        if isinstance(text, bytes):
            p.write_bytes(text)
        else:
            p.write_text(textwrap.dedent(text).lstrip("\n"), encoding="utf-8")
        return p

    return _write


#: A small valid scenario (one disc on the straight route).
GOOD_YAML = """\
version: 1
name: probe
workspace: {bounds: [[0, 0], [100, 60]]}
robot: {start: [10, 30], goal: [90, 30], radius: 1}
obstacles:
  - {shape: circle, name: disc, center: [50, 30], radius: 5}
"""


@pytest.fixture
def good_file(write) -> Path:
    return write("good.yaml", GOOD_YAML)


@pytest.fixture(scope="session")
def console_script() -> Path:
    """The installed ``apfplan`` console script next to this interpreter."""
    p = Path(sys.executable).with_name("apfplan")
    assert p.exists(), f"console script not installed at {p}"
    return p


# -- CLI helpers shared by the test modules (``from conftest import run, assert_usage_error``) --

def run(capsys, *args) -> tuple[int, str, str]:
    """Run the CLI in-process; (exit status, stdout, stderr)."""
    from apfplan.cli import main

    rc = main([str(a) for a in args])
    out, err = capsys.readouterr()
    return rc, out, err


def assert_usage_error(rc: int, out: str, err: str) -> str:
    """Exit 2, nothing on stdout, exactly one line on stderr, no traceback; returns the line."""
    assert rc == 2, (rc, out, err)
    assert out == ""
    lines = err.splitlines()
    assert len(lines) == 1, err
    assert err.endswith("\n")
    assert lines[0].startswith("apfplan: error: ")
    assert "Traceback" not in err
    return lines[0]
