"""The abi3 wheel (``make wheel``) installs and works in a clean virtual environment.

Skipped when maturin is not installed, or when pip cannot reach an index for the wheel's
dependencies (offline); a wheel that does not build is a failure."""

from __future__ import annotations

import json
import shutil
import subprocess
import sys
import venv
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
OFFLINE = ("Could not find a version", "No matching distribution", "Failed to establish a new connection",
           "Temporary failure in name resolution", "Network is unreachable", "ProxyError")

pytestmark = pytest.mark.wheel


def test_wheel_installs_and_runs_in_a_clean_venv(tmp_path):
    maturin = shutil.which("maturin", path=str(Path(sys.executable).parent)) or shutil.which("maturin")
    if maturin is None:
        pytest.skip("maturin is not installed")
    dist = tmp_path / "dist"
    b = subprocess.run([maturin, "build", "--release", "-q", "-o", str(dist)], cwd=ROOT, capture_output=True, text=True,
                       timeout=1800)
    assert b.returncode == 0, b.stderr[-2000:]
    (wheel,) = dist.glob("apfplan-*-abi3-*.whl")
    env_dir = tmp_path / "venv"
    venv.create(env_dir, with_pip=True)
    py = env_dir / "bin" / "python"
    p = subprocess.run([str(py), "-m", "pip", "install", "-q", "--disable-pip-version-check", str(wheel)], capture_output=True,
                       text=True, timeout=900)
    if p.returncode != 0 and any(s in p.stderr for s in OFFLINE):
        pytest.skip(f"pip cannot reach an index: {p.stderr.strip().splitlines()[-1]}")
    assert p.returncode == 0, p.stderr[-2000:]
    work = tmp_path / "elsewhere"
    work.mkdir()
    code = ("import apfplan, apfplan.cli, apfplan.bench; "
            "r = apfplan.plan('paper-fig3', planner='paper'); print(r.status, apfplan.__file__)")
    r = subprocess.run([str(py), "-c", code], cwd=work, capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stderr
    status, where = r.stdout.split()
    assert status == "reached" and str(env_dir) in where  # the installed copy, not the source tree
    s = subprocess.run([str(env_dir / "bin" / "apfplan"), "plan", "office-map", "--json"], cwd=work, capture_output=True,
                       text=True, timeout=120)
    assert s.returncode in (0, 1), s.stderr
    assert json.loads(s.stdout)["scenario"] == "office-map"
