"""Recorded crowds: the ETH/UCY pedestrian text format read into tracks, and tracks written as a
scenario of moving discs (``motion: {kind: trajectory}``), the robot crossing the scene.

The format (whitespace- or tab-separated numbers, one row per pedestrian and frame; blank
lines and lines starting with ``#`` are skipped), told apart by the column count:

* 4 columns ``frame id x y`` (the copies of ETH and UCY most trajectory-prediction code
  ships, e.g. Social-GAN's ``datasets/*/*.txt``);
* 8 columns ``frame id x z y vx vz vy`` (the original ETH ``obsmat.txt``: ``z`` is the height,
  ignored, and so are the velocities, which the interpolation between samples replaces).

Time is ``t = frame / fps - t0`` with ``t0`` the window's start (``--from``), or by default
``t = (frame - f0) / fps`` with ``f0`` the first frame kept, so the scene starts at t = 0 with
the robot (and round frame counts give round times). Coordinates are taken as they are
(metres in both data sets). Every float is written with ``repr`` so that the scenario's samples
equal the file's numbers exactly.
"""

from __future__ import annotations

import json
import math
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

from ._io import read_text
from .scenario import ScenarioError

__all__ = ["Crowd", "crowd_yaml", "parse_eth", "read_eth", "synthetic_eth"]

#: Column counts of the two layouts.
ETH_COLUMNS = {4: "frame id x y", 8: "frame id x z y vx vz vy"}


@dataclass(frozen=True)
class Crowd:
    """Tracks read from a crowd file: per pedestrian id (as written, ``1.0`` → ``"1"``) its
    samples ``(t, x, y)`` in time order; ``t0`` is the time subtracted (seconds), ``f0`` the
    first frame when time counts from it (no ``--from``), ``columns`` the layout detected."""

    tracks: dict[str, list[tuple[float, float, float]]]
    t0: float
    fps: float
    columns: int
    source: str
    f0: float | None = None

    @property
    def clock(self) -> str:
        """How scene time was made from the frames, as a formula."""
        if self.f0 is None:
            return f"t = frame / {self.fps!r} - {self.t0!r}"
        return f"t = (frame - {self.f0!r}) / {self.fps!r}"

    @property
    def samples(self) -> int:
        return sum(len(s) for s in self.tracks.values())


def _number(token: str, where: str, what: str) -> float:
    try:
        v = float(token)
    except ValueError:
        raise ScenarioError(f"{where}: {what} must be a number, got {token!r}") from None
    if not math.isfinite(v):
        raise ScenarioError(f"{where}: {what} must be finite, got {token!r}")
    return v


def _ident(v: float) -> str:
    return str(int(v)) if v.is_integer() else repr(v)


def read_eth(path: str | Path, fps: float, t_from: float | None = None, t_to: float | None = None) -> Crowd:
    """Read an ETH/UCY file (see the module doc) with frame rate ``fps``; keep the rows with
    ``t_from <= frame / fps <= t_to`` (either bound may be None) and shift time by ``t_from``
    (default: the first kept row's time). Errors name the file and the line."""
    if not (isinstance(fps, (int, float)) and math.isfinite(fps) and fps > 0):
        raise ScenarioError(f"fps must be a finite number > 0, got {fps!r}")
    return parse_eth(read_text(path), str(path), fps, t_from, t_to)


def parse_eth(text: str, path: str, fps: float, t_from: float | None = None, t_to: float | None = None) -> Crowd:
    """:func:`read_eth` of ``text`` (``path`` names it in errors)."""
    if not (isinstance(fps, (int, float)) and math.isfinite(fps) and fps > 0):
        raise ScenarioError(f"fps must be a finite number > 0, got {fps!r}")
    columns = 0
    rows: list[tuple[float, str, float, float, int, float]] = []
    for n, line in enumerate(text.splitlines(), 1):
        tokens = line.split()
        if not tokens or tokens[0].startswith("#"):
            continue
        where = f"{path}:{n}"
        if columns == 0:
            if len(tokens) not in ETH_COLUMNS:
                raise ScenarioError(f"{where}: {len(tokens)} columns; an ETH/UCY file has 4 ({ETH_COLUMNS[4]}) or 8 ({ETH_COLUMNS[8]})")
            columns = len(tokens)
        elif len(tokens) != columns:
            raise ScenarioError(f"{where}: {len(tokens)} columns where the file's first row has {columns} ({ETH_COLUMNS[columns]})")
        frame = _number(tokens[0], where, "the frame")
        ident = _ident(_number(tokens[1], where, "the pedestrian id"))
        x = _number(tokens[2], where, "x")
        y = _number(tokens[4] if columns == 8 else tokens[3], where, "y")
        t = frame / fps
        if (t_from is not None and t < t_from) or (t_to is not None and t > t_to):
            continue
        rows.append((t, ident, x, y, n, frame))
    if columns == 0:
        raise ScenarioError(f"{path}: no rows (an ETH/UCY file has rows `{ETH_COLUMNS[4]}`)")
    if not rows:
        if t_from is not None and t_to is not None:
            span = f"between --from {t_from:g} and --to {t_to:g}"
        elif t_from is not None:
            span = f"at or after --from {t_from:g}"
        else:
            span = f"at or before --to {t_to:g}"
        raise ScenarioError(f"{path}: no rows {span} (t = frame / {fps!r} s)")
    f0 = min(r[5] for r in rows)
    t0 = t_from if t_from is not None else f0 / fps
    by_id: dict[str, list[tuple[float, float, float, int]]] = {}
    for t, ident, x, y, n, frame in rows:
        # Scene time: frame / fps - from, or (frame - first frame) / fps.
        by_id.setdefault(ident, []).append((t - t_from if t_from is not None else (frame - f0) / fps, x, y, n))
    tracks: dict[str, list[tuple[float, float, float]]] = {}
    for ident, samples in by_id.items():
        samples.sort(key=lambda s: s[0])
        for a, b in zip(samples, samples[1:]):
            if b[0] == a[0]:
                raise ScenarioError(f"{path}:{b[3]}: pedestrian {ident} appears twice at frame time {b[0]!r} s (also line {a[3]})")
        tracks[ident] = [(t, x, y) for t, x, y, _ in samples]
    return Crowd(tracks, t0, float(fps), columns, str(path), None if t_from is not None else f0)


def _f(v: float) -> str:
    """A float as YAML: ``repr`` (shortest round-trip digits)."""
    return repr(float(v))


def _pair(p: Sequence[float]) -> str:
    return f"[{_f(p[0])}, {_f(p[1])}]"


def crowd_yaml(crowd: Crowd, *, radius: float = 0.3, robot_radius: float = 0.3, start: Sequence[float] | None = None,
               goal: Sequence[float] | None = None, margin: float = 2.0, time_step: float = 0.1, speed: float = 1.0,
               name: str | None = None) -> str:
    """The scenario text of ``crowd``: one disc of ``radius`` per pedestrian with its samples
    (absent outside them), workspace bounds around every sample plus ``margin``, the robot
    (``robot_radius``) from ``start`` to ``goal`` — by default across the scene's longer
    side, half the margin outside the data (where no pedestrian's centre comes) — stepping
    ``speed * time_step`` every ``time_step`` seconds."""
    for what, v in (("radius", radius), ("margin", margin), ("time step", time_step), ("speed", speed)):
        if not (math.isfinite(v) and v > 0):
            raise ScenarioError(f"{what} must be a finite number > 0, got {v!r}")
    if not (math.isfinite(robot_radius) and robot_radius >= 0):
        raise ScenarioError(f"robot radius must be a finite number >= 0, got {robot_radius!r}")
    xs = [x for s in crowd.tracks.values() for _, x, _ in s]
    ys = [y for s in crowd.tracks.values() for _, _, y in s]
    (x0, x1), (y0, y1) = (min(xs), max(xs)), (min(ys), max(ys))
    if start is None or goal is None:
        mx, my = 0.5 * (x0 + x1), 0.5 * (y0 + y1)
        h = 0.5 * margin
        if x1 - x0 >= y1 - y0:
            s0, g0 = (x0 - h, my), (x1 + h, my)
        else:
            s0, g0 = (mx, y0 - h), (mx, y1 + h)
        start = start if start is not None else s0
        goal = goal if goal is not None else g0
    lo = (min(x0, start[0], goal[0]) - margin, min(y0, start[1], goal[1]) - margin)
    hi = (max(x1, start[0], goal[0]) + margin, max(y1, start[1], goal[1]) + margin)
    title = name or Path(crowd.source).stem
    out = [
        "version: 1",
        f"name: {json.dumps(title)}",
        f"description: {json.dumps(f'ETH/UCY import of {Path(crowd.source).name}: {len(crowd.tracks)} pedestrians, {crowd.clock}')}",
        f"workspace: {{bounds: [{_pair(lo)}, {_pair(hi)}]}}",
        f"robot: {{start: {_pair(start)}, goal: {_pair(goal)}, radius: {_f(robot_radius)}}}",
        f"time_step: {_f(time_step)}",
        f"planner: {{step: {_f(speed * time_step)}}}",
        "obstacles:" if crowd.tracks else "obstacles: []",
    ]
    for ident, samples in crowd.tracks.items():
        out += [
            f"  - name: {json.dumps('ped-' + ident)}",
            "    shape: circle",
            f"    center: {_pair(samples[0][1:])}",
            f"    radius: {_f(radius)}",
            "    motion:",
            "      kind: trajectory",
            "      outside: absent",
            "      samples:",
        ]
        out += [f"        - [{_f(t)}, {_f(x)}, {_f(y)}]" for t, x, y in samples]
    return "\n".join(out) + "\n"


def synthetic_eth(seed: int = 0, pedestrians: int = 24, duration: float = 40.0, fps: float = 2.5) -> str:
    """A synthetic crowd in the 4-column ETH/UCY format (``frame id x y``, tab-separated, one
    frame per 1/``fps`` s, coordinates in millimetre steps like the data sets): ``pedestrians``
    walkers crossing a 16 × 8 m plaza from either side at 0.8–1.5 m/s with a slight drift,
    entering at staggered times within ``duration`` seconds and leaving at the far side. The
    bundled ``crowd`` scene is made from ``synthetic_eth()`` (see tests/test_crowd.py)."""
    import random

    rng = random.Random(seed)
    rows: list[tuple[int, int, float, float]] = []
    for pid in range(1, pedestrians + 1):
        rightward = pid % 2 == 1
        speed = rng.uniform(0.8, 1.5)
        drift = rng.uniform(-0.15, 0.15)
        x, y = (0.0, rng.uniform(0.5, 7.5)) if rightward else (16.0, rng.uniform(0.5, 7.5))
        frame = int(rng.uniform(0.0, 0.75 * duration) * fps)
        while 0.0 <= x <= 16.0 and 0.0 <= y <= 8.0:
            rows.append((frame, pid, round(x, 3), round(y, 3)))
            x += (speed if rightward else -speed) / fps
            y += drift / fps
            frame += 1
    rows.sort()
    return "".join(f"{f}\t{p}\t{x!r}\t{y!r}\n" for f, p, x, y in rows)
