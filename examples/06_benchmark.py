"""A small benchmark: 20 generated `lattice` and `u-trap` scenes, every APF preset and grid A*,
with success rates (Wilson 95 % intervals) and path length against the optimum.

    .venv/bin/python examples/06_benchmark.py
"""

from apfplan import bench

items = bench.resolve_sets(["lattice", "u-trap"], count=20, seed=7)
rows = bench.sweep(items, ["apf", "astar-smooth"], output=None, jobs=2).rows
bench.print_summary(bench.summarize(rows))
