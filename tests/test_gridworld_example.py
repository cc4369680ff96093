"""docs/new-domain.md, step by step as the page shows it, on both backends: train the template
grid world from its train.toml with ``pyrelrl train``, evaluate the policy on a board it never
saw (``pyrelrl eval --set`` and ``evaluate(starts=...)``), query the exported folder in a
plain ``swipl``, and the hand-written last resort of ``fallback.pl``."""

from __future__ import annotations

import json
import subprocess
from pathlib import Path

import numpy as np
import pytest

from examples.gridworld.gridworld import SPEC, GridEnv
from pyrelrl import registry
from pyrelrl.cli import main
from pyrelrl.engine import Term
from pyrelrl.learn import Domain, Policy, evaluate

CORNERS = [(0, 0), (0, 9), (9, 0), (9, 9)]


@pytest.fixture
def pyrelrl(prolog, backend, monkeypatch, capsys):
    """``pyrelrl ARGS... --quiet`` in this process on the test's backend; returns stdout."""
    monkeypatch.setitem(registry._specs, SPEC.name, SPEC)  # registered for this test only
    monkeypatch.setenv("PYRELRL_PROLOG", backend)

    def run(*args: str | int | Path) -> str:
        capsys.readouterr()
        assert main([str(a) for a in (*args, "--quiet")]) == 0
        return capsys.readouterr().out

    return run


def test_train_evaluate_on_a_larger_board_and_query_in_swipl(pyrelrl, prolog, tmp_path):
    out = tmp_path / "grid"
    assert "300 episodes" in pyrelrl("train", "gridworld", "--out", out)
    for name in ("config.toml", "metrics.jsonl", "learned.pl", "policy.pl", "load.pl"):
        assert (out / name).is_file(), name
    evaluations = [json.loads(line) for line in (out / "evaluations.jsonl").open()]
    # Cloned from a noisy expert the policy fails some episodes; rQ-learning fixes that.
    assert evaluations[0]["success"] < 0.95 and evaluations[-1]["success"] == 1.0
    meta = json.loads((out / "policy.json").read_text())
    assert meta["report"]["transfer"]["10x10"]["success"] == 1.0  # GridSpec.finish

    ten = ("--set", "environment.size=10")
    figures = json.loads(pyrelrl("eval", "gridworld", "--policy", out, "--episodes", 200, *ten))
    assert figures["episodes"] == 200 and figures["success"] == 1.0

    starts = [(a, b) for a in CORNERS for b in CORNERS if a != b]
    with Policy.load(out, prolog=prolog) as policy:
        ev = evaluate(GridEnv(10), policy, starts=starts)
        corner = policy.act("nav", Term("grid", 0, 0, 9, 9, 10), np.random.default_rng(0))
    # The shortest path from every corner to every other, on a board never trained on.
    assert [r["steps"] for r in ev.rows] == [abs(a[0] - b[0]) + abs(a[1] - b[1]) for a, b in starts]

    goals = [
        "relrl:rstate(grid, nav, grid(0,0,9,9,10), R), print(R), nl",
        "relrl:best_action(grid, nav, grid(0,0,9,9,10), Id, Moves), print(Id-Moves), nl",
    ]
    res = subprocess.run(
        ["swipl", "-q", *(a for g in goals for a in ("-g", g)), "-t", "halt", out / "load.pl"],
        capture_output=True,
        text=True,
        check=True,
    )
    rstate, best = res.stdout.split()
    assert rstate == "[goal_x(east),goal_y(north)]"
    assert best == f"{corner.id}-[{corner.action}]"  # Prolog's greedy choice is Python's
    assert corner.action in (Term("move", "east"), Term("move", "north"))


def test_the_last_resort_moves_where_cloning_left_no_r_action(pyrelrl, prolog, tmp_path):
    few = ("--set", "demonstrations.episodes=3", "--set", "training.teacher=false")
    pyrelrl("train", "gridworld", "--out", tmp_path / "few", *few)
    extra = ("--set", 'r_actions.extra=["fallback.pl"]')
    pyrelrl("train", "gridworld", "--out", tmp_path / "fallback", *few, *extra)
    without, with_fallback = (
        json.loads(pyrelrl("eval", "--policy", tmp_path / name, "--episodes", 300))
        for name in ("few", "fallback")
    )
    # Without it an episode ends where no r-action applies, and counts as a failure.
    assert without["no_action"] > 0.2
    assert without["success"] == pytest.approx(1 - without["no_action"])
    assert with_fallback["success"] == 1.0 and with_fallback["no_action"] == 0.0
    assert "fallback.pl" in (tmp_path / "fallback" / "load.pl").read_text()
    # Its declarations leave with its r-action: the next Domain on the module starts clean.
    with Domain(SPEC.rules(), prolog=prolog) as d:
        assert d.fallbacks() == d.last_resorts() == frozenset()
