"""``apfplan plan``: plan a scenario and report its status."""

from __future__ import annotations

import argparse
import json
from typing import TYPE_CHECKING

from ._common import (
    EXIT_NOT_REACHED,
    EXIT_OK,
    distinct_outputs,
    load_scenario,
    preset_names,
    refuse_inputs,
    safe,
    scenario_args,
    scenario_inputs,
    write_path,
)

if TYPE_CHECKING:
    from ..planning import PlanResult
    from ..scenario import Scenario


def add_parser(sub: argparse._SubParsersAction) -> None:
    q = sub.add_parser("plan", help="plan a scenario and report its status")
    scenario_args(q)
    q.add_argument("--planner", "-p", help="preset (`apfplan examples --planners` lists them): " + ", ".join(preset_names()))
    q.add_argument("--json", action="store_true", help="print one JSON object")
    q.add_argument("-o", "--output", help="write the path to a .json or .csv file")
    q.add_argument("--repro", metavar="FILE.yaml",
                   help="write the scenario with every planner parameter resolved, to rerun this exact plan")
    q.set_defaults(run=run)


def run(args: argparse.Namespace) -> int:
    from .._io import write_text
    from ..planning import plan

    distinct_outputs([("-o", args.output), ("--repro", args.repro)])
    sc = load_scenario(args)
    for target in (args.output, args.repro):
        if target:
            refuse_inputs(target, scenario_inputs(sc))
    r = plan(sc, planner=args.planner)
    if args.output:
        write_path(args.output, r)
    if args.repro:
        write_text(args.repro, f"# reproduction: apfplan plan {args.repro}  (status was {r.status})\n" + sc.reproduction(args.planner))
    if args.json:
        print(json.dumps(r.to_dict(include_path=False), allow_nan=False))
    else:
        from rich.markup import escape

        from ._common import clearance_text, console

        c = console(soft_wrap=True)
        colour = "green" if r.reached else "red"
        c.print(f"[bold]{escape(safe(sc.name))}[/bold] with [bold]{escape(safe(r.planner))}[/bold]: [{colour}]{r.status}[/{colour}]", highlight=False)
        c.print(f"  steps {r.steps}, path length {r.path_length:.2f}, min clearance {clearance_text(r.min_clearance)}, "
                f"distance to goal {r.final_goal_distance:.2f}, escapes {len(r.escapes)}, {r.compute_time_s * 1e3:.3f} ms")
        if r.collision:
            c.print(f"  {collision_line(sc, r)}")
    return EXIT_OK if r.reached else EXIT_NOT_REACHED



def collision_line(sc: Scenario, r: PlanResult) -> str:
    """Where a plan collided, in one line: what it hit (the bounds with their corners), the
    step, the world time and the robot's centre."""
    hit = r.collision
    assert hit is not None
    x, y = hit.point
    return f"collided with {r.collision_text(sc)} at step {hit.step} (t = {hit.time:.3f} s), robot at ({x:.3f}, {y:.3f})"
