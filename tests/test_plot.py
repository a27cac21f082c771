"""Pictures: ``apfplan plot`` / ``apfplan demo`` and the plotting API."""

from __future__ import annotations

import xml.etree.ElementTree as ET

import numpy as np
import pytest
from PIL import Image

import apfplan
from apfplan.plotting import PLANNER_COLORS, plot_plans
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
        assert img.size == (1000, 800)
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
        assert img.size == (1000, 800)
