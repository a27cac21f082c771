"""Evaluate the potential and force of a field on a grid with numpy, and check the force
against finite differences of the potential.

    .venv/bin/python examples/03_field.py
"""

import numpy as np

import apfplan

sc = apfplan.load("gnron")
xs, ys = np.meshgrid(np.linspace(5, 95, 7), np.linspace(5, 55, 5))
pts = np.column_stack([xs.ravel(), ys.ravel()])
for planner in ("traditional", "improved"):
    u = apfplan.potential(sc, pts, planner=planner)
    f = apfplan.force(sc, pts, planner=planner)
    h = 1e-5
    fd = -np.column_stack([
        (apfplan.potential(sc, pts + [h, 0], planner=planner) - apfplan.potential(sc, pts - [h, 0], planner=planner)) / (2 * h),
        (apfplan.potential(sc, pts + [0, h], planner=planner) - apfplan.potential(sc, pts - [0, h], planner=planner)) / (2 * h),
    ])
    ok = np.isfinite(u)
    print(f"{planner:12} max |F - (-grad U)_fd| = {np.max(np.abs(f[ok] - fd[ok])):.2e}; "
          f"force at the goal = {apfplan.force(sc, [sc.goal], planner=planner)[0].round(4)}")
