"""Moving obstacles: the motion models (``Scenario.obstacles_at``), planning among them
(swept collisions, ``times``, ``min_separation``), velocity-aware repulsion, and the
validation of ``motion:`` sections through the command line.

Every expected pose below is worked out by hand from the documented models; every clearance
is recomputed in numpy (the ``geo`` oracle of conftest) from ``obstacles_at``.
"""

from __future__ import annotations

import json
import math
import re
import subprocess
from pathlib import Path

import numpy as np
import pytest

import apfplan
from apfplan.cli import main

BOUNDS = [[0, 0], [100, 60]]


# --------------------------------------------------------------------------------------------
# helpers
# --------------------------------------------------------------------------------------------
def scene(*obstacles: dict, time_step: float | None = None, bounds=BOUNDS, start=(5, 5), goal=(95, 5),
          radius: float = 0.0, planner: dict | None = None) -> apfplan.Scenario:
    spec: dict = {
        "version": 1,
        "workspace": {"bounds": bounds},
        "robot": {"start": list(start), "goal": list(goal), "radius": radius},
        "obstacles": list(obstacles),
    }
    if time_step is not None:
        spec["time_step"] = time_step
    if planner is not None:
        spec["planner"] = planner
    return apfplan.Scenario.from_text(json.dumps(spec))


def circle(center, r, motion=None) -> dict:
    d = {"shape": "circle", "center": list(center), "radius": r}
    if motion is not None:
        d["motion"] = motion
    return d


def rect(center, size, motion=None) -> dict:
    d = {"shape": "rectangle", "center": list(center), "size": list(size)}
    if motion is not None:
        d["motion"] = motion
    return d


def rot(deg: float) -> np.ndarray:
    a = math.radians(deg)
    return np.array([[math.cos(a), -math.sin(a)], [math.sin(a), math.cos(a)]])


def assert_circle(g, center, r):
    assert g[0] == "circle"
    np.testing.assert_allclose(g[1], center, rtol=0, atol=1e-9)
    assert g[2] == pytest.approx(r, abs=1e-12)


def assert_polygon(g, vertices):
    assert g[0] == "polygon"
    np.testing.assert_allclose(np.asarray(g[1], dtype=float), np.asarray(vertices, dtype=float), rtol=0, atol=1e-9)


def clearance_at(geo, sc: apfplan.Scenario, p, t: float) -> tuple[float, int]:
    """Exact least clearance of point ``p`` to the obstacles posed at ``t``, and which one."""
    ds = [geo.shape_distance(g, p)[0][0] - sc.robot_radius for g in sc.obstacles_at(t)]
    i = int(np.argmin(ds))
    return float(ds[i]), i


RECT_CORNERS = np.array([(40.0, 25.0), (60.0, 25.0), (60.0, 35.0), (40.0, 35.0)])  # rect (50,30) 20x10


# --------------------------------------------------------------------------------------------
# 1. obstacles_at
# --------------------------------------------------------------------------------------------
@pytest.mark.parametrize(
    "t, bounce, expected",
    [
        (0.0, True, (50, 30)),
        (3.0, True, (80, 42)),
        (4.5, True, (95, 48)),  # x reaches 95 = 100 - r
        (5.0, True, (90, 50)),  # x has bounced back by 5
        (10.0, True, (40, 40)),  # y bounced at 55 (t = 6.25), x at 95 (t = 4.5)
        (3.0, False, (80, 42)),
        (5.0, False, (95, 50)),  # x stopped at the bound
        (10.0, False, (95, 55)),  # both stopped
        (100.0, False, (95, 55)),
    ],
)
def test_linear_circle_bounce_and_stop(t, bounce, expected):
    sc = scene(circle((50, 30), 5, {"kind": "linear", "velocity": [10, 4], "bounce": bounce}))
    (g,) = sc.obstacles_at(t)
    assert_circle(g, expected, 5)


def test_linear_bounce_defaults_to_true():
    a = scene(circle((50, 30), 5, {"kind": "linear", "velocity": [10, 4]}))
    b = scene(circle((50, 30), 5, {"kind": "linear", "velocity": [10, 4], "bounce": True}))
    for t in (0.0, 5.0, 10.0, 37.3):
        assert a.obstacles_at(t) == b.obstacles_at(t)
    assert_circle(a.obstacles_at(5.0)[0], (90, 50), 5)


def test_linear_rectangle_bounces_on_its_extent():
    # The centre's range keeps the whole rectangle inside: x in [10, 90].
    sc = scene(rect((50, 30), (20, 10), {"kind": "linear", "velocity": [-10, 0]}))
    assert_polygon(sc.obstacles_at(2.0)[0], RECT_CORNERS + (-20, 0))
    assert_polygon(sc.obstacles_at(4.0)[0], RECT_CORNERS + (-40, 0))  # touching x = 0
    assert_polygon(sc.obstacles_at(5.0)[0], RECT_CORNERS + (-30, 0))  # bounced back
    sc = scene(rect((50, 30), (20, 10), {"kind": "linear", "velocity": [-10, 0], "bounce": False}))
    assert_polygon(sc.obstacles_at(9.0)[0], RECT_CORNERS + (-40, 0))


WP = [[0, 0], [20, 0], [20, 20]]  # the obstacle (centre (20, 20)) is translated by P(t) - P(0)


@pytest.mark.parametrize(
    "t, offset",
    [
        (0.0, (0, 0)),
        (2.0, (10, 0)),
        (6.0, (20, 10)),
        ((40 + 10 * math.sqrt(2)) / 5, (10, 10)),  # halfway along the closing diagonal
        ((40 + 20 * math.sqrt(2)) / 5 + 1.0, (5, 0)),  # one lap, then 5 more
    ],
)
def test_waypoints_loop_translates_by_displacement(t, offset):
    sc = scene(rect((20, 20), (4, 2), {"kind": "waypoints", "points": WP, "speed": 5, "mode": "loop"}))
    base = np.array([(18, 19), (22, 19), (22, 21), (18, 21)], dtype=float)
    assert_polygon(sc.obstacles_at(t)[0], base + offset)


PP = [[30, 40], [60, 40], [60, 50]]  # 30 + 10 = 40 long


@pytest.mark.parametrize(
    "t, center",
    [(0.0, (30, 40)), (2.0, (50, 40)), (3.5, (60, 45)), (4.0, (60, 50)), (5.0, (60, 40)), (6.0, (50, 40)),
     (8.0, (30, 40)), (9.0, (40, 40))],
)
def test_waypoints_pingpong(t, center):
    sc = scene(circle((30, 40), 2, {"kind": "waypoints", "points": PP, "speed": 10, "mode": "pingpong"}))
    assert_circle(sc.obstacles_at(t)[0], center, 2)


def test_waypoints_loop_closes_the_polyline_unlike_pingpong():
    loop = scene(circle((30, 40), 2, {"kind": "waypoints", "points": PP, "speed": 10, "mode": "loop"}))
    # s = 60: 20 along the closing segment (60, 50) -> (30, 40) of length sqrt(1000).
    d = np.array([-30.0, -10.0]) / math.sqrt(1000.0)
    assert_circle(loop.obstacles_at(6.0)[0], np.array([60.0, 50.0]) + 20 * d, 2)
    total = 40 + math.sqrt(1000.0)
    assert_circle(loop.obstacles_at(total / 10)[0], (30, 40), 2)
    assert_circle(loop.obstacles_at(total / 10 + 2.0)[0], (50, 40), 2)
    # the default mode is loop
    default = scene(circle((30, 40), 2, {"kind": "waypoints", "points": PP, "speed": 10}))
    assert default.obstacles_at(6.0) == loop.obstacles_at(6.0)


@pytest.mark.parametrize(
    "w, t, center",
    [
        (90, 1.0, (50, 40)),  # a quarter turn counter-clockwise
        (90, 2.0, (40, 30)),
        (90, 0.5, (50 + 10 * math.cos(math.pi / 4), 30 + 10 * math.sin(math.pi / 4))),
        (90, 4.0, (60, 30)),
        (-90, 1.0, (50, 20)),  # clockwise
        (45, 2.0, (50, 40)),  # degrees per second, not radians
    ],
)
def test_orbit_circle(w, t, center):
    sc = scene(circle((60, 30), 3, {"kind": "orbit", "center": [50, 30], "angular_speed": w}))
    assert_circle(sc.obstacles_at(t)[0], center, 3)


def test_orbit_rectangle_translates_without_turning():
    sc = scene(rect((60, 30), (4, 2), {"kind": "orbit", "center": [50, 30], "angular_speed": 90}))
    base = np.array([(58, 29), (62, 29), (62, 31), (58, 31)], dtype=float)
    assert_polygon(sc.obstacles_at(1.0)[0], base + (-10, 10))


@pytest.mark.parametrize("t, deg", [(1.0, 90), (0.5, 45), (2.0, 180), (4.0, 360), (-1.0, -90)])
def test_spin_rotates_rectangle_corners(t, deg):
    sc = scene(rect((50, 30), (20, 10), {"kind": "spin", "angular_velocity": 90}))
    c = np.array([50.0, 30.0])
    expected = (RECT_CORNERS - c) @ rot(deg).T + c
    assert_polygon(sc.obstacles_at(t)[0], expected)


def test_spin_quarter_turn_corners_by_hand():
    sc = scene(rect((50, 30), (20, 10), {"kind": "spin", "angular_velocity": 90}))
    assert_polygon(sc.obstacles_at(1.0)[0], [(55, 20), (55, 40), (45, 40), (45, 20)])


def test_spin_polygon_about_vertex_centroid():
    v = np.array([(40, 20), (60, 20), (60, 24), (44, 40)], dtype=float)  # vertex centroid (51, 26)
    sc = scene({"shape": "polygon", "vertices": v.tolist(), "motion": {"kind": "spin", "angular_velocity": 180}})
    assert_polygon(sc.obstacles_at(1.0)[0], 2 * np.array([51.0, 26.0]) - v)
    assert_polygon(sc.obstacles_at(2.0)[0], v)


def test_linear_with_angular_velocity():
    sc = scene(rect((50, 30), (20, 10), {"kind": "linear", "velocity": [2, 0], "angular_velocity": 90}))
    c = np.array([50.0, 30.0])
    expected = (RECT_CORNERS - c) @ rot(90).T + c + (2, 0)
    assert_polygon(sc.obstacles_at(1.0)[0], expected)


def test_orbit_with_angular_velocity_spins_about_moving_centre():
    sc = scene(rect((60, 30), (4, 2), {"kind": "orbit", "center": [50, 30], "angular_speed": 90, "angular_velocity": -90}))
    base = np.array([(58, 29), (62, 29), (62, 31), (58, 31)], dtype=float)
    expected = (base - (60, 30)) @ rot(-90).T + (50, 40)
    assert_polygon(sc.obstacles_at(1.0)[0], expected)


def test_static_obstacles_do_not_move_and_t0_is_rest():
    sc = apfplan.load("paper-fig4")
    assert sc.moving == [4, 5]
    assert sc.time_step == 0.1
    rest = sc.obstacle_geometry()
    assert sc.obstacles_at(0.0) == rest
    # the rest pose is the file's geometry
    assert_circle(rest[4], (186, 300), 15)
    assert_polygon(rest[5], [(415, 230), (445, 230), (445, 250), (415, 250)])
    for t in (0.1, 3.7, 12.0, 28.3, 1000.0):
        at = sc.obstacles_at(t)
        assert len(at) == len(rest)
        for i in range(4):
            assert at[i] == rest[i]
        # the moving ones do move
        assert at[4] != rest[4] or at[5] != rest[5]
    # the documented motions: circle down at 15/s, rectangle left at 7.5/s
    assert_circle(sc.obstacles_at(2.0)[4], (186, 270), 15)
    assert_polygon(sc.obstacles_at(2.0)[5], [(400, 230), (430, 230), (430, 250), (400, 250)])


def test_obstacles_at_zero_equals_rest_for_every_model():
    sc = scene(
        circle((20, 30), 3, {"kind": "linear", "velocity": [3, -2]}),
        rect((50, 30), (20, 10), {"kind": "spin", "angular_velocity": 33}),
        circle((80, 40), 2, {"kind": "orbit", "center": [80, 30], "angular_speed": 10}),
        rect((30, 50), (4, 4), {"kind": "waypoints", "points": [[1, 1], [5, 5]], "speed": 1, "angular_velocity": 7}),
        circle((80, 10), 2),
    )
    assert sc.moving == [0, 1, 2, 3]
    assert sc.obstacles_at(0.0) == sc.obstacle_geometry()
    rest = sc.obstacle_geometry()
    assert_circle(rest[0], (20, 30), 3)
    assert_polygon(rest[1], RECT_CORNERS)
    assert_circle(rest[2], (80, 40), 2)
    assert_polygon(rest[3], [(28, 48), (32, 48), (32, 52), (28, 52)])


def test_motion_survives_dict_and_yaml_round_trips():
    sc = apfplan.load("paper-fig4")
    again = apfplan.Scenario.from_text(json.dumps(sc.to_dict()))
    again_yaml = apfplan.Scenario.from_text(sc.to_yaml())
    for other in (again, again_yaml):
        assert other.moving == sc.moving and other.time_step == sc.time_step
        for t in (0.0, 1.3, 17.0):
            assert other.obstacles_at(t) == sc.obstacles_at(t)


def test_static_scene_has_no_moving_obstacles():
    sc = apfplan.load("paper-fig3")
    assert sc.moving == []
    assert sc.obstacles_at(123.0) == sc.obstacle_geometry()


# --------------------------------------------------------------------------------------------
# 2. planning among moving obstacles
# --------------------------------------------------------------------------------------------
@pytest.fixture(scope="module")
def fig4():
    sc = apfplan.load("paper-fig4")
    return sc, apfplan.plan(sc, planner="paper")


def test_fig4_paper_reaches_with_positive_separation(fig4):
    sc, r = fig4
    assert r.status == "reached"
    assert r.collision is None
    assert r.min_clearance > 0
    assert r.time_step == sc.time_step == 0.1
    assert np.linalg.norm(r.path[-1] - sc.goal) <= sc.planner_params("paper")["goal_tolerance"]


def test_fig4_straight_line_walker_would_hit_a_moving_obstacle(fig4, geo):
    sc, _ = fig4
    step = sc.planner_params("paper")["step"]
    u = sc.goal - sc.start
    length = np.linalg.norm(u)
    u = u / length
    touched = set()
    for k in range(int(math.ceil(length / step)) + 1):
        p = sc.start + min(k * step, length) * u
        for i, g in enumerate(sc.obstacles_at(k * sc.time_step)):
            if geo.shape_distance(g, p)[0][0] - sc.robot_radius <= 0:
                touched.add(i)
    assert touched & set(sc.moving), touched
    # ... and the same straight walk among the obstacles at rest touches none of the moving ones
    rest = sc.obstacle_geometry()
    for k in range(int(math.ceil(length / step)) + 1):
        p = sc.start + min(k * step, length) * u
        for i in sc.moving:
            assert geo.shape_distance(rest[i], p)[0][0] - sc.robot_radius > 0


def test_fig4_frozen_obstacles_give_a_different_path(fig4):
    sc, r = fig4
    d = sc.to_dict()
    for o in d["obstacles"]:
        o.pop("motion", None)
    frozen = apfplan.Scenario.from_text(json.dumps(d))
    assert frozen.moving == []
    assert frozen.obstacles_at(5.0) == sc.obstacle_geometry()
    rf = apfplan.plan(frozen, planner="paper")
    assert rf.status == "reached"
    assert rf.path.shape != r.path.shape or not np.allclose(rf.path, r.path)


@pytest.mark.parametrize("name", ["paper-fig4", "crossing", "head-on"])
def test_times_and_min_separation_match_oracle(name, geo):
    sc = apfplan.load(name)
    r = apfplan.plan(sc, planner="paper")
    n = len(r.path)
    assert r.time_step == sc.time_step
    assert np.array_equal(r.times, np.arange(n) * sc.time_step)
    assert r.times.shape == (n,)
    c = np.array([clearance_at(geo, sc, p, t)[0] for p, t in zip(r.path, r.times)])
    assert r.min_clearance == pytest.approx(c.min(), rel=1e-9, abs=1e-12)
    with pytest.deprecated_call():
        assert r.min_separation == r.min_clearance  # the deprecated alias: the same quantity
    d = r.to_dict()
    assert d["times"] == r.times.tolist() and d["time_step"] == sc.time_step
    assert d["min_clearance"] == r.min_clearance and "min_separation" not in d
    assert d["scenario"] == sc.name


# --------------------------------------------------------------------------------------------
# 3. crossing and head-on
# --------------------------------------------------------------------------------------------
@pytest.mark.parametrize("name", ["crossing", "head-on"])
def test_dynamic_scenes_paper_no_collision_and_deterministic(name, geo):
    sc = apfplan.load(name)
    assert sc.moving == [0]
    a = apfplan.plan(sc, planner="paper")
    b = apfplan.plan(sc, planner="paper")
    assert a.status != "collision" and a.collision is None
    assert a.status == "reached"
    assert np.array_equal(a.path, b.path)
    assert a.status == b.status and a.min_clearance == b.min_clearance
    # every path point is clear of the obstacle in its pose at that time
    assert all(clearance_at(geo, sc, p, t)[0] > 0 for p, t in zip(a.path, a.times))


def test_dynamic_plan_many_matches_plan():
    scs = [apfplan.load(n) for n in ("crossing", "head-on", "paper-fig4")]
    many = apfplan.plan_many(scs, planner="paper", jobs=2)
    for sc, m in zip(scs, many):
        one = apfplan.plan(sc, planner="paper")
        assert np.array_equal(m.path, one.path) and m.status == one.status
        assert m.time_step == sc.time_step


# --------------------------------------------------------------------------------------------
# 4. a fast thin obstacle that crosses the robot between two steps
# --------------------------------------------------------------------------------------------
def fast_bar(cx: float, vx: float, start_x: float, motion: dict | None = None) -> apfplan.Scenario:
    return scene(
        rect((cx, 50), (1, 60), motion or {"kind": "linear", "velocity": [vx, 0]}),
        bounds=[[0, 0], [2000, 100]],
        start=(start_x, 50),
        goal=(1900, 50),
        radius=0.5,
        time_step=1.0,
        planner={"repulsive": {"influence": 1e-3}},
    )


@pytest.mark.parametrize(
    "cx, vx, start_x, motion",
    [
        (1500, -300, 1000, None),  # constant velocity through the step
        (60, -300, 100, None),  # bounces at x = 0.5 inside the step, sweeping back over the robot
        (130, 0, 100, {"kind": "spin", "angular_velocity": 170}),  # a bar 60 long sweeping round its centre
    ],
)
def test_fast_thin_obstacle_between_steps_is_a_collision(cx, vx, start_x, motion, geo):
    sc = fast_bar(cx, vx, start_x, motion)
    r = apfplan.plan(sc, planner="paper")
    assert r.status == "collision"
    c = r.collision
    assert c is not None and c.obstacle == 0
    k = c.step
    assert k == r.steps == len(r.path) - 1 >= 1
    assert np.array_equal(np.asarray(c.point), r.path[-1])
    # the step from point k-1 (at t_{k-1}) to point k (at t_{k-1} + time_step)
    t0 = r.times[k - 1]
    assert t0 < c.time <= t0 + sc.time_step
    assert r.min_clearance <= 0
    # a pointwise check at the step times would not have seen it: both ends are clear
    for p, t in zip(r.path, r.times):
        assert clearance_at(geo, sc, p, t)[0] > 1.0


def test_fast_thin_obstacle_collision_time_is_a_contact_time(geo):
    sc = fast_bar(1500, -300, 1000)
    r = apfplan.plan(sc, planner="paper")
    c = r.collision
    k = c.step
    f = (c.time - r.times[k - 1]) / sc.time_step
    p = r.path[k - 1] + f * (r.path[k] - r.path[k - 1])  # the robot at the reported time
    step = sc.planner_params("paper")["step"]
    # within one robot step (more than a 1/64 sub-step of the relative motion, 300/64 + step/64)
    assert clearance_at(geo, sc, p, c.time)[0] <= step


def test_bouncing_fast_obstacle_collision_time_is_near_contact(geo):
    sc = fast_bar(60, -300, 100)
    r = apfplan.plan(sc, planner="paper")
    c = r.collision
    k = c.step
    f = (c.time - r.times[k - 1]) / sc.time_step
    p = r.path[k - 1] + f * (r.path[k] - r.path[k - 1])
    assert clearance_at(geo, sc, p, c.time)[0] <= sc.planner_params("paper")["step"]


# --------------------------------------------------------------------------------------------
# 5. velocity-aware repulsion
# --------------------------------------------------------------------------------------------
def _vg_scene(velocity, moving=True) -> apfplan.Scenario:
    return scene(circle((50, 30), 5, {"kind": "linear", "velocity": velocity} if moving else None),
                 start=(10, 30), goal=(90, 30), radius=1)


EMPTY = dict(start=(10, 30), goal=(90, 30), radius=1)


def test_velocity_gain_strengthens_repulsion_of_approaching_obstacle():
    sc = _vg_scene([-10, 0])
    t = 0.2
    (g,) = sc.obstacles_at(t)
    assert_circle(g, (48, 30), 5)
    p = np.array([[40.0, 31.0]])  # in front of the approaching disc, within influence
    assert sc.planner_params("paper")["repulsive"]["influence"] > np.linalg.norm(p[0] - g[1]) - 5 - 1
    f0 = apfplan.force(sc, p, planner="paper", t=t)[0]
    f2 = apfplan.force(sc, p, planner="paper", t=t, repulsive={"velocity_gain": 2.0})[0]
    f_att = apfplan.force(scene(**EMPTY), p, planner="paper", t=t)[0]
    n = (p[0] - np.asarray(g[1])) / np.linalg.norm(p[0] - np.asarray(g[1]))  # from the disc to p
    rep0, rep2 = f0 - f_att, f2 - f_att
    assert np.dot(rep0, n) > 0  # repulsion points away from the disc
    assert np.linalg.norm(rep2) > np.linalg.norm(rep0)
    assert np.dot(rep2, n) > np.dot(rep0, n)
    # documented scale: 1 + kappa * max(0, v . n)
    scale = 1 + 2.0 * max(0.0, float(np.dot([-10, 0], n)))
    np.testing.assert_allclose(rep2, scale * rep0, rtol=1e-9)


def test_velocity_gain_uses_pose_at_t():
    sc = _vg_scene([-10, 0])
    p = np.array([[40.0, 31.0]])
    # at t = 0 the disc (centre 50) is 2 farther: the repulsion is weaker than at t = 0.2
    f_att = apfplan.force(scene(**EMPTY), p, planner="paper")[0]
    r0 = np.linalg.norm(apfplan.force(sc, p, planner="paper", t=0.0)[0] - f_att)
    r1 = np.linalg.norm(apfplan.force(sc, p, planner="paper", t=0.2)[0] - f_att)
    assert r1 > r0 > 0
    assert apfplan.potential(sc, p, planner="paper", t=0.2)[0] > apfplan.potential(sc, p, planner="paper", t=0.0)[0]


@pytest.mark.parametrize("velocity, moving", [([10, 0], True), ([0, 0], True), (None, False)])
def test_velocity_gain_leaves_receding_and_static_obstacles(velocity, moving):
    sc = _vg_scene(velocity, moving)
    t = 0.2
    g = sc.obstacles_at(t)[0]
    p = np.array([[g[1][0] - 8, 31.0]])
    f0 = apfplan.force(sc, p, planner="paper", t=t)
    f2 = apfplan.force(sc, p, planner="paper", t=t, repulsive={"velocity_gain": 2.0})
    np.testing.assert_allclose(f2, f0, rtol=1e-12)


# --------------------------------------------------------------------------------------------
# 6. bad motion input through the command line
# --------------------------------------------------------------------------------------------
HEAD = """\
version: 1
name: probe
workspace: {bounds: [[0, 0], [100, 60]]}
robot: {start: [10, 30], goal: [90, 30], radius: 1}
"""


def _validate(capsys, path: Path) -> str:
    from conftest import assert_usage_error, run

    return assert_usage_error(*run(capsys, "validate", path))


# (body after HEAD, field path, lines the error may name (the obstacle's or its motion's), message part)
BAD_MOTION = {
    "negative-speed": (
        """\
        obstacles:
          - {shape: circle, center: [50, 30], radius: 5}
          - shape: circle
            center: [50, 10]
            radius: 3
            motion: {kind: waypoints, points: [[50, 10], [60, 10]], speed: -1}
        """,
        "obstacles[1].motion.speed", (7, 10), "> 0",
    ),
    "one-waypoint": (
        """\
        obstacles:
          - shape: circle
            center: [50, 10]
            radius: 3
            motion: {kind: waypoints, points: [[50, 10]], speed: 1}
        """,
        "obstacles[0].motion.points", (6, 9), "2",
    ),
    "nan-velocity": (
        """\
        obstacles:
          - shape: circle
            center: [50, 10]
            radius: 3
            motion: {kind: linear, velocity: [.nan, 1]}
        """,
        "obstacles[0].motion.velocity[0]", (6, 9), "finite",
    ),
    "unknown-kind": (
        """\
        obstacles:
          - shape: circle
            center: [50, 10]
            radius: 3
            motion: {kind: teleport, velocity: [1, 1]}
        """,
        "obstacles[0].motion.kind", (6, 9), "teleport",
    ),
    "field-not-for-kind": (
        """\
        obstacles:
          - shape: circle
            center: [50, 10]
            radius: 3
            motion: {kind: linear, velocity: [1, 1], speed: 2}
        """,
        "obstacles[0].motion.speed", (6, 9), "linear",
    ),
    "bounce-on-orbit": (
        """\
        obstacles:
          - shape: circle
            center: [50, 10]
            radius: 3
            motion: {kind: orbit, center: [50, 20], angular_speed: 10, bounce: false}
        """,
        "obstacles[0].motion.bounce", (6, 9), "orbit",
    ),
    "spin-without-angular-velocity": (
        """\
        obstacles:
          - shape: circle
            center: [50, 10]
            radius: 3
            motion: {kind: spin}
        """,
        "obstacles[0].motion.angular_velocity", (6, 9), "angular_velocity",
    ),
}


@pytest.mark.parametrize("case", list(BAD_MOTION))
def test_bad_motion_is_one_line_with_file_line_and_path(case, capsys, write):
    body, field, lines, part = BAD_MOTION[case]
    import textwrap

    p = write(f"{case}.yaml", HEAD + textwrap.dedent(body))
    line = _validate(capsys, p)
    m = re.match(rf"apfplan: error: {re.escape(str(p))}:(\d+): (\S+): (.*)$", line)
    assert m, line
    assert int(m.group(1)) in lines, line
    assert m.group(2) == field + ":" or m.group(2) == field, line
    assert part in m.group(3), line


NEG_DT = HEAD + """\
time_step: -0.1
obstacles:
  - shape: circle
    center: [50, 10]
    radius: 3
    motion: {kind: linear, velocity: [1, 1]}
"""


@pytest.mark.parametrize("value", ["-0.1", "0", ".nan"])
def test_bad_time_step_is_one_line_naming_field(value, capsys, write):
    p = write("dt.yaml", NEG_DT.replace("-0.1", value))
    line = _validate(capsys, p)
    assert line.startswith(f"apfplan: error: {p}")
    assert "time_step: " in line


def test_negative_time_step_names_file_and_line(capsys, write):
    p = write("dt.yaml", NEG_DT)
    line = _validate(capsys, p)
    assert line.startswith(f"apfplan: error: {p}:5: time_step: "), line


def test_bad_motion_through_console_script(console_script, write):
    p = write("bad.yaml", HEAD + "obstacles:\n  - {shape: circle, center: [50, 10], radius: 3, motion: {kind: linear, velocity: [.nan, 1]}}\n")
    proc = subprocess.run([str(console_script), "validate", str(p)], capture_output=True, text=True, timeout=60)
    assert proc.returncode == 2
    assert proc.stdout == ""
    assert proc.stderr.splitlines() == [f"apfplan: error: {p}:6: obstacles[0].motion.velocity[0]: must be a finite number, got NaN"]


def test_good_motion_file_validates(capsys, write):
    p = write("ok.yaml", HEAD + "time_step: 0.25\nobstacles:\n"
              "  - {shape: circle, center: [50, 10], radius: 3, motion: {kind: orbit, center: [50, 20], angular_speed: 10}}\n")
    assert main(["validate", str(p)]) == 0
    out, err = capsys.readouterr()
    assert out.startswith("ok: probe") and err == ""
    sc = apfplan.load(p)
    assert sc.time_step == 0.25 and sc.moving == [0]
