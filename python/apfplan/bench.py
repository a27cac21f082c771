"""The benchmark harness: planners × scenario sets → one row per run, streamed to disk.

A SET is a scenario file, a directory of them, a bundled scenario name (``bundled`` for all of
them, ``bundled:NAME`` for one whose name is also a family), or a generated family
(``random``, ``gnron``, ``u-trap``, ``narrow-gap``, ``lattice``; ``--count`` scenarios from
``--seed``). Planners are the APF presets and the baselines ``astar``, ``astar-smooth``
(8-connected grid A* with octile costs, without and with shortcut smoothing; in the core) and
``rrtconnect``, ``rrtstar`` (OMPL, ``pip install apfplan[baselines]``), all judged by the same
exact validity checks.
"""

from __future__ import annotations

import csv
import json
import math
import os
import statistics
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Callable, Iterable, Iterator, Sequence

import numpy as np

from . import _core
from .planning import plan_many, presets
from .scenario import Scenario, ScenarioError, bundled_names, load

COLUMNS = [
    "scenario", "family", "seed", "index", "planner", "status", "reached", "collision", "steps",
    "path_length", "optimal_length", "optimal_upper", "length_ratio", "min_clearance", "mean_clearance",
    "heading_change_per_length", "max_curvature", "escapes", "compute_time_s", "params",
]
#: Columns that differ between two runs of the same sweep (timings).
TIMING_COLUMNS = ("compute_time_s",)
OMPL_PLANNERS = ("rrtconnect", "rrtstar")
GRID_PLANNERS = ("astar", "astar-smooth")


def apf_planners() -> list[str]:
    return [n for n, _ in presets()]


def all_planners() -> list[str]:
    return apf_planners() + list(GRID_PLANNERS) + list(OMPL_PLANNERS)


def ompl_available() -> bool:
    try:
        import ompl  # noqa: F401
    except ImportError:
        return False
    return True


@dataclass(frozen=True)
class Item:
    """One scenario of a sweep, with its optimum (computed once)."""

    id: str
    family: str
    scenario: Scenario
    seed: int | None = None
    index: int | None = None
    optimal_length: float | None = None
    optimal_upper: float | None = None
    params: str = "{}"


def make_item(id: str, family: str, sc: Scenario, seed: int | None = None, index: int | None = None) -> Item:
    """An item with the optimum of the scenario (from its `benchmark:` section, else computed
    by the visibility graph; none for scenes with moving obstacles)."""
    b = sc.to_dict().get("benchmark") or {}
    lo, hi = b.get("optimal_length"), b.get("optimal_upper")
    if lo is None and not sc.moving:
        a, z = _core.shortest_path(sc._core, False), _core.shortest_path(sc._core, True)
        lo, hi = (a[0] if a else None), (z[0] if z else None)
    return Item(id, family, sc, seed, index, lo, hi, json.dumps(b.get("params") or {}, sort_keys=True))


def families() -> list[str]:
    return list(_core.families())


def generate(family: str, count: int, seed: int) -> list[Scenario]:
    """``count`` scenarios of ``family`` from ``seed`` (deterministic, solvable, with optimum)."""
    if count <= 0:
        raise ScenarioError(f"--count must be >= 1, got {count}")
    if seed < 0 or seed >= 2**64:
        raise ScenarioError(f"--seed must be a whole number from 0 to 2^64 - 1, got {seed}")
    return [Scenario._from_core(c) for c in _core.generate(family, int(seed), int(count))]


def resolve_sets(sets: Sequence[str], count: int = 200, seed: int = 0) -> list[Item]:
    """The scenarios of every SET, in order."""
    items: list[Item] = []
    fams = families()
    for s in sets:
        p = Path(s)
        if p.is_dir():
            files = sorted(q for q in p.iterdir() if q.suffix.lower() in (".yaml", ".yml", ".json"))
            if not files:
                raise ScenarioError(f"{s}: no .yaml/.json scenario files in this directory")
            items.extend(_file_item(q) for q in files)
        elif p.is_file():
            items.append(_file_item(p))
        elif s in fams:
            for sc in generate(s, count, seed):
                b = sc.to_dict()["benchmark"]
                items.append(make_item(sc.name, s, sc, b["seed"], b["index"]))
        elif s == "bundled":
            items.extend(make_item(n, "bundled", load(n)) for n in bundled_names())
        elif s.startswith("bundled:") or s in bundled_names():
            n = s.split(":", 1)[-1]
            items.append(make_item(n, "bundled", load(n)))
        else:
            import difflib

            names = fams + ["bundled"] + bundled_names()
            close = difflib.get_close_matches(s, names, n=1)
            hint = f" (did you mean `{close[0]}`?)" if close else f"; families: {', '.join(fams)}"
            raise ScenarioError(f"{s}: not a scenario file, directory, bundled scenario or family{hint}")
    return items


def _file_item(p: Path) -> Item:
    sc = load(p)
    b = sc.to_dict().get("benchmark") or {}
    return make_item(str(p), b.get("family", "file"), sc, b.get("seed"), b.get("index"))


def check_planners(names: Sequence[str]) -> list[str]:
    known = all_planners()
    out = []
    for n in names:
        if n == "all":
            out.extend(known)
        elif n == "apf":
            out.extend(apf_planners())
        elif n in known:
            out.append(n)
        else:
            import difflib

            close = difflib.get_close_matches(n, known, n=1)
            hint = f" (did you mean `{close[0]}`?)" if close else f"; planners: {', '.join(known)}"
            raise ScenarioError(f"unknown planner `{n}`{hint}")
    return list(dict.fromkeys(out))


def wilson(successes: int, n: int, z: float = 1.959964) -> tuple[float, float]:
    """Wilson score interval of a binomial proportion (95 % by default)."""
    if n == 0:
        return (0.0, 1.0)
    p = successes / n
    d = 1 + z * z / n
    centre = (p + z * z / (2 * n)) / d
    half = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / d
    lo = 0.0 if successes == 0 else min(p, max(0.0, centre - half))
    hi = 1.0 if successes == n else max(p, min(1.0, centre + half))
    return (lo, hi)


# -- running -------------------------------------------------------------------------------

def _row(item: Item, planner: str, status: str, path: np.ndarray | None, secs: float, steps: int = 0,
         escapes: int = 0, min_clearance: float | None = None) -> dict[str, Any]:
    opt, upper = item.optimal_length, item.optimal_upper
    row: dict[str, Any] = dict.fromkeys(COLUMNS, "")
    row.update(scenario=item.id, family=item.family, seed="" if item.seed is None else item.seed,
               index="" if item.index is None else item.index, planner=planner, status=status,
               reached=status == "reached", collision=status == "collision", steps=steps, escapes=escapes,
               optimal_length=_num(opt), optimal_upper=_num(upper), compute_time_s=secs,
               params=item.params)
    if path is not None and len(path) > 0:
        m = _core.path_metrics(item.scenario._core, np.ascontiguousarray(path, dtype=np.float64))
        row.update(path_length=m["path_length"], min_clearance=_num(m["min_clearance"] if min_clearance is None else min_clearance),
                   mean_clearance=_num(m["mean_clearance"]), heading_change_per_length=m["heading_change_per_length"],
                   max_curvature=m["max_curvature"])
        if status == "reached" and opt:
            # An APF run stops within the goal tolerance: the optimum runs to the goal itself,
            # so the ratio counts the last leg too.
            leg = float(np.linalg.norm(path[-1] - item.scenario.goal))
            row["length_ratio"] = (m["path_length"] + leg) / opt
    return row


def _num(v: Any) -> Any:
    return "" if v is None or (isinstance(v, float) and not math.isfinite(v)) else v


def run_apf(items: Sequence[Item], planner: str, jobs: int) -> list[dict[str, Any]]:
    results = plan_many([it.scenario for it in items], planner, jobs=jobs)
    return [_row(it, planner, r.status, r.path, r.compute_time_s, r.steps, len(r.escapes),
                 r.min_clearance if it.scenario.moving else None) for it, r in zip(items, results)]


def run_grid(item: Item, planner: str) -> dict[str, Any]:
    path, secs = _core.grid_astar(item.scenario._core, planner == "astar-smooth")
    if path is None:
        return _row(item, planner, "failed", None, secs)
    ok = _core.path_metrics(item.scenario._core, path)["collision_free"]
    return _row(item, planner, "reached" if ok else "collision", path, secs, steps=len(path) - 1)


def run_ompl(item: Item, planner: str, time_limit: float = 0.1) -> dict[str, Any]:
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
        return _row(item, planner, "failed", None, secs)
    p = ss.getSolutionPath()
    path = np.array([[p.getState(i)[0], p.getState(i)[1]] for i in range(p.getStateCount())])
    ok = _core.path_metrics(core, path)["collision_free"]
    return _row(item, planner, "reached" if ok else "collision", path, secs, steps=len(path) - 1)


def run_chunk(items: Sequence[Item], planner: str, jobs: int) -> list[dict[str, Any]]:
    if planner in GRID_PLANNERS:
        return [run_grid(it, planner) for it in items]
    if planner in OMPL_PLANNERS:
        return [run_ompl(it, planner) for it in items]
    return run_apf(items, planner, jobs)


def _abs_dir(d: str | None) -> str | None:
    return None if d is None else str(Path(d).resolve())


def _dask_task(payload: list[tuple[Any, ...]], planner: str) -> list[dict[str, Any]]:
    """Runs on a Dask worker: scenarios travel as YAML text with their item fields, and the
    absolute directory their map files are read from (the workers must see those files)."""
    items = [Item(i, fam, Scenario.from_text(text, base_dir=base), seed, index, lo, hi, params)
             for i, fam, text, base, seed, index, lo, hi, params in payload]
    return run_chunk(items, planner, 1)


def sweep(
    items: Sequence[Item],
    planners: Sequence[str],
    output: str | os.PathLike[str] | None,
    jobs: int = 0,
    resume: bool = False,
    dask: str | None = None,
    chunk: int = 64,
    progress: Callable[[int, int], Any] | None = None,
) -> list[dict[str, Any]]:
    """Run every planner on every item, streaming rows to ``output`` (CSV) as chunks finish.
    With ``resume``, runs already in ``output`` are skipped. Returns all rows (old and new)."""
    planners = check_planners(planners)
    skipped = [p for p in planners if p in OMPL_PLANNERS and not ompl_available()]
    planners = [p for p in planners if p not in skipped]
    done: dict[tuple[str, str], dict[str, Any]] = {}
    out = Path(output) if output else None
    partial = out.with_name(out.name + ".partial.csv") if out is not None and out.suffix.lower() == ".parquet" else None
    if out is not None and (out.exists() or (partial is not None and partial.exists())):
        if not resume:
            raise ScenarioError(f"{out}: exists (or an interrupted sweep left {partial or out}); use --resume to continue it or choose another file")
        done = {(r["scenario"], r["planner"]): r for r in read_rows(out if out.exists() or partial is None else partial)}
    todo = [(p, [it for it in items if (it.id, p) not in done]) for p in planners]
    total = sum(len(v) for _, v in todo)
    rows = list(done.values())
    writer = _RowWriter(out) if out is not None else None
    finished = 0
    try:
        tasks = [(p, its[i:i + chunk]) for p, its in todo for i in range(0, len(its), chunk)]
        if dask:
            results = _run_dask(tasks, dask)
        else:
            results = ((p, run_chunk(c, p, jobs)) for p, c in tasks)
        for _, new in results:
            rows.extend(new)
            if writer is not None:
                writer.write(new)
            finished += len(new)
            if progress is not None:
                progress(finished, total)
    finally:
        if writer is not None:
            writer.close()
    sweep.skipped = skipped  # type: ignore[attr-defined]
    return rows


def _run_dask(tasks: list[tuple[str, list[Item]]], address: str) -> Iterator[tuple[str, list[dict[str, Any]]]]:
    try:
        from dask.distributed import Client, LocalCluster, as_completed
    except ImportError:
        raise ScenarioError("--dask needs dask[distributed]: pip install 'dask[distributed]'") from None
    cluster = None
    if address.startswith("local:"):
        n = int(address.split(":", 1)[1] or "2")
        cluster = LocalCluster(n_workers=n, threads_per_worker=1, processes=True, dashboard_address=None)
        client = Client(cluster)
    else:
        client = Client(address)
    try:
        futures = {}
        for p, c in tasks:
            payload = [(it.id, it.family, it.scenario.to_yaml(), _abs_dir(it.scenario.base_dir), it.seed, it.index,
                        it.optimal_length, it.optimal_upper, it.params) for it in c]
            futures[client.submit(_dask_task, payload, p, pure=False)] = p
        for fut in as_completed(futures):
            yield futures[fut], fut.result()
    finally:
        client.close()
        if cluster is not None:
            cluster.close()


class _RowWriter:
    """Appends rows to a CSV file and flushes after every chunk, so an interrupted sweep
    loses at most the chunk in flight. A ``.parquet`` target is streamed to
    ``<target>.partial.csv`` and converted when the sweep completes."""

    def __init__(self, target: Path) -> None:
        self.target = target
        self.parquet = target.suffix.lower() == ".parquet"
        if self.parquet:
            try:
                import pyarrow  # noqa: F401
            except ImportError:
                raise ScenarioError(f"{target}: writing Parquet needs pyarrow (pip install pyarrow); use a .csv") from None
        self.csv_path = target.with_name(target.name + ".partial.csv") if self.parquet else target
        if self.parquet and target.exists() and not self.csv_path.exists():
            _write_csv(self.csv_path, read_rows(target))
        new = not self.csv_path.exists()
        target.parent.mkdir(parents=True, exist_ok=True)
        self.f = open(self.csv_path, "a", newline="", encoding="utf-8")
        self.w = csv.DictWriter(self.f, fieldnames=COLUMNS)
        if new:
            self.w.writeheader()
            self.f.flush()
        self.completed = False

    def write(self, rows: Iterable[dict[str, Any]]) -> None:
        self.w.writerows(rows)
        self.f.flush()
        os.fsync(self.f.fileno())

    def close(self) -> None:
        self.f.close()
        if self.parquet:
            import pyarrow as pa
            import pyarrow.parquet as pq

            from ._io import atomic_path

            rows = read_rows(self.csv_path)
            table = pa.Table.from_pylist([{k: ("" if r[k] is None else str(r[k])) for k in COLUMNS} for r in rows])
            with atomic_path(self.target) as tmp:
                pq.write_table(table, tmp)
            self.csv_path.unlink()


def _write_csv(path: Path, rows: list[dict[str, Any]]) -> None:
    with open(path, "w", newline="", encoding="utf-8") as f:
        w = csv.DictWriter(f, fieldnames=COLUMNS)
        w.writeheader()
        w.writerows(rows)


def read_rows(path: str | os.PathLike[str]) -> list[dict[str, Any]]:
    """Rows of a results file (CSV or Parquet), values as strings."""
    path = Path(path)
    if path.suffix.lower() == ".parquet":
        partial = path.with_name(path.name + ".partial.csv")
        if partial.exists():
            return read_rows(partial)
        import pyarrow.parquet as pq

        return [{k: str(v) for k, v in r.items()} for r in pq.read_table(path).to_pylist()]
    with open(path, newline="", encoding="utf-8") as f:
        rows = list(csv.DictReader(f))
    if rows and set(rows[0]) != set(COLUMNS):
        raise ScenarioError(f"{path}: not an apfplan results file (columns differ)")
    return rows


# -- summary ---------------------------------------------------------------------------------

def _f(v: Any) -> float | None:
    try:
        x = float(v)
    except (TypeError, ValueError):
        return None
    return x if math.isfinite(x) else None


def summarize(rows: Iterable[dict[str, Any]]) -> list[dict[str, Any]]:
    """Per planner × family: runs, success rate with its Wilson 95 % interval, collisions,
    median length ratio (reached runs), median min clearance, median compute time."""
    groups: dict[tuple[str, str], list[dict[str, Any]]] = {}
    for r in rows:
        groups.setdefault((str(r["planner"]), str(r["family"])), []).append(r)
    order = {p: i for i, p in enumerate(all_planners())}
    out = []
    for (planner, family), rs in sorted(groups.items(), key=lambda kv: (kv[0][1], order.get(kv[0][0], 99), kv[0][0])):
        n = len(rs)
        ok = sum(str(r["reached"]) in ("True", "true", "1") for r in rs)
        lo, hi = wilson(ok, n)
        med = lambda key, only_ok=False: _median([_f(r[key]) for r in rs if not only_ok or str(r["reached"]) in ("True", "true", "1")])
        out.append(dict(planner=planner, family=family, runs=n, reached=ok, success=ok / n if n else 0.0,
                        ci_low=lo, ci_high=hi, collisions=sum(str(r["collision"]) in ("True", "true", "1") for r in rs),
                        median_length_ratio=med("length_ratio", True), median_min_clearance=med("min_clearance", True),
                        median_time_s=med("compute_time_s")))
    return out


def _median(xs: list[float | None]) -> float | None:
    v = [x for x in xs if x is not None]
    return statistics.median(v) if v else None


def _fmt(x: float | None, spec: str) -> str:
    return "–" if x is None else format(x, spec)


def _time(x: float | None) -> str:
    if x is None:
        return "–"
    return f"{x * 1e6:.0f} µs" if x < 1e-3 else f"{x * 1e3:.2f} ms" if x < 1 else f"{x:.2f} s"


def summary_markdown(summary: list[dict[str, Any]]) -> str:
    lines = ["| family | planner | runs | success (95 % CI) | collisions | median length / optimum | median min clearance | median time |",
             "|---|---|---|---|---|---|---|---|"]
    for s in summary:
        lines.append(f"| {s['family']} | {s['planner']} | {s['runs']} | {100 * s['success']:.1f} % "
                     f"({100 * s['ci_low']:.1f}–{100 * s['ci_high']:.1f}) | {s['collisions']} | "
                     f"{_fmt(s['median_length_ratio'], '.3f')} | {_fmt(s['median_min_clearance'], '.3f')} | {_time(s['median_time_s'])} |")
    return "\n".join(lines) + "\n"


def print_summary(summary: list[dict[str, Any]]) -> None:
    from rich.console import Console
    from rich.table import Table

    t = Table(title="benchmark summary (success with Wilson 95 % interval)")
    for col in ("family", "planner", "runs", "success", "95 % CI", "collisions", "length / opt", "min clearance", "time"):
        t.add_column(col, justify="left" if col in ("family", "planner") else "right")
    for s in summary:
        t.add_row(s["family"], s["planner"], str(s["runs"]), f"{100 * s['success']:.1f} %",
                  f"{100 * s['ci_low']:.1f}–{100 * s['ci_high']:.1f}", str(s["collisions"]),
                  _fmt(s["median_length_ratio"], ".3f"), _fmt(s["median_min_clearance"], ".3f"), _time(s["median_time_s"]))
    Console(width=140).print(t)


def report(results: str | os.PathLike[str], outdir: str | os.PathLike[str]) -> Path:
    """Plots (success with intervals, length-ratio and compute-time box plots) and a markdown
    summary of a results file; returns the markdown path."""
    from .plotting import _pyplot, save

    rows = read_rows(results)
    if not rows:
        raise ScenarioError(f"{results}: no rows")
    summary = summarize(rows)
    out = Path(outdir)
    out.mkdir(parents=True, exist_ok=True)
    plt = _pyplot()
    fams = sorted({s["family"] for s in summary})
    planners = [p for p in all_planners() if any(s["planner"] == p for s in summary)]
    planners += sorted({s["planner"] for s in summary} - set(planners))
    width = 0.8 / max(1, len(planners))
    fig, ax = plt.subplots(figsize=(max(8, 1.6 * len(fams) + 3), 4.5), dpi=100)
    for j, p in enumerate(planners):
        xs, ys, err = [], [], [[], []]
        for i, f in enumerate(fams):
            s = next((s for s in summary if s["planner"] == p and s["family"] == f), None)
            if s:
                xs.append(i + (j - len(planners) / 2 + 0.5) * width)
                ys.append(100 * s["success"])
                err[0].append(100 * (s["success"] - s["ci_low"]))
                err[1].append(100 * (s["ci_high"] - s["success"]))
        ax.bar(xs, ys, width, yerr=err, capsize=2, label=p)
    ax.set_xticks(range(len(fams)), fams)
    ax.set_ylabel("success rate (%) with Wilson 95 % CI")
    ax.set_ylim(0, 105)
    ax.legend(fontsize=7, ncol=3)
    fig.tight_layout()
    save(fig, str(out / "success.png"))
    for key, fname, ylabel, log in (("length_ratio", "length_ratio.png", "path length / optimum (reached runs)", False),
                                    ("compute_time_s", "compute_time.png", "compute time (s)", True)):
        fig, axes = plt.subplots(1, len(fams), figsize=(max(8, 3 * len(fams)), 4.2), dpi=100, squeeze=False)
        for ax, f in zip(axes[0], fams):
            data, labels = [], []
            for p in planners:
                v = [_f(r[key]) for r in rows if r["planner"] == p and r["family"] == f
                     and (key != "length_ratio" or str(r["reached"]) in ("True", "true", "1"))]
                v = [x for x in v if x is not None and (not log or x > 0)]
                if v:
                    data.append(v)
                    labels.append(p)
            if data:
                ax.boxplot(data, showfliers=False)
                ax.set_xticks(range(1, len(labels) + 1), labels, rotation=60, fontsize=7)
            if log:
                ax.set_yscale("log")
            ax.set_title(f)
        axes[0][0].set_ylabel(ylabel)
        fig.tight_layout()
        save(fig, str(out / fname))
    md = out / "summary.md"
    from ._io import write_text

    write_text(md, summary_markdown(summary))
    return md
