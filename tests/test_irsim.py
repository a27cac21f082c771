"""apfplan driving a robot in IR-SIM (apfplan.sim.irsim, the `sim` extra), headless: the
scenario it derives from the world, episodes that arrive with IR-SIM's own collision and
arrival flags, the commands within the robot's limits, and bad world files."""

from __future__ import annotations

import math
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

irsim_mod = pytest.importorskip("irsim", reason="IR-SIM is not installed (pip install 'apfplan[sim]'; the test extra has it)")

from apfplan.sim import WORLDS, world_path  # noqa: E402
from apfplan.sim.irsim import IrsimAdapter, IrsimError, jitter_world, load_world, run_episodes, summarize  # noqa: E402

SIMPLE = WORLDS / "simple.yaml"
CROSSING = WORLDS / "crossing.yaml"


@pytest.fixture(scope="module")
def episodes() -> dict[str, object]:
    """One episode per sensing mode in the simple world (shared: IR-SIM episodes take a while)."""
    out: dict[str, object] = {}
    for sense in ("obstacles", "lidar"):
        a = IrsimAdapter(SIMPLE, sense=sense)
        out[sense] = (a, a.run_episode(max_steps=400))
    return out


def test_bundled_worlds() -> None:
    assert world_path("crossing") == CROSSING
    assert world_path(str(SIMPLE)) == SIMPLE
    with pytest.raises(FileNotFoundError, match="nowhere.*bundled: crossing, simple"):
        world_path("nowhere")


def test_scenario_matches_the_world() -> None:
    a = IrsimAdapter(CROSSING)
    sc, r = a.scenario, a.robot
    assert sc.bounds.tolist() == [[0.0, 0.0], [12.0, 10.0]]
    assert sc.start.tolist() == [1.0, 5.0] and sc.goal.tolist() == [11.0, 5.0]
    assert sc.robot_radius == pytest.approx(0.2)
    assert sc.time_step == pytest.approx(0.1) == a.step_time
    robot = sc.to_dict()["robot"]
    assert robot["kinematics"] == "diff-drive"
    assert robot["max_speed"] == pytest.approx(1.0)
    assert robot["max_yaw_rate"] == pytest.approx(math.degrees(1.5))
    assert robot["max_accel"] == pytest.approx(1.0)
    assert robot["max_yaw_accel"] == pytest.approx(math.degrees(4.0))
    # The controller sees the same limits (rad/s).
    assert a.controller.kinematics == "diff-drive"
    assert a.controller.limits == pytest.approx((1.0, 1.5, 1.0, 4.0))
    assert a.controller.period == pytest.approx(0.1)
    # The step is max_speed per period; arrival is IR-SIM's to flag first.
    assert sc.planner["step"] == pytest.approx(0.1)
    assert sc.planner["goal_tolerance"] == pytest.approx(0.5 * r.goal_threshold)
    assert sc.obstacles == []  # known="bounds": everything is sensed
    a.close()


def test_known_world_has_the_static_polygons() -> None:
    a = IrsimAdapter(CROSSING, known="world")
    geo = a.scenario.obstacle_geometry()
    assert len(geo) == 3  # the three static polygons; the ten agents are sensed
    first = np.asarray(geo[0][1])
    assert np.allclose(np.sort(first[:, 0]), [2.6, 2.6, 3.4, 3.4]) and np.allclose(np.sort(first[:, 1]), [5.5, 5.5, 6.5, 6.5])
    sensed = a.sensed()
    assert sensed["circles"].shape == (10, 5) and sensed["polygons"] == []
    a.close()


def test_sensed_obstacles_and_scan() -> None:
    a = IrsimAdapter(SIMPLE)
    s = a.sensed()
    assert s["circles"].shape == (2, 5)
    assert np.allclose(s["circles"][:, :3], [[4.5, 1.0, 0.2], [5.5, 5.0, 0.2]])
    assert len(s["polygons"]) == 2 and s["polygons"][0][0].shape == (4, 2)
    a.close()
    b = IrsimAdapter(SIMPLE, sense="lidar")
    scan = b.scan()
    assert scan.ranges.shape == (180,) and scan.range_max == 4.0
    # The beam toward the box at x 2.5..3.1, y 3.5..4.1 meets its left side x = 2.5 (the robot
    # at (1, 3), heading 0, the lidar at the centre).
    angles = scan.angle_min + scan.angle_increment * np.arange(180)
    k = int(np.argmin(np.abs(angles - math.atan2(0.8, 1.8))))
    assert 3.5 <= 3.0 + 1.5 * math.tan(angles[k]) <= 4.1
    assert scan.ranges[k] == pytest.approx(1.5 / math.cos(angles[k]), abs=0.02)
    assert scan.ranges[int(np.argmin(np.abs(angles)))] == pytest.approx(4.0)  # nothing straight ahead within range
    b.close()


@pytest.mark.parametrize("sense", ["obstacles", "lidar"])
def test_arrives_without_collision(episodes: dict[str, object], sense: str) -> None:
    a, r = episodes[sense]  # type: ignore[misc]
    assert r.arrived and not r.collided, (r.steps, r.statuses[-5:])
    assert a.robot.arrive and not a.robot.collision  # IR-SIM's own flags
    assert np.linalg.norm(r.path[-1, :2] - [7.0, 3.0]) <= a.robot.goal_threshold + 1e-9
    assert 0.0 < r.min_separation < 1.0 and math.isfinite(r.time)
    assert r.path.shape == (r.steps + 1, 3) and np.all(np.isfinite(r.path))
    assert r.time == pytest.approx(r.steps * 0.1)
    # A straight 6 m at 1 m/s takes 6 s; the detours cost time but not that much.
    assert 6.0 <= r.time <= 30.0


@pytest.mark.parametrize("sense", ["obstacles", "lidar"])
def test_commands_respect_the_limits(episodes: dict[str, object], sense: str) -> None:
    a, r = episodes[sense]  # type: ignore[misc]
    c = r.commands
    assert c.shape == (r.steps, 2) and np.all(np.isfinite(c))
    assert np.all(c[:, 0] >= 0.0) and np.all(c[:, 0] <= 1.0 + 1e-12)
    assert np.all(np.abs(c[:, 1]) <= 1.5 + 1e-12)
    dt = 0.1
    prev = np.vstack([[0.0, 0.0], c[:-1]])
    assert np.all(np.abs(np.diff(np.vstack([[0.0, 0.0], c]), axis=0)[:, 0]) <= 1.0 * dt + 1e-9)
    assert np.all(np.abs(c[:, 1] - prev[:, 1]) <= 4.0 * dt + 1e-9)
    assert c[:, 0].max() > 0.9  # it does drive at speed


def test_episodes_are_seeded_and_jittered() -> None:
    spec, _, _ = load_world(SIMPLE)
    w1, w2 = jitter_world(spec, 3), jitter_world(spec, 3)
    assert w1 == w2 and jitter_world(spec, 4) != w1
    assert w1["robot"][0]["state"][0] == 1.0 and abs(w1["robot"][0]["state"][1] - 3.0) <= 0.5
    assert w1["obstacle"][1] == spec["obstacle"][1]  # static shapes stay
    a = run_episodes(SIMPLE, 2, seed=7, driver="dash", max_steps=200)
    b = run_episodes(SIMPLE, 2, seed=7, driver="dash", max_steps=200)
    assert [r.steps for r in a] == [r.steps for r in b]
    assert np.array_equal(a[0].path, b[0].path)
    s = summarize(a)
    assert s["episodes"] == 2 and 0.0 <= s["arrived_pct"] <= 100.0
    assert all(math.isfinite(v) for v in s.values())
    assert summarize([])["episodes"] == 0


def test_bad_worlds(tmp_path: Path) -> None:
    def bad(text: str) -> str:
        p = tmp_path / "w.yaml"
        p.write_text(text)
        with pytest.raises(IrsimError) as e:
            IrsimAdapter(p)
        msg = str(e.value)
        assert "\n" not in msg and str(p) in msg
        return msg

    assert "no such IR-SIM world file" in str(pytest.raises(IrsimError, IrsimAdapter, tmp_path / "none.yaml").value)
    assert "not valid YAML" in bad("world: [1, 2\nrobot: x\n")
    assert "must be a mapping" in bad("- 1\n- 2\n")
    assert "robot: missing" in bad("world: {width: 5, height: 5}\n")
    base = SIMPLE.read_text()
    assert "robot[0].kinematics: the adapter drives a `diff` robot, got 'omni'" in bad(base.replace("{name: 'diff'}", "{name: 'omni'}"))
    assert "robot[0].goal: missing" in bad(base.replace("    goal: [7, 3, 0]\n", ""))
    assert "robot[0].vel_max" in bad(base.replace("vel_max: [1.0, 1.5]", "vel_max: [0.0, 1.5]"))
    assert "robot[0].shape" in bad(base.replace("shape: {name: 'circle', radius: 0.2}\n    state: [1, 3, 0]",
                                                 "shape: {name: 'rectangle', length: 0.4, width: 0.3}\n    state: [1, 3, 0]"))
    assert "sense: must be one of obstacles, lidar" in str(pytest.raises(IrsimError, IrsimAdapter, SIMPLE, sense="sonar").value)
    assert "no robot 3" in str(pytest.raises(IrsimError, IrsimAdapter, SIMPLE, robot_id=3).value)
    nolidar = base.split("    sensors:")[0] + "\nobstacle:" + base.split("\nobstacle:")[1]
    assert "needs a `lidar2d` sensor" in str(pytest.raises(IrsimError, IrsimAdapter, load_world_text(tmp_path, nolidar), sense="lidar").value)


def load_world_text(tmp_path: Path, text: str) -> Path:
    p = tmp_path / "other.yaml"
    p.write_text(text)
    return p


def test_example_runs_headless() -> None:
    ex = Path(__file__).resolve().parents[1] / "examples" / "08_irsim.py"
    out = subprocess.run([sys.executable, str(ex), "--episodes", "1", "--world", "simple", "--no-plot"], capture_output=True, text=True, timeout=300)
    assert out.returncode == 0, out.stderr[-2000:]
    assert "arrived" in out.stdout


def test_import_keeps_the_backend_and_is_quiet() -> None:
    # IR-SIM switches matplotlib's backend at import and prints the failures; the adapter undoes both.
    code = "import matplotlib; matplotlib.use('pdf'); import apfplan.sim.irsim; print(matplotlib.get_backend())"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    assert out.returncode == 0, out.stderr[-2000:]
    assert out.stdout.strip().lower() == "pdf"
