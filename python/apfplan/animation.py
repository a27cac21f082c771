"""Animations of plans among moving obstacles: GIF (Pillow) or MP4 (the ffmpeg that the
imageio-ffmpeg package bundles). matplotlib, Pillow and imageio-ffmpeg are imported lazily."""

from __future__ import annotations

import math
from collections.abc import Iterable, Sequence
from pathlib import Path
from typing import Any, Callable

import numpy as np

from .plotting import (
    MOVING_FACE,
    Run,
    draw_scenario,
    figure,
    heading_length,
    plain_text,
    planner_color,
    planner_style,
    reference_tracks,
    speed_note,
    tight_layout,
    update_patches,
)
from .scenario import Scenario


class WriterUnavailable(RuntimeError):
    """Neither Pillow (GIF) nor imageio-ffmpeg (MP4) can write the requested file."""


def frame_times(results: Sequence[Run], fps: int, max_seconds: float) -> np.ndarray:
    """World times of the frames: the whole run, in real time when it is shorter than
    ``max_seconds``, otherwise subsampled so the animation lasts ``max_seconds``; one frame
    more to show the end."""
    end = max((len(r.path) - 1) * r.time_step for r in results) if results else 0.0
    duration = min(end, max_seconds) if end > 0 else 0.0
    n = max(2, int(math.ceil(duration * fps)) + 1)
    return np.linspace(0.0, end, n)


class _GifSink:
    """Frames to an animated GIF, written as they come (memory does not grow with the number
    of frames): Pillow encodes the part of each frame that changed (one adaptive palette per
    frame) as a one-frame GIF, whose image block is appended to the file at its offset, with
    its palette as the local colour table."""

    def __init__(self, path: Path, fps: int) -> None:
        try:
            from PIL import Image
        except ImportError:
            raise WriterUnavailable("writing a GIF needs Pillow: pip install pillow") from None
        self._image = Image
        self._delay = max(1, round(100 / fps))  # GIF delays are in hundredths of a second
        self._file = open(path, "wb")
        self._started = False
        self._previous: np.ndarray | None = None

    def add(self, rgb: np.ndarray) -> None:
        import io

        x0 = y0 = 0
        part = rgb
        if self._previous is not None:
            changed = np.any(rgb != self._previous, axis=2)
            rows, cols = np.flatnonzero(changed.any(axis=1)), np.flatnonzero(changed.any(axis=0))
            if len(rows) == 0:  # nothing moved: one unchanged pixel keeps the frame's delay
                rows, cols = np.array([0]), np.array([0])
            y0, x0 = int(rows[0]), int(cols[0])
            part = rgb[y0:int(rows[-1]) + 1, x0:int(cols[-1]) + 1]
        self._previous = np.array(rgb, copy=True)
        frame = self._image.fromarray(np.ascontiguousarray(part)).quantize(colors=255, method=self._image.Quantize.FASTOCTREE)
        buf = io.BytesIO()
        frame.save(buf, format="GIF")
        data = buf.getvalue()
        if not self._started:
            # Header and logical screen (no global colour table), then loop forever.
            self._file.write(b"GIF89a" + data[6:10] + bytes([data[10] & 0x70, 0, 0]))
            self._file.write(b"\x21\xff\x0bNETSCAPE2.0\x03\x01\x00\x00\x00")
            self._started = True
        self._file.write(_gif_frame(data, self._delay, (x0, y0)))

    def close(self) -> None:
        self._file.write(b"\x3b")
        self._file.close()


def _gif_frame(data: bytes, delay: int, offset: tuple[int, int] = (0, 0)) -> bytes:
    """The image of a one-frame GIF as a frame of an animation: a graphic control extension
    with ``delay`` (the frame stays under the next one), the image descriptor placed at
    ``offset`` with the global colour table made local, the data."""
    packed = data[10]
    pos = 13
    table = b""
    if packed & 0x80:
        size = 3 << ((packed & 0x07) + 1)
        table, pos = data[pos:pos + size], pos + size
    while data[pos] == 0x21:  # skip extensions: label, then sub-blocks up to a 0 length
        pos += 2
        while data[pos]:
            pos += data[pos] + 1
        pos += 1
    if data[pos] != 0x2C:
        raise ValueError("unexpected GIF block from Pillow")
    descriptor = bytearray(data[pos:pos + 10])
    descriptor[1:5] = offset[0].to_bytes(2, "little") + offset[1].to_bytes(2, "little")
    rest = data[pos + 10:]
    if table and not descriptor[9] & 0x80:
        descriptor[9] = (descriptor[9] & 0x40) | 0x80 | (packed & 0x07)
        rest = table + rest
    if rest.endswith(b"\x3b"):
        rest = rest[:-1]
    control = b"\x21\xf9\x04" + bytes([0x04]) + delay.to_bytes(2, "little") + b"\x00\x00"
    return control + bytes(descriptor) + rest


class _Mp4Sink:
    """Frames to an H.264 MP4 through the ffmpeg binary that imageio-ffmpeg bundles."""

    def __init__(self, path: Path, fps: int, size: tuple[int, int]) -> None:
        try:
            import imageio_ffmpeg
        except ImportError:
            raise WriterUnavailable("writing an MP4 needs imageio-ffmpeg: pip install imageio-ffmpeg (or write a .gif)") from None
        self._gen = imageio_ffmpeg.write_frames(str(path), size, fps=fps, codec="libx264", pix_fmt_out="yuv420p",
                                                macro_block_size=1, output_params=["-f", "mp4"])
        self._gen.send(None)

    def add(self, rgb: np.ndarray) -> None:
        self._gen.send(np.ascontiguousarray(rgb).tobytes())

    def close(self) -> None:
        self._gen.close()


def _sink(path: str, tmp: Path, fps: int, size: tuple[int, int]) -> _GifSink | _Mp4Sink:
    suffix = Path(path).suffix.lower()
    if suffix == ".gif":
        return _GifSink(tmp, fps)
    if suffix == ".mp4":
        return _Mp4Sink(tmp, fps, size)
    raise WriterUnavailable(f"{path}: animations can be written as .gif or .mp4")


def place_in_free_corner(text: Any, ax: Any, patches: Sequence[Any], tracks: Iterable[np.ndarray], paths: Sequence[np.ndarray]) -> None:
    """Move ``text`` (drawn at the axes' top-left) to the corner of the map where it covers
    the fewest things: obstacles (their outlines), moving obstacles' tracks and the paths.
    Ties keep the top-left."""
    renderer = ax.figure.canvas.get_renderer()
    box = text.get_window_extent(renderer)
    frame = ax.get_window_extent(renderer)
    w, h = box.width / frame.width + 0.02, box.height / frame.height + 0.02
    to_axes = (ax.transData + ax.transAxes.inverted()).transform
    points = [to_axes(p) for p in [*paths, *tracks] if len(p)]
    boxes = [ax.transAxes.inverted().transform(p.get_window_extent(renderer)) for p in patches]

    def covered(x0: float, y0: float) -> int:
        n = sum(int(np.count_nonzero((q[:, 0] > x0) & (q[:, 0] < x0 + w) & (q[:, 1] > y0) & (q[:, 1] < y0 + h))) for q in points)
        return n + 100 * sum(1 for (a, b), (c, d) in boxes if a < x0 + w and c > x0 and b < y0 + h and d > y0)

    corners = [((0.01, 0.99), "top", "left", (0.0, 1.0 - h)), ((0.99, 0.99), "top", "right", (1.0 - w, 1.0 - h)),
               ((0.01, 0.01), "bottom", "left", (0.0, 0.0)), ((0.99, 0.01), "bottom", "right", (1.0 - w, 0.0))]
    (x, y), va, ha, _ = min(corners, key=lambda c: covered(*c[3]))
    text.set_position((x, y))
    text.set_va(va)
    text.set_ha(ha)


def animate(
    scenario: Scenario,
    results: Sequence[Run],
    output: str,
    fps: int = 20,
    max_seconds: float = 10.0,
    show_field: bool = False,
    field_planner: str | None = None,
    size_px: tuple[int, int] = (800, 640),
    dpi: int = 100,
    progress: Callable[[int, int], Any] | None = None,
) -> int:
    """Render ``results`` on ``scenario`` to ``output`` (.gif or .mp4), atomically. Returns the
    number of frames. ``progress(i, n)`` is called after each frame.

    The static scene (axes, static obstacles, start, goal, legend) is drawn once; each frame
    restores it and draws only what moves (blitting), so a frame costs a few milliseconds."""
    from ._io import atomic_path
    from .planning import potential

    if Path(output).suffix.lower() not in (".gif", ".mp4"):
        raise WriterUnavailable(f"{output}: animations can be written as .gif or .mp4")
    # yuv420p needs even sizes.
    size_px = (size_px[0] - size_px[0] % 2, size_px[1] - size_px[1] % 2)
    times = frame_times(results, fps, max_seconds)
    fig, (ax,) = figure(size_px, dpi)
    patches = draw_scenario(ax, scenario, 0.0)
    moving = scenario.moving
    dynamic: list = []
    image = None
    grid = None
    if show_field:
        (x0, y0), (x1, y1) = scenario.bounds
        nx = 120
        ny = max(2, int(nx * (y1 - y0) / (x1 - x0)))
        X, Y = np.meshgrid(np.linspace(x0, x1, nx), np.linspace(y0, y1, ny))
        grid = (np.column_stack([X.ravel(), Y.ravel()]), X.shape)
        image = ax.imshow(np.zeros(X.shape), origin="lower", extent=(x0, x1, y0, y1), cmap="viridis", alpha=0.45,
                          zorder=0, aspect="auto", animated=True)
        dynamic.append(image)
        dynamic.extend(p for i, p in enumerate(patches) if i not in moving)  # redrawn over the field
    dynamic.extend(patches[i] for i in moving)
    tracks = reference_tracks(scenario, moving, times)
    track_lines = {i: ax.plot([], [], ":", color=MOVING_FACE, lw=1.2, zorder=2)[0] for i in moving}
    dynamic.extend(track_lines.values())
    robots = []
    # A non-holonomic robot carries a heading line from its centre: a robot diameter long, or
    # the plots' heading mark where the robot is small on the map.
    heading_len = max(2.0 * scenario.robot_radius, heading_length(ax))
    for j, r in enumerate(results):
        col = planner_color(r.planner, j)
        line = ax.plot([], [], planner_style(r.planner, j), color=col, lw=max(1.4, 3.0 - 1.0 * j), zorder=4,
                       label=plain_text(f"{r.planner}: {r.status}"))[0]
        dot = ax.plot([], [], marker="o", ms=8, color=col, mec="k", zorder=6, ls="none")[0]
        vt = ax.plot([], [], marker="P", ms=10, color=col, mec="k", zorder=6, ls="none")[0]
        # The steps that boundary following (dotted) and random walks (dash-dotted) took over,
        # drawn in black over the trail as they happen.
        segs = [(e.step, e.released_step if e.released_step is not None else r.steps,
                 ax.plot([], [], ":" if e.kind == "boundary-following" else "-.", color="k", lw=1.6, zorder=5)[0])
                for e in ([] if r.smoothed else r.escapes) if e.kind in ("boundary-following", "random-walk")]
        head = None
        if r.headings is not None:
            head = ax.plot([], [], "-", color="k", lw=2.2, zorder=6.5, solid_capstyle="round", gid="heading")[0]
            dynamic.append(head)
        robots.append((r, line, dot, vt, segs, head))
        dynamic.extend((line, dot, vt, *(g for _, _, g in segs)))
    clock = ax.text(0.01, 0.99, "", transform=ax.transAxes, va="top", ha="left", fontsize=10, zorder=10,
                    family="monospace", multialignment="left", bbox=dict(fc="white", ec="0.7", alpha=0.85))
    dynamic.append(clock)
    # Below the map, where it covers nothing (the frame's height is fixed: the map shrinks).
    handles, _ = ax.get_legend_handles_labels()
    ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.07), ncol=min(3, max(1, len(handles))), fontsize=8, frameon=False)
    note = speed_note(scenario, [r.planner for r in results])  # the step is a speed here: say which
    ax.set_title(plain_text(scenario.name + (f"\n{note}" if note else "")), fontsize=10 if note else None)
    tight_layout(fig)
    clock.set_text(plain_text(f"t = {0.0:6.2f} s\n" + "\n".join(f"{r.planner}: {max(r.status, 'running', key=len)}" for r in results)))
    place_in_free_corner(clock, ax, patches, tracks.values(), [r.path for r in results])
    for a in dynamic:
        a.set_animated(True)
    canvas: Any = fig.canvas  # Agg: copy_from_bbox, restore_region, buffer_rgba
    canvas.draw()
    background = canvas.copy_from_bbox(fig.bbox)
    width, height = canvas.get_width_height()
    planner_for_field = field_planner or (results[0].planner if results else None)

    with atomic_path(output) as tmp:
        sink = _sink(output, tmp, fps, (width, height))
        for frame, t in enumerate(times):
            t = float(t)
            canvas.restore_region(background)
            update_patches(patches, scenario, t)
            if image is not None and grid is not None:
                U = potential(scenario, grid[0], planner=planner_for_field, t=t).reshape(grid[1])
                finite = np.isfinite(U)
                cap = np.percentile(U[finite], 95) if finite.any() else 1.0
                Z = np.log1p(np.clip(np.where(finite, U, cap), 0, cap))
                image.set_data(Z)
                image.set_clim(Z.min(), Z.max())
            for i in moving:
                track_lines[i].set_data(tracks[i][: frame + 1, 0], tracks[i][: frame + 1, 1])
            lines = []
            for r, line, dot, vt, segs, head in robots:
                k = min(len(r.path) - 1, int(round(t / r.time_step)))
                line.set_data(r.path[: k + 1, 0], r.path[: k + 1, 1])
                for a, b, seg in segs:
                    part = r.path[a : min(b, k) + 1] if k >= a else r.path[:0]
                    seg.set_data(part[:, 0], part[:, 1])
                dot.set_data([r.path[k, 0]], [r.path[k, 1]])
                if head is not None and r.headings is not None:
                    (x, y), h = r.path[k], float(r.headings[k])
                    head.set_data([x, x + heading_len * math.cos(h)], [y, y + heading_len * math.sin(h)])
                # Virtual targets while active; virtual obstacles once placed (they stay).
                active = [e.target for e in r.escapes if e.step <= k and (e.kind == "virtual-obstacle" or (
                    e.kind == "virtual-target" and (e.released_step is None or e.released_step > k)))]
                vt.set_data([a[0] for a in active], [a[1] for a in active])
                lines.append(f"{r.planner}: {r.status if k == len(r.path) - 1 else 'running'}")
            clock.set_text(plain_text(f"t = {t:6.2f} s\n" + "\n".join(lines)))
            for a in dynamic:
                ax.draw_artist(a)
            canvas.blit(fig.bbox)
            sink.add(np.asarray(canvas.buffer_rgba())[..., :3])
            if progress is not None:
                progress(frame, len(times))
        sink.close()
    import matplotlib.pyplot as plt

    plt.close(fig)
    return len(times)
