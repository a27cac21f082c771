"""Animations (``apfplan animate``, ``apfplan.animation``) and time snapshots
(``apfplan plot --at``, ``plot_snapshots``) of plans among moving obstacles.

Frame counts are checked against the documented rule, recomputed here from the plans:
``ceil(min(end, duration) * fps) + 1`` frames, ``end`` the last time of the longest run.
Sizes are small and frame rates low to keep the file fast.
"""

from __future__ import annotations

import importlib.util
import math
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

import apfplan
from apfplan import animation
from apfplan.animation import animate, frame_times
from conftest import assert_usage_error as usage_error
from conftest import run

HAVE_FFMPEG = importlib.util.find_spec("imageio_ffmpeg") is not None






def expected_frames(results, fps: int, duration: float) -> int:
    end = max((len(r.path) - 1) * r.time_step for r in results)
    return int(math.ceil(min(end, duration) * fps)) + 1


def gif_frames(path: Path) -> list[np.ndarray]:
    with Image.open(path) as im:
        out = []
        for i in range(im.n_frames):
            im.seek(i)
            out.append(np.asarray(im.convert("RGB")))
        return out


def listing(d: Path) -> set[str]:
    return {p.name for p in d.iterdir()}


@pytest.fixture(scope="module")
def fig4():
    sc = apfplan.load("paper-fig4")
    return sc, {p: apfplan.plan(sc, planner=p) for p in ("paper", "traditional")}


# --------------------------------------------------------------------------------------------
# frame_times
# --------------------------------------------------------------------------------------------
def test_frame_times_rule(fig4):
    sc, res = fig4
    r = res["paper"]
    end = r.steps * sc.time_step
    assert end > 2  # a long run: subsampled
    ft = frame_times([r], 10, 2.0)
    assert len(ft) == expected_frames([r], 10, 2.0) == 21
    assert ft[0] == 0.0 and ft[-1] == pytest.approx(end, rel=1e-12)
    np.testing.assert_allclose(np.diff(ft), end / 20, rtol=1e-9)
    assert len(frame_times([r], 5, 1.0)) == 6
    # shorter than the duration: real time, one frame per 1/fps plus the end
    long = max(res.values(), key=lambda x: x.steps)
    n = expected_frames(list(res.values()), 2, 600.0)
    assert n == int(math.ceil(long.steps * sc.time_step * 2)) + 1
    assert len(frame_times(list(res.values()), 2, 600.0)) == n


# --------------------------------------------------------------------------------------------
# apfplan animate
# --------------------------------------------------------------------------------------------
def test_animate_gif_frames_and_size(capsys, tmp_path, fig4):
    sc, res = fig4
    out = tmp_path / "out.gif"
    rc, so, se = run(capsys, "animate", "paper-fig4", "--fps", "10", "--duration", "2", "--size", "320x240", "-o", out)
    assert rc == 0, se
    n = expected_frames([res["paper"]], 10, 2.0)
    assert n == len(frame_times([res["paper"]], 10, 2.0)) == 21
    assert f"({n} frames at 10 fps)" in so
    with Image.open(out) as im:
        assert im.format == "GIF"
        assert im.n_frames == n
        assert im.size == (320, 240)
        assert im.info.get("duration") == 100
    frames = gif_frames(out)
    assert not np.array_equal(frames[0], frames[-1])  # things move
    assert listing(tmp_path) == {"out.gif"}  # no temporary file left behind


def test_animate_compare(capsys, tmp_path, fig4):
    _, res = fig4
    out = tmp_path / "cmp.gif"
    rc, so, se = run(capsys, "animate", "paper-fig4", "--compare", "traditional,paper", "--fps", "4", "--duration", "1.5",
                     "--size", "240x192", "-o", out)
    assert rc == 0, se
    n = expected_frames([res["traditional"], res["paper"]], 4, 1.5)
    assert n == 7
    with Image.open(out) as im:
        assert im.n_frames == n and im.size == (240, 192)


def test_animate_subsamples_long_run(capsys, tmp_path, fig4):
    _, res = fig4
    assert res["paper"].steps * res["paper"].time_step > 1.0
    out = tmp_path / "sub.gif"
    rc, so, se = run(capsys, "animate", "paper-fig4", "--duration", "1", "--fps", "5", "--size", "160x128", "-o", out)
    assert rc == 0, se
    with Image.open(out) as im:
        assert im.n_frames == 6
        assert im.info.get("duration") == 200


def test_animate_short_run_is_real_time(capsys, tmp_path):
    sc = apfplan.load("crossing")
    r = apfplan.plan(sc)
    end = r.steps * sc.time_step
    assert end < 20
    n = expected_frames([r], 2, 20.0)
    assert n == int(math.ceil(end * 2)) + 1
    out = tmp_path / "short.gif"
    rc, so, se = run(capsys, "animate", "crossing", "--duration", "20", "--fps", "2", "--size", "160x128", "-o", out)
    assert rc == 0, se
    with Image.open(out) as im:
        assert im.n_frames == n


def test_animate_field(capsys, tmp_path):
    plain, field = tmp_path / "plain.gif", tmp_path / "field.gif"
    args = ("animate", "paper-fig4", "--fps", "2", "--duration", "1", "--size", "200x160")
    assert run(capsys, *args, "-o", plain)[0] == 0
    rc, so, se = run(capsys, *args, "--field", "-o", field)
    assert rc == 0, se
    with Image.open(field) as im:
        assert im.n_frames == 3 and im.size == (200, 160)
    assert not np.array_equal(gif_frames(plain)[0], gif_frames(field)[0])  # the field is drawn


@pytest.mark.skipif(not HAVE_FFMPEG, reason="imageio_ffmpeg is not installed")
@pytest.mark.parametrize("size", ["320x240", "321x241"])
def test_animate_mp4(capsys, tmp_path, fig4, size):
    import imageio_ffmpeg

    _, res = fig4
    out = tmp_path / "out.mp4"
    rc, so, se = run(capsys, "animate", "paper-fig4", "--fps", "10", "--duration", "1", "--size", size, "-o", out)
    assert rc == 0, se
    data = out.read_bytes()
    assert len(data) > 0
    assert data[4:8] == b"ftyp"
    nframes, _ = imageio_ffmpeg.count_frames_and_secs(str(out))
    assert nframes == expected_frames([res["paper"]], 10, 1.0) == 11
    assert listing(tmp_path) == {"out.mp4"}


@pytest.mark.parametrize("name", ["out.avi", "out.png", "out"])
def test_animate_bad_suffix(capsys, tmp_path, name):
    line = usage_error(*run(capsys, "animate", "paper-fig4", "--fps", "2", "--duration", "1", "-o", tmp_path / name))
    assert ".gif" in line and ".mp4" in line
    assert listing(tmp_path) == set()


@pytest.mark.parametrize(
    "extra",
    [
        ("--planner", "no-such-planner"),
        ("--compare", "paper,bogus"),
        ("--fps", "0"),
        ("--duration", "-1"),
        ("--size", "10x10"),
    ],
)
def test_failed_animate_leaves_existing_file_untouched(capsys, tmp_path, extra):
    out = tmp_path / "keep.gif"
    out.write_bytes(b"original bytes")
    before = out.stat()
    usage_error(*run(capsys, "animate", "paper-fig4", "--fps", "2", "--duration", "1", "--size", "160x128", *extra, "-o", out))
    assert out.read_bytes() == b"original bytes"
    assert out.stat().st_mtime_ns == before.st_mtime_ns
    assert listing(tmp_path) == {"keep.gif"}


def test_animate_failing_mid_render_leaves_existing_file_untouched(capsys, tmp_path, monkeypatch):
    out = tmp_path / "keep.gif"
    out.write_bytes(b"original bytes")
    calls = []

    def broken(self, rgb):
        calls.append(1)
        if len(calls) == 2:
            raise OSError(28, "No space left on device")

    monkeypatch.setattr(animation._GifSink, "add", broken)
    rc, so, se = run(capsys, "animate", "paper-fig4", "--fps", "2", "--duration", "1", "--size", "160x128", "-o", out)
    assert rc == 2
    assert so.strip() == ""  # (an empty line is left there: see the xfail below)
    lines = se.splitlines()
    assert len(lines) == 1 and "Traceback" not in se
    assert lines[0] == f"apfplan: error: {out}: No space left on device"
    assert len(calls) == 2  # it did fail mid-render
    assert out.read_bytes() == b"original bytes"
    assert listing(tmp_path) == {"keep.gif"}


STRAY_LINE = ("BUG: the transient rich progress bar of `apfplan animate` writes an empty line to stdout when stdout "
              "is not a terminal (pipes, captured output), so stdout is '\\nwrote ...' on success and '\\n' on a "
              "failure during rendering, which breaks the 'nothing on stdout but the result' convention")


def test_animate_stdout_is_exactly_the_wrote_line(capsys, tmp_path):
    out = tmp_path / "o.gif"
    rc, so, se = run(capsys, "animate", "paper-fig4", "--fps", "2", "--duration", "1", "--size", "160x128", "-o", out)
    assert rc == 0, se
    assert so == f"wrote {out} (3 frames at 2 fps)\n"


def test_animate_failing_mid_render_prints_nothing_on_stdout(capsys, tmp_path, monkeypatch):
    def broken(self, rgb):
        raise OSError(28, "No space left on device")

    monkeypatch.setattr(animation._GifSink, "add", broken)
    usage_error(*run(capsys, "animate", "paper-fig4", "--fps", "2", "--duration", "1", "--size", "160x128",
                     "-o", tmp_path / "o.gif"))


def test_animate_api_progress_and_count(tmp_path, fig4):
    sc, res = fig4
    seen = []
    out = tmp_path / "api.gif"
    n = animate(sc, [res["paper"]], str(out), fps=3, max_seconds=1.0, size_px=(160, 128),
                progress=lambda i, total: seen.append((i, total)))
    assert n == expected_frames([res["paper"]], 3, 1.0) == 4
    assert seen == [(i, n) for i in range(n)]
    with Image.open(out) as im:
        assert im.n_frames == n and im.size == (160, 128)


def test_animate_api_bad_suffix_raises(tmp_path, fig4):
    sc, res = fig4
    with pytest.raises(animation.WriterUnavailable):
        animate(sc, [res["paper"]], str(tmp_path / "x.avi"), fps=2, max_seconds=1.0, size_px=(160, 128))
    assert listing(tmp_path) == set()


# --------------------------------------------------------------------------------------------
# apfplan plot --at and plot_snapshots
# --------------------------------------------------------------------------------------------
def test_plot_at_writes_sized_png(capsys, tmp_path):
    out = tmp_path / "trip.png"
    rc, so, se = run(capsys, "plot", "paper-fig4", "--at", "0,10,20", "--size", "900x300", "-o", out)
    assert rc == 0, se
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    with Image.open(out) as im:
        assert im.format == "PNG" and im.size == (900, 300)


@pytest.mark.parametrize("value", ["-5", "0,-1", "a,b", "1,x", "nan", "inf", ",", ""])
def test_plot_at_bad_values(capsys, tmp_path, value):
    out = tmp_path / "trip.png"
    line = usage_error(*run(capsys, "plot", "paper-fig4", f"--at={value}", "-o", out))
    assert "--at" in line
    assert not out.exists()


def test_plot_snapshots_pose_obstacles_at_each_time(fig4):
    import matplotlib.pyplot as plt
    from matplotlib.patches import Circle as CirclePatch
    from matplotlib.patches import Polygon as PolygonPatch

    from apfplan.plotting import plot_snapshots

    sc, res = fig4
    times = [0.0, 5.0, 12.5]
    fig = plot_snapshots(sc, [res["paper"]], times, size_px=(600, 200))
    try:
        axes = fig.axes
        assert len(axes) == 3
        w, h = fig.get_size_inches() * fig.dpi
        assert (round(w), round(h)) == (600, 200)
        for ax, t in zip(axes, times):
            assert f"t = {t:g} s" in ax.get_title()
            g_circle, g_rect = sc.obstacles_at(t)[4], sc.obstacles_at(t)[5]
            circles = [p for p in ax.patches if isinstance(p, CirclePatch) and p.get_radius() == g_circle[2]]
            assert len(circles) == 1
            np.testing.assert_allclose(circles[0].center, g_circle[1], atol=1e-9)
            polys = [np.asarray(p.get_xy())[:4] for p in ax.patches if isinstance(p, PolygonPatch)]
            assert any(np.allclose(v, np.asarray(g_rect[1]), atol=1e-9) for v in polys)
            # the robot's path is drawn up to that time
            k = min(res["paper"].steps, int(round(t / sc.time_step)))
            ends = [ln.get_xydata()[-1] for ln in ax.get_lines() if len(ln.get_xydata()) == k + 1]
            assert any(np.allclose(e, res["paper"].path[k]) for e in ends)
    finally:
        plt.close(fig)


def test_the_clock_moves_to_the_corner_that_covers_nothing():
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.patches import Rectangle

    from apfplan.animation import place_in_free_corner

    fig, ax = plt.subplots(figsize=(8, 6.4), dpi=100)
    try:
        ax.set_xlim(0, 100)
        ax.set_ylim(0, 100)
        blocks = [ax.add_patch(Rectangle((0, 80), 30, 20)), ax.add_patch(Rectangle((70, 0), 30, 20))]  # top-left, bottom-right
        path = np.column_stack([np.linspace(60, 100, 50), np.linspace(60, 100, 50)])  # through the top-right
        clock = ax.text(0.01, 0.99, "t =  1.00 s\npaper: reached", transform=ax.transAxes, va="top", ha="left")
        fig.canvas.draw()
        place_in_free_corner(clock, ax, blocks, [], [path])
        assert clock.get_position() == (0.01, 0.01) and (clock.get_va(), clock.get_ha()) == ("bottom", "left")
    finally:
        plt.close(fig)


def test_a_non_holonomic_robot_is_animated_with_its_heading(monkeypatch, tmp_path) -> None:
    import matplotlib.pyplot as plt

    from apfplan.plotting import heading_length

    sc = apfplan.load("paper-fig3")
    dd = sc.with_settings(["robot.kinematics=diff-drive"])
    figs: list = []
    real_close = plt.close
    monkeypatch.setattr(plt, "close", lambda fig=None: figs.append(fig))
    try:
        for scene in (dd, sc):
            r = apfplan.plan(scene)
            n = animate(scene, [r], str(tmp_path / "h.gif"), fps=2, max_seconds=1.0, size_px=(320, 240))
            with Image.open(tmp_path / "h.gif") as im:
                assert im.n_frames == n
            ax = figs[-1].axes[0]
            heads = [ln for ln in ax.get_lines() if ln.get_gid() == "heading"]
            if r.headings is None:
                assert heads == []
                continue
            (head,) = heads
            # The last frame shows the robot at its last point, the line along its heading there.
            xs, ys = head.get_data()
            length = max(2 * scene.robot_radius, heading_length(ax))
            h = float(r.headings[-1])
            assert (xs[0], ys[0]) == tuple(r.path[-1])
            assert xs[1] == pytest.approx(xs[0] + length * math.cos(h)) and ys[1] == pytest.approx(ys[0] + length * math.sin(h))
        assert len(figs) == 2
    finally:
        for f in figs:
            real_close(f)
