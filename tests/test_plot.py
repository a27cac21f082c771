"""Pictures: ``apfplan plot`` / ``apfplan demo`` and the plotting API."""

from __future__ import annotations

import xml.etree.ElementTree as ET

import numpy as np
import pytest
from PIL import Image

import apfplan
from apfplan.plotting import PLANNER_COLORS, PLANNER_STYLES, plot_plans
from test_cli import assert_usage_error, run


def _has_colour(img: Image.Image, hex_colour: str, tol: int = 12) -> bool:
    rgb = np.asarray(img.convert("RGB"), dtype=int)
    target = np.array([int(hex_colour[i:i + 2], 16) for i in (1, 3, 5)])
    return bool(np.any(np.all(np.abs(rgb - target) <= tol, axis=2)))


def test_plot_png_exact_size(capsys, tmp_path):
    out = tmp_path / "out.png"
    rc, so, se = run(capsys, "plot", "paper-fig3", "--compare", "traditional,paper", "--field", "--size", "640x480",
                     "-o", out)
    assert rc == 0 and se == ""
    assert so == f"wrote {out}\n"
    assert out.stat().st_size > 1000
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    with Image.open(out) as img:
        assert img.format == "PNG"
        assert img.size == (640, 480)
        # both paths are drawn in their planner colours, and the picture is not blank
        assert _has_colour(img, PLANNER_COLORS["traditional"])
        assert _has_colour(img, PLANNER_COLORS["paper"])
        assert len(img.convert("RGB").getcolors(maxcolors=1 << 20)) > 100
    assert [p.name for p in tmp_path.iterdir()] == ["out.png"]


def test_plot_default_size_and_planner(capsys, tmp_path):
    out = tmp_path / "scene.PNG"
    rc, _, _ = run(capsys, "plot", "gnron", "-o", out)
    assert rc == 0
    with Image.open(out) as img:
        assert img.size == (1250, 800)  # the map and the legend to its right
        assert _has_colour(img, PLANNER_COLORS["paper"])  # the default planner
        assert not _has_colour(img, PLANNER_COLORS["traditional"], tol=4)


def test_plot_svg_is_xml(capsys, tmp_path):
    out = tmp_path / "out.svg"
    rc, _, _ = run(capsys, "plot", "symmetric-pair", "-p", "traditional", "-p", "paper", "--size", "500x400", "-o", out)
    assert rc == 0
    text = out.read_text(encoding="utf-8")
    assert text.startswith("<?xml")
    root = ET.fromstring(text.encode())
    assert root.tag.endswith("svg")
    # 500x400 px at 100 dpi is 5 x 4 inches = 360 x 288 pt
    assert root.get("width") == "360pt" and root.get("height") == "288pt"
    assert len(list(root.iter())) > 50


def test_plot_pdf(capsys, tmp_path):
    out = tmp_path / "out.pdf"
    assert run(capsys, "plot", "u-trap", "--compare", "traditional,paper", "-o", out)[0] == 0
    data = out.read_bytes()
    assert data.startswith(b"%PDF-") and b"%%EOF" in data[-64:]


@pytest.mark.parametrize("name", ["out.gif", "out.jpg", "out", "out.png.txt"])
def test_plot_bad_suffix(capsys, tmp_path, name):
    line = assert_usage_error(*run(capsys, "plot", "paper-fig3", "-o", tmp_path / name))
    assert name in line and ".png, .svg or .pdf" in line
    assert list(tmp_path.iterdir()) == []


def test_failed_plot_leaves_output_untouched(capsys, tmp_path, write):
    bad = write("bad.yaml", "version: 1\nworkspace: {bounds: [[0, 0], [100, 60]]}\nrobot: {start: [10, 30], goal: [190, 30]}\n")
    out = tmp_path / "keep.png"
    out.write_bytes(b"SENTINEL")
    for args in (["plot", bad, "-o", out], ["plot", "gnron", "--compare", "paper,nope", "-o", out],
                 ["plot", "gnron", "--set", "planner.step=0", "-o", out]):
        assert_usage_error(*run(capsys, *args))
        assert out.read_bytes() == b"SENTINEL"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["bad.yaml", "keep.png"]


def test_plot_plans_api(bundled):
    sc = bundled["paper-fig3"]
    results = [apfplan.plan(sc, planner="traditional"), apfplan.plan(sc, planner="paper")]
    fig = plot_plans(sc, results, size_px=(320, 240))
    try:
        w, h = fig.get_size_inches() * fig.dpi
        assert (round(w), round(h)) == (320, 240)
        (ax,) = fig.axes
        labels = ax.get_legend_handles_labels()[1]
        assert f"traditional: local_minimum ({results[0].steps} steps)" in labels
        assert f"paper: reached ({results[1].steps} steps)" in labels
        assert "virtual target" in labels and "start" in labels and "goal" in labels
        assert ax.get_title() == "paper-fig3"
        # the paths are plotted exactly
        lines = {ln.get_label(): ln for ln in ax.get_lines()}
        trad = lines[f"traditional: local_minimum ({results[0].steps} steps)"]
        assert np.array_equal(np.column_stack(trad.get_data()), results[0].path)
        # one patch per obstacle plus the workspace frame
        assert len(ax.patches) >= len(sc.obstacles) + 1
    finally:
        import matplotlib.pyplot as plt

        plt.close(fig)


def test_demo_writes_pictures_and_table(capsys, tmp_path):
    out = tmp_path / "demo"
    rc, so, se = run(capsys, "demo", "-o", out)
    assert rc == 0 and se == ""
    names = sorted(p.name for p in out.iterdir())
    assert names == sorted([f"{n}.png" for n in apfplan.bundled_names(maps=False)]
                           + ["paper-fig3-field.png", "paper-fig4-triptych.png", "paper-fig4.gif", "office-map.png", "rooms-64-map.png",
                              "u-trap-escapes.png", "lattice-escapes.png"])
    for p in out.iterdir():
        with Image.open(p) as img:
            assert img.format == ("GIF" if p.suffix == ".gif" else "PNG")
            if p.suffix == ".gif":
                assert img.n_frames > 10
    for n in apfplan.bundled_names():
        assert n in so
    assert "local_minimum" in so and "reached" in so


def test_plot_name_with_dollar_signs(capsys, tmp_path, write):
    p = write("dollars.yaml", """
        version: 1
        name: "budget $a^$ plan"
        workspace: {bounds: [[0, 0], [100, 60]]}
        robot: {start: [10, 30], goal: [90, 30]}
    """)
    out = tmp_path / "d.png"
    rc, _, err = run(capsys, "plot", p, "-o", out)
    assert rc == 0, err
    with Image.open(out) as img:
        assert img.size == (1250, 800)


# --------------------------------------------------------------------------------------------
# what the pictures say: styles, legend, field, marks, moving obstacles
# --------------------------------------------------------------------------------------------
def _close(fig):
    import matplotlib.pyplot as plt

    plt.close(fig)


def _path_lines(ax):
    return {ln.get_label().split(":")[0]: ln for ln in ax.get_lines() if " steps)" in ln.get_label()}


def test_every_preset_its_own_colour_and_style():
    from matplotlib.colors import to_hex

    pairs = {(PLANNER_COLORS[n], PLANNER_STYLES[n]) for n in apfplan.catalogue.PRESETS}
    assert len(pairs) == len(apfplan.catalogue.PRESETS)
    assert len(set(PLANNER_COLORS.values())) == len(PLANNER_COLORS)
    sc = apfplan.load("paper-fig3")
    names = ["traditional", "paper", *[n for n in apfplan.catalogue.PRESETS if PLANNER_STYLES[n] != "-"][:2]]
    results = [apfplan.plan(sc, planner=n) for n in names]
    fig = plot_plans(sc, results, size_px=(600, 400))
    try:
        lines = _path_lines(fig.axes[0])
        assert set(lines) == set(names)
        for n in names:
            assert to_hex(lines[n].get_color()) == PLANNER_COLORS[n]
            assert lines[n].get_linestyle() == PLANNER_STYLES[n]
        assert {lines[n].get_linestyle() for n in names} == {"-", *(PLANNER_STYLES[n] for n in names[2:])}
    finally:
        _close(fig)


def test_legend_is_outside_the_map(bundled):
    sc = bundled["u-trap"]
    fig = plot_plans(sc, [apfplan.plan(sc, planner=p) for p in ("traditional", "paper", "paper+boundary")])
    try:
        fig.canvas.draw()
        ax = fig.axes[0]
        legend = ax.get_legend()
        box, leg = ax.get_window_extent(), legend.get_window_extent()
        assert leg.x0 >= box.x1  # right of the map, covering none of it
        assert leg.x1 <= fig.bbox.x1 + 1  # and inside the picture
        assert box.width > 0.6 * fig.bbox.width  # the map keeps most of the width
    finally:
        _close(fig)


def test_field_has_colourbar_naming_the_planner(capsys, tmp_path):
    sc = apfplan.load("paper-fig3")
    fig = plot_plans(sc, [apfplan.plan(sc, planner="traditional"), apfplan.plan(sc, planner="paper")], show_field=True,
                     field_planner="paper")
    try:
        ax, cax = fig.axes
        assert "potential of paper" in cax.get_xlabel()
        assert "field: paper" in ax.get_title()
        assert len(ax.collections) > 0
    finally:
        _close(fig)
    # the command line: the field of the first planner, and a colourbar's gradient in the image
    out = tmp_path / "f.png"
    assert run(capsys, "plot", "paper-fig3", "--compare", "traditional,paper", "--field", "-o", out)[0] == 0
    from matplotlib import colormaps

    with Image.open(out) as img:
        rgb = np.asarray(img.convert("RGB"), dtype=int)
    bottom, top = rgb[int(0.85 * rgb.shape[0]):], rgb[: int(0.85 * rgb.shape[0])]
    # the colourbar lies under the map: both ends of viridis, at the field's alpha over white
    for x in (0.0, 1.0):
        c = 0.45 * np.array(colormaps["viridis"](x)[:3]) * 255 + 0.55 * 255
        assert np.any(np.all(np.abs(bottom - c) <= 16, axis=2)), x
    assert not np.any(np.all(np.abs(bottom - np.array([0x1f, 0x77, 0xb4])) <= 4, axis=2))  # no path down there
    assert np.any(np.all(np.abs(top - np.array([0x1f, 0x77, 0xb4])) <= 4, axis=2))


def test_stall_escape_and_collision_marks_in_legend(bundled):
    sc = bundled["paper-fig3"]
    trad, paper = apfplan.plan(sc, planner="traditional"), apfplan.plan(sc, planner="paper")
    assert trad.status == "local_minimum" and paper.escapes
    fig = plot_plans(sc, [trad, paper])
    try:
        ax = fig.axes[0]
        labels = ax.get_legend_handles_labels()[1]
        assert labels.count("stall point") == 1 and labels.count("virtual target") == 1
        stall = [ln for ln in ax.get_lines() if ln.get_label() == "stall point"][0]
        # the first stall drawn is the end of the traditional path
        assert np.allclose(np.column_stack(stall.get_data())[0], trad.path[-1])
        legend_texts = [t.get_text() for t in ax.get_legend().get_texts()]
        assert "stall point" in legend_texts
    finally:
        _close(fig)


def test_collision_with_the_workspace_is_named():
    # a generated scene without walls where the traditional field pushes the robot out
    from apfplan.bench import generate
    from apfplan.plotting import collision_text

    sc = list(generate("lattice", 19, 1))[18]
    hit = apfplan.plan(sc, planner="traditional")
    assert hit.status == "collision" and hit.collision.obstacle == "workspace"
    (x0, y0), (x1, y1) = sc.bounds
    assert collision_text(hit, sc) == f"the workspace bounds [{x0:g}, {y0:g}] to [{x1:g}, {y1:g}]"
    fig = plot_plans(sc, [hit])
    try:
        ax = fig.axes[0]
        (mark,) = [ln for ln in ax.get_lines() if ln.get_label().startswith("collision of traditional with the workspace bounds [")]
        assert np.allclose(np.column_stack(mark.get_data())[0], hit.collision.point)
        assert mark.get_marker() == "X"
    finally:
        _close(fig)


def test_static_plot_draws_moving_tracks_and_end_pose(bundled):
    from apfplan.plotting import plan_end_time, reference_track

    sc = bundled["paper-fig4"]
    r = apfplan.plan(sc, planner="paper")
    end = plan_end_time([r])
    fig = plot_plans(sc, [r])
    try:
        ax = fig.axes[0]
        (track,) = [ln for ln in ax.get_lines() if ln.get_label() == "moving obstacle track"]
        assert track.get_linestyle() == ":"
        xy = np.column_stack(track.get_data())
        want = reference_track(sc, sc.moving[0], np.array([0.0, end]))
        assert np.allclose(xy[0], want[0]) and np.allclose(xy[-1], want[1])
        ends = [p for p in ax.patches if str(p.get_label()).startswith("moving obstacle at t = ")]
        assert len(ends) == 1 and not ends[0].get_fill()
        g = sc.obstacles_at(end)[sc.moving[0]]
        centre = g[1] if g[0] == "circle" else np.mean(np.asarray(g[1]), axis=0)
        assert g[0] == "circle" and np.allclose(ends[0].get_center(), centre)  # the pose at the end of the plan
        assert not np.allclose(centre, sc.obstacles_at(0.0)[sc.moving[0]][1])
        speed = float(sc.planner_params("paper")["step"]) / sc.time_step
        assert f"robot speed {speed:.3g} units/s" in ax.get_title()
    finally:
        _close(fig)


def test_static_scene_title_has_no_speed(bundled):
    sc = bundled["gnron"]
    fig = plot_plans(sc, [apfplan.plan(sc)])
    try:
        assert fig.axes[0].get_title() == "gnron"
        assert not any("moving" in lab for lab in fig.axes[0].get_legend_handles_labels()[1])
    finally:
        _close(fig)


def test_plot_plans_into_your_own_axes(bundled):
    import matplotlib.pyplot as plt

    sc = bundled["paper-fig3"]
    fig, (a, b) = plt.subplots(1, 2, figsize=(8, 3))
    try:
        got = plot_plans(sc, [apfplan.plan(sc, planner="paper")], ax=b)
        assert got is fig and len(fig.axes) == 2
        assert a.get_lines() == [] and "paper" in _path_lines(b)
        assert b.get_title() == "paper-fig3"
    finally:
        plt.close(fig)


def test_animation_paths_use_preset_styles(monkeypatch, tmp_path, bundled):
    import matplotlib.pyplot as plt
    from matplotlib.colors import to_hex

    from apfplan.animation import animate

    sc = bundled["paper-fig4"]
    dashed = next(n for n in apfplan.catalogue.PRESETS if PLANNER_STYLES[n] == "--")
    results = [apfplan.plan(sc, planner=n) for n in ("paper", dashed)]
    figs = []
    real_close = plt.close
    monkeypatch.setattr(plt, "close", lambda fig=None: figs.append(fig))
    try:
        animate(sc, results, str(tmp_path / "a.gif"), fps=2, max_seconds=1.0, size_px=(400, 320))
        (fig,) = figs
        lines = {ln.get_label().split(":")[0]: ln for ln in fig.axes[0].get_lines() if ": " in str(ln.get_label())}
        for n in ("paper", dashed):
            assert lines[n].get_linestyle() == PLANNER_STYLES[n]
            assert to_hex(lines[n].get_color()) == PLANNER_COLORS[n]
        step = float(sc.planner_params("paper")["step"])
        assert fig.axes[0].get_title() == f"paper-fig4\nrobot speed {step / sc.time_step:.3g} units/s (step {step:.3g} / time_step {sc.time_step:g} s)"
    finally:
        for f in figs:
            real_close(f)


def test_readme_own_figures_example_runs(tmp_path, monkeypatch):
    from pathlib import Path

    import matplotlib.pyplot as plt

    text = (Path(__file__).parents[1] / "README.md").read_text(encoding="utf-8")
    section = text[text.index("### Your own figures"):]
    code = section[section.index("```python\n") + 10:]
    code = code[:code.index("```")]
    monkeypatch.chdir(tmp_path)
    ns: dict = {}
    exec(compile(code, "README.md", "exec"), ns)
    try:
        fig = ns["fig"]
        left, right, cbar = fig.axes
        assert "potential of paper" in cbar.get_xlabel()
        assert right.get_title() == "the paper's field" and left.get_legend() is not None
        with Image.open(tmp_path / "two-panels.png") as img:
            assert _has_colour(img, PLANNER_COLORS["traditional"]) and _has_colour(img, PLANNER_COLORS["paper"])
    finally:
        plt.close("all")


def test_snapshots_legend_under_the_panels_and_speed_in_title(bundled):
    from apfplan.plotting import plot_snapshots

    sc = bundled["paper-fig4"]
    results = [apfplan.plan(sc, planner=p) for p in ("traditional", "paper")]
    fig = plot_snapshots(sc, results, [0.0, 10.0, 20.0])
    try:
        fig.canvas.draw()
        (legend,) = fig.legends
        assert [t.get_text() for t in legend.get_texts()][-2:] == ["traditional: reached", "paper: reached"]
        assert legend.get_window_extent().y1 <= min(ax.get_window_extent().y0 for ax in fig.axes)
        assert all(ax.get_legend() is None for ax in fig.axes)
        step = float(sc.planner_params("paper")["step"])
        assert fig.get_suptitle() == f"paper-fig4: robot speed {step / sc.time_step:.3g} units/s (step {step:.3g} / time_step {sc.time_step:g} s)"
    finally:
        _close(fig)


def test_the_plan_command_names_the_bounds_and_the_robot_when_it_collides_with_them(tmp_path, capsys):
    from apfplan.bench import generate
    from apfplan.cli import main

    sc = list(generate("lattice", 19, 1))[18]
    f = tmp_path / "lattice-18.yaml"
    f.write_text(sc.to_yaml())
    assert main(["plan", str(f), "--planner", "traditional"]) == 1
    hit = apfplan.plan(sc, planner="traditional").collision
    (x0, y0), (x1, y1) = sc.bounds
    line = [ln.strip() for ln in capsys.readouterr().out.splitlines() if "collided" in ln]
    assert line == [f"collided with the workspace bounds [{x0:g}, {y0:g}] to [{x1:g}, {y1:g}] at step {hit.step} "
                    f"(t = {hit.time:.3f} s), robot at ({hit.point[0]:.3f}, {hit.point[1]:.3f})"]


def _heading_quivers(ax) -> list:
    return [c for c in ax.collections if c.get_gid() == "heading"]


def test_heading_arrows_only_for_a_non_holonomic_robot() -> None:
    import matplotlib.pyplot as plt

    from apfplan.plotting import HEADING_ARROWS, heading_length
    from apfplan.simulation import simulate

    sc = apfplan.load("paper-fig3")
    dd = sc.with_settings(["robot.kinematics=diff-drive"])
    holo, uni = apfplan.plan(sc), apfplan.plan(dd)
    assert holo.headings is None and uni.headings is not None and len(uni.headings) == len(uni.path)
    for run_ in (uni, simulate(dd)):
        fig = plot_plans(dd, [run_])
        try:
            ax = fig.axes[0]
            (q,) = _heading_quivers(ax)
            n = len(run_.path)
            idx = sorted(set(range(0, n, max(1, n // HEADING_ARROWS))) | {n - 1})
            assert np.array_equal(q.get_offsets(), run_.path[idx])
            h = np.asarray(run_.headings)[idx]
            u, v = np.asarray(q.U), np.asarray(q.V)
            assert np.allclose(np.hypot(u, v), heading_length(ax))
            assert np.allclose(np.cos(h), u / np.hypot(u, v)) and np.allclose(np.sin(h), v / np.hypot(u, v))
            assert "heading" in ax.get_legend_handles_labels()[1]
        finally:
            plt.close(fig)
    for run_ in (holo, simulate(sc)):
        fig = plot_plans(sc, [run_])
        try:
            assert _heading_quivers(fig.axes[0]) == [] and "heading" not in fig.axes[0].get_legend_handles_labels()[1]
        finally:
            plt.close(fig)


def test_snapshots_draw_the_heading_of_a_non_holonomic_robot_only() -> None:
    import matplotlib.pyplot as plt

    from apfplan.plotting import heading_length, plot_snapshots

    sc = apfplan.load("paper-fig3")
    dd = sc.with_settings(["robot.kinematics=diff-drive"])
    for scene in (dd, sc):
        r = apfplan.plan(scene)
        times = [0.0, 0.5 * r.steps * r.time_step]
        fig = plot_snapshots(scene, [r], times)
        try:
            for ax, t in zip(fig.axes, times):
                heads = [ln for ln in ax.get_lines() if ln.get_gid() == "heading"]
                if r.headings is None:
                    assert heads == []
                    continue
                (head,) = heads
                k = min(len(r.path) - 1, int(round(t / r.time_step)))
                xs, ys = head.get_data()
                length = max(2 * scene.robot_radius, heading_length(ax))
                assert (xs[0], ys[0]) == tuple(r.path[k])
                assert xs[1] == pytest.approx(xs[0] + length * np.cos(r.headings[k]))
                assert ys[1] == pytest.approx(ys[0] + length * np.sin(r.headings[k]))
        finally:
            plt.close(fig)
