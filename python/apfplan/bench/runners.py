"""Running a sweep: the APF presets (in the core, in parallel), grid A*, OMPL's RRTConnect and
RRT*, locally or on a Dask cluster; rows streamed to a :class:`~.store.ResultsStore`."""

from __future__ import annotations

import math
import os
import time
from collections.abc import Iterator, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Callable

import numpy as np

from .. import _core
from ..planning import DEFAULT_PERSONAL_SPACE, PlanResult, plan_many
from ..scenario import Scenario, ScenarioError
from .ompl_log import FAILED, smoothness
from .sets import GRID_PLANNERS, MAX_JOBS, OMPL_PLANNERS, Item, check_planners, ompl_available
from .store import COLUMNS, ResultsStore

Row = dict[str, Any]


def _row(item: Item, planner: str, status: str, path: np.ndarray | None, secs: float, steps: int = 0,
         escapes: int = 0, min_clearance: float | None = None) -> Row:
    opt, upper = item.optimal_length, item.optimal_upper
    row: Row = dict.fromkeys(COLUMNS, "")
    row.update(scenario=item.id, family=item.family, seed="" if item.seed is None else item.seed,
               index="" if item.index is None else item.index, planner=planner, status=status,
               reached=status == "reached", collision=status == "collision", steps=steps, escapes=escapes,
               optimal_length=_num(opt), optimal_upper=_num(upper), compute_time_s=_num(secs),
               params=item.params)
    if path is not None and len(path) > 0:
        m = _core.path_metrics(item.scenario._core, np.ascontiguousarray(path, dtype=np.float64))
        row.update(path_length=_num(m["path_length"]), min_clearance=_num(m["min_clearance"] if min_clearance is None else min_clearance),
                   mean_clearance=_num(m["mean_clearance"]), heading_change_per_length=_num(m["heading_change_per_length"]),
                   max_curvature=_num(m["max_curvature"]), smoothness=_num(smoothness(path)))
        if status == "reached" and opt:
            # An APF run stops within the goal tolerance: the optimum runs to the goal itself,
            # so the ratio counts the last leg too.
            leg = float(np.linalg.norm(path[-1] - item.scenario.goal))
            row["length_ratio"] = _num((m["path_length"] + leg) / opt)
    return row


def _num(v: Any) -> Any:
    return "" if v is None or (isinstance(v, float) and not math.isfinite(v)) else v


def _crowd(row: Row, r: PlanResult, personal_space: float = DEFAULT_PERSONAL_SPACE) -> Row:
    """The row with the plan's crowd metrics (intrusions into ``personal_space``), where it
    has agents."""
    m = r.crowd_metrics(personal_space)
    if m is not None:
        row.update(min_separation=_num(m.min_separation), intrusion_time=_num(m.intrusion_time),
                   intrusion_fraction=_num(m.intrusion_fraction), time_to_goal=_num(m.time_to_goal),
                   path_irregularity=_num(m.path_irregularity))
    return row


def run_apf(items: Sequence[Item], planner: str, jobs: int, personal_space: float = DEFAULT_PERSONAL_SPACE) -> list[Row]:
    results = plan_many([it.scenario for it in items], planner=planner, jobs=jobs)
    return [_crowd(_row(it, planner, r.status, r.path, r.compute_time_s, r.steps, len(r.escapes),
                        r.min_clearance if it.scenario.moving else None), r, personal_space) for it, r in zip(items, results)]


def run_grid(item: Item, planner: str) -> Row:
    path, secs = _core.grid_astar(item.scenario._core, planner == "astar-smooth")
    if path is None:
        return _row(item, planner, FAILED, None, secs)
    ok = _core.path_metrics(item.scenario._core, path)["collision_free"]
    return _row(item, planner, "reached" if ok else "collision", path, secs, steps=len(path) - 1)


def run_ompl(item: Item, planner: str, time_limit: float = 0.1) -> Row:
    from ompl import base as ob
    from ompl import geometric as og
    from ompl import util as ou

    ou.setLogLevel(ou.LogLevel.LOG_WARN) if hasattr(ou, "LogLevel") else None
    sc = item.scenario
    core = sc._core
    (x0, y0), (x1, y1) = sc.bounds
    space = ob.RealVectorStateSpace(2)
    bounds = ob.RealVectorBounds(2)
    bounds.setLow(0, x0)
    bounds.setHigh(0, x1)
    bounds.setLow(1, y0)
    bounds.setHigh(1, y1)
    space.setBounds(bounds)
    diag = math.hypot(x1 - x0, y1 - y0)
    # A state is valid when its clearance exceeds `margin`, and motions are checked at a
    # resolution of 2·margin, so a motion whose samples pass is free everywhere (conservative).
    # margin is L/800, or less where the start or goal is closer to an obstacle than that.
    # The final path is then checked exactly all the same.
    ends = _core.path_metrics(core, np.array([sc.start, sc.goal], dtype=np.float64))["min_clearance"]
    margin = max(min(diag / 800, 0.49 * ends), diag / 1e6)
    space.setLongestValidSegmentFraction(2 * margin / space.getMaximumExtent())
    ss = og.SimpleSetup(space)
    ss.setStateValidityChecker(lambda s: _core.is_free(core, s[0], s[1], margin))
    start, goal = space.allocState(), space.allocState()
    start[0], start[1] = float(sc.start[0]), float(sc.start[1])
    goal[0], goal[1] = float(sc.goal[0]), float(sc.goal[1])
    ss.setStartAndGoalStates(start, goal)
    si = ss.getSpaceInformation()
    if planner == "rrtconnect":
        ss.setPlanner(og.RRTConnect(si))
    else:
        ss.setOptimizationObjective(ob.PathLengthOptimizationObjective(si))
        ss.setPlanner(og.RRTstar(si))
    t = time.perf_counter()
    solved = ss.solve(1.0 if planner == "rrtconnect" else time_limit)
    exact = bool(solved) and ss.haveExactSolutionPath()
    if exact and planner == "rrtconnect":
        ss.simplifySolution()
    secs = time.perf_counter() - t
    if not exact:
        return _row(item, planner, FAILED, None, secs)
    p = ss.getSolutionPath()
    path = np.array([[p.getState(i)[0], p.getState(i)[1]] for i in range(p.getStateCount())])
    ok = _core.path_metrics(core, path)["collision_free"]
    return _row(item, planner, "reached" if ok else "collision", path, secs, steps=len(path) - 1)


def run_chunk(items: Sequence[Item], planner: str, jobs: int, personal_space: float = DEFAULT_PERSONAL_SPACE) -> list[Row]:
    if planner in GRID_PLANNERS:
        return [run_grid(it, planner) for it in items]
    if planner in OMPL_PLANNERS:
        return [run_ompl(it, planner) for it in items]
    return run_apf(items, planner, jobs, personal_space)


def _abs_dir(d: str | None) -> str | None:
    return None if d is None else str(Path(d).resolve())


def _dask_task(payload: list[tuple[Any, ...]], planner: str, personal_space: float = DEFAULT_PERSONAL_SPACE) -> list[Row]:
    """Runs on a Dask worker: scenarios travel as YAML text with their item fields, and the
    absolute directory their map files are read from (the workers must see those files)."""
    items = [Item(i, fam, Scenario.from_text(text, base_dir=base), seed, index, lo, hi, params)
             for i, fam, text, base, seed, index, lo, hi, params in payload]
    return run_chunk(items, planner, 1, personal_space)


@dataclass(frozen=True)
class SweepResult:
    """What a sweep did: every row (those already in a resumed file first), and the planners
    it skipped because their library is not installed (OMPL)."""

    rows: list[Row]
    skipped: tuple[str, ...] = ()


def sweep(
    items: Sequence[Item],
    planners: Sequence[str],
    output: str | os.PathLike[str] | None,
    *,
    jobs: int = 0,
    resume: bool = False,
    dask: str | None = None,
    chunk: int = 64,
    progress: Callable[[int, int], Any] | None = None,
    personal_space: float = DEFAULT_PERSONAL_SPACE,
) -> SweepResult:
    """Run every planner on every item, streaming rows to ``output`` (CSV, or Parquet when the
    sweep completes) as chunks finish. The output is locked while the sweep runs. With
    ``resume``, runs already in ``output`` are skipped (a row cut by an interruption is run
    again). The crowd columns count intrusions into ``personal_space`` (scene units)."""
    planners = check_planners(planners)
    skipped = tuple(p for p in planners if p in OMPL_PLANNERS and not ompl_available())
    planners = [p for p in planners if p not in skipped]
    store = ResultsStore(Path(output), resume=resume) if output else None
    try:
        done: dict[tuple[str, str], Row] = {} if store is None else {(r["scenario"], r["planner"]): r for r in store.existing}
        todo = [(p, [it for it in items if (it.id, p) not in done]) for p in planners]
        total = sum(len(v) for _, v in todo)
        rows = list(done.values())
        finished = 0
        tasks = [(p, its[i:i + chunk]) for p, its in todo for i in range(0, len(its), chunk)]
        results: Iterator[tuple[str, list[Row]]]
        if dask:
            results = _run_dask(tasks, dask, personal_space)
        else:
            results = ((p, run_chunk(c, p, jobs, personal_space)) for p, c in tasks)
        for _, new in results:
            rows.extend(new)
            if store is not None:
                store.write(new)
            finished += len(new)
            if progress is not None:
                progress(finished, total)
        if store is not None:
            store.finish()
    finally:
        if store is not None:
            store.close()
    return SweepResult(rows, skipped)


def dask_workers(address: str) -> int | None:
    """The worker count of ``local:N`` (1 to MAX_JOBS), None for a scheduler address."""
    if not address.startswith("local:"):
        return None
    text = address.split(":", 1)[1] or "2"
    try:
        n = int(text)
    except ValueError:
        raise ScenarioError(f"--dask local:N takes a number of workers, got {address!r}") from None
    if not 1 <= n <= MAX_JOBS:
        raise ScenarioError(f"--dask local:N takes 1 to {MAX_JOBS} workers, got {address!r}")
    return n


def _run_dask(tasks: list[tuple[str, list[Item]]], address: str, personal_space: float) -> Iterator[tuple[str, list[Row]]]:
    n = dask_workers(address)
    try:
        from dask.distributed import Client, LocalCluster, as_completed
    except ImportError:
        raise ScenarioError("--dask needs dask[distributed]: pip install 'dask[distributed]'") from None
    cluster = None
    if n is not None:
        cluster = LocalCluster(n_workers=n, threads_per_worker=1, processes=True, dashboard_address=None)
        client = Client(cluster)
    else:
        client = Client(address)
    try:
        futures = {}
        for p, c in tasks:
            payload = [(it.id, it.family, it.scenario.to_yaml(), _abs_dir(it.scenario.base_dir), it.seed, it.index,
                        it.optimal_length, it.optimal_upper, it.params) for it in c]
            futures[client.submit(_dask_task, payload, p, personal_space, pure=False)] = p
        for fut in as_completed(futures):
            yield futures[fut], fut.result()
    finally:
        client.close()
        if cluster is not None:
            cluster.close()
