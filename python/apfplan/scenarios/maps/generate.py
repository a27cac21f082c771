"""Writes the bundled example maps (run from this directory: ``python generate.py``).

- ``office.yaml`` + ``office.pgm``: a ROS map_server map (P5 PGM, 0.05 m cells, origin
  [-1, -0.5, 0]): an office with outer walls, a partition with a wide opening, desks, a
  round table, and unknown (grey 205) space outside the building.
- ``rooms-64.map`` + ``rooms-64.map.scen``: a MovingAI map (64 x 64, rooms with doors and
  scattered blocks) and 24 problems with their optimal octile lengths (8-connected, no
  corner cutting, as MovingAI computes them), bucketed by length / 4.

Deterministic: no random state beyond a fixed seed.
"""

from __future__ import annotations

import heapq
import math
import random
from pathlib import Path

HERE = Path(__file__).resolve().parent


def office() -> None:
    w, h, res = 220, 160, 0.05
    UNKNOWN, FREE, OCC = 205, 254, 0
    img = [[UNKNOWN] * w for _ in range(h)]  # img[row from top][col]

    def rect(x0: float, y0: float, x1: float, y1: float, v: int) -> None:
        """World rectangle (metres, origin at the image's lower-left corner + (-1, -0.5))."""
        for r in range(h):
            y = (h - r - 0.5) * res - 0.5
            if not (y0 <= y <= y1):
                continue
            for c in range(w):
                x = (c + 0.5) * res - 1.0
                if x0 <= x <= x1:
                    img[r][c] = v

    rect(-0.6, -0.2, 9.6, 7.2, OCC)          # building shell
    rect(-0.45, -0.05, 9.45, 7.05, FREE)     # inside
    rect(4.3, -0.05, 4.45, 2.2, OCC)         # partition, lower part
    rect(4.3, 4.6, 4.45, 7.05, OCC)          # partition, upper part (2.4 m opening)
    for (x, y) in [(1.0, 5.0), (2.6, 5.0), (6.0, 1.0), (7.6, 1.0)]:
        rect(x, y, x + 1.0, y + 0.6, OCC)    # desks
    cx, cy, rr = 6.8, 5.2, 0.55              # round table
    for r in range(h):
        y = (h - r - 0.5) * res - 0.5
        for c in range(w):
            x = (c + 0.5) * res - 1.0
            if (x - cx) ** 2 + (y - cy) ** 2 <= rr * rr:
                img[r][c] = OCC
    rect(1.6, 1.8, 2.4, 2.6, OCC)            # a cabinet
    data = bytes(v for row in img for v in row)
    (HERE / "office.pgm").write_bytes(f"P5\n# apfplan example office\n{w} {h}\n255\n".encode() + data)
    (HERE / "office.yaml").write_text(
        "image: office.pgm\nresolution: 0.05\norigin: [-1.0, -0.5, 0.0]\nnegate: 0\n"
        "occupied_thresh: 0.65\nfree_thresh: 0.196\nmode: trinary\n", encoding="utf-8")


def rooms(seed: int = 7) -> None:
    n = 64
    rng = random.Random(seed)
    g = [["." for _ in range(n)] for _ in range(n)]  # g[y from top][x]
    for i in range(n):
        g[0][i] = g[n - 1][i] = g[i][0] = g[i][n - 1] = "@"
    for k in (21, 42):  # walls of a 3 x 3 grid of rooms, doors in each
        for i in range(n):
            g[k][i] = "@"
            g[i][k] = "@"
    for k in (21, 42):
        for a, b in ((1, 21), (21, 42), (42, 63)):
            d = rng.randrange(a + 2, b - 4)
            for t in range(d, d + 3):
                g[k][t] = "."
                g[t][k] = "."
    for _ in range(40):
        x, y = rng.randrange(2, n - 4), rng.randrange(2, n - 4)
        s = rng.choice((1, 2, 2, 3))
        for yy in range(y, y + s):
            for xx in range(x, x + s):
                if g[yy][xx] == "." and xx not in (21, 42) and yy not in (21, 42):
                    g[yy][xx] = "T"
    (HERE / "rooms-64.map").write_text(f"type octile\nheight {n}\nwidth {n}\nmap\n" + "\n".join("".join(r) for r in g) + "\n",
                                       encoding="utf-8")
    free = [(x, y) for y in range(n) for x in range(n) if g[y][x] == "."]
    lines = ["version 1"]
    tries = 0
    problems: list[tuple[int, tuple[int, int], tuple[int, int], float]] = []
    while len(problems) < 24 and tries < 10_000:
        tries += 1
        p0, p1 = rng.choice(free), rng.choice(free)
        dist = octile_distance(g, p0, p1)
        if dist is None or dist < 4:
            continue
        problems.append((int(dist // 4), p0, p1, dist))
    problems.sort(key=lambda p: p[3])
    for b, p0, p1, dist in problems:
        lines.append(f"{b}\trooms-64.map\t{n}\t{n}\t{p0[0]}\t{p0[1]}\t{p1[0]}\t{p1[1]}\t{dist:.8f}")
    (HERE / "rooms-64.map.scen").write_text("\n".join(lines) + "\n", encoding="utf-8")


def octile_distance(g: list[list[str]], s: tuple[int, int], t: tuple[int, int]) -> float | None:
    """Dijkstra on the 8-connected grid without corner cutting (MovingAI's rule)."""
    n = len(g)
    ok = lambda x, y: 0 <= x < n and 0 <= y < n and g[y][x] == "."
    dist = {s: 0.0}
    pq = [(0.0, s)]
    while pq:
        d, (x, y) = heapq.heappop(pq)
        if (x, y) == t:
            return d
        if d > dist[(x, y)]:
            continue
        for dx in (-1, 0, 1):
            for dy in (-1, 0, 1):
                if (dx, dy) == (0, 0) or not ok(x + dx, y + dy):
                    continue
                if dx and dy and not (ok(x + dx, y) and ok(x, y + dy)):
                    continue
                nd = d + (math.sqrt(2) if dx and dy else 1.0)
                if nd < dist.get((x + dx, y + dy), math.inf):
                    dist[(x + dx, y + dy)] = nd
                    heapq.heappush(pq, (nd, (x + dx, y + dy)))
    return None


if __name__ == "__main__":
    office()
    rooms()
