"""Scenarios: load them from YAML/JSON files or bundled names, or build them in code.

Parsing and validation happen in the Rust core; this module is a typed view of it.
"""

from __future__ import annotations

import json
import math
import os
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass, field
from importlib import resources
from pathlib import Path
from typing import Any, NamedTuple, Union

import numpy as np

from . import _core
from ._io import read_text
from .errors import ApfplanError, MapError, ScenarioError

__all__ = ["ApfplanError", "MapError", "ScenarioError"]
PointLike = Sequence[float]


def _point(p: PointLike, what: str | None = None) -> list[float]:
    try:
        a = [float(v) for v in p]
    except (TypeError, ValueError):
        a = []
    if len(a) != 2:
        raise ScenarioError(f"{what + ': ' if what else ''}expected a point [x, y], got {p!r}")
    return a


def _number(v: Any, what: str) -> float:
    """A real number argument: any ``numbers.Real`` (numpy's, ``Fraction``), ``Decimal`` or a
    0-d array; a bool or a string is a TypeError, not a number."""
    import decimal
    import numbers

    if isinstance(v, np.ndarray) and v.ndim == 0:
        v = v.item()
    if isinstance(v, (bool, np.bool_)) or not isinstance(v, (numbers.Real, decimal.Decimal)):
        raise TypeError(f"{what} must be a number, got {v!r}")
    return float(v)


@dataclass(frozen=True)
class Circle:
    """A disc obstacle."""

    center: PointLike
    radius: float
    name: str | None = None

    def to_dict(self) -> dict[str, Any]:
        return _named({"shape": "circle", "center": _point(self.center), "radius": float(self.radius)}, self.name)


@dataclass(frozen=True)
class Rectangle:
    """A rectangle of ``size`` (width, height) centred at ``center``, rotated ``angle`` degrees
    counter-clockwise."""

    center: PointLike
    size: PointLike
    angle: float = 0.0
    name: str | None = None

    def to_dict(self) -> dict[str, Any]:
        d: dict[str, Any] = {"shape": "rectangle", "center": _point(self.center), "size": _point(self.size)}
        if self.angle:
            d["angle"] = float(self.angle)
        return _named(d, self.name)


@dataclass(frozen=True)
class Polygon:
    """A simple polygon (convex or not, either winding)."""

    vertices: Sequence[PointLike]
    name: str | None = None
    shape: str = field(default="polygon", repr=False)

    def to_dict(self) -> dict[str, Any]:
        return _named({"shape": self.shape, "vertices": [_point(v) for v in self.vertices]}, self.name)


def Triangle(vertices: Sequence[PointLike], name: str | None = None) -> Polygon:
    """A triangle: a polygon with exactly three vertices."""
    return Polygon(vertices, name=name, shape="triangle")


Obstacle = Union[Circle, Rectangle, Polygon]


def finite_time(t: Any, what: str = "t") -> float:
    """A time in seconds as a float; NaN and infinities are errors (no pose is defined there)."""
    try:
        v = _number(t, what)
    except TypeError:
        raise TypeError(f"{what} must be a number of seconds, got {t!r}") from None
    if not math.isfinite(v):
        raise ValueError(f"{what} must be a finite time in seconds, got {v}")
    return v


@dataclass(frozen=True)
class GridMap:
    """An occupancy grid given as a numpy array: ``occupied[j, i]`` is cell (i, j) — column i,
    row j counted from the BOTTOM (y up, as with ``imshow(origin="lower")``); cells of side
    ``resolution``, the grid's lower-left corner at ``origin``. Written into the scenario as
    inline ``rows`` (top row first, ``.`` free, ``@`` occupied)."""

    occupied: Any
    resolution: float = 1.0
    origin: PointLike = (0.0, 0.0)

    def to_dict(self) -> dict[str, Any]:
        a = np.asarray(self.occupied)
        if a.ndim != 2 or a.size == 0:
            raise ScenarioError(f"map: the occupancy must be a non-empty 2-D array, got shape {a.shape}")
        # Checked before the rows are written (text of the grid's size).
        h, w = a.shape
        if max(h, w) > _core.MAX_MAP_SIDE or h * w > _core.MAX_MAP_CELLS:
            raise ScenarioError(f"map: the occupancy grid is too large ({w} x {h} cells; at most {_core.MAX_MAP_CELLS} cells, "
                                f"{_core.MAX_MAP_SIDE} a side)")
        a = a.astype(bool)
        table = np.array([ord("."), ord("@")], dtype=np.uint8)
        rows = [table[r.astype(np.uint8)].tobytes().decode("ascii") for r in a[::-1]]
        return {"rows": rows, "resolution": float(self.resolution), "origin": _point(self.origin)}


@dataclass(frozen=True)
class MapInfo:
    """The grid of a scenario's map: ``width`` × ``height`` cells of side ``resolution``,
    lower-left corner at ``origin``, rotated ``yaw`` radians, ``subdivisions`` lattice points
    per cell side in the distance field."""

    width: int
    height: int
    resolution: float
    origin: tuple[float, float]
    yaw: float
    subdivisions: int


class CircleGeometry(NamedTuple):
    """A disc obstacle's exact geometry (a tuple: ``("circle", center, radius)``)."""

    kind: str
    center: tuple[float, float]
    radius: float


class PolygonGeometry(NamedTuple):
    """A polygon obstacle's exact geometry, in its pose (a tuple: ``("polygon", vertices)``)."""

    kind: str
    vertices: list[tuple[float, float]]


ObstacleGeometry = Union[CircleGeometry, PolygonGeometry]


def _geometry(g: tuple[Any, ...]) -> ObstacleGeometry:
    if g[0] == "circle":
        return CircleGeometry(g[0], (float(g[1][0]), float(g[1][1])), float(g[2]))
    return PolygonGeometry(g[0], [(float(x), float(y)) for x, y in g[1]])


def _named(d: dict[str, Any], name: str | None) -> dict[str, Any]:
    if name is not None:
        d["name"] = name
    return d


def _obstacle_from_dict(d: Mapping[str, Any]) -> Obstacle:
    shape, name = d["shape"], d.get("name")
    if shape == "circle":
        return Circle(tuple(d["center"]), d["radius"], name)
    if shape == "rectangle":
        return Rectangle(tuple(d["center"]), tuple(d["size"]), d.get("angle", 0.0), name)
    return Polygon([tuple(v) for v in d["vertices"]], name, shape)


def real_array(a: Any, what: str) -> np.ndarray:
    """``a`` as a C-contiguous float64 array; a masked array (its mask would be ignored) or
    complex numbers (their imaginary part dropped) are a TypeError naming ``what``."""
    if isinstance(a, np.ma.MaskedArray):
        raise TypeError(f"{what}: a masked array (its mask would be ignored); pass a.filled(...) or a.compressed() rows")
    raw = np.asarray(a)
    if np.iscomplexobj(raw):
        raise TypeError(f"{what}: complex numbers; coordinates are real")
    return np.ascontiguousarray(raw, dtype=np.float64)


def _rows(a: Any, n: int, what: str, optional_last: bool = False) -> np.ndarray:
    """``a`` as a C-contiguous float (N, n) array (an (N, n - 1) one gets a zero last column
    with ``optional_last``); None is an empty one."""
    if a is None:
        return np.zeros((0, n))
    x = real_array(a, what)
    if x.ndim == 2 and optional_last and x.shape[1] == n - 1:
        x = np.ascontiguousarray(np.column_stack([x, np.zeros(len(x))]))
    if x.ndim != 2 or (x.shape[1] != n and len(x) > 0):
        raise ScenarioError(f"{what}: expected an (N, {n}) array, got shape {x.shape}")
    return x.reshape(-1, n)


_KIND = {"polygon": 2, "triangle": 3}


def _pack(obstacles: list[Any]) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, np.ndarray, list[tuple[int, str]]] | None:
    """Obstacle objects as the core's arrays (kinds, circles, rectangles, vertices, offsets,
    names); None when one is not a plain obstacle object or not well formed (the JSON path
    then reports it)."""
    if obstacles and all(t is Circle for t in map(type, obstacles)):
        # Only circles (the large case): column by column, without a loop in Python.
        try:
            c = np.column_stack([np.array([o.center for o in obstacles], dtype=float), np.fromiter((o.radius for o in obstacles), float, len(obstacles))])
        except (TypeError, ValueError):
            return None
        named = [(i, o.name) for i, o in enumerate(obstacles) if o.name is not None]
        if c.shape != (len(obstacles), 3) or not all(isinstance(n, str) for _, n in named):
            return None
        return np.zeros(len(obstacles), np.uint8), c, np.zeros((0, 5)), np.zeros((0, 2)), np.zeros(1, np.uint64), named
    kinds: list[int] = []
    circles: list[Any] = []
    rects: list[Any] = []
    verts: list[Any] = []
    offsets = [0]
    names: list[tuple[int, str]] = []
    try:
        for i, o in enumerate(obstacles):
            t = type(o)
            if t is Circle:
                kinds.append(0)
                circles.append((*o.center, o.radius))
            elif t is Rectangle:
                kinds.append(1)
                rects.append((*o.center, *o.size, o.angle))
            elif t is Polygon and o.shape in _KIND:
                kinds.append(_KIND[o.shape])
                verts.extend(o.vertices)
                offsets.append(len(verts))
            else:
                return None
            if o.name is not None:
                if not isinstance(o.name, str):
                    return None
                names.append((i, o.name))
        c = np.array(circles, dtype=float).reshape(-1, 3) if circles else np.zeros((0, 3))
        r = np.array(rects, dtype=float).reshape(-1, 5) if rects else np.zeros((0, 5))
        v = np.array(verts, dtype=float).reshape(-1, 2) if verts else np.zeros((0, 2))
        if len(c) != len(circles) or len(r) != len(rects) or len(v) != len(verts):
            return None
    except (TypeError, ValueError):
        return None
    return np.array(kinds, dtype=np.uint8), c, r, v, np.array(offsets, dtype=np.uint64), names


class Scenario:
    """A validated planning scenario: workspace, robot, obstacles and planner settings.

    Build one in code::

        Scenario(bounds=[[0, 0], [100, 60]], start=[10, 30], goal=[90, 30],
                 obstacles=[Circle([50, 30], 8)], robot_radius=1.0)

    or load a file or bundled scenario with :func:`apfplan.load`.
    """

    def __init__(
        self,
        bounds: Sequence[PointLike] | None,
        start: PointLike,
        goal: PointLike,
        obstacles: Iterable[Obstacle | Mapping[str, Any]] = (),
        robot_radius: float = 0.0,
        planner: Mapping[str, Any] | None = None,
        name: str | None = None,
        walls: bool = False,
        description: str | None = None,
        map: GridMap | Mapping[str, Any] | None = None,
        base_dir: str | None = None,
    ) -> None:
        """``bounds`` may be None with a ``map`` (its extent is then the workspace); a map is a
        :class:`GridMap` or a ``map:`` section such as ``{"file": "office.yaml"}`` (relative to
        ``base_dir``)."""
        spec = _header(bounds, start, goal, robot_radius, planner, name, walls, description, map)
        obstacles = list(obstacles)
        # Obstacle objects go to the core as arrays (no text round trip); mappings (which
        # may carry a motion) as JSON.
        packed = _pack(obstacles)
        try:
            if packed is not None:
                kinds, c, r, v, off, names = packed
                core = _core.CoreScenario.from_arrays(json.dumps(spec), kinds, c, r, v, off, names, base_dir)
            else:
                spec["obstacles"] = [o.to_dict() if hasattr(o, "to_dict") else dict(o) for o in obstacles]
                core = _core.CoreScenario.from_text(json.dumps(spec), base_dir)
        except ScenarioError as e:
            # Built in code: no text, so no line; the field path says where.
            raise e.without_line() from None
        self._init(core, None, base_dir)

    def _init(self, core: Any, source: str | None, base_dir: str | None = None) -> None:
        self._core = core
        self.source = source
        #: Directory that the ``map:`` file is relative to.
        self.base_dir = base_dir
        self._header: dict[str, Any] = json.loads(core.to_json(False))
        self._full: dict[str, Any] | None = None

    @property
    def _spec(self) -> dict[str, Any]:
        """The scenario as a dict, read from the core at the first use (the obstacles of a
        large scenario are costly to convert)."""
        if self._full is None:
            self._full = json.loads(self._core.to_json())
        return self._full

    @classmethod
    def from_arrays(
        cls,
        bounds: Sequence[PointLike] | None,
        start: PointLike,
        goal: PointLike,
        *,
        circles: Any = None,
        rectangles: Any = None,
        polygons: Any = None,
        robot_radius: float = 0.0,
        planner: Mapping[str, Any] | None = None,
        name: str | None = None,
        walls: bool = False,
        description: str | None = None,
        map: GridMap | Mapping[str, Any] | None = None,
        base_dir: str | None = None,
    ) -> Scenario:
        """A scenario whose obstacles come as numpy arrays, without one Python object per
        obstacle: ``circles`` (N, 3) rows ``cx, cy, r``; ``rectangles`` (N, 4) rows ``cx, cy,
        w, h`` or (N, 5) with the angle in degrees; ``polygons`` a list of (k, 2) vertex
        arrays, or a pair ``(vertices (M, 2), offsets)`` where polygon j has the vertices
        ``offsets[j]:offsets[j + 1]``. Obstacle indices (``obstacles[i]`` in errors, collision
        reports) count the circles first, then the rectangles, then the polygons."""
        c = _rows(circles, 3, "circles")
        r = _rows(rectangles, 5, "rectangles", optional_last=True)
        if polygons is None:
            v, off = np.zeros((0, 2)), np.zeros(1, dtype=np.uint64)
        elif isinstance(polygons, tuple) and len(polygons) == 2 and np.ndim(polygons[1]) == 1:
            # (vertices, offsets): a 1-D second element; two (k, 2) arrays are two polygons.
            v, off = _rows(polygons[0], 2, "polygons vertices"), np.ascontiguousarray(polygons[1], dtype=np.uint64)
            if len(off) == 0:
                raise ValueError("polygons offsets: at least [0] (one more entry than polygons: polygon j is offsets[j]:offsets[j + 1])")
        else:
            parts = [_rows(p, 2, f"polygons[{j}]") for j, p in enumerate(polygons)]
            v = np.concatenate(parts) if parts else np.zeros((0, 2))
            off = np.concatenate([[0], np.cumsum([len(p) for p in parts])]).astype(np.uint64)
        kinds = np.concatenate([np.zeros(len(c), np.uint8), np.ones(len(r), np.uint8), np.full(len(off) - 1, 2, np.uint8)])
        self = cls.__new__(cls)
        spec = _header(bounds, start, goal, robot_radius, planner, name, walls, description, map)
        try:
            core = _core.CoreScenario.from_arrays(json.dumps(spec), kinds, c, r, v, off, [], base_dir)
        except ScenarioError as e:
            raise e.without_line() from None
        self._init(core, None, base_dir)
        return self

    @classmethod
    def _from_core(cls, core: Any, source: str | None = None, base_dir: str | None = None) -> Scenario:
        self = cls.__new__(cls)
        self._init(core, source, base_dir)
        return self

    @classmethod
    def from_text(cls, text: str, source: str | None = None, base_dir: str | None = None) -> Scenario:
        """Parse YAML or JSON text; errors name ``source`` and the line (or the map file and
        its line). A ``map: {file: ...}`` is read relative to ``base_dir`` (default: the
        directory of ``source``)."""
        if base_dir is None and source is not None:
            base_dir = str(Path(source).parent)
        try:
            core = _core.CoreScenario.from_text(text, base_dir)
        except ScenarioError as e:
            raise e.located(source) from None
        return cls._from_core(core, source, base_dir)

    # -- views ---------------------------------------------------------------------------
    @property
    def name(self) -> str:
        return self._header.get("name") or (Path(self.source).stem if self.source else "scenario")

    @property
    def description(self) -> str:
        return self._header.get("description", "")

    @property
    def bounds(self) -> np.ndarray:
        """``[[x_min, y_min], [x_max, y_max]]``."""
        return np.array(self._core.bounds, dtype=float)

    @property
    def start(self) -> np.ndarray:
        return np.array(self._core.start, dtype=float)

    @property
    def goal(self) -> np.ndarray:
        return np.array(self._core.goal, dtype=float)

    @property
    def robot_radius(self) -> float:
        return float(self._core.radius)

    @property
    def walls(self) -> bool:
        return bool(self._core.walls)

    @property
    def obstacles(self) -> list[Obstacle]:
        return [_obstacle_from_dict(o) for o in self._spec.get("obstacles", [])]

    @property
    def planner(self) -> dict[str, Any]:
        """The file's ``planner:`` section (a preset plus overrides), as written."""
        return dict(self._header.get("planner") or {})

    @property
    def time_step(self) -> float:
        """Seconds of world time per planner step (ties the robot's step to obstacle motion)."""
        return float(self._core.time_step)

    @property
    def moving(self) -> list[int]:
        """Indices of the obstacles that move."""
        return list(self._core.moving())

    # -- the occupancy-grid map --------------------------------------------------------------
    @property
    def has_map(self) -> bool:
        return self._core.map_info() is not None

    def input_files(self) -> list[str]:
        """Absolute paths of the files this scenario reads besides its own: its map file and,
        for a ROS map, the image that names."""
        spec = self.map_spec
        if not spec or not spec.get("file"):
            return []
        from .maps import map_inputs

        f = Path(spec["file"])
        return [str(Path(p).resolve()) for p in map_inputs(f if f.is_absolute() else Path(self.base_dir or ".") / f)]

    @property
    def map_spec(self) -> dict[str, Any] | None:
        """The file's ``map:`` section, as written."""
        m = self._header.get("map")
        return dict(m) if m else None

    @property
    def map_info(self) -> MapInfo | None:
        """The map's grid (:class:`MapInfo`), or None without a map."""
        info = self._core.map_info()
        if info is None:
            return None
        w, h, res, origin, yaw, s = info
        return MapInfo(int(w), int(h), float(res), (float(origin[0]), float(origin[1])), float(yaw), int(s))

    def map_occupancy(self) -> np.ndarray | None:
        """The map's cells as a ``height × width`` bool array, row 0 at the bottom."""
        return self._core.map_occupancy()

    def map_distance(self) -> np.ndarray | None:
        """Exact distance to the occupied cells at the map's lattice points (world units),
        row 0 at the bottom, ``s·height + 1`` rows of ``s·width + 1``."""
        return self._core.map_distance()

    def obstacle_geometry(self) -> list[ObstacleGeometry]:
        """Exact geometry of each obstacle at rest: :class:`CircleGeometry` ``("circle", (x, y), r)``
        or :class:`PolygonGeometry` ``("polygon", [(x, y), ...])``."""
        return self.obstacles_at(0.0)

    def present_at(self, t: float) -> list[bool]:
        """Whether each obstacle exists at time ``t``: False only for a recorded trajectory
        outside its samples with ``outside: absent`` (drawn nowhere; :meth:`obstacles_at`
        still gives it, at its nearest sample)."""
        return list(_core.present_at(self._core, finite_time(t)))

    def obstacles_at(self, t: float) -> list[ObstacleGeometry]:
        """Every obstacle's exact geometry at time ``t`` (seconds), moving ones in their pose
        then — the one place motion is computed, shared by planning, plots and animations."""
        return [_geometry(g) for g in self._core.geometry(finite_time(t))]

    def planner_params(self, planner: str | None = None, **overrides: Any) -> dict[str, Any]:
        """The fully resolved parameters a plan with ``planner`` would use."""
        return json.loads(self._core.planner_params(planner, _overrides_json(overrides)))

    def reproduction(self, planner: str | None = None, **overrides: Any) -> str:
        """The scenario as YAML with the planner section fully resolved (every parameter
        written out), so a plan can be rerun exactly with ``apfplan plan FILE`` — e.g. to
        report a failing input."""
        d = self.to_dict()
        # The map file as an absolute path: the reproduction may be written anywhere.
        if isinstance(d.get("map"), dict) and d["map"].get("file"):
            d["map"]["file"] = self.input_files()[0]
        params = self.planner_params(planner, **overrides)
        params["preset"] = planner or self.planner.get("preset") or "paper"
        d["planner"] = params
        return Scenario.from_text(json.dumps(d), self.source, self.base_dir).to_yaml()

    # -- conversions -----------------------------------------------------------------------
    def to_yaml(self) -> str:
        return self._core.to_yaml()

    def to_dict(self) -> dict[str, Any]:
        return json.loads(self._core.to_json())

    def with_settings(self, settings: Iterable[str]) -> Scenario:
        """A copy with ``key.path=value`` overrides (``planner.repulsive.gain=1e5``)."""
        settings = list(settings)
        if not settings:
            return self
        return Scenario._from_core(self._core.with_settings(settings), self.source, self.base_dir)

    def __repr__(self) -> str:
        return f"Scenario({self.name!r}, {self._core.obstacle_count} obstacles, start={self.start.tolist()}, goal={self.goal.tolist()})"


def _non_finite(value: Any, path: str) -> str | None:
    """The path of the first NaN or infinite number in ``value``, if any."""
    if isinstance(value, float) and not math.isfinite(value):
        return path
    if isinstance(value, Mapping):
        for k, v in value.items():
            found = _non_finite(v, f"{path}.{k}")
            if found:
                return found
    if isinstance(value, (list, tuple)):
        for i, v in enumerate(value):
            found = _non_finite(v, f"{path}[{i}]")
            if found:
                return found
    return None


def _plain(value: Any) -> Any:
    """numpy scalars and arrays inside overrides as Python numbers and lists."""
    if isinstance(value, Mapping):
        return {k: _plain(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_plain(v) for v in value]
    if isinstance(value, np.ndarray):
        return _plain(value.tolist())
    if isinstance(value, np.generic):
        return value.item()
    return value


def _overrides_json(overrides: Mapping[str, Any]) -> str | None:
    """Planner overrides as JSON for the core; NaN and infinities are named errors."""
    if not overrides:
        return None
    overrides = _plain(dict(overrides))
    bad = _non_finite(overrides, "planner")
    if bad:
        raise ScenarioError(f"{bad}: must be a finite number")
    try:
        return json.dumps(overrides, allow_nan=False)
    except TypeError as e:
        raise ScenarioError(f"planner overrides: {e}") from None


def _header(bounds: Sequence[PointLike] | None, start: PointLike, goal: PointLike, robot_radius: float, planner: Mapping[str, Any] | None,
            name: str | None, walls: bool, description: str | None, map: GridMap | Mapping[str, Any] | None) -> dict[str, Any]:
    """Everything of a code-built scenario's spec but its obstacles (bounds checked first)."""
    if bounds is not None:
        _check_bounds(bounds)
    if not (isinstance(walls, (bool, np.bool_)) or (isinstance(walls, (int, np.integer)) and walls in (0, 1))):
        raise TypeError(f"walls must be True or False, got {walls!r}")
    spec: dict[str, Any] = {"version": 1, "robot": {"start": _point(start, "start"), "goal": _point(goal, "goal"),
                                                    "radius": _number(robot_radius, "robot_radius")}}
    if bounds is not None:
        spec["workspace"] = {"bounds": [_point(b, "bounds") for b in bounds], "walls": bool(walls)}
    if map is not None:
        spec["map"] = map.to_dict() if hasattr(map, "to_dict") else dict(map)
    if name is not None:
        spec["name"] = name
    if description is not None:
        spec["description"] = description
    if planner:
        spec["planner"] = dict(planner)
    return spec


def _check_bounds(bounds: Any) -> None:
    """``bounds`` must be two points; a flat ``[x0, y0, x1, y1]`` is a clear TypeError."""
    try:
        pair = list(bounds)
    except TypeError:
        raise TypeError(f"bounds must be [[x_min, y_min], [x_max, y_max]], got {bounds!r}") from None
    if len(pair) != 2 or any(isinstance(b, (int, float, np.number)) or isinstance(b, (str, bytes)) for b in pair):
        raise TypeError(f"bounds must be [[x_min, y_min], [x_max, y_max]] (two points), got {bounds!r}")


def is_bundled_name(name: str) -> bool:
    """Whether ``name`` can be a bundled name: no path separator, no ``..``, not hidden."""
    return bool(name) and not any(c in name for c in "/\\\0") and ".." not in name and not name.startswith(".")


def bundled_map_names() -> list[str]:
    """Names of the bundled scenarios that use an occupancy-grid map (in ``scenarios/maps/``)."""
    root = resources.files("apfplan") / "scenarios" / "maps"
    return sorted(p.name[: -len(".yaml")] for p in root.iterdir() if p.name.endswith("-map.yaml"))


def bundled_map_dir() -> Path:
    """Directory of the bundled example maps (ROS ``office.yaml``, MovingAI ``rooms-64.map``)."""
    return Path(str(resources.files("apfplan") / "scenarios" / "maps"))


def bundled_names(maps: bool = True) -> list[str]:
    """Names of the scenarios shipped with the package (those on a map too, unless ``maps``
    is false); each loads by name with :func:`load`."""
    root = resources.files("apfplan") / "scenarios"
    names = sorted(p.name[: -len(".yaml")] for p in root.iterdir() if p.name.endswith(".yaml"))
    return sorted(names + bundled_map_names()) if maps else names


def bundled_files() -> list[tuple[str, str, Path]]:
    """The bundled maps and problem sets: ``(name, kind, path)``, usable by name on the
    command line (``apfplan plot office --start .. --goal ..``, ``apfplan scen rooms-64``)."""
    out: list[tuple[str, str, Path]] = []
    d = bundled_map_dir()
    for p in sorted(d.iterdir()):
        if p.name.endswith("-map.yaml"):
            out.append((p.name[: -len(".yaml")], "scenario on a map", p))
        elif p.name.endswith(".map.scen"):
            out.append((p.name[: -len(".map.scen")], "MovingAI problem set (.scen)", p))
        elif p.suffix == ".map":
            out.append((p.stem, "MovingAI map", p))
        elif p.suffix in (".yaml", ".yml"):
            out.append((p.stem, "ROS map_server map", p))
        elif p.suffix in (".pgm", ".png"):
            out.append((p.name, "map image", p))
    return out


def load(path_or_name: str | os.PathLike[str]) -> Scenario:
    """Load a scenario file (YAML or JSON) or a bundled scenario by name."""
    if not isinstance(path_or_name, (str, os.PathLike)):
        raise TypeError(f"load takes a file path or a bundled name, got {type(path_or_name).__name__}")
    if not str(path_or_name).strip():
        raise ScenarioError("an empty scenario path or name (a file, or a bundled name such as paper-fig3)")
    p = Path(path_or_name)
    if p.is_dir():
        raise ScenarioError(f"{p}: is a directory, not a scenario file")
    if p.exists():
        return Scenario.from_text(read_text(p), str(p))
    name = str(path_or_name)
    if not is_bundled_name(name):
        raise ScenarioError(f"{p}: no such file")
    root = resources.files("apfplan") / "scenarios"
    for folder in (root, root / "maps"):
        f = folder / f"{name}.yaml"
        if f.is_file():
            return Scenario.from_text(f.read_text(encoding="utf-8"), name, base_dir=str(folder))
    if p.suffix:
        raise ScenarioError(f"{p}: no such file")
    names = bundled_names()
    import difflib

    close = difflib.get_close_matches(name, names, n=1)
    hint = f" (did you mean `{close[0]}`?)" if close else f"; bundled scenarios: {', '.join(names)}"
    raise ScenarioError(f"{name}: no such file or bundled scenario{hint}")
