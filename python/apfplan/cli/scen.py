"""``apfplan scen``: a MovingAI ``.scen`` problem set on its map, by bucket."""

from __future__ import annotations

import argparse

from ._common import EXIT_OK, bucket_type, check_results_output, jobs_type, limit_type, map_args, planners, safe


def add_parser(sub: argparse._SubParsersAction) -> None:
    q = sub.add_parser("scen", help="run a MovingAI .scen problem set on its map: success and length vs the .scen optimum, by bucket")
    q.add_argument("scen", metavar="FILE.map.scen|NAME", help="a .scen file or a bundled one by name (rooms-64)")
    q.add_argument("--bucket", type=bucket_type, help="only this bucket")
    q.add_argument("--limit", type=limit_type, help="at most N problems (after --bucket)")
    q.add_argument("--planner", "-p", type=planners, default=["paper"], metavar="P1,P2",
                   help="presets and baselines as for `bench` (default paper)")
    q.add_argument("--jobs", "-j", type=jobs_type, default=0, help="threads for the APF plans (0: all cores)")
    q.add_argument("-o", "--output", help="results.csv or results.parquet")
    q.add_argument("--resume", action="store_true", help="continue an interrupted run in --output")
    map_args(q, robot=False)
    q.set_defaults(run=run)


def run(args: argparse.Namespace) -> int:
    from .. import bench
    from ..maps import find_scen_file, run_scen

    check_results_output(args)
    planners_ = bench.check_planners(args.planner)
    scen = find_scen_file(args.scen)
    result = run_scen(scen, planners_, bucket=args.bucket, limit=args.limit, resolution=args.resolution, radius=args.radius,
                      output=args.output, jobs=args.jobs, resume=args.resume)
    bench.print_summary(bench.summarize(result.rows))
    print("length / opt: path length over the .scen optimal (octile, 8-connected) length; an any-angle path can be shorter than 1")
    if args.output:
        print(f"{len(result.rows)} rows in {safe(args.output)}")
    return EXIT_OK
