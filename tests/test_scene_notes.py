"""What the command line says about a scene beside its pictures: the robot's speed among moving
obstacles (``apfplan validate``) and the generated scenes' missing walls (``apfplan generate``)."""

from __future__ import annotations

import pytest

from test_cli import run


def test_validate_states_the_robot_speed(capsys, bundled):
    sc = bundled["paper-fig4"]
    rc, out, _ = run(capsys, "validate", "paper-fig4")
    speed = float(sc.planner_params()["step"]) / sc.time_step
    assert rc == 0
    assert f"robot speed {speed:.3g} units/s (step" in out and f"time_step {sc.time_step:g} s)" in out
    rc, out, _ = run(capsys, "validate", "gnron")
    assert "speed" not in out and out.count("\n") == 1


def test_generate_help_says_no_walls(capsys):
    with pytest.raises(SystemExit):
        run(capsys, "generate", "--help")
    out = capsys.readouterr().out
    assert "walls: false" in " ".join(out.split()) and "collision" in out
