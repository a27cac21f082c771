"""The ``apfplan`` command line.

Exit status: 0 when the goal is reached or the command succeeded, 1 when a plan ended
without reaching the goal, 2 for bad input or usage (one line on stderr, no traceback).
"""

from __future__ import annotations

import argparse
import csv
import io
import json
import sys
from pathlib import Path
from typing import Any, Sequence

EXIT_OK, EXIT_NOT_REACHED, EXIT_USAGE = 0, 1, 2
#: The problem of the bundled rooms-64.map.scen that `apfplan demo` draws.
DEMO_SCEN_LINE = 8


class UsageError(Exception):
    """Bad input: reported in one line with exit status 2."""


class _Parser(argparse.ArgumentParser):
    def error(self, message: str) -> None:  # one line, exit 2
        raise UsageError(f"{message} (see `{self.prog} --help`)")


def _size(text: str) -> tuple[int, int]:
    try:
        w, h = (int(v) for v in text.lower().split("x"))
    except ValueError:
        raise argparse.ArgumentTypeError(f"--size must look like 1000x800, got {text!r}") from None
    if not (16 <= w <= 20000 and 16 <= h <= 20000):
        raise argparse.ArgumentTypeError(f"--size must be between 16 and 20000 pixels a side, got {text!r}")
    return w, h


def _times(text: str) -> list[float]:
    try:
        ts = [float(v) for v in text.split(",") if v.strip()]
    except ValueError:
        raise argparse.ArgumentTypeError(f"--at takes times in seconds like 0,10,20, got {text!r}") from None
    if not ts or any(not (t >= 0 and t < float("inf")) for t in ts):
        raise argparse.ArgumentTypeError(f"--at takes finite times >= 0, got {text!r}")
    return ts


def _seed(text: str) -> int:
    try:
        v = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"--seed takes a whole number, got {text!r}") from None
    if not 0 <= v < 2**64:
        raise argparse.ArgumentTypeError(f"--seed must be from 0 to 2^64 - 1, got {v}")
    return v


def _positive_int(text: str) -> int:
    try:
        v = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a whole number, got {text!r}") from None
    if not 1 <= v <= 240:
        raise argparse.ArgumentTypeError(f"expected 1 to 240, got {v}")
    return v


def _positive_float(text: str) -> float:
    try:
        v = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a number, got {text!r}") from None
    if not (0 < v <= 600):
        raise argparse.ArgumentTypeError(f"expected a number of seconds in (0, 600], got {text!r}")
    return v


def _xy(text: str) -> tuple[float, float]:
    try:
        x, y = (float(v) for v in text.replace(" ", "").strip("[]()").split(","))
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a point x,y, got {text!r}") from None
    if not all(abs(v) < float("inf") for v in (x, y)):
        raise argparse.ArgumentTypeError(f"expected finite coordinates, got {text!r}")
    return x, y


def _length(text: str) -> float:
    try:
        v = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a number, got {text!r}") from None
    if not (0 <= v < float("inf")):
        raise argparse.ArgumentTypeError(f"expected a finite number >= 0, got {text!r}")
    return v


def _planners(text: str) -> list[str]:
    names = [p.strip() for p in text.split(",") if p.strip()]
    if not names:
        raise argparse.ArgumentTypeError("expected a comma-separated list of planners")
    return names


def _build_parser() -> argparse.ArgumentParser:
    p = _Parser(prog="apfplan", description="Artificial potential field path planning for 2-D mobile robots.")
    from . import __version__

    p.add_argument("--version", action="version", version=f"apfplan {__version__}")
    sub = p.add_subparsers(dest="command", metavar="COMMAND", parser_class=_Parser)
    sub.required = True

    def scenario_args(q: argparse.ArgumentParser) -> None:
        q.add_argument("scenario", metavar="FILE|NAME",
                       help="a scenario file (YAML/JSON), a bundled name (see `apfplan examples`), or a map "
                            "(ROS map_server YAML or MovingAI .map) with --start and --goal")
        q.add_argument("--set", dest="settings", action="append", default=[], metavar="KEY.PATH=VALUE",
                       help="override a scenario field, e.g. planner.repulsive.gain=1e5 (repeatable)")
        map_args(q)

    def map_args(q: argparse.ArgumentParser, robot: bool = True) -> None:
        if robot:
            q.add_argument("--start", type=_xy, metavar="X,Y", help="robot start (required with a map file)")
            q.add_argument("--goal", type=_xy, metavar="X,Y", help="robot goal (required with a map file)")
        q.add_argument("--radius", type=_length, metavar="R", help="robot radius (map files: default a quarter of a cell)")
        q.add_argument("--resolution", type=_length, metavar="RES", help="cell side of a MovingAI map (default 1)")
        q.add_argument("--unknown", choices=("occupied", "free"), help="unknown cells of a ROS map (default occupied)")

    q = sub.add_parser("plan", help="plan a scenario and report its status")
    scenario_args(q)
    q.add_argument("--planner", "-p", help="preset (`apfplan examples --planners` lists them): " + ", ".join(_preset_names()))
    q.add_argument("--json", action="store_true", help="print one JSON object")
    q.add_argument("-o", "--output", help="write the path to a .json or .csv file")
    q.add_argument("--repro", metavar="FILE.yaml",
                   help="write the scenario with every planner parameter resolved, to rerun this exact plan")

    q = sub.add_parser("plot", help="draw a scenario with one or more plans")
    scenario_args(q)
    q.add_argument("--planner", "-p", action="append", default=[], help="preset to plan and draw (repeatable)")
    q.add_argument("--compare", type=_planners, default=[], metavar="P1,P2", help="several presets on one picture")
    q.add_argument("--field", action="store_true", help="potential contours and force arrows of the first planner")
    q.add_argument("--size", type=_size, default=None, metavar="WxH", help="image size in pixels (default 1000x800; 1500x520 with --at)")
    q.add_argument("--at", type=_times, default=None, metavar="T1,T2,...", help="snapshots at these times (seconds), side by side")
    q.add_argument("-o", "--output", required=True, help="out.png, out.svg or out.pdf")

    q = sub.add_parser("animate", help="an animation of one or more plans (moving obstacles, virtual targets, clock)")
    scenario_args(q)
    q.add_argument("--planner", "-p", action="append", default=[], help="preset to plan and animate (repeatable)")
    q.add_argument("--compare", type=_planners, default=[], metavar="P1,P2", help="several presets in one animation")
    q.add_argument("--field", action="store_true", help="the first planner's potential under the scene, frame by frame")
    q.add_argument("--fps", type=_positive_int, default=20, help="frames per second (default 20)")
    q.add_argument("--duration", type=_positive_float, default=10.0, metavar="SECONDS",
                   help="longest animation; longer runs are subsampled (default 10)")
    q.add_argument("--size", type=_size, default=(800, 640), metavar="WxH", help="frame size in pixels (default 800x640)")
    q.add_argument("-o", "--output", required=True, help="out.gif or out.mp4")

    q = sub.add_parser("validate", help="check a scenario file (or a map file)")
    q.add_argument("scenario", metavar="FILE|NAME")
    map_args(q)

    q = sub.add_parser("scen", help="run a MovingAI .scen problem set on its map: success and length vs the .scen optimum, by bucket")
    q.add_argument("scen", metavar="FILE.map.scen")
    q.add_argument("--bucket", type=int, help="only this bucket")
    q.add_argument("--limit", type=int, help="at most N problems (after --bucket)")
    q.add_argument("--planner", "-p", type=_planners, default=["paper"], metavar="P1,P2",
                   help="presets and baselines as for `bench` (default paper)")
    q.add_argument("--jobs", "-j", type=int, default=0, help="threads for the APF plans (0: all cores)")
    q.add_argument("-o", "--output", help="results.csv or results.parquet")
    map_args(q, robot=False)

    q = sub.add_parser("map", help="map conversions: `apfplan map polygons FILE -o scenario.yaml`")
    q.add_argument("action", choices=("polygons",), help="polygons: trace the occupied regions into simple polygons")
    q.add_argument("map_file", metavar="FILE", help="a ROS map_server YAML or a MovingAI .map")
    q.add_argument("--tolerance", type=_length, metavar="T", help="Douglas–Peucker tolerance in world units (default half a cell)")
    q.add_argument("--max-vertices", type=int, default=256, metavar="N", help="most vertices per polygon (default 256)")
    q.add_argument("-o", "--output", required=True, help="scenario.yaml to write")
    map_args(q)

    q = sub.add_parser("examples", help="list the bundled scenarios (or the planner presets)")
    q.add_argument("--planners", action="store_true", help="list the planner presets instead")

    q = sub.add_parser("generate", help="write a generated benchmark family as scenario files")
    q.add_argument("family", help="random, gnron, u-trap, narrow-gap or lattice")
    q.add_argument("--count", type=int, default=20)
    q.add_argument("--seed", type=_seed, default=0)
    q.add_argument("-o", "--output", required=True, help="directory for the YAML files")

    q = sub.add_parser("bench", help="planners x scenario sets -> results.csv and a summary (`bench report RESULTS -o DIR` for plots)")
    q.add_argument("sets", nargs="+", metavar="SET", help="scenario file, directory, bundled name, `bundled`, or a family")
    q.add_argument("--planner", "-p", type=_planners, default=["apf"], metavar="P1,P2",
                   help="presets and baselines (astar, astar-smooth, rrtconnect, rrtstar); `apf` = all presets, `all` = everything")
    q.add_argument("--count", type=int, default=200, help="scenarios per generated family (default 200)")
    q.add_argument("--seed", type=_seed, default=0)
    q.add_argument("--jobs", "-j", type=int, default=0, help="threads for the APF plans (0: all cores)")
    q.add_argument("-o", "--output", help="results.csv or results.parquet (rows are written as runs finish)")
    q.add_argument("-O", "--report-dir", dest="report_dir", help="with `bench report`: directory for plots and summary.md")
    q.add_argument("--resume", action="store_true", help="continue an interrupted sweep in --output")
    q.add_argument("--dask", metavar="ADDRESS", help="run on a Dask cluster (scheduler address, or local:N)")

    q = sub.add_parser("demo", help="traditional vs paper on the bundled scenes: pictures and a table")
    q.add_argument("-o", "--output", default="out", help="output directory (default out/)")
    q.add_argument("--planners", type=_planners, default=["traditional", "paper"], metavar="P1,P2")
    return p


def _load(args: argparse.Namespace):
    from .maps import is_map_file, map_scenario
    from .scenario import load

    start, goal, radius = getattr(args, "start", None), getattr(args, "goal", None), getattr(args, "radius", None)
    if is_map_file(args.scenario):
        if start is None or goal is None:
            raise UsageError(f"{args.scenario} is a map: give the robot's --start X,Y and --goal X,Y")
        sc = map_scenario(args.scenario, start, goal, radius, getattr(args, "resolution", None), getattr(args, "unknown", None))
    else:
        sc = load(args.scenario)
        robot = [f"robot.{k}=[{v[0]!r}, {v[1]!r}]" for k, v in (("start", start), ("goal", goal)) if v is not None]
        if radius is not None:
            robot.append(f"robot.radius={radius!r}")
        if robot:
            from .scenario import ScenarioError

            try:
                sc = sc.with_settings(robot)
            except ScenarioError as e:
                from .maps import _flag

                raise ScenarioError(f"{sc.source or sc.name}: {_flag(str(e))}") from None
    settings = getattr(args, "settings", [])
    if settings:
        from .scenario import ScenarioError

        try:
            sc = sc.with_settings(settings)
        except ScenarioError as e:
            raise ScenarioError(f"--set {e}") from None
    return sc


def _cmd_plan(args: argparse.Namespace) -> int:
    from .planning import plan

    sc = _load(args)
    for target in (args.output, args.repro):
        if target:
            _refuse_inputs(target, sc)
    r = plan(sc, args.planner)
    if args.output:
        _write_path(args.output, r)
    if args.repro:
        from ._io import write_text

        write_text(args.repro, f"# reproduction: apfplan plan {args.repro}  (status was {r.status})\n" + sc.reproduction(args.planner))
    if args.json:
        d = r.to_dict(include_path=False)
        d["scenario"] = sc.name
        print(json.dumps(d))
    else:
        from rich.console import Console

        from rich.markup import escape

        c = Console(soft_wrap=True)
        colour = "green" if r.reached else "red"
        c.print(f"[bold]{escape(sc.name)}[/bold] with [bold]{escape(str(r.planner))}[/bold]: [{colour}]{r.status}[/{colour}]")
        c.print(f"  steps {r.steps}, path length {r.path_length:.2f}, min clearance {r.min_clearance:.2f}, "
                f"distance to goal {r.final_goal_distance:.2f}, escapes {len(r.escapes)}, {r.compute_time_s * 1e3:.3f} ms")
        if r.collision:
            who = r.collision["obstacle"]
            what = "the map" if who == "map" else "the workspace bounds" if who == "workspace" else f"obstacle {who}"
            c.print(f"  collided with {what} at step {r.collision['step']} (t = {r.collision['time']:.3f} s)")
    return EXIT_OK if r.reached else EXIT_NOT_REACHED


def _write_path(path: str, r) -> None:
    from ._io import write_text

    suffix = Path(path).suffix.lower()
    if suffix == ".json":
        write_text(path, json.dumps(r.to_dict(), indent=1) + "\n")
    elif suffix == ".csv":
        buf = io.StringIO()
        w = csv.writer(buf)
        w.writerow(["step", "t", "x", "y"])
        for i, ((x, y), t) in enumerate(zip(r.path, r.times)):
            w.writerow([i, repr(float(t)), repr(float(x)), repr(float(y))])
        write_text(path, buf.getvalue())
    else:
        raise UsageError(f"-o {path}: the path can be written as .json or .csv")


def _check_image_suffix(path: str) -> None:
    if Path(path).suffix.lower() not in (".png", ".svg", ".pdf"):
        raise UsageError(f"-o {path}: pictures can be written as .png, .svg or .pdf")


def _cmd_plot(args: argparse.Namespace) -> int:
    from .planning import plan
    from .plotting import plot_plans, save

    _check_image_suffix(args.output)
    sc = _load(args)
    names = list(dict.fromkeys(args.planner + args.compare)) or [None]
    results = [plan(sc, n) for n in names]
    if args.at is not None:
        from .plotting import plot_snapshots

        fig = plot_snapshots(sc, results, args.at, size_px=args.size or (1500, 520))
    else:
        fig = plot_plans(sc, results, show_field=args.field, size_px=args.size or (1000, 800))
    save(fig, args.output)
    print(f"wrote {args.output}")
    return EXIT_OK


def _cmd_animate(args: argparse.Namespace) -> int:
    from .animation import WriterUnavailable, animate
    from .planning import plan

    if Path(args.output).suffix.lower() not in (".gif", ".mp4"):
        raise UsageError(f"-o {args.output}: animations can be written as .gif or .mp4")
    sc = _load(args)
    names = list(dict.fromkeys(args.planner + args.compare)) or [None]
    results = [plan(sc, n) for n in names]
    from rich.console import Console
    from rich.progress import BarColumn, Progress, TextColumn, TimeRemainingColumn

    # The progress bar goes to stderr, and only to a terminal: stdout stays the one result line.
    err = Console(stderr=True)
    try:
        with Progress(TextColumn("rendering {task.description}"), BarColumn(), TextColumn("{task.completed}/{task.total} frames"),
                      TimeRemainingColumn(), transient=True, console=err, disable=not err.is_terminal) as bar:
            task = bar.add_task(Path(args.output).name, total=None)

            def progress(i: int, n: int) -> None:
                bar.update(task, completed=i + 1, total=n)

            n = animate(sc, results, args.output, fps=args.fps, max_seconds=args.duration, show_field=args.field,
                        size_px=args.size, progress=progress)
    except WriterUnavailable as e:
        raise UsageError(str(e)) from None
    print(f"wrote {args.output} ({n} frames at {args.fps} fps)")
    return EXIT_OK


def _cmd_validate(args: argparse.Namespace) -> int:
    from .maps import is_map_file, load_grid

    if is_map_file(args.scenario) and (args.start is None or args.goal is None):
        g = load_grid(args.scenario, args.resolution, args.unknown)
        occ = g.occupancy()
        (x0, y0), (x1, y1) = g.extent()
        print(f"ok: {args.scenario}: map of {g.width} x {g.height} cells of {g.resolution:g}, {int(occ.sum())} occupied, "
              f"extent [{x0:g}, {y0:g}] to [{x1:g}, {y1:g}]")
        return EXIT_OK
    sc = _load(args)
    extra = ""
    if sc.map_info:
        m = sc.map_info
        extra = f", a map of {m['width']} x {m['height']} cells of {m['resolution']:g}"
    print(f"ok: {sc.name}: {len(sc.obstacles)} obstacles{extra}, start {sc.start.tolist()}, goal {sc.goal.tolist()}")
    return EXIT_OK


def _cmd_scen(args: argparse.Namespace) -> int:
    from . import bench
    from .maps import run_scen

    if args.limit is not None and args.limit < 1:
        raise UsageError(f"--limit must be >= 1, got {args.limit}")
    if args.jobs < 0:
        raise UsageError(f"--jobs must be >= 0, got {args.jobs}")
    if args.output and Path(args.output).suffix.lower() not in (".csv", ".parquet"):
        raise UsageError(f"-o {args.output}: results are written as .csv or .parquet")
    res = args.resolution if args.resolution else 1.0
    planners = bench.check_planners(args.planner)
    rows = run_scen(args.scen, planners, args.bucket, args.limit, res, args.radius, args.output, args.jobs)
    summary = bench.summarize(rows)
    bench.print_summary(summary)
    print("length / opt: path length over the .scen optimal (octile, 8-connected) length; an any-angle path can be shorter than 1")
    if args.output:
        print(f"{len(rows)} rows in {args.output}")
    return EXIT_OK


def _cmd_map(args: argparse.Namespace) -> int:
    from ._io import write_text
    from .maps import polygons_scenario

    if args.max_vertices < 4:
        raise UsageError(f"--max-vertices must be >= 4, got {args.max_vertices}")
    if Path(args.output).suffix.lower() not in (".yaml", ".yml", ".json"):
        raise UsageError(f"-o {args.output}: a scenario is written as .yaml or .json")
    sc = polygons_scenario(args.map_file, args.tolerance, args.resolution, args.unknown, args.start, args.goal,
                           args.radius, args.max_vertices)
    text = json.dumps(sc.to_dict(), indent=1) + "\n" if Path(args.output).suffix.lower() == ".json" else sc.to_yaml()
    write_text(args.output, text)
    print(f"wrote {args.output}: {len(sc.obstacles)} simple polygons from {args.map_file}")
    return EXIT_OK


def _cmd_examples(args: argparse.Namespace) -> int:
    from rich.console import Console
    from rich.table import Table

    if args.planners:
        from .planning import planner_table

        t = Table(title="planner presets (parameters resolved for the paper's 450 x 360 workspace)")
        for col in ("preset", "what it is", "step", "d0", "eta", "goal factor", "escape"):
            t.add_column(col)
        for row in planner_table():
            p = row["params"]
            gf = p["goal_factor"]
            gf_s = gf["kind"] + (f" sigma={gf['scale']:.4g}" if "scale" in gf else "")
            t.add_row(row["name"], row["summary"], f"{p['step']:.4g}", f"{p['repulsive']['influence']:.4g}",
                      f"{p['repulsive']['gain']:.4g}", gf_s, _escape_text(p))
        Console(width=200).print(t)
        return EXIT_OK
    from .scenario import bundled_names, load

    t = Table(title="bundled scenarios (use them by name)")
    t.add_column("name")
    t.add_column("description")
    for n in bundled_names():
        t.add_row(n, load(n).description)
    from .scenario import bundled_map_names

    for n in bundled_map_names():
        t.add_row(n, load(n).description)
    Console(width=160).print(t)
    return EXIT_OK


#: The planners of the demo's escape pictures.
ESCAPE_DEMO = ("paper", "paper+boundary", "improved+random-walk", "guided")


def _cmd_demo(args: argparse.Namespace) -> int:
    from rich.console import Console
    from rich.table import Table

    from .planning import plan
    from .plotting import plot_plans, save
    from .scenario import bundled_names, load

    out = Path(args.output)
    out.mkdir(parents=True, exist_ok=True)
    t = Table(title=f"{' vs '.join(args.planners)} on the bundled scenarios")
    for col in ("scenario", "planner", "status", "steps", "path length", "min clearance", "escapes", "compute time"):
        t.add_column(col, justify="right" if col not in ("scenario", "planner", "status") else "left")
    for name in bundled_names():
        sc = load(name)
        results = [plan(sc, p) for p in args.planners]
        for r in results:
            colour = "green" if r.reached else "red"
            t.add_row(name, r.planner, f"[{colour}]{r.status}[/{colour}]", str(r.steps), f"{r.path_length:.1f}",
                      f"{r.min_clearance:.2f}", str(len(r.escapes)), f"{r.compute_time_s * 1e3:.3f} ms")
        save(plot_plans(sc, results, size_px=(900, 740)), str(out / f"{name}.png"))
    sc = load("paper-fig3")
    save(plot_plans(sc, [plan(sc, "traditional"), plan(sc, "paper")], show_field=True, field_planner="paper",
                    title="paper-fig3: traditional vs paper, with the paper's field"), str(out / "paper-fig3-field.png"))
    # The paper's Fig. 4: moving obstacles, as a triptych and an animation.
    from .animation import WriterUnavailable, animate
    from .plotting import plot_snapshots

    fig4 = load("paper-fig4")
    fig4_results = [plan(fig4, p) for p in args.planners]
    end = max(r.steps for r in fig4_results) * fig4.time_step
    save(plot_snapshots(fig4, fig4_results, [0.0, round(end * 0.45, 1), round(end, 1)]), str(out / "paper-fig4-triptych.png"))
    try:
        animate(fig4, fig4_results, str(out / "paper-fig4.gif"))
    except WriterUnavailable as e:
        print(f"paper-fig4 animation skipped: {e}")
    # Maps: the bundled ROS map scenario, and a MovingAI map with a problem of its .scen file.
    from .maps import read_scen, scen_scenarios
    from .scenario import bundled_map_dir

    office = load("office-map")
    office_results = [plan(office, p) for p in args.planners]
    save(plot_plans(office, office_results, size_px=(900, 700), title="office-map: a ROS map_server map"), str(out / "office-map.png"))
    scen = bundled_map_dir() / "rooms-64.map.scen"
    problem = [p for p in read_scen(scen) if p.line == DEMO_SCEN_LINE]
    rooms = scen_scenarios(scen, problem)[0]
    save(plot_plans(rooms, [plan(rooms, p) for p in args.planners], size_px=(820, 820),
                    title=f"rooms-64.map (MovingAI), .scen line {DEMO_SCEN_LINE}"), str(out / "rooms-64-map.png"))
    # Escapes beyond the paper: a U-trap and a cluttered lattice, with the escape steps drawn.
    from .bench import generate

    utrap = load("u-trap")
    save(plot_plans(utrap, [plan(utrap, p) for p in ESCAPE_DEMO], size_px=(900, 740),
                    title="u-trap: the paper's method stalls; boundary following and the guided planner get out"),
         str(out / "u-trap-escapes.png"))
    lattice = generate("lattice", 1, 1)[0]
    save(plot_plans(lattice, [plan(lattice, p) for p in ("paper", "paper+boundary", "paper+boundary+smooth")], size_px=(1000, 720),
                    title="lattice: paper vs paper+boundary (and smoothed)"), str(out / "lattice-escapes.png"))
    Console(width=140).print(t)
    print(f"pictures written to {out}/ (paper-fig4.gif is the animation of the moving-obstacle scene; "
          "office-map.png and rooms-64-map.png are plans on maps; u-trap-escapes.png and lattice-escapes.png show the escapes)")
    return EXIT_OK


def _cmd_generate(args: argparse.Namespace) -> int:
    from ._io import write_text
    from .bench import generate

    scs = generate(args.family, args.count, args.seed)
    out = Path(args.output)
    out.mkdir(parents=True, exist_ok=True)
    for sc in scs:
        write_text(out / f"{sc.name}.yaml", sc.to_yaml())
    print(f"wrote {len(scs)} {args.family} scenarios to {out}/")
    return EXIT_OK


def _cmd_bench(args: argparse.Namespace) -> int:
    from . import bench

    if args.sets[0] == "report":
        if len(args.sets) != 2:
            raise UsageError("usage: apfplan bench report RESULTS -o DIR")
        outdir = args.output or args.report_dir
        if not outdir:
            raise UsageError("bench report needs -o DIR")
        md = bench.report(args.sets[1], outdir)
        print(f"wrote {md} and the plots beside it")
        return EXIT_OK
    if args.count <= 0:
        raise UsageError(f"--count must be >= 1, got {args.count}")
    if args.jobs < 0:
        raise UsageError(f"--jobs must be >= 0, got {args.jobs}")
    if args.output and Path(args.output).suffix.lower() not in (".csv", ".parquet"):
        raise UsageError(f"-o {args.output}: results are written as .csv or .parquet")
    planners = bench.check_planners(args.planner)
    items = bench.resolve_sets(args.sets, args.count, args.seed)
    if not bench.ompl_available() and any(p in bench.OMPL_PLANNERS for p in planners):
        print("note: OMPL is not installed (pip install 'apfplan[baselines]'): rrtconnect and rrtstar are skipped", file=sys.stderr)
    from rich.console import Console
    from rich.progress import BarColumn, Progress, TextColumn, TimeRemainingColumn

    err = Console(stderr=True)
    with Progress(TextColumn("sweep"), BarColumn(), TextColumn("{task.completed}/{task.total} runs"), TimeRemainingColumn(),
                  transient=True, console=err, disable=not err.is_terminal) as bar:
        task = bar.add_task("sweep", total=None)
        rows = bench.sweep(items, planners, args.output, jobs=args.jobs, resume=args.resume, dask=args.dask,
                           progress=lambda i, n: bar.update(task, completed=i, total=n))
    bench.print_summary(bench.summarize(rows))
    if args.output:
        print(f"{len(rows)} rows in {args.output}")
    return EXIT_OK


COMMANDS = {
    "plan": _cmd_plan,
    "plot": _cmd_plot,
    "animate": _cmd_animate,
    "validate": _cmd_validate,
    "examples": _cmd_examples,
    "demo": _cmd_demo,
    "generate": _cmd_generate,
    "bench": _cmd_bench,
    "scen": _cmd_scen,
    "map": _cmd_map,
}


def _preset_names() -> list[str]:
    from .planning import presets

    return [n for n, _ in presets()]


def _refuse_inputs(target: str, sc: Any) -> None:
    """Outputs never replace what the run reads: the scenario file or its map files."""
    from .scenario import ScenarioError

    # A bundled scene's source is its name; its file is NAME.yaml in its directory.
    own = [sc.source, str(Path(sc.base_dir or ".") / f"{sc.source}.yaml")] if sc.source else []
    inputs = [p for p in (*own, *sc.input_files()) if p]
    t = Path(target).resolve()
    for p in inputs:
        if Path(p).resolve() == t:
            raise ScenarioError(f"{target}: is an input of this run (the scenario or one of its map files); choose another output")


def _escape_text(params: dict) -> str:
    """The escape chain (and guide / smoothing) of a resolved planner, in a few words."""
    kind = params["escape"]["kind"]
    text = " then ".join(kind) if isinstance(kind, list) else kind
    if "guide" in params:
        text += ", carrot on the global path"
    if params.get("smooth") is not False:
        text += ", shortcut afterwards"
    return text


def main(argv: Sequence[str] | None = None) -> int:
    """Entry point of the ``apfplan`` console script."""
    import warnings

    try:
        args = _build_parser().parse_args(argv)
        with warnings.catch_warnings():
            # Layout advice from matplotlib (e.g. for tiny --size) is not the user's problem.
            warnings.filterwarnings("ignore", category=UserWarning, module=r"matplotlib(\..*)?|apfplan\.plotting")
            return COMMANDS[args.command](args)
    except UsageError as e:
        return _fail(str(e))
    except ValueError as e:  # ScenarioError is a ValueError
        return _fail(str(e))
    except OSError as e:
        return _fail(f"{getattr(e, 'filename', '') or ''}: {e.strerror or e}".lstrip(": "))
    except KeyboardInterrupt:
        return _fail("interrupted")
    except BaseException as e:  # a Rust panic surfaces as PanicException (a BaseException)
        if isinstance(e, SystemExit):
            raise
        return _fail(f"internal error: {type(e).__name__}: {e} (please report this with the scenario file)")


def _fail(message: str) -> int:
    first = message.strip().splitlines()[0] if message.strip() else "error"
    print(f"apfplan: error: {first}", file=sys.stderr)
    return EXIT_USAGE


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
