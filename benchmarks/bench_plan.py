"""Python-side benchmark: the cost of ``apfplan.plan`` against the core's own time.

    .venv/bin/python benchmarks/bench_plan.py [--repeat 2000]

For each scene and planner it reports the median wall time of the Python call and the
median ``compute_time_s`` measured inside Rust around the plan, and their ratio (the
binding overhead: argument conversion, GIL release, building the result and the path array).
"""

from __future__ import annotations

import argparse
import platform
import statistics
import time

import apfplan


def bench(scene: str, planner: str, repeat: int) -> tuple[float, float]:
    sc = apfplan.load(scene)
    for _ in range(50):
        apfplan.plan(sc, planner=planner)
    wall, core = [], []
    for _ in range(repeat):
        t = time.perf_counter()
        r = apfplan.plan(sc, planner=planner)
        wall.append(time.perf_counter() - t)
        core.append(r.compute_time_s)
    return statistics.median(wall), statistics.median(core)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeat", type=int, default=2000)
    args = ap.parse_args()
    print(f"machine: {platform.processor() or platform.machine()}, Python {platform.python_version()}, apfplan {apfplan.__version__}")
    print("| scene | planner | steps | apfplan.plan (median) | core (median) | ratio |")
    print("|---|---|---|---|---|---|")
    for scene in ("paper-fig2", "paper-fig3"):
        for planner in ("traditional", "paper"):
            wall, core = bench(scene, planner, args.repeat)
            steps = apfplan.plan(apfplan.load(scene), planner=planner).steps
            print(f"| {scene} | {planner} | {steps} | {wall * 1e6:.1f} µs | {core * 1e6:.1f} µs | {wall / core:.2f} |")
    moving_vs_frozen(args.repeat)


def moving_vs_frozen(repeat: int) -> None:
    """paper-fig4 with its obstacles moving vs the same obstacles frozen: core time per step.
    The two plans alternate one by one (medians of each), so a machine whose speed changes
    between phases (a shared VM) slows both alike and the ratio holds."""
    import json

    sc = apfplan.load("paper-fig4")
    d = sc.to_dict()
    for o in d["obstacles"]:
        o.pop("motion", None)
    frozen = apfplan.Scenario.from_text(json.dumps(d))
    scenes = (sc, frozen)
    steps = [apfplan.plan(s, planner="paper").steps for s in scenes]
    times: tuple[list[float], list[float]] = ([], [])
    for _ in range(repeat):
        for s, out in zip(scenes, times):
            out.append(apfplan.plan(s, planner="paper").compute_time_s)
    per_step = [statistics.median(t) / n for t, n in zip(times, steps)]
    print(f"\npaper-fig4 (paper): {per_step[0] * 1e9:.0f} ns per step moving, {per_step[1] * 1e9:.0f} ns frozen: "
          f"{per_step[0] / per_step[1]:.2f}x")


if __name__ == "__main__":
    main()
