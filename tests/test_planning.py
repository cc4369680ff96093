"""Solving the estimated r-MDP: value iteration, Dyna-Q and prioritized sweeping on a model
with a known solution, then through the pipeline on the grid world and the Blocks World:
traces alone, exact resume after an interruption (both backends) and after kill -9."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from examples.gridworld.gridworld import SPEC, GridEnv
from pyrelrl import registry
from pyrelrl.engine import Term
from pyrelrl.learn import Policy, QTable, evaluate
from pyrelrl.learn.config import load_config, parse_override
from pyrelrl.learn.model import KindModel, RModel, terminal
from pyrelrl.learn.pipeline import run
from pyrelrl.learn.planning import Compiled, dyna_updates, prioritized_sweeping, value_iteration
from tests.domain_runs import kill_at
from tests.gridworld_support import grid_config, gridworld_registered  # noqa: F401

ROOT = Path(__file__).resolve().parent.parent
OUTPUTS = (
    "qtable.json",
    "policy.pl",
    "learned.pl",
    "metrics.jsonl",
    "evaluations.jsonl",
    "model.pl",
)
S0, S1 = (Term("at", 0),), (Term("at", 1),)
GOAL, PIT = terminal("goal"), terminal("pit")


def two_state_model() -> KindModel:
    """S0 --1--> S1 (-1) or, half the time, back to S0; S0 --2--> pit (-5);
    S1 --1--> goal (+10) 3 times in 4, else pit (0)."""
    m = KindModel()
    m.add(S0, 1, -1.0, S1, n=2)
    m.add(S0, 1, -1.0, S0, n=2)
    m.add(S0, 2, -5.0, PIT)
    m.add(S1, 1, 10.0, GOAL, n=3)
    m.add(S1, 1, 0.0, PIT)
    m.offer(S1, [1, 3])  # r-action 3 was on offer in S1 but never taken
    return m


def exact(gamma: float) -> dict[tuple, float]:
    q11 = 0.75 * 10.0
    v1 = q11  # beats the untaken pair's initial value
    # Q(S0, 1) = -1 + gamma (v1 / 2 + Q(S0, 1) / 2) once it is S0's best.
    q01 = (-1 + gamma * v1 / 2) / (1 - gamma / 2)
    return {(S0, 1): q01, (S0, 2): -5.0, (S1, 1): q11}


def test_value_iteration_solves_the_estimated_r_mdp():
    q = QTable(-1.0)
    c = Compiled(two_state_model(), q, 0.9)
    sweeps, delta = value_iteration(c, tolerance=1e-12, max_sweeps=10_000)
    assert delta <= 1e-12 and sweeps > 1
    for key, v in exact(0.9).items():
        assert q[key] == pytest.approx(v, abs=1e-9)
    assert (S1, 3) not in q.values  # a pair never taken keeps the table's value
    Compiled(two_state_model(), q, 0.9).pessimistic_unseen()
    assert q[S1, 3] == pytest.approx(-5.0)  # the lowest modelled value


def test_dyna_and_prioritized_sweeping_reach_the_same_solution():
    for plan in ("dyna", "sweeping"):
        q = QTable(-1.0)
        queue: dict[tuple[int, int], float] = {}
        m = two_state_model()
        for rnd in range(300):
            c = Compiled(m, q, 0.9)
            if plan == "dyna":
                dyna_updates(c, 20, 1.0, np.random.default_rng([0, rnd]))
            else:
                prioritized_sweeping(c, queue, list(m.counts), updates=20, alpha=1.0, theta=1e-12)
        for key, v in exact(0.9).items():
            assert q[key] == pytest.approx(v, abs=1e-6), plan


def test_sweeping_backs_up_predecessors_first():
    """One sweep from the pair that just changed reaches the pair that leads to it."""
    m = two_state_model()
    q = QTable(0.0)
    c = Compiled(m, q, 0.9)
    i1 = m.index[S1]
    backups = prioritized_sweeping(c, {}, [(i1, 1)], updates=2, alpha=1.0, theta=1e-9)
    assert backups == 2
    assert q[S1, 1] == pytest.approx(7.5)
    assert q[S0, 1] == pytest.approx(-1 + 0.9 * (7.5 + 0.0) / 2)  # S0's values still 0


def test_value_iteration_from_traces_alone_solves_the_grid(prolog, tmp_path):
    """Zero RL episodes: the model of 20 noisy demonstrations, solved, reaches the goal in
    every evaluation episode on 6 x 6 (the cloned rQ policy before RL: 90%, docs/new-domain.md)."""
    cfg = grid_config("learning.algorithm=value_iteration", "training.episodes=0")
    out = tmp_path / "vi"
    summary = run(SPEC, cfg, out, prolog=prolog, progress=False)
    summary.policy.close()
    assert summary.evaluations[0]["success"] == 1.0
    meta = json.loads((out / "policy.json").read_text())
    assert meta["planning"]["algorithms"] == {"nav": "value_iteration"}
    assert meta["planning"]["model"]["kinds"]["nav"]["transitions"] == 129
    assert meta["prepare"]["planning"]["backups"]["nav"] > 0
    with Policy.load(out, prolog=prolog) as policy:
        # On 10 x 10 one start in a hundred meets the pair of (east, here) the four traced
        # east moves never took to the goal: the model prefers a move north there.
        assert evaluate(GridEnv(10), policy, episodes=100, seed=4).mean("success") >= 0.95


@pytest.mark.parametrize("algorithm", ["value_iteration", "dyna", "prioritized_sweeping"])
def test_an_interrupted_planning_run_resumes_exactly(prolog, tmp_path, algorithm):
    """Killed after episode 130 with its newest intact checkpoint at 120 (the last one
    thrown away, as after a kill during its write), the resumed run equals the whole one:
    the model's counts and the sweeping queue are in the checkpoints."""
    overrides = [f"learning.algorithm={algorithm}", "training.episodes=200"]
    overrides += ["training.eval_every=50", "planning.updates=20", "planning.solve_every=3"]
    whole, broken = tmp_path / "whole", tmp_path / "broken"
    run(SPEC, grid_config(*overrides), whole, prolog=prolog, progress=False).policy.close()
    cfg = grid_config(*overrides, "training.checkpoint_every=30")
    run(SPEC, cfg, broken, prolog=prolog, progress=False, stop_at=130).policy.close()
    ckpt = broken / "checkpoints"
    (ckpt / "checkpoint.prev.json").replace(ckpt / "checkpoint.json")
    summary = run(SPEC, cfg, broken, prolog=prolog, progress=False, resume=True)
    summary.policy.close()
    assert summary.training["resumed_from"] == 120
    for name in OUTPUTS:
        assert (broken / name).read_text() == (whole / name).read_text(), name


def test_kill_9_and_resume_through_the_cli_gives_the_uninterrupted_dyna_run(tmp_path, monkeypatch):
    monkeypatch.setenv("PYRELRL_DOMAINS", str(ROOT / "examples/gridworld/gridworld.py") + ":SPEC")
    cli = [sys.executable, "-m", "pyrelrl.cli", "train", "gridworld", "--quiet"]
    sets = ["--set", "learning.algorithm=prioritized_sweeping", "--set", "training.episodes=1500"]
    whole, broken = tmp_path / "whole", tmp_path / "broken"
    subprocess.run([*cli, "--out", str(whole), *sets], check=True, cwd=ROOT)
    cmd = [*cli, "--out", str(broken), *sets, "--set", "training.checkpoint_every=50"]
    seen = kill_at(cmd, broken / "checkpoints", tmp_path / "log", episode=500, delay=0.05)
    assert seen is not None and 0 < seen < 1500
    subprocess.run([*cmd, "--resume"], check=True, cwd=ROOT)
    for name in OUTPUTS:
        assert (broken / name).read_text() == (whole / name).read_text(), name


def test_blocks_planners_train_and_export_through_the_one_policy(prolog, tmp_path):
    """A real domain: Dyna from the traces' model, 20 episodes on 4 blocks; every modelled
    pair is in the exported Q-table that the one Policy plays."""
    spec = registry.get("blocks")
    cfg = load_config(
        spec.default_config(),
        lambda n: registry.get(n).schema(),
        [parse_override(o) for o in ("learning.algorithm=dyna", "training.episodes=20")],
    )
    out = tmp_path / "blocks"
    summary = run(spec, cfg, out, prolog=prolog, progress=False)
    summary.policy.close()
    meta = json.loads((out / "policy.json").read_text())
    model = meta["planning"]["model"]["kinds"]["stack"]
    assert model["transitions"] > 164  # the traces' 164 steps and the episodes'
    assert model["outcomes"] == ["goal", "trace_end"]
    with Policy.load(out, prolog=prolog) as policy:
        q = policy.tables["stack"]
        state = json.loads((out / "checkpoints" / "checkpoint.json").read_text())["payload"]
        for key in RModel.from_json(state["hook"]["model"]).kinds["stack"].pairs():
            assert key in q.values
        ev = spec.evaluate(policy, cfg, episodes=50, seed=1, progress=False)
    assert ev["success"] >= 0.8
