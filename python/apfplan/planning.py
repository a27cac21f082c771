"""Planning: one call per plan into the Rust core (GIL released), results as values."""

from __future__ import annotations

import json
import os
import warnings
from collections.abc import Iterable, Sequence
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any, Union

import numpy as np

from . import _core
from .catalogue import DEFAULT_PRESET, ESCAPE_KINDS, PRESET_SUMMARIES, STATUSES
from .scenario import Scenario, _overrides_json, finite_time, load, real_array

if TYPE_CHECKING:
    import pandas

#: What the planning functions accept as a scenario: a :class:`Scenario`, a file path or a
#: bundled name.
ScenarioLike = Union[Scenario, str, "os.PathLike[str]"]


__all__ = ["DEFAULT_PERSONAL_SPACE", "ESCAPE_KINDS", "STATUSES", "CrowdMetrics", "Escape", "PlanResult",
           "field_at", "force", "plan", "plan_many", "planner_table", "potential", "presets"]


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


@dataclass(frozen=True)
class CollisionInfo:
    """Where a plan collided: with obstacle ``obstacle`` (its index), or ``"workspace"`` (the
    bounds with walls) or ``"map"``; at step ``step``, world time ``time``, at ``point``."""

    obstacle: int | str
    step: int
    time: float
    point: tuple[float, float]


#: The default personal-space radius of :meth:`PlanResult.crowd_metrics` (0.5 m).
DEFAULT_PERSONAL_SPACE = 0.5


@dataclass(frozen=True)
class CrowdMetrics:
    """Crowd-navigation metrics of a plan among moving obstacles ("agents"), taken at the path
    points (point k at time k·time_step), each agent in its pose then; agents absent then (a
    recorded trajectory outside its samples) are not counted. See docs/theory.md, "Crowd
    metrics". Nothing is NaN: what has no value is None."""

    #: Number of moving obstacles.
    agents: int
    #: Least distance between the robot's disc and any agent (≤ 0 on contact); None when no
    #: agent was present at any path point.
    min_separation: float | None
    #: The personal-space radius used for the intrusions.
    personal_space: float
    #: Path points with an agent closer than ``personal_space``.
    intrusion_steps: int
    #: ``intrusion_steps * time_step`` (seconds).
    intrusion_time: float
    #: ``intrusion_steps`` / number of path points.
    intrusion_fraction: float
    #: World time at which the goal was reached; None unless reached.
    time_to_goal: float | None
    #: Unnecessary turning per unit length (rad per unit; Guzzi et al. 2013).
    path_irregularity: float


class PlanResult:
    """The outcome of one plan: a thin view of the core's result (nothing is copied until
    asked for; ``path`` is converted once, on first access). ``scenario`` is the name of the
    scenario planned."""

    __slots__ = ("_c", "planner", "scenario", "_path", "_sc")

    def __init__(self, core: Any, planner: str | None = None, scenario: str | None = None, core_scenario: Any = None) -> None:
        self._c = core
        self.planner = planner
        self.scenario = scenario
        self._path: np.ndarray | None = None
        self._sc = core_scenario

    def crowd_metrics(self, personal_space: float = DEFAULT_PERSONAL_SPACE) -> CrowdMetrics | None:
        """The plan's :class:`CrowdMetrics` with the personal-space radius ``personal_space``
        (scene units, default 0.5); None in a scenario without moving obstacles. Computed in
        the core from the plan and its scenario."""
        if self._sc is None:
            raise ValueError("this PlanResult does not know its scenario (make it with plan() or plan_many())")
        if isinstance(personal_space, bool) or not isinstance(personal_space, (int, float)):
            raise TypeError(f"personal_space must be a number, got {type(personal_space).__name__}")
        d = _core.crowd_metrics(self._sc, self._c, float(personal_space))
        return None if d is None else CrowdMetrics(**d)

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
            path = self._c.path()
            path.setflags(write=False)
            self._path = path
        return self._path

    @property
    def steps(self) -> int:
        return self._c.steps

    @property
    def headings(self) -> np.ndarray | None:
        """The heading (rad) at each path point of a non-holonomic robot (``robot.kinematics:
        diff-drive``), or None for a holonomic one."""
        return self._c.headings()

    @property
    def path_length(self) -> float:
        return self._c.path_length

    @property
    def min_clearance(self) -> float:
        """Least clearance over the run: the distance from the robot's centre to the nearest
        obstacle, wall or occupied cell minus the robot radius, at every path point, each
        obstacle (moving ones included) in its pose at that point's time; ≤ 0 on a
        collision, +inf with nothing to be near."""
        return float(self._c.min_clearance)

    @property
    def min_separation(self) -> float:
        """Deprecated alias of :attr:`min_clearance` (the same quantity)."""
        warnings.warn("PlanResult.min_separation is min_clearance; use min_clearance", DeprecationWarning, stacklevel=2)
        return self.min_clearance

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
    def collision(self) -> CollisionInfo | None:
        """Where the plan collided, or None."""
        c = self._c.collision()
        return None if c is None else CollisionInfo(c[0], int(c[1]), float(c[2]), (float(c[3][0]), float(c[3][1])))

    def collision_text(self, scenario: Scenario | None = None) -> str:
        """What the plan collided with (``""`` when it did not): ``"obstacle 2"``, ``"the
        map"`` or the workspace bounds, with their corners when ``scenario`` is given."""
        c = self.collision
        if c is None:
            return ""
        if c.obstacle == "map":
            return "the map"
        if c.obstacle == "workspace":
            if scenario is None:
                return "the workspace bounds"
            (x0, y0), (x1, y1) = scenario.bounds
            return f"the workspace bounds [{x0:g}, {y0:g}] to [{x1:g}, {y1:g}]"
        return f"obstacle {c.obstacle}"

    def to_dict(self, include_path: bool = True) -> dict[str, Any]:
        """A JSON-ready summary (strict JSON: a clearance with no obstacle at all is null)."""
        clearance = self.min_clearance if np.isfinite(self.min_clearance) else None
        collision = self.collision
        d: dict[str, Any] = {
            "scenario": self.scenario,
            "planner": self.planner,
            "status": self.status,
            "reached": self.reached,
            "steps": self.steps,
            "path_length": self.path_length,
            "min_clearance": clearance,
            "time_step": self.time_step,
            "final_goal_distance": self.final_goal_distance,
            "escapes": [asdict(e) for e in self.escapes],
            "smoothed": self.smoothed,
            "collision": None if collision is None else asdict(collision),
            "compute_time_s": self.compute_time_s,
        }
        if self._sc is not None:
            crowd = self.crowd_metrics()
            d["crowd"] = None if crowd is None else asdict(crowd)
        if include_path:
            d["path"] = self.path.tolist()
            d["times"] = self.times.tolist()
            headings = self.headings
            if headings is not None:
                d["headings"] = headings.tolist()
        return d

    def __repr__(self) -> str:
        return (
            f"PlanResult(planner={self.planner!r}, status={self.status!r}, steps={self.steps}, "
            f"path_length={self.path_length:.3f}, min_clearance={self.min_clearance:.3f}, escapes={len(self.escapes)})"
        )


def _planner_name(scenario: Scenario, planner: str | None) -> str:
    return planner or scenario.planner.get("preset") or DEFAULT_PRESET


def as_scenario(scenario: ScenarioLike) -> Scenario:
    """A :class:`Scenario`, a scenario file or a bundled name → a :class:`Scenario`."""
    if isinstance(scenario, Scenario):
        return scenario
    if isinstance(scenario, (str, os.PathLike)):
        return load(Path(scenario) if isinstance(scenario, os.PathLike) else scenario)
    raise TypeError(f"expected a Scenario, a scenario file or a bundled name, got {type(scenario).__name__}")


def _planner_arg(planner: Any) -> str | None:
    if planner is not None and not isinstance(planner, str):
        raise TypeError(f"planner must be a preset name (str) or None, got {type(planner).__name__}")
    return planner


def plan(scenario: ScenarioLike, *, planner: str | None = None, **overrides: Any) -> PlanResult:
    """Plan ``scenario`` (a :class:`Scenario`, a file or a bundled name) with a preset
    (default: the scenario's own, else ``paper``).

    ``overrides`` are partial ``planner:`` sections, e.g. ``step=2.0`` or
    ``repulsive={"gain": 5e4}``; they win over the scenario file.
    """
    sc = as_scenario(scenario)
    c = _core.plan(sc._core, _planner_arg(planner), _overrides_json(overrides) if overrides else None)
    return PlanResult(c, planner or _planner_name(sc, planner), sc.name, sc._core)


def plan_many(
    scenarios: Sequence[ScenarioLike], *, planner: str | None = None, jobs: int = 0, **overrides: Any
) -> list[PlanResult]:
    """Plan many scenarios in parallel in the core (``jobs=0``: all cores); input order kept.

    Each result carries its own ``compute_time_s`` (measured around that plan in the core).
    """
    if isinstance(scenarios, (str, os.PathLike, Scenario)):
        raise TypeError("plan_many takes a sequence of scenarios; use plan() for one")
    scs = [as_scenario(s) for s in scenarios]
    if isinstance(jobs, bool) or not isinstance(jobs, int) or not 0 <= jobs <= 1024:
        raise ValueError(f"jobs must be a whole number from 0 (all cores) to 1024, got {jobs!r}")
    ds = _core.plan_many([s._core for s in scs], _planner_arg(planner), _overrides_json(overrides), int(jobs))
    return [PlanResult(d, _planner_name(s, planner), s.name, s._core) for d, s in zip(ds, scs)]


#: The columns of :func:`results_frame`.
FRAME_COLUMNS = ("scenario", "planner", "status", "reached", "steps", "path_length", "min_clearance",
                 "final_goal_distance", "escapes", "smoothed", "collision_obstacle", "compute_time_s")


def results_frame(plans: Iterable[PlanResult], names: Sequence[str] | None = None) -> pandas.DataFrame:
    """Plans as a pandas DataFrame, one row each (:data:`FRAME_COLUMNS`); ``names`` replaces
    the scenario names. Numbers are typed (int64, float64, bool); a clearance with nothing
    to be near is NaN. Needs pandas."""
    try:
        import pandas as pd
    except ImportError:
        raise ImportError("results_frame needs pandas: pip install pandas") from None
    plans = list(plans)
    for i, r in enumerate(plans):
        if not isinstance(r, PlanResult):
            raise TypeError(f"plans[{i}] must be a PlanResult (of apfplan.plan), got {type(r).__name__}")
    if names is not None:
        names = list(names)
        if len(names) != len(plans):
            raise ValueError(f"names: {len(names)} names for {len(plans)} plans")
    rows = []
    for i, r in enumerate(plans):
        c = r.collision
        rows.append({
            "scenario": names[i] if names is not None else r.scenario,
            "planner": r.planner,
            "status": r.status,
            "reached": r.reached,
            "steps": r.steps,
            "path_length": r.path_length,
            "min_clearance": r.min_clearance if np.isfinite(r.min_clearance) else np.nan,
            "final_goal_distance": r.final_goal_distance,
            "escapes": len(r.escapes),
            "smoothed": r.smoothed,
            "collision_obstacle": None if c is None else str(c.obstacle),
            "compute_time_s": r.compute_time_s,
        })
    frame = pd.DataFrame(rows, columns=list(FRAME_COLUMNS))
    return frame.astype({"reached": bool, "smoothed": bool, "steps": "int64", "escapes": "int64", "path_length": "float64",
                         "min_clearance": "float64", "final_goal_distance": "float64", "compute_time_s": "float64"})


def _points(points: Iterable[Sequence[float]] | np.ndarray) -> np.ndarray:
    a = real_array(points, "points")
    if a.ndim == 1 and a.shape == (2,):
        a = a[None, :]
    if a.ndim != 2 or a.shape[1] != 2:
        raise ValueError(f"points must be an M x 2 array, got shape {a.shape}")
    bad = ~(np.abs(a) <= _core.COORDINATE_LIMIT).all(axis=1)
    if bad.any():
        k = int(np.argmax(bad))
        raise ValueError(f"points[{k}] = ({float(a[k, 0])!r}, {float(a[k, 1])!r}): coordinates must be finite, within ±{_core.COORDINATE_LIMIT:g}")
    return a


def field_at(scenario: ScenarioLike, points: Any, *, planner: str | None = None, t: float | None = None, plan: PlanResult | None = None,
             step: int | None = None, **overrides: Any) -> tuple[np.ndarray, np.ndarray]:
    """:func:`potential` and :func:`force` from one evaluation of the field."""
    return _field(scenario, points, planner, t, plan, step, overrides)


def _field(scenario: ScenarioLike, points: Any, planner: str | None, t: float | None, plan: PlanResult | None, step: int | None,
           overrides: dict[str, Any]) -> tuple[np.ndarray, np.ndarray]:
    sc, planner = as_scenario(scenario), _planner_arg(planner)
    if plan is not None and not isinstance(plan, PlanResult):
        raise TypeError(f"plan must be a PlanResult (of apfplan.plan), got {type(plan).__name__}")
    if plan is None and step is not None:
        raise ValueError("step needs plan= (the plan whose field at that step is wanted)")
    if plan is not None:
        planner = planner or plan.planner
        k = 0 if step is None else int(step)
        if not 0 <= k <= plan.steps:
            raise ValueError(f"step must be from 0 to the plan's {plan.steps} steps, got {k}")
        if t is None:
            t = k * plan.time_step
        return _core.field(sc._core, _points(points), planner, _overrides_json(overrides), finite_time(t), plan._c, k)
    return _core.field(sc._core, _points(points), planner, _overrides_json(overrides), finite_time(0.0 if t is None else t))


def potential(scenario: ScenarioLike, points: Any, *, planner: str | None = None, t: float | None = None, plan: PlanResult | None = None,
              step: int | None = None, **overrides: Any) -> np.ndarray:
    """Total potential of ``planner``'s field at M points (+inf inside obstacles), with the
    obstacles in their poses at time ``t`` (default 0).

    With ``plan`` (a :class:`PlanResult` of this scenario) and ``step``, the field that plan
    followed at that step: its virtual target, if one was held then, and its virtual obstacles
    placed so far are part of it (``t`` defaults to that step's time)."""
    return _field(scenario, points, planner, t, plan, step, overrides)[0]


def force(scenario: ScenarioLike, points: Any, *, planner: str | None = None, t: float | None = None, plan: PlanResult | None = None,
          step: int | None = None, **overrides: Any) -> np.ndarray:
    """Total force −∇U of ``planner``'s field at M points, as an M×2 array (obstacles at time
    ``t``); ``plan`` and ``step`` as for :func:`potential`."""
    return _field(scenario, points, planner, t, plan, step, overrides)[1]


def planner_table(scenario: ScenarioLike | None = None) -> list[dict[str, Any]]:
    """The presets with their resolved parameters for ``scenario`` (or the paper's workspace)."""
    sc = as_scenario(scenario) if scenario is not None else load("paper-fig3")
    return [
        {"name": n, "summary": s, "params": json.loads(sc._core.planner_params(n, None))} for n, s in presets()
    ]
