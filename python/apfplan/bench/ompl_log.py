"""OMPL benchmark log files from a sweep's rows (``apfplan bench ... --ompl-log DIR``).

One log per scenario, in the text format that OMPL's ``Benchmark::saveResultsToFile`` writes
and its ``ompl_benchmark_statistics.py`` reads into the SQLite database Planner Arena opens
(the format is documented in OMPL's "How to benchmark planners", section "Benchmark logfile
format"; the script itself ships in the ``ompl`` wheel as ``ompl/_benchmark_statistics.py``).
Every planner of the sweep is one planner entry with one run per row: ``time``, ``solved``,
``status`` (an enum of the catalogue's statuses), ``solution length``, ``solution clearance``,
``solution smoothness`` (OMPL's ``PathGeometric::smoothness``, computed on the path as
planned), ``length ratio`` to the exact optimum, ``steps`` and ``escapes``. A missing value
is written empty, which the script stores as NULL.
"""

from __future__ import annotations

import math
import os
import platform
import re
import time
from collections.abc import Iterable, Sequence
from pathlib import Path
from typing import Any

from .. import __version__
from .._io import atomic_path
from ..catalogue import STATUSES

Row = dict[str, Any]

#: The run properties of every planner entry: (name, OMPL type, row column).
PROPERTIES: tuple[tuple[str, str, str], ...] = (
    ("time", "REAL", "compute_time_s"),
    ("solved", "BOOLEAN", "reached"),
    ("status", "ENUM", "status"),
    ("solution length", "REAL", "path_length"),
    ("solution clearance", "REAL", "min_clearance"),
    ("solution smoothness", "REAL", "smoothness"),
    ("length ratio", "REAL", "length_ratio"),
    ("steps", "INTEGER", "steps"),
    ("escapes", "INTEGER", "escapes"),
)


#: The status of a baseline's row that found no path (the baselines have no other).
FAILED = "failed"

#: Statuses of the baselines' rows, after the core's catalogue.
BASELINE_STATUSES = (FAILED,)


def statuses(rows: Iterable[Row] = ()) -> list[str]:
    """The status enum's values in order: the core's catalogue, the baselines' ``failed``,
    then any other status in ``rows`` (sorted). Planner Arena's database keeps one ``status``
    enum, so every log of a sweep is written with the same list."""
    known = [*STATUSES, *BASELINE_STATUSES]
    return known + sorted({str(r["status"]) for r in rows} - set(known))


def log_names(scenarios: Iterable[str]) -> dict[str, str]:
    """A file name per scenario id (first-seen order): characters other than letters, digits,
    ``.``, ``_`` and ``-`` replaced by ``_``, ``.log`` appended, and a ``-2``, ``-3`` … where two
    ids would share a name."""
    names: dict[str, str] = {}
    used: set[str] = set()
    for s in scenarios:
        if s in names:
            continue
        stem = re.sub(r"[^A-Za-z0-9._-]+", "_", s).strip("._")[:200] or "scenario"
        name, k = stem, 1
        while name.lower() in used:
            k += 1
            name = f"{stem}-{k}"
        used.add(name.lower())
        names[s] = name + ".log"
    return names


def log_paths(rows: Iterable[Row], outdir: str | os.PathLike[str]) -> list[Path]:
    """Where :func:`write_ompl_logs` writes, one path per scenario (in first-seen order)."""
    return [Path(outdir) / n for n in log_names(str(r["scenario"]) for r in rows).values()]


def write_ompl_logs(rows: Sequence[Row], outdir: str | os.PathLike[str], *, seed: int = 0) -> list[Path]:
    """Write one OMPL benchmark log per scenario of ``rows`` into ``outdir`` (created if
    missing; each file written atomically); return the paths written."""
    out = Path(outdir)
    out.mkdir(parents=True, exist_ok=True)
    by_scenario: dict[str, list[Row]] = {}
    for r in rows:
        by_scenario.setdefault(str(r["scenario"]), []).append(r)
    enum = statuses(rows)
    names = log_names(by_scenario)
    written = []
    for scenario, group in by_scenario.items():
        path = out / names[scenario]
        with atomic_path(path) as tmp:
            tmp.write_text(log_text(scenario, group, seed=seed, enum=enum), encoding="utf-8")
        written.append(path)
    return written


def log_text(scenario: str, rows: Sequence[Row], *, seed: int = 0, enum: Sequence[str] | None = None) -> str:
    """The OMPL log of one scenario's rows (``enum``: the status values, by default
    :func:`statuses` of these rows)."""
    enum = list(enum) if enum is not None else statuses(rows)
    planners: dict[str, list[Row]] = {}
    for r in rows:
        planners.setdefault(str(r["planner"]), []).append(r)
    total = sum(_float(r.get("compute_time_s")) or 0.0 for r in rows)
    runs = max((len(v) for v in planners.values()), default=0)
    family = rows[0].get("family", "") if rows else ""
    lines = [
        f"apfplan version {__version__}",
        f"Experiment {scenario}",
        "1 experiment properties",
        f"family TEXT = {family or 'file'}",
        f"Running on {platform.node() or 'localhost'}",
        f"Starting at {time.strftime('%Y-%m-%d %H:%M:%S')}",
        "<<<|",
        f"apfplan bench, scenario {scenario}: every planner once on the same start, goal and world.",
        "|>>>",
        "<<<|",
        f"{platform.machine()} {platform.processor() or ''} ({os.cpu_count()} cores)".strip(),
        "|>>>",
        f"{seed} is the random seed",
        "0 seconds per run",
        "0 MB per run",
        f"{runs} runs per planner",
        f"{_fmt(total)} seconds spent to collect the data",
        "1 enum types",
        "|".join(["status", *enum]),
        f"{len(planners)} planners",
    ]
    for name, group in planners.items():
        lines += [name, "0 common properties", f"{len(PROPERTIES)} properties for each run"]
        lines += [f"{prop} {kind}" for prop, kind, _ in PROPERTIES]
        lines.append(f"{len(group)} runs")
        lines += ["".join(f"{_value(r, column, kind, enum)}; " for _, kind, column in PROPERTIES) for r in group]
        lines.append(".")
    return "\n".join(lines) + "\n"


def smoothness(path: Any) -> float:
    """OMPL's ``PathGeometric::smoothness`` of a polyline: the sum over its interior points of
    the squared discrete curvature 2·(π − angle)/(a + b), where a and b are the lengths of the
    segments meeting there (points whose angle is undefined — a repeated point, a full
    reversal — are skipped, as OMPL does). Resolution-dependent, like OMPL's: compare it
    between planners on the same scene, not across scenes."""
    import numpy as np

    p = np.asarray(path, dtype=np.float64)
    if len(p) < 3:
        return 0.0
    a = np.linalg.norm(p[1:-1] - p[:-2], axis=1)
    b = np.linalg.norm(p[2:] - p[1:-1], axis=1)
    c = np.linalg.norm(p[2:] - p[:-2], axis=1)
    with np.errstate(divide="ignore", invalid="ignore"):
        cos = (a * a + b * b - c * c) / (2.0 * a * b)
        ok = (cos > -1.0) & (cos < 1.0)
        k = 2.0 * (math.pi - np.arccos(np.where(ok, cos, 0.0))) / (a + b)
    return float(np.sum(np.where(ok, k * k, 0.0)))


def _value(row: Row, column: str, kind: str, enum: Sequence[str]) -> str:
    v = row.get(column, "")
    if kind == "ENUM":
        return str(enum.index(v)) if v in enum else ""
    if kind == "BOOLEAN":
        return "1" if v is True or str(v) == "True" else "0"
    if kind == "INTEGER":
        f = _float(v)
        return "" if f is None else str(int(f))
    f = _float(v)
    return "" if f is None else _fmt(f)


def _float(v: Any) -> float | None:
    try:
        f = float(v)
    except (TypeError, ValueError):
        return None
    return f if math.isfinite(f) else None


def _fmt(v: float) -> str:
    return repr(float(v))
