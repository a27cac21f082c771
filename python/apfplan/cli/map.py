"""``apfplan map polygons``: a map traced into simple polygons, as a scenario."""

from __future__ import annotations

import argparse
import json
from pathlib import Path

from ._common import EXIT_OK, UsageError, length, map_args, max_vertices_type, refuse_inputs, safe


def add_parser(sub: argparse._SubParsersAction) -> None:
    q = sub.add_parser("map", help="map conversions: `apfplan map polygons FILE -o scenario.yaml`")
    q.add_argument("action", choices=("polygons",), help="polygons: trace the occupied regions into simple polygons")
    q.add_argument("map_file", metavar="FILE|NAME", help="a ROS map_server YAML or a MovingAI .map (or a bundled one by name: office)")
    q.add_argument("--tolerance", type=length, metavar="T", help="Douglas–Peucker tolerance in world units (default half a cell)")
    q.add_argument("--max-vertices", type=max_vertices_type, default=256, metavar="N", help="most vertices per polygon (default 256)")
    q.add_argument("-o", "--output", required=True, help="scenario.yaml to write")
    map_args(q)
    q.set_defaults(run=run)


def run(args: argparse.Namespace) -> int:
    from .._io import write_text
    from ..maps import find_map_file, map_inputs, polygons_scenario
    from ..scenario import ScenarioError

    if Path(args.output).suffix.lower() not in (".yaml", ".yml", ".json"):
        raise UsageError(f"-o {args.output}: a scenario is written as .yaml or .json")
    map_file = find_map_file(args.map_file)
    if map_file is None:
        raise ScenarioError(f"{args.map_file}: no such map file or bundled map")
    refuse_inputs(args.output, map_inputs(map_file))
    sc = polygons_scenario(map_file, tolerance=args.tolerance, resolution=args.resolution, unknown=args.unknown,
                           start=args.start, goal=args.goal, radius=args.radius, max_vertices=args.max_vertices)
    text = json.dumps(sc.to_dict(), indent=1, allow_nan=False) + "\n" if Path(args.output).suffix.lower() == ".json" else sc.to_yaml()
    write_text(args.output, text)
    print(f"wrote {safe(args.output)}: {len(sc.obstacles)} simple polygons from {safe(args.map_file)}")
    return EXIT_OK
