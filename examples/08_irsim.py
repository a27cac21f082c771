"""apfplan drives a differential-drive robot in IR-SIM (``pip install 'apfplan[sim]'``): ten
ORCA agents cross its route among static polygons. IR-SIM moves the robot with its own
kinematics and flags collisions and arrival; apfplan's controller turns what the robot senses
(IR-SIM's obstacle list, or its lidar) into (v, ω) each step. Runs a few seeded episodes of
each sensing mode beside IR-SIM's own ``dash`` and ``rvo`` robot behaviours, and plots the
first episode's paths to out/examples/irsim-crossing.png.

    .venv/bin/python examples/08_irsim.py [--episodes 5] [--world crossing] [--no-plot]
"""

from __future__ import annotations

import argparse
from pathlib import Path

from apfplan.sim import world_path
from apfplan.sim.irsim import IrsimAdapter, run_episodes, summarize

ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
ap.add_argument("--episodes", type=int, default=5)
ap.add_argument("--world", default="crossing", help="a bundled world (crossing, simple) or an IR-SIM world YAML")
ap.add_argument("--no-plot", action="store_true")
args = ap.parse_args()
world = world_path(args.world)

# One episode, step by step: the adapter derives the apfplan scenario from the world.
a = IrsimAdapter(world, sense="obstacles")
print(a, "->", a.controller)
print(f"bounds {a.scenario.bounds.tolist()}, start {a.scenario.start.tolist()}, goal {a.scenario.goal.tolist()}, limits {a.limits()}")
r = a.run_episode()
print(f"apfplan (obstacle list): arrived={r.arrived} collided={r.collided} in {r.time:.1f} s, least separation {r.min_separation:.2f} m")
a.close()

# Seeded episodes (start, goal and agents jittered) for every driver.
rows = {}
for name, kw in [("apfplan, obstacle list", {"sense": "obstacles"}), ("apfplan, lidar", {"sense": "lidar"}),
                 ("IR-SIM dash", {"driver": "dash"}), ("IR-SIM rvo", {"driver": "rvo"})]:
    res = run_episodes(world, args.episodes, seed=0, **kw)  # type: ignore[arg-type]
    rows[name] = res
    s = summarize(res)
    print(f"{name:24s} arrived {s['arrived_pct']:5.1f} %  collided {s['collided_pct']:5.1f} %  "
          f"time {s['mean_time']:5.1f} s  least separation {s['min_separation']:.2f} m")

if not args.no_plot:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.patches import Polygon

    fig, ax = plt.subplots(figsize=(7, 6))
    for o in a.env.obstacle_list:
        if o.static:
            ax.add_patch(Polygon(o.vertices.T, color="0.4"))
    for name, res in rows.items():
        p = res[0].path
        ax.plot(p[:, 0], p[:, 1], label=f"{name} ({'arrived' if res[0].arrived else 'collided' if res[0].collided else 'stopped'})")
    lo, hi = a.scenario.bounds
    ax.set(xlim=(lo[0], hi[0]), ylim=(lo[1], hi[1]), aspect="equal", title=f"IR-SIM {world.stem}: episode 0")
    ax.legend(fontsize=8)
    out = Path("out/examples")
    out.mkdir(parents=True, exist_ok=True)
    fig.savefig(out / f"irsim-{world.stem}.png", dpi=120)
    print(f"wrote {out}/irsim-{world.stem}.png")
