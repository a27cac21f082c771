"""``apfplan demo``: traditional vs paper on the bundled scenes, pictures and a table."""

from __future__ import annotations

import argparse
from pathlib import Path

from ._common import EXIT_OK, clearance_text, planners, safe

#: The problem of the bundled rooms-64.map.scen that `apfplan demo` draws.
DEMO_SCEN_LINE = 8


def add_parser(sub: argparse._SubParsersAction) -> None:
    q = sub.add_parser("demo", help="traditional vs paper on the bundled scenes: pictures and a table")
    q.add_argument("-o", "--output", default="out", help="output directory (default out/)")
    q.add_argument("--planners", type=planners, default=["traditional", "paper"], metavar="P1,P2")
    q.set_defaults(run=run)


#: The planners of the demo's escape pictures.
ESCAPE_DEMO = ("paper", "paper+boundary", "improved+random-walk", "guided")


def run(args: argparse.Namespace) -> int:
    from rich.console import Console
    from rich.table import Table

    from ..planning import plan
    from ..plotting import plot_plans, save
    from ..scenario import bundled_names, load

    out = Path(args.output)
    out.mkdir(parents=True, exist_ok=True)
    t = Table(title=f"{' vs '.join(args.planners)} on the bundled scenarios")
    for col in ("scenario", "planner", "status", "steps", "path length", "min clearance", "escapes", "compute time"):
        t.add_column(col, justify="right" if col not in ("scenario", "planner", "status") else "left")
    for name in bundled_names(maps=False):
        sc = load(name)
        results = [plan(sc, planner=p) for p in args.planners]
        for r in results:
            colour = "green" if r.reached else "red"
            t.add_row(name, r.planner, f"[{colour}]{r.status}[/{colour}]", str(r.steps), f"{r.path_length:.1f}",
                      clearance_text(r.min_clearance), str(len(r.escapes)), f"{r.compute_time_s * 1e3:.3f} ms")
        save(plot_plans(sc, results, size_px=(1150, 740)), str(out / f"{name}.png"))
    sc = load("paper-fig3")
    save(plot_plans(sc, [plan(sc, planner="traditional"), plan(sc, planner="paper")], show_field=True, field_planner="paper",
                    title="paper-fig3: traditional vs paper, with the paper's field"), str(out / "paper-fig3-field.png"))
    # The paper's Fig. 4: moving obstacles, as a triptych and an animation.
    from ..animation import WriterUnavailable, animate
    from ..plotting import plot_snapshots

    fig4 = load("paper-fig4")
    fig4_results = [plan(fig4, planner=p) for p in args.planners]
    end = max(r.steps for r in fig4_results) * fig4.time_step
    save(plot_snapshots(fig4, fig4_results, [0.0, round(end * 0.45, 1), round(end, 1)]), str(out / "paper-fig4-triptych.png"))
    try:
        animate(fig4, fig4_results, str(out / "paper-fig4.gif"))
    except WriterUnavailable as e:
        print(f"paper-fig4 animation skipped: {e}")
    # Maps: the bundled ROS map scenario, and a MovingAI map with a problem of its .scen file.
    from ..maps import read_scen, scen_scenarios
    from ..scenario import bundled_map_dir

    office = load("office-map")
    office_results = [plan(office, planner=p) for p in args.planners]
    save(plot_plans(office, office_results, size_px=(1150, 700), title="office-map: a ROS map_server map"), str(out / "office-map.png"))
    scen = bundled_map_dir() / "rooms-64.map.scen"
    problem = [p for p in read_scen(scen) if p.line == DEMO_SCEN_LINE]
    rooms = scen_scenarios(scen, problem)[0]
    save(plot_plans(rooms, [plan(rooms, planner=p) for p in args.planners], size_px=(1070, 820),
                    title=f"rooms-64.map (MovingAI), .scen line {DEMO_SCEN_LINE}"), str(out / "rooms-64-map.png"))
    # Escapes beyond the paper: a U-trap and a cluttered lattice, with the escape steps drawn.
    from ..bench import generate

    utrap = load("u-trap")
    save(plot_plans(utrap, [plan(utrap, planner=p) for p in ESCAPE_DEMO], size_px=(1150, 740),
                    title="u-trap: the paper's method stalls; boundary following and the guided planner get out"),
         str(out / "u-trap-escapes.png"))
    lattice = generate("lattice", 1, 1)[0]
    save(plot_plans(lattice, [plan(lattice, planner=p) for p in ("paper", "paper+boundary", "paper+boundary+smooth")], size_px=(1250, 720),
                    title="lattice: paper vs paper+boundary (and smoothed)"), str(out / "lattice-escapes.png"))
    Console(width=140).print(t)
    print(f"pictures written to {safe(out)}/ (paper-fig4.gif is the animation of the moving-obstacle scene; "
          "office-map.png and rooms-64-map.png are plans on maps; u-trap-escapes.png and lattice-escapes.png show the escapes)")
    return EXIT_OK
