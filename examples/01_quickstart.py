"""Plan the paper's Fig. 3 scene with the traditional field and with the paper's method.

    .venv/bin/python examples/01_quickstart.py
"""

import apfplan

sc = apfplan.load("paper-fig3")
for planner in ("traditional", "paper"):
    r = apfplan.plan(sc, planner=planner)
    print(f"{planner:12} {r.status:14} steps={r.steps:4d} length={r.path_length:7.1f} "
          f"min clearance={r.min_clearance:5.2f} escapes={len(r.escapes)}")
    for e in r.escapes:
        print(f"    stalled at {tuple(round(v, 1) for v in e.stall_point)} on step {e.step}; "
              f"virtual target at {tuple(round(v, 2) for v in e.target)}")
