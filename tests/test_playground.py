"""The browser playground (web/) in headless Chromium, driven by Playwright.

Skipped, with the reason, when Playwright, Debian's chromium (/usr/bin/chromium) or the wasm
build (web/apfplan.wasm, `make wasm`) is missing; `make test-browser` provides all three.
The screenshot goes to out/playground.png, and to docs/img/playground.png when that is
missing or APFPLAN_DOCS_SCREENSHOT=1.
"""

from __future__ import annotations

import json
import os
import shutil
import threading
from pathlib import Path

import numpy as np
import pytest

import apfplan
from apfplan.scenario import ScenarioError

ROOT = Path(__file__).resolve().parent.parent
WEB = ROOT / "web"
CHROMIUM = os.environ.get("APFPLAN_CHROMIUM", "/usr/bin/chromium")

sync_api = pytest.importorskip("playwright.sync_api", reason="playwright is not installed (pip install playwright; it is in the test extra)")

if not Path(CHROMIUM).exists() and not shutil.which("chromium"):
    pytest.skip(f"chromium not found at {CHROMIUM} (apt-get install chromium, or `make test-browser`)", allow_module_level=True)
if not (WEB / "apfplan.wasm").is_file():
    pytest.skip("web/apfplan.wasm is missing: build it with `make wasm` (or `make test-browser`)", allow_module_level=True)

from apfplan.playground import make_server  # noqa: E402


@pytest.fixture(scope="module")
def url():
    httpd = make_server(0, WEB)
    t = threading.Thread(target=httpd.serve_forever, daemon=True)
    t.start()
    yield f"http://127.0.0.1:{httpd.server_address[1]}/"
    httpd.shutdown()
    httpd.server_close()


@pytest.fixture(scope="module")
def browser():
    exe = CHROMIUM if Path(CHROMIUM).exists() else shutil.which("chromium")
    with sync_api.sync_playwright() as p:
        try:
            b = p.chromium.launch(executable_path=exe, args=["--no-sandbox", "--disable-gpu"])
        except Exception as e:  # a chromium that cannot start here
            pytest.skip(f"chromium ({exe}) does not start: {e}")
        yield b
        b.close()


class Page:
    """A loaded playground page that records console errors."""

    def __init__(self, browser, url: str, hash_: str = "") -> None:
        self.errors: list[str] = []
        self.page = browser.new_page(viewport={"width": 1400, "height": 860})
        self.page.on("console", lambda m: self.errors.append(m.text) if m.type == "error" else None)
        self.page.on("pageerror", lambda e: self.errors.append(str(e)))
        self.page.goto(url + hash_)
        self.page.wait_for_selector("body[data-ready='1']", timeout=20_000)

    def js(self, expr: str, arg=None):
        return self.page.evaluate(expr, arg)

    def plan(self) -> dict:
        return self.js("() => window.apfPlayground.state.plan")

    def close(self) -> None:
        self.page.close()


@pytest.fixture
def page(browser, url):
    p = Page(browser, url)
    yield p
    p.close()


def test_page_loads_without_console_errors(page):
    assert page.errors == []
    cat = page.js("() => window.apfPlayground.state.catalog")
    assert set(cat["scenes"]) >= {"paper-fig3", "paper-fig4", "u-trap"}
    # The core's own catalogue, the same as the Python package's.
    assert cat["statuses"] == apfplan.catalogue.CATALOGUE["statuses"]
    assert cat["presets"] == apfplan.catalogue.CATALOGUE["presets"] and cat["default_preset"] == apfplan.DEFAULT_PRESET
    assert "paper-fig3 with paper: reached" in page.page.inner_text("#status")
    assert page.page.is_hidden("#error")


@pytest.mark.parametrize("preset,status", [("traditional", "local_minimum"), ("paper", "reached")])
def test_paper_fig3_same_numbers_as_python(page, preset, status):
    page.js("(p) => window.apfPlayground.setPreset(p)", preset)
    r = page.plan()
    py = apfplan.plan(apfplan.load("paper-fig3"), planner=preset)
    assert r["status"] == py.status == status
    assert r["steps"] == py.steps
    assert r["path_length"] == pytest.approx(py.path_length, abs=1e-9)
    text = page.page.inner_text("#status")
    assert f"paper-fig3 with {preset}: {status}" in text
    assert f"steps {py.steps}, path length {py.path_length:.2f}, min clearance {py.min_clearance:.2f}, " in text
    assert f"distance to goal {py.final_goal_distance:.2f}, escapes {len(py.escapes)}, " in text


def test_dragging_an_obstacle_changes_the_path(page):
    page.js("() => window.apfPlayground.setPreset('traditional')")
    before = page.plan()
    # The funnel's left triangle (obstacle 0): grab its centroid and drag it up and left.
    cx, cy = np.mean(apfplan.load("paper-fig3").obstacle_geometry()[0][1], axis=0)
    x, y = page.js("([x, y]) => window.apfPlayground.toScreen(x, y)", [float(cx), float(cy)])
    m = page.page.mouse
    m.move(x, y)
    m.down()
    for k in range(1, 11):
        m.move(x - 4 * k, y - 5 * k)
    m.up()
    page.page.wait_for_timeout(100)
    after = page.plan()
    spec = page.js("() => window.apfPlayground.state.spec")
    assert spec["obstacles"][0]["vertices"] != apfplan.load("paper-fig3").to_dict()["obstacles"][0]["vertices"]
    assert after["path"] != before["path"]
    assert page.errors == []


def test_broken_yaml_shows_the_cores_error_with_its_line(page, tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text("version: 1\nworkspace: {bounds: [[0, 0], [10, 10]]}\nrobot: {start: [1, 1], goal: [9, 9]}\nobstacles:\n"
                   "  - {shape: circle, center: [5, 5], radius: 1}\n  - {shape: polygon, vertices: [[2, 2], [3, 3]]}\n")
    with pytest.raises(ScenarioError) as e:
        apfplan.load(str(bad))
    py_msg = str(e.value)
    page.page.set_input_files("#file", str(bad))
    page.page.wait_for_selector("#error:not(.hidden)")
    shown = page.page.inner_text("#error")
    assert shown == f"apfplan: error: bad.yaml:{py_msg.split(':', 2)[1]}:{py_msg.split(':', 2)[2]}"
    assert shown.startswith("apfplan: error: bad.yaml:6: obstacles[1].vertices: ")
    # the previous scene stays loaded and planned
    assert page.plan()["status"] == "reached"


def test_share_link_restores_the_same_scene(page, browser, url):
    page.js("() => window.apfPlayground.loadScene('u-trap')")
    page.js("() => window.apfPlayground.setPreset('paper+boundary')")
    page.js("""() => { const i = document.getElementById('sl-step'); i.value = 0.2; i.dispatchEvent(new Event('input')); }""")
    page.page.wait_for_timeout(100)
    link = page.js("() => window.apfPlayground.shareLink()")
    a = page.js("() => { const S = window.apfPlayground.state; return {spec: S.spec, preset: S.preset, overrides: S.overrides, plan: S.plan}; }")
    assert a["overrides"]["step"] > 0
    other = Page(browser, url, link[len(url):])
    try:
        b = other.js("() => { const S = window.apfPlayground.state; return {spec: S.spec, preset: S.preset, overrides: S.overrides, plan: S.plan}; }")
        assert other.errors == []
    finally:
        other.close()
    assert b["spec"] == a["spec"] and b["preset"] == "paper+boundary" and b["overrides"] == a["overrides"]
    assert b["plan"]["steps"] == a["plan"]["steps"] and b["plan"]["path"] == a["plan"]["path"]


def test_saved_yaml_loads_in_python_with_the_same_plan(page):
    page.js("() => window.apfPlayground.setPreset('traditional')")
    yaml = page.js("() => window.apfPlayground.saveYaml()")
    sc = apfplan.Scenario.from_text(yaml, source="saved.yaml")
    py = apfplan.plan(sc)  # the saved planner section says traditional
    assert py.status == page.plan()["status"] == "local_minimum"
    assert py.steps == page.plan()["steps"]


def test_screenshot(page):
    page.page.wait_for_timeout(300)  # the status line's timing
    out = ROOT / "out"
    out.mkdir(exist_ok=True)
    page.page.screenshot(path=str(out / "playground.png"))
    docs = ROOT / "docs" / "img" / "playground.png"
    if not docs.exists() or os.environ.get("APFPLAN_DOCS_SCREENSHOT") == "1":
        shutil.copyfile(out / "playground.png", docs)
    assert (out / "playground.png").stat().st_size > 10_000


def test_browser_and_python_plans_are_identical_on_every_static_scene(page):
    """Every preset on every bundled static scene: status and steps identical, paths to 1e-9."""
    names = [n for n in apfplan.scenario.bundled_names() if not apfplan.load(n).moving and n in page.js("() => window.apfPlayground.state.catalog.scenes")]
    assert len(names) >= 6
    presets = [n for n, _ in apfplan.presets()]
    web = page.js(
        """([names, presets]) => { const a = window.apfPlayground.state.apf, out = {};
            for (const n of names) { a.loadScenario(a.scene(n));
              for (const p of presets) { const r = a.plan(p); out[n + "/" + p] = [r.status, r.steps, r.path]; } }
            return out; }""",
        [names, presets],
    )
    for n in names:
        sc = apfplan.load(n)
        for p in presets:
            py = apfplan.plan(sc, planner=p)
            status, steps, path = web[f"{n}/{p}"]
            assert (status, steps) == (py.status, py.steps), f"{n} with {p}"
            np.testing.assert_allclose(np.array(path), py.path, rtol=0, atol=1e-9, err_msg=f"{n} with {p}")


def test_browser_and_python_plans_are_identical_on_the_moving_scenes_too(page):
    maps = apfplan.scenario.bundled_map_names()  # (those fetch their map files: the office test below)
    scenes = page.js("() => window.apfPlayground.state.catalog.scenes")
    names = [n for n in apfplan.scenario.bundled_names() if apfplan.load(n).moving and n not in maps and n in scenes]
    assert names
    web = page.js(
        """(names) => { const a = window.apfPlayground.state.apf, out = {};
            for (const n of names) { a.loadScenario(a.scene(n));
              for (const p of ["traditional", "paper", "paper+boundary"]) out[n + "/" + p] = a.plan(p); }
            return out; }""",
        names,
    )
    for key, r in web.items():
        n, p = key.split("/", 1)
        py = apfplan.plan(apfplan.load(n), planner=p)
        assert (r["status"], r["steps"], len(r["escapes"])) == (py.status, py.steps, len(py.escapes)), key
        np.testing.assert_allclose(np.array(r["path"]), py.path, rtol=0, atol=1e-9, err_msg=key)
        assert r["path_length"] == pytest.approx(py.path_length, abs=1e-9) and r["min_clearance"] == pytest.approx(py.min_clearance, abs=1e-9)


@pytest.mark.parametrize("name,t", [("paper-fig3", 0.0), ("paper-fig4", 12.5)])
def test_browser_field_is_the_python_field(page, name, t):
    nx, ny = 40, 32
    h = page.js(
        """([n, nx, ny, t]) => { const a = window.apfPlayground.state.apf; a.loadScenario(a.scene(n));
            const f = a.field(nx, ny, t, "paper", {repulsive: {gain: 9e4}}); return {lo: f.lo, hi: f.hi, data: Array.from(f.data)}; }""",
        [name, nx, ny, t],
    )
    (x0, y0), (x1, y1) = h["lo"], h["hi"]
    xs = x0 + (np.arange(nx) + 0.5) * (x1 - x0) / nx
    ys = y0 + (np.arange(ny) + 0.5) * (y1 - y0) / ny
    pts = np.array([[x, y] for y in ys for x in xs])
    sc = apfplan.load(name)
    u = apfplan.potential(sc, pts, planner="paper", t=t, repulsive={"gain": 9e4})
    f = apfplan.force(sc, pts, planner="paper", t=t, repulsive={"gain": 9e4})
    data = np.array(h["data"], dtype=float).reshape(-1, 3)
    finite = np.isfinite(u)
    np.testing.assert_allclose(data[finite, 0], u[finite], rtol=1e-12, atol=1e-9)
    np.testing.assert_allclose(data[finite, 1:], f[finite], rtol=1e-12, atol=1e-9)


def test_a_broken_share_link_says_so_over_the_default_scene(browser, url):
    p = Page(browser, url, "#s=not-base64-json")
    try:
        assert p.page.inner_text("#error").startswith("apfplan: error: share link: cannot read the scene")
        assert p.plan()["status"] == "reached"  # paper-fig3 with paper
    finally:
        p.close()


UNICYCLE = {"kinematics": "diff-drive", "max_speed": 1.5, "max_yaw_rate": 60.0, "max_accel": 1.5, "max_yaw_accel": 90.0}


def _same_plan(r: dict, py, what: str) -> None:
    assert (r["status"], r["steps"], len(r["escapes"])) == (py.status, py.steps, len(py.escapes)), what
    np.testing.assert_allclose(np.array(r["path"]), py.path, rtol=0, atol=1e-9, err_msg=what)
    assert r["path_length"] == pytest.approx(py.path_length, abs=1e-9), what
    if py.headings is None:
        assert r["headings"] == [], what
    else:
        np.testing.assert_allclose(np.array(r["headings"]), py.headings, rtol=0, atol=1e-9, err_msg=what)


@pytest.mark.parametrize("preset", ["traditional", "paper", "paper+boundary"])
def test_a_diff_drive_scene_plans_as_python_with_its_headings_drawn(page, preset):
    d = apfplan.load("paper-fig3").to_dict()
    d["robot"].update(UNICYCLE)
    text = json.dumps(d)
    assert page.js("(t) => window.apfPlayground.loadText(t, 'unicycle.json')", text)
    page.js("(p) => window.apfPlayground.setPreset(p)", preset)
    r = page.plan()
    py = apfplan.plan(apfplan.Scenario.from_text(text, source="unicycle.json"), planner=preset)
    assert py.headings is not None
    _same_plan(r, py, preset)
    assert page.page.input_value("#kinematics") == "diff-drive"
    assert page.js("() => window.apfPlayground.state.headingArrows") >= 10
    assert page.errors == []


def test_the_kinematics_picker_switches_the_robot(page):
    page.page.select_option("#kinematics", "diff-drive")
    page.page.wait_for_timeout(150)
    assert page.js("() => window.apfPlayground.state.spec.robot.kinematics") == "diff-drive"
    unicycle = apfplan.load("paper-fig3").with_settings(["robot.kinematics=diff-drive"])
    _same_plan(page.plan(), apfplan.plan(unicycle, planner="paper"), "picked diff-drive")
    assert page.js("() => window.apfPlayground.state.headingArrows") >= 10
    assert "$ apfplan plan paper-fig3 --planner paper --set robot.kinematics=diff-drive" in page.page.inner_text("#status")
    # back to holonomic: the scene's own plan, no headings
    page.page.select_option("#kinematics", "holonomic")
    page.page.wait_for_timeout(150)
    assert "kinematics" not in page.js("() => window.apfPlayground.state.spec.robot")
    _same_plan(page.plan(), apfplan.plan(apfplan.load("paper-fig3"), planner="paper"), "picked holonomic")
    assert page.js("() => window.apfPlayground.state.headingArrows") == 0
    assert page.errors == []


def test_the_office_map_scene_fetches_its_map_and_plans_as_python(page):
    """office-map: `map: {file: office.yaml}` (a ROS map and its PGM image, fetched from web/maps/)."""
    assert "office-map" in page.js("() => window.apfPlayground.state.catalog.scenes")
    assert page.js("() => window.apfPlayground.loadScene('office-map')") is True
    assert page.js("() => [...window.apfPlayground.state.apf.files.keys()].sort()") == ["office.pgm", "office.yaml"]
    m = page.js("() => window.apfPlayground.state.desc.map")
    grid = apfplan.load("office-map").map_info
    assert (m["width"], m["height"]) == (grid.width, grid.height) and m["cells"].count("1") > 0
    for preset in ["traditional", "paper", "paper+boundary"]:
        page.js("(p) => window.apfPlayground.setPreset(p)", preset)
        _same_plan(page.plan(), apfplan.plan(apfplan.load("office-map"), planner=preset), f"office-map with {preset}")
    assert "office-map with paper+boundary: " in page.page.inner_text("#status")
    # an edit re-loads the scene from its spec: the map files are still there
    page.js("() => window.apfPlayground.update({plan: true})")
    assert page.page.is_hidden("#error") and page.errors == []
