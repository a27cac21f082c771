"""Pictures of scenarios, plans and fields. matplotlib is imported here only, lazily."""

from __future__ import annotations

from collections.abc import Sequence
from typing import TYPE_CHECKING, Any

import numpy as np

from .catalogue import PRESETS
from .planning import PlanResult, force, potential
from .scenario import CircleGeometry, Scenario

if TYPE_CHECKING:  # pragma: no cover
    from matplotlib.axes import Axes
    from matplotlib.figure import Figure

#: One colour and line style per preset of the core's catalogue, stable across pictures and
#: distinct for every preset.
_PALETTE = ["#d62728", "#ff7f0e", "#1f77b4", "#17becf", "#9467bd", "#2ca02c", "#8c564b", "#e377c2", "#000000", "#bcbd22",
            "#7f7f7f", "#393b79"]
PLANNER_COLORS: dict[str, str] = dict(zip(PRESETS, _PALETTE))
PLANNER_STYLES: dict[str, str] = {name: ("-" if i < 6 else "--" if i < 11 else "-.") for i, name in enumerate(PRESETS)}
_FALLBACK = ["#aec7e8", "#ffbb78", "#98df8a", "#ff9896", "#c5b0d5"]


def _pyplot():
    import matplotlib

    matplotlib.use("Agg", force=False)
    import matplotlib.pyplot as plt

    return plt


def plain_text(text: str) -> str:
    """Text shown as written: matplotlib would read `$...$` as mathtext."""
    return text.replace("$", r"\$")


def planner_color(name: str | None, i: int = 0) -> str:
    return PLANNER_COLORS.get(name or "", _FALLBACK[i % len(_FALLBACK)])


MOVING_FACE = "#4a7fd6"


def obstacle_patches(scenario: Scenario, t: float = 0.0) -> list:
    """One matplotlib patch per obstacle in its pose at time ``t`` (moving ones in blue)."""
    from matplotlib.patches import Circle as CirclePatch
    from matplotlib.patches import Polygon as PolygonPatch

    moving = set(scenario.moving)
    out: list[Any] = []
    for i, g in enumerate(scenario.obstacles_at(t)):
        style: dict[str, Any] = dict(fc=MOVING_FACE if i in moving else "0.55", ec="0.15", lw=0.8, zorder=3 if i in moving else 2)
        if isinstance(g, CircleGeometry):
            out.append(CirclePatch(g.center, g.radius, **style))
        else:
            out.append(PolygonPatch(np.asarray(g[1]), closed=True, **style))
    return out


def update_patches(patches: list, scenario: Scenario, t: float) -> None:
    """Move ``patches`` (from :func:`obstacle_patches`) to the obstacles' poses at ``t``."""
    for patch, g in zip(patches, scenario.obstacles_at(t)):
        if g[0] == "circle":
            patch.set_center(g[1])
        else:
            patch.set_xy(np.asarray(g[1]))


def reference_track(scenario: Scenario, index: int, times: np.ndarray) -> np.ndarray:
    """Positions over ``times`` of obstacle ``index``'s centre (vertex centroid for polygons)."""
    pts = []
    for t in times:
        g = scenario.obstacles_at(float(t))[index]
        pts.append(g[1] if g[0] == "circle" else np.mean(np.asarray(g[1]), axis=0))
    return np.asarray(pts, dtype=float).reshape(-1, 2)


MAP_CMAP = "Greys"


def draw_map(ax: Axes, scenario: Scenario, alpha: float = 0.85) -> Any:
    """The occupancy-grid map as a grey image under everything else (occupied dark), placed
    at its origin and rotated by its yaw; None without a map."""
    info = scenario.map_info
    if info is None:
        return None
    from matplotlib.transforms import Affine2D

    occ = scenario.map_occupancy()
    assert occ is not None
    res, (ox, oy), yaw = info.resolution, info.origin, info.yaw
    extent = (ox, ox + info.width * res, oy, oy + info.height * res)
    im = ax.imshow(occ.astype(np.uint8), origin="lower", extent=extent, cmap=MAP_CMAP, vmin=0, vmax=1.25,
                   interpolation="nearest", alpha=alpha, zorder=0.5, aspect="equal")
    if yaw:
        im.set_transform(Affine2D().rotate_around(ox, oy, yaw) + ax.transData)
    return im


def draw_scenario(ax: Axes, scenario: Scenario, t: float = 0.0) -> list:
    """Workspace, the map (if any), filled obstacles (at time ``t``), start and goal; returns
    the obstacle patches."""
    from matplotlib.patches import Circle as CirclePatch
    from matplotlib.patches import Rectangle as RectPatch

    draw_map(ax, scenario)
    (x0, y0), (x1, y1) = scenario.bounds
    ax.add_patch(RectPatch((x0, y0), x1 - x0, y1 - y0, fill=False, lw=1.5 if scenario.walls else 0.8, ec="0.2"))
    patches = obstacle_patches(scenario, t)
    for patch in patches:
        ax.add_patch(patch)
    s, g, r = scenario.start, scenario.goal, scenario.robot_radius
    ax.plot(*s, marker="o", ms=8, color="0.1", zorder=5, ls="none", label="start")
    ax.plot(*g, marker="*", ms=15, color="gold", mec="0.1", zorder=5, ls="none", label="goal")
    if r > 0:
        ax.add_patch(CirclePatch((float(s[0]), float(s[1])), r, fill=False, ec="0.1", lw=0.8, zorder=5))
    pad = 0.02 * max(x1 - x0, y1 - y0)
    ax.set_xlim(x0 - pad, x1 + pad)
    ax.set_ylim(y0 - pad, y1 + pad)
    ax.set_aspect("equal")
    ax.set_xlabel("x")
    ax.set_ylabel("y")
    return patches


def draw_field(ax: Axes, scenario: Scenario, planner: str | None = None, resolution: int = 160, arrows: int = 24, t: float = 0.0, **overrides: Any) -> None:
    """Potential contours (log-scaled, clipped) and normalized force arrows."""
    (x0, y0), (x1, y1) = scenario.bounds
    nx = resolution
    ny = max(2, int(resolution * (y1 - y0) / (x1 - x0)))
    xs, ys = np.linspace(x0, x1, nx), np.linspace(y0, y1, ny)
    X, Y = np.meshgrid(xs, ys)
    U = potential(scenario, np.column_stack([X.ravel(), Y.ravel()]), planner=planner, t=t, **overrides).reshape(X.shape)
    finite = np.isfinite(U)
    if finite.any():
        cap = np.percentile(U[finite], 95)
        Z = np.log1p(np.clip(np.where(finite, U, cap), 0, cap))
        ax.contourf(X, Y, Z, levels=24, cmap="viridis", alpha=0.45, zorder=0)
        ax.contour(X, Y, Z, levels=24, colors="k", linewidths=0.25, alpha=0.35, zorder=1)
    ax_, ay_ = np.linspace(x0, x1, arrows + 2)[1:-1], np.linspace(y0, y1, max(2, int(arrows * (y1 - y0) / (x1 - x0))) + 2)[1:-1]
    AX, AY = np.meshgrid(ax_, ay_)
    pts = np.column_stack([AX.ravel(), AY.ravel()])
    F = force(scenario, pts, planner=planner, t=t, **overrides)
    n = np.linalg.norm(F, axis=1)
    ok = (n > 0) & np.isfinite(n) & np.isfinite(potential(scenario, pts, planner=planner, t=t, **overrides))
    F[ok] /= n[ok, None]
    ax.quiver(pts[ok, 0], pts[ok, 1], F[ok, 0], F[ok, 1], color="0.25", alpha=0.6, width=0.002, zorder=1)


#: Marker of each escape's point and the line style of the steps an escape took over.
ESCAPE_STYLE = {
    "virtual-target": ("P", "virtual target"),
    "virtual-obstacle": ("h", "virtual obstacle"),
    "boundary-following": ("D", "left boundary"),
    "random-walk": ("v", "walk ended"),
}


def escape_segments(result: PlanResult) -> list[tuple[str, np.ndarray]]:
    """``[(kind, points)]``: the parts of the path that boundary following and random walks
    walked (empty for a smoothed path, whose steps no longer match the walk)."""
    if result.smoothed:
        return []
    out = []
    for e in result.escapes:
        if e.kind in ("boundary-following", "random-walk"):
            end = result.steps if e.released_step is None else e.released_step
            out.append((e.kind, result.path[e.step : end + 1]))
    return out


def draw_result(ax: Axes, result: PlanResult, color: str, label: str | None = None, index: int = 0) -> None:
    """The path, its end state and the escapes (each kind its own marker; boundary
    following dotted and random walks dash-dotted, in black over the path); later paths are
    drawn thinner and dashed on top so that overlapping paths stay visible. The ``guided``
    planner's global path is drawn thin and grey."""
    p = result.path
    text = label or result.planner or "plan"
    if len(result.guide):
        ax.plot(result.guide[:, 0], result.guide[:, 1], "-", color="0.45", lw=0.9, zorder=3, label="global path (guided)")
    ax.plot(p[:, 0], p[:, 1], "-" if index == 0 else "--", color=color, lw=max(1.4, 3.4 - 1.2 * index), zorder=4 + 0.1 * index,
            label=plain_text(f"{text}: {result.status} ({result.steps} steps)"))
    # One legend entry per kind of escape on the whole picture.
    seen: set[str] = ax.__dict__.setdefault("_apfplan_escape_labels", set())
    for kind, seg in escape_segments(result):
        ax.plot(seg[:, 0], seg[:, 1], ":" if kind == "boundary-following" else "-.", color="k", lw=1.6, zorder=5,
                label=kind if kind not in seen else None)
        seen.add(kind)
    shown = seen
    for e in result.escapes:
        marker, name = ESCAPE_STYLE.get(e.kind, ("P", e.kind))
        ax.plot(*e.target, marker=marker, ms=8, color=color, mec="k", zorder=6, ls="none", label=name if name not in shown else None)
        shown.add(name)
        ax.plot(*e.stall_point, marker="s", ms=5, mfc="none", mec=color, zorder=6, ls="none")


def figure(size_px: tuple[int, int] = (1000, 800), dpi: int = 100, ncols: int = 1) -> tuple[Figure, list[Axes]]:
    plt = _pyplot()
    fig, axes = plt.subplots(1, ncols, figsize=(size_px[0] / dpi, size_px[1] / dpi), dpi=dpi, squeeze=False)
    return fig, list(axes[0])


def plot_plans(
    scenario: Scenario,
    results: Sequence[PlanResult],
    field_planner: str | None = None,
    show_field: bool = False,
    size_px: tuple[int, int] = (1000, 800),
    dpi: int = 100,
    title: str | None = None,
) -> Figure:
    """One picture: the scenario, every result's path, optionally one planner's field."""
    fig, (ax,) = figure(size_px, dpi)
    if show_field:
        draw_field(ax, scenario, field_planner or (results[0].planner if results else None))
    draw_scenario(ax, scenario)
    for i, r in enumerate(results):
        draw_result(ax, r, planner_color(r.planner, i), index=i)
    ax.set_title(plain_text(title or scenario.name))
    ax.legend(loc="best", fontsize=8, framealpha=0.85)
    fig.tight_layout()
    return fig


def save(fig: Figure, path: str, dpi: int = 100) -> None:
    """Write atomically; the format comes from the suffix (png, svg, pdf)."""
    from ._io import atomic_path

    with atomic_path(path) as tmp:
        fig.savefig(tmp, dpi=dpi)
    _pyplot().close(fig)


def plot_snapshots(
    scenario: Scenario,
    results: Sequence[PlanResult],
    times: Sequence[float],
    size_px: tuple[int, int] = (1500, 520),
    dpi: int = 100,
) -> Figure:
    """Side-by-side snapshots at the given times, like the paper's Fig. 4 (a), (b), (c):
    obstacles in their poses then, the moving obstacles' tracks so far, and each robot's path
    up to that time."""
    fig, axes = figure(size_px, dpi, ncols=len(times))
    moving = scenario.moving
    for ax, t, letter in zip(axes, times, "abcdefghijklmnopqrstuvwxyz"):
        draw_scenario(ax, scenario, t)
        track_times = np.linspace(0.0, t, max(2, int(t / scenario.time_step) + 1))
        for i in moving:
            tr = reference_track(scenario, i, track_times)
            ax.plot(tr[:, 0], tr[:, 1], ":", color=MOVING_FACE, lw=1.2, zorder=2)
        for j, r in enumerate(results):
            k = min(len(r.path) - 1, int(round(t / r.time_step)))
            col = planner_color(r.planner, j)
            ax.plot(r.path[: k + 1, 0], r.path[: k + 1, 1], "-" if j == 0 else "--", color=col, lw=max(1.4, 3.0 - 1.0 * j), zorder=4 + 0.1 * j,
                    label=plain_text(f"{r.planner}: {r.status}") if ax is axes[0] else None)
            ax.plot(*r.path[k], marker="o", ms=7, color=col, mec="k", zorder=6, ls="none")
        ax.set_title(plain_text(f"({letter}) t = {t:g} s"))
    axes[0].legend(loc="lower right", fontsize=8, framealpha=0.85)
    fig.suptitle(plain_text(scenario.name))
    fig.tight_layout()
    return fig
