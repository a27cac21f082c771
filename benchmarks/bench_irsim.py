"""apfplan beside IR-SIM's own robot behaviours in an IR-SIM world (a benchmark, not a test):
seeded episodes (start, goal and the agents jittered, IR-SIM seeded the same) for apfplan
sensing IR-SIM's obstacle list, apfplan sensing the lidar, and the same robot driven by
IR-SIM's ``dash`` and ``rvo`` behaviours. Prints the markdown table for docs/benchmarks.md
("IR-SIM crossing") and writes every episode to out/bench_irsim.json.

    nice .venv/bin/python benchmarks/bench_irsim.py [--episodes 100] [--seed 0] [--world crossing]
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import subprocess
import sys
import time
from importlib.metadata import version
from pathlib import Path

from apfplan.sim import world_path
from apfplan.sim.irsim import load_world, run_episodes, summarize

DRIVERS = [
    ("apfplan `paper`, IR-SIM obstacle list", {"driver": "apfplan", "sense": "obstacles"}),
    ("apfplan `paper`, IR-SIM lidar (360 beams)", {"driver": "apfplan", "sense": "lidar"}),
    ("IR-SIM `dash` (straight to the goal)", {"driver": "dash"}),
    ("IR-SIM `rvo` (ORCA)", {"driver": "rvo"}),
]


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--episodes", type=int, default=100)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--world", default="crossing")
    ap.add_argument("--max-steps", type=int, default=1000)
    ap.add_argument("-o", "--out", default="out/bench_irsim.json")
    args = ap.parse_args()
    world = world_path(args.world)
    dt = float((load_world(world)[0].get("world") or {}).get("step_time", 0.1))
    commit = subprocess.run(["git", "rev-parse", "--short", "HEAD"], capture_output=True, text=True).stdout.strip() or "unknown"
    rows, episodes = [], {}
    for name, kw in DRIVERS:
        t0 = time.perf_counter()
        res = run_episodes(world, args.episodes, seed=args.seed, max_steps=args.max_steps, **kw)  # type: ignore[arg-type]
        wall = time.perf_counter() - t0
        s = summarize(res)
        rows.append((name, s, wall))
        episodes[name] = [{"seed": args.seed + i, "arrived": r.arrived, "collided": r.collided, "steps": r.steps, "time": r.time,
                           "min_separation": r.min_separation} for i, r in enumerate(res)]
        print(f"{name}: {s} ({wall:.0f} s)", file=sys.stderr, flush=True)
    cmd = f"nice .venv/bin/python benchmarks/bench_irsim.py --episodes {args.episodes} --seed {args.seed} --world {args.world}"
    machine = f"{platform.machine()}, {os.cpu_count()} cores, Python {platform.python_version()}, ir-sim {version('ir-sim')}"
    print(f"`{cmd}` at commit `{commit}` ({machine}); {args.episodes} episodes, seeds {args.seed}–{args.seed + args.episodes - 1}, "
          f"at most {args.max_steps} steps of {dt:g} s.\n")
    print("| driver | arrived, no collision | collided | mean time to goal (arrivals) | least separation (all) | median least separation |")
    print("|---|---:|---:|---:|---:|---:|")
    for name, s, _ in rows:
        print(f"| {name} | {s['success_pct']:.0f} % | {s['collided_pct']:.0f} % | {s['mean_time']:.1f} s | {s['min_separation']:.2f} m | "
              f"{s['median_separation']:.2f} m |")
    out = Path(args.out)
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(json.dumps({"command": cmd, "commit": commit, "machine": machine, "world": str(world), "episodes": episodes,
                               "summary": {name: s for name, s, _ in rows}, "wall_s": {name: w for name, _, w in rows}}, indent=1))


if __name__ == "__main__":
    main()
