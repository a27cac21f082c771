"""Cost per polygon edge when every edge is in range (issue 12, item 3).

10 polygons x 100 edges, influence 1000, 64 robot points between them. Builds the scalar C
reference loop ``benchmarks/edge_loop.c`` with ``gcc -O2`` and runs it beside the Rust
example ``crates/apfplan/examples/edge_cost.rs`` (release build): nanoseconds per edge, the
least of ``--rounds`` rounds, for the old array-of-structs loop, the scalar reference over the
structure of arrays, the vectorised kernel, a whole field evaluation, and the C loop.

    python3 benchmarks/bench_edges.py --rounds 30
"""

from __future__ import annotations

import argparse
import pathlib
import subprocess
import tempfile

ROOT = pathlib.Path(__file__).resolve().parent.parent


def per_edge(lines: str) -> dict[str, float]:
    out = {}
    for line in lines.splitlines():
        name, ns, *_ = line.split()
        out[name] = float(ns)
    return out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--rounds", type=int, default=30)
    ap.add_argument("--cflags", default="-O2", help="gcc flags of the C reference (default -O2)")
    args = ap.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        exe = pathlib.Path(tmp) / "edge_loop"
        subprocess.run(["gcc", *args.cflags.split(), str(ROOT / "benchmarks/edge_loop.c"), "-o", str(exe), "-lm"], check=True)
        c = per_edge(subprocess.run([str(exe), str(args.rounds)], check=True, capture_output=True, text=True).stdout)
    rust = subprocess.run(
        ["cargo", "run", "-q", "--release", "-p", "apfplan", "--example", "edge_cost", "--", str(args.rounds)],
        cwd=ROOT,
        check=True,
        capture_output=True,
        text=True,
    ).stdout
    r = per_edge(rust) | c
    ref = r["c"]
    print("| path | ns per edge | vs the C loop |")
    print("|---|---|---|")
    names = {
        "old": "old: scalar loop over `Edge` structs (before)",
        "scalar": "scalar reference over the edge chunks",
        "kernel": "vectorised kernel",
        "field": "whole `evaluate_field` (kernel)",
        "c": f"C scalar loop (gcc {args.cflags})",
    }
    for k, label in names.items():
        print(f"| {label} | {r[k]:.2f} | {r[k] / ref:.2f}x |")


if __name__ == "__main__":
    main()
