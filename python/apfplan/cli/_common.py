"""What every command shares: the parser class, argument types with bounds, exit codes, the
one place that formats user-visible text and errors, and the output helpers."""

from __future__ import annotations

import argparse
import csv
import io
import json
import re
import threading
from collections.abc import Callable, Iterable, Sequence
from pathlib import Path
from typing import TYPE_CHECKING, Any

from ..bench.sets import MAX_COUNT, MAX_JOBS

if TYPE_CHECKING:
    from ..planning import PlanResult
    from ..scenario import Scenario

EXIT_OK, EXIT_NOT_REACHED, EXIT_USAGE = 0, 1, 2
#: Exit status after a closed pipe (``apfplan ... | head``), as a shell reports SIGPIPE.
EXIT_PIPE = 141
#: Most threads a sweep may ask for.
#: Latest time (seconds) a snapshot may be drawn at.
MAX_TIME = 1e9
#: Options that take a coordinate pair, which may be negative (``--start -0.5,-0.5``).
COORDINATE_OPTIONS = ("--start", "--goal")


class Terminated(BaseException):
    """SIGTERM, turned into an exception so that temporary files are removed on the way out."""


#: Set by the SIGTERM handler: whatever a command ends with after it (an exception that a C
#: extension made of :class:`Terminated`, or none because one swallowed it) is a termination.
TERMINATED = threading.Event()


def check_terminated() -> None:
    """Raise :class:`Terminated` if SIGTERM came and its exception was swallowed on the way (a
    long loop calls this at each round)."""
    if TERMINATED.is_set():
        raise Terminated()


class UsageError(Exception):
    """Bad input: reported in one line with exit status 2."""


class Parser(argparse.ArgumentParser):
    def error(self, message: str) -> Any:  # one line, exit 2
        raise UsageError(f"{message} (see `{self.prog} --help`)")


_CONTROL = re.compile(r"[\x00-\x1f\x7f-\x9f\u2028\u2029]")


def safe(text: object) -> str:
    """``text`` with every control character escaped (``\\n``, ``\\x1b``): file names and
    scenario names never cut a line or reach the terminal as control sequences."""
    s = str(text)
    return _CONTROL.sub(lambda m: repr(m.group(0))[1:-1], s)


def error_line(message: str) -> str:
    """The one line printed for an error: ``apfplan: error: MESSAGE`` with control characters
    escaped (a newline in a file name does not cut the message)."""
    text = safe(message.strip()) or "error"
    return f"apfplan: error: {text}"


def normalize_argv(argv: Sequence[str]) -> list[str]:
    """``--start -0.5,-0.5`` → ``--start=-0.5,-0.5``: argparse would take a value that starts
    with ``-`` for an option."""
    out: list[str] = []
    args = list(argv)
    i = 0
    while i < len(args):
        a = args[i]
        if a == "--":
            out.extend(args[i:])
            break
        if a in COORDINATE_OPTIONS and i + 1 < len(args) and _NEGATIVE_PAIR.match(args[i + 1]):
            out.append(f"{a}={args[i + 1]}")
            i += 2
            continue
        out.append(a)
        i += 1
    return out


_NEGATIVE_PAIR = re.compile(r"^\s*[\[(]?\s*-[0-9.]")


# -- argument types ---------------------------------------------------------------------------

def _int(text: str, what: str) -> int:
    try:
        return int(text.strip())
    except ValueError:
        raise argparse.ArgumentTypeError(f"{what} takes a whole number, got {text!r}") from None


def bounded_int(what: str, lo: int, hi: int | None) -> Any:
    """An argument type: a whole number from ``lo`` to ``hi`` (inclusive)."""

    def parse(text: str) -> int:
        v = _int(text, what)
        if v < lo or (hi is not None and v > hi):
            raise argparse.ArgumentTypeError(f"{what} must be from {lo} to {hi}, got {text}" if hi is not None
                                             else f"{what} must be >= {lo}, got {text}")
        return v

    return parse


def bounded_float(what: str, lo: float, hi: float, *, open_lo: bool = False) -> Any:
    """An argument type: a finite number from ``lo`` to ``hi`` (``lo`` excluded with
    ``open_lo``)."""

    def parse(text: str) -> float:
        try:
            v = float(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"{what} takes a number, got {text!r}") from None
        if not ((lo < v if open_lo else lo <= v) and v <= hi):
            raise argparse.ArgumentTypeError(f"{what} must be in {'(' if open_lo else '['}{lo:g}, {hi:g}], got {text}")
        return v

    return parse


jobs_type = bounded_int("--jobs", 0, MAX_JOBS)
count_type = bounded_int("--count", 1, MAX_COUNT)
max_vertices_type = bounded_int("--max-vertices", 4, 1_000_000)
limit_type = bounded_int("--limit", 1, 10**9)
bucket_type = bounded_int("--bucket", 0, 10**9)


#: The most pixels of a picture (``plot``: 64 Mpx, an RGBA buffer of 256 MB) and of an
#: animation's frame (``animate``: 16 Mpx, 64 MB a frame, some of which a GIF keeps).
MAX_PICTURE_PIXELS = 1 << 26
MAX_FRAME_PIXELS = 1 << 24


def _size(text: str, most: int) -> tuple[int, int]:
    try:
        w, h = (int(v) for v in text.lower().split("x"))
    except ValueError:
        raise argparse.ArgumentTypeError(f"--size must look like 1000x800, got {text!r}") from None
    if not (16 <= w <= 20000 and 16 <= h <= 20000):
        raise argparse.ArgumentTypeError(f"--size must be between 16 and 20000 pixels a side, got {text!r}")
    if w * h > most:
        raise argparse.ArgumentTypeError(f"--size {text}: {w * h} pixels, at most {most} (e.g. {int(most ** 0.5)}x{int(most ** 0.5)})")
    return w, h


def size(text: str) -> tuple[int, int]:
    """A picture's ``WxH``: 16 to 20000 a side, at most :data:`MAX_PICTURE_PIXELS`."""
    return _size(text, MAX_PICTURE_PIXELS)


def frame_size(text: str) -> tuple[int, int]:
    """An animation frame's ``WxH``: 16 to 20000 a side, at most :data:`MAX_FRAME_PIXELS`."""
    return _size(text, MAX_FRAME_PIXELS)


def times(text: str) -> list[float]:
    try:
        ts = [float(v) for v in text.split(",") if v.strip()]
    except ValueError:
        raise argparse.ArgumentTypeError(f"--at takes times in seconds like 0,10,20, got {text!r}") from None
    if not ts or any(not (0 <= t <= MAX_TIME) for t in ts):
        raise argparse.ArgumentTypeError(f"--at takes times from 0 to {MAX_TIME:g} seconds, got {text!r}")
    return ts


def seed(text: str) -> int:
    v = _int(text, "--seed")
    if not 0 <= v < 2**64:
        raise argparse.ArgumentTypeError(f"--seed must be from 0 to 2^64 - 1, got {v}")
    return v


fps = bounded_int("--fps", 1, 240)


def seconds(text: str) -> float:
    try:
        v = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a number, got {text!r}") from None
    if not (0 < v <= 600):
        raise argparse.ArgumentTypeError(f"expected a number of seconds in (0, 600], got {text!r}")
    return v


def xy(text: str) -> tuple[float, float]:
    try:
        x, y = (float(v) for v in text.replace(" ", "").strip("[]()").split(","))
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a point x,y, got {text!r}") from None
    if not all(abs(v) < float("inf") for v in (x, y)):
        raise argparse.ArgumentTypeError(f"expected finite coordinates, got {text!r}")
    return x, y


def length(text: str) -> float:
    try:
        v = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a number, got {text!r}") from None
    if not (0 <= v < float("inf")):
        raise argparse.ArgumentTypeError(f"expected a finite number >= 0, got {text!r}")
    return v


def planners(text: str) -> list[str]:
    names = [p.strip() for p in text.split(",") if p.strip()]
    if not names:
        raise argparse.ArgumentTypeError("expected a comma-separated list of planners")
    return names


def dask_address(text: str) -> str:
    """A scheduler address, or ``local:N`` with 1 <= N <= MAX_JOBS workers (checked by the
    bench's own parser, here at the command line)."""
    from ..bench.runners import dask_workers
    from ..scenario import ScenarioError

    if not text.strip():
        raise argparse.ArgumentTypeError("--dask takes a scheduler address or local:N")
    try:
        dask_workers(text)
    except ScenarioError as e:
        raise argparse.ArgumentTypeError(e.message) from None
    return text


# -- arguments shared by several commands ---------------------------------------------------------

def map_args(q: argparse.ArgumentParser, robot: bool = True) -> None:
    if robot:
        q.add_argument("--start", type=xy, metavar="X,Y", help="robot start (required with a map file)")
        q.add_argument("--goal", type=xy, metavar="X,Y", help="robot goal (required with a map file)")
    q.add_argument("--radius", type=length, metavar="R", help="robot radius (map files: default a quarter of a cell)")
    q.add_argument("--resolution", type=length, metavar="RES", help="cell side of a MovingAI map (default 1)")
    q.add_argument("--unknown", choices=("occupied", "free"), help="unknown cells of a ROS map (default occupied)")


def scenario_args(q: argparse.ArgumentParser) -> None:
    q.add_argument("scenario", metavar="FILE|NAME",
                   help="a scenario file (YAML/JSON), a bundled name (see `apfplan examples`), or a map "
                        "(ROS map_server YAML or MovingAI .map) with --start and --goal")
    q.add_argument("--set", dest="settings", action="append", default=[], metavar="KEY.PATH=VALUE",
                   help="override a scenario field, e.g. planner.repulsive.gain=1e5 (repeatable; KEY.PATH=~ resets it to its default)")
    map_args(q)


def planner_args(q: argparse.ArgumentParser, verb: str, together: str) -> None:
    """``--planner`` (repeatable) and ``--compare P1,P2``: the presets a command plans and
    ``verb``s (draw, animate), several ``together`` (on one picture, in one animation)."""
    q.add_argument("--planner", "-p", action="append", default=[], help=f"preset to plan and {verb} (repeatable)")
    q.add_argument("--compare", type=planners, default=[], metavar="P1,P2", help=f"several presets {together}")


def preset_names() -> list[str]:
    from ..catalogue import PRESETS

    return list(PRESETS)


# -- loading and outputs ------------------------------------------------------------------------

def load_scenario(args: argparse.Namespace) -> Scenario:
    """The scenario of a command: a file, a bundled name, or a map with --start and --goal,
    with the robot flags and ``--set`` applied."""
    from ..maps import _flag, find_map_file, is_map_file, map_scenario
    from ..scenario import ScenarioError, load

    start, goal, radius = getattr(args, "start", None), getattr(args, "goal", None), getattr(args, "radius", None)
    map_file = find_map_file(args.scenario)
    if map_file is not None and is_map_file(map_file):
        if start is None or goal is None:
            raise UsageError(f"{args.scenario} is a map: give the robot's --start X,Y and --goal X,Y")
        sc = map_scenario(map_file, start, goal, radius=radius, resolution=getattr(args, "resolution", None),
                          unknown=getattr(args, "unknown", None))
    else:
        sc = load(args.scenario)
        robot = [f"robot.{k}=[{v[0]!r}, {v[1]!r}]" for k, v in (("start", start), ("goal", goal)) if v is not None]
        if radius is not None:
            robot.append(f"robot.radius={radius!r}")
        if robot:
            try:
                sc = sc.with_settings(robot)
            except ScenarioError as e:
                raise _flag(e, file=sc.source or sc.name) from None
    settings = getattr(args, "settings", [])
    if settings:
        try:
            sc = sc.with_settings(settings)
        except ScenarioError as e:
            raise ScenarioError(f"--set {e}") from None
    return sc


def refuse_inputs(target: str | Path, inputs: Sequence[str | Path]) -> None:
    """Outputs never replace what the run reads (a scenario file, a map file, a map's image):
    compared as resolved paths and by inode."""
    import os

    t = Path(target)
    try:
        t_real = Path(os.path.realpath(t))
    except OSError:
        return
    for p in inputs:
        if not p:
            continue
        q = Path(p)
        same = Path(os.path.realpath(q)) == t_real
        if not same and t.exists() and q.exists():
            try:
                same = os.path.samefile(t, q)
            except OSError:
                same = False
        if same:
            raise UsageError(f"-o {target}: is an input of this run ({q}); choose another output")


def distinct_outputs(outputs: Sequence[tuple[str, str | None]]) -> None:
    """The outputs of one run, as (option, path) with ``None`` for an option not given: an
    empty path is a usage error (nothing would be written), and so are two options naming the
    same file (one would replace the other)."""
    import os

    seen: list[tuple[str, str, str]] = []
    for option, path in outputs:
        if path is None:
            continue
        if not path.strip():
            raise UsageError(f"{option}: an empty path; give a file name")
        real = os.path.realpath(path)
        for other, other_path, other_real in seen:
            if real == other_real:
                raise UsageError(f"{option} {safe(path)}: the same file as {other} {safe(other_path)}; give each output its own file")
        seen.append((option, path, real))


def scenario_inputs(sc: Scenario) -> list[str]:
    """The files a scenario was read from: its own file and its map files."""
    own: list[str] = []
    if sc.source:
        own.append(sc.source)
        # A bundled scene's source is its name; its file is NAME.yaml in its directory.
        own.append(str(Path(sc.base_dir or ".") / f"{sc.source}.yaml"))
    return [*own, *sc.input_files()]


def write_json_or_csv(path: str, what: str, as_dict: Callable[[], Any], header: list[str], rows: Callable[[], Iterable[list[Any]]]) -> None:
    """Write ``as_dict()`` as JSON or ``header`` + ``rows()`` as CSV, by the suffix of ``path``
    (atomically); any other suffix is a usage error naming ``what`` is written."""
    from .._io import write_text

    suffix = Path(path).suffix.lower()
    if suffix == ".json":
        write_text(path, json.dumps(as_dict(), indent=1, allow_nan=False) + "\n")
    elif suffix == ".csv":
        buf = io.StringIO()
        w = csv.writer(buf)
        w.writerow(header)
        w.writerows(rows())
        write_text(path, buf.getvalue())
    else:
        raise UsageError(f"-o {path}: {what} can be written as .json or .csv")


def write_path(path: str, r: PlanResult) -> None:
    headings = r.headings
    header = ["step", "t", "x", "y"] + ([] if headings is None else ["heading"])

    def rows() -> Iterable[list[Any]]:
        for i, ((x, y), t) in enumerate(zip(r.path, r.times)):
            yield [i, repr(float(t)), repr(float(x)), repr(float(y))] + ([] if headings is None else [repr(float(headings[i]))])

    write_json_or_csv(path, "the path", r.to_dict, header, rows)


def check_results_output(args: argparse.Namespace) -> None:
    """A benchmark's ``-o`` (a .csv or .parquet results file) and ``--resume`` (which needs it)."""
    if args.resume and not args.output:
        raise UsageError("--resume continues the results file of -o; give -o FILE")
    if args.output and Path(args.output).suffix.lower() not in (".csv", ".parquet"):
        raise UsageError(f"-o {args.output}: results are written as .csv or .parquet")


def check_image_suffix(path: str) -> None:
    if Path(path).suffix.lower() not in (".png", ".svg", ".pdf"):
        raise UsageError(f"-o {path}: pictures can be written as .png, .svg or .pdf")


def clearance_text(value: float, digits: int = 2) -> str:
    """A clearance for the text output: ``none`` when nothing was in range (+inf: no obstacle,
    wall or map), so no ``inf`` is printed."""
    import math

    return f"{value:.{digits}f}" if math.isfinite(value) else "none (nothing in range)"


def console(**kw: Any) -> Any:
    """A rich console on stdout (soft wrap: a long line is the terminal's to wrap)."""
    from rich.console import Console

    return Console(**kw)
