"""The online controller through Python: ``apfplan.Controller`` in a loop is ``apfplan.plan``
(one step rule), a unicycle keeps its limits every cycle and reaches the goal, a scan-only
robot escapes the U trap, ``apfplan simulate`` writes its outputs, and bad inputs are
one-line errors."""

from __future__ import annotations

import csv
import json
import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import apfplan
from apfplan.simulation import simulate
from conftest import BUNDLED, assert_usage_error, run

LOOP_PRESETS = ("traditional", "paper", "paper-lateral", "ge-cui", "improved+boundary", "improved+random-walk", "improved+virtual-obstacle")


def _loop(sc: apfplan.Scenario, planner: str | None) -> tuple[np.ndarray, str]:
    c = apfplan.Controller(sc, planner=planner, known="world")
    p = tuple(float(v) for v in sc.start)
    pts = [p]
    for k in range(200_000):
        o = c.update(p, t=k * c.period)
        if o.status != "moving":
            if o.status == "reached" and o.next != p:
                pts.append(o.next)
            return np.array(pts), o.status
        p = o.next
        pts.append(p)
    raise AssertionError("no end")


@pytest.mark.parametrize("name", BUNDLED)
@pytest.mark.parametrize("planner", LOOP_PRESETS)
def test_the_controller_in_a_loop_is_plan(name: str, planner: str) -> None:
    sc = apfplan.load(name)
    r = apfplan.plan(sc, planner=planner)
    path, status = _loop(sc, planner)
    assert np.array_equal(path, r.path), (name, planner, len(path), len(r.path))
    assert status == r.status
    assert r.headings is None


@settings(max_examples=8, deadline=None)
@given(seed=st.integers(0, 10**6), family=st.sampled_from(["random", "u-trap", "narrow-gap"]))
def test_the_controller_in_a_loop_is_plan_on_generated_scenes(seed: int, family: str) -> None:
    (sc,) = apfplan.generate(family, seed=seed, count=1) if hasattr(apfplan, "generate") else _generate(family, seed)
    r = apfplan.plan(sc, planner="paper")
    path, _ = _loop(sc, "paper")
    assert np.array_equal(path, r.path)


def _generate(family: str, seed: int, count: int = 1) -> list[apfplan.Scenario]:
    from apfplan import _core
    from apfplan.scenario import Scenario

    return [Scenario._from_core(c) for c in _core.generate(family, seed, count)]


def test_the_controller_stops_with_collision_where_the_plan_leaves_the_workspace() -> None:
    # generated lattice 1/18: `paper` is pushed across the workspace bounds (no walls) at step 57
    sc = _generate("lattice", 1, 19)[18]
    r = apfplan.plan(sc, planner="paper")
    assert (r.status, r.steps, r.collision.obstacle if r.collision else None) == ("collision", 57, "workspace")
    path, status = _loop(sc, "paper")
    assert np.array_equal(path, r.path)
    assert status == "collision"
    c = apfplan.Controller(sc, planner="paper", known="world")
    o = c.update((-1.0, float(sc.start[1])), t=0.0)
    assert (o.status, o.velocity, o.clearance) == ("collision", (0.0, 0.0), -1.0 - sc.robot_radius)


@pytest.mark.parametrize("limits", [(1.5, 90.0, 1.5, 90.0), (1.0, 30.0, 0.5, 20.0)])
def test_a_diff_drive_robot_keeps_its_limits_every_cycle_and_reaches_fig3(limits: tuple[float, float, float, float]) -> None:
    sc = apfplan.load("paper-fig3").with_settings([
        "robot.kinematics=diff-drive", f"robot.max_speed={limits[0]}", f"robot.max_yaw_rate={limits[1]}",
        f"robot.max_accel={limits[2]}", f"robot.max_yaw_accel={limits[3]}"])
    tr = simulate(sc)
    assert tr.status == "reached", tr.status
    vmax, wmax, a, alpha = limits[0], math.radians(limits[1]), limits[2], math.radians(limits[3])
    v, w, dt = np.asarray(tr.speed), np.asarray(tr.yaw_rate), tr.period
    eps = 1e-9
    assert np.all(v >= -eps) and np.all(v <= vmax + eps)
    assert np.all(np.abs(w) <= wmax + eps)
    # The command of cycle k is limited from the velocity of cycle k - 1 (zero at the start).
    assert np.all(np.abs(np.diff(np.concatenate([[0.0], v[:-1]]))) <= a * dt + eps)
    assert np.all(np.abs(np.diff(np.concatenate([[0.0], w[:-1]]))) <= alpha * dt + eps)
    assert min(tr.clearance) > 0
    # plan() with the same robot reaches too, with a heading at every path point.
    r = apfplan.plan(sc)
    assert r.reached and r.headings is not None and len(r.headings) == len(r.path)
    assert np.all(np.isfinite(r.headings))


def test_a_scan_only_robot_escapes_the_u_trap_or_says_why() -> None:
    tr = simulate("u-trap", planner="improved+boundary", sense="scan")
    assert tr.status == "reached"
    assert tr.escapes and tr.escapes[0].kind == "boundary-following"
    assert min(tr.clearance) > 0
    tr = simulate("u-trap", planner="paper", sense="scan")
    assert tr.status == "local_minimum"
    assert tr.escapes and tr.escapes[0].kind == "virtual-target"


def test_a_guided_controller_follows_its_global_path_out_of_the_u_trap() -> None:
    sc = apfplan.load("u-trap")
    pts, status = _loop(sc, "guided")
    assert status == "reached"
    assert np.allclose(pts[-1], sc.goal)
    # The unguided field walks into the U and stalls there; the guided one never enters it.
    _, unguided = _loop(sc, "paper")
    assert unguided == "local_minimum"
    inside = (pts[:, 0] > 45) & (pts[:, 0] < 59) & (np.abs(pts[:, 1] - 30) < 9)
    assert not inside.any()


def test_a_guided_controller_needs_the_world_it_plans_on() -> None:
    with pytest.raises(ValueError, match='use known="world"'):
        apfplan.Controller("u-trap", planner="guided", known="bounds")


def test_sensed_shapes_with_velocities_and_noise_are_seeded() -> None:
    a = simulate("crossing", rate=5, noise=0.05, seed=3)
    b = simulate("crossing", rate=5, noise=0.05, seed=3)
    c = simulate("crossing", rate=5, noise=0.05, seed=4)
    assert a.to_dict() == b.to_dict()
    assert a.x != c.x
    assert a.period == pytest.approx(0.2)
    assert a.status == "reached" and min(a.clearance) > 0


def test_the_controller_outputs_a_target_and_an_escape() -> None:
    c = apfplan.Controller("u-trap", planner="paper", known="world")
    sc = c.scenario
    p = tuple(float(v) for v in sc.start)
    seen = set()
    for k in range(2000):
        o = c.update(p, t=k * c.period)
        assert o.status in apfplan.CONTROL_STATUSES
        if o.escape:
            seen.add(o.escape)
            assert o.target != tuple(float(v) for v in sc.goal)
        if o.status != "moving":
            break
        p = o.next
    assert "virtual-target" in seen


def test_bad_controller_inputs_are_one_line_errors() -> None:
    c = apfplan.Controller("paper-fig3")
    with pytest.raises(ValueError, match=r"^position.x: must be finite, got NaN$"):
        c.update((math.nan, 0.0))
    with pytest.raises(ValueError, match=r"^circles: expected an N x 3 or N x 5 array"):
        c.update((30.0, 30.0), circles=np.zeros((2, 4)))
    with pytest.raises(ValueError, match=r"^circles\[0\]: radius must be >= 0"):
        c.update((30.0, 30.0), circles=np.array([[1.0, 1.0, -1.0]]))
    with pytest.raises(ValueError, match=r"^polygons\[0\]:"):
        c.update((30.0, 30.0), polygons=[(np.array([[0.0, 0.0], [1.0, 1.0], [2.0, 2.0]]), (0.0, 0.0))])
    with pytest.raises(ValueError, match=r"^scan.range_max:"):
        c.update((30.0, 30.0), scan=apfplan.Scan(np.ones(4), 0.0, 0.1, 0.0))
    with pytest.raises(ValueError, match="known"):
        apfplan.Controller("paper-fig3", known="everything")


def test_simulate_writes_csv_json_and_a_plot(tmp_path, capsys) -> None:
    out_csv, out_json, png = tmp_path / "t.csv", tmp_path / "t.json", tmp_path / "t.png"
    rc, out, err = run(capsys, "simulate", "paper-fig3", "--kinematics", "diff-drive", "-o", out_csv, "--plot", png)
    assert rc == 0, err
    rows = list(csv.DictReader(out_csv.open()))
    assert rows[0].keys() >= {"t", "x", "y", "heading", "speed", "yaw_rate", "status", "clearance"}
    assert rows[-1]["status"] == "reached"
    assert png.stat().st_size > 1000
    rc, out, err = run(capsys, "simulate", "u-trap", "--sense", "scan", "-p", "improved+boundary", "-o", out_json, "--json")
    assert rc == 0, err
    summary = json.loads(out)
    assert summary["status"] == "reached" and summary["sense"] == "scan"
    full = json.loads(out_json.read_text(), parse_constant=lambda c: (_ for _ in ()).throw(ValueError(c)))
    assert len(full["trajectory"]["x"]) == summary["steps"] + 1
    rc, out, err = run(capsys, "simulate", "u-trap", "--sense", "scan")
    assert rc == 1 and "local_minimum" in out


@pytest.mark.parametrize("args", [
    ("--rate", "0"),
    ("--rate", "nan"),
    ("--noise", "-1"),
    ("--sense", "lidar"),
    ("--kinematics", "tank"),
    ("--set", "robot.max_speed=-1", "--kinematics", "diff-drive"),
    ("--set", "robot.max_accel=1"),
    ("-o", "out.txt"),
    ("--animation", "out.avi"),
    ("--plot", "out.gif"),
    ("--personal-space", "-1"),
    ("--personal-space", "nan"),
    ("--personal-space", "wide"),
])
def test_simulate_bad_arguments_are_one_line_errors(capsys, args: tuple[str, ...]) -> None:
    line = assert_usage_error(*run(capsys, "simulate", "paper-fig3", *args))
    if "robot." in " ".join(args):
        assert "robot.max_" in line


def test_simulate_writes_a_plot_and_an_animation_as_plot_and_animate_do(tmp_path, capsys) -> None:
    from PIL import Image

    from apfplan.animation import frame_times

    png, gif = tmp_path / "s.png", tmp_path / "s.gif"
    rc, out, err = run(capsys, "simulate", "paper-fig3", "--kinematics", "diff-drive", "--plot", png, "--animation", gif)
    assert rc == 0, err
    tr = simulate("paper-fig3", kinematics="diff-drive")
    assert tr.reached and tr.planner == "paper"
    n = len(frame_times([tr], 20, 10.0))
    assert n == math.ceil(min(tr.steps * tr.period, 10.0) * 20) + 1
    with Image.open(gif) as im:
        assert im.format == "GIF" and im.n_frames == n
    with Image.open(png) as im:
        assert im.format == "PNG" and im.size == (1250, 800)
    assert f"wrote {gif} ({n} frames)" in out and f"wrote {png} (the plot)" in out
    assert sorted(p.name for p in tmp_path.iterdir()) == ["s.gif", "s.png"]  # written atomically: no temporary left


def test_a_refused_animation_writes_nothing_and_runs_nothing(tmp_path, capsys) -> None:
    gif = tmp_path / "x.gif"
    gif.write_bytes(b"old")
    line = assert_usage_error(*run(capsys, "simulate", "paper-fig3", "--animation", tmp_path / "x.avi", "--plot", tmp_path / "p.png"))
    assert "--animation" in line and ".gif or .mp4" in line
    assert sorted(p.name for p in tmp_path.iterdir()) == ["x.gif"] and gif.read_bytes() == b"old"


def _intrusions(sc: apfplan.Scenario, path: np.ndarray, dt: float, radius: float) -> int:
    """Path points with a present agent's disc closer than ``radius`` to the robot's (every
    obstacle of the crowd scene is an agent disc)."""
    inside = 0
    for k, p in enumerate(path):
        t = k * dt
        d = min((math.dist(p, g.center) - g.radius - sc.robot_radius for g, here in zip(sc.obstacles_at(t), sc.present_at(t)) if here),
                default=math.inf)
        inside += d < radius
    return inside


def test_personal_space_sets_the_simulated_crowd_metrics(capsys) -> None:
    sc = apfplan.load("crowd")
    tr = simulate(sc)
    m = tr.crowd
    assert m is not None and m.agents == 24 and m.personal_space == apfplan.DEFAULT_PERSONAL_SPACE
    assert m.intrusion_steps == _intrusions(sc, tr.path, tr.period, 0.5)
    assert m.intrusion_fraction == pytest.approx(m.intrusion_steps / len(tr.t))
    assert (m.time_to_goal is not None) == tr.reached
    wide = _intrusions(sc, tr.path, tr.period, 2.0)
    assert wide > m.intrusion_steps  # the radius matters on this run
    rc, out, err = run(capsys, "simulate", "crowd", "--json", "--personal-space", "2")
    assert rc in (0, 1), err
    crowd = json.loads(out)["crowd"]
    assert crowd["personal_space"] == 2.0 and crowd["intrusion_steps"] == wide
    assert crowd["intrusion_fraction"] == pytest.approx(wide / len(tr.t)) != m.intrusion_fraction
    rc, out, err = run(capsys, "simulate", "crowd", "--personal-space", "2")
    assert f"inside 2 personal space {wide * tr.period:.3f} s" in out
    assert simulate("paper-fig3").crowd is None
    with pytest.raises(ValueError, match="personal_space"):
        simulate(sc, personal_space=-1.0)
