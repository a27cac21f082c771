"""apfplan — artificial potential field path planning for 2-D mobile robots.

Implements "Path Planning for Robot Based on Improved Artificial Potential Field" (the
traditional APF, the goal-factor repulsion and the virtual target) beside the classic
variants, with a Rust core::

    import apfplan
    sc = apfplan.load("paper-fig3")
    for name in ("traditional", "paper"):
        r = apfplan.plan(sc, planner=name)
        print(name, r.status, r.steps, round(r.path_length, 1))
"""

from ._core import __version__
from .catalogue import DEFAULT_PRESET, FAMILIES, PRESETS
from .control import CONTROL_STATUSES, Controller, ControlOutput, Scan
from .errors import ApfplanError, MapError
from .planning import (
    ESCAPE_KINDS,
    STATUSES,
    CollisionInfo,
    Escape,
    PlanResult,
    force,
    plan,
    plan_many,
    planner_table,
    potential,
    presets,
    results_frame,
)
from .scenario import (
    Circle,
    CircleGeometry,
    GridMap,
    MapInfo,
    Polygon,
    PolygonGeometry,
    Rectangle,
    Scenario,
    ScenarioError,
    Triangle,
    bundled_names,
    load,
)

__all__ = [
    "CONTROL_STATUSES",
    "ControlOutput",
    "Controller",
    "Scan",
    "DEFAULT_PRESET",
    "FAMILIES",
    "PRESETS",
    "STATUSES",
    "ApfplanError",
    "MapError",
    "Circle",
    "CircleGeometry",
    "CollisionInfo",
    "ESCAPE_KINDS",
    "Escape",
    "GridMap",
    "MapInfo",
    "PlanResult",
    "Polygon",
    "PolygonGeometry",
    "Rectangle",
    "Scenario",
    "ScenarioError",
    "Triangle",
    "__version__",
    "bundled_names",
    "force",
    "load",
    "plan",
    "plan_many",
    "planner_table",
    "potential",
    "presets",
    "results_frame",
]
