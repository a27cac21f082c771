"""``apfplan validate``: check a scenario file (or a map file)."""

from __future__ import annotations

import argparse

from ._common import EXIT_OK, load_scenario, map_args, safe


def add_parser(sub: argparse._SubParsersAction) -> None:
    q = sub.add_parser("validate", help="check a scenario file (or a map file)")
    q.add_argument("scenario", metavar="FILE|NAME")
    map_args(q)
    q.set_defaults(run=run)


def run(args: argparse.Namespace) -> int:
    from ..maps import find_map_file, is_map_file, load_grid

    map_file = find_map_file(args.scenario)
    if map_file is not None and is_map_file(map_file) and (args.start is None or args.goal is None):
        g = load_grid(map_file, resolution=args.resolution, unknown=args.unknown)
        occ = g.occupancy()
        (x0, y0), (x1, y1) = g.extent()
        print(f"ok: {safe(args.scenario)}: map of {g.width} x {g.height} cells of {g.resolution:g}, {int(occ.sum())} occupied, "
              f"extent [{x0:g}, {y0:g}] to [{x1:g}, {y1:g}]")
        return EXIT_OK
    sc = load_scenario(args)
    extra = ""
    m = sc.map_info
    if m:
        extra = f", a map of {m.width} x {m.height} cells of {m.resolution:g}"
    print(f"ok: {safe(sc.name)}: {len(sc.obstacles)} obstacles{extra}, start {sc.start.tolist()}, goal {sc.goal.tolist()}")
    if sc.moving:
        from ..plotting import speed_note

        # The robot's step is a length per planner step and time_step (default 1) the seconds
        # per step, so among moving obstacles the step is also a speed: say which.
        print(f"  {len(sc.moving)} moving; {speed_note(sc, [None])} of the scenario's planner; "
              "set time_step or planner.step to change it")
    return EXIT_OK
