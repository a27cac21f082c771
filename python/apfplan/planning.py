"""Planning: one call per plan into the Rust core (GIL released), results as values."""

from __future__ import annotations

import json
from dataclasses import dataclass
from typing import Any, Iterable, Mapping, Sequence

import numpy as np

from . import _core
from .scenario import Scenario, _overrides_json

from .catalogue import DEFAULT_PRESET, ESCAPE_KINDS, PRESET_SUMMARIES, STATUSES

__all__ = ["ESCAPE_KINDS", "STATUSES", "Escape", "PlanResult", "force", "plan", "plan_many", "planner_table", "potential", "presets"]


def presets() -> list[tuple[str, str]]:
    """``[(name, summary)]`` of the planner presets (the core's catalogue)."""
    return list(PRESET_SUMMARIES.items())


@dataclass(frozen=True)
class Escape:
    """One escape: which strategy ran (:data:`ESCAPE_KINDS`), where the robot stalled, the
    strategy's point (virtual target, virtual obstacle centre, or where boundary following /
    the random walk handed back to the field), and the steps it covered."""

    kind: str
    step: int
    stall_point: tuple[float, float]
    target: tuple[float, float]
    released_step: int | None


class PlanResult:
    """The outcome of one plan: a thin view of the core's result (nothing is copied until
    asked for; ``path`` is converted once, on first access)."""

    __slots__ = ("_c", "planner", "_path")

    def __init__(self, core: Any, planner: str | None = None) -> None:
        self._c = core
        self.planner = planner
        self._path: np.ndarray | None = None

    @property
    def status(self) -> str:
        """One of :data:`STATUSES`."""
        return self._c.status

    @property
    def reached(self) -> bool:
        return self._c.status == "reached"

    @property
    def path(self) -> np.ndarray:
        """Every position from the start on, an N×2 float64 array (N = steps + 1)."""
        if self._path is None:
            self._path = self._c.path()
            self._path.setflags(write=False)
        return self._path

    @property
    def steps(self) -> int:
        return self._c.steps

    @property
    def path_length(self) -> float:
        return self._c.path_length

    @property
    def min_clearance(self) -> float:
        """Least clearance (distance minus robot radius) over the path points."""
        return self._c.min_clearance

    @property
    def min_separation(self) -> float:
        """Least distance minus robot radius to any obstacle over the whole run, each
        obstacle (moving ones included) in its pose at that time; ≤ 0 on a collision."""
        return self._c.min_clearance

    @property
    def time_step(self) -> float:
        return self._c.time_step

    @property
    def times(self) -> np.ndarray:
        """World time of each path point: ``k * time_step``."""
        return np.arange(len(self.path)) * self._c.time_step

    @property
    def final_goal_distance(self) -> float:
        return self._c.final_goal_distance

    @property
    def compute_time_s(self) -> float:
        """Seconds spent in the core's planner (measured in Rust around the plan)."""
        return self._c.compute_time_s

    @property
    def escapes(self) -> list[Escape]:
        """Each escape, in order: kind, stall step and point, its point, and when it ended."""
        return [Escape(k, s, sp, t, rel) for k, s, sp, t, rel in self._c.escapes()]

    @property
    def smoothed(self) -> bool:
        """Whether the path was shortcut after planning (``smooth``); escape steps then refer
        to the path as walked."""
        return bool(self._c.smoothed)

    @property
    def guide(self) -> np.ndarray:
        """The ``guided`` planner's global path (M×2; empty for the pure APF presets)."""
        return self._c.guide()

    @property
    def collision(self) -> dict[str, Any] | None:
        """``{"obstacle": index, "workspace" or "map", "step": k, "time": t, "point": (x, y)}`` or None."""
        c = self._c.collision()
        return None if c is None else {"obstacle": c[0], "step": c[1], "time": c[2], "point": c[3]}

    def to_dict(self, include_path: bool = True) -> dict[str, Any]:
        """A JSON-ready summary (strict JSON: a clearance with no obstacle at all is null)."""
        clearance = self.min_clearance if np.isfinite(self.min_clearance) else None
        d: dict[str, Any] = {
            "planner": self.planner,
            "status": self.status,
            "reached": self.reached,
            "steps": self.steps,
            "path_length": self.path_length,
            "min_clearance": clearance,
            "min_separation": clearance,
            "time_step": self.time_step,
            "final_goal_distance": self.final_goal_distance,
            "escapes": [e.__dict__ for e in self.escapes],
            "smoothed": self.smoothed,
            "collision": self.collision,
            "compute_time_s": self.compute_time_s,
        }
        if include_path:
            d["path"] = self.path.tolist()
            d["times"] = self.times.tolist()
        return d

    def __repr__(self) -> str:
        return (
            f"PlanResult(planner={self.planner!r}, status={self.status!r}, steps={self.steps}, "
            f"path_length={self.path_length:.3f}, min_clearance={self.min_clearance:.3f}, escapes={len(self.escapes)})"
        )


def _planner_name(scenario: Scenario, planner: str | None) -> str:
    return planner or scenario.planner.get("preset") or DEFAULT_PRESET


def plan(scenario: Scenario, planner: str | None = None, **overrides: Any) -> PlanResult:
    """Plan ``scenario`` with a preset (default: the scenario's own, else ``paper``).

    ``overrides`` are partial ``planner:`` sections, e.g. ``step=2.0`` or
    ``repulsive={"gain": 5e4}``; they win over the scenario file.
    """
    c = _core.plan(scenario._core, planner, _overrides_json(overrides) if overrides else None)
    return PlanResult(c, planner or _planner_name(scenario, planner))


def plan_many(
    scenarios: Sequence[Scenario], planner: str | None = None, jobs: int = 0, **overrides: Any
) -> list[PlanResult]:
    """Plan many scenarios in parallel in the core (``jobs=0``: all cores); input order kept.

    Each result carries its own ``compute_time_s`` (measured around that plan in the core).
    """
    ds = _core.plan_many([s._core for s in scenarios], planner, _overrides_json(overrides), int(jobs))
    return [PlanResult(d, _planner_name(s, planner)) for d, s in zip(ds, scenarios)]


def _points(points: Iterable[Sequence[float]] | np.ndarray) -> np.ndarray:
    a = np.ascontiguousarray(np.asarray(points, dtype=np.float64))
    if a.ndim == 1 and a.shape == (2,):
        a = a[None, :]
    if a.ndim != 2 or a.shape[1] != 2:
        raise ValueError(f"points must be an M x 2 array, got shape {a.shape}")
    return a


def _field(scenario: Scenario, points: Any, planner: str | None, t: float, plan: PlanResult | None, step: int | None,
           overrides: dict[str, Any]) -> tuple[np.ndarray, np.ndarray]:
    if plan is not None:
        planner = planner or plan.planner
        k = 0 if step is None else int(step)
        if not 0 <= k <= plan.steps:
            raise ValueError(f"step must be from 0 to the plan's {plan.steps} steps, got {k}")
        if step is not None and t == 0.0:
            t = k * plan.time_step
        return _core.field(scenario._core, _points(points), planner, _overrides_json(overrides) if overrides else None, float(t), plan._c, k)
    return _core.field(scenario._core, _points(points), planner, _overrides_json(overrides) if overrides else None, float(t))


def potential(scenario: Scenario, points: Any, planner: str | None = None, t: float = 0.0, *, plan: PlanResult | None = None,
              step: int | None = None, **overrides: Any) -> np.ndarray:
    """Total potential of ``planner``'s field at M points (+inf inside obstacles), with the
    obstacles in their poses at time ``t``.

    With ``plan`` (a :class:`PlanResult` of this scenario) and ``step``, the field that plan
    followed at that step: its virtual target, if one was held then, and its virtual obstacles
    placed so far are part of it (``t`` defaults to that step's time)."""
    return _field(scenario, points, planner, t, plan, step, overrides)[0]


def force(scenario: Scenario, points: Any, planner: str | None = None, t: float = 0.0, *, plan: PlanResult | None = None,
          step: int | None = None, **overrides: Any) -> np.ndarray:
    """Total force −∇U of ``planner``'s field at M points, as an M×2 array (obstacles at time
    ``t``); ``plan`` and ``step`` as for :func:`potential`."""
    return _field(scenario, points, planner, t, plan, step, overrides)[1]


def planner_table(scenario: Scenario | None = None) -> list[dict[str, Any]]:
    """The presets with their resolved parameters for ``scenario`` (or the paper's workspace)."""
    from .scenario import load

    sc = scenario or load("paper-fig3")
    return [
        {"name": n, "summary": s, "params": json.loads(sc._core.planner_params(n, None))} for n, s in presets()
    ]
