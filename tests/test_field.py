"""The potential field: force = −∇potential, the closed-form terms, the goal factor, barriers."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import assume, given, settings
from hypothesis import strategies as st

import apfplan
from apfplan import Circle, Polygon, Rectangle, Scenario, Triangle
from conftest import BUNDLED, GEO, PRESETS

H = 1e-5
OVERRIDES = [
    ("paper", {"repulsive": {"kind": "khatib"}}),
    ("paper", {"goal_factor": {"kind": "power"}}),
    ("paper", {"attractive": {"kind": "conic", "switch_distance": 50}}),
    ("traditional", {"repulsive": {"kind": "khatib"}, "attractive": {"kind": "conic", "switch_distance": 20}}),
]
CONFIGS = [(p, {}) for p in PRESETS] + OVERRIDES


def _walled_scene() -> Scenario:
    """Repelling walls, a disc, a triangle, a rotated rectangle and a non-convex polygon."""
    return Scenario(
        bounds=[[0, 0], [100, 60]],
        start=[10, 30],
        goal=[90, 30],
        walls=True,
        robot_radius=0.5,
        obstacles=[
            Circle([35, 20], 4),
            Triangle([[55, 35], [65, 35], [60, 45]]),
            Rectangle([50, 12], [8, 3], angle=25),
            Polygon([[70, 10], [80, 10], [80, 25], [75, 18], [70, 25]]),
        ],
    )


_SCENES = {n: apfplan.load(n) for n in BUNDLED}
_SCENES["walled"] = _walled_scene()


def _fd_points_ok(sc: Scenario, pts: np.ndarray, d0: float) -> np.ndarray:
    """Points where the field is smooth with margin: clearance well above 0, not within 1e-3·d0
    of any influence boundary, not near the medial axis of a polygon, and not near the lines
    where a polygon's nearest feature switches between an edge and a vertex (the distance is
    only C¹ there, which costs a central difference an O(h) error)."""
    ok = np.ones(len(pts), dtype=bool)
    r = sc.robot_radius
    for g in sc.obstacle_geometry():
        d, gap = GEO.shape_distance(g, pts)
        rho = d - r
        ok &= rho > 0.05 * d0
        ok &= np.abs(rho - d0) > 1e-3 * d0
        near = rho <= 1.01 * d0
        ok &= ~(near & (gap < 1e-3 * d0))
        ok &= ~(near & (GEO.region_margin(g, pts) < 1e-3 * d0))
    if sc.walls:
        rho = GEO.wall_distances(sc, pts) - r
        ok &= np.all(rho > 0.05 * d0, axis=1)
        ok &= np.all(np.abs(rho - d0) > 1e-3 * d0, axis=1)
    return ok


@st.composite
def _points(draw, sc: Scenario, d0: float) -> np.ndarray:
    """Up to 40 points: uniform in the workspace and clustered around the obstacles."""
    (x0, y0), (x1, y1) = sc.bounds
    geom = sc.obstacle_geometry()
    pts = []
    for _ in range(draw(st.integers(1, 40))):
        if geom and draw(st.booleans()):
            g = geom[draw(st.integers(0, len(geom) - 1))]
            if g[0] == "circle":
                base, extra = np.asarray(g[1]), g[2]
            else:
                vs = g[1]
                base, extra = np.asarray(vs[draw(st.integers(0, len(vs) - 1))]), 0.0
            ang = draw(st.floats(0, 2 * math.pi))
            rad = extra + draw(st.floats(0, 1.5 * d0))
            pts.append(base + rad * np.array([math.cos(ang), math.sin(ang)]))
        else:
            pts.append([x0 + (x1 - x0) * draw(st.floats(0.001, 0.999)), y0 + (y1 - y0) * draw(st.floats(0.001, 0.999))])
    return np.asarray(pts, dtype=float)


def _fd_case(scene: str, planner: str, overrides: dict):
    sc = _SCENES[scene]
    d0 = sc.planner_params(planner, **overrides)["repulsive"]["influence"]

    @settings(max_examples=15)
    @given(pts=_points(sc, d0))
    def run(pts):
        (x0, y0), (x1, y1) = sc.bounds
        inside = (pts[:, 0] > x0 + 2 * H) & (pts[:, 0] < x1 - 2 * H) & (pts[:, 1] > y0 + 2 * H) & (pts[:, 1] < y1 - 2 * H)
        pts = pts[inside & _fd_points_ok(sc, pts, d0)]
        assume(len(pts) > 0)
        u = apfplan.potential(sc, pts, planner=planner, **overrides)
        f = apfplan.force(sc, pts, planner=planner, **overrides)
        assert f.shape == (len(pts), 2) and u.shape == (len(pts),)
        ex, ey = np.array([H, 0.0]), np.array([0.0, H])
        with np.errstate(invalid="ignore"):
            gx = (apfplan.potential(sc, pts + ex, planner=planner, **overrides) - apfplan.potential(sc, pts - ex, planner=planner, **overrides)) / (2 * H)
            gy = (apfplan.potential(sc, pts + ey, planner=planner, **overrides) - apfplan.potential(sc, pts - ey, planner=planner, **overrides)) / (2 * H)
        fd = -np.column_stack([gx, gy])
        keep = np.isfinite(u) & np.all(np.isfinite(fd), axis=1)
        assert keep.all(), pts[~keep]  # the filter leaves only free points
        atol = 1e-6 * (1.0 + np.linalg.norm(f, axis=1, keepdims=True))
        bad = np.abs(f - fd) > 1e-4 * np.abs(fd) + atol
        assert not bad.any(), (pts[bad.any(axis=1)], f[bad.any(axis=1)], fd[bad.any(axis=1)])

    run()


@pytest.mark.parametrize("planner, overrides", CONFIGS, ids=[p + ("+" + "+".join(o) if o else "") for p, o in CONFIGS])
@pytest.mark.parametrize("scene", list(_SCENES))
def test_force_is_minus_gradient_of_potential(scene, planner, overrides):
    _fd_case(scene, planner, overrides)


# --------------------------------------------------------------------------------------------
# closed forms on a one-disc scene
# --------------------------------------------------------------------------------------------
_DISC = Scenario(bounds=[[0, 0], [100, 60]], start=[10, 30], goal=[90, 30], obstacles=[Circle([50, 30], 5)],
                 robot_radius=1.0)


def _analytic(p: np.ndarray, params: dict, goal: np.ndarray, center: np.ndarray, R: float, r: float):
    """U and F of the documented formulas (docs/theory.md §2–§5) for one disc."""
    a = params["attractive"]
    k = a["gain"]
    dg = p - goal
    rg = np.linalg.norm(dg)
    if a["kind"] == "quadratic" or rg <= a["switch_distance"]:
        u, grad = 0.5 * k * rg**2, k * dg
    else:
        ds = a["switch_distance"]
        u, grad = ds * k * rg - 0.5 * k * ds**2, dg * (k * ds / rg)
    gf = params["goal_factor"]
    if gf["kind"] == "none":
        f, gradf = 1.0, np.zeros(2)
    elif gf["kind"] == "exponential":
        s2 = gf["scale"] ** 2
        e = math.exp(-rg**2 / s2)
        f, gradf = 1 - e, dg * (2 * e / s2)
    else:
        n, s = gf["exponent"], gf["scale"]
        f = (rg / s) ** n
        gradf = dg * (n * f / rg**2)
    rep = params["repulsive"]
    eta, d0 = rep["gain"], rep["influence"]
    dc = p - center
    rho = np.linalg.norm(dc) - R - r
    nrm = dc / np.linalg.norm(dc)
    if rho <= d0:
        if rep["kind"] == "paper":
            ur, dur = 0.5 * eta * (1 / rho**2 - 1 / d0**2), -eta / rho**3
        else:
            ur, dur = 0.5 * eta * (1 / rho - 1 / d0) ** 2, -eta * (1 / rho - 1 / d0) / rho**2
        u += f * ur
        grad = grad + gradf * ur + nrm * (f * dur)
    return u, -grad


_ANALYTIC_CONFIGS = [(p, {}) for p in PRESETS] + [
    ("paper", {"attractive": {"kind": "conic", "switch_distance": 30.0}}),
    ("ge-cui", {"goal_factor": {"exponent": 3.0, "scale": 20.0}}),
    ("improved", {"goal_factor": {"scale": 4.0}, "repulsive": {"gain": 77.0, "influence": 12.0}}),
]


@pytest.mark.parametrize("planner, overrides", _ANALYTIC_CONFIGS)
@settings(max_examples=40)
@given(x=st.floats(0.5, 99.5), y=st.floats(0.5, 59.5))
def test_field_matches_closed_form(planner, overrides, x, y):
    p = np.array([x, y])
    rho = np.linalg.norm(p - [50, 30]) - 6.0
    params = _DISC.planner_params(planner, **overrides)
    assume(rho > 1e-3 and abs(rho - params["repulsive"]["influence"]) > 1e-9)
    u, f = _analytic(p, params, _DISC.goal, np.array([50.0, 30.0]), 5.0, 1.0)
    got_u = apfplan.potential(_DISC, p, planner=planner, **overrides)[0]
    got_f = apfplan.force(_DISC, p, planner=planner, **overrides)[0]
    assert math.isclose(got_u, u, rel_tol=1e-10, abs_tol=1e-10)
    assert np.allclose(got_f, f, rtol=1e-9, atol=1e-9 * (1 + np.linalg.norm(f)))


@pytest.mark.parametrize("planner", PRESETS)
def test_far_from_obstacles_only_attraction(planner, bundled):
    sc = bundled["paper-fig3"]
    d0 = sc.planner_params(planner)["repulsive"]["influence"]
    rng = np.random.default_rng(7)
    pts = rng.uniform([0, 0], [450, 360], size=(400, 2))
    pts = pts[GEO.clearance(sc, pts) > d0 * 1.001]
    assert len(pts) > 50
    u = apfplan.potential(sc, pts, planner=planner)
    f = apfplan.force(sc, pts, planner=planner)
    assert np.allclose(u, 0.5 * np.sum((pts - sc.goal) ** 2, axis=1), rtol=1e-12)
    assert np.allclose(f, -(pts - sc.goal), rtol=1e-12, atol=1e-12)


def test_potential_is_linear_in_the_repulsive_gain(bundled):
    sc = bundled["paper-fig3"]
    rng = np.random.default_rng(3)
    pts = rng.uniform([0, 0], [450, 360], size=(300, 2))
    pts = pts[GEO.clearance(sc, pts) > 1.0]
    eta = sc.planner_params("paper")["repulsive"]["gain"]
    u1, u2, u3 = (apfplan.potential(sc, pts, planner="paper", repulsive={"gain": m * eta}) for m in (1, 2, 3))
    assert np.allclose(u3 - u1, 2 * (u2 - u1), rtol=1e-9, atol=1e-6)
    assert np.any(u2 > u1)  # some points are inside the influence


# --------------------------------------------------------------------------------------------
# the goal factor
# --------------------------------------------------------------------------------------------
@pytest.mark.parametrize("planner", ["improved", "paper", "ge-cui"])
def test_goal_factor_removes_repulsion_at_goal(bundled, planner):
    sc = bundled["gnron"]
    # the goal is inside the block's influence
    d0 = sc.planner_params(planner)["repulsive"]["influence"]
    assert GEO.clearance(sc, sc.goal[None, :])[0] < d0
    assert np.array_equal(apfplan.force(sc, sc.goal, planner=planner), [[0.0, 0.0]])
    assert apfplan.potential(sc, sc.goal, planner=planner)[0] == 0.0
    # the goal is the global minimum
    rng = np.random.default_rng(11)
    pts = rng.uniform([0, 0], [100, 60], size=(500, 2))
    pts = pts[GEO.clearance(sc, pts) > 0]
    assert np.all(apfplan.potential(sc, pts, planner=planner) > 0)


def test_traditional_repulsion_at_goal_points_away_from_obstacle(bundled):
    sc = bundled["gnron"]
    params = sc.planner_params("traditional")
    eta, d0 = params["repulsive"]["gain"], params["repulsive"]["influence"]
    f = apfplan.force(sc, sc.goal, planner="traditional")[0]
    # the block's face is at x = 83, three units beyond the goal at x = 80
    rho = 83.0 - sc.goal[0]
    assert np.linalg.norm(f) > 0
    assert f[0] < 0 and abs(f[1]) <= 1e-12
    assert math.isclose(f[0], -eta / rho**3, rel_tol=1e-12)
    u = apfplan.potential(sc, sc.goal, planner="traditional")[0]
    assert math.isclose(u, 0.5 * eta * (1 / rho**2 - 1 / d0**2), rel_tol=1e-12)
    # the force points away from the obstacle (from its nearest point toward the goal)
    assert np.dot(f, sc.goal - np.array([83.0, 30.0])) > 0


# --------------------------------------------------------------------------------------------
# barriers
# --------------------------------------------------------------------------------------------
@pytest.mark.parametrize("scene", list(_SCENES))
def test_potential_infinite_inside_obstacles(scene):
    sc = _SCENES[scene]
    rng = np.random.default_rng(5)
    for g in sc.obstacle_geometry():
        if g[0] == "circle":
            c, R = np.asarray(g[1]), g[2]
            ang = rng.uniform(0, 2 * np.pi, 50)
            rad = R * np.sqrt(rng.uniform(0, 0.99, 50))
            pts = c + np.column_stack([rad * np.cos(ang), rad * np.sin(ang)])
            pts = np.vstack([pts, c])
        else:
            v = np.asarray(g[1])
            cand = rng.uniform(v.min(axis=0), v.max(axis=0), size=(400, 2))
            pts = cand[GEO.shape_distance(g, cand)[0] < -1e-9]
        assert len(pts) > 0
        for planner in PRESETS:
            assert np.all(np.isposinf(apfplan.potential(sc, pts, planner=planner))), (scene, planner)


def test_potential_infinite_within_robot_radius(bundled):
    sc = bundled["symmetric-pair"]  # radius 1, disc of radius 5 at (50, 37)
    assert sc.robot_radius == 1.0
    touching = np.array([[50.0, 37 + 5 + 0.5], [50.0, 37 + 5 + 1.0], [50 - 5.9, 37.0]])
    for planner in PRESETS:
        assert np.all(np.isposinf(apfplan.potential(sc, touching, planner=planner)))
        assert np.all(np.isfinite(apfplan.potential(sc, [[50.0, 37 + 5 + 1.01]], planner=planner)))


@pytest.mark.parametrize("planner", PRESETS)
def test_potential_finite_and_nonnegative_in_free_space(bundled, planner):
    rng = np.random.default_rng(1)
    for name in BUNDLED:
        sc = bundled[name]
        (x0, y0), (x1, y1) = sc.bounds
        pts = rng.uniform([x0, y0], [x1, y1], size=(300, 2))
        free = GEO.clearance(sc, pts) > 1e-6
        u = apfplan.potential(sc, pts, planner=planner)
        assert np.all(np.isfinite(u[free])) and np.all(u[free] >= 0)
        assert np.all(np.isposinf(u[GEO.clearance(sc, pts) < -1e-6]))
        assert np.all(np.isfinite(apfplan.force(sc, pts[free], planner=planner)))


def test_field_point_shapes(bundled):
    sc = bundled["gnron"]
    assert apfplan.force(sc, [20.0, 30.0]).shape == (1, 2)
    assert apfplan.potential(sc, (20.0, 30.0)).shape == (1,)
    assert apfplan.force(sc, np.zeros((0, 2))).shape == (0, 2)
    f = apfplan.force(sc, np.array([[20.0, 30.0], [30.0, 40.0]]))
    assert f.dtype == np.float64 and f.shape == (2, 2)
    # a far point: pure quadratic attraction toward the goal
    assert np.allclose(f[0], -(np.array([20.0, 30.0]) - sc.goal))
    for bad in (np.zeros((3, 3)), np.zeros(3), [[1.0]]):
        with pytest.raises(ValueError):
            apfplan.force(sc, bad)
    # a Fortran-ordered or strided array is read correctly
    pts = np.asfortranarray(np.array([[20.0, 30.0], [30.0, 40.0]]))
    assert np.array_equal(apfplan.force(sc, pts), f)
    wide = np.array([[20.0, 0, 30.0], [30.0, 0, 40.0]])[:, ::2]
    assert np.array_equal(apfplan.force(sc, wide), f)


def test_field_overrides_and_planner_errors(bundled):
    sc = bundled["gnron"]
    with pytest.raises(apfplan.ScenarioError, match="did you mean `paper`"):
        apfplan.potential(sc, [20.0, 30.0], planner="papr")
    p = np.array([[78.0, 30.0]])
    a = apfplan.potential(sc, p, planner="traditional")
    b = apfplan.potential(sc, p, planner="traditional", repulsive={"influence": 1.0})
    assert a[0] > b[0] == 0.5 * np.sum((p - sc.goal) ** 2)
