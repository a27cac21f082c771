"""Pictures of scenarios, plans and fields. matplotlib is imported here only, lazily."""

from __future__ import annotations

from collections.abc import Sequence
from typing import TYPE_CHECKING, Any, Protocol

import numpy as np

from .catalogue import DEFAULT_PRESET, PRESETS
from .planning import CollisionInfo, Escape, field_at, potential
from .scenario import CircleGeometry, Scenario

if TYPE_CHECKING:  # pragma: no cover
    from matplotlib.axes import Axes
    from matplotlib.figure import Figure


class Run(Protocol):
    """What the pictures draw of a run: a :class:`~apfplan.PlanResult`, or a closed-loop
    simulation's :class:`~apfplan.simulation.Trajectory` (point k at time k·``time_step``)."""

    @property
    def planner(self) -> str | None: ...
    @property
    def status(self) -> str: ...
    @property
    def steps(self) -> int: ...
    @property
    def path(self) -> np.ndarray: ...
    @property
    def headings(self) -> np.ndarray | None: ...
    @property
    def time_step(self) -> float: ...
    @property
    def escapes(self) -> Sequence[Escape]: ...
    @property
    def smoothed(self) -> bool: ...
    @property
    def guide(self) -> np.ndarray: ...
    @property
    def collision(self) -> CollisionInfo | None: ...
    def collision_text(self, scenario: Scenario | None = None) -> str: ...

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
    """The colour of preset ``name`` (:data:`PLANNER_COLORS`); a planner outside the catalogue
    gets the ``i``-th fallback colour."""
    return PLANNER_COLORS.get(name or "", _FALLBACK[i % len(_FALLBACK)])


def planner_style(name: str | None, i: int = 0) -> str:
    """The line style of preset ``name`` (:data:`PLANNER_STYLES`); a planner outside the
    catalogue is solid when drawn first (``i == 0``) and dashed after."""
    return PLANNER_STYLES.get(name or "", "-" if i == 0 else "--")


def robot_speed(scenario: Scenario, planner: str | None = None) -> float:
    """The robot's speed in world units per second: its step (a length per planner step) over
    the scenario's ``time_step`` (seconds per step, default 1) — what matters among moving
    obstacles."""
    return float(scenario.planner_params(planner)["step"]) / scenario.time_step


def speed_note(scenario: Scenario, planners: Sequence[str | None]) -> str:
    """``"robot speed 1.5 units/s (step 1.5 / time_step 1 s)"`` for a scene with moving
    obstacles (one entry per distinct speed of ``planners``), ``""`` for a static one."""
    if not scenario.moving:
        return ""
    dt = scenario.time_step
    texts = []
    for name in dict.fromkeys(planners or [None]):
        speed = robot_speed(scenario, name)
        texts.append(f"{speed:.3g} units/s (step {speed * dt:.3g} / time_step {dt:g} s)")
    return "robot speed " + "; ".join(dict.fromkeys(texts))


MOVING_FACE = "#4a7fd6"


def obstacle_patches(scenario: Scenario, t: float = 0.0) -> list:
    """One matplotlib patch per obstacle in its pose at time ``t`` (moving ones in blue); an
    obstacle absent then (a recorded trajectory outside its samples) gets an invisible patch."""
    from matplotlib.patches import Circle as CirclePatch
    from matplotlib.patches import Polygon as PolygonPatch

    moving = set(scenario.moving)
    present = scenario.present_at(t) if moving else None
    out: list[Any] = []
    for i, g in enumerate(scenario.obstacles_at(t)):
        style: dict[str, Any] = dict(fc=MOVING_FACE if i in moving else "0.55", ec="0.15", lw=0.8, zorder=3 if i in moving else 2,
                                     visible=True if present is None else present[i])
        if isinstance(g, CircleGeometry):
            out.append(CirclePatch(g.center, g.radius, **style))
        else:
            out.append(PolygonPatch(np.asarray(g[1]), closed=True, **style))
    return out


def update_patches(patches: list, scenario: Scenario, t: float) -> None:
    """Move ``patches`` (from :func:`obstacle_patches`) to the obstacles' poses at ``t``, hiding
    those absent then."""
    present = scenario.present_at(t) if scenario.moving else [True] * len(patches)
    for patch, g, here in zip(patches, scenario.obstacles_at(t), present):
        patch.set_visible(here)
        if g[0] == "circle":
            patch.set_center(g[1])
        else:
            patch.set_xy(np.asarray(g[1]))


def reference_track(scenario: Scenario, index: int, times: np.ndarray) -> np.ndarray:
    """Positions over ``times`` of obstacle ``index``'s centre (vertex centroid for polygons);
    NaN rows (a gap in a drawn line) where it is absent (a recorded trajectory outside its
    samples). For drawing only."""
    return reference_tracks(scenario, [index], times)[index]


def reference_tracks(scenario: Scenario, indices: Sequence[int], times: np.ndarray) -> dict[int, np.ndarray]:
    """:func:`reference_track` of each of ``indices``, with one look at the scene per time (a
    crowd of hundreds stays fast)."""
    pts: dict[int, list[Any]] = {i: [] for i in indices}
    moving = bool(scenario.moving)
    for t in times:
        gs = scenario.obstacles_at(float(t))
        present = scenario.present_at(float(t)) if moving else None
        for i in indices:
            g = gs[i]
            here = present is None or present[i]
            pts[i].append((g[1] if g[0] == "circle" else np.mean(np.asarray(g[1]), axis=0)) if here else (np.nan, np.nan))
    return {i: np.asarray(p, dtype=float).reshape(-1, 2) for i, p in pts.items()}


MAP_CMAP = "Greys"


#: The most cells a side of a map as drawn: larger grids are pooled first (matplotlib would
#: otherwise colour the whole grid in float64 RGBA, 32 bytes a cell, before resampling it).
MAX_DRAWN_SIDE = 4096


def _drawn_grid(occ: np.ndarray) -> tuple[np.ndarray, int]:
    """The occupancy as the image to draw (uint8) and its block side k in cells: a grid over
    :data:`MAX_DRAWN_SIDE` a side pooled by blocks of k × k cells, a block occupied when any of
    its cells is (so a wall one cell thick stays visible); k = 1 otherwise."""
    h, w = occ.shape
    k = -(-max(h, w) // MAX_DRAWN_SIDE)
    if k <= 1:
        return occ.astype(np.uint8), 1
    hh, ww = -(-h // k) * k, -(-w // k) * k
    padded = np.zeros((hh, ww), dtype=bool)
    padded[:h, :w] = occ
    pooled = np.asarray(padded.reshape(hh // k, k, ww // k, k).any(axis=(1, 3)), dtype=np.uint8)
    return pooled, k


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
    img, k = _drawn_grid(occ)
    # A pooled grid's last blocks may run past the map by up to k - 1 cells (free there).
    extent = (ox, ox + img.shape[1] * k * res, oy, oy + img.shape[0] * k * res)
    im = ax.imshow(img, origin="lower", extent=extent, cmap=MAP_CMAP, vmin=0, vmax=1.25,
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


def draw_field(ax: Axes, scenario: Scenario, planner: str | None = None, resolution: int = 160, arrows: int = 24, t: float = 0.0,
               **overrides: Any) -> Any:
    """Potential contours of ``planner`` (at time ``t``, with ``overrides`` of its
    parameters) and normalized force arrows. The contours show ``log(1 + U)`` with ``U``
    clipped at its 95th percentile; returns the filled contour set (for a colourbar: see
    :func:`field_colorbar`), or None where the potential is nowhere finite."""
    (x0, y0), (x1, y1) = scenario.bounds
    nx = resolution
    ny = max(2, int(resolution * (y1 - y0) / (x1 - x0)))
    xs, ys = np.linspace(x0, x1, nx), np.linspace(y0, y1, ny)
    X, Y = np.meshgrid(xs, ys)
    U = potential(scenario, np.column_stack([X.ravel(), Y.ravel()]), planner=planner, t=t, **overrides).reshape(X.shape)
    finite = np.isfinite(U)
    filled = None
    if finite.any():
        cap = np.percentile(U[finite], 95)
        Z = np.log1p(np.clip(np.where(finite, U, cap), 0, cap))
        filled = ax.contourf(X, Y, Z, levels=24, cmap="viridis", alpha=0.45, zorder=0)
        ax.contour(X, Y, Z, levels=24, colors="k", linewidths=0.25, alpha=0.35, zorder=1)
    ax_, ay_ = np.linspace(x0, x1, arrows + 2)[1:-1], np.linspace(y0, y1, max(2, int(arrows * (y1 - y0) / (x1 - x0))) + 2)[1:-1]
    AX, AY = np.meshgrid(ax_, ay_)
    pts = np.column_stack([AX.ravel(), AY.ravel()])
    U_arrows, F = field_at(scenario, pts, planner=planner, t=t, **overrides)
    n = np.linalg.norm(F, axis=1)
    ok = (n > 0) & np.isfinite(n) & np.isfinite(U_arrows)
    F[ok] /= n[ok, None]
    ax.quiver(pts[ok, 0], pts[ok, 1], F[ok, 0], F[ok, 1], color="0.25", alpha=0.6, width=0.002, zorder=1)
    return filled


def field_label(scenario: Scenario, planner: str | None = None) -> str:
    """The colourbar label of :func:`draw_field`: what is shown and whose field it is."""
    name = planner or scenario.planner.get("preset") or DEFAULT_PRESET
    return plain_text(f"potential of {name}: log(1 + U), U clipped at its 95th percentile")


def field_colorbar(ax: Axes, filled: Any, scenario: Scenario, planner: str | None = None) -> Any:
    """A horizontal colourbar under ``ax`` for the contour set :func:`draw_field` returned,
    labelled with the planner whose field it is; None when ``filled`` is None."""
    if filled is None:
        return None
    cb = ax.figure.colorbar(filled, ax=ax, orientation="horizontal", fraction=0.05, pad=0.1, aspect=40)
    cb.set_label(field_label(scenario, planner), fontsize=8)
    cb.ax.tick_params(labelsize=7)
    return cb


def plan_end_time(results: Sequence[Run]) -> float:
    """World time (seconds) of the last point of the longest of ``results``."""
    return max(((len(r.path) - 1) * r.time_step for r in results), default=0.0)


def draw_moving(ax: Axes, scenario: Scenario, end: float, samples: int = 200) -> list:
    """The moving obstacles' tracks from ``t = 0`` to ``end`` (their reference point — a
    disc's or rectangle's centre, a polygon's vertex centroid — as a thin dotted blue line)
    and their pose at ``end`` (outlined and hatched, over the filled pose at ``t = 0`` that
    :func:`draw_scenario` draws); returns the end-pose patches. Nothing for a static scene."""
    moving = scenario.moving
    if not moving:
        return []
    times = np.linspace(0.0, max(end, 0.0), max(2, samples))
    tracks = reference_tracks(scenario, moving, times)
    for n, i in enumerate(moving):
        tr = tracks[i]
        ax.plot(tr[:, 0], tr[:, 1], ":", color=MOVING_FACE, lw=1.2, zorder=2.5, label="moving obstacle track" if n == 0 else None)
    out = []
    shown = (p for i, p in enumerate(obstacle_patches(scenario, end)) if i in set(moving) and p.get_visible())
    for n, patch in enumerate(shown):
        patch.set(fill=False, ec=MOVING_FACE, lw=1.4, ls="--", hatch="//", zorder=3.5,
                  label=plain_text(f"moving obstacle at t = {end:.3g} s") if n == 0 else None)
        ax.add_patch(patch)
        out.append(patch)
    return out


#: Marker of each escape's point and the line style of the steps an escape took over.
ESCAPE_STYLE = {
    "virtual-target": ("P", "virtual target"),
    "virtual-obstacle": ("h", "virtual obstacle"),
    "boundary-following": ("D", "left boundary"),
    "random-walk": ("v", "walk ended"),
}


def escape_segments(result: Run) -> list[tuple[str, np.ndarray]]:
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


def _once(ax: Axes, label: str) -> str | None:
    """``label`` the first time it is asked for on ``ax``, None after: one legend entry per
    kind of mark on the whole picture."""
    seen: set[str] = ax.__dict__.setdefault("_apfplan_labels", set())
    if label in seen:
        return None
    seen.add(label)
    return label


def collision_text(result: Run, scenario: Scenario | None = None) -> str:
    """What the plan collided with: :meth:`PlanResult.collision_text`."""
    return result.collision_text(scenario)


def draw_result(ax: Axes, result: Run, color: str, label: str | None = None, index: int = 0, style: str | None = None,
                scenario: Scenario | None = None) -> Any:
    """One plan on ``ax``: the path in ``color`` and line style ``style`` (default the
    preset's own, :func:`planner_style`), labelled ``"<label or planner>: <status> (<n>
    steps)"``; later paths (``index`` > 0) are drawn thinner and on top so that overlapping
    paths stay visible. Then its marks, each kind once in the legend:

    - the escapes, each kind its own marker at its point (virtual target, virtual obstacle,
      where boundary following left the boundary, where a random walk ended), and the steps
      that boundary following (dotted) and random walks (dash-dotted) took over, in black;
    - ``stall point``: an open square where each escape was triggered, and at the end of a
      path that ended in ``local_minimum``;
    - ``collision``: a red cross at the contact, labelled with what was hit (the workspace
      bounds with their corners when ``scenario`` is given);
    - the ``guided`` planner's global path, thin and grey.

    Returns the path's line."""
    p = result.path
    text = label or result.planner or "plan"
    if len(result.guide):
        ax.plot(result.guide[:, 0], result.guide[:, 1], "-", color="0.45", lw=0.9, zorder=3, label=_once(ax, "global path (guided)"))
    (line,) = ax.plot(p[:, 0], p[:, 1], style or planner_style(result.planner, index), color=color, lw=max(1.4, 3.4 - 1.2 * index),
                      zorder=4 + 0.1 * index, label=plain_text(f"{text}: {result.status} ({result.steps} steps)"))
    draw_headings(ax, result, color)
    for kind, seg in escape_segments(result):
        ax.plot(seg[:, 0], seg[:, 1], ":" if kind == "boundary-following" else "-.", color="k", lw=1.6, zorder=5, label=_once(ax, kind))
    for e in result.escapes:
        marker, name = ESCAPE_STYLE.get(e.kind, ("P", e.kind))
        ax.plot(*e.target, marker=marker, ms=8, color=color, mec="k", zorder=6, ls="none", label=_once(ax, name))
        ax.plot(*e.stall_point, marker="s", ms=6, mfc="none", mec=color, mew=1.4, zorder=6, ls="none", label=_once(ax, "stall point"))
    if result.status == "local_minimum" and len(p):
        ax.plot(*p[-1], marker="s", ms=9, mfc="none", mec=color, mew=1.8, zorder=6, ls="none", label=_once(ax, "stall point"))
    c = result.collision
    if c is not None:
        ax.plot(*c.point, marker="X", ms=11, color="#e41a1c", mec="k", zorder=7, ls="none",
                label=plain_text(f"collision of {text} with {collision_text(result, scenario)} (t = {c.time:.3g} s)"))
    return line


#: Heading arrows along a non-holonomic robot's path: about this many per path.
HEADING_ARROWS = 24


def heading_length(ax: Axes) -> float:
    """The length (data units) of a heading mark on ``ax``: 3 % of the larger side of its view."""
    (x0, x1), (y0, y1) = ax.get_xlim(), ax.get_ylim()
    return 0.03 * max(abs(x1 - x0), abs(y1 - y0))


def draw_headings(ax: Axes, result: Run, color: str, arrows: int = HEADING_ARROWS) -> Any:
    """Arrows along the path of a non-holonomic robot (``result.headings`` not None) at every
    ``len(path) // arrows``-th point and at the last, each pointing along the robot's heading
    there (gid ``"heading"``, one ``heading`` legend entry); None, and nothing drawn, for a
    holonomic robot."""
    h, p = result.headings, result.path
    if h is None or not len(p):
        return None
    idx = np.unique(np.append(np.arange(0, len(p), max(1, len(p) // arrows)), len(p) - 1))
    size = heading_length(ax)
    q = ax.quiver(p[idx, 0], p[idx, 1], size * np.cos(h[idx]), size * np.sin(h[idx]), color=color, angles="xy", scale_units="xy",
                  scale=1.0, pivot="tail", width=0.0018, headwidth=5, headlength=6, alpha=0.85, zorder=5.5, label=_once(ax, "heading"))
    q.set_gid("heading")
    return q


def figure(size_px: tuple[int, int] = (1000, 800), dpi: int = 100, ncols: int = 1) -> tuple[Figure, list[Axes]]:
    plt = _pyplot()
    fig, axes = plt.subplots(1, ncols, figsize=(size_px[0] / dpi, size_px[1] / dpi), dpi=dpi, squeeze=False)
    return fig, list(axes[0])


def tight_layout(fig: Figure, rect: tuple[float, float, float, float] = (0.0, 0.0, 1.0, 1.0)) -> None:
    """``fig.tight_layout`` as a best effort: a picture too small for the map and its
    decorations keeps matplotlib's layout instead of warning."""
    import warnings

    with warnings.catch_warnings():
        warnings.filterwarnings("ignore", "Tight layout not applied", UserWarning)
        fig.tight_layout(rect=rect)


#: Where :func:`plot_plans` puts the legend: outside the map, to its right.
LEGEND_OUTSIDE: dict[str, Any] = dict(loc="upper left", bbox_to_anchor=(1.01, 1.0), borderaxespad=0.0, fontsize=8, framealpha=0.9)


def plot_plans(
    scenario: Scenario,
    results: Sequence[Run],
    field_planner: str | None = None,
    show_field: bool = False,
    size_px: tuple[int, int] | None = None,
    dpi: int = 100,
    title: str | None = None,
    ax: Axes | None = None,
) -> Figure:
    """One picture: the scenario, every result's path (its preset's colour and line style,
    :func:`draw_result`), optionally one planner's field with a colourbar naming it
    (``field_planner``, default the first result's), and for a scene with moving obstacles
    their tracks over the plans' time and their pose at its end (:func:`draw_moving`) with the
    robot's speed in the title. The legend is outside the map, to its right.

    ``size_px`` is the image size in pixels (default 1250 × 800: a 1000 × 800 map and room for
    the legend); with ``ax`` the picture is drawn into that axes of your own figure (``size_px``
    and ``dpi`` are then unused) and its figure is returned."""
    if ax is None:
        fig, (ax,) = figure(size_px or (1250, 800), dpi)
        own = True
    else:
        fig, own = ax.get_figure(root=True), False  # type: ignore[assignment]
    planner = field_planner or (results[0].planner if results else None)
    filled = draw_field(ax, scenario, planner) if show_field else None  # under the scene
    draw_scenario(ax, scenario)
    draw_moving(ax, scenario, plan_end_time(results))
    for i, r in enumerate(results):
        draw_result(ax, r, planner_color(r.planner, i), index=i, scenario=scenario)
    lines = [title or scenario.name]
    extra = [x for x in (speed_note(scenario, [r.planner for r in results]), f"field: {planner or DEFAULT_PRESET}" if show_field else "") if x]
    if extra:
        lines.append(", ".join(extra))
    ax.set_title(plain_text("\n".join(lines)), fontsize=10 if len(lines) > 1 else None)
    if show_field:
        field_colorbar(ax, filled, scenario, planner)
    ax.legend(**LEGEND_OUTSIDE)
    if own:
        tight_layout(fig)
    return fig


def save(fig: Figure, path: str, dpi: int = 100) -> None:
    """Write atomically; the format comes from the suffix (png, svg, pdf)."""
    from ._io import atomic_path

    with atomic_path(path) as tmp:
        fig.savefig(tmp, dpi=dpi)
    _pyplot().close(fig)


def plot_snapshots(
    scenario: Scenario,
    results: Sequence[Run],
    times: Sequence[float],
    size_px: tuple[int, int] = (1500, 520),
    dpi: int = 100,
) -> Figure:
    """Side-by-side snapshots at the given times, like the paper's Fig. 4 (a), (b), (c):
    obstacles in their poses then, the moving obstacles' tracks so far, and each robot's path
    up to that time (its preset's colour and line style). One legend under the panels; the
    robot's speed (step / time_step) in the title of a scene with moving obstacles."""
    fig, axes = figure(size_px, dpi, ncols=len(times))
    moving = scenario.moving
    for ax, t, letter in zip(axes, times, "abcdefghijklmnopqrstuvwxyz"):
        draw_scenario(ax, scenario, t)
        track_times = np.linspace(0.0, t, max(2, int(t / scenario.time_step) + 1))
        tracks = reference_tracks(scenario, moving, track_times)
        for i in moving:
            tr = tracks[i]
            ax.plot(tr[:, 0], tr[:, 1], ":", color=MOVING_FACE, lw=1.2, zorder=2)
        for j, r in enumerate(results):
            k = min(len(r.path) - 1, int(round(t / r.time_step)))
            col = planner_color(r.planner, j)
            ax.plot(r.path[: k + 1, 0], r.path[: k + 1, 1], planner_style(r.planner, j), color=col, lw=max(1.4, 3.0 - 1.0 * j), zorder=4 + 0.1 * j,
                    label=plain_text(f"{r.planner}: {r.status}") if ax is axes[0] else None)
            ax.plot(*r.path[k], marker="o", ms=7, color=col, mec="k", zorder=6, ls="none")
            if r.headings is not None:  # a non-holonomic robot's heading then, as in the animation
                (x, y), h, n = r.path[k], float(r.headings[k]), max(2.0 * scenario.robot_radius, heading_length(ax))
                ax.plot([x, x + n * np.cos(h)], [y, y + n * np.sin(h)], "-", color="k", lw=2.0, zorder=6.5, gid="heading")
        ax.set_title(plain_text(f"({letter}) t = {t:g} s"))
    # One legend for all panels, under them, where it covers no map.
    handles, labels = axes[0].get_legend_handles_labels()
    bottom = 0.0
    if handles:
        ncol = min(len(handles), 4)
        fig.legend(handles, labels, loc="lower center", ncol=ncol, fontsize=8, frameon=False)
        bottom = min(0.4, (-(-len(handles) // ncol) * 16 + 8) / size_px[1])
    note = speed_note(scenario, [r.planner for r in results])
    fig.suptitle(plain_text(scenario.name + (f": {note}" if note else "")))
    tight_layout(fig, rect=(0.0, bottom, 1.0, 1.0))
    return fig
