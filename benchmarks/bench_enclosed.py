"""A goal walled in by a ring of touching circles inside the scale sweep's worlds: how long the
``guided`` planner takes to say ``unreachable`` (docs/reliability.md, "Large shape worlds").

The world is ``bench_scale.py``'s (one circle of radius 1-4 per 400 unit^2, the diagonal kept
free), with the circles within 30 of the centre removed and a ring of 60 circles of radius 1.5
at 20 around it; the robot (radius 0.5) starts at (2, 2).

    .venv/bin/python benchmarks/bench_enclosed.py --sizes 1000,10000,100000
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

import numpy as np

import apfplan

sys.path.insert(0, str(Path(__file__).resolve().parent))
from bench_scale import world  # noqa: E402


def enclosed(n: int) -> apfplan.Scenario:
    """The scale sweep's world of ``n`` circles with its centre walled in."""
    side, c = world(n)
    g = np.array([side / 2, side / 2])
    c = c[np.hypot(c[:, 0] - g[0], c[:, 1] - g[1]) > 30]
    a = np.linspace(0, 2 * np.pi, 60, endpoint=False)
    ring = np.column_stack([g[0] + 20 * np.cos(a), g[1] + 20 * np.sin(a), np.full(60, 1.5)])
    bounds = [[-5.0, -5.0], [side + 5.0, side + 5.0]]
    return apfplan.Scenario.from_arrays(bounds, [2.0, 2.0], g.tolist(), circles=np.vstack([c, ring]), robot_radius=0.5)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--sizes", default="1000,10000,100000", help="comma-separated circle counts")
    args = ap.parse_args()
    print("| circles | status | time |\n|---|---|---|")
    for n in (int(s) for s in args.sizes.split(",")):
        sc = enclosed(n)
        t = time.perf_counter()
        r = apfplan.plan(sc, planner="guided")
        print(f"| {n:,} | {r.status} | {time.perf_counter() - t:.2f} s |")


if __name__ == "__main__":
    main()
