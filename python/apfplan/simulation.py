"""Closed-loop simulation of the online :class:`~apfplan.Controller` on a scenario: each cycle
the robot senses the scenario's world at that time (its shapes with their velocities, or a
simulated laser scan ray-cast in the core), the controller commands a velocity, and the plant
executes it for one period — exactly (``noise=0``: the pose the controller predicted), or with
seeded relative actuation noise (speed and yaw rate each × (1 + σ·N(0, 1)), a unicycle's arc
integrated exactly). The plant checks the real clearance after every cycle.

A :class:`Trajectory` draws like a plan: :func:`apfplan.plotting.plot_plans` and
:func:`apfplan.animation.animate` take it beside or instead of :class:`~apfplan.PlanResult`
(``apfplan simulate --plot/--animation``)."""

from __future__ import annotations

import math
from dataclasses import asdict, astuple, dataclass, field
from typing import Any

import numpy as np

from . import _core
from .control import Controller, Scan
from .errors import ScenarioError
from .planning import DEFAULT_PERSONAL_SPACE, CollisionInfo, CrowdMetrics, Escape, ScenarioLike, _planner_name, as_scenario
from .scenario import CircleGeometry, Scenario

__all__ = ["SENSE_MODES", "Trajectory", "simulate"]

#: How the simulated robot senses the world.
SENSE_MODES = ("shapes", "scan")

#: Statuses that end a run.
_FINAL = ("reached", "collision", "local_minimum", "unreachable", "max_steps")


@dataclass
class Trajectory:
    """One closed-loop run: per cycle k (time ``t[k]``) the pose, the command executed from
    it (``speed``, ``yaw_rate``), the controller's status and the true clearance; the last row
    is the final pose (its command zero). ``planner`` is the preset's name; ``crowd`` the
    run's :class:`~apfplan.CrowdMetrics` among the moving obstacles (None without any)."""

    scenario: str
    planner: str | None
    kinematics: str
    sense: str
    period: float
    noise: float
    seed: int
    status: str = "max_steps"
    t: list[float] = field(default_factory=list)
    x: list[float] = field(default_factory=list)
    y: list[float] = field(default_factory=list)
    heading: list[float] = field(default_factory=list)
    speed: list[float] = field(default_factory=list)
    yaw_rate: list[float] = field(default_factory=list)
    control: list[str] = field(default_factory=list)
    clearance: list[float] = field(default_factory=list)
    escapes: list[Escape] = field(default_factory=list)
    crowd: CrowdMetrics | None = None

    @property
    def reached(self) -> bool:
        return self.status == "reached"

    # What the pictures read of a run (apfplan.plotting.Run), as a PlanResult has it.
    @property
    def time_step(self) -> float:
        """Seconds per row: the control period."""
        return self.period

    @property
    def steps(self) -> int:
        return max(len(self.t) - 1, 0)

    @property
    def headings(self) -> np.ndarray | None:
        """The heading (rad) at each row of a non-holonomic robot, None for a holonomic one."""
        return None if self.kinematics == "holonomic" else np.asarray(self.heading, dtype=float)

    smoothed = False

    @property
    def guide(self) -> np.ndarray:
        return np.zeros((0, 2))

    @property
    def collision(self) -> CollisionInfo | None:
        """Where the plant found the robot in contact (the last row), or None; ``obstacle`` is
        ``"contact"``: the plant's clearance check does not say with what."""
        if self.status != "collision" or not self.t:
            return None
        return CollisionInfo("contact", self.steps, self.t[-1], (self.x[-1], self.y[-1]))

    def collision_text(self, scenario: Scenario | None = None) -> str:
        return "" if self.collision is None else "an obstacle or the bounds"

    @property
    def path(self) -> np.ndarray:
        return np.column_stack([self.x, self.y]) if self.x else np.zeros((0, 2))

    @property
    def path_length(self) -> float:
        p = self.path
        return float(np.linalg.norm(np.diff(p, axis=0), axis=1).sum()) if len(p) > 1 else 0.0

    @property
    def min_clearance(self) -> float:
        return float(min(self.clearance)) if self.clearance else math.inf

    def to_dict(self) -> dict[str, Any]:
        """A JSON-ready summary with the trajectory (strict JSON: infinite clearances are null)."""
        def num(v: float) -> float | None:
            return v if math.isfinite(v) else None

        return {
            "scenario": self.scenario, "planner": self.planner, "kinematics": self.kinematics, "sense": self.sense,
            "period": self.period, "noise": self.noise, "seed": self.seed, "status": self.status, "reached": self.reached,
            "steps": max(len(self.t) - 1, 0), "time": self.t[-1] if self.t else 0.0, "path_length": self.path_length,
            "min_clearance": num(self.min_clearance),
            "escapes": [list(astuple(e)) for e in self.escapes],
            "crowd": None if self.crowd is None else asdict(self.crowd),
            "trajectory": {"t": self.t, "x": self.x, "y": self.y, "heading": self.heading, "speed": self.speed,
                           "yaw_rate": self.yaw_rate, "status": self.control, "clearance": [num(c) for c in self.clearance]},
        }


def _initial_heading(sc: Scenario) -> float:
    h = sc.to_dict().get("robot", {}).get("heading")
    if h is not None:
        return math.radians(float(h))
    d = sc.goal - sc.start
    return math.atan2(float(d[1]), float(d[0]))


def _at_rate(sc: Scenario, planner: str | None, rate: float) -> Scenario:
    """The scenario with one control period 1/rate per step, the robot at the same speed (the
    step scaled) and the same time budget."""
    period = 1.0 / rate
    p = sc.planner_params(planner)
    scale = period / sc.time_step
    steps = max(1, math.ceil(int(p["max_steps"]) / scale))
    try:
        return sc.with_settings([f"time_step={period!r}", f"planner.step={float(p['step']) * scale!r}", f"planner.max_steps={steps}"])
    except ScenarioError as e:
        # Said of the rate the user gave, not of the settings derived from it.
        raise ScenarioError(f"rate {rate:g} Hz: a control period of {period:g} s and {steps} cycles for this scene's time budget "
                            f"({e.path + ': ' if e.path else ''}{e.message})") from None


def _sensed_shapes(sc: Scenario, t: float, dt: float) -> tuple[np.ndarray, list[tuple[np.ndarray, tuple[float, float]]]]:
    now, then = sc.obstacles_at(t), sc.obstacles_at(t + dt)
    circles, polygons = [], []
    for a, b in zip(now, then):
        if isinstance(a, CircleGeometry) and isinstance(b, CircleGeometry):
            circles.append((*a.center, a.radius, (b.center[0] - a.center[0]) / dt, (b.center[1] - a.center[1]) / dt))
        elif not isinstance(a, CircleGeometry) and not isinstance(b, CircleGeometry):
            va, vb = np.asarray(a.vertices, dtype=float), np.asarray(b.vertices, dtype=float)
            v = (vb.mean(axis=0) - va.mean(axis=0)) / dt
            polygons.append((va, (float(v[0]), float(v[1]))))
    return np.asarray(circles, dtype=float).reshape(-1, 5), polygons


def true_clearance(sc: Scenario, p: np.ndarray, t: float) -> float:
    """Clearance of the robot disc at ``p`` to the scenario's obstacles at time ``t`` and to the
    workspace bounds (negative inside)."""
    r = sc.robot_radius
    (x0, y0), (x1, y1) = sc.bounds
    best = min(p[0] - x0, x1 - p[0], p[1] - y0, y1 - p[1]) - r
    for g in sc.obstacles_at(t):
        if isinstance(g, CircleGeometry):
            best = min(best, float(np.hypot(p[0] - g.center[0], p[1] - g.center[1])) - g.radius - r)
            continue
        v = np.asarray(g.vertices, dtype=float)
        a, b = v, np.roll(v, -1, axis=0)
        e = b - a
        u = np.clip(((p - a) * e).sum(axis=1) / np.maximum((e * e).sum(axis=1), 1e-300), 0.0, 1.0)
        d = float(np.min(np.hypot(*(a + e * u[:, None] - p).T)))
        inside = np.count_nonzero(((a[:, 1] > p[1]) != (b[:, 1] > p[1]))
                                  & (p[0] < a[:, 0] + (p[1] - a[:, 1]) * e[:, 0] / np.where(e[:, 1] == 0, 1e-300, e[:, 1]))) % 2 == 1
        best = min(best, (-d if inside else d) - r)
    if sc.has_map:
        free = _core.is_free(sc._core, float(p[0]), float(p[1]), 0.0)
        best = best if free else min(best, 0.0)
    return best


def _arc(p: np.ndarray, h: float, v: float, w: float, tau: float) -> tuple[np.ndarray, float]:
    """The core's exact unicycle step (``integrate`` in planner/kinematics.rs)."""
    phi = w * tau
    half = 0.5 * phi
    sinc = 1.0 - half * half / 6.0 if abs(half) < 1e-4 else math.sin(half) / half
    chord = v * tau * sinc
    return p + chord * np.array([math.cos(h + half), math.sin(h + half)]), h + phi


def simulate(scenario: ScenarioLike, *, planner: str | None = None, kinematics: str | None = None, sense: str = "shapes",
             rate: float | None = None, noise: float = 0.0, seed: int = 0, beams: int = 360, range_max: float | None = None,
             max_cycles: int | None = None, personal_space: float = DEFAULT_PERSONAL_SPACE) -> Trajectory:
    """Run the controller closed-loop on ``scenario`` (module doc) until it reaches the goal,
    gives up, collides, or ``max_cycles`` (default: the planner's ``max_steps`` + 1) pass; the
    crowd metrics count intrusions into ``personal_space`` (scene units, default 0.5)."""
    if sense not in SENSE_MODES:
        raise ValueError(f"sense: expected one of {', '.join(SENSE_MODES)}, got {sense!r}")
    if not (noise >= 0.0 and math.isfinite(noise)):
        raise ValueError(f"noise: must be a finite number >= 0, got {noise}")
    if not (personal_space >= 0.0 and math.isfinite(personal_space)):
        raise ValueError(f"personal_space: must be a finite number >= 0, got {personal_space}")
    sc = as_scenario(scenario)
    if kinematics is not None:
        sc = sc.with_settings([f"robot.kinematics={kinematics}"])
    if rate is not None:
        if not (0.0 < rate <= 1e6 and math.isfinite(rate)):
            raise ValueError(f"rate: must be in (0, 1e6] Hz, got {rate}")
        sc = _at_rate(sc, planner, rate)
    ctl = Controller(sc, planner=planner, known="bounds")
    dt = ctl.period
    rmax = float(range_max) if range_max is not None else 0.25 * float(np.linalg.norm(sc.bounds[1] - sc.bounds[0]))
    rng = np.random.default_rng(seed)
    out = Trajectory(sc.name, _planner_name(sc, planner), ctl.kinematics, sense, dt, noise, seed)
    p, h, vel, w = np.asarray(sc.start, dtype=float), _initial_heading(sc), np.zeros(2), 0.0
    cycles = max_cycles if max_cycles is not None else int(sc.planner_params(planner)["max_steps"]) + 1
    angle_min, inc = -math.pi, 2.0 * math.pi / beams
    for k in range(cycles):
        t = k * dt
        kw: dict[str, Any] = {}
        if sense == "shapes":
            kw["circles"], kw["polygons"] = _sensed_shapes(sc, t, dt)
        else:
            angles = np.asarray(h + angle_min + inc * np.arange(beams), dtype=np.float64)
            ranges = _core.scan_ranges(sc._core, t, (float(p[0]), float(p[1])), angles, rmax)
            kw["scan"] = Scan(ranges, angle_min, inc, rmax)
        o = ctl.update(p, h, vel, w, t, **kw)
        c = true_clearance(sc, p, t)
        for column, value in ((out.t, t), (out.x, float(p[0])), (out.y, float(p[1])), (out.heading, h), (out.speed, o.speed),
                              (out.yaw_rate, o.yaw_rate), (out.clearance, c)):
            column.append(value)
        out.control.append(o.status)
        if c <= 0.0:
            out.status = "collision"
            break
        if o.status != "moving" and not (o.status == "reached" and o.next != tuple(p)):
            out.status = o.status
            break
        if noise == 0.0:
            p, h = np.array(o.next, dtype=float), o.next_heading
        elif ctl.kinematics == "holonomic":
            p = p + np.asarray(o.velocity) * (1.0 + noise * rng.standard_normal()) * dt
        else:
            p, h = _arc(p, h, o.speed * (1.0 + noise * rng.standard_normal()), o.yaw_rate * (1.0 + noise * rng.standard_normal()), dt)
        # The velocity now: a unicycle's points along its heading at the end of the arc.
        vel = np.asarray(o.velocity, dtype=float) if ctl.kinematics == "holonomic" else o.speed * np.array([math.cos(h), math.sin(h)])
        w = o.yaw_rate
    out.escapes = [Escape(*e) for e in ctl.escapes()]
    if out.t:
        d = _core.path_crowd_metrics(sc._core, out.path, dt, out.reached, float(personal_space))
        out.crowd = None if d is None else CrowdMetrics(**d)
    return out
