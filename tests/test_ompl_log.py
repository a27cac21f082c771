"""`apfplan bench --ompl-log DIR`: OMPL benchmark logs that OMPL's own
ompl_benchmark_statistics.py turns into the SQLite database Planner Arena opens."""

from __future__ import annotations

import csv
import math
import sqlite3

import numpy as np
import pytest

from apfplan.bench import ompl_log
from conftest import assert_usage_error, run


def _rows(path):
    with open(path, newline="", encoding="utf-8") as f:
        return list(csv.DictReader(f))


def test_bench_writes_one_ompl_log_per_scenario_that_ompls_statistics_script_reads(capsys, tmp_path):
    stats = pytest.importorskip("ompl._benchmark_statistics", reason="the `ompl` extra ships ompl_benchmark_statistics.py")
    logs = tmp_path / "logs"
    rc, out, err = run(capsys, "bench", "u-trap", "--count", "2", "--seed", "5", "-p", "traditional,paper+boundary,astar",
                       "-o", tmp_path / "r.csv", "--ompl-log", logs)
    assert rc == 0, err
    assert "2 OMPL benchmark logs" in out
    files = sorted(logs.glob("*.log"))
    assert [f.name for f in files] == ["u-trap-5-0000.log", "u-trap-5-0001.log"]
    db = tmp_path / "b.db"
    stats.readBenchmarkLog(str(db), [str(f) for f in files], False)
    capsys.readouterr()
    con = sqlite3.connect(db)
    assert [r[0] for r in con.execute("SELECT name FROM experiments ORDER BY id")] == ["u-trap-5-0000", "u-trap-5-0001"]
    assert {r[0] for r in con.execute("SELECT name FROM plannerConfigs")} == {"traditional", "paper+boundary", "astar"}
    enum = [r[0] for r in con.execute("SELECT description FROM enums WHERE name='status' ORDER BY value")]
    assert enum[:5] == ["reached", "collision", "local_minimum", "unreachable", "max_steps"] and "failed" in enum
    got = {
        (e, p): (solved, status, length, clearance, steps)
        for e, p, solved, status, length, clearance, steps in con.execute(
            "SELECT experiments.name, plannerConfigs.name, solved, status, solution_length, solution_clearance, steps "
            "FROM runs JOIN experiments ON runs.experimentid = experiments.id JOIN plannerConfigs ON runs.plannerid = plannerConfigs.id")
    }
    rows = _rows(tmp_path / "r.csv")
    assert len(got) == len(rows) == 6
    for r in rows:
        solved, status, length, clearance, steps = got[(r["scenario"], r["planner"])]
        assert bool(solved) == (r["reached"] == "True")
        assert enum[status] == r["status"]
        assert length == pytest.approx(float(r["path_length"]), rel=1e-15)
        assert clearance == pytest.approx(float(r["min_clearance"]), rel=1e-15)
        assert steps == int(r["steps"])
    # The traditional field stalls in a U: not solved, and its status says why.
    trad = [v for (_, p), v in got.items() if p == "traditional"]
    assert all(not s and enum[st] == "local_minimum" for s, st, *_ in trad)


def test_ompl_log_refuses_to_overwrite_an_existing_log(capsys, tmp_path):
    logs = tmp_path / "logs"
    logs.mkdir()
    (logs / "u-trap-5-0000.log").write_text("mine\n")
    rc, out, err = run(capsys, "bench", "u-trap", "--count", "1", "--seed", "5", "-p", "paper", "--ompl-log", logs)
    line = assert_usage_error(rc, out, err)
    assert "u-trap-5-0000.log exists" in line
    assert (logs / "u-trap-5-0000.log").read_text() == "mine\n"


def test_log_names_are_safe_and_distinct():
    names = ompl_log.log_names(["a b", "a_b", "../x", "", "A_B"])
    assert names == {"a b": "a_b.log", "a_b": "a_b-2.log", "../x": "x.log", "": "scenario.log", "A_B": "A_B-3.log"}


def test_missing_and_non_finite_values_are_written_empty():
    row = {"scenario": "s", "planner": "astar", "status": "failed", "reached": False, "compute_time_s": 0.5,
           "path_length": "", "min_clearance": float("nan"), "smoothness": float("inf"), "length_ratio": None,
           "steps": 0, "escapes": ""}
    text = ompl_log.log_text("s", [row])
    run_line = text.splitlines()[-2]
    assert run_line == "0.5; 0; 5; ; ; ; ; 0; ; "
    assert "nan" not in text and "inf" not in text


def test_smoothness_is_ompls_sum_of_squared_discrete_curvature():
    # A right angle between two unit segments: k = 2·(π/2)/2, s = k².
    assert ompl_log.smoothness([[0, 0], [1, 0], [1, 1]]) == pytest.approx((math.pi / 2) ** 2, rel=1e-12)
    # Straight lines, fewer than three points and repeated points contribute nothing.
    assert ompl_log.smoothness(np.c_[np.linspace(0, 5, 11), np.zeros(11)]) == 0.0
    assert ompl_log.smoothness([[0, 0], [1, 1]]) == 0.0
    assert ompl_log.smoothness([[0, 0], [1, 0], [1, 0], [2, 0]]) == 0.0
    # Halving the segments doubles k at the same angle: s quadruples.
    assert ompl_log.smoothness([[0, 0], [0.5, 0], [0.5, 0.5]]) == pytest.approx(4 * (math.pi / 2) ** 2, rel=1e-12)
