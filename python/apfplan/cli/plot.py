"""``apfplan plot``: draw a scenario with one or more plans."""

from __future__ import annotations

import argparse

from ._common import EXIT_OK, check_image_suffix, load_scenario, planner_args, refuse_inputs, safe, scenario_args, scenario_inputs, size, times


def add_parser(sub: argparse._SubParsersAction) -> None:
    q = sub.add_parser("plot", help="draw a scenario with one or more plans")
    scenario_args(q)
    planner_args(q, "draw", "on one picture")
    q.add_argument("--field", action="store_true", help="potential contours and force arrows of the first planner, with a colourbar naming it")
    q.add_argument("--size", type=size, default=None, metavar="WxH",
                   help="image size in pixels (default 1250x800: the map and the legend to its right; 1500x520 with --at)")
    q.add_argument("--at", type=times, default=None, metavar="T1,T2,...", help="snapshots at these times (seconds), side by side")
    q.add_argument("-o", "--output", required=True, help="out.png, out.svg or out.pdf")
    q.set_defaults(run=run)


def run(args: argparse.Namespace) -> int:
    from ..planning import plan
    from ..plotting import plot_plans, save

    check_image_suffix(args.output)
    sc = load_scenario(args)
    refuse_inputs(args.output, scenario_inputs(sc))
    names = list(dict.fromkeys(args.planner + args.compare)) or [None]
    results = [plan(sc, planner=n) for n in names]
    if args.at is not None:
        from ..plotting import plot_snapshots

        fig = plot_snapshots(sc, results, args.at, size_px=args.size or (1500, 520))
    else:
        fig = plot_plans(sc, results, show_field=args.field, size_px=args.size)
    save(fig, args.output)
    print(f"wrote {safe(args.output)}")
    return EXIT_OK
