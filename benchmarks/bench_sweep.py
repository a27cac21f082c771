"""Sweep speed: 1,000 generated scenarios x every preset of the catalogue, and plan_many scaling.

    .venv/bin/python benchmarks/bench_sweep.py
"""

from __future__ import annotations

import os
import time

import apfplan
from apfplan.bench import generate


def main() -> None:
    scs = [sc for fam in ("random", "gnron", "u-trap", "narrow-gap", "lattice") for sc in generate(fam, 200, 1)]
    presets = [n for n, _ in apfplan.presets()]
    print(f"{len(scs)} scenarios, {len(presets)} presets, {os.cpu_count()} cores")
    for jobs in (1, 2):
        best = float("inf")
        for _ in range(3):
            t = time.perf_counter()
            for p in presets:
                apfplan.plan_many(scs, planner=p, jobs=jobs)
            best = min(best, time.perf_counter() - t)
        print(f"sweep of {len(scs) * len(presets)} plans with plan_many(jobs={jobs}): {best:.3f} s")
        if jobs == 1:
            one = best
    print(f"plan_many scaling 1 -> 2 threads: {one / best:.2f}x")


if __name__ == "__main__":
    main()
