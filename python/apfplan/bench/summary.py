"""Summaries of results: success with Wilson intervals, medians, markdown and terminal tables."""

from __future__ import annotations

import math
import statistics
from collections.abc import Iterable
from typing import Any

from .sets import all_planners

TRUE = ("True", "true", "1")


def is_true(value: Any) -> bool:
    """A results-file flag (a bool, or its text in a CSV) as a bool."""
    return str(value) in TRUE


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
        ok = sum(is_true(r["reached"]) for r in rs)
        lo, hi = wilson(ok, n)
        def med(key: str, only_ok: bool = False, rs: list[dict[str, Any]] = rs) -> float | None:
            return _median([_f(r[key]) for r in rs if not only_ok or is_true(r["reached"])])
        out.append(dict(planner=planner, family=family, runs=n, reached=ok, success=ok / n if n else 0.0,
                        ci_low=lo, ci_high=hi, collisions=sum(is_true(r["collision"]) for r in rs),
                        median_length_ratio=med("length_ratio", True), median_min_clearance=med("min_clearance", True),
                        median_time_s=med("compute_time_s")))
    return out


def _median(xs: list[float | None]) -> float | None:
    v = [x for x in xs if x is not None]
    return statistics.median(v) if v else None


def format_value(x: float | None, spec: str) -> str:
    """``x`` formatted with ``spec``, or a dash for a missing value."""
    return "–" if x is None else format(x, spec)


def format_time(x: float | None) -> str:
    """Seconds in µs, ms or s."""
    if x is None:
        return "–"
    return f"{x * 1e6:.0f} µs" if x < 1e-3 else f"{x * 1e3:.2f} ms" if x < 1 else f"{x:.2f} s"


def summary_markdown(summary: list[dict[str, Any]]) -> str:
    lines = ["| family | planner | runs | success (95 % CI) | collisions | median length / optimum | median min clearance | median time |",
             "|---|---|---|---|---|---|---|---|"]
    for s in summary:
        lines.append(f"| {s['family']} | {s['planner']} | {s['runs']} | {100 * s['success']:.1f} % "
                     f"({100 * s['ci_low']:.1f}–{100 * s['ci_high']:.1f}) | {s['collisions']} | "
                     f"{format_value(s['median_length_ratio'], '.3f')} | {format_value(s['median_min_clearance'], '.3f')} | "
                     f"{format_time(s['median_time_s'])} |")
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
                  format_value(s["median_length_ratio"], ".3f"), format_value(s["median_min_clearance"], ".3f"), format_time(s["median_time_s"]))
    Console(width=140).print(t)
