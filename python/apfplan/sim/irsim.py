"""apfplan's :class:`~apfplan.Controller` driving a robot in IR-SIM (PyPI ``ir-sim``, the
``[sim]`` extra): IR-SIM moves the robot with its own kinematics and decides collisions and
arrival; apfplan only turns what the robot senses into a (v, ω) command each step.

:class:`IrsimAdapter` reads an IR-SIM world YAML, derives the apfplan scenario for the robot
(bounds from the world's size and offset, the robot's radius, start, goal, heading, and its
``vel_max``/``acce`` as ``kinematics: diff-drive`` limits; the static shapes as known obstacles
with ``known="world"``) and runs episodes, sensing either IR-SIM's obstacle list (circles and
polygons with their velocities) or its 2-D lidar. :func:`run_episodes` runs seeded episodes
(start, goal and agents jittered), for apfplan or for IR-SIM's own robot behaviours (``dash``,
``rvo``) in the same worlds; :func:`summarize` gives the comparison row.

Importing this module imports IR-SIM (and silences its logger); everything else in apfplan
works without it.
"""

from __future__ import annotations

import contextlib
import copy
import io
import math
import os
import tempfile
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from ..control import Controller, ControlOutput, Scan
from ..errors import ScenarioError
from ..scenario import Scenario

try:
    import matplotlib

    # IR-SIM switches matplotlib to TkAgg or Qt5Agg at import (printing each failure); the
    # adapter never draws, so the caller's backend is put back and the prints are dropped.
    _backend = matplotlib.get_backend()
    with contextlib.redirect_stdout(io.StringIO()):
        import irsim as _irsim
    matplotlib.use(_backend)
    from loguru import logger as _logger
except ImportError as e:  # pragma: no cover - exercised only without the extra
    raise ImportError(f"apfplan.sim.irsim needs IR-SIM: pip install 'apfplan[sim]' ({e})") from None

__all__ = ["BEHAVIORS", "DEFAULT_OVERRIDES", "EpisodeResult", "IrsimAdapter", "IrsimError", "jitter_world", "load_world", "run_episodes", "summarize"]

_logger.remove()

#: IR-SIM's own robot behaviours that :func:`run_episodes` can compare with.
BEHAVIORS = ("dash", "rvo")
_SENSES = ("obstacles", "lidar")
#: The adapter's planner overrides under the preset (IR-SIM worlds are in metres with robots
#: near 1 m/s: the presets' repulsion, scaled to the world's size for a holonomic robot that
#: turns at once, acts too late for a unicycle that has to turn; a stronger, wider repulsion
#: that also grows for approaching agents gives it the time). Yours merge over these.
DEFAULT_OVERRIDES: dict[str, Any] = {"repulsive": {"gain": 1.0, "influence": 1.5, "velocity_gain": 1.0}}
_KNOWN = ("bounds", "world", "none")


class IrsimError(ScenarioError):
    """A bad IR-SIM world file or adapter setting (one line naming the file and field)."""


@dataclass(frozen=True)
class EpisodeResult:
    """One episode: whether IR-SIM flagged the robot arrived or collided, the steps taken and
    the world time at the end, the least distance from the robot's shape to any other
    object's (IR-SIM's own geometry; ``inf`` with nothing else in the world), the robot's
    poses ``(x, y, θ)`` per step from the start (``steps + 1`` rows), and for apfplan the
    controller statuses and the commands ``(v, ω)`` it sent."""

    arrived: bool
    collided: bool
    steps: int
    time: float
    min_separation: float
    path: np.ndarray
    driver: str = "apfplan"
    statuses: tuple[str, ...] = ()
    commands: np.ndarray = field(default_factory=lambda: np.zeros((0, 2)))

    @property
    def success(self) -> bool:
        """Arrived without an IR-SIM collision."""
        return self.arrived and not self.collided


# -- the world file --------------------------------------------------------------------------


def _fail(source: str, path: str | None, message: str) -> IrsimError:
    return IrsimError(message, file=source, path=path)


def load_world(world: str | os.PathLike[str] | Mapping[str, Any]) -> tuple[dict[str, Any], str, Path | None]:
    """The world YAML as a dict, a name for messages and the file's directory (None for a
    dict); a missing or unreadable file or one that is not a mapping with a ``robot`` section
    → :class:`IrsimError` (one line)."""
    import yaml

    if isinstance(world, Mapping):
        spec, source, base = copy.deepcopy(dict(world)), "<world>", None
    else:
        p = Path(world)
        source = str(p)
        if not p.is_file():
            raise _fail(source, None, "no such IR-SIM world file")
        try:
            spec = yaml.safe_load(p.read_text())
        except yaml.YAMLError as e:
            mark = getattr(e, "problem_mark", None)
            where = f"line {mark.line + 1}: " if mark is not None else ""
            raise _fail(source, None, f"{where}not valid YAML ({getattr(e, 'problem', None) or type(e).__name__})") from None
        except (OSError, UnicodeDecodeError) as e:
            raise _fail(source, None, f"cannot read it ({e})") from None
        base = p.resolve().parent
    if not isinstance(spec, dict):
        raise _fail(source, None, "an IR-SIM world must be a mapping with `world`, `robot` and `obstacle` sections")
    robots = spec.get("robot")
    if robots is None:
        raise _fail(source, "robot", "missing: the world has no robot to drive")
    if isinstance(robots, dict):
        robots = [robots]
    if not isinstance(robots, list) or not all(isinstance(r, dict) for r in robots):
        raise _fail(source, "robot", "must be a mapping or a list of mappings")
    spec["robot"] = robots
    for key in ("world",):
        if key in spec and not isinstance(spec[key], dict):
            raise _fail(source, key, "must be a mapping")
    obstacles = spec.get("obstacle")
    if isinstance(obstacles, dict):
        spec["obstacle"] = [obstacles]
    elif obstacles is not None and not (isinstance(obstacles, list) and all(isinstance(o, dict) for o in obstacles)):
        raise _fail(source, "obstacle", "must be a mapping or a list of mappings")
    return spec, source, base


def _absolute_files(spec: dict[str, Any], base: Path | None) -> None:
    """File names in the world (``obstacle_map``) made absolute, so the world can be written
    elsewhere."""
    w = spec.get("world")
    if base is not None and isinstance(w, dict) and isinstance(w.get("obstacle_map"), str) and not os.path.isabs(w["obstacle_map"]):
        cand = base / w["obstacle_map"]
        if cand.exists():
            w["obstacle_map"] = str(cand)


def _make_env(spec: dict[str, Any], source: str, seed: int | None) -> Any:
    import yaml

    fd, tmp = tempfile.mkstemp(prefix="apfplan-irsim-", suffix=".yaml")
    try:
        with os.fdopen(fd, "w") as f:
            yaml.safe_dump(spec, f, sort_keys=False)
        try:
            return _irsim.make(tmp, display=False, disable_all_plot=True, save_ani=False, log_level="ERROR", seed=seed)
        except SystemExit as e:  # IR-SIM exits on some bad files
            raise _fail(source, None, f"IR-SIM rejected the world (exit {e.code})") from None
        except Exception as e:
            msg = " ".join(str(e).split()) or type(e).__name__
            raise _fail(source, None, f"IR-SIM rejected the world: {msg[:200]}") from None
    finally:
        os.unlink(tmp)


def _num(x: Any) -> float:
    return float(np.asarray(x, dtype=np.float64).ravel()[0])


def _vec(x: Any) -> np.ndarray:
    return np.asarray(x, dtype=np.float64).ravel()


def _robot_entry(spec: dict[str, Any], robot_id: int) -> tuple[int, dict[str, Any]]:
    """The entry of ``robot:`` that holds IR-SIM's robot ``robot_id`` (groups count ``number``)."""
    k = 0
    for i, r in enumerate(spec["robot"]):
        n = int(r.get("number", 1) or 1)
        if robot_id < k + n:
            return i, r
        k += n
    return -1, {}


# -- jitter ----------------------------------------------------------------------------------


def _jitter_points(value: Any, rng: np.random.Generator, amount: float, axes: Sequence[int]) -> Any:
    """``[x, y, θ]`` or a list of them with the chosen axes moved by U(−amount, amount)."""
    if not isinstance(value, list) or not value:
        return value
    if all(isinstance(v, (int, float)) for v in value):
        out = [float(v) for v in value]
        for a in axes:
            if a < len(out):
                out[a] += float(rng.uniform(-amount, amount))
        return out
    return [_jitter_points(v, rng, amount, axes) for v in value]


def jitter_world(spec: Mapping[str, Any], seed: int, *, robot_id: int = 0, robot: float = 0.5, agents: float = 0.3) -> dict[str, Any]:
    """A copy of the world with the robot's start and goal moved across its route by up to
    ``robot`` (the coordinate of the larger start–goal gap is kept) and every moving
    obstacle's states and goals by up to ``agents`` in x and y, from ``seed``."""
    out = copy.deepcopy(dict(spec))
    rng = np.random.default_rng(seed)
    robots = out["robot"] if isinstance(out.get("robot"), list) else [out.get("robot")]
    out["robot"] = robots
    i, r = _robot_entry(out, robot_id)
    if i >= 0 and robot > 0 and isinstance(r.get("state"), list) and isinstance(r.get("goal"), list):
        s, g = r["state"], r["goal"]
        flat = all(isinstance(v, (int, float)) for v in s) and all(isinstance(v, (int, float)) for v in g)
        if flat and len(s) >= 2 and len(g) >= 2:
            across = 1 if abs(g[0] - s[0]) >= abs(g[1] - s[1]) else 0
            r["state"] = _jitter_points(s, rng, robot, [across])
            r["goal"] = _jitter_points(g, rng, robot, [across])
    obstacles = out.get("obstacle") or []
    for o in obstacles if isinstance(obstacles, list) else [obstacles]:
        if isinstance(o, dict) and o.get("behavior") and agents > 0:
            for key in ("state", "goal"):
                if key in o:
                    o[key] = _jitter_points(o[key], rng, agents, [0, 1])
    return out


def _with_behavior(spec: Mapping[str, Any], robot_id: int, behavior: Mapping[str, Any] | None) -> dict[str, Any]:
    out = copy.deepcopy(dict(spec))
    i, r = _robot_entry(out, robot_id)
    if i >= 0:
        if behavior is None:
            r.pop("behavior", None)
        else:
            r["behavior"] = dict(behavior)
    return out


# -- the adapter -----------------------------------------------------------------------------


class IrsimAdapter:
    """apfplan's controller for robot ``robot_id`` of an IR-SIM world (a YAML file or the
    same as a dict).

    ``sense``: ``"obstacles"`` (IR-SIM's obstacle list and the other robots each step:
    circles and polygons with their velocities) or ``"lidar"`` (the robot's ``lidar2d``
    scan). ``known``: what of the world the controller knows beside that (``"bounds"``, or
    ``"world"``: also every static circle and polygon, which then are not sent again).
    ``planner`` and ``overrides`` are the planner preset and its overrides (the step defaults
    to ``max_speed × step_time``, the goal tolerance to half IR-SIM's ``goal_threshold`` so
    that IR-SIM's arrival comes first, the repulsion to :data:`DEFAULT_OVERRIDES`). ``seed`` seeds IR-SIM's generator.

    The robot must be a ``diff`` robot with a circle shape and a goal; its ``behavior`` is
    ignored (apfplan sends the commands). The world's bounds are always known: a robot whose
    disc leaves them gets a zero command and the status ``"collision"`` every cycle (as
    :func:`apfplan.plan` ends a move that leaves the workspace), while the episode's
    ``collided`` stays IR-SIM's own flag."""

    def __init__(
        self,
        world: str | os.PathLike[str] | Mapping[str, Any],
        *,
        planner: str | None = "paper",
        sense: str = "obstacles",
        known: str = "bounds",
        robot_id: int = 0,
        seed: int | None = None,
        **overrides: Any,
    ) -> None:
        spec, self.source, base = load_world(world)
        if sense not in _SENSES:
            raise _fail(self.source, "sense", f"must be one of {', '.join(_SENSES)}, got {sense!r}")
        if known not in _KNOWN:
            raise _fail(self.source, "known", f"must be one of {', '.join(_KNOWN)}, got {known!r}")
        if not isinstance(robot_id, int) or robot_id < 0:
            raise _fail(self.source, "robot_id", f"must be a robot's index (0, 1, ...), got {robot_id!r}")
        _absolute_files(spec, base)
        entry = _robot_entry(spec, robot_id)[1]
        if entry and "goal" not in entry:
            raise _fail(self.source, f"robot[{robot_id}].goal", "missing: the robot needs a goal")
        self.spec = spec
        self.sense, self.known, self.robot_id, self.seed = sense, known, robot_id, seed
        self.planner = planner
        self.env = _make_env(_with_behavior(spec, robot_id, None), self.source, seed)
        robots = list(self.env.robot_list)
        if robot_id >= len(robots):
            raise _fail(self.source, "robot", f"the world has {len(robots)} robot(s), no robot {robot_id}")
        self.robot: Any = robots[robot_id]
        self._check_robot()
        if sense == "lidar" and self.robot.lidar is None:
            raise _fail(self.source, f"robot[{robot_id}].sensors", "sense='lidar' needs a `lidar2d` sensor on the robot")
        self.scenario = self._scenario(overrides)
        self.controller = Controller(self.scenario, planner=planner, known=known)

    # -- the scenario --------------------------------------------------------------------------
    def _check_robot(self) -> None:
        r, where = self.robot, f"robot[{self.robot_id}]"
        if r.kinematics != "diff":
            raise _fail(self.source, f"{where}.kinematics", f"the adapter drives a `diff` robot, got {r.kinematics!r}")
        if r.shape != "circle":
            raise _fail(self.source, f"{where}.shape", f"the adapter drives a circle robot, got {r.shape!r}")
        if r.goal is None:
            raise _fail(self.source, f"{where}.goal", "missing: the robot needs a goal")
        vmax = _vec(r.vel_max)
        if vmax.size < 2 or not np.all(np.isfinite(vmax[:2])) or np.any(vmax[:2] <= 0):
            raise _fail(self.source, f"{where}.vel_max", f"must be two positive finite numbers [v, ω], got {vmax.tolist()}")
        vmin = _vec(r.vel_min)
        if vmin.size < 2 or not np.all(np.isfinite(vmin[:2])) or vmin[0] > 0 or vmin[1] >= 0:
            raise _fail(self.source, f"{where}.vel_min", f"must be [v ≤ 0, ω < 0] (the robot must stop and turn both ways), got {vmin.tolist()}")

    @property
    def step_time(self) -> float:
        return float(self.env.step_time)

    def _bounds(self) -> list[list[float]]:
        w = self.env._world
        xr, yr = _vec(w.x_range), _vec(w.y_range)
        return [[float(xr[0]), float(yr[0])], [float(xr[1]), float(yr[1])]]

    def limits(self) -> dict[str, float]:
        """The robot's diff-drive limits from IR-SIM: ``max_speed`` from ``vel_max``,
        ``max_yaw_rate`` (deg/s) the lesser of ``vel_max`` and ``−vel_min`` (IR-SIM clips ω to
        [vel_min, vel_max], by default [−1, 1]), and ``max_accel``, ``max_yaw_accel`` where
        IR-SIM's ``acce`` is finite."""
        vmax, vmin = _vec(self.robot.vel_max), _vec(self.robot.vel_min)
        yaw = min(float(vmax[1]), -float(vmin[1])) if vmin.size >= 2 else float(vmax[1])
        out = {"max_speed": float(vmax[0]), "max_yaw_rate": math.degrees(yaw)}
        acce = _vec(self.robot.info.acce)
        if acce.size >= 1 and math.isfinite(acce[0]) and acce[0] > 0:
            out["max_accel"] = float(acce[0])
        if acce.size >= 2 and math.isfinite(acce[1]) and acce[1] > 0:
            out["max_yaw_accel"] = math.degrees(float(acce[1]))
        return out

    def _static_obstacles(self) -> list[dict[str, Any]]:
        out: list[dict[str, Any]] = []
        for o in self._others():
            if not self._is_static(o):
                continue
            if o.shape == "circle":
                c = _vec(o.centroid)
                out.append({"shape": "circle", "name": str(o.name), "center": [float(c[0]), float(c[1])], "radius": float(o.radius)})
            elif o.shape in ("polygon", "rectangle"):
                v = np.asarray(o.vertices, dtype=np.float64)
                out.append({"shape": "polygon", "name": str(o.name), "vertices": v.T.tolist()})
            else:
                raise _fail(self.source, f"obstacle {o.name}", f"shape {o.shape!r} has no apfplan counterpart (circle, polygon, rectangle)")
        return out

    def _scenario(self, overrides: Mapping[str, Any]) -> Scenario:
        r = self.robot
        s, g = _vec(r.state), _vec(r.goal)
        lim = self.limits()
        robot: dict[str, Any] = {
            "start": [float(s[0]), float(s[1])],
            "goal": [float(g[0]), float(g[1])],
            "radius": float(r.radius),
            "kinematics": "diff-drive",
            "heading": math.degrees(math.atan2(math.sin(s[2]), math.cos(s[2]))),
            **lim,
        }
        planner: dict[str, Any] = {"step": lim["max_speed"] * self.step_time, "goal_tolerance": 0.5 * float(r.goal_threshold)}
        if self.planner is not None:
            planner["preset"] = self.planner
        for key, value in {**DEFAULT_OVERRIDES, **overrides}.items():
            base = DEFAULT_OVERRIDES.get(key)
            planner[key] = {**base, **value} if isinstance(base, dict) and isinstance(value, Mapping) else value
        spec: dict[str, Any] = {
            "version": 1,
            "name": Path(self.source).stem,
            "description": f"derived from the IR-SIM world {self.source}",
            "workspace": {"bounds": self._bounds(), "walls": False},
            "time_step": self.step_time,
            "robot": robot,
            "planner": planner,
            "obstacles": self._static_obstacles() if self.known == "world" else [],
        }
        import json

        try:
            return Scenario.from_text(json.dumps(spec))
        except ScenarioError as e:
            raise _fail(self.source, e.path, e.message) from None

    # -- sensing ---------------------------------------------------------------------------
    def _others(self) -> list[Any]:
        return [o for o in self.env.objects if o is not self.robot]

    @staticmethod
    def _is_static(o: Any) -> bool:
        return bool(o.static) and o.role != "robot"

    def sensed(self) -> dict[str, Any]:
        """What the controller gets this step: ``circles`` (N×5 ``x, y, r, vx, vy``) and
        ``polygons`` (vertices, velocity), or ``scan`` (a :class:`~apfplan.Scan`)."""
        if self.sense == "lidar":
            return {"scan": self.scan()}
        circles: list[list[float]] = []
        polygons: list[tuple[np.ndarray, tuple[float, float]]] = []
        for o in self._others():
            if self.known == "world" and self._is_static(o):
                continue
            vel = _vec(o.velocity_xy)
            vx, vy = (float(vel[0]), float(vel[1])) if vel.size >= 2 else (0.0, 0.0)
            if o.shape == "circle":
                c = _vec(o.centroid)
                circles.append([float(c[0]), float(c[1]), float(o.radius), vx, vy])
            else:
                polygons.append((np.asarray(o.vertices, dtype=np.float64).T.copy(), (vx, vy)))
        return {"circles": np.asarray(circles, dtype=np.float64).reshape(-1, 5), "polygons": polygons}

    def scan(self) -> Scan:
        """The robot's lidar scan now, as apfplan's :class:`~apfplan.Scan`."""
        s = self.robot.get_lidar_scan()
        off = _vec(self.robot.get_lidar_offset())
        ranges = np.asarray(s["ranges"], dtype=np.float64).ravel()
        return Scan(ranges, float(s["angle_min"]), float(s["angle_increment"]), float(s["range_max"]),
                    (float(off[0]), float(off[1])) if off.size >= 2 else (0.0, 0.0), float(off[2]) if off.size >= 3 else 0.0)

    def separation(self) -> float:
        """The least distance from the robot's shape to any other object's now (0 when they
        touch; IR-SIM's shapely geometry)."""
        others = self._others()
        if not others:
            return math.inf
        g = self.robot.geometry
        return float(min(g.distance(o.geometry) for o in others))

    # -- one step and episodes -------------------------------------------------------------
    def command(self, t: float) -> ControlOutput:
        """The controller's output for the robot's state now (velocity, yaw rate read from IR-SIM)."""
        st = _vec(self.robot.state)
        vel = _vec(self.robot.velocity)
        v, w = (float(vel[0]), float(vel[1])) if vel.size >= 2 else (0.0, 0.0)
        th = float(st[2])
        return self.controller.update((float(st[0]), float(st[1])), th, (v * math.cos(th), v * math.sin(th)), w, t, **self.sensed())

    def run_episode(self, max_steps: int = 1000) -> EpisodeResult:
        """Drive the robot until IR-SIM flags it arrived or collided, or ``max_steps`` steps."""
        if self.controller.steps:
            raise RuntimeError("an IrsimAdapter runs one episode; make a new one for the next")
        lim = self.limits()
        vmax = (lim["max_speed"], math.radians(lim["max_yaw_rate"]))
        statuses: list[str] = []
        commands: list[tuple[float, float]] = []

        def act(t: float) -> np.ndarray:
            out = self.command(t)
            v = float(np.clip(out.speed, 0.0, vmax[0]))
            w = float(np.clip(out.yaw_rate, -vmax[1], vmax[1]))
            statuses.append(out.status)
            commands.append((v, w))
            return np.array([[v], [w]])

        res = _drive(self.env, self.robot, act, max_steps, "apfplan")
        return EpisodeResult(res.arrived, res.collided, res.steps, res.time, res.min_separation, res.path, "apfplan", tuple(statuses),
                             np.asarray(commands, dtype=np.float64).reshape(-1, 2))

    def close(self) -> None:
        try:
            self.env.end(0)
        except Exception:  # pragma: no cover - IR-SIM's own tidy-up
            pass

    def __repr__(self) -> str:
        return f"IrsimAdapter({self.source!r}, sense={self.sense!r}, known={self.known!r}, robot_id={self.robot_id})"


def _separation(robot: Any, env: Any) -> float:
    others = [o for o in env.objects if o is not robot]
    if not others:
        return math.inf
    return float(min(robot.geometry.distance(o.geometry) for o in others))


def _drive(env: Any, robot: Any, act: Any, max_steps: int, driver: str) -> EpisodeResult:
    """Step IR-SIM (``act(t)`` gives the robot's action, or None for its own behaviour)."""
    dt = float(env.step_time)
    path = [_vec(robot.state)[:3].copy()]
    sep = _separation(robot, env)
    arrived = collided = False
    steps = 0
    for k in range(max_steps):
        action = act(k * dt)
        if action is None:
            env.step()
        else:
            env.step(action, action_id=robot.id)
        steps = k + 1
        path.append(_vec(robot.state)[:3].copy())
        sep = min(sep, _separation(robot, env))
        arrived, collided = bool(robot.arrive), bool(robot.collision)
        if arrived or collided:
            break
    return EpisodeResult(arrived, collided, steps, steps * dt, sep, np.asarray(path), driver)


def run_episodes(
    world: str | os.PathLike[str] | Mapping[str, Any],
    episodes: int,
    *,
    seed: int = 0,
    driver: str = "apfplan",
    sense: str = "obstacles",
    known: str = "bounds",
    planner: str | None = "paper",
    robot_id: int = 0,
    jitter: tuple[float, float] = (0.5, 0.3),
    max_steps: int = 1000,
    **overrides: Any,
) -> list[EpisodeResult]:
    """``episodes`` seeded episodes in the world (episode i: :func:`jitter_world` with seed
    ``seed + i``, IR-SIM's generator seeded the same). ``driver``: ``"apfplan"`` (the
    adapter, with ``sense``, ``known``, ``planner`` and ``overrides``) or one of IR-SIM's
    robot behaviours :data:`BEHAVIORS` for the same robot; ``jitter``: (robot, agents)."""
    if driver != "apfplan" and driver not in BEHAVIORS:
        raise IrsimError(f"must be apfplan or one of {', '.join(BEHAVIORS)}, got {driver!r}", path="driver")
    if not isinstance(episodes, int) or episodes < 0:
        raise IrsimError(f"must be a count (0, 1, ...), got {episodes!r}", path="episodes")
    spec, source, base = load_world(world)
    _absolute_files(spec, base)
    out: list[EpisodeResult] = []
    for i in range(episodes):
        w = jitter_world(spec, seed + i, robot_id=robot_id, robot=jitter[0], agents=jitter[1])
        if driver == "apfplan":
            a = IrsimAdapter(w, planner=planner, sense=sense, known=known, robot_id=robot_id, seed=seed + i, **overrides)
            a.source = source
            out.append(a.run_episode(max_steps))
            a.close()
        else:
            env = _make_env(_with_behavior(w, robot_id, {"name": driver}), source, seed + i)
            robots = list(env.robot_list)
            if robot_id >= len(robots):
                raise _fail(source, "robot", f"the world has {len(robots)} robot(s), no robot {robot_id}")
            out.append(_drive(env, robots[robot_id], lambda t: None, max_steps, driver))
            env.end(0)
    return out


def summarize(results: Sequence[EpisodeResult]) -> dict[str, float]:
    """Arrival and collision percentages, success (arrived, no collision) percentage, mean
    time to goal over the arrivals (NaN-free: 0 with none), the least and the median of the
    episodes' least separations."""
    n = len(results)
    if n == 0:
        return {"episodes": 0, "arrived_pct": 0.0, "collided_pct": 0.0, "success_pct": 0.0, "mean_time": 0.0, "min_separation": 0.0,
                "median_separation": 0.0}
    times = [r.time for r in results if r.arrived]
    seps = np.asarray([r.min_separation for r in results], dtype=np.float64)
    seps = np.where(np.isfinite(seps), seps, 0.0)
    return {
        "episodes": n,
        "arrived_pct": 100.0 * sum(r.arrived for r in results) / n,
        "collided_pct": 100.0 * sum(r.collided for r in results) / n,
        "success_pct": 100.0 * sum(r.success for r in results) / n,
        "mean_time": float(np.mean(times)) if times else 0.0,
        "min_separation": float(seps.min()),
        "median_separation": float(np.median(seps)),
    }
