"""``apfplan import eth FILE``: a recorded crowd (ETH/UCY text format) as a scenario of
pedestrians following their recorded trajectories (see :mod:`apfplan.crowd`)."""

from __future__ import annotations

import argparse
import json
from pathlib import Path

from ._common import EXIT_OK, UsageError, bounded_float, length, refuse_inputs, safe, xy


def _positive(what: str) -> object:
    return bounded_float(what, 0, 1e12, open_lo=True)


def _time(what: str) -> object:
    return bounded_float(what, -1e12, 1e12)


def add_parser(sub: argparse._SubParsersAction) -> None:
    q = sub.add_parser(
        "import", help="import a recorded crowd (ETH/UCY text) as a scenario",
        description="Import a recorded crowd as a scenario: one moving disc per pedestrian following its samples "
                    "(motion kind trajectory, absent before its first and after its last sample). The ETH/UCY text "
                    "format has rows `frame id x y` (4 columns) or, in the original ETH obsmat.txt, "
                    "`frame id x z y vx vz vy` (8 columns; z and the velocities are ignored), whitespace- or "
                    "tab-separated; time is t = frame / FPS - FROM, or (frame - first frame) / FPS without --from.")
    q.add_argument("format", choices=("eth",), help="the file format: eth (ETH/UCY)")
    q.add_argument("file", help="the crowd file")
    q.add_argument("--fps", type=_positive("--fps"), required=True, help="frames per second of the file's frame numbers")
    q.add_argument("--radius", type=_positive("--radius"), default=0.3, help="pedestrian radius (default 0.3)")
    q.add_argument("--from", dest="t_from", type=_time("--from"), metavar="T", help="first time kept, in seconds (frame / fps); "
                   "the scene's t = 0 (default: the first row's time)")
    q.add_argument("--to", dest="t_to", type=_time("--to"), metavar="T", help="last time kept, in seconds (frame / fps)")
    q.add_argument("--start", type=xy, metavar="X,Y", help="robot start (default: across the scene's longer side, outside the data)")
    q.add_argument("--goal", type=xy, metavar="X,Y", help="robot goal (default: opposite the start)")
    q.add_argument("--robot-radius", type=length, default=0.3, help="robot radius (default 0.3)")
    q.add_argument("--margin", type=_positive("--margin"), default=2.0, help="workspace margin around the data (default 2)")
    q.add_argument("--time-step", type=_positive("--time-step"), default=0.1, help="seconds per planner step (default 0.1)")
    q.add_argument("--speed", type=_positive("--speed"), default=1.0, help="robot speed: the planner step is speed x time step (default 1)")
    q.add_argument("--name", help="scenario name (default: the file's stem)")
    q.add_argument("-o", "--output", required=True, help="the scenario file to write (.yaml, .yml or .json)")
    q.set_defaults(run=run)


def run(args: argparse.Namespace) -> int:
    from .._io import write_text
    from ..crowd import crowd_yaml, read_eth
    from ..scenario import Scenario

    if args.t_from is not None and args.t_to is not None and args.t_to < args.t_from:
        raise ValueError(f"--to {args.t_to:g} is before --from {args.t_from:g}")
    suffix = Path(args.output).suffix.lower()
    if suffix not in (".yaml", ".yml", ".json"):
        raise UsageError(f"-o {safe(args.output)}: a scenario can be written as .yaml, .yml or .json")
    refuse_inputs(args.output, [args.file])
    crowd = read_eth(args.file, args.fps, args.t_from, args.t_to)
    text = crowd_yaml(crowd, radius=args.radius, robot_radius=args.robot_radius, start=args.start, goal=args.goal,
                      margin=args.margin, time_step=args.time_step, speed=args.speed, name=args.name)
    # The core's validation, before anything is written; an error names the input (the line is
    # the converted scene's: nothing is written).
    sc = Scenario.from_text(text, f"{args.file} (converted)")
    write_text(args.output, json.dumps(sc.to_dict(), indent=1, allow_nan=False) + "\n" if suffix == ".json" else text)
    end = max(s[-1][0] for s in crowd.tracks.values())
    print(f"wrote {safe(args.output)}: {len(crowd.tracks)} pedestrians, {crowd.samples} samples, t from 0 to {end:g} s "
          f"({crowd.columns}-column rows); robot ({sc.start[0]:g}, {sc.start[1]:g}) -> ({sc.goal[0]:g}, {sc.goal[1]:g})")
    return EXIT_OK
