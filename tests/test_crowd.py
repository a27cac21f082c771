"""Recorded crowds: the ETH/UCY importer (exact round trip, both layouts, windows, bad files),
trajectories drawn and animated (absent pedestrians not drawn), crowd metrics on results and
in bench rows."""

from __future__ import annotations

import json
import math
import random

import numpy as np
import pytest

import apfplan
from apfplan import _core
from apfplan.bench import resolve_sets, sweep
from apfplan.bench.store import COLUMNS, FLOAT_COLUMNS
from apfplan.cli import main
from apfplan.crowd import crowd_yaml, read_eth

CROWD_COLUMNS = ("min_separation", "intrusion_time", "intrusion_fraction", "time_to_goal", "path_irregularity")


def synthetic_rows(n: int = 6, seed: int = 7) -> list[tuple[int, int, float, float]]:
    """Pedestrians crossing a 12 × 8 m plaza in both directions, every 10th video frame,
    entering and leaving at different frames; awkward floats on purpose (17 significant
    digits, exponents, negative zero)."""
    rng = random.Random(seed)
    rows = []
    for pid in range(1, n + 1):
        first = 10 * rng.randrange(0, 30)
        frames = range(first, first + 10 * rng.randrange(3, 25), 10)
        x, y = rng.uniform(0.5, 2.0), rng.uniform(-3.0, 3.0)
        vx, vy = rng.uniform(0.8, 1.4) * (1 if pid % 2 else -1), rng.uniform(-0.2, 0.2)
        if vx < 0:
            x += 10.0
        for f in frames:
            rows.append((f, pid, x + rng.uniform(-1e-3, 1e-3) / 3, y / 7))
            x, y = x + 0.4 * vx, y + 0.4 * vy
    rows.append((900, 99, -0.0, 1.2345678901234567e-05))
    rows.sort()
    return rows


def write_eth(path, rows, columns: int = 4, sep: str = "\t") -> None:
    lines = []
    for f, pid, x, y in rows:
        if columns == 4:
            lines.append(sep.join([f"{float(f)!r}", f"{float(pid)!r}", repr(x), repr(y)]))
        else:
            lines.append(sep.join(f"{v:.7e}" if i in (0, 1) else repr(v) for i, v in enumerate([float(f), float(pid), x, 1.5, y, 0.1, 0.0, -0.1])))
    path.write_text("\n".join(lines) + "\n", encoding="utf-8")


def imported(tmp_path, rows, *args: str, columns: int = 4, sep: str = "\t"):
    src = tmp_path / "crowd.txt"
    write_eth(src, rows, columns, sep)
    out = tmp_path / "scene.yaml"
    assert main(["import", "eth", str(src), "--fps", "2.5", "-o", str(out), *args]) == 0
    return apfplan.load(out), out


def samples_of(sc) -> dict[str, list[list[float]]]:
    spec = json.loads(sc._core.to_json())
    return {o["name"]: o["motion"]["samples"] for o in spec["obstacles"]}


def expected(rows, fps: float = 2.5, t_from: float | None = None, t_to: float | None = None):
    kept = [r for r in rows if (t_from is None or r[0] / fps >= t_from) and (t_to is None or r[0] / fps <= t_to)]
    f0 = min(r[0] for r in kept)
    out: dict[str, list[list[float]]] = {}
    for f, pid, x, y in sorted(kept, key=lambda r: (r[1], r[0])):
        out.setdefault(f"ped-{pid}", []).append([f / fps - t_from if t_from is not None else (f - f0) / fps, x, y])
    return out


@pytest.mark.parametrize("columns, sep", [(4, "\t"), (4, " "), (8, "   ")])
def test_the_import_round_trips_the_samples_exactly(tmp_path, columns, sep):
    rows = synthetic_rows()
    sc, _ = imported(tmp_path, rows, columns=columns, sep=sep)
    got = samples_of(sc)
    assert got == expected(rows)
    # Bit for bit, negative zero included.
    assert math.copysign(1.0, got["ped-99"][0][1]) == -1.0
    assert got["ped-99"][0][2] == 1.2345678901234567e-05
    assert sc.moving == list(range(len(got)))
    # One disc per pedestrian, radius 0.3, centred on its first sample.
    for g in sc.obstacle_geometry():
        assert g.radius == 0.3


def test_rows_out_of_order_are_sorted_and_a_window_shifts_time(tmp_path):
    rows = synthetic_rows()
    shuffled = rows[:]
    random.Random(1).shuffle(shuffled)
    sc, _ = imported(tmp_path, shuffled, "--from", "20", "--to", "60")
    assert samples_of(sc) == expected(rows, t_from=20.0, t_to=60.0)
    assert min(s[0][0] for s in samples_of(sc).values()) >= 0.0


def test_start_goal_and_options(tmp_path):
    rows = synthetic_rows()
    sc, out = imported(tmp_path, rows, "--start", "-1,0", "--goal", "13,0.5", "--radius", "0.25", "--robot-radius", "0.2",
                       "--time-step", "0.2", "--speed", "1.5", "--name", "plaza")
    assert (tuple(sc.start), tuple(sc.goal), sc.robot_radius, sc.time_step, sc.name) == ((-1.0, 0.0), (13.0, 0.5), 0.2, 0.2, "plaza")
    assert sc.obstacle_geometry()[0].radius == 0.25
    assert sc.planner["step"] == pytest.approx(0.3)
    # The default start and goal: across the longer side, outside the data; the bounds hold both.
    sc, _ = imported(tmp_path, rows)
    (x0, y0), (x1, y1) = sc.bounds
    xs = [s[1] for ss in samples_of(sc).values() for s in ss]
    assert sc.start[0] == min(xs) - 1.0 and sc.goal[0] == max(xs) + 1.0
    assert x0 < sc.start[0] < sc.goal[0] < x1


@pytest.mark.parametrize("text, where, what", [
    ("0 1 2.0 3.0\n10 1 2.5\n", ":2:", "3 columns where the file's first row has 4"),
    ("0 1 2.0\n", ":1:", "3 columns; an ETH/UCY file has 4"),
    ("# header\n0 1 2.0 3.0\n10 1 abc 3.0\n", ":3:", "x must be a number, got 'abc'"),
    ("0 1 2.0 nan\n", ":1:", "y must be finite"),
    ("0 1 2.0 3.0\n0 1 2.0 3.5\n", ":2:", "pedestrian 1 appears twice"),
    ("\n# nothing\n", "", "no rows"),
])
def test_bad_files_are_one_line_errors_with_the_line(tmp_path, capsys, text, where, what):
    src = tmp_path / "bad.txt"
    src.write_text(text, encoding="utf-8")
    assert main(["import", "eth", str(src), "--fps", "2.5", "-o", str(tmp_path / "o.yaml")]) == 2
    err = capsys.readouterr().err.strip()
    assert err.count("\n") == 0
    assert f"{src}{where}" in err and what in err, err
    assert not (tmp_path / "o.yaml").exists()


def test_bad_options_exit_2(tmp_path, capsys):
    src = tmp_path / "c.txt"
    write_eth(src, synthetic_rows())
    for args in (["--fps", "0"], ["--fps", "2.5", "--radius", "-1"], ["--fps", "2.5", "--from", "50", "--to", "10"],
                 ["--fps", "2.5", "--from", "1e9"], ["--fps", "inf"]):
        assert main(["import", "eth", str(src), *args, "-o", str(tmp_path / "o.yaml")]) == 2, args
        assert capsys.readouterr().err.count("\n") == 1
    # The output may not replace the input.
    assert main(["import", "eth", str(src), "--fps", "2.5", "-o", str(src)]) == 2


def test_crowd_metrics_on_an_imported_crowd(tmp_path):
    sc, _ = imported(tmp_path, synthetic_rows(12))
    r = apfplan.plan(sc, planner="paper")
    m = r.crowd_metrics()
    assert m is not None and m.agents == 13
    assert m.personal_space == apfplan.DEFAULT_PERSONAL_SPACE == 0.5
    # The clearance counts every obstacle (here only agents) and, on a collision, the swept contact.
    assert m.min_separation is not None and m.min_separation >= r.min_clearance - 1e-12
    assert 0 <= m.intrusion_fraction <= 1 and m.intrusion_time == pytest.approx(m.intrusion_steps * sc.time_step)
    assert (m.time_to_goal is not None) == r.reached
    if r.reached:
        assert m.time_to_goal == pytest.approx(r.steps * sc.time_step)
    wide = r.crowd_metrics(personal_space=3.0)
    assert wide is not None and wide.intrusion_steps >= m.intrusion_steps
    json.dumps(r.to_dict(), allow_nan=False)
    assert r.to_dict()["crowd"]["agents"] == 13
    with pytest.raises(ValueError):
        r.crowd_metrics(personal_space=-1.0)
    with pytest.raises(TypeError):
        r.crowd_metrics(personal_space="big")  # type: ignore[arg-type]
    # The binding's default is the documented one.
    assert _core.crowd_metrics(sc._core, r._c) == _core.crowd_metrics(sc._core, r._c, 0.5)


def test_no_agents_no_crowd_metrics():
    r = apfplan.plan("paper-fig3")
    assert r.crowd_metrics() is None
    assert r.to_dict()["crowd"] is None


def test_min_separation_matches_the_path_in_python(tmp_path):
    sc, _ = imported(tmp_path, synthetic_rows(8))
    r = apfplan.plan(sc, planner="paper")
    m = r.crowd_metrics()
    assert m is not None
    best = math.inf
    inside = 0
    for k, p in enumerate(r.path):
        t = k * r.time_step
        present = sc.present_at(t)
        d = min((math.dist(p, g.center) - g.radius - sc.robot_radius for g, here in zip(sc.obstacles_at(t), present) if here), default=math.inf)
        best = min(best, d)
        inside += d < 0.5
    assert m.min_separation == pytest.approx(best, abs=1e-9)
    assert m.intrusion_steps == inside


def test_bench_rows_carry_the_crowd_metrics(tmp_path):
    sc, out = imported(tmp_path, synthetic_rows(8))
    assert all(c in COLUMNS for c in CROWD_COLUMNS) and all(c in FLOAT_COLUMNS for c in CROWD_COLUMNS)
    items = resolve_sets([str(out), "paper-fig3"])
    rows = sweep(items, ["paper", "astar"], tmp_path / "rows.csv").rows
    apf = [r for r in rows if r["planner"] == "paper" and r["scenario"] != "paper-fig3"]
    assert len(apf) == 1
    m = apfplan.plan(sc, planner="paper").crowd_metrics()
    assert m is not None
    assert apf[0]["min_separation"] == pytest.approx(m.min_separation)
    assert apf[0]["path_irregularity"] == pytest.approx(m.path_irregularity)
    static = [r for r in rows if r["scenario"] == "paper-fig3"]
    assert static and all(r[c] in ("", None) or (isinstance(r[c], float) and math.isnan(r[c])) for r in static for c in CROWD_COLUMNS)
    text = (tmp_path / "rows.csv").read_text()
    assert "nan" not in text.lower() and "inf" not in text.lower()


def test_absent_pedestrians_are_not_drawn(tmp_path):
    pytest.importorskip("matplotlib")
    from apfplan.plotting import obstacle_patches, reference_track, update_patches

    rows = [(0, 1, 1.0, 1.0), (10, 1, 2.0, 1.0), (20, 2, 3.0, 2.0), (30, 2, 4.0, 2.0)]
    sc, _ = imported(tmp_path, rows)
    assert sc.present_at(0.0) == [True, False]
    patches = obstacle_patches(sc, 0.0)
    assert [p.get_visible() for p in patches] == [True, False]
    update_patches(patches, sc, 8.5)
    assert [p.get_visible() for p in patches] == [False, True]
    tr = reference_track(sc, 1, np.array([0.0, 8.0, 10.0, 12.0, 13.0]))
    assert np.isnan(tr[0]).all() and np.isnan(tr[4]).all()
    assert tr[1].tolist() == [3.0, 2.0] and tr[3].tolist() == [4.0, 2.0]
    assert tr[2] == pytest.approx([3.5, 2.0])


def test_a_crowd_plots_and_animates(tmp_path):
    pytest.importorskip("matplotlib")
    pytest.importorskip("PIL")
    from apfplan.animation import animate

    sc, out = imported(tmp_path, synthetic_rows(8))
    r = apfplan.plan(sc, planner="paper")
    assert main(["plot", str(out), "-o", str(tmp_path / "c.png")]) in (0, 1)
    assert (tmp_path / "c.png").stat().st_size > 0
    frames = animate(sc, [r], tmp_path / "c.gif", fps=4, max_seconds=2.0, size_px=(200, 160))
    assert frames > 1 and (tmp_path / "c.gif").stat().st_size > 0


def test_crowd_yaml_rejects_bad_parameters(tmp_path):
    src = tmp_path / "c.txt"
    write_eth(src, synthetic_rows())
    crowd = read_eth(src, 2.5)
    for kw in ({"radius": 0.0}, {"margin": math.nan}, {"time_step": -1.0}, {"robot_radius": -0.1}):
        with pytest.raises(apfplan.ScenarioError):
            crowd_yaml(crowd, **kw)
    with pytest.raises(apfplan.ScenarioError, match="fps"):
        read_eth(src, 0.0)


def test_the_bundled_crowd_is_the_synthetic_crowd_imported():
    from importlib import resources

    from apfplan.crowd import parse_eth, synthetic_eth

    bundled = (resources.files("apfplan") / "scenarios" / "crowd.yaml").read_text(encoding="utf-8")
    assert bundled == crowd_yaml(parse_eth(synthetic_eth(), "synthetic-crowd.txt", 2.5), name="crowd")
    sc = apfplan.load("crowd")
    assert len(sc.moving) == 24
    r = apfplan.plan(sc, planner="paper")
    m = r.crowd_metrics()
    assert r.reached and m is not None and m.min_separation is not None and m.min_separation > 0


def test_bench_personal_space_sets_the_crowd_columns(tmp_path, capsys):
    import csv

    m = {ps: apfplan.plan("crowd", planner="paper").crowd_metrics(ps) for ps in (0.5, 2.0)}
    assert m[0.5] is not None and m[2.0] is not None and m[2.0].intrusion_fraction > m[0.5].intrusion_fraction
    for ps, args in ((0.5, []), (2.0, ["--personal-space", "2"])):
        out = tmp_path / f"rows-{ps}.csv"
        assert main(["bench", "crowd", "-p", "paper", "-o", str(out), *args]) == 0
        (row,) = list(csv.DictReader(out.open()))
        assert float(row["intrusion_fraction"]) == pytest.approx(m[ps].intrusion_fraction)
        assert float(row["intrusion_time"]) == pytest.approx(m[ps].intrusion_time)
    capsys.readouterr()
    for bad in ("-0.5", "inf", "x"):
        assert main(["bench", "crowd", "-p", "paper", "--personal-space", bad]) == 2
        err = capsys.readouterr().err
        assert err.count("\n") == 1 and "--personal-space" in err
