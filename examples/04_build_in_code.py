"""Build a scenario in code, save it as YAML, plan it with overrides, and draw it.

    .venv/bin/python examples/04_build_in_code.py
"""

from pathlib import Path

import apfplan
from apfplan import Circle, Polygon, Rectangle, Scenario, Triangle
from apfplan.plotting import plot_plans, save

sc = Scenario(
    name="corridor",
    bounds=[[0, 0], [15, 5]],  # a 15 m x 5 m hall
    start=[1, 2.5],
    goal=[14, 2.5],
    robot_radius=0.25,
    obstacles=[
        Circle([4, 2.2], 0.6),
        Rectangle([7.5, 1.0], [1.0, 2.0], angle=15),
        Triangle([[10, 3], [11.5, 4.5], [11, 2.8]]),
        Polygon([[12.5, 0.5], [13.5, 0.5], [13.5, 1.5], [13, 1.0], [12.5, 1.5]]),
    ],
)
Path("out").mkdir(exist_ok=True)
Path("out/corridor.yaml").write_text(sc.to_yaml())
results = [apfplan.plan(sc, planner="traditional"), apfplan.plan(sc, planner="paper"), apfplan.plan(sc, planner="paper", step=0.02)]
results[2].planner = "paper, step 0.02"
for r in results:
    print(r)
save(plot_plans(sc, results, size_px=(1200, 500)), "out/corridor.png")
print("wrote out/corridor.yaml and out/corridor.png")
