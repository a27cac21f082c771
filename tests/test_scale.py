"""Large worlds (issue 12): obstacles built from numpy arrays or obstacle objects without a
text round trip, the same scenario and the same errors as the file reader's."""

from __future__ import annotations

import json

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import apfplan
from apfplan import Circle, Polygon, Rectangle, Scenario, ScenarioError, Triangle

BOUNDS = [[0.0, 0.0], [200.0, 200.0]]


def via_json(obstacles: list, **kw) -> Scenario:
    """The reference path: every obstacle as a mapping (the JSON text route)."""
    return Scenario(bounds=BOUNDS, start=[1, 1], goal=[199, 199], obstacles=[o.to_dict() for o in obstacles], **kw)


coord = st.floats(5.0, 195.0)
circle = st.builds(lambda x, y, r, n: Circle((x, y), r, n), coord, coord, st.floats(0.1, 3.0), st.none() | st.text(max_size=5))
rect = st.builds(lambda x, y, w, h, a: Rectangle((x, y), (w, h), a), coord, coord, st.floats(0.1, 4.0), st.floats(0.1, 4.0), st.sampled_from([0.0, 30.0, -0.0]))
tri = st.builds(lambda x, y: Triangle([(x, y), (x + 2.0, y), (x, y + 2.5)]), coord, coord)
poly = st.builds(lambda x, y: Polygon([(x, y), (x + 3.0, y), (x + 3.0, y + 1.0), (x + 1.0, y + 1.0), (x + 1.0, y + 3.0), (x, y + 3.0)]), coord, coord)


@settings(max_examples=60, deadline=None)
@given(st.lists(st.one_of(circle, rect, tri, poly), max_size=30))
def test_objects_build_the_same_scenario_as_the_json_route(obstacles: list) -> None:
    try:
        ref = via_json(obstacles)
    except ScenarioError as e:
        # The same error, naming the same obstacle.
        with pytest.raises(ScenarioError) as info:
            Scenario(bounds=BOUNDS, start=[1, 1], goal=[199, 199], obstacles=obstacles)
        assert (info.value.path, info.value.message) == (e.path, e.message)
        return
    sc = Scenario(bounds=BOUNDS, start=[1, 1], goal=[199, 199], obstacles=obstacles)
    assert sc.to_yaml() == ref.to_yaml()
    assert sc.to_dict() == ref.to_dict()
    assert sc.obstacles == ref.obstacles


def test_arrays_build_the_same_scenario_as_objects() -> None:
    rng = np.random.default_rng(1)
    c = np.column_stack([rng.uniform(10, 190, 50), rng.uniform(10, 190, 50), rng.uniform(0.5, 2, 50)])
    r4 = np.array([[50.0, 150.0, 4.0, 2.0], [150.0, 50.0, 1.0, 6.0]])
    polys = [np.array([[20.0, 20.0], [24.0, 20.0], [22.0, 23.0]]), np.array([[60.0, 60.0], [64.0, 60.0], [64.0, 64.0], [60.0, 64.0]])]
    objects = [Circle(tuple(x[:2]), x[2]) for x in c] + [Rectangle(tuple(x[:2]), tuple(x[2:])) for x in r4] + [Polygon(p.tolist()) for p in polys]
    ref = Scenario(bounds=BOUNDS, start=[1, 1], goal=[199, 199], obstacles=objects, name="n")
    a = Scenario.from_arrays(BOUNDS, [1, 1], [199, 199], circles=c, rectangles=r4, polygons=polys, name="n")
    assert a.to_yaml() == ref.to_yaml()
    flat = (np.concatenate(polys), [0, 3, 7])
    b = Scenario.from_arrays(BOUNDS, [1, 1], [199, 199], circles=c, rectangles=np.column_stack([r4, [0.0, 0.0]]), polygons=flat, name="n")
    assert b.to_yaml() == ref.to_yaml()
    assert repr(b) == repr(ref) and "54 obstacles" in repr(b)
    assert apfplan.plan(a).path.tolist() == apfplan.plan(ref).path.tolist()


finite = st.one_of(st.floats(5.0, 195.0), st.sampled_from([0.0, -0.0, -1.0, 2e12, -3e12, 1e12]))
sizes = st.one_of(st.floats(0.1, 4.0), finite)
angles = st.one_of(st.sampled_from([0.0, -0.0, 30.0]), st.floats(-720.0, 720.0))
circle_rows = st.lists(st.tuples(finite, finite, sizes), max_size=8)
rect_rows = st.lists(st.tuples(finite, finite, sizes, sizes, angles), max_size=5)
# A square, an L, a bow tie (not simple), a repeated vertex, two vertices: about a point.
SHAPES = [
    [(0.0, 0.0), (2.0, 0.0), (2.0, 2.0), (0.0, 2.0)],
    [(0.0, 0.0), (3.0, 0.0), (3.0, 1.0), (1.0, 1.0), (1.0, 3.0), (0.0, 3.0)],
    [(0.0, 0.0), (2.0, 2.0), (2.0, 0.0), (0.0, 2.0)],
    [(0.0, 0.0), (2.0, 0.0), (2.0, 0.0), (0.0, 2.0)],
    [(0.0, 0.0), (2.0, 0.0)],
]
poly_rows = st.lists(st.tuples(finite, finite, st.sampled_from(range(len(SHAPES)))), max_size=4)


@settings(max_examples=80, deadline=None)
@given(circle_rows, rect_rows, poly_rows)
def test_arrays_build_the_scenario_of_the_json_route_or_its_error(cs: list, rs: list, ps: list) -> None:
    """Rows good and bad (sizes <= 0, beyond the coordinate limit, polygons not simple):
    the JSON route's scenario (to_yaml byte for byte, to_dict, with_settings) or its error."""
    polys = [[(x + a, y + b) for a, b in SHAPES[k]] for x, y, k in ps]
    dicts = [{"shape": "circle", "center": [x, y], "radius": r} for x, y, r in cs]
    dicts += [{"shape": "rectangle", "center": [x, y], "size": [w, h], **({"angle": a} if a != 0.0 else {})} for x, y, w, h, a in rs]
    dicts += [{"shape": "polygon", "vertices": [list(v) for v in p]} for p in polys]
    kw = {"circles": np.array(cs).reshape(-1, 3), "rectangles": np.array(rs).reshape(-1, 5), "polygons": [np.array(p) for p in polys]}
    try:
        ref = Scenario(bounds=BOUNDS, start=[1, 1], goal=[199, 199], obstacles=dicts, robot_radius=0.5)
    except ScenarioError as e:
        with pytest.raises(ScenarioError) as info:
            Scenario.from_arrays(BOUNDS, [1, 1], [199, 199], robot_radius=0.5, **kw)
        assert (info.value.path, info.value.message, info.value.line) == (e.path, e.message, None)
        return
    sc = Scenario.from_arrays(BOUNDS, [1, 1], [199, 199], robot_radius=0.5, **kw)
    assert sc.to_yaml() == ref.to_yaml()
    assert sc.to_dict() == ref.to_dict()
    assert sc.with_settings(["robot.radius=0.25"]).to_yaml() == ref.with_settings(["robot.radius=0.25"]).to_yaml()


@pytest.mark.parametrize(
    ("kw", "path", "words"),
    [
        ({"circles": [[10.0, 10.0, 1.0], [50.0, 50.0, -1.0]]}, "obstacles[1].radius", "must be > 0"),
        ({"circles": [[10.0, float("nan"), 1.0]]}, "obstacles[0].center[1]", "finite"),
        ({"polygons": [[[0.0, 0.0], [1.0, 1.0]]]}, "obstacles[0].vertices", "at least 3"),
        ({"polygons": (np.zeros((3, 2)), [0, 2])}, "obstacles", "offsets"),
        ({"rectangles": np.zeros((2, 3))}, None, "(N, 5)"),
    ],
)
def test_bad_arrays_are_one_line_errors_naming_the_obstacle(kw: dict, path: str | None, words: str) -> None:
    with pytest.raises(ScenarioError) as info:
        Scenario.from_arrays(BOUNDS, [100, 100], [199, 199], **kw)
    e = info.value
    assert e.line is None and "\n" not in str(e)
    if path is not None:
        assert e.path == path
    assert words in str(e)


def test_thirty_thousand_circles_build_and_plan() -> None:
    """The issue's failing size (the YAML reader's node budget) through obstacle objects."""
    n = 30_000
    side = float(np.sqrt(400.0 * n))
    rng = np.random.default_rng(7)
    c = np.column_stack([rng.uniform(0, side, n), rng.uniform(0, side, n), rng.uniform(1, 4, n)])
    c = c[np.abs(c[:, 0] - c[:, 1]) / np.sqrt(2) > c[:, 2] + 1.5]
    c = c[(np.hypot(c[:, 0], c[:, 1]) > 8 + c[:, 2]) & (np.hypot(side - c[:, 0], side - c[:, 1]) > 8 + c[:, 2])]
    planner = {"preset": "traditional", "step": 1.0, "max_steps": 100_000, "repulsive": {"influence": 10.0, "gain": 1.0}}
    kw = {"bounds": [[-5, -5], [side + 5, side + 5]], "start": [2, 2], "goal": [side - 2, side - 2], "robot_radius": 0.5, "planner": planner}
    sc = Scenario(obstacles=[Circle((x, y), r) for x, y, r in c.tolist()], **kw)
    assert sc._core.obstacle_count == len(c)
    r = apfplan.plan(sc)
    assert r.status == "reached", r.status
    # The same plan from the arrays.
    r2 = apfplan.plan(Scenario.from_arrays(kw.pop("bounds"), kw.pop("start"), kw.pop("goal"), circles=c, **kw))
    assert r2.path.tolist() == r.path.tolist()
    # A file of this size loads too (the YAML reader's limits are not honest node counts).
    text = json.dumps(sc.to_dict())
    assert Scenario.from_text(text).to_yaml() == sc.to_yaml()
