"""Hardening: bad input gives exactly one line on stderr and exit 2, no traceback; nothing the
user wrote is overwritten; outputs are atomic; no NaN or infinity in any output; files that
are not regular files are refused before they are read; sweeps lock and resume exactly."""

from __future__ import annotations

import json
import math
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest

import apfplan
from apfplan import bench
from apfplan.scenario import bundled_map_dir
from conftest import GOOD_YAML, assert_usage_error, run

BIG = str(2**70)
PLANNERS = ["traditional", "astar"]


# --------------------------------------------------------------------------------------------
# argument bounds and messages
# --------------------------------------------------------------------------------------------
@pytest.mark.parametrize(("args", "needle"), [
    (("bench", "lattice", "--count", "2", "--jobs", "1e20"), "--jobs"),
    (("bench", "lattice", "--count", "2", "--jobs", BIG), "--jobs must be from 0 to 256"),
    (("bench", "lattice", "--count", "2", "--jobs", "257"), "--jobs must be from 0 to 256"),
    (("scen", "rooms-64", "--jobs", BIG), "--jobs must be from 0 to 256"),
    (("generate", "lattice", "--count", BIG, "-o", "{tmp}/g"), "--count must be from 1 to 1000000"),
    (("bench", "lattice", "--count", str(10**6 + 1)), "--count must be from 1 to 1000000"),
    (("map", "polygons", "office", "--max-vertices", BIG, "-o", "{tmp}/p.yaml"), "--max-vertices must be from 4"),
    (("plot", "paper-fig4", "--at", "1e308", "-o", "{tmp}/x.png"), "--at takes times from 0 to"),
    (("plot", "paper-fig4", "--at", "nan", "-o", "{tmp}/x.png"), "--at"),
    (("bench", "lattice", "--count", "2", "--dask", "local:abc"), "--dask local:N takes a number of workers"),
    (("bench", "lattice", "--count", "2", "--dask", "local:0"), "--dask local:N takes 1 to 256 workers"),
    (("scen", "rooms-64", "--limit", "0"), "--limit"),
])
def test_bounded_arguments_fail_in_one_line(capsys, tmp_path, args, needle):
    line = assert_usage_error(*run(capsys, *(a.format(tmp=tmp_path) for a in args)))
    assert needle in line
    assert "internal error" not in line and "OverflowError" not in line and "invalid literal" not in line
    assert not (tmp_path / "g").exists()


def test_dask_worker_count_is_checked_in_the_library_too():
    with pytest.raises(apfplan.ScenarioError, match="1 to 256"):
        bench.dask_workers("local:0")
    with pytest.raises(apfplan.ScenarioError, match="number of workers"):
        bench.dask_workers("local:abc")
    assert bench.dask_workers("local:3") == 3 and bench.dask_workers("tcp://h:8786") is None


def test_animate_with_an_overflowing_clock_is_a_named_error(capsys, tmp_path):
    out = tmp_path / "x.gif"
    line = assert_usage_error(*run(capsys, "animate", "paper-fig3", "--set", "time_step=1e308", "-o", out))
    assert "time_step" in line and "NaN" not in line
    assert not out.exists()


def test_binary_results_file_names_the_file_and_line(capsys, tmp_path):
    p = tmp_path / "bin.csv"
    p.write_bytes(",".join(bench.COLUMNS).encode() + b"\r\n\xff\xfe\xfd,1\r\n")
    line = assert_usage_error(*run(capsys, "bench", "report", p, "-o", tmp_path / "rep"))
    assert f"{p}:2:" in line and "UTF-8" in line and "codec" not in line


def test_unwritable_output_directory_names_the_real_output(capsys, tmp_path, monkeypatch):
    import tempfile

    def denied(*a, **k):
        raise PermissionError(13, "Permission denied", str(tmp_path / ".p.abc123.json"))

    monkeypatch.setattr(tempfile, "mkstemp", denied)
    out = tmp_path / "p.json"
    line = assert_usage_error(*run(capsys, "plan", "paper-fig3", "-o", out))
    assert line == f"apfplan: error: {out}: Permission denied"


def test_newline_and_control_characters_are_escaped(capsys, tmp_path, write):
    line = assert_usage_error(*run(capsys, "plan", tmp_path / "bad\nname.yaml"))
    assert "bad\\nname.yaml" in line
    evil = write("evil.yaml", GOOD_YAML.replace("name: probe", 'name: "evil\\e[31mred\\nline"'))
    rc, out, err = run(capsys, "plan", evil)
    assert rc == 0 and "\x1b" not in out and "evil\\x1b[31mred\\nline" in out
    rc, out, err = run(capsys, "validate", evil)
    assert rc == 0 and out.count("\n") == 1 and "\x1b" not in out


def _cli(*args: str, env: dict | None = None, **kw) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "apfplan", *args], capture_output=True, env={**os.environ, **(env or {})}, **kw)


def test_ascii_terminal_keeps_a_finished_result(tmp_path):
    out = tmp_path / "r.csv"
    p = _cli("bench", "lattice", "--count", "2", "-p", "astar", "-o", str(out), env={"PYTHONIOENCODING": "ascii"})
    assert p.returncode == 0, p.stderr
    assert b"rows in" in p.stdout and len(bench.read_rows(out)) == 2
    p = _cli("scen", "rooms-64", "--limit", "2", env={"PYTHONIOENCODING": "ascii"})
    assert p.returncode == 0, p.stderr


def test_closed_pipe_exits_quietly():
    # `true` exits long before the interpreter has started and planned: the write meets a
    # closed pipe (EPIPE), as `... | head` does with a long output.
    p = subprocess.run(f"'{sys.executable}' -m apfplan plan paper-fig3 --json | true; exit ${{PIPESTATUS[0]}}",
                       shell=True, executable="/bin/bash", capture_output=True, text=True)
    assert p.returncode == 141, p
    assert p.stderr == ""
    p = subprocess.run(f"'{sys.executable}' -m apfplan examples --planners | head -n 1 >/dev/null",
                       shell=True, executable="/bin/bash", capture_output=True, text=True)
    assert "Broken pipe" not in p.stderr and "Traceback" not in p.stderr


# --------------------------------------------------------------------------------------------
# files that are not files
# --------------------------------------------------------------------------------------------
@pytest.mark.parametrize("command", [("scen", "{f}"), ("bench", "report", "{f}", "-o", "{tmp}/rep"), ("plan", "{f}"),
                                     ("validate", "{f}")])
def test_a_fifo_is_refused_without_blocking(capsys, tmp_path, command):
    fifo = tmp_path / "fifo"
    os.mkfifo(fifo)
    t = time.monotonic()
    line = assert_usage_error(*run(capsys, *(a.format(f=fifo, tmp=tmp_path) for a in command)))
    assert time.monotonic() - t < 10
    assert f"{fifo}: not a regular file" in line


def test_dev_zero_is_refused_before_reading(capsys):
    line = assert_usage_error(*run(capsys, "scen", "/dev/zero"))
    assert "/dev/zero: not a regular file" in line


def test_oversized_input_is_refused(tmp_path, monkeypatch):
    from apfplan import _io

    p = tmp_path / "big.yaml"
    p.write_text(GOOD_YAML)
    monkeypatch.setattr(_io, "MAX_INPUT_BYTES", 10)
    with pytest.raises(apfplan.ScenarioError, match="larger than the 10-byte limit"):
        apfplan.load(p)


def test_resuming_from_a_fifo_is_refused(capsys, tmp_path):
    fifo = tmp_path / "r.csv"
    os.mkfifo(fifo)
    line = assert_usage_error(*run(capsys, "bench", "lattice", "--count", "1", "-p", "astar", "-o", fifo, "--resume"))
    assert "not a regular file" in line


# --------------------------------------------------------------------------------------------
# outputs never replace inputs; symlinks; signals
# --------------------------------------------------------------------------------------------
def _ros_map_with_png(tmp_path: Path) -> Path:
    from PIL import Image

    img = np.full((40, 60), 254, dtype=np.uint8)
    img[15:25, 25:35] = 0
    Image.fromarray(img).save(tmp_path / "m.png")
    y = tmp_path / "m.yaml"
    y.write_text("image: m.png\nresolution: 0.1\norigin: [0.0, 0.0, 0.0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n")
    return y


def test_plot_refuses_to_overwrite_the_maps_image(capsys, tmp_path):
    y = _ros_map_with_png(tmp_path)
    before = (tmp_path / "m.png").read_bytes()
    line = assert_usage_error(*run(capsys, "plot", y, "--start", "0.5,0.5", "--goal", "5.5,3.5", "-o", tmp_path / "m.png"))
    assert "is an input of this run" in line
    assert (tmp_path / "m.png").read_bytes() == before
    # the same through a scenario that refers to the map, and through another spelling of the path
    sc = tmp_path / "s.yaml"
    sc.write_text("version: 1\nmap: {file: m.yaml}\nrobot: {start: [0.5, 0.5], goal: [5.5, 3.5], radius: 0.05}\n")
    line = assert_usage_error(*run(capsys, "plot", sc, "-o", tmp_path / "sub" / ".." / "m.png"))
    assert "is an input of this run" in line
    assert (tmp_path / "m.png").read_bytes() == before


def test_map_polygons_refuses_its_own_input(capsys, tmp_path):
    y = _ros_map_with_png(tmp_path)
    before = y.read_text()
    line = assert_usage_error(*run(capsys, "map", "polygons", y, "-o", y))
    assert "is an input of this run" in line and y.read_text() == before
    link = tmp_path / "alias.yaml"
    link.symlink_to(y)
    assert "is an input of this run" in assert_usage_error(*run(capsys, "map", "polygons", y, "-o", link))
    assert y.read_text() == before


def test_output_through_a_symlink_writes_the_target_and_keeps_its_mode(capsys, tmp_path):
    target = tmp_path / "real.json"
    target.write_text("{}")
    target.chmod(0o600)
    link = tmp_path / "link.json"
    link.symlink_to(target)
    rc, out, err = run(capsys, "plan", "paper-fig3", "-o", link)
    assert rc == 0, err
    assert link.is_symlink() and os.readlink(link) == str(target)
    assert json.loads(target.read_text())["status"] == "reached"
    assert (target.stat().st_mode & 0o777) == 0o600


def test_sigterm_during_animate_removes_the_temporary_file(tmp_path):
    out = tmp_path / "long.gif"
    p = subprocess.Popen([sys.executable, "-m", "apfplan", "animate", "paper-fig4", "--fps", "60", "--duration", "600",
                          "--size", "320x240", "-o", str(out)], stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    try:
        deadline = time.monotonic() + 60
        while not any(f.name.startswith(".long.") for f in tmp_path.iterdir()):
            assert p.poll() is None, p.communicate()
            assert time.monotonic() < deadline
            time.sleep(0.05)
        p.send_signal(signal.SIGTERM)
        so, se = p.communicate(timeout=60)
    finally:
        if p.poll() is None:
            p.kill()
    assert p.returncode == 128 + signal.SIGTERM, se.decode()
    assert se.decode().strip() == "apfplan: error: terminated"
    assert list(tmp_path.iterdir()) == []


@pytest.mark.parametrize("made_of_it", ["TypeError", "ValueError", "swallowed"])
def test_sigterm_that_interrupted_code_turned_into_another_error_is_still_a_termination(capsys, monkeypatch, made_of_it):
    # The handler's exception can surface as what a C extension's callback made of it (a
    # TypeError from a type caster, say), or not at all (a finaliser swallows it).
    from apfplan.cli import plan as plan_command

    def interrupted(args):
        try:
            os.kill(os.getpid(), signal.SIGTERM)
            time.sleep(5)
        except BaseException:
            if made_of_it == "TypeError":
                raise TypeError("incompatible function arguments") from None
            if made_of_it == "ValueError":
                raise ValueError("a value error") from None
        return 0

    monkeypatch.setattr(plan_command, "run", interrupted)
    rc, out, err = run(capsys, "plan", "paper-fig3")
    assert rc == 128 + signal.SIGTERM
    assert err.strip() == "apfplan: error: terminated"
    assert signal.getsignal(signal.SIGTERM) is signal.SIG_DFL  # the handler is put back


# --------------------------------------------------------------------------------------------
# resume and concurrency
# --------------------------------------------------------------------------------------------
@pytest.fixture(scope="module")
def items():
    return bench.resolve_sets(["narrow-gap"], count=3, seed=1)


def _key(rows) -> list[tuple]:
    keep = [c for c in bench.COLUMNS if c not in bench.TIMING_COLUMNS]
    return sorted(tuple(str(r[c]) for c in keep) for r in rows)


@pytest.fixture(scope="module")
def full(items, tmp_path_factory):
    out = tmp_path_factory.mktemp("full") / "full.csv"
    bench.sweep(items, PLANNERS, out)
    return out


def test_resume_after_a_row_cut_mid_line(items, full, tmp_path):
    out = tmp_path / "r.csv"
    data = full.read_bytes()
    out.write_bytes(data[:-9])  # the last row lost its end
    result = bench.sweep(items, PLANNERS, out, resume=True)
    assert _key(result.rows) == _key(bench.read_rows(full))
    assert _key(bench.read_rows(out)) == _key(bench.read_rows(full))
    lines = out.read_bytes().split(b"\r\n")
    assert lines[-1] == b"" and all(line.count(b",") >= len(bench.COLUMNS) - 1 for line in lines[:-1])


def test_resume_after_a_cut_header_and_of_an_empty_file(items, full, tmp_path):
    for data in (b"", b"scenario,fam"):
        out = tmp_path / "r.csv"
        out.write_bytes(data)
        bench.sweep(items, PLANNERS, out, resume=True)
        assert _key(bench.read_rows(out)) == _key(bench.read_rows(full))
        out.unlink()


@pytest.mark.parametrize(("damage", "needle"), [
    (lambda d: d.replace(b"\r\n", b"\r\n\x00\x00\r\n", 1), ":2: a NUL byte"),
    (lambda d: b"a,b,c\r\n" + d.split(b"\r\n", 1)[1], ":1: not an apfplan results file"),
    (lambda d: d + b"x,y\r\n", "a row of 2 fields"),
])
def test_resume_refuses_a_damaged_results_file(capsys, full, tmp_path, damage, needle):
    out = tmp_path / "r.csv"
    out.write_bytes(damage(full.read_bytes()))
    before = out.read_bytes()
    line = assert_usage_error(*run(capsys, "bench", "narrow-gap", "--count", "3", "--seed", "1", "-p", "traditional,astar",
                                   "-o", out, "--resume"))
    assert needle in line
    assert out.read_bytes() == before


def test_a_second_sweep_on_the_same_output_is_refused(capsys, items, tmp_path):
    out = tmp_path / "r.csv"
    store = bench.ResultsStore(out)
    try:
        line = assert_usage_error(*run(capsys, "bench", "narrow-gap", "--count", "1", "-p", "astar", "-o", out, "--resume"))
        assert "another sweep is writing" in line
        line = assert_usage_error(*run(capsys, "bench", "narrow-gap", "--count", "1", "-p", "astar", "-o", out))
        assert "exists" in line
    finally:
        store.close()
    assert out.read_bytes() == ",".join(bench.COLUMNS).encode() + b"\r\n"


def test_two_concurrent_sweeps_do_not_both_write(tmp_path):
    out = tmp_path / "same.csv"
    cmd = [sys.executable, "-m", "apfplan", "bench", "narrow-gap", "--count", "40", "-p", "traditional,astar", "-o", str(out)]
    a, b = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE), subprocess.Popen(cmd, stdout=subprocess.PIPE,
                                                                                                   stderr=subprocess.PIPE)
    (_, ae), (_, be) = a.communicate(timeout=300), b.communicate(timeout=300)
    codes = sorted([a.returncode, b.returncode])
    assert codes == [0, 2], (ae, be)
    rows = bench.read_rows(out)
    assert len(rows) == 80 and len({(r["scenario"], r["planner"]) for r in rows}) == 80


def test_parquet_has_typed_columns_and_resumes(items, full, tmp_path):
    pa = pytest.importorskip("pyarrow")
    pq = pytest.importorskip("pyarrow.parquet")
    pd = pytest.importorskip("pandas")
    out = tmp_path / "r.parquet"
    bench.sweep(items, PLANNERS, out)
    schema = pq.read_schema(out)
    assert schema.field("reached").type == pa.bool_() and schema.field("collision").type == pa.bool_()
    for c in ("seed", "index", "steps", "escapes"):
        assert schema.field(c).type == pa.int64(), c
    for c in ("path_length", "optimal_length", "compute_time_s", "length_ratio", "min_clearance"):
        assert schema.field(c).type == pa.float64(), c
    frame, csv_frame = pd.read_parquet(out), pd.read_csv(full)
    assert list(frame.columns) == list(csv_frame.columns)
    for c in frame.columns:
        assert frame[c].dtype == csv_frame[c].dtype or (c == "params"), (c, frame[c].dtype, csv_frame[c].dtype)
    assert _key(bench.read_rows(out)) == _key(bench.read_rows(full))
    # resume of a complete Parquet file: nothing to run, the rows kept
    again = bench.sweep(items, PLANNERS, out, resume=True, progress=lambda d, n: pytest.fail("ran"))
    assert _key(again.rows) == _key(bench.read_rows(full))


def test_no_nan_in_csv_output(items, full):
    text = full.read_text()
    assert "nan" not in text.lower() and "inf" not in text.lower().replace("influence", "")


# --------------------------------------------------------------------------------------------
# maps and bundled names
# --------------------------------------------------------------------------------------------
def test_scen_on_a_ros_map(capsys, tmp_path):
    _ros_map_with_png(tmp_path)
    scen = tmp_path / "m.scen"
    scen.write_text("version 1\n0\tm.yaml\t60\t40\t2\t37\t55\t3\t60.0\n")
    rc, out, err = run(capsys, "scen", scen, "-p", "paper,astar", "-o", tmp_path / "r.csv")
    assert rc == 0, err
    rows = bench.read_rows(tmp_path / "r.csv")
    assert {r["planner"] for r in rows} == {"paper", "astar"}
    assert all(r["status"] == "reached" for r in rows)
    # start at the cell centre: origin + (x + 0.5, H - y - 0.5) * resolution
    sc = apfplan.maps.scen_scenarios(scen, apfplan.maps.read_scen(scen))[0]
    assert np.allclose(sc.start, [0.25, 0.25]) and np.allclose(sc.goal, [5.55, 3.65])


@pytest.mark.parametrize("name", ["../../../../../../../../tmp/x", "maps/../paper-fig3", "..", ".hidden", "a\\b"])
def test_bundled_names_are_names(name, tmp_path):
    with pytest.raises(apfplan.ScenarioError, match="no such file|is a directory"):
        apfplan.load(name)


def test_traversal_does_not_load_an_arbitrary_file(tmp_path, monkeypatch):
    secret = tmp_path / "base.yaml"
    secret.write_text(GOOD_YAML)
    root = Path(apfplan.__file__).parent / "scenarios"
    rel = os.path.relpath(tmp_path / "base", root)
    monkeypatch.chdir(bundled_map_dir())  # rel does not resolve from here
    with pytest.raises(apfplan.ScenarioError):
        apfplan.load(rel)


def test_bundled_maps_by_name_from_any_folder(capsys, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    assert run(capsys, "plot", "office-map", "-o", "o.png")[0] == 0
    assert run(capsys, "plot", "office", "--start", "0.5,0.6", "--goal", "8.5,6.2", "-o", "p.png")[0] == 0
    rc, out, err = run(capsys, "scen", "rooms-64", "--limit", "2")
    assert rc == 0, err
    rc, out, err = run(capsys, "map", "polygons", "office", "-o", "poly.yaml")
    assert rc == 0, err
    assert (tmp_path / "poly.yaml").exists()
    assert run(capsys, "validate", "rooms-64")[0] == 0


def test_examples_lists_the_bundled_files_with_paths(capsys):
    rc, out, err = run(capsys, "examples")
    assert rc == 0
    for n in apfplan.bundled_names():
        assert n in out
    assert "office-map" in apfplan.bundled_names()
    for name in ("office", "rooms-64"):
        assert name in out
    assert str(bundled_map_dir()) in out.replace("\n", "")


@pytest.mark.parametrize("form", [["--start", "-0.5,-0.5"], ["--start=-0.5,-0.5"], ["--start", "[-0.5, -0.5]"]])
def test_negative_coordinates_as_typed(capsys, tmp_path, form):
    sc = tmp_path / "neg.yaml"
    sc.write_text(GOOD_YAML.replace("[[0, 0], [100, 60]]", "[[-10, -10], [100, 60]]"))
    rc, out, err = run(capsys, "plan", sc, *form, "--goal", "-1,-2", "--json")
    assert rc == 0, err
    assert json.loads(out)["status"] == "reached"


# --------------------------------------------------------------------------------------------
# Python API
# --------------------------------------------------------------------------------------------
def test_plan_accepts_a_name_or_a_path(tmp_path):
    r = apfplan.plan("paper-fig3", planner="paper")
    assert r.reached and r.scenario == "paper-fig3" and r.to_dict()["scenario"] == "paper-fig3"
    p = tmp_path / "s.yaml"
    p.write_text(GOOD_YAML)
    assert apfplan.plan(p).scenario == "probe"
    with pytest.raises(TypeError, match="Scenario, a scenario file or a bundled name"):
        apfplan.plan(42)  # type: ignore[arg-type]
    with pytest.raises(TypeError):
        apfplan.plan("paper-fig3", "paper")  # type: ignore[misc]
    with pytest.raises(TypeError, match="planner must be"):
        apfplan.plan("paper-fig3", planner=3)  # type: ignore[arg-type]


def test_flat_bounds_are_a_clear_type_error():
    with pytest.raises(TypeError, match=r"bounds must be \[\[x_min, y_min\], \[x_max, y_max\]\]"):
        apfplan.Scenario(bounds=[0, 0, 10, 10], start=[1, 1], goal=[9, 9])
    with pytest.raises(TypeError, match="bounds"):
        apfplan.Scenario(bounds=5, start=[1, 1], goal=[9, 9])


def test_results_frame_is_typed():
    pd = pytest.importorskip("pandas")
    plans = apfplan.plan_many(["paper-fig3", "u-trap"], planner="traditional")
    df = apfplan.results_frame(plans)
    assert isinstance(df, pd.DataFrame) and list(df["scenario"]) == ["paper-fig3", "u-trap"]
    assert df["reached"].dtype == bool and df["steps"].dtype == np.int64 and df["path_length"].dtype == np.float64
    assert list(apfplan.results_frame(plans, names=["a", "b"])["scenario"]) == ["a", "b"]
    with pytest.raises(ValueError, match="names"):
        apfplan.results_frame(plans, names=["a"])


def test_typed_results():
    sc = apfplan.load("office-map")
    info = sc.map_info
    assert isinstance(info, apfplan.MapInfo) and info.width == 220 and info.origin == (-1.0, -0.5)
    with pytest.raises(AttributeError):
        info.width = 3  # type: ignore[misc]
    g = apfplan.load("paper-fig3").obstacles_at(0.0)[0]
    assert isinstance(g, apfplan.PolygonGeometry) and g.kind == g[0] == "polygon"
    fig4 = apfplan.load("paper-fig4")
    assert any(isinstance(g, apfplan.CircleGeometry) and g.radius > 0 for g in fig4.obstacles_at(1.0))


def test_json_outputs_are_strict(capsys, tmp_path, write):
    empty = write("empty.yaml", GOOD_YAML.split("obstacles:")[0])
    rc, out, err = run(capsys, "plan", empty, "--json")
    d = json.loads(out, parse_constant=lambda c: pytest.fail(f"non-strict JSON constant {c}"))
    assert d["min_clearance"] is None
    rc, out, err = run(capsys, "plan", empty, "-o", tmp_path / "p.json")
    json.loads((tmp_path / "p.json").read_text(), parse_constant=lambda c: pytest.fail(c))
    assert all(math.isfinite(x) for row in json.loads((tmp_path / "p.json").read_text())["path"] for x in row)


def test_generated_series_are_made_in_chunks_and_equal_the_whole_series():
    from apfplan import _core
    from apfplan.bench import sets

    whole = [apfplan.Scenario._from_core(c).to_yaml() for c in _core.generate("gnron", 11, sets._CHUNK + 5)]
    chunked = [s.to_yaml() for s in sets.iter_generate("gnron", sets._CHUNK + 5, 11)]
    assert chunked == whole
    # A chunk from the middle is the same scenarios as those indices of the whole series.
    middle = [apfplan.Scenario._from_core(c).to_yaml() for c in _core.generate("gnron", 11, 3, sets._CHUNK)]
    assert middle == whole[sets._CHUNK : sets._CHUNK + 3]


def test_parquet_keeps_every_seed_exactly(tmp_path):
    pq = pytest.importorskip("pyarrow.parquet")
    from apfplan.bench.store import COLUMNS, write_parquet

    seeds = [str(2**64 - 1), str(2**53 + 1), "0"]
    rows = [{c: "" for c in COLUMNS} | {"seed": s, "index": "3", "reached": "True"} for s in seeds]
    write_parquet(rows, tmp_path / "r.parquet")
    table = pq.read_table(tmp_path / "r.parquet")
    assert table.column("seed").to_pylist() == [int(s) for s in seeds]
    assert table.column("index").to_pylist() == [3, 3, 3] and table.column("reached").to_pylist() == [True] * 3


# --- a user's rough edges (a hostile-input hunt of 2026-12-23) --------------------------------


@pytest.mark.parametrize(("args", "needle"), [
    (("plan", "gnron", "-o", "{tmp}/out.csv", "--repro", "{tmp}/out.csv"), "--repro {tmp}/out.csv: the same file as -o {tmp}/out.csv"),
    (("plan", "gnron", "-o", ""), "-o: an empty path"),
    (("plan", "gnron", "--repro", " "), "--repro: an empty path"),
    (("simulate", "gnron", "-o", "{tmp}/run.csv", "--plot", "{tmp}/run.csv"), "the same file as -o"),
    (("simulate", "gnron", "-o", ""), "-o: an empty path"),
    (("animate", "gnron", "--size", "20000x20000", "-o", "{tmp}/a.gif"), "--size 20000x20000: 400000000 pixels, at most 16777216"),
    (("plot", "gnron", "--size", "20000x20000", "-o", "{tmp}/a.png"), "at most 67108864"),
])
def test_outputs_that_would_be_lost_are_refused(capsys, tmp_path, args, needle):
    line = assert_usage_error(*run(capsys, *(a.format(tmp=tmp_path) for a in args)))
    assert needle.format(tmp=tmp_path) in line
    assert list(tmp_path.iterdir()) == []


def test_import_writes_json_when_asked_and_names_its_input(capsys, tmp_path):
    src = tmp_path / "ok.txt"
    src.write_text("1 1 1 2\n2 1 2 2\n")
    rc, _, _ = run(capsys, "import", "eth", src, "--fps", "2.5", "-o", tmp_path / "n.json")
    assert rc == 0
    d = json.loads((tmp_path / "n.json").read_text())
    assert d["version"] == 1 and d["obstacles"][0]["motion"]["kind"] == "trajectory"
    assert apfplan.plan(str(tmp_path / "n.json")).reached
    line = assert_usage_error(*run(capsys, "import", "eth", src, "--fps", "2.5", "-o", tmp_path / "n.txt"))
    assert "a scenario can be written as .yaml, .yml or .json" in line
    line = assert_usage_error(*run(capsys, "import", "eth", src, "--fps", "2.5", "--from", "100", "-o", tmp_path / "m.yaml"))
    assert "no rows at or after --from 100" in line and "None" not in line
    (tmp_path / "big.txt").write_text("1 1 1e308 2\n2 1 2 2\n")
    line = assert_usage_error(*run(capsys, "import", "eth", tmp_path / "big.txt", "--fps", "2.5", "-o", tmp_path / "m.yaml"))
    assert "big.txt (converted):" in line and "m.yaml" not in line
    assert not (tmp_path / "m.yaml").exists()


def test_scen_resumes_as_its_message_says(capsys, tmp_path):
    out = tmp_path / "r.csv"
    assert run(capsys, "scen", "rooms-64", "--limit", "2", "-o", out)[0] == 0
    line = assert_usage_error(*run(capsys, "scen", "rooms-64", "--limit", "2", "-o", out))
    assert "--resume" in line
    rc, stdout, _ = run(capsys, "scen", "rooms-64", "--limit", "2", "-o", out, "--resume")
    assert rc == 0 and "rows in" in stdout


def test_a_long_name_prints_in_linear_time_and_no_inf(capsys, tmp_path):
    text = (bundled_map_dir().parent / "gnron.yaml").read_text().replace("name: gnron", "name: " + "x" * 100_000)
    f = tmp_path / "long.yaml"
    f.write_text(text)
    t = time.perf_counter()
    rc, out, _ = run(capsys, "plan", f)
    assert time.perf_counter() - t < 10  # was minutes (rich's highlighter on the name)
    assert rc == 0 and "x" * 1000 in out
    free = tmp_path / "free.yaml"
    free.write_text("version: 1\nworkspace: {bounds: [[0, 0], [10, 10]]}\nrobot: {start: [1, 1], goal: [9, 9], radius: 0}\n")
    rc, out, _ = run(capsys, "plan", free)
    assert rc == 0 and "min clearance none" in out and "inf" not in out


def test_python_api_refuses_what_has_no_meaning():
    sc = apfplan.load("paper-fig4")
    for bad in (float("nan"), float("inf")):
        with pytest.raises(ValueError, match="t must be a finite time"):
            sc.obstacles_at(bad)
        with pytest.raises(ValueError, match="t must be a finite time"):
            apfplan.potential(sc, [[186, 250]], t=bad)
    for p in ([np.nan, 100], [1e308, 1e308], [0, -np.inf]):
        with pytest.raises(ValueError, match=r"points\[0\].*coordinates must be finite"):
            apfplan.force(sc, [p])
    with pytest.raises(TypeError, match="plan must be a PlanResult"):
        apfplan.force(sc, [[1, 1]], plan="x", step=3)
    with pytest.raises(ValueError, match="step needs plan="):
        apfplan.force(sc, [[1, 1]], step=3)
    with pytest.raises(TypeError, match=r"plans\[0\] must be a PlanResult"):
        apfplan.results_frame([1, 2])
    c = apfplan.Controller("gnron")
    with pytest.raises(TypeError, match="scan must be an apfplan.Scan"):
        c.update([10, 30], scan="x")
    with pytest.raises(TypeError, match="polygons must be a sequence of"):
        c.update([10, 30], polygons=np.array([[40, 10], [50, 10], [45, 20.0]]))
    with pytest.raises(ValueError, match=r"position must be two numbers"):
        c.update([1, 2, 3])
    with pytest.raises(ValueError, match=r"velocity must be two numbers"):
        c.update([1, 2], velocity=[0, 0, 0])


def test_numpy_scalars_are_numbers_and_strings_are_not():
    assert apfplan.plan("gnron", step=np.float32(0.5)).path_length == apfplan.plan("gnron", step=0.5).path_length
    assert apfplan.plan("gnron", max_steps=np.int64(10)).steps == 10
    box = [[0, 0], [100, 60]]
    with pytest.raises(TypeError, match="walls must be True or False"):
        apfplan.Scenario.from_arrays(box, [10, 30], [80, 30], walls="no")
    with pytest.raises(TypeError, match="robot_radius must be a number"):
        apfplan.Scenario.from_arrays(box, [10, 30], [80, 30], robot_radius="1")
    with pytest.raises(apfplan.ScenarioError, match=r"^start: expected a point"):
        apfplan.Scenario.from_arrays(box, [1, 30, 3], [80, 30])
    assert "walls: true" in apfplan.Scenario.from_arrays(box, [10, 30], [80, 30], walls=np.bool_(True)).to_yaml()


def test_a_huge_grid_map_is_refused_before_it_is_written_out():
    big = np.zeros((1, apfplan._core.MAX_MAP_SIDE + 1), dtype=bool)  # 32 KB: the check is on the shape
    with pytest.raises(apfplan.ScenarioError, match="the occupancy grid is too large"):
        apfplan.Scenario(None, [0.5, 0.5], [2.5, 0.5], map=apfplan.GridMap(big))
    huge = np.broadcast_to(np.zeros(1, dtype=bool), (20_000, 20_000))  # no memory: a view
    t = time.perf_counter()
    with pytest.raises(apfplan.ScenarioError, match=r"\(20000 x 20000 cells; at most 134217728 cells"):
        apfplan.Scenario(None, [0.5, 0.5], [2.5, 2.5], map=apfplan.GridMap(huge))
    assert time.perf_counter() - t < 2


def test_a_large_map_is_drawn_pooled_with_its_walls():
    from apfplan.plotting import MAX_DRAWN_SIDE, _drawn_grid

    occ = np.zeros((3 * MAX_DRAWN_SIDE + 5, 10), dtype=bool)
    occ[7, 3] = True  # one occupied cell survives pooling
    img, k = _drawn_grid(occ)
    assert k == 4 and img.shape == (-(-occ.shape[0] // 4), 3) and img.dtype == np.uint8
    assert img[1, 0] == 1 and img.sum() == 1
    small, k1 = _drawn_grid(occ[:100])
    assert k1 == 1 and small.shape == (100, 10) and small.sum() == 1


def test_directories_and_empty_names_are_named(capsys, tmp_path):
    (tmp_path / "g.yaml").write_text("x")
    line = assert_usage_error(*run(capsys, "generate", "lattice", "--count", "1", "-o", tmp_path / "g.yaml"))
    assert "-o" in line and "not a directory" in line
    with pytest.raises(apfplan.ScenarioError, match="an empty scenario path or name"):
        apfplan.load("")
    m = tmp_path / "m.yaml"
    m.write_text("image: m.pgm\nresolution: 0.05\norigin: [0, 0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n")
    s = tmp_path / "s.yaml"
    s.write_text(f"version: 1\nrobot: {{start: [1, 1], goal: [2, 2], radius: 0}}\nmap: {{file: {m}}}\n")
    line = assert_usage_error(*run(capsys, "validate", s))
    assert "origin: must be [x, y, yaw]: three numbers, got 2" in line


def test_a_rate_out_of_reach_is_said_of_the_rate(capsys):
    line = assert_usage_error(*run(capsys, "simulate", "gnron", "--rate", "1e6"))
    assert line.startswith("apfplan: error: rate 1e+06 Hz: a control period of 1e-06 s") and "planner.max_steps" in line


def test_a_pair_of_polygons_is_two_polygons_not_vertices_and_offsets():
    a = np.array([[20.0, 10], [30, 10], [25, 20]])
    b = a + [30, 0]
    box = [[0, 0], [100, 60]]
    pair = apfplan.Scenario.from_arrays(box, [5, 50], [95, 50], polygons=(a, b))
    listed = apfplan.Scenario.from_arrays(box, [5, 50], [95, 50], polygons=[a, b])
    flat = apfplan.Scenario.from_arrays(box, [5, 50], [95, 50], polygons=(np.concatenate([a, b]), [0, 3, 6]))
    assert pair.to_yaml() == listed.to_yaml() == flat.to_yaml()
    assert len(pair.obstacles_at(0.0)) == 2
    with pytest.raises(ValueError, match="polygons offsets: at least"):
        apfplan.Scenario.from_arrays(box, [5, 50], [95, 50], polygons=(a, np.array([], dtype=np.uint64)))


def test_controller_polygons_may_be_any_iterable():
    sc = apfplan.Scenario.from_arrays([[0, 0], [100, 60]], [38, 30], [90, 30], circles=[[50, 30, 2]])
    tri = np.array([[40.0, 25], [45, 25], [42, 35]])
    as_list = apfplan.Controller(sc).update([38, 30], polygons=[(tri, [0, 0])])
    as_zip = apfplan.Controller(sc).update([38, 30], polygons=zip([tri], [[0, 0]]))
    as_gen = apfplan.Controller(sc).update([38, 30], polygons=((p, v) for p, v in [(tri, [0, 0])]))
    bare = apfplan.Controller(sc).update([38, 30])
    assert as_zip == as_list == as_gen
    assert as_list.clearance < bare.clearance  # the triangle is seen


def test_numbers_of_every_kind_are_numbers():
    from decimal import Decimal
    from fractions import Fraction

    box = [[0, 0], [100, 60]]
    yamls = {apfplan.Scenario.from_arrays(box, [10, 30], [80, 30], robot_radius=r).to_yaml()
             for r in (0.5, np.float32(0.5), np.array(0.5), Fraction(1, 2), Decimal("0.5"))}
    assert len(yamls) == 1
    assert "walls: true" in apfplan.Scenario.from_arrays(box, [10, 30], [80, 30], walls=1).to_yaml()
    sc = apfplan.load("paper-fig4")
    assert sc.obstacles_at(np.float64(1.5)) == sc.obstacles_at(Fraction(3, 2))
    for bad in (True, "1"):
        with pytest.raises(TypeError, match="t must be a number of seconds"):
            sc.obstacles_at(bad)


def test_resume_needs_an_output(capsys):
    for cmd in (("bench", "lattice", "--count", "2", "--resume"), ("scen", "rooms-64", "--limit", "1", "--resume")):
        line = assert_usage_error(*run(capsys, *cmd))
        assert "--resume continues the results file of -o" in line


def test_masked_and_complex_arrays_are_refused():
    box = [[0, 0], [100, 60]]
    masked = np.ma.masked_array([[50.0, 30, 5]], mask=[[False, True, False]])
    with pytest.raises(TypeError, match="circles: a masked array"):
        apfplan.Scenario.from_arrays(box, [10, 30], [90, 30], circles=masked)
    with pytest.raises(TypeError, match="circles: complex numbers"):
        apfplan.Scenario.from_arrays(box, [10, 30], [90, 30], circles=np.array([[50, 30, 5 + 1j]]))
    with pytest.raises(TypeError, match="points: a masked array"):
        apfplan.force("paper-fig3", np.ma.masked_array([[10.0, 10]], mask=[[True, False]]))
