"""Scale sweep (issue 12): worlds of 10^2 ... 10^6 circles at constant density.

One circle of radius 1-4 per 400 unit^2, uniformly placed in a square of side sqrt(400 N); the
circles near the diagonal are removed so that the robot (radius 0.5) runs the free diagonal
from corner to corner with influence 10 and step 1 (preset ``traditional``, repulsive gain 1:
the preset's gain, scaled to the workspace, makes local minima between the circles). For each N:

* build: ``Scenario(obstacles=[Circle(...), ...])`` and ``Scenario.from_arrays(circles=...)``
  (seconds, one run each; ``--build-only``: these columns alone);
* per planner step: the plan's compute time over its steps (median of ``--repeat`` plans);
* per ``force()`` point: ``apfplan.force`` on 20,000 random points over the number of points.

``--moving N`` adds the dynamic comparison: N circles of the same density, all moving
(``linear`` with bounce, or ``orbit``), against the same circles static, per planner step: the
first plan of each world, and the median of the ``--repeat`` plans after it, the three worlds'
plans alternated one by one (the ratio to static is taken in the same phases of the machine).

``--short PRESETS`` (comma-separated) adds a short plan in each world, start (2, 2) to goal
(12, 12), per preset: its best core time of ``--repeat`` — what a plan costs beyond its steps.

    .venv/bin/python benchmarks/bench_scale.py --sizes 100,1000,10000,100000,1000000 --moving 10000
"""

from __future__ import annotations

import argparse
import statistics
import time

import numpy as np

import apfplan
from apfplan import Circle, Scenario

PLANNER = {"preset": "traditional", "step": 1.0, "max_steps": 10_000_000, "repulsive": {"influence": 10.0, "gain": 1.0}}


def world(n: int, seed: int = 12) -> tuple[float, np.ndarray]:
    """The square's side and the circles (cx, cy, r) off the diagonal."""
    side = float(np.sqrt(400.0 * n))
    rng = np.random.default_rng(seed)
    c = np.column_stack([rng.uniform(0, side, n), rng.uniform(0, side, n), rng.uniform(1.0, 4.0, n)])
    # Distance to the diagonal y = x: |x - y| / sqrt 2; keep the robot's corridor free.
    keep = np.abs(c[:, 0] - c[:, 1]) / np.sqrt(2.0) > c[:, 2] + 1.5
    corner = 8.0
    keep &= (np.hypot(c[:, 0], c[:, 1]) > corner + c[:, 2]) & (np.hypot(side - c[:, 0], side - c[:, 1]) > corner + c[:, 2])
    return side, c[keep]


def build(n: int) -> tuple[Scenario, float, float]:
    side, c = world(n)
    bounds = [[-5.0, -5.0], [side + 5.0, side + 5.0]]
    start, goal = [2.0, 2.0], [side - 2.0, side - 2.0]
    objects = [Circle((x, y), r) for x, y, r in c.tolist()]
    t = time.perf_counter()
    via_objects = Scenario(bounds=bounds, start=start, goal=goal, obstacles=objects, robot_radius=0.5, planner=PLANNER)
    t_objects = time.perf_counter() - t
    t = time.perf_counter()
    via_arrays = Scenario.from_arrays(bounds, start, goal, circles=c, robot_radius=0.5, planner=PLANNER)
    t_arrays = time.perf_counter() - t
    assert via_objects.to_yaml() == via_arrays.to_yaml() if n <= 10_000 else True
    return via_arrays, t_objects, t_arrays


def per_step(sc: Scenario, repeat: int) -> tuple[float, int, str]:
    times, steps, status = [], 0, ""
    for _ in range(repeat):
        r = apfplan.plan(sc)
        times.append(r.compute_time_s / max(r.steps, 1))
        steps, status = r.steps, r.status
    return statistics.median(times), steps, status


def per_point(sc: Scenario, m: int = 20_000) -> float:
    rng = np.random.default_rng(3)
    lo, hi = sc.bounds
    pts = np.column_stack([rng.uniform(lo[0], hi[0], m), rng.uniform(lo[1], hi[1], m)])
    best = float("inf")
    for _ in range(3):
        t = time.perf_counter()
        apfplan.force(sc, pts)
        best = min(best, time.perf_counter() - t)
    return best / m


def moving(n: int, repeat: int) -> list[tuple[str, float, float, float, int, str]]:
    """Per kind: the first plan's time per step (it bins the moving obstacles' windows and
    evaluates their poses at t = 0, which the world keeps), the median of the ``repeat`` plans
    after it, that median over the static one's, the steps and the status. The kinds' plans are
    alternated one by one, so that the ratio takes both sides in the same phases of a machine
    whose speed drifts."""
    side, c = world(n)
    bounds = [[-5.0, -5.0], [side + 5.0, side + 5.0]]
    rng = np.random.default_rng(5)
    scenes = {}
    for kind in ("static", "linear", "orbit"):
        obstacles = []
        for x, y, r in c.tolist():
            d = {"shape": "circle", "center": [x, y], "radius": r}
            if kind == "linear":
                a = rng.uniform(0, 2 * np.pi)
                d["motion"] = {"kind": "linear", "velocity": [0.3 * np.cos(a), 0.3 * np.sin(a)], "bounce": True}
            elif kind == "orbit":
                d["motion"] = {"kind": "orbit", "center": [x + 3.0, y], "angular_speed": 10.0}
            obstacles.append(d)
        scenes[kind] = Scenario(bounds=bounds, start=[2.0, 2.0], goal=[side - 2.0, side - 2.0], obstacles=obstacles, robot_radius=0.5,
                                planner=PLANNER)
    times: dict[str, list[float]] = {k: [] for k in scenes}
    last: dict[str, apfplan.PlanResult] = {}
    for _ in range(repeat + 1):
        for kind, sc in scenes.items():
            r = apfplan.plan(sc)
            times[kind].append(r.compute_time_s / max(r.steps, 1))
            last[kind] = r
    static = statistics.median(times["static"][1:])
    return [(k, t[0], statistics.median(t[1:]), statistics.median(t[1:]) / static, last[k].steps, last[k].status) for k, t in times.items()]


def short_plans(n: int, presets: list[str], repeat: int) -> list[tuple[str, float, int, str]]:
    """Per preset: the best core time of a short plan (start (2, 2), goal (12, 12): 16 points)
    in the world of ``n`` circles, its steps and status — what a plan costs beyond its steps."""
    side, c = world(n)
    bounds = [[-5.0, -5.0], [side + 5.0, side + 5.0]]
    sc = Scenario.from_arrays(bounds, [2.0, 2.0], [12.0, 12.0], circles=c, robot_radius=0.5, planner=PLANNER)
    rows = []
    for preset in presets:
        best, r = float("inf"), None
        for _ in range(repeat):
            r = apfplan.plan(sc, planner=preset)
            best = min(best, r.compute_time_s)
        assert r is not None
        rows.append((preset, best, r.steps, r.status))
    return rows


def fmt(s: float) -> str:
    if s < 1e-6:
        return f"{s * 1e9:.0f} ns"
    return f"{s * 1e6:.2f} µs" if s < 1e-3 else f"{s * 1e3:.1f} ms"


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--sizes", default="100,1000,10000,100000,1000000")
    ap.add_argument("--moving", type=int, default=0, help="circles of the moving comparison (0: none)")
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--no-smooth", action="store_true", help="without the shortcut smoothing of the reached path")
    ap.add_argument("--build-only", action="store_true", help="only the build columns (no plans, no force() points)")
    ap.add_argument("--short", default="", help="presets of the short-plan table (comma-separated; empty: none)")
    a = ap.parse_args()
    if a.no_smooth:
        PLANNER["smooth"] = False
    print("| circles | build (objects) | build (numpy) | per step | steps | per `force()` point |")
    print("|---|---|---|---|---|---|")
    for n in [int(s) for s in a.sizes.split(",")]:
        sc, t_obj, t_arr = build(n)
        if a.build_only:
            print(f"| {n:,} | {t_obj:.2f} s | {t_arr:.2f} s | | | |", flush=True)
            continue
        s, steps, status = per_step(sc, a.repeat)
        f = per_point(sc)
        print(f"| {n:,} | {t_obj:.2f} s | {t_arr:.2f} s | {fmt(s)} | {steps} ({status}) | {fmt(f)} |", flush=True)
    if a.short:
        print("\nA short plan (start (2, 2), goal (12, 12)), best core time:\n")
        print("| circles | preset | plan | steps |")
        print("|---|---|---|---|")
        for n in [int(s) for s in a.sizes.split(",")]:
            for preset, t, steps, status in short_plans(n, a.short.split(","), a.repeat):
                print(f"| {n:,} | {preset} | {fmt(t)} | {steps} ({status}) |", flush=True)
    if a.moving:
        print(f"\n{a.moving:,} circles, all moving or all static:\n")
        print("| motion | first plan, per step | later plans, per step | / static | steps |")
        print("|---|---|---|---|---|")
        for kind, first, s, ratio, steps, status in moving(a.moving, a.repeat):
            print(f"| {kind} | {fmt(first)} | {fmt(s)} | {ratio:.2f}× | {steps} ({status}) |", flush=True)


if __name__ == "__main__":
    main()
