#!/bin/sh
# Instruction counts of the grid vs the R-tree (crates/apfplan/examples/index_compare.rs):
# one callgrind run per size, layout and point set, collecting only inside the example's
# phase_* functions; prints each phase's inclusive count (a build, or QUERIES queries).
# Usage: benchmarks/index_compare_callgrind.sh [SIZES]   (default 1000 10000 100000)
# after: cargo build --release -p apfplan --example index_compare
set -eu
bin=target/release/examples/index_compare
q=${QUERIES:-2000}
out=${TMPDIR:-/tmp}/index_compare.cg
for n in ${*:-1000 10000 100000}; do
  for layout in uniform clustered; do
    for points in path random; do
      QUERIES=$q REPEAT=1 LAYOUT=$layout POINTS=$points valgrind --tool=callgrind --collect-atstart=no \
        --toggle-collect='*phase_*' --callgrind-out-file="$out" "$bin" "$n" >/dev/null 2>&1
      callgrind_annotate --inclusive=yes --threshold=100 "$out" 2>/dev/null | grep 'phase_' | sed 's/,//g; s/ (.*::/ /; s/ \[.*//' |
        awk -v n="$n" -v l="$layout" -v p="$points" -v q="$q" '{ c[$2] = $1 }
          END { printf "%s %s %s build_grid=%.0f build_rtree=%.0f", n, l, p, c["phase_build_grid"], c["phase_build_rtree"];
                printf " box_grid=%.0f box_rtree=%.0f box_rtree_sorted=%.0f nearest_grid=%.0f nearest_rtree=%.0f (per query)\n",
                  c["phase_box_grid"]/q, c["phase_box_rtree"]/q, c["phase_box_rtree_sorted"]/q, c["phase_nearest_grid"]/q, c["phase_nearest_rtree"]/q }'
    done
  done
done
