"""The catalogues come from the core: the Python lists, the plots and the README agree with it."""

from __future__ import annotations

import json
import re
from pathlib import Path

import pytest

import apfplan
from apfplan import _core
from apfplan.catalogue import CATALOGUE, DEFAULT_PRESET, ESCAPE_KINDS, FAMILIES, PRESETS, STATUSES
from apfplan.errors import ApfplanError, MapError, ScenarioError

README = Path(__file__).resolve().parents[1] / "README.md"


def test_the_readme_preset_table_lists_every_preset_of_the_core_in_order():
    text = README.read_text(encoding="utf-8")
    section = text.split("\n## Planners\n", 1)[1].split("\n## ", 1)[0]
    table = section.split("| preset | what it is |", 1)[1].split("\n\n", 1)[0]
    rows = re.findall(r"^\| `([^`]+)` \| ", table, re.M)
    assert rows == list(PRESETS), "README's preset table drifted from the core's catalogue"


def test_the_python_lists_are_the_core_catalogue():
    # Against what the core says through its other exports, and the values the docs promise.
    assert STATUSES == ("reached", "collision", "local_minimum", "unreachable", "max_steps")
    assert ESCAPE_KINDS == ("virtual-target", "boundary-following", "random-walk", "virtual-obstacle")
    assert [n for n, _ in apfplan.presets()] == list(PRESETS) == [n for n, _ in _core.presets()]
    assert DEFAULT_PRESET == "paper" and FAMILIES == tuple(_core.families())
    assert CATALOGUE["limits"]["max_steps"] == 10_000_000


def test_every_preset_has_its_own_colour_and_every_escape_its_marker():
    from apfplan.plotting import ESCAPE_STYLE, PLANNER_COLORS, PLANNER_STYLES

    assert set(PLANNER_COLORS) == set(PRESETS) == set(PLANNER_STYLES)
    assert len(set(PLANNER_COLORS.values())) == len(PRESETS)
    assert set(ESCAPE_STYLE) == set(ESCAPE_KINDS)


def test_scenario_errors_are_structured_from_the_core(tmp_path):
    f = tmp_path / "bad.yaml"
    f.write_text(
        "version: 1\nrobot: {start: [1, 1], goal: [9, 9]}\nworkspace: {bounds: [[0, 0], [10, 10]]}\n"
        "obstacles:\n  - {shape: circle, center: [5, 5], radius: -1}\n"
    )
    with pytest.raises(ScenarioError) as info:
        apfplan.load(str(f))
    e = info.value
    assert isinstance(e, ApfplanError) and isinstance(e, ValueError)
    assert (e.file, e.line, e.path) == (str(f), 5, "obstacles[0].radius"), (e.file, e.line, e.path)
    assert str(e) == f"{f}:5: obstacles[0].radius: {e.message}"


def test_a_code_built_scene_names_the_field_not_line_one():
    with pytest.raises(ScenarioError) as info:
        apfplan.Scenario([[0, 0], [10, 10]], [1, 1], [9, 9], obstacles=[apfplan.Circle([5, 5], -1.0)])
    assert info.value.line is None and info.value.path == "obstacles[0].radius"
    assert not str(info.value).startswith("line")


def test_a_bad_map_file_is_a_map_error_with_its_line(tmp_path):
    m = tmp_path / "bad.scen"
    m.write_text("version 1\n3\trooms.map\t64\t64\tx\t1\t2\t3\t4.0\n")
    with pytest.raises(MapError) as info:
        from apfplan.maps import read_scen

        read_scen(m)
    assert info.value.line == 2 and info.value.file == str(m)


def test_potential_at_a_step_includes_the_virtual_target_the_plan_held():
    sc = apfplan.load("paper-fig3")
    r = apfplan.plan(sc, planner="paper")
    vt = [e for e in r.escapes if e.kind == "virtual-target"]
    assert vt, "paper-fig3 needs the virtual target"
    k = vt[0].step
    q = [[200.0, 150.0]]
    plain = apfplan.potential(sc, q, planner="paper")[0]
    held = apfplan.potential(sc, q, plan=r, step=k)[0]
    params = json.loads(sc._core.planner_params("paper", None))
    gain = params["escape"]["gain"] * params["attractive"]["gain"]
    t = vt[0].target
    expected = plain + 0.5 * gain * ((q[0][0] - t[0]) ** 2 + (q[0][1] - t[1]) ** 2)
    assert held == pytest.approx(expected, rel=1e-12)


def test_an_explicit_time_zero_is_kept_with_a_plan_step():
    sc = apfplan.load("paper-fig4")
    r = apfplan.plan(sc, planner="paper")
    k = r.steps // 2
    # Just outside the moving circle at step k's time; at t = 0 it is elsewhere.
    circle = sc.obstacles_at(k * r.time_step)[sc.moving[0]]
    q = [[circle.center[0] + circle.radius + 2.0, circle.center[1]]]
    at_step = apfplan.potential(sc, q, plan=r, step=k)[0]
    assert at_step == apfplan.potential(sc, q, plan=r, step=k, t=k * r.time_step)[0]
    assert at_step != apfplan.potential(sc, q, plan=r, step=k, t=0.0)[0]
    u, f = apfplan.planning.field_at(sc, q, plan=r, step=k)
    assert u[0] == at_step and (f == apfplan.force(sc, q, plan=r, step=k)).all()
