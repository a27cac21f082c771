"""Measure the playground's targets in headless Chromium (not a test: numbers only).

* re-plan + redraw of paper-fig3 (field 200 x 160, path, heat map, arrows): median of N
  frames, and its parts (plan, field, shapes: the wasm calls with their JSON);
* the .wasm's size, raw and gzipped (as `apfplan.playground.serve()` sends it);
* the first load from localhost: navigation start to the first plan drawn, in a fresh
  browser context (empty cache), median of 5.

    .venv/bin/python benchmarks/bench_playground.py [--frames 60] [--json out.json]

Needs `make wasm` and /usr/bin/chromium (`make test-browser` installs both).
"""

from __future__ import annotations

import argparse
import gzip
import json
import statistics
import threading
from pathlib import Path

from playwright.sync_api import sync_playwright

from apfplan.playground import make_server

WEB = Path(__file__).resolve().parent.parent / "web"

PARTS = """(n) => {
  const P = window.apfPlayground, S = P.state, a = S.apf, o = {};
  const med = (f) => { const ts = []; for (let i = 0; i < n; i++) { const t = performance.now(); f(); ts.push(performance.now() - t); }
                       ts.sort((x, y) => x - y); return ts[n >> 1]; };
  o.plan_ms = med(() => a.plan(S.preset, null));
  o.field_ms = med(() => a.field(200, 160, 0, S.preset, null));
  o.shapes_ms = med(() => a.shapes(0));
  o.frame = P.bench(n);
  o.plan_compute_ms = a.timePlan(S.preset, null, 200) * 1e3;
  return o; }"""


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--frames", type=int, default=60)
    ap.add_argument("--json")
    args = ap.parse_args()
    wasm = (WEB / "apfplan.wasm").read_bytes()
    out: dict = {"wasm_bytes": len(wasm), "wasm_gzip_bytes": len(gzip.compress(wasm, compresslevel=6))}
    httpd = make_server(0, WEB)
    threading.Thread(target=httpd.serve_forever, daemon=True).start()
    url = f"http://127.0.0.1:{httpd.server_address[1]}/"
    with sync_playwright() as p:
        b = p.chromium.launch(executable_path="/usr/bin/chromium", args=["--no-sandbox", "--disable-gpu"])
        out["chromium"] = b.version
        loads = []
        for _ in range(5):
            ctx = b.new_context(viewport={"width": 1400, "height": 860})
            pg = ctx.new_page()
            pg.goto(url)
            pg.wait_for_selector("body[data-ready='1']")
            loads.append(pg.evaluate("() => performance.now()"))  # since navigation start
            ctx.close()
        out["first_load_ms"] = {"median": statistics.median(loads), "all": loads}
        pg = b.new_page(viewport={"width": 1400, "height": 860})
        pg.goto(url)
        pg.wait_for_selector("body[data-ready='1']")
        for preset in ("paper", "traditional"):
            pg.evaluate("(p) => window.apfPlayground.setPreset(p)", preset)
            out[f"paper-fig3/{preset}"] = pg.evaluate(PARTS, args.frames)
        b.close()
    httpd.shutdown()
    print(json.dumps(out, indent=1))
    if args.json:
        Path(args.json).write_text(json.dumps(out, indent=1) + "\n")


if __name__ == "__main__":
    main()
