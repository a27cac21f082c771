"""Occupancy-grid maps: ROS map_server YAML (+ PGM/PNG) and MovingAI ``.map`` files as
scenarios, MovingAI ``.scen`` problem sets, and the conversion of a map into polygons.

Parsing, the distance transform and the field live in the Rust core; this module finds
files and builds scenarios around them.
"""

from __future__ import annotations

import re
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

from . import _core
from ._io import read_text
from .scenario import Scenario, ScenarioError, bundled_map_dir, is_bundled_name

if TYPE_CHECKING:
    from .bench import SweepResult

_ROS_IMAGE = re.compile(r"^image\s*:", re.M)
_ROBOT = re.compile(r"^robot\s*:", re.M)


def is_map_file(path: str | Path) -> bool:
    """Whether ``path`` is a map file rather than a scenario: a MovingAI ``.map``, or a YAML
    with an ``image:`` key and no ``robot:`` section (a ROS map_server map)."""
    p = Path(path)
    if not p.is_file():
        return False
    if p.suffix.lower() == ".map":
        return True
    if p.suffix.lower() in (".yaml", ".yml"):
        try:
            text = read_text(p)
        except (OSError, ValueError):
            return False
        return bool(_ROS_IMAGE.search(text)) and not _ROBOT.search(text)
    return False


def _find(path_or_name: str | Path, suffixes: tuple[str, ...]) -> Path | None:
    """An existing path as given, or the bundled file ``name + suffix`` for a bundled name."""
    p = Path(path_or_name)
    if p.exists():
        return p
    name = str(path_or_name)
    if is_bundled_name(name):
        for suffix in suffixes:
            f = bundled_map_dir() / f"{name}{suffix}"
            if f.is_file():
                return f
    return None


def find_map_file(path_or_name: str | Path) -> Path | None:
    """A map file given as a path, or a bundled map by name (``office``, ``rooms-64``: the
    files of ``apfplan examples``); None when it is neither."""
    return _find(path_or_name, ("", ".yaml", ".map"))


def find_scen_file(path_or_name: str | Path) -> Path:
    """A ``.scen`` file given as a path, or a bundled one by name (``rooms-64``)."""
    found = _find(path_or_name, ("", ".scen", ".map.scen"))
    if found is None:
        raise ScenarioError(f"{path_or_name}: no such .scen file or bundled problem set")
    return found


_ROS_IMAGE_VALUE = re.compile(r"^image\s*:\s*['\"]?([^'\"#\n]*?)['\"]?\s*(#.*)?$", re.M)


def map_inputs(path: str | Path) -> list[str]:
    """The files a map consists of: the map file and, for a ROS map, the image it names."""
    p = Path(path)
    out = [str(p)]
    if p.suffix.lower() in (".yaml", ".yml") and p.is_file():
        try:
            m = _ROS_IMAGE_VALUE.search(read_text(p))
        except (OSError, ValueError):
            m = None
        if m and m.group(1).strip():
            img = Path(m.group(1).strip())
            out.append(str(img if img.is_absolute() else p.parent / img))
    return out


def load_grid(path: str | Path, *, resolution: float | None = None, unknown: str | None = None) -> Any:
    """The core's grid of a map file (``resolution`` for MovingAI maps; ``unknown`` =
    ``"occupied"`` or ``"free"`` for ROS maps)."""
    p = Path(path)
    try:
        return _core.CoreGrid.load(p.name, str(p.parent), resolution, None, unknown)
    except ScenarioError as e:
        raise e.located(str(p)) from None


_FLAGS = (("robot.start", "--start"), ("robot.goal", "--goal"), ("robot.radius", "--radius"))
_SCEN = (("robot.start", "start"), ("robot.goal", "goal"), ("robot.radius", "radius"))


def _flag(error: ScenarioError, names: tuple[tuple[str, str], ...] = _FLAGS, *, file: str | None = None,
          line: int | None = None) -> ScenarioError:
    """A core error about the robot → one about the command-line flags (``names``), at ``file``
    and ``line`` when given; without them no line (the values came from the command line)."""
    e = error.without_line() if file is None else type(error)(error.message, file=file, line=line, path=error.path)
    for key, flag in names:
        e = e.renamed(key, flag)
    return e


def map_scenario(path: str | Path, start: Sequence[float], goal: Sequence[float], *, radius: float | None = None,
                 resolution: float | None = None, unknown: str | None = None, planner: dict[str, Any] | None = None,
                 grid: Any = None, names: tuple[tuple[str, str], ...] = _FLAGS) -> Scenario:
    """A map-only scenario: the map's extent is the workspace; the robot radius defaults to a
    quarter of a cell. ``grid``: the map's grid when the caller has read it already; ``names``:
    how errors name the robot's fields (the command-line flags by default)."""
    p = Path(path)
    if radius is None and grid is None:
        grid = load_grid(p, resolution=resolution, unknown=unknown)
    r = 0.25 * grid.resolution if radius is None else float(radius)
    spec: dict[str, Any] = {"file": p.name}
    if resolution is not None:
        spec["resolution"] = float(resolution)
    if unknown is not None:
        spec["unknown"] = unknown
    try:
        sc = Scenario(None, start, goal, robot_radius=r, map=spec, name=p.stem, base_dir=str(p.parent), planner=planner)
    except ScenarioError as e:
        raise _flag(e, names) from None
    sc.source = str(p)
    return sc


# -- MovingAI .scen -------------------------------------------------------------------------

@dataclass(frozen=True)
class ScenProblem:
    line: int
    bucket: int
    map: str
    width: int
    height: int
    start: tuple[int, int]
    goal: tuple[int, int]
    #: Optimal octile length in cells.
    optimal: float


def read_scen(path: str | Path) -> list[ScenProblem]:
    """The problems of a ``.scen`` file; errors name the file and the line."""
    p = Path(path)
    text = read_text(p)
    try:
        rows = _core.parse_scen(text)
    except ScenarioError as e:
        raise e.located(str(p)) from None
    return [ScenProblem(*r) for r in rows]


def find_scen_map(scen: Path, name: str) -> Path:
    """The map a ``.scen`` line names: as written relative to the ``.scen`` file, else its
    file name beside it, else the ``.scen`` file's own name without ``.scen``."""
    candidates = [scen.parent / name, scen.parent / Path(name).name]
    if scen.name.endswith(".scen"):
        candidates.append(scen.with_name(scen.name[: -len(".scen")]))
    for c in candidates:
        if c.is_file():
            return c
    raise ScenarioError(f"{scen}: map `{name}` not found (looked for {', '.join(str(c) for c in candidates)})")


def scen_scenarios(path: str | Path, problems: Sequence[ScenProblem], *, resolution: float | None = None,
                   radius: float | None = None) -> list[Scenario]:
    """One scenario per problem: start and goal at the cell centres (origin + ((x + 0.5)·res,
    (H − y − 0.5)·res)); each map's grid is read once here, and its distance transform built once
    (the problems after the first reuse it). ``resolution`` is the cell
    side of a MovingAI map (default 1); a ROS map has its own, and its origin."""
    scen = Path(path)
    base: dict[str, Scenario] = {}
    frames: dict[str, tuple[float, tuple[float, float]]] = {}
    out = []
    for pr in problems:
        if pr.map not in frames:
            mp = find_scen_map(scen, pr.map)
            map_res = resolution if mp.suffix.lower() == ".map" else None
            grid = load_grid(mp, resolution=map_res)
            frames[pr.map] = (float(grid.resolution), (float(grid.origin[0]), float(grid.origin[1])))
        res, origin = frames[pr.map]
        s = _cell(pr, pr.start, res, origin)
        g = _cell(pr, pr.goal, res, origin)
        if pr.map not in base:
            try:
                sc = map_scenario(mp, s, g, radius=radius, resolution=map_res, grid=grid, names=())
            except ScenarioError as e:
                # The first problem's start or goal builds the scenario: name its .scen line.
                raise _flag(e, _SCEN, file=str(scen), line=pr.line) from None
            info = sc.map_info
            if info is None or (info.width, info.height) != (pr.width, pr.height):
                size = "not a grid" if info is None else f"{info.width} x {info.height}"
                raise ScenarioError(f"{scen}:{pr.line}: the map is {size}, the .scen says {pr.width} x {pr.height}")
            base[pr.map] = sc
        try:
            sc = base[pr.map].with_settings([f"robot.start=[{s[0]!r}, {s[1]!r}]", f"robot.goal=[{g[0]!r}, {g[1]!r}]"])
        except ScenarioError as e:
            raise _flag(e, _SCEN, file=str(scen), line=pr.line) from None
        sc.source = f"{scen.name}:{pr.line}"
        out.append(sc)
    return out



def _cell(pr: ScenProblem, cell: tuple[int, int], res: float, origin: tuple[float, float] = (0.0, 0.0)) -> tuple[float, float]:
    x, y = cell
    return (origin[0] + (x + 0.5) * res, origin[1] + (pr.height - y - 0.5) * res)


def run_scen(path: str | Path, planners: Sequence[str], *, bucket: int | None = None, limit: int | None = None,
             resolution: float | None = None, radius: float | None = None, output: str | None = None, jobs: int = 0,
             progress: Any = None, resume: bool = False) -> SweepResult:
    """Run the problems of a ``.scen`` file through the benchmark sweep (one family per
    bucket); the optimum of each row is the ``.scen`` optimal length times the cell side. With
    ``resume``, runs already in ``output`` are kept and skipped (as for a sweep)."""
    from . import bench

    problems = read_scen(path)
    if bucket is not None:
        problems = [p for p in problems if p.bucket == bucket]
    if limit is not None:
        problems = problems[:limit]
    if not problems:
        raise ScenarioError(f"{path}: no problems" + (f" in bucket {bucket}" if bucket is not None else ""))
    scs = scen_scenarios(path, problems, resolution=resolution, radius=radius)
    cells = [(sc.map_info.resolution if sc.map_info else 1.0) for sc in scs]
    items = [bench.Item(f"{Path(path).name}:{p.line}", f"bucket {p.bucket:03d}", sc, None, i,
                        p.optimal * cell if p.optimal > 0 else None, None)
             for i, (p, sc, cell) in enumerate(zip(problems, scs, cells))]
    return bench.sweep(items, planners, output, jobs=jobs, progress=progress, resume=resume)


# -- polygons -------------------------------------------------------------------------------

def free_corners(occupied: np.ndarray) -> tuple[tuple[int, int], tuple[int, int]]:
    """Two free cells far apart (nearest the lower-left and the upper-right corner), as
    (i, j) with row j from the bottom."""
    occ = np.asarray(occupied, dtype=bool)
    # prefer cells whose 8 neighbours are free too (clear by a cell of any traced outline)
    padded = np.pad(occ, 1, constant_values=True)
    near = np.zeros_like(occ)
    for dj in (0, 1, 2):
        for di in (0, 1, 2):
            near |= padded[dj:dj + occ.shape[0], di:di + occ.shape[1]]
    free = np.argwhere(~near)
    if len(free) == 0:
        free = np.argwhere(~occ)
    if len(free) == 0:
        raise ScenarioError("the map has no free cell")
    s = free[:, 0] + free[:, 1]
    a, b = free[np.argmin(s)], free[np.argmax(s)]
    return (int(a[1]), int(a[0])), (int(b[1]), int(b[0]))


def polygons_scenario(path: str | Path, *, tolerance: float | None = None, resolution: float | None = None,
                      unknown: str | None = None, start: Sequence[float] | None = None,
                      goal: Sequence[float] | None = None, radius: float | None = None,
                      max_vertices: int = 256) -> Scenario:
    """A scenario whose obstacles are the map's occupied regions traced into simple polygons
    (Douglas–Peucker within ``tolerance``, default half a cell), workspace = the map's
    extent; start and goal default to free cells near opposite corners."""
    from .scenario import Polygon

    p = Path(path)
    grid = load_grid(p, resolution=resolution, unknown=unknown)
    res = grid.resolution
    tol = 0.5 * res if tolerance is None else float(tolerance)
    polys = grid.polygons(tol, int(max_vertices))
    occ = grid.occupancy()
    a, b = free_corners(occ)
    s = start if start is not None else grid.cell_center(*a)
    g = goal if goal is not None else grid.cell_center(*b)
    r = 0.25 * res if radius is None else float(radius)
    lo, hi = grid.extent()
    obstacles = [Polygon([tuple(map(float, v)) for v in poly]) for poly in polys]
    try:
        return Scenario([lo, hi], s, g, obstacles, robot_radius=r, name=f"{p.stem}-polygons",
                        description=f"{p.name} traced into {len(polys)} simple polygons (tolerance {tol:g})")
    except ScenarioError as e:
        raise _flag(e) from None
