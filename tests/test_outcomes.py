"""The outcomes the paper and the bundled scenarios promise."""

from __future__ import annotations

import numpy as np
import pytest

import apfplan
from conftest import PRESETS


def _not_reached_stall(r: apfplan.PlanResult, sc: apfplan.Scenario, planner: str) -> None:
    assert r.status == "local_minimum"
    assert not r.reached
    assert r.collision is None
    assert r.final_goal_distance > sc.planner_params(planner)["goal_tolerance"]


@pytest.mark.parametrize("name", ["paper-fig2", "paper-fig3"])
def test_paper_figures_traditional_stalls_paper_reaches(name, bundled, planned):
    sc = bundled[name]
    _not_reached_stall(planned(name, "traditional"), sc, "traditional")
    r = planned(name, "paper")
    assert r.status == "reached" and r.reached
    assert r.final_goal_distance <= sc.planner_params("paper")["goal_tolerance"]
    assert r.min_clearance > 0


def test_paper_fig3_escape_is_paper_literal(bundled, planned):
    sc = bundled["paper-fig3"]
    r = planned("paper-fig3", "paper")
    esc = sc.planner_params("paper")["escape"]
    assert esc["placement"] == "goal-offset"
    offset = esc["offset"]
    assert len(r.escapes) >= 1
    assert len(r.escapes) <= esc["max_escapes"]
    for e in r.escapes:
        d = np.linalg.norm(np.asarray(e.target) - sc.goal)
        assert d <= offset * (1 + 1e-9)
        assert np.isclose(d, offset, rtol=1e-9)
        # perpendicular to the robot-goal line at the stall
        to_goal = sc.goal - np.asarray(e.stall_point)
        assert abs(np.dot(np.asarray(e.target) - sc.goal, to_goal)) <= 1e-9 * offset * np.linalg.norm(to_goal)
    # the traditional planner stalls where the paper planner placed its first target
    trad = planned("paper-fig3", "traditional")
    first = r.escapes[0]
    assert first.step == trad.steps
    assert np.allclose(first.stall_point, trad.path[-1])
    # the escape happens far from the goal: the robot is trapped in front of the funnel
    assert np.linalg.norm(np.asarray(first.stall_point) - sc.goal) > 100


def test_paper_fig2_is_the_goal_factor_case(planned):
    """In fig2 the trap is only the goal beside a block: the goal factor alone reaches it."""
    assert planned("paper-fig2", "improved").reached
    assert planned("paper-fig2", "paper").escapes == []


def test_gnron(bundled, planned, geo):
    sc = bundled["gnron"]
    r = planned("gnron", "traditional")
    _not_reached_stall(r, sc, "traditional")
    d0 = sc.planner_params("traditional")["repulsive"]["influence"]
    end = r.path[-1]
    # it stops short of the goal, on the start's side, within the block's influence
    assert end[0] < sc.goal[0]
    c = geo.clearance(sc, end[None, :])[0]
    assert 0 < c <= d0
    assert r.final_goal_distance < d0
    for p in ("improved", "paper"):
        ok = planned("gnron", p)
        assert ok.status == "reached", p
        assert ok.final_goal_distance <= sc.planner_params(p)["goal_tolerance"]
    assert planned("gnron", "paper").escapes == []


FIELD_ONLY = [p for p in PRESETS if p in ("traditional", "improved", "paper", "paper-lateral", "khatib", "ge-cui")]


@pytest.mark.parametrize("planner", FIELD_ONLY)
def test_u_trap_defeats_every_field_only_preset(bundled, planned, planner):
    sc = bundled["u-trap"]
    r = planned("u-trap", planner)
    _not_reached_stall(r, sc, planner)
    # the robot ends in the cup's pocket (between its arms, in front of its bottom)
    x, y = r.path[-1]
    assert 45 < x < 60 and 26 < y < 54


@pytest.mark.parametrize("planner", ["improved+boundary", "paper+boundary", "paper+boundary+smooth", "guided"])
def test_u_trap_is_escaped_by_boundary_following_and_the_guided_planner(bundled, planned, planner):
    r = planned("u-trap", planner)
    assert r.status == "reached", planner
    kinds = {e.kind for e in r.escapes}
    assert kinds <= {"virtual-target", "boundary-following"}
    if planner != "guided":
        assert "boundary-following" in kinds
    else:
        assert len(r.guide) >= 3  # start, corners of the U, goal


def test_u_trap_paper_uses_up_its_escape_budget(bundled, planned):
    sc = bundled["u-trap"]
    r = planned("u-trap", "paper")
    assert len(r.escapes) == sc.planner_params("paper")["escape"]["max_escapes"]


def test_symmetric_pair(bundled, planned):
    sc = bundled["symmetric-pair"]
    trad = planned("symmetric-pair", "traditional")
    _not_reached_stall(trad, sc, "traditional")
    # stalled in front of the gap, on the axis of symmetry
    assert trad.path[-1][0] < 50
    assert abs(trad.path[-1][1] - 30) < 1e-6
    r = planned("symmetric-pair", "paper")
    assert r.status == "reached"
    assert 1 <= len(r.escapes) <= sc.planner_params("paper")["escape"]["max_escapes"]
    # it went through the gap between the discs
    crossing = r.path[np.argmin(np.abs(r.path[:, 0] - 50))]
    assert 23 < crossing[1] < 37


def test_narrow_gap_is_passable_by_all(planned):
    for p in PRESETS:
        assert planned("narrow-gap", p).reached, p


@pytest.mark.parametrize("name", ["gnron", "narrow-gap", "paper-fig2", "paper-fig3", "symmetric-pair", "u-trap"])
def test_escape_count_never_exceeds_budget(bundled, name):
    sc = bundled[name]
    for budget in (1, 2, 20):
        r = apfplan.plan(sc, planner="paper", escape={"max_escapes": budget})
        assert len(r.escapes) <= budget
        assert r.status in apfplan.STATUSES
