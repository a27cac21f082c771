"""The ``apfplan`` command line: in-process through ``apfplan.cli.main`` and, where the exit
status and the absence of a traceback matter most, through the installed console script."""

from __future__ import annotations

import csv
import json
import os
import resource
import stat
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

import apfplan
from apfplan.cli import main
from conftest import BUNDLED, GOOD_YAML, PRESETS, assert_usage_error, run

REQUIRED_KEYS = {"status", "reached", "steps", "path_length", "min_clearance", "escapes", "compute_time_s"}






def _strict_json(text: str):
    def reject(c):
        raise ValueError(f"non-standard JSON constant {c}")

    return json.loads(text, parse_constant=reject)


def _listing(d: Path) -> dict[str, bytes]:
    return {p.name: p.read_bytes() for p in d.iterdir() if p.is_file()}


# --------------------------------------------------------------------------------------------
# plan
# --------------------------------------------------------------------------------------------
def test_plan_json_paper_reaches(capsys, bundled):
    rc, out, err = run(capsys, "plan", "paper-fig3", "--planner", "paper", "--json")
    assert rc == 0 and err == ""
    assert len(out.splitlines()) == 1
    d = json.loads(out)
    assert isinstance(d, dict)
    assert REQUIRED_KEYS <= set(d)
    r = apfplan.plan(bundled["paper-fig3"], planner="paper")
    assert d["status"] == "reached" and d["reached"] is True
    assert d["steps"] == r.steps and d["path_length"] == r.path_length
    assert d["min_clearance"] == r.min_clearance
    assert len(d["escapes"]) == len(r.escapes) >= 1
    assert d["escapes"][0]["step"] == r.escapes[0].step
    assert d["planner"] == "paper" and d["scenario"] == "paper-fig3"
    assert isinstance(d["compute_time_s"], float) and d["compute_time_s"] >= 0
    assert "path" not in d


def test_plan_json_traditional_exits_1(capsys):
    rc, out, err = run(capsys, "plan", "paper-fig3", "--planner", "traditional", "--json")
    assert rc == 1 and err == ""
    d = json.loads(out)
    assert d["status"] == "local_minimum" and d["reached"] is False and d["escapes"] == []


@pytest.mark.parametrize("planner", PRESETS)
def test_plan_exit_status_follows_reached(capsys, planner, planned):
    rc, out, _ = run(capsys, "plan", "gnron", "-p", planner, "--json")
    r = planned("gnron", planner)
    assert rc == (0 if r.reached else 1)
    assert json.loads(out)["status"] == r.status


def test_plan_human_output(capsys, good_file):
    rc, out, err = run(capsys, "plan", good_file, "--planner", "paper")
    assert rc == 0 and err == ""
    assert "probe with paper: reached" in out
    assert "steps" in out and "escapes" in out


def test_plan_writes_csv(capsys, tmp_path, bundled):
    target = tmp_path / "path.csv"
    rc, out, err = run(capsys, "plan", "paper-fig3", "--planner", "paper", "-o", target)
    assert rc == 0 and err == ""
    r = apfplan.plan(bundled["paper-fig3"], planner="paper")
    with target.open(newline="") as fh:
        rows = list(csv.reader(fh))
    assert rows[0] == ["step", "t", "x", "y"]
    body = rows[1:]
    assert len(body) == len(r.path) == r.steps + 1
    assert [int(b[0]) for b in body] == list(range(len(r.path)))
    assert np.array_equal(np.array([float(b[1]) for b in body]), r.times)
    got = np.array([[float(b[2]), float(b[3])] for b in body])
    assert np.array_equal(got, r.path)  # repr() round-trips floats exactly


def test_plan_writes_json(capsys, tmp_path, bundled):
    target = tmp_path / "sub" / "dir" / "path.json"  # parents are created
    rc, out, err = run(capsys, "plan", "paper-fig3", "--planner", "traditional", "-o", target)
    assert rc == 1 and err == ""  # written although not reached
    d = json.loads(target.read_text())
    r = apfplan.plan(bundled["paper-fig3"], planner="traditional")
    assert d["status"] == r.status == "local_minimum"
    assert d["steps"] == r.steps and d["path_length"] == r.path_length
    assert np.array_equal(np.array(d["path"]), r.path)
    assert d["planner"] == "traditional"
    assert sorted(p.name for p in target.parent.iterdir()) == ["path.json"]  # no temporary left


def test_plan_overwrites_existing_output(capsys, tmp_path):
    target = tmp_path / "path.csv"
    target.write_text("old\n")
    rc, _, _ = run(capsys, "plan", "gnron", "-p", "paper", "-o", target)
    assert rc == 0
    assert target.read_text().startswith("step,t,x,y\n")


def test_plan_set_override(capsys, bundled):
    rc, out, _ = run(capsys, "plan", "paper-fig3", "-p", "traditional", "--set", "planner.step=5", "--json")
    r = apfplan.plan(bundled["paper-fig3"], planner="traditional", step=5.0)
    d = json.loads(out)
    assert d["steps"] == r.steps and d["path_length"] == r.path_length
    rc2, out2, _ = run(capsys, "plan", "paper-fig3", "-p", "traditional", "--json")
    assert json.loads(out2)["steps"] != d["steps"]


def test_plan_json_is_standard_json_without_obstacles(capsys, write, tmp_path):
    p = write("empty.yaml", """
        version: 1
        workspace: {bounds: [[0, 0], [100, 60]]}
        robot: {start: [10, 30], goal: [90, 30]}
    """)
    rc, out, _ = run(capsys, "plan", p, "--json", "-o", tmp_path / "p.json")
    assert rc == 0
    _strict_json(out)
    _strict_json((tmp_path / "p.json").read_text())


# --------------------------------------------------------------------------------------------
# validate, examples, version
# --------------------------------------------------------------------------------------------
def test_validate_good_file(capsys, good_file):
    rc, out, err = run(capsys, "validate", good_file)
    assert rc == 0 and err == ""
    assert out == "ok: probe: 1 obstacles, start [10.0, 30.0], goal [90.0, 30.0]\n"


@pytest.mark.parametrize("name", BUNDLED)
def test_validate_bundled(capsys, name, bundled):
    rc, out, err = run(capsys, "validate", name)
    assert rc == 0 and err == ""
    assert out.startswith(f"ok: {name}: {len(bundled[name].obstacles)} obstacles")


def test_validate_json_file(capsys, tmp_path, bundled):
    p = tmp_path / "scene.json"
    p.write_text(json.dumps(bundled["u-trap"].to_dict()))
    rc, out, _ = run(capsys, "validate", p)
    assert rc == 0 and out.startswith("ok: u-trap: 1 obstacles")


def test_examples_lists_bundled(capsys):
    rc, out, err = run(capsys, "examples")
    assert rc == 0 and err == ""
    for name in apfplan.bundled_names():
        assert name in out
    assert "ge-cui" not in out


def test_examples_planners_lists_presets(capsys):
    rc, out, err = run(capsys, "examples", "--planners")
    assert rc == 0 and err == ""
    for name in PRESETS:
        assert name in out
    assert "virtual-target" in out and "u-trap" not in out


def test_version(capsys):
    with pytest.raises(SystemExit) as info:
        main(["--version"])
    assert info.value.code == 0
    assert capsys.readouterr().out.strip() == f"apfplan {apfplan.__version__}"


# --------------------------------------------------------------------------------------------
# bad input: exit 2, one line, no traceback
# --------------------------------------------------------------------------------------------
BAD_FILES = {
    "malformed": ("""
        version: 1
        workspace: {bounds: [[0, 0], [100, 60]]
        robot: {start: [10, 30], goal: [90, 30]}
    """, [":3:"]),
    "tabs": ("version: 1\nworkspace:\n\tbounds: [[0, 0], [100, 60]]\nrobot: {start: [10, 30], goal: [90, 30]}\n", ["tabs"]),
    "not-a-mapping": ("- 1\n- 2\n", [":1:"]),
    "empty": ("", ["unexpected end of input"]),
    "unknown-key": ("""
        version: 1
        workspace: {bounds: [[0, 0], [100, 60]]}
        robot: {start: [10, 30], goal: [90, 30], radus: 1}
    """, [":3:", "robot.radus", "unknown key `radus`", "did you mean `radius`?"]),
    "unknown-top-key": ("""
        version: 1
        workspace: {bounds: [[0, 0], [100, 60]]}
        robot: {start: [10, 30], goal: [90, 30]}
        colour: red
    """, [":4:", "unknown key `colour`", "expected one of"]),
    "nan": ("""
        version: 1
        workspace: {bounds: [[0, 0], [100, 60]]}
        robot: {start: [10, 30], goal: [90, 30]}
        obstacles:
          - {shape: circle, center: [50, .nan], radius: 5}
    """, [":5:", "obstacles[0].center[1]", "must be a finite number"]),
    "nan-radius": ("""
        version: 1
        workspace: {bounds: [[0, 0], [100, 60]]}
        robot: {start: [10, 30], goal: [90, 30], radius: .nan}
    """, [":3:", "robot.radius", "finite"]),
    "inf": ("""
        version: 1
        workspace: {bounds: [[0, 0], [100, 60]]}
        robot: {start: [10, 30], goal: [90, 30], radius: .inf}
    """, [":3:", "robot.radius", "must be a finite number"]),
    "inf-bounds": ("""
        version: 1
        workspace: {bounds: [[0, 0], [.inf, 60]]}
        robot: {start: [10, 30], goal: [90, 30]}
    """, [":2:", "workspace.bounds[1][0]", "finite"]),
    "inf-step": ("""
        version: 1
        workspace: {bounds: [[0, 0], [100, 60]]}
        robot: {start: [10, 30], goal: [90, 30]}
        planner: {step: .inf}
    """, ["planner.step", "finite"]),
    "polygon-2-vertices": ("""
        version: 1
        workspace: {bounds: [[0, 0], [100, 60]]}
        robot: {start: [10, 30], goal: [90, 30]}
        obstacles:
          - {shape: polygon, vertices: [[40, 10], [60, 10]]}
    """, [":5:", "obstacles[0].vertices", "at least 3 vertices"]),
    "triangle-4-vertices": ("""
        version: 1
        workspace: {bounds: [[0, 0], [100, 60]]}
        robot: {start: [10, 30], goal: [90, 30]}
        obstacles:
          - {shape: circle, center: [50, 50], radius: 2}
          - {shape: triangle, vertices: [[40, 10], [60, 10], [50, 20], [45, 15]]}
    """, [":6:", "obstacles[1].vertices", "exactly 3 vertices"]),
    "bow-tie": ("""
        version: 1
        workspace: {bounds: [[0, 0], [100, 60]]}
        robot: {start: [10, 30], goal: [90, 30]}
        obstacles:
          - {shape: polygon, vertices: [[40, 10], [60, 25], [60, 10], [40, 20]]}
    """, [":5:", "obstacles[0].vertices", "self-intersecting"]),
    "repeated-vertex": ("""
        version: 1
        workspace: {bounds: [[0, 0], [100, 60]]}
        robot: {start: [10, 30], goal: [90, 30]}
        obstacles:
          - {shape: polygon, vertices: [[40, 10], [60, 10], [60, 10], [50, 20]]}
    """, ["obstacles[0].vertices", "repeats"]),
    "collinear": ("""
        version: 1
        workspace: {bounds: [[0, 0], [100, 60]]}
        robot: {start: [10, 30], goal: [90, 30]}
        obstacles:
          - {shape: polygon, vertices: [[40, 10], [50, 15], [60, 20]]}
    """, ["obstacles[0].vertices", "zero area"]),
    "start-inside": ("""
        version: 1
        workspace: {bounds: [[0, 0], [100, 60]]}
        robot: {start: [50, 30], goal: [90, 30]}
        obstacles:
          - {shape: circle, center: [50, 30], radius: 5}
    """, [":3:", "robot.start", "inside or touching obstacles[0]"]),
    "start-touching-with-radius": ("""
        version: 1
        workspace: {bounds: [[0, 0], [100, 60]]}
        robot: {start: [44, 30], goal: [90, 30], radius: 1}
        obstacles:
          - {shape: rectangle, center: [50, 30], size: [10, 10]}
    """, ["robot.start", "inside or touching obstacles[0]"]),
    "goal-outside": ("""
        version: 1
        workspace: {bounds: [[0, 0], [100, 60]]}
        robot: {start: [10, 30], goal: [150, 30]}
    """, [":3:", "robot.goal", "outside the workspace"]),
    "goal-on-boundary-with-radius": ("""
        version: 1
        workspace: {bounds: [[0, 0], [100, 60]]}
        robot: {start: [10, 30], goal: [99.5, 30], radius: 1}
    """, ["robot.goal", "outside the workspace"]),
    "negative-radius": ("""
        version: 1
        workspace: {bounds: [[0, 0], [100, 60]]}
        robot: {start: [10, 30], goal: [90, 30], radius: -1}
    """, [":3:", "robot.radius", "must be >= 0"]),
    "negative-gain": ("""
        version: 1
        workspace: {bounds: [[0, 0], [100, 60]]}
        robot: {start: [10, 30], goal: [90, 30]}
        planner:
          repulsive: {gain: -5}
    """, ["planner.repulsive.gain", "must be > 0"]),
    "negative-max-steps": ("""
        version: 1
        workspace: {bounds: [[0, 0], [100, 60]]}
        robot: {start: [10, 30], goal: [90, 30]}
        planner: {max_steps: -3}
    """, ["planner.max_steps"]),
    "zero-max-steps": ("""
        version: 1
        workspace: {bounds: [[0, 0], [100, 60]]}
        robot: {start: [10, 30], goal: [90, 30]}
        planner: {max_steps: 0}
    """, ["planner.max_steps", ">= 1"]),
    "unknown-preset": ("""
        version: 1
        workspace: {bounds: [[0, 0], [100, 60]]}
        robot: {start: [10, 30], goal: [90, 30]}
        planner: {preset: papr}
    """, ["planner.preset", "unknown planner `papr`", "did you mean `paper`?"]),
    "unknown-kind": ("""
        version: 1
        workspace: {bounds: [[0, 0], [100, 60]]}
        robot: {start: [10, 30], goal: [90, 30]}
        planner: {repulsive: {kind: khatb}}
    """, ["unknown value `khatb`", "did you mean `khatib`?"]),
    "negative-size": ("""
        version: 1
        workspace: {bounds: [[0, 0], [100, 60]]}
        robot: {start: [10, 30], goal: [90, 30]}
        obstacles:
          - {shape: rectangle, center: [50, 30], size: [-1, 4]}
    """, [":5:", "obstacles[0].size[0]", "must be > 0"]),
    "field-not-for-shape": ("""
        version: 1
        workspace: {bounds: [[0, 0], [100, 60]]}
        robot: {start: [10, 30], goal: [90, 30]}
        obstacles:
          - {shape: circle, center: [50, 30], radius: 4, vertices: [[1, 2]]}
    """, ["obstacles[0].vertices", "does not apply to a circle"]),
    "missing-radius": ("""
        version: 1
        workspace: {bounds: [[0, 0], [100, 60]]}
        robot: {start: [10, 30], goal: [90, 30]}
        obstacles:
          - {shape: circle, center: [50, 30]}
    """, ["obstacles[0].radius", "needs `radius`"]),
    "bad-bounds": ("""
        version: 1
        workspace: {bounds: [[100, 0], [0, 60]]}
        robot: {start: [10, 30], goal: [90, 30]}
    """, [":2:", "workspace.bounds", "x_min < x_max"]),
    "version-2": ("""
        version: 2
        workspace: {bounds: [[0, 0], [100, 60]]}
        robot: {start: [10, 30], goal: [90, 30]}
    """, ["unsupported version 2"]),
    "string-number": ("""
        version: 1
        workspace: {bounds: [[0, 0], [100, 60]]}
        robot: {start: [10, 30], goal: [90, "abc"]}
    """, [":3:"]),
    "missing-robot": ("""
        version: 1
        workspace: {bounds: [[0, 0], [100, 60]]}
    """, ["robot"]),
}


@pytest.mark.parametrize("case", list(BAD_FILES))
def test_bad_file_is_one_line_exit_2(capsys, write, case):
    text, needles = BAD_FILES[case]
    p = write(f"{case}.yaml", text)
    for command in ("plan", "validate"):
        line = assert_usage_error(*run(capsys, command, p))
        assert str(p) in line
        for n in needles:
            assert n in line, (n, line)


def test_polygon_error_names_file_and_line(capsys, write):
    p = write("poly.yaml", """
        version: 1
        workspace: {bounds: [[0, 0], [100, 60]]}
        robot: {start: [10, 30], goal: [90, 30]}
        obstacles:
          - {shape: polygon, vertices: [[40, 10], [60, 10]]}
    """)
    line = assert_usage_error(*run(capsys, "plan", p))
    assert line == f"apfplan: error: {p}:5: obstacles[0].vertices: a polygon needs at least 3 vertices, got 2"


def test_non_utf8_file(capsys, write):
    p = write("binary.yaml", b"\xff\xfe garbage")
    line = assert_usage_error(*run(capsys, "plan", p))
    assert str(p) in line and "cannot read" in line


@pytest.mark.parametrize(
    "args, needles",
    [
        (["plan", "paper-fig3", "--planner", "papr"], ["unknown planner `papr`", "did you mean `paper`?"]),
        (["plan", "paper-fig3", "--planner", "foo"], ["unknown planner `foo`", "expected one of traditional"]),
        (["plot", "paper-fig3", "--compare", "traditional,papr", "-o", "{tmp}/x.png"], ["did you mean `paper`?"]),
        (["plan", "{tmp}/nosuch.yaml"], ["nosuch.yaml: no such file"]),
        (["plan", "nosuchname"], ["nosuchname: no such file or bundled scenario", "u-trap"]),
        (["plan", "paper-fg3"], ["did you mean `paper-fig3`?"]),
        (["validate", "{tmp}/missing.json"], ["missing.json: no such file"]),
        (["plan", "paper-fig3", "--set", "planner.repulsive.gain"], ["--set planner.repulsive.gain", "key.path=value"]),
        (["plan", "paper-fig3", "--set", "planner.repulsive.gain=abc"], ["--set planner.repulsive.gain", "abc"]),
        (["plan", "paper-fig3", "--set", "planner.repulsive.gain=-1"], ["--set planner.repulsive.gain", "must be > 0"]),
        (["plan", "paper-fig3", "--set", "planner.stepp=2"], ["unknown key `stepp`", "did you mean `step`?"]),
        (["plan", "paper-fig3", "--set", "robot.start.x=1"], ["`robot.start` is not a section"]),
        (["plan", "paper-fig3", "--set", "robot.goal=[1000, 1]"], ["robot.goal", "outside the workspace"]),
        (["plan", "paper-fig3", "--set", "planner.step=.nan"], ["planner.step", "finite"]),
        (["plan", "paper-fig3", "--set", "planner.max_steps=1.5"], ["planner.max_steps"]),
        ([], ["required"]),
        (["frobnicate"], ["invalid choice"]),
        (["plan"], ["required", "FILE|NAME"]),
        (["plan", "paper-fig3", "--bogus"], ["unrecognized arguments: --bogus"]),
        (["plan", "paper-fig3", "-o", "{tmp}/out.txt"], ["-o", "out.txt", ".json or .csv"]),
        (["plot", "paper-fig3", "--size", "10x10", "-o", "{tmp}/x.png"], ["--size", "between 16 and 20000"]),
        (["plot", "paper-fig3", "--size", "abc", "-o", "{tmp}/x.png"], ["--size must look like 1000x800"]),
        (["plot", "paper-fig3"], ["required", "-o"]),
        (["demo", "-o", "{tmp}/d", "--planners", ","], ["comma-separated"]),
    ],
)
def test_bad_usage_is_one_line_exit_2(capsys, tmp_path, args, needles):
    args = [a.replace("{tmp}", str(tmp_path)) for a in args]
    line = assert_usage_error(*run(capsys, *args))
    for n in needles:
        assert n in line, (n, line)
    # nothing was written
    assert list(tmp_path.iterdir()) == []


@pytest.mark.parametrize(
    "make_args",
    [
        lambda bad, good, out: ["plan", bad, "-o", out],
        lambda bad, good, out: ["plan", good, "--planner", "papr", "-o", out],
        lambda bad, good, out: ["plan", good, "--set", "planner.step=-1", "-o", out],
        lambda bad, good, out: ["plan", good, "--set", "nonsense", "--json", "-o", out],
        lambda bad, good, out: ["plan", str(Path(out).parent / "missing.yaml"), "-o", out],
    ],
    ids=["bad-file", "bad-planner", "bad-set-value", "bad-set", "missing-file"],
)
@pytest.mark.parametrize("suffix", [".json", ".csv"])
def test_failed_plan_leaves_output_untouched(capsys, tmp_path, write, make_args, suffix):
    bad = write("bad.yaml", "version: 1\nworkspace: {bounds: [[0, 0], [100, 60]]}\nrobot: {start: [10, 30], goal: [90, 30], radus: 1}\n")
    good = write("good.yaml", GOOD_YAML)
    out = tmp_path / f"result{suffix}"
    out.write_text("SENTINEL - must survive\n")
    before = _listing(tmp_path)
    assert_usage_error(*run(capsys, *make_args(str(bad), str(good), str(out))))
    assert _listing(tmp_path) == before


def test_bad_output_suffix_leaves_sentinel(capsys, tmp_path):
    out = tmp_path / "result.txt"
    out.write_text("SENTINEL\n")
    line = assert_usage_error(*run(capsys, "plan", "paper-fig3", "-o", out))
    assert "result.txt" in line
    assert out.read_text() == "SENTINEL\n"
    assert [p.name for p in tmp_path.iterdir()] == ["result.txt"]


def test_output_onto_a_directory_fails_cleanly(capsys, tmp_path):
    target = tmp_path / "taken.csv"
    target.mkdir()
    assert_usage_error(*run(capsys, "plan", "gnron", "-p", "paper", "-o", target))
    assert target.is_dir() and list(target.iterdir()) == []
    assert [p.name for p in tmp_path.iterdir()] == ["taken.csv"]  # the temporary file is gone


def test_output_error_names_the_target(capsys, tmp_path):
    target = tmp_path / "taken.csv"
    target.mkdir()
    line = assert_usage_error(*run(capsys, "plan", "gnron", "-p", "paper", "-o", target))
    assert str(target) + ":" in line or line.endswith(str(target)), line
    assert "/." + "taken" not in line, line


def test_output_below_a_file_fails_cleanly(capsys, tmp_path):
    blocker = tmp_path / "file"
    blocker.write_text("x")
    assert_usage_error(*run(capsys, "plan", "gnron", "-o", blocker / "out.json"))
    assert blocker.read_text() == "x"


@pytest.mark.parametrize(
    "text, path",
    [
        ("version: 1\nworkspace: {bounds: [[0, 0], [100, 60]]}\nrobot: {start: [10, 30], goal: [90, 30]}\n"
         "obstacles:\n  - {shape: hexagon, center: [50, 30]}\n", "obstacles[0].shape"),
        ("version: 1\nworkspace: {bounds: [[0, 0], [100, 60]]}\nrobot: {start: [10, 30], goal: [90, \"abc\"]}\n",
         "robot.goal[1]"),
        ("version: 1\nworkspace: {bounds: [[0, 0], 7]}\nrobot: {start: [10, 30], goal: [90, 30]}\n",
         "workspace.bounds[1]"),
    ],
    ids=["shape", "goal", "bounds"],
)
def test_error_paths_do_not_leak_internal_wrappers(capsys, write, text, path):
    p = write("scene.yaml", text)
    line = assert_usage_error(*run(capsys, "validate", p))
    assert ".value" not in line, line
    assert f" {path}: " in line, line


def test_symmetric_bow_tie_is_reported_as_self_intersecting(capsys, write):
    p = write("bowtie.yaml", """
        version: 1
        workspace: {bounds: [[0, 0], [100, 60]]}
        robot: {start: [10, 30], goal: [90, 30]}
        obstacles:
          - {shape: polygon, vertices: [[40, 10], [60, 20], [60, 10], [40, 20]]}
    """)
    line = assert_usage_error(*run(capsys, "validate", p))
    assert "obstacles[0].vertices" in line
    assert "self-intersecting" in line, line


def test_duplicate_key_message(capsys, write):
    p = write("dup.yaml", """
        version: 1
        workspace: {bounds: [[0, 0], [100, 60]]}
        robot: {start: [10, 30], goal: [90, 30]}
        robot: {start: [10, 30], goal: [90, 30]}
    """)
    line = assert_usage_error(*run(capsys, "validate", p))
    assert f"{p}:4:" in line and "robot" in line
    assert "?:" not in line and "DuplicateKeyPolicy" not in line, line


def test_output_file_permissions_follow_umask(capsys, tmp_path):
    old = os.umask(0o022)
    try:
        fresh = tmp_path / "fresh.csv"
        assert run(capsys, "plan", "gnron", "-p", "paper", "-o", fresh)[0] == 0
        existing = tmp_path / "existing.json"
        existing.write_text("{}")
        existing.chmod(0o644)
        assert run(capsys, "plan", "gnron", "-p", "paper", "-o", existing)[0] == 0
    finally:
        os.umask(old)
    assert stat.S_IMODE(fresh.stat().st_mode) == 0o644
    assert stat.S_IMODE(existing.stat().st_mode) == 0o644


# --------------------------------------------------------------------------------------------
# the real console script
# --------------------------------------------------------------------------------------------
def _script(console_script, *args, preexec_fn=None, timeout=60):
    return subprocess.run([str(console_script), *map(str, args)], capture_output=True, text=True,
                          timeout=timeout, preexec_fn=preexec_fn)


def test_console_script_plan_json(console_script):
    p = _script(console_script, "plan", "paper-fig3", "--planner", "paper", "--json")
    assert p.returncode == 0, p.stderr
    assert p.stderr == ""
    assert len(p.stdout.splitlines()) == 1
    d = json.loads(p.stdout)
    assert REQUIRED_KEYS <= set(d)
    assert d["status"] == "reached" and d["reached"] is True and len(d["escapes"]) >= 1
    q = _script(console_script, "plan", "paper-fig3", "--planner", "traditional", "--json")
    assert q.returncode == 1 and json.loads(q.stdout)["status"] == "local_minimum"


def test_console_script_bad_input_has_no_traceback(console_script, write):
    p = write("bad.yaml", "version: 1\nworkspace: {bounds: [[0, 0], [100, 60]]}\nrobot: {start: [10, 30], goal: [90, 30], radus: 1}\n")
    for args in (["plan", p], ["plan", "paper-fig3", "--set", "planner.repulsive.gain=-1e5"], ["plan", p.with_name("nope.yaml")]):
        r = _script(console_script, *args)
        assert r.returncode == 2
        assert r.stdout == ""
        assert len(r.stderr.splitlines()) == 1 and r.stderr.startswith("apfplan: error: ")
        assert "Traceback" not in r.stderr


def test_python_dash_m(tmp_path):
    r = subprocess.run([sys.executable, "-m", "apfplan", "validate", "gnron"], capture_output=True, text=True, timeout=60)
    assert r.returncode == 0 and r.stdout.startswith("ok: gnron: 1 obstacles")


def _limit_memory():  # pragma: no cover - runs in the child
    resource.setrlimit(resource.RLIMIT_AS, (8 << 30, 8 << 30))


def test_huge_stall_window_is_an_error_not_a_crash(console_script):
    r = _script(console_script, "plan", "gnron", "--set", "planner.stall.window=1000000000000",
                preexec_fn=_limit_memory)
    assert r.returncode == 2, (r.returncode, r.stderr[-500:])
    assert len(r.stderr.splitlines()) == 1 and r.stderr.startswith("apfplan: error: ")


@pytest.mark.parametrize("name", ["lab [/b] room", "[red]warehouse"])
def test_plan_prints_names_with_brackets_verbatim(capsys, write, name):
    p = write("brackets.yaml", f"""
        version: 1
        name: "{name}"
        workspace: {{bounds: [[0, 0], [100, 60]]}}
        robot: {{start: [10, 30], goal: [90, 30]}}
    """)
    rc, out, err = run(capsys, "plan", p)
    assert rc == 0, err
    assert f"{name} with paper: reached" in out


@pytest.mark.parametrize("planner", ["traditional", "paper"])
def test_repro_file_reruns_the_exact_plan(capsys, tmp_path, planner):
    repro = tmp_path / "repro.yaml"
    rc, out, _ = run(capsys, "plan", "paper-fig3", "--planner", planner, "--json", "--repro", repro)
    first = json.loads(out)
    text = repro.read_text()
    assert text.startswith("# reproduction:") and "max_steps" in text and "influence" in text
    # the file names every parameter, so it reruns without the preset's defaults
    rc2, out2, _ = run(capsys, "plan", repro, "--json")
    second = json.loads(out2)
    assert rc2 == rc
    for k in ("status", "steps", "path_length", "min_clearance", "escapes"):
        assert first[k] == second[k], k


def test_playground_serves_the_page_on_localhost_and_refuses_a_bad_port(capsys):
    import time
    import urllib.request

    rc, _, err = run(capsys, "playground", "--port", "99999")
    assert rc == 2 and err.count("\n") == 1 and "65535" in err
    web = Path(__file__).resolve().parents[1] / "web"
    if not (web / "apfplan.wasm").exists():
        pytest.skip("the wasm core is not built (make wasm)")
    p = subprocess.Popen([sys.executable, "-m", "apfplan", "playground", "--port", "0"], stdout=subprocess.PIPE, text=True)
    try:
        line = p.stdout.readline() if p.stdout else ""
        url = line.split()[2]
        assert url.startswith("http://127.0.0.1:")
        deadline = time.time() + 10
        while True:
            try:
                with urllib.request.urlopen(url, timeout=2) as r:
                    assert r.status == 200 and b"<canvas" in r.read()
                break
            except OSError:
                if time.time() > deadline:
                    raise
                time.sleep(0.2)
    finally:
        p.terminate()
        p.wait(timeout=10)
