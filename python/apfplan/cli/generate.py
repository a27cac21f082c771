"""``apfplan generate``: a generated benchmark family as scenario files."""

from __future__ import annotations

import argparse
from pathlib import Path

from ._common import EXIT_OK, UsageError, count_type, safe, seed


def add_parser(sub: argparse._SubParsersAction) -> None:
    q = sub.add_parser("generate", help="write a generated benchmark family as scenario files",
                       description="Write a generated benchmark family as scenario files. The scenes have no walls "
                                   "(workspace walls: false, the default): a plan pushed out of the workspace ends in "
                                   "`collision` with the workspace bounds. Add walls: true to a file's workspace to make "
                                   "the bounds repel.")
    q.add_argument("family", help="random, gnron, u-trap, narrow-gap, lattice, cylinders or clutter")
    q.add_argument("--count", type=count_type, default=20, help="scenarios to write (default 20, 1 to 10^6)")
    q.add_argument("--seed", type=seed, default=0)
    q.add_argument("-o", "--output", required=True, help="directory for the YAML files")
    q.set_defaults(run=run)


def run(args: argparse.Namespace) -> int:
    from .._io import write_text
    from ..bench import iter_generate

    out = Path(args.output)
    if out.exists() and not out.is_dir():
        raise UsageError(f"-o {safe(args.output)}: not a directory (the scenarios are written into a directory)")
    n = 0
    for sc in iter_generate(args.family, args.count, args.seed):
        if n == 0:
            out.mkdir(parents=True, exist_ok=True)
        write_text(out / f"{sc.name}.yaml", sc.to_yaml())
        n += 1
    print(f"wrote {n} {safe(args.family)} scenarios to {safe(out)}/")
    return EXIT_OK
