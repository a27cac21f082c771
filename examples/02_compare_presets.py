"""Every preset on every bundled scene, one picture per scene in out/examples/.

    .venv/bin/python examples/02_compare_presets.py
"""

from pathlib import Path

import apfplan
from apfplan.plotting import plot_plans, save

out = Path("out/examples")
out.mkdir(parents=True, exist_ok=True)
presets = [name for name, _ in apfplan.presets()]
for name in apfplan.bundled_names():
    sc = apfplan.load(name)
    results = [apfplan.plan(sc, planner=p) for p in presets]
    print(name.ljust(16), "  ".join(f"{r.planner}={r.status}" for r in results))
    save(plot_plans(sc, results), str(out / f"{name}-presets.png"))
print(f"pictures in {out}/")
