"""``apfplan examples``: the bundled scenarios and maps (or the planner presets)."""

from __future__ import annotations

import argparse
from typing import Any

from ._common import EXIT_OK


def add_parser(sub: argparse._SubParsersAction) -> None:
    q = sub.add_parser("examples", help="list the bundled scenarios and maps (or the planner presets)")
    q.add_argument("--planners", action="store_true", help="list the planner presets instead")
    q.set_defaults(run=run)


def escape_text(params: dict[str, Any]) -> str:
    """The escape chain (and guide / smoothing) of a resolved planner, in a few words."""
    kind = params["escape"]["kind"]
    text = " then ".join(kind) if isinstance(kind, list) else kind
    if "guide" in params:
        text += ", carrot on the global path"
    if params.get("smooth") is not False:
        text += ", shortcut afterwards"
    return text


def run(args: argparse.Namespace) -> int:
    from rich.console import Console
    from rich.table import Table

    if args.planners:
        from ..planning import planner_table

        t = Table(title="planner presets (parameters resolved for the paper's 450 x 360 workspace)")
        for col in ("preset", "what it is", "step", "d0", "eta", "goal factor", "escape"):
            t.add_column(col)
        for row in planner_table():
            p = row["params"]
            gf = p["goal_factor"]
            gf_s = gf["kind"] + (f" sigma={gf['scale']:.4g}" if "scale" in gf else "")
            t.add_row(row["name"], row["summary"], f"{p['step']:.4g}", f"{p['repulsive']['influence']:.4g}",
                      f"{p['repulsive']['gain']:.4g}", gf_s, escape_text(p))
        Console(width=200).print(t)
        return EXIT_OK
    from ..scenario import bundled_files, bundled_names, load

    t = Table(title="bundled scenarios (use them by name)")
    t.add_column("name")
    t.add_column("description")
    for n in bundled_names():
        t.add_row(n, load(n).description)
    Console(width=160).print(t)
    t = Table(title="bundled maps and problem sets (use them by name with plot/plan --start --goal, map polygons, scen)")
    t.add_column("name")
    t.add_column("kind")
    t.add_column("path")
    for name, kind, path in bundled_files():
        t.add_row(name, kind, str(path))
    Console(width=200, soft_wrap=True).print(t)
    return EXIT_OK
