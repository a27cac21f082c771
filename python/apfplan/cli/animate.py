"""``apfplan animate``: an animation of one or more plans (moving obstacles, virtual targets, clock)."""

from __future__ import annotations

import argparse
import math
from collections.abc import Sequence
from pathlib import Path
from typing import TYPE_CHECKING

from ..scenario import ScenarioError

if TYPE_CHECKING:
    from ..plotting import Run
    from ..scenario import Scenario

from ._common import (
    EXIT_OK,
    UsageError,
    check_terminated,
    fps,
    frame_size,
    load_scenario,
    planner_args,
    refuse_inputs,
    safe,
    scenario_args,
    scenario_inputs,
    seconds,
)


def add_parser(sub: argparse._SubParsersAction) -> None:
    q = sub.add_parser("animate", help="an animation of one or more plans (moving obstacles, virtual targets, clock)")
    scenario_args(q)
    planner_args(q, "animate", "in one animation")
    q.add_argument("--field", action="store_true", help="the first planner's potential under the scene, frame by frame")
    q.add_argument("--fps", type=fps, default=20, help="frames per second (default 20)")
    q.add_argument("--duration", type=seconds, default=10.0, metavar="SECONDS",
                   help="longest animation; longer runs are subsampled (default 10)")
    q.add_argument("--size", type=frame_size, default=(800, 640), metavar="WxH", help="frame size in pixels (default 800x640)")
    q.add_argument("-o", "--output", required=True, help="out.gif or out.mp4")
    q.set_defaults(run=run)


def check_duration(sc: Scenario, results: Sequence[Run]) -> None:
    """The run's world time must be a finite number of seconds (a huge ``time_step`` times the
    steps overflows): frame times are computed from it."""
    for r in results:
        end = (len(r.path) - 1) * r.time_step
        if not math.isfinite(end):
            raise ScenarioError(f"{sc.source or sc.name}: time_step: {r.steps} steps of {r.time_step:g} s do not make a finite "
                                "duration; give a smaller time_step")


def run(args: argparse.Namespace) -> int:
    from ..animation import WriterUnavailable, animate
    from ..planning import plan

    if Path(args.output).suffix.lower() not in (".gif", ".mp4"):
        raise UsageError(f"-o {args.output}: animations can be written as .gif or .mp4")
    sc = load_scenario(args)
    refuse_inputs(args.output, scenario_inputs(sc))
    names = list(dict.fromkeys(args.planner + args.compare)) or [None]
    results = [plan(sc, planner=n) for n in names]
    check_duration(sc, results)
    from rich.console import Console
    from rich.progress import BarColumn, Progress, TextColumn, TimeRemainingColumn

    # The progress bar goes to stderr, and only to a terminal: stdout stays the one result line.
    err = Console(stderr=True)
    try:
        with Progress(TextColumn("rendering {task.description}"), BarColumn(), TextColumn("{task.completed}/{task.total} frames"),
                      TimeRemainingColumn(), transient=True, console=err, disable=not err.is_terminal) as bar:
            task = bar.add_task(safe(Path(args.output).name), total=None)

            def progress(i: int, n: int) -> None:
                check_terminated()
                bar.update(task, completed=i + 1, total=n)

            n = animate(sc, results, args.output, fps=args.fps, max_seconds=args.duration, show_field=args.field,
                        size_px=args.size, progress=progress)
    except WriterUnavailable as e:
        raise UsageError(str(e)) from None
    print(f"wrote {safe(args.output)} ({n} frames at {args.fps} fps)")
    return EXIT_OK
