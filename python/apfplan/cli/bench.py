"""``apfplan bench``: planners × scenario sets → results and a summary; ``bench report``."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from ..planning import DEFAULT_PERSONAL_SPACE
from ._common import EXIT_OK, UsageError, bounded_float, check_results_output, count_type, dask_address, jobs_type, planners, safe, seed


def add_parser(sub: argparse._SubParsersAction) -> None:
    q = sub.add_parser("bench", help="planners x scenario sets -> results.csv and a summary (`bench report RESULTS -o DIR` for plots)")
    q.add_argument("sets", nargs="+", metavar="SET", help="scenario file, directory, bundled name, `bundled`, or a family")
    q.add_argument("--planner", "-p", type=planners, default=["apf"], metavar="P1,P2",
                   help="presets and baselines (astar, astar-smooth, rrtconnect, rrtstar); `apf` = all presets, `all` = everything")
    q.add_argument("--count", type=count_type, default=200, help="scenarios per generated family (default 200, at most 10^6)")
    q.add_argument("--seed", type=seed, default=0)
    q.add_argument("--jobs", "-j", type=jobs_type, default=0, help="threads for the APF plans (0: all cores)")
    q.add_argument("-o", "--output", help="results.csv or results.parquet (rows are written as runs finish); "
                                           "with `bench report`: the directory for plots and summary.md")
    q.add_argument("-O", "--report-dir", dest="report_dir", help="with `bench report`: directory for plots and summary.md (the same as -o)")
    q.add_argument("--ompl-log", dest="ompl_log", metavar="DIR",
                   help="also write OMPL benchmark logs, one per scenario, into DIR (ompl_benchmark_statistics -> Planner Arena)")
    q.add_argument("--resume", action="store_true", help="continue an interrupted sweep in --output")
    q.add_argument("--personal-space", type=bounded_float("--personal-space", 0, 1e6), default=DEFAULT_PERSONAL_SPACE, metavar="R",
                   help=f"personal-space radius of the crowd columns (intrusion_time, intrusion_fraction; default {DEFAULT_PERSONAL_SPACE:g})")
    q.add_argument("--dask", metavar="ADDRESS", type=dask_address, help="run on a Dask cluster (scheduler address, or local:N)")
    q.set_defaults(run=run)


def run(args: argparse.Namespace) -> int:
    from .. import bench as harness

    if args.sets[0] == "report":
        if len(args.sets) != 2:
            raise UsageError("usage: apfplan bench report RESULTS -o DIR")
        outdir = args.output or args.report_dir
        if outdir and Path(outdir).exists() and not Path(outdir).is_dir():
            raise UsageError(f"{'-o' if args.output else '-O'} {safe(outdir)}: not a directory (the report is plots and summary.md in a directory)")
        if not outdir:
            raise UsageError("bench report needs -o DIR")
        md = harness.report(args.sets[1], outdir)
        print(f"wrote {safe(md)} and the plots beside it")
        return EXIT_OK
    check_results_output(args)
    planners_ = harness.check_planners(args.planner)
    items = harness.resolve_sets(args.sets, count=args.count, seed=args.seed)
    if args.ompl_log and not args.resume:
        taken = [p for p in harness.log_paths(({"scenario": it.id} for it in items), args.ompl_log) if p.exists()]
        if taken:
            raise UsageError(f"--ompl-log {args.ompl_log}: {safe(taken[0])} exists (use another directory, or --resume to rewrite it)")
    if not harness.ompl_available() and any(p in harness.OMPL_PLANNERS for p in planners_):
        print("note: OMPL is not installed (pip install 'apfplan[baselines]'): rrtconnect and rrtstar are skipped", file=sys.stderr)
    from rich.console import Console
    from rich.progress import BarColumn, Progress, TextColumn, TimeRemainingColumn

    err = Console(stderr=True)
    with Progress(TextColumn("sweep"), BarColumn(), TextColumn("{task.completed}/{task.total} runs"), TimeRemainingColumn(),
                  transient=True, console=err, disable=not err.is_terminal) as bar:
        task = bar.add_task("sweep", total=None)
        result = harness.sweep(items, planners_, args.output, jobs=args.jobs, resume=args.resume, dask=args.dask,
                               progress=lambda i, n: bar.update(task, completed=i, total=n), personal_space=args.personal_space)
    harness.print_summary(harness.summarize(result.rows))
    if args.output:
        print(f"{len(result.rows)} rows in {safe(args.output)}")
    if args.ompl_log:
        logs = harness.write_ompl_logs(result.rows, args.ompl_log, seed=args.seed)
        print(f"{len(logs)} OMPL benchmark logs in {safe(args.ompl_log)}")
    return EXIT_OK
