"""The Python API: loading and building scenarios, planning, overrides, batches."""

from __future__ import annotations

import math
import pickle

import numpy as np
import pytest
from hypothesis import assume, given, settings
from hypothesis import strategies as st

import apfplan
from apfplan import Circle, Polygon, Rectangle, Scenario, ScenarioError, Triangle
from conftest import BUNDLED, PRESETS


# --------------------------------------------------------------------------------------------
# package surface
# --------------------------------------------------------------------------------------------
def test_bundled_names_are_the_shipped_scenarios():
    names = apfplan.bundled_names()
    assert names == sorted(names)
    assert set(BUNDLED) <= set(names)


def test_presets_and_statuses():
    assert [n for n, _ in apfplan.presets()] == list(PRESETS)
    assert all(isinstance(s, str) and s for _, s in apfplan.presets())
    assert apfplan.STATUSES == ("reached", "collision", "local_minimum", "unreachable", "max_steps")
    assert isinstance(apfplan.__version__, str) and apfplan.__version__.count(".") == 2


def test_scenario_error_is_a_value_error():
    assert issubclass(ScenarioError, ValueError)
    with pytest.raises(ValueError):
        apfplan.load("no-such-scenario-anywhere")


def test_scenario_error_pickles():
    with pytest.raises(ScenarioError) as info:
        apfplan.load("no-such-scenario-anywhere")
    again = pickle.loads(pickle.dumps(info.value))
    assert type(again) is ScenarioError and str(again) == str(info.value)
    assert ScenarioError.__name__ == "ScenarioError"


# --------------------------------------------------------------------------------------------
# loading
# --------------------------------------------------------------------------------------------
@pytest.mark.parametrize("name", BUNDLED)
def test_load_bundled(name, geo):
    sc = apfplan.load(name)
    assert isinstance(sc, Scenario)
    assert sc.name == name
    assert sc.description
    b = sc.bounds
    assert b.shape == (2, 2) and b.dtype == np.float64
    assert np.all(b[0] < b[1])
    for p in (sc.start, sc.goal):
        assert p.shape == (2,)
        assert np.all(p - sc.robot_radius > b[0]) and np.all(p + sc.robot_radius < b[1])
    # start and goal are free
    assert np.all(geo.clearance(sc, [sc.start, sc.goal]) > 0)
    assert sc.robot_radius >= 0
    assert len(sc.obstacles) == len(sc.obstacle_geometry()) >= 1
    # the YAML round trip is lossless
    assert Scenario.from_text(sc.to_yaml()).to_dict() == sc.to_dict()


def test_load_every_bundled_name_through_the_listing():
    for name in apfplan.bundled_names():
        assert apfplan.load(name).name == name


def test_load_file_and_json_equal_bundled(tmp_path, bundled):
    import json

    sc = bundled["paper-fig3"]
    y = tmp_path / "copy.yaml"
    y.write_text(sc.to_yaml(), encoding="utf-8")
    j = tmp_path / "copy.json"
    j.write_text(json.dumps(sc.to_dict()), encoding="utf-8")
    for p in (y, str(y), j):
        other = apfplan.load(p)
        assert other.to_dict() == sc.to_dict()
        assert other.source == str(p)
    r1, r2 = apfplan.plan(sc, planner="paper"), apfplan.plan(apfplan.load(j), planner="paper")
    assert np.array_equal(r1.path, r2.path)


def test_name_defaults_to_file_stem(write):
    p = write("my-scene.yaml", """
        version: 1
        workspace: {bounds: [[0, 0], [10, 10]]}
        robot: {start: [1, 1], goal: [9, 9]}
    """)
    sc = apfplan.load(p)
    assert sc.name == "my-scene"
    assert sc.obstacles == [] and sc.robot_radius == 0.0 and sc.planner == {}
    assert Scenario(bounds=[[0, 0], [10, 10]], start=[1, 1], goal=[9, 9]).name == "scenario"


def test_load_unknown_name_suggests_the_closest():
    with pytest.raises(ScenarioError, match=r"did you mean `paper-fig3`"):
        apfplan.load("paper-fg3")
    with pytest.raises(ScenarioError, match="bundled scenarios: .*u-trap"):
        apfplan.load("zzzzzzzz")
    with pytest.raises(ScenarioError, match="no such file"):
        apfplan.load("missing/dir/scene.yaml")


def test_from_text_error_names_source_and_line():
    text = "version: 1\nworkspace: {bounds: [[0, 0], [10, 10]]}\nrobot: {start: [1, 1], goal: [9, 9], radius: -2}\n"
    with pytest.raises(ScenarioError) as info:
        Scenario.from_text(text, "here.yaml")
    assert str(info.value) == "here.yaml:3: robot.radius: must be >= 0, got -2"
    with pytest.raises(ScenarioError, match=r"^line 3: robot.radius"):
        Scenario.from_text(text)


# --------------------------------------------------------------------------------------------
# scenarios built in code
# --------------------------------------------------------------------------------------------
def _code_scenario(**kw) -> Scenario:
    args = dict(
        bounds=[[0, 0], [100, 60]],
        start=[10, 30],
        goal=[90, 30],
        obstacles=[
            Circle([50, 30], 5, name="disc"),
            Rectangle([30, 10], [6, 4], angle=30),
            Triangle([[60, 45], [70, 45], [65, 55]], name="tri"),
            Polygon([[20, 45], [30, 45], [30, 55], [25, 50], [20, 55]]),
        ],
        robot_radius=1.0,
    )
    args.update(kw)
    return Scenario(**args)


def test_scenario_in_code_exposes_its_fields():
    sc = _code_scenario()
    assert np.array_equal(sc.bounds, [[0, 0], [100, 60]])
    assert np.array_equal(sc.start, [10, 30]) and np.array_equal(sc.goal, [90, 30])
    assert sc.robot_radius == 1.0
    assert sc.walls is False
    assert sc.planner == {}
    obs = sc.obstacles
    assert [type(o) for o in obs] == [Circle, Rectangle, Polygon, Polygon]
    assert obs[0] == Circle((50.0, 30.0), 5.0, "disc")
    assert obs[1] == Rectangle((30.0, 10.0), (6.0, 4.0), 30.0, None)
    assert obs[2].to_dict() == {"shape": "triangle", "vertices": [[60, 45], [70, 45], [65, 55]], "name": "tri"}
    assert obs[3].to_dict() == {"shape": "polygon", "vertices": [[20, 45], [30, 45], [30, 55], [25, 50], [20, 55]]}


def test_obstacle_geometry_is_exact():
    sc = _code_scenario()
    g = sc.obstacle_geometry()
    assert g[0] == ("circle", (50.0, 30.0), 5.0)
    assert g[1][0] == "polygon"
    a = math.radians(30)
    rot = np.array([[math.cos(a), -math.sin(a)], [math.sin(a), math.cos(a)]])
    corners = np.array([[-3, -2], [3, -2], [3, 2], [-3, 2]]) @ rot.T + [30, 10]
    assert np.allclose(np.array(g[1][1]), corners, rtol=0, atol=1e-12)
    assert g[2] == ("polygon", [(60.0, 45.0), (70.0, 45.0), (65.0, 55.0)])


def test_obstacles_as_mappings_equal_dataclasses():
    a = _code_scenario()
    b = _code_scenario(obstacles=[o.to_dict() for o in a.obstacles])
    assert a.to_dict() == b.to_dict()


def test_to_yaml_round_trip_in_code():
    planner = {
        "preset": "ge-cui",
        "step": 2.5,
        "max_steps": 300,
        "goal_tolerance": 0.7,
        "motion": {"kind": "gradient", "alpha": 0.3},
        "attractive": {"kind": "conic", "gain": 2.0, "switch_distance": 20.0},
        "repulsive": {"kind": "khatib", "gain": 50.0, "influence": 6.0},
        "goal_factor": {"kind": "power", "scale": 10.0, "exponent": 1.5},
        "escape": {"kind": "virtual-target", "placement": "lateral", "offset": 0.2, "lateral": 0.4, "gain": 3.0,
                   "max_escapes": 4, "hold_steps": 10, "release_distance": 3.0},
        "stall": {"force_threshold": 1e-6, "window": 15, "fraction": 0.2},
    }
    sc = _code_scenario(planner=planner, walls=True, name="yes", description="a: b # c\nsecond line")
    assert sc.planner == planner
    back = Scenario.from_text(sc.to_yaml())
    assert back.to_dict() == sc.to_dict()
    assert back.name == "yes" and back.description == "a: b # c\nsecond line" and back.walls is True
    assert back.planner_params() == sc.planner_params()
    p = sc.planner_params()
    assert p["step"] == 2.5 and p["max_steps"] == 300 and p["goal_tolerance"] == 0.7
    assert p["motion"] == {"kind": "gradient", "alpha": 0.3}
    assert p["goal_factor"] == {"kind": "power", "scale": 10.0, "exponent": 1.5}
    assert p["escape"]["placement"] == "lateral" and p["escape"]["max_escapes"] == 4


_coord = st.floats(-1e6, 1e6, allow_nan=False, allow_infinity=False)
_name = st.one_of(st.none(), st.text(max_size=10))


@st.composite
def _scenes(draw):
    x0, y0 = draw(_coord), draw(_coord)
    w = draw(st.floats(10, 1e4))
    h = draw(st.floats(10, 1e4))
    x1, y1 = x0 + w, y0 + h
    assume(x1 > x0 and y1 > y0)
    obstacles = []
    for _ in range(draw(st.integers(0, 4))):
        kind = draw(st.sampled_from(["circle", "rectangle", "triangle"]))
        cx = x0 + w * draw(st.floats(0.3, 0.7))
        cy = y0 + h * draw(st.floats(0.1, 0.9))
        s = min(w, h) * draw(st.floats(0.01, 0.1))
        nm = draw(_name)
        if kind == "circle":
            obstacles.append(Circle([cx, cy], s, name=nm))
        elif kind == "rectangle":
            obstacles.append(Rectangle([cx, cy], [s, 2 * s], angle=draw(st.floats(-360, 360)), name=nm))
        else:
            obstacles.append(Triangle([[cx - s, cy - s], [cx + s, cy - s], [cx, cy + s]], name=nm))
    start = [x0 + 0.05 * w, y0 + h * draw(st.floats(0.1, 0.9))]
    goal = [x0 + 0.95 * w, y0 + h * draw(st.floats(0.1, 0.9))]
    return dict(bounds=[[x0, y0], [x1, y1]], start=start, goal=goal, obstacles=obstacles,
                robot_radius=draw(st.floats(0, 0.01)) * min(w, h), name=draw(_name),
                description=draw(st.one_of(st.none(), st.text(max_size=30))))


@given(_scenes())
def test_to_yaml_round_trip_property(kw):
    try:
        sc = Scenario(**kw)
    except ScenarioError:
        assume(False)
    again = Scenario.from_text(sc.to_yaml())
    assert again.to_dict() == sc.to_dict()
    assert np.array_equal(again.bounds, sc.bounds)
    assert again.obstacle_geometry() == sc.obstacle_geometry()


def test_invalid_scenarios_in_code_raise():
    with pytest.raises(ScenarioError, match=r"robot.radius: must be >= 0"):
        _code_scenario(robot_radius=-1)
    with pytest.raises(ScenarioError, match=r"robot.start: .*inside or touching obstacles\[0\]"):
        _code_scenario(start=[50, 30])
    with pytest.raises(ScenarioError, match=r"robot.goal: .*outside the workspace"):
        _code_scenario(goal=[150, 30])
    with pytest.raises(ScenarioError, match="expected a point"):
        Scenario(bounds=[[0, 0], [1, 1]], start=[0.5, 0.5, 0.5], goal=[0.2, 0.2])
    with pytest.raises(ScenarioError, match=r"obstacles\[0\].radius: must be > 0"):
        _code_scenario(obstacles=[Circle([50, 30], 0)])
    with pytest.raises(ScenarioError, match=r"workspace.bounds"):
        _code_scenario(bounds=[[100, 0], [0, 60]])


# --------------------------------------------------------------------------------------------
# planning: invariants of every result
# --------------------------------------------------------------------------------------------
@pytest.mark.parametrize("planner", PRESETS)
@pytest.mark.parametrize("name", BUNDLED)
def test_plan_result_invariants_bundled(name, planner, planned, bundled, invariants):
    r = planned(name, planner)
    assert r.planner == planner
    invariants(bundled[name], r, planner)
    assert r.compute_time_s >= 0 and math.isfinite(r.compute_time_s)


@pytest.mark.parametrize("name", BUNDLED)
def test_plan_default_planner_is_the_scenarios_preset(name, bundled, planned):
    sc = bundled[name]
    r = apfplan.plan(sc)
    expected = sc.planner.get("preset", "paper")
    assert r.planner == expected
    assert np.array_equal(r.path, planned(name, expected).path)


def test_plan_result_to_dict(planned):
    r = planned("paper-fig3", "paper")
    d = r.to_dict()
    assert d["status"] == r.status and d["reached"] is True and d["steps"] == r.steps
    assert d["path"] == r.path.tolist()
    assert d["path_length"] == r.path_length and d["planner"] == "paper"
    assert d["escapes"] == [
        {"kind": e.kind, "step": e.step, "stall_point": e.stall_point, "target": e.target, "released_step": e.released_step}
        for e in r.escapes
    ]
    assert "path" not in r.to_dict(include_path=False)


@st.composite
def _planning_problems(draw):
    obstacles = []
    for _ in range(draw(st.integers(0, 3))):
        kind = draw(st.sampled_from(["circle", "rectangle", "triangle", "cup"]))
        cx, cy = draw(st.floats(30, 70)), draw(st.floats(10, 50))
        s = draw(st.floats(1, 8))
        if kind == "circle":
            obstacles.append(Circle([cx, cy], s))
        elif kind == "rectangle":
            obstacles.append(Rectangle([cx, cy], [draw(st.floats(0.2, 10)), 2 * s], angle=draw(st.floats(0, 180))))
        elif kind == "triangle":
            obstacles.append(Triangle([[cx - s, cy - s], [cx + s, cy - s], [cx, cy + s]]))
        else:
            obstacles.append(Polygon([[cx, cy - s], [cx + s, cy - s], [cx + s, cy + s], [cx, cy + s],
                                      [cx, cy + 0.6 * s], [cx + 0.6 * s, cy + 0.6 * s],
                                      [cx + 0.6 * s, cy - 0.6 * s], [cx, cy - 0.6 * s]]))
    start = [draw(st.floats(2, 20)), draw(st.floats(2, 58))]
    goal = [draw(st.floats(80, 98)), draw(st.floats(2, 58))]
    radius = draw(st.sampled_from([0.0, 0.5, 1.0]))
    walls = draw(st.booleans())
    planner = draw(st.sampled_from(PRESETS))
    overrides = {"max_steps": 600}
    if draw(st.booleans()):
        overrides["step"] = draw(st.floats(0.2, 3.0))
    if draw(st.booleans()):
        overrides["motion"] = {"kind": "gradient", "alpha": draw(st.floats(0.01, 2.0))}
    if draw(st.booleans()):
        overrides["escape"] = {"kind": "virtual-target", "placement": draw(st.sampled_from(["goal-offset", "lateral"])),
                               "max_escapes": draw(st.integers(0, 5))}
    return dict(bounds=[[0, 0], [100, 60]], start=start, goal=goal, obstacles=obstacles, robot_radius=radius,
                walls=walls), planner, overrides


@settings(max_examples=200)
@given(problem=_planning_problems())
def test_plan_invariants_property(problem, invariants):
    kw, planner, overrides = problem
    try:
        sc = Scenario(**kw)
    except ScenarioError:
        assume(False)
    r = apfplan.plan(sc, planner=planner, **overrides)
    invariants(sc, r, planner, **overrides)


def test_collision_result_invariants(invariants, geo):
    sc = _collision_scene()
    r = apfplan.plan(sc, planner="traditional", step=5.0)
    assert r.status == "collision" and not r.reached
    invariants(sc, r, "traditional", step=5.0)
    assert r.collision.obstacle == 0
    # the colliding end point is in the path
    assert geo.clearance(sc, r.path[-1:])[0] <= 0


def _collision_scene() -> Scenario:
    return Scenario(bounds=[[0, 0], [100, 60]], start=[10, 30], goal=[90, 30], obstacles=[Circle([50, 30], 5)],
                    robot_radius=1.0)


def _wall_stall_scene() -> Scenario:
    # no obstacles, repelling walls: the goal sits inside the bottom wall's influence and the
    # traditional field oscillates short of it
    return Scenario(bounds=[[0, 0], [100, 60]], start=[5, 5], goal=[81, 2], walls=True)


@pytest.mark.parametrize(
    "scene, overrides, status",
    [
        (_collision_scene, {"step": 5.0}, "collision"),
        (_wall_stall_scene, {"motion": {"kind": "gradient", "alpha": 1.0}}, "local_minimum"),
    ],
)
def test_min_clearance_includes_the_last_point(geo, scene, overrides, status):
    sc = scene()
    r = apfplan.plan(sc, planner="traditional", **overrides)
    assert r.status == status
    assert np.isclose(r.min_clearance, geo.clearance(sc, r.path).min(), rtol=1e-12, atol=1e-12)
    if status == "collision":
        assert r.min_clearance <= 0


def test_thin_wall_cannot_be_jumped(geo):
    """A step longer than a wall is thick still collides with it (swept test)."""
    sc = Scenario(bounds=[[0, 0], [100, 60]], start=[10, 30], goal=[90, 30],
                  obstacles=[Rectangle([50, 30], [0.5, 50])])
    r = apfplan.plan(sc, planner="traditional", step=5.0, repulsive={"influence": 0.01})
    assert r.status == "collision"
    assert r.collision.obstacle == 0
    assert np.all(r.path[:, 0] <= 50.25 + 5.0)
    assert geo.path_segment_clearance(sc, r.path)[-1] <= 0


def test_max_steps_status():
    sc = apfplan.load("paper-fig3")
    r = apfplan.plan(sc, planner="traditional", max_steps=3)
    assert r.status == "max_steps" and r.steps == 3 and len(r.path) == 4 and not r.reached


def test_start_at_goal_is_reached_in_zero_steps():
    sc = Scenario(bounds=[[0, 0], [10, 10]], start=[5, 5], goal=[5, 5])
    r = apfplan.plan(sc)
    assert r.status == "reached" and r.steps == 0
    assert r.path.shape == (1, 2) and np.array_equal(r.path[0], [5, 5])
    assert r.path_length == 0 and r.final_goal_distance == 0


def test_zero_length_path_has_positive_zero_length():
    sc = Scenario(bounds=[[0, 0], [10, 10]], start=[5, 5], goal=[5, 5])
    r = apfplan.plan(sc)
    assert math.copysign(1.0, r.path_length) == 1.0


def test_within_tolerance_is_always_reached():
    sc = Scenario(bounds=[[0, 0], [100, 60]], start=[10, 30], goal=[18, 30])
    ov = dict(step=100.0, goal_tolerance=1.5, motion={"kind": "gradient", "alpha": 0.5},
              stall={"window": 1, "fraction": 0.018})
    r = apfplan.plan(sc, planner="traditional", **ov)
    tol = sc.planner_params("traditional", **ov)["goal_tolerance"]
    assert (r.final_goal_distance <= tol) == r.reached, (r.status, r.final_goal_distance, tol)


# --------------------------------------------------------------------------------------------
# presets and overrides
# --------------------------------------------------------------------------------------------
def test_preset_defaults_scale_with_the_workspace():
    for row in apfplan.planner_table():
        L = math.hypot(450, 360)
        p = row["params"]
        assert math.isclose(p["step"], L / 300, rel_tol=1e-12)
        assert math.isclose(p["goal_tolerance"], L / 300, rel_tol=1e-12)
        assert math.isclose(p["repulsive"]["influence"], L / 15, rel_tol=1e-12)
        assert math.isclose(p["repulsive"]["gain"], (L / 4) * (L / 60) ** 3, rel_tol=1e-12)
        assert p["attractive"] == {"kind": "quadratic", "gain": 1.0}
        assert p["max_steps"] == 5000
    table = {row["name"]: row["params"] for row in apfplan.planner_table()}
    assert table["traditional"]["goal_factor"] == {"kind": "none"}
    assert table["improved"]["goal_factor"]["kind"] == "exponential"
    assert math.isclose(table["improved"]["goal_factor"]["scale"], math.hypot(450, 360) / 15, rel_tol=1e-12)
    assert table["paper"]["escape"]["kind"] == "virtual-target"
    assert table["paper"]["escape"]["placement"] == "goal-offset"
    assert table["khatib"]["repulsive"]["kind"] == "khatib"
    assert table["ge-cui"]["goal_factor"]["kind"] == "power"
    assert {k for k, p in table.items() if p["escape"]["kind"] == "none"} == {"traditional", "improved", "khatib", "ge-cui"}
    assert table["paper-lateral"]["escape"]["placement"] == "lateral"
    assert table["paper+boundary"]["escape"]["kind"] == ["virtual-target", "boundary-following"]
    assert table["guided"]["guide"]["lookahead"] == table["guided"]["repulsive"]["influence"]
    assert table["paper+boundary+smooth"]["smooth"] > 0 and table["paper+boundary"]["smooth"] is False


def test_step_override_changes_the_step(bundled):
    sc = bundled["paper-fig3"]
    default = sc.planner_params("traditional")["step"]
    assert default < 5.0
    p = sc.planner_params("traditional", step=5.0)
    # a larger step keeps the default tolerance: the last step is clipped onto the goal
    assert p["step"] == 5.0 and p["goal_tolerance"] == sc.planner_params("traditional")["goal_tolerance"]
    r = apfplan.plan(sc, planner="traditional", step=5.0)
    seg = np.linalg.norm(np.diff(r.path, axis=0), axis=1)
    assert seg.max() <= 5.0 * (1 + 1e-12)
    assert np.isclose(seg[0], 5.0)  # step mode: full steps far from the goal
    base = apfplan.plan(sc, planner="traditional")
    assert np.isclose(np.linalg.norm(base.path[1] - base.path[0]), default)


def test_lengths_tied_to_step_and_influence_follow_overrides(bundled):
    sc = bundled["paper-fig3"]
    p = sc.planner_params("paper", step=4.0)
    assert p["escape"]["offset"] == 2.0
    q = sc.planner_params("paper", repulsive={"influence": 20.0})
    assert q["goal_factor"]["scale"] == 20.0 and q["escape"]["release_distance"] == 20.0
    t = sc.planner_params("paper", step=4.0, goal_tolerance=0.5)
    assert t["goal_tolerance"] == 0.5


def test_with_settings_override(bundled):
    sc = bundled["paper-fig3"]
    s2 = sc.with_settings(["planner.repulsive.gain=1e5"])
    assert s2.planner == {"preset": "paper", "repulsive": {"gain": 1e5}}
    assert s2.planner_params("traditional")["repulsive"]["gain"] == 1e5
    # the original is unchanged
    assert sc.planner_params("traditional")["repulsive"]["gain"] != 1e5
    assert sc.planner == {"preset": "paper"}
    a, b = apfplan.plan(sc, planner="traditional"), apfplan.plan(s2, planner="traditional")
    assert not (len(a.path) == len(b.path) and np.array_equal(a.path, b.path))
    kw = apfplan.plan(sc, planner="traditional", repulsive={"gain": 1e5})
    assert np.array_equal(kw.path, b.path)
    s3 = sc.with_settings(["robot.goal=[400, 250]", "name=moved"])
    assert np.array_equal(s3.goal, [400, 250]) and s3.name == "moved"
    assert sc.with_settings([]) is sc


@pytest.mark.parametrize(
    "setting, message",
    [
        ("planner.repulsive.gain", r"must look like key.path=value"),
        ("planner.repulsive.gain=-1", r"planner.repulsive.gain: must be > 0"),
        ("planner.stepp=2", r"unknown key `stepp` \(did you mean `step`\?\)"),
        ("robot.start.x=1", r"`robot.start` is not a section"),
        ("robot.goal=[1000, 1]", r"robot.goal: .*outside the workspace"),
    ],
)
def test_with_settings_errors(bundled, setting, message):
    with pytest.raises(ScenarioError, match=message):
        bundled["paper-fig3"].with_settings([setting])


def test_bad_overrides_raise(bundled):
    sc = bundled["gnron"]
    with pytest.raises(ScenarioError, match=r"planner.preset: unknown planner `papr` \(did you mean `paper`\?\)"):
        apfplan.plan(sc, planner="papr")
    with pytest.raises(ScenarioError, match=r"planner.step: must be > 0"):
        apfplan.plan(sc, step=-1.0)
    with pytest.raises(ScenarioError, match=r"planner.bogus: unknown key `bogus`"):
        apfplan.plan(sc, bogus=1)
    with pytest.raises(ScenarioError):
        apfplan.plan_many([sc], planner="nope")


@pytest.mark.parametrize("value", [float("nan"), float("inf")])
def test_non_finite_keyword_override_names_the_field(bundled, value):
    with pytest.raises(ScenarioError, match=r"planner.step: must be a finite number"):
        apfplan.plan(bundled["gnron"], step=value)


def test_escape_budget_is_respected(bundled):
    sc = bundled["u-trap"]
    for n in (0, 1, 3):
        r = apfplan.plan(sc, planner="paper", escape={"max_escapes": n})
        assert r.status == "local_minimum" and len(r.escapes) == n
    r = apfplan.plan(sc, planner="paper", escape={"kind": "none"})
    assert r.escapes == [] and r.status == "local_minimum"


def test_lateral_escapes_alternate_sides(bundled):
    sc = bundled["u-trap"]
    ov = {"escape": {"placement": "lateral"}}
    r = apfplan.plan(sc, planner="paper", **ov)
    lam = sc.planner_params("paper", **ov)["escape"]["lateral"]
    g = sc.goal
    sides = []
    for e in r.escapes:
        s, t = np.asarray(e.stall_point), np.asarray(e.target)
        assert np.isclose(np.linalg.norm(t - g), lam * np.linalg.norm(s - g), rtol=1e-9)
        assert abs(np.dot(t - g, g - s)) <= 1e-9 * np.linalg.norm(g - s) ** 2  # perpendicular
        tg = g - s
        sides.append(np.sign(tg[0] * (t - g)[1] - tg[1] * (t - g)[0]))
    assert len(sides) >= 3
    assert all(a == -b for a, b in zip(sides, sides[1:]))


# --------------------------------------------------------------------------------------------
# batches and determinism
# --------------------------------------------------------------------------------------------
def _same(a: apfplan.PlanResult, b: apfplan.PlanResult) -> bool:
    return (a.status == b.status and a.steps == b.steps and np.array_equal(a.path, b.path)
            and a.planner == b.planner and a.escapes == b.escapes and a.path_length == b.path_length
            and a.min_clearance == b.min_clearance)


@pytest.mark.parametrize("planner", ["traditional", "paper", None])
def test_plan_many_equals_sequential_in_order(bundled, planner):
    scs = [bundled[n] for n in BUNDLED] + [bundled[n] for n in reversed(BUNDLED)]
    many = apfplan.plan_many(scs, planner=planner, jobs=2)
    assert len(many) == len(scs)
    for s, r in zip(scs, many):
        assert _same(r, apfplan.plan(s, planner=planner))
        assert np.array_equal(r.path[0], s.start)  # order kept


def test_plan_many_uses_each_scenarios_own_preset(bundled):
    base = bundled["paper-fig3"]
    trad = base.with_settings(["planner.preset=traditional"])
    many = apfplan.plan_many([trad, base, trad], jobs=2)
    assert [r.planner for r in many] == ["traditional", "paper", "traditional"]
    assert [r.status for r in many] == ["local_minimum", "reached", "local_minimum"]
    assert _same(many[0], apfplan.plan(base, planner="traditional")) and _same(many[1], apfplan.plan(base, planner="paper"))


def test_plan_many_overrides_and_jobs(bundled):
    scs = [bundled[n] for n in BUNDLED]
    a = apfplan.plan_many(scs, planner="traditional", jobs=2, step=3.0)
    b = apfplan.plan_many(scs, planner="traditional", jobs=1, step=3.0)
    c = apfplan.plan_many(scs, planner="traditional", step=3.0)
    for s, x, y, z in zip(scs, a, b, c):
        ref = apfplan.plan(s, planner="traditional", step=3.0)
        assert _same(x, ref) and _same(y, ref) and _same(z, ref)
    assert apfplan.plan_many([], jobs=2) == []


def test_plans_are_deterministic(bundled):
    for name in BUNDLED:
        sc = bundled[name]
        for p in ("traditional", "paper"):
            assert _same(apfplan.plan(sc, planner=p), apfplan.plan(sc, planner=p))
        again = apfplan.load(name)
        assert _same(apfplan.plan(again, planner="paper"), apfplan.plan(sc, planner="paper"))
