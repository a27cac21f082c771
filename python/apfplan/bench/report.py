"""``apfplan bench report``: plots and a markdown summary of a results file."""

from __future__ import annotations

import os
from pathlib import Path

from ..scenario import ScenarioError
from .sets import all_planners
from .store import read_rows
from .summary import _f, is_true, summarize, summary_markdown


def report(results: str | os.PathLike[str], outdir: str | os.PathLike[str]) -> Path:
    """Plots (success with intervals, length-ratio and compute-time box plots) and a markdown
    summary of a results file; returns the markdown path."""
    from ..plotting import _pyplot, save

    rows = read_rows(results)
    if not rows:
        raise ScenarioError(f"{results}: no rows")
    summary = summarize(rows)
    out = Path(outdir)
    out.mkdir(parents=True, exist_ok=True)
    plt = _pyplot()
    fams = sorted({s["family"] for s in summary})
    planners = [p for p in all_planners() if any(s["planner"] == p for s in summary)]
    planners += sorted({s["planner"] for s in summary} - set(planners))
    width = 0.8 / max(1, len(planners))
    fig, ax = plt.subplots(figsize=(max(8, 1.6 * len(fams) + 3), 4.5), dpi=100)
    for j, p in enumerate(planners):
        xs: list[float] = []
        ys: list[float] = []
        err: list[list[float]] = [[], []]
        for i, f in enumerate(fams):
            s = next((s for s in summary if s["planner"] == p and s["family"] == f), None)
            if s:
                xs.append(i + (j - len(planners) / 2 + 0.5) * width)
                ys.append(100 * s["success"])
                err[0].append(100 * (s["success"] - s["ci_low"]))
                err[1].append(100 * (s["ci_high"] - s["success"]))
        ax.bar(xs, ys, width, yerr=err, capsize=2, label=p)
    ax.set_xticks(range(len(fams)), fams)
    ax.set_ylabel("success rate (%) with Wilson 95 % CI")
    ax.set_ylim(0, 105)
    ax.legend(fontsize=7, ncol=3)
    fig.tight_layout()
    save(fig, str(out / "success.png"))
    for key, fname, ylabel, log in (("length_ratio", "length_ratio.png", "path length / optimum (reached runs)", False),
                                    ("compute_time_s", "compute_time.png", "compute time (s)", True)):
        # Room for every planner's label under every box (vertical, 7 pt: about 0.16 in each).
        per_family = max(3.0, 0.22 * len(planners) + 0.8)
        fig, axes = plt.subplots(1, len(fams), figsize=(max(8, per_family * len(fams)), 5.2), dpi=100, squeeze=False)
        for ax, f in zip(axes[0], fams):
            data, labels = [], []
            for p in planners:
                v = [_f(r[key]) for r in rows if r["planner"] == p and r["family"] == f
                     and (key != "length_ratio" or is_true(r["reached"]))]
                v = [x for x in v if x is not None and (not log or x > 0)]
                if v:
                    data.append(v)
                    labels.append(p)
            if data:
                ax.boxplot(data, showfliers=False)
                ax.set_xticks(range(1, len(labels) + 1), labels, rotation=90, fontsize=7)
            if log:
                ax.set_yscale("log")
            ax.set_title(f)
        axes[0][0].set_ylabel(ylabel)
        fig.tight_layout()
        save(fig, str(out / fname))
    md = out / "summary.md"
    from .._io import write_text

    write_text(md, summary_markdown(summary))
    return md
