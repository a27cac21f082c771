"""The benchmark harness: planners × scenario sets → one row per run, streamed to disk.

A SET is a scenario file, a directory of them, a bundled scenario name (``bundled`` for all of
them, ``bundled:NAME`` for one whose name is also a family), or a generated family
(``random``, ``gnron``, ``u-trap``, ``narrow-gap``, ``lattice``; ``--count`` scenarios from
``--seed``). Planners are the APF presets and the baselines ``astar``, ``astar-smooth``
(8-connected grid A* with octile costs, without and with shortcut smoothing; in the core) and
``rrtconnect``, ``rrtstar`` (OMPL, ``pip install apfplan[baselines]``), all judged by the same
exact validity checks.

The parts: :mod:`.sets` (scenario sets, generation, planner names), :mod:`.runners` (the
runs, the baselines, Dask, :func:`sweep`), :mod:`.store` (CSV/Parquet streaming, locking,
resume), :mod:`.summary`, :mod:`.report` and :mod:`.ompl_log` (OMPL benchmark logs for
Planner Arena).
"""

from .ompl_log import log_paths, smoothness, write_ompl_logs
from .report import report
from .runners import SweepResult, dask_workers, run_apf, run_chunk, run_grid, run_ompl, sweep
from .sets import (
    GRID_PLANNERS,
    OMPL_PLANNERS,
    Item,
    all_planners,
    apf_planners,
    check_planners,
    families,
    generate,
    iter_generate,
    make_item,
    ompl_available,
    resolve_sets,
)
from .store import COLUMNS, TIMING_COLUMNS, ResultsStore, parse_results, read_rows, write_parquet
from .summary import format_time, format_value, print_summary, summarize, summary_markdown, wilson

__all__ = [
    "COLUMNS",
    "GRID_PLANNERS",
    "OMPL_PLANNERS",
    "TIMING_COLUMNS",
    "Item",
    "log_paths",
    "smoothness",
    "write_ompl_logs",
    "ResultsStore",
    "SweepResult",
    "all_planners",
    "apf_planners",
    "check_planners",
    "dask_workers",
    "families",
    "format_time",
    "format_value",
    "generate",
    "iter_generate",
    "make_item",
    "ompl_available",
    "parse_results",
    "print_summary",
    "read_rows",
    "report",
    "resolve_sets",
    "run_apf",
    "run_chunk",
    "run_grid",
    "run_ompl",
    "summarize",
    "summary_markdown",
    "sweep",
    "wilson",
    "write_parquet",
]
