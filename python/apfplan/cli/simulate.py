"""``apfplan simulate``: the online controller closed-loop on a scenario (sensing, control
rate, kinematics, seeded actuation noise); writes the trajectory (CSV/JSON), a plot and an
animation (drawn as ``apfplan plot`` and ``apfplan animate`` draw a plan), and reports the
crowd metrics among moving obstacles."""

from __future__ import annotations

import argparse
import json
import math
from collections.abc import Iterable
from pathlib import Path
from typing import Any

from ..planning import DEFAULT_PERSONAL_SPACE
from ._common import (
    EXIT_NOT_REACHED,
    EXIT_OK,
    UsageError,
    bounded_float,
    bounded_int,
    check_image_suffix,
    clearance_text,
    distinct_outputs,
    load_scenario,
    preset_names,
    refuse_inputs,
    safe,
    scenario_args,
    scenario_inputs,
    seed,
    write_json_or_csv,
)


def add_parser(sub: argparse._SubParsersAction) -> None:
    q = sub.add_parser("simulate", help="run the online controller closed-loop on a scenario")
    scenario_args(q)
    q.add_argument("--planner", "-p", help="preset: " + ", ".join(preset_names()))
    q.add_argument("--kinematics", choices=("holonomic", "diff-drive"), help="the robot's kinematics (default: the scenario's)")
    q.add_argument("--sense", choices=("shapes", "scan"), default="shapes",
                   help="what the robot senses each cycle: the obstacles' shapes with velocities, or a 2-D laser scan")
    q.add_argument("--rate", type=bounded_float("--rate", 0, 1e6, open_lo=True), metavar="HZ", help="control rate (default: one cycle per time_step)")
    q.add_argument("--noise", type=bounded_float("--noise", 0, 10), default=0.0, metavar="SIGMA", help="relative actuation noise (default 0)")
    q.add_argument("--seed", type=seed, default=0, help="seed of the noise")
    q.add_argument("--beams", type=bounded_int("--beams", 3, 100_000), default=360, help="beams of the scan (default 360)")
    q.add_argument("--range-max", type=bounded_float("--range-max", 0, 1e12, open_lo=True), metavar="R", help="scan range (default: a quarter of the diagonal)")
    q.add_argument("--json", action="store_true", help="print one JSON summary")
    q.add_argument("-o", "--output", help="write the trajectory to a .csv or .json file")
    q.add_argument("--plot", metavar="FILE", help="draw the run to a .png, .svg or .pdf")
    q.add_argument("--animation", metavar="FILE", help="animate the run to a .gif or .mp4 (20 fps, at most 10 s)")
    q.add_argument("--personal-space", type=bounded_float("--personal-space", 0, 1e6), default=DEFAULT_PERSONAL_SPACE, metavar="R",
                   help=f"personal-space radius of the crowd metrics (default {DEFAULT_PERSONAL_SPACE:g})")
    q.set_defaults(run=run)


def write_trajectory(path: str, traj: object) -> None:
    from ..simulation import Trajectory

    assert isinstance(traj, Trajectory)
    header = ["step", "t", "x", "y", "heading", "speed", "yaw_rate", "status", "clearance"]

    def rows() -> Iterable[list[Any]]:
        for i in range(len(traj.t)):
            c = traj.clearance[i]
            yield [i, repr(traj.t[i]), repr(traj.x[i]), repr(traj.y[i]), repr(traj.heading[i]), repr(traj.speed[i]),
                   repr(traj.yaw_rate[i]), traj.control[i], repr(c) if math.isfinite(c) else ""]

    write_json_or_csv(path, "the trajectory", traj.to_dict, header, rows)


def run(args: argparse.Namespace) -> int:
    from ..simulation import simulate

    distinct_outputs([("-o", args.output), ("--plot", args.plot), ("--animation", args.animation)])
    if args.plot:
        check_image_suffix(args.plot)
    if args.animation and Path(args.animation).suffix.lower() not in (".gif", ".mp4"):
        raise UsageError(f"--animation {args.animation}: animations can be written as .gif or .mp4")
    sc = load_scenario(args)
    for target in (args.output, args.plot, args.animation):
        if target:
            refuse_inputs(target, scenario_inputs(sc))
    if args.output and Path(args.output).suffix.lower() not in (".json", ".csv"):
        raise UsageError(f"-o {args.output}: the trajectory can be written as .json or .csv")
    try:
        traj = simulate(sc, planner=args.planner, kinematics=args.kinematics, sense=args.sense, rate=args.rate, noise=args.noise,
                        seed=args.seed, beams=args.beams, range_max=args.range_max, personal_space=args.personal_space)
    except ValueError as e:
        raise UsageError(str(e)) from None
    if args.output:
        write_trajectory(args.output, traj)
    if args.plot:
        from ..plotting import plot_plans, save

        save(plot_plans(sc, [traj], title=f"apfplan simulate: {sc.name} ({traj.kinematics}, sensing {traj.sense})"), args.plot)
    frames = 0
    if args.animation:
        from ..animation import WriterUnavailable, animate
        from .animate import check_duration

        check_duration(sc, [traj])
        try:
            frames = animate(sc, [traj], args.animation)
        except WriterUnavailable as e:
            raise UsageError(str(e)) from None
    if args.json:
        d = traj.to_dict()
        d.pop("trajectory")
        print(json.dumps(d, allow_nan=False))
    else:
        print(f"{safe(sc.name)}: {traj.status} after {len(traj.t) - 1} cycles ({traj.t[-1] if traj.t else 0.0:.3f} s), "
              f"{traj.kinematics}, sensing {traj.sense}, path length {traj.path_length:.2f}, min clearance {clearance_text(traj.min_clearance, 3)}")
        m = traj.crowd
        if m is not None:
            sep = "none present" if m.min_separation is None else f"{m.min_separation:.3f}"
            print(f"  crowd of {m.agents}: min separation {sep}, inside {m.personal_space:g} personal space "
                  f"{m.intrusion_time:.3f} s ({100 * m.intrusion_fraction:.1f} % of cycles)")
    for target, what in ((args.output, "the trajectory"), (args.plot, "the plot"), (args.animation, f"{frames} frames")):
        if target and not args.json:
            print(f"wrote {safe(target)} ({what})")
    return EXIT_OK if traj.reached else EXIT_NOT_REACHED
