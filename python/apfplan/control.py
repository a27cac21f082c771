"""The online controller: one :meth:`Controller.update` per control cycle (the core's
``Controller``: the same step rule as :func:`apfplan.plan`, which is this controller run in a
loop against the scenario's own world).

Each cycle takes the robot's state and what it senses now — shape obstacles (circles as an
N×3 or N×5 array ``x, y, r[, vx, vy]``, polygons with velocities) and/or a 2-D laser
:class:`Scan` — and returns a :class:`ControlOutput`: the velocity command, where it takes the
robot in one period, the point pulled toward, the escape in charge and a status.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from . import _core
from .planning import ScenarioLike, as_scenario
from .scenario import _overrides_json

__all__ = ["CONTROL_STATUSES", "ControlOutput", "Controller", "Scan"]

#: What :attr:`ControlOutput.status` can be.
CONTROL_STATUSES = ("moving", "reached", "collision", "local_minimum", "unreachable", "max_steps")


@dataclass(frozen=True)
class Scan:
    """A 2-D laser scan: beam k at ``angle_min + k * angle_increment`` (rad) in the sensor
    frame, the sensor at ``offset`` in the robot frame turned by ``offset_yaw``; ranges at or
    beyond ``range_max``, non-finite or not positive are no returns."""

    ranges: np.ndarray
    angle_min: float
    angle_increment: float
    range_max: float
    offset: tuple[float, float] = (0.0, 0.0)
    offset_yaw: float = 0.0


@dataclass(frozen=True)
class ControlOutput:
    """One cycle's output: the world-frame ``velocity`` command (a unicycle's forward
    ``speed`` and ``yaw_rate`` beside it), the pose it reaches after one period (``next``,
    ``next_heading``), the point pulled toward (``target``: the virtual target while held),
    the escape in charge and the clearance at the robot's position in the model.

    ``status`` is ``"collision"`` (and the command zero) when the robot overlaps an obstacle of
    the model now or lies outside the known world's bounds, walls or not (where
    :func:`apfplan.plan` ends the move that left the workspace as a collision)."""

    status: str
    velocity: tuple[float, float]
    speed: float
    yaw_rate: float
    next: tuple[float, float]
    next_heading: float
    target: tuple[float, float]
    escape: str | None
    clearance: float


def _pair(v: Sequence[float] | np.ndarray, what: str) -> tuple[float, float]:
    """An (x, y) argument: exactly two numbers."""
    a = np.asarray(v, dtype=np.float64)
    if a.shape != (2,):
        raise ValueError(f"{what} must be two numbers [x, y], got shape {a.shape}")
    return float(a[0]), float(a[1])


class Controller:
    """The APF controller for a scenario's robot (radius, kinematics) and planner toward its
    goal, one cycle per :attr:`period` (the scenario's ``time_step``). ``known``: what of the
    scenario's world it knows beside what it senses — ``"bounds"`` (bounds, walls, map),
    ``"world"`` (also every static shape) or ``"none"``. A planner with a global guide
    (``guided``) plans its path once, here, on the known world (so it needs
    ``known="world"``; a ``ValueError`` otherwise, and when the guide proves the goal
    unreachable) and tracks it with the carrot every cycle; the smoothing stage of ``+smooth``
    presets is a post-stage of :func:`apfplan.plan`, not of a controller."""

    def __init__(self, scenario: ScenarioLike, *, planner: str | None = None, known: str = "bounds", **overrides: Any) -> None:
        sc = as_scenario(scenario)
        self.scenario = sc
        self._c = _core.CoreController(sc._core, planner, _overrides_json(overrides), known)

    @property
    def period(self) -> float:
        return self._c.period

    @property
    def kinematics(self) -> str:
        """``"holonomic"`` or ``"diff-drive"``."""
        return self._c.kinematics

    @property
    def limits(self) -> tuple[float, float, float, float] | None:
        """A unicycle's ``(max_speed, max_yaw_rate, max_accel, max_yaw_accel)`` (angles in
        rad), or None."""
        return self._c.limits()

    @property
    def steps(self) -> int:
        """Cycles that moved the robot so far."""
        return self._c.steps

    def escapes(self) -> list[tuple[str, int, tuple[float, float], tuple[float, float], int | None]]:
        return self._c.escapes()

    def update(
        self,
        position: Sequence[float] | np.ndarray,
        heading: float = 0.0,
        velocity: Sequence[float] | np.ndarray = (0.0, 0.0),
        yaw_rate: float = 0.0,
        t: float = 0.0,
        *,
        circles: np.ndarray | None = None,
        polygons: Sequence[tuple[np.ndarray, Sequence[float]]] | None = None,
        scan: Scan | None = None,
    ) -> ControlOutput:
        """One control cycle (raises ``ValueError`` with one line for a bad input, ``TypeError``
        for an argument of the wrong kind)."""
        position, velocity = _pair(position, "position"), _pair(velocity, "velocity")
        if scan is not None and not isinstance(scan, Scan):
            raise TypeError(f"scan must be an apfplan.Scan, got {type(scan).__name__}")
        if polygons is not None:
            # Read once: an iterator (zip, a generator) gives its pairs here only.
            pairs = None if isinstance(polygons, np.ndarray) else list(polygons)
            if pairs is None or not all(isinstance(p, (tuple, list)) and len(p) == 2 for p in pairs):
                raise TypeError("polygons must be a sequence of (vertices, velocity) pairs: a (k, 2) array and [vx, vy] each")
            polygons = pairs
        c = None if circles is None else np.ascontiguousarray(circles, dtype=np.float64).reshape(-1, np.shape(circles)[-1] if np.ndim(circles) == 2 else 3)
        polys = None if polygons is None else [(np.ascontiguousarray(v, dtype=np.float64), (float(w[0]), float(w[1]))) for v, w in polygons]
        s = None if scan is None else (np.ascontiguousarray(scan.ranges, dtype=np.float64).ravel(), float(scan.angle_min), float(scan.angle_increment),
                                       float(scan.range_max), (float(scan.offset[0]), float(scan.offset[1])), float(scan.offset_yaw))
        out = self._c.update((float(position[0]), float(position[1])), float(heading), (float(velocity[0]), float(velocity[1])), float(yaw_rate),
                             float(t), c, polys, s)
        return ControlOutput(*out)

    def __repr__(self) -> str:
        return f"Controller({self.scenario.name!r}, kinematics={self.kinematics!r}, period={self.period})"
