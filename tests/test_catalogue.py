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
    rows = re.findall(r"^\| `([a-z0-9+-]+)` \| ", README.read_text(encoding="utf-8"), re.M)
    table = [r for r in rows if r in PRESETS or "+" in r or r in ("traditional", "improved", "paper", "guided")]
    assert table == list(PRESETS), "README's preset table drifted from the core's catalogue"


def test_the_python_lists_are_the_core_catalogue():
    assert apfplan.STATUSES == STATUSES == tuple(e["name"] for e in json.loads(_core.catalogue())["statuses"])
    assert apfplan.ESCAPE_KINDS == ESCAPE_KINDS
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
