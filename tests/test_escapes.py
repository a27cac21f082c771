"""Escapes beyond the paper through the Python API and the CLI: kinds and segments in results,
honest statuses, reproducible random walks, configuration errors, the picture."""

from __future__ import annotations

import json
import runpy
from pathlib import Path

import numpy as np
import pytest

import apfplan
from apfplan.plotting import escape_segments
from conftest import PRESETS, assert_usage_error, clearance, run

OPEN = {"bounds": [[0, 0], [100, 60]], "start": [10, 30], "goal": [90, 30], "robot_radius": 1.0}


def touching_circles() -> apfplan.Scenario:
    return apfplan.Scenario(**OPEN, obstacles=[apfplan.Circle((50, 24), 6), apfplan.Circle((50, 36), 6)])


def test_boundary_following_results_carry_kinds_and_segments(bundled):
    sc = bundled["u-trap"]
    r = apfplan.plan(sc, planner="paper+boundary")
    assert r.status == "reached"
    kinds = [e.kind for e in r.escapes]
    assert kinds[0] == "virtual-target" and "boundary-following" in kinds
    segs = escape_segments(r)
    assert [k for k, _ in segs] == [k for k in kinds if k == "boundary-following"]
    setting = sc.planner_params("paper+boundary")["escape"]["clearance"]
    for e, (_, seg) in zip([e for e in r.escapes if e.kind == "boundary-following"], segs):
        assert np.array_equal(seg[0], e.stall_point) and np.array_equal(seg[-1], e.target)
        c = clearance(sc, seg)
        floor = min(setting, 0.5 * c[0])
        reached = np.maximum.accumulate(c) >= setting
        assert np.all(c >= np.where(reached, setting, floor) - 1e-9)


def test_every_escape_kind_appears_with_its_own_preset():
    sc = touching_circles()
    for planner, kind in [("improved+boundary", "boundary-following"), ("improved+random-walk", "random-walk"),
                          ("improved+virtual-obstacle", "virtual-obstacle"), ("paper-lateral", "virtual-target")]:
        r = apfplan.plan(sc, planner=planner)
        assert r.escapes and {e.kind for e in r.escapes} == {kind}, planner
        assert r.status in apfplan.STATUSES
    assert apfplan.ESCAPE_KINDS == ("virtual-target", "boundary-following", "random-walk", "virtual-obstacle")


def test_random_walks_are_reproducible_by_seed():
    sc = touching_circles()
    a = apfplan.plan(sc, planner="improved+random-walk", escape={"seed": 11})
    b = apfplan.plan(sc, planner="improved+random-walk", escape={"seed": 11})
    c = apfplan.plan(sc, planner="improved+random-walk", escape={"seed": 12})
    assert np.array_equal(a.path, b.path)
    assert not np.array_equal(a.path, c.path)


def test_no_path_is_unreachable_not_a_loop():
    bars = [apfplan.Rectangle((50, 21), (20, 2)), apfplan.Rectangle((50, 39), (20, 2)),
            apfplan.Rectangle((41, 30), (2, 20)), apfplan.Rectangle((59, 30), (2, 20))]
    sc = apfplan.Scenario(bounds=OPEN["bounds"], start=[10, 30], goal=[50, 30], robot_radius=1.0, obstacles=bars)
    for planner in ("improved+boundary", "paper+boundary", "guided"):
        r = apfplan.plan(sc, planner=planner)
        assert r.status == "unreachable", planner
        assert not r.reached and r.steps < 5000


def test_guided_reports_its_global_path(bundled):
    r = apfplan.plan(bundled["u-trap"], planner="guided")
    assert r.reached and r.guide.shape[1] == 2 and len(r.guide) >= 3
    assert np.array_equal(r.guide[0], bundled["u-trap"].start) and np.array_equal(r.guide[-1], bundled["u-trap"].goal)
    assert len(apfplan.plan(bundled["u-trap"], planner="paper").guide) == 0


def test_smoothed_paths_are_shorter_and_flagged(bundled):
    sc = bundled["u-trap"]
    raw, smooth = apfplan.plan(sc, planner="paper+boundary"), apfplan.plan(sc, planner="paper+boundary+smooth")
    assert smooth.smoothed and not raw.smoothed
    assert smooth.path_length < 0.8 * raw.path_length
    assert escape_segments(smooth) == []  # indices refer to the walk, not the smoothed path
    assert smooth.to_dict()["smoothed"] is True


def test_cli_json_lists_escape_kinds(capsys):
    rc, out, err = run(capsys, "plan", "u-trap", "-p", "improved+boundary", "--json")
    assert rc == 0 and err == ""
    d = json.loads(out)
    assert d["status"] == "reached"
    assert {e["kind"] for e in d["escapes"]} == {"boundary-following"}


@pytest.mark.parametrize("setting, words", [
    ("planner.escape.kind=boundry-following", ["planner.escape.kind", "did you mean `boundary-following`"]),
    ("planner.escape.walk_growth=0.5", ["planner.escape.walk_growth", "must be in [1, 100]"]),
    ("planner.escape.clearance=-1", ["planner.escape.clearance"]),
    ("planner.smooth=-2", ["planner.smooth"]),
])
def test_bad_escape_settings_are_one_line_errors(capsys, setting, words):
    line = assert_usage_error(*run(capsys, "plan", "u-trap", "--set", setting))
    for w in words:
        assert w in line, line


def test_examples_planners_lists_every_preset(capsys):
    rc, out, err = run(capsys, "examples", "--planners")
    assert rc == 0
    for name in PRESETS:
        assert name in out
    assert "boundary-following" in out and "carrot" in out


def test_escape_example_runs(tmp_path, monkeypatch, capsys):
    pytest.importorskip("matplotlib")
    monkeypatch.chdir(tmp_path)
    runpy.run_path(str(Path(__file__).parents[1] / "examples" / "07_escapes.py"), run_name="__main__")
    out = capsys.readouterr().out
    assert "improved+boundary" in out and "reached" in out
    assert (tmp_path / "out" / "07_escapes.png").stat().st_size > 10_000


def test_a_wall_from_bound_to_bound_is_unreachable_not_max_steps(capsys, tmp_path):
    m = tmp_path / "split.map"
    m.write_text("type octile\nheight 5\nwidth 9\nmap\n" + "....@....\n" * 5)
    for planner in ("improved+boundary", "paper+boundary"):
        rc, out, err = run(capsys, "plan", m, "--start", "1.5,2.5", "--goal", "7.5,2.5", "-p", planner, "--json")
        d = json.loads(out)
        assert rc == 1 and d["status"] == "unreachable", (planner, d["status"])
        assert d["steps"] < 2000


def test_boundary_following_does_not_chatter_in_a_doorway(capsys):
    from apfplan.scenario import bundled_map_dir

    m = bundled_map_dir() / "rooms-64.map"
    for planner in ("improved+boundary", "paper+boundary"):
        rc, out, err = run(capsys, "plan", m, "--start", "2.5,32.5", "--goal", "31.5,24.5", "-p", planner, "--json")
        assert json.loads(out)["status"] == "reached", planner


def test_repro_of_a_map_scenario_reruns_from_anywhere(capsys, tmp_path):
    repro = tmp_path / "elsewhere" / "r.yaml"
    repro.parent.mkdir()
    rc, out, _ = run(capsys, "plan", "office-map", "-p", "paper+boundary", "--json", "--repro", repro)
    rc2, out2, _ = run(capsys, "plan", repro, "--json")
    assert rc2 == rc and json.loads(out2)["path_length"] == json.loads(out)["path_length"]


def test_outputs_never_replace_the_inputs(capsys):
    from apfplan.scenario import bundled_map_dir

    target = bundled_map_dir() / "office.yaml"
    before = target.read_bytes()
    for flag in ("-o", "--repro"):
        line = assert_usage_error(*run(capsys, "plan", "office-map", flag, target))
        assert "is an input of this run" in line
    assert target.read_bytes() == before


def test_none_cannot_be_chained(capsys):
    line = assert_usage_error(*run(capsys, "plan", "u-trap", "--set", "planner.escape.kind=[none, boundary-following]"))
    assert "`none` cannot be combined" in line


@pytest.mark.parametrize("setting, words", [
    ("planner.smooth=maybe", "expected true, false or a clearance margin"),
    ("planner.escape.kind={a: 1}", "expected an escape name or a list of names"),
    ("planner.escape.seed=1.5", "expected a whole number >= 0"),
])
def test_type_errors_say_what_is_expected(capsys, setting, words):
    line = assert_usage_error(*run(capsys, "plan", "u-trap", "--set", setting))
    assert words in line and "untagged" not in line and "u64" not in line, line
