"""The paper's Fig. 4: a moving circle and rectangle cross the route. Plans with `paper`,
checks the separation over time, and writes a triptych and a short GIF to out/examples/.

    .venv/bin/python examples/05_moving_obstacles.py
"""

from pathlib import Path

import numpy as np

import apfplan
from apfplan.animation import animate
from apfplan.plotting import plot_snapshots, save

out = Path("out/examples")
out.mkdir(parents=True, exist_ok=True)
sc = apfplan.load("paper-fig4")
r = apfplan.plan(sc, planner="paper")
print(r, f"- {r.times[-1]:.1f} s of world time, least separation {r.min_clearance:.2f}")
print("moving obstacles:", [sc.obstacles[i].name for i in sc.moving])
end = float(r.times[-1])
save(plot_snapshots(sc, [r], [0.0, round(end / 2, 1), end]), str(out / "paper-fig4-snapshots.png"))
frames = animate(sc, [r], str(out / "paper-fig4.gif"), fps=10, max_seconds=5, size_px=(480, 384))
print(f"wrote {out}/paper-fig4-snapshots.png and paper-fig4.gif ({frames} frames)")
# Where was the moving circle when the robot passed closest to it?
k = int(np.argmin([np.linalg.norm(p - np.asarray(sc.obstacles_at(t)[4][1])) for p, t in zip(r.path, r.times)]))
print(f"closest to the moving circle at t = {r.times[k]:.1f} s, robot at {r.path[k].round(1)}")
