"""Escapes beyond the paper: the same U-trap with every escape strategy, side by side.

    .venv/bin/python examples/07_escapes.py      # writes out/07_escapes.png

The paper's virtual target cannot leave a U (it adds pull toward the goal); boundary following
walks round the combined boundary and hands back to the field; random walks and virtual
obstacles are the classic alternatives; `guided` tracks a global path (not pure APF).
"""
from pathlib import Path

import apfplan
from apfplan.plotting import plot_plans, save

sc = apfplan.load("u-trap")
results = [apfplan.plan(sc, planner=p) for p in ("paper", "improved+boundary", "improved+random-walk", "improved+virtual-obstacle", "guided")]
for r in results:
    kinds = sorted({e.kind for e in r.escapes})
    print(f"{r.planner:26} {r.status:14} {r.steps:5} steps, length {r.path_length:7.1f}, escapes {len(r.escapes):3} {kinds}")

# A chain from the scenario's own settings: the virtual target first, boundary following on a
# repeated stall, following on the right with the Bug2 leave rule.
r = apfplan.plan(sc, planner="improved", escape={"kind": ["virtual-target", "boundary-following"], "side": "right", "leave": "bug2"})
print(f"{'custom chain':26} {r.status:14} {r.steps:5} steps, escapes {[e.kind for e in r.escapes]}")

Path("out").mkdir(exist_ok=True)
save(plot_plans(sc, results, title="u-trap: every escape"), "out/07_escapes.png")
print("wrote out/07_escapes.png")
