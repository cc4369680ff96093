"""The one pipeline on the template domain (examples/gridworld): the run folder, exact resume,
refusal of another configuration, the exported policy in Python and in plain swipl."""

from __future__ import annotations

import json
import subprocess
from pathlib import Path

import numpy as np
import pytest

from examples.gridworld.gridworld import SPEC, GridEnv
from pyrelrl.engine import Term
from pyrelrl.errors import CheckpointError
from pyrelrl.learn import Policy, evaluate
from pyrelrl.learn.pipeline import run
from pyrelrl.learn.runs import RunFolder
from tests.gridworld_support import grid_config as config
from tests.gridworld_support import gridworld_registered  # noqa: F401 (autouse fixture)

OUTPUTS = ("qtable.json", "learned.pl", "policy.pl", "metrics.jsonl", "evaluations.jsonl")


def files(folder: Path) -> dict[str, str]:
    return {name: (folder / name).read_text(encoding="utf-8") for name in OUTPUTS}


def test_a_run_writes_the_run_folder_and_a_working_policy(prolog, tmp_path):
    out = tmp_path / "run"
    summary = run(SPEC, config(), out, prolog=prolog, progress=False)
    for name in (*OUTPUTS, "config.toml", "policy.json", "load.pl", "checkpoints/checkpoint.json"):
        assert (out / name).is_file(), name
    rows = [json.loads(line) for line in (out / "metrics.jsonl").read_text().splitlines()]
    assert [r["episode"] for r in rows] == list(range(300))
    evals = RunFolder(out).evaluations()
    assert [e["after_episodes"] for e in evals] == [0, 100, 200, 300]
    meta = json.loads((out / "policy.json").read_text())
    assert meta["format"] == 2 and meta["domain"] == "gridworld" and meta["kinds"] == ["nav"]
    assert meta["config_sha256"] == config().digest()
    assert meta["oracle_in_learner"] is False
    assert summary.prepare["cloning"]["induced"]["nav"] > 0
    # The policy is good: it reaches the goal from every start of a fresh sample.
    summary.policy.close()
    with Policy.load(out, prolog=prolog) as policy:
        ev = evaluate(GridEnv(6), policy, episodes=50, seed=9)
    assert ev.mean("success") == 1.0


def test_stop_and_resume_equals_the_uninterrupted_run(prolog, tmp_path):
    whole, broken = tmp_path / "whole", tmp_path / "broken"
    run(SPEC, config(), whole, prolog=prolog, progress=False).policy.close()
    cfg = config("training.checkpoint_every=30")
    run(SPEC, cfg, broken, prolog=prolog, progress=False, stop_at=130).policy.close()
    assert len((broken / "metrics.jsonl").read_text().splitlines()) == 130
    # A kill after the checkpoint at 120 left rows 120..129 behind: the resume drops them.
    summary = run(SPEC, cfg, broken, prolog=prolog, progress=False, resume=True)
    summary.policy.close()
    assert summary.training["resumed_from"] == 130
    assert files(broken) == files(whole)


def test_resume_under_another_configuration_is_refused_naming_the_keys(prolog, tmp_path):
    out = tmp_path / "run"
    run(SPEC, config(), out, prolog=prolog, progress=False, stop_at=10).policy.close()
    other = config("learning.alpha=0.2", "training.episodes=301")
    with pytest.raises(CheckpointError, match=r"differing keys: learning.alpha, training.episodes"):
        run(SPEC, other, out, prolog=prolog, progress=False, resume=True)
    # Only the checkpoint interval changed: that resumes.
    same = config("training.checkpoint_every=7")
    run(SPEC, same, out, prolog=prolog, progress=False, resume=True).policy.close()


def test_a_finished_run_carries_on_to_more_episodes(prolog, tmp_path):
    whole, short = tmp_path / "whole", tmp_path / "short"
    run(SPEC, config(), whole, prolog=prolog, progress=False).policy.close()
    run(SPEC, config("training.episodes=150"), short, prolog=prolog, progress=False).policy.close()
    # Constant alpha and epsilon: 150 episodes then 150 more are the 300-episode run.
    summary = run(SPEC, config(), short, prolog=prolog, progress=False, resume=True)
    summary.policy.close()
    assert summary.training["resumed_from"] == 150
    assert files(short) == files(whole)
    # Fewer episodes than were trained, or a schedule that depends on the episode count: no.
    with pytest.raises(CheckpointError, match=r"differing keys: training.episodes"):
        run(SPEC, config("training.episodes=100"), short, prolog=prolog, resume=True)
    decaying = config("learning.alpha_power=1")
    run(SPEC, decaying, tmp_path / "decay", prolog=prolog, progress=False).policy.close()
    longer = config("learning.alpha_power=1", "training.episodes=400")
    with pytest.raises(CheckpointError, match=r"differing keys: training.episodes"):
        run(SPEC, longer, tmp_path / "decay", prolog=prolog, progress=False, resume=True)


def test_python_and_prolog_make_the_same_greedy_choice(prolog, tmp_path):
    out = tmp_path / "run"
    run(SPEC, config(), out, prolog=prolog, progress=False).policy.close()
    states = SPEC.sample_states("nav", 200, 5)
    with Policy.load(out, prolog=prolog) as policy:
        rng = np.random.default_rng(0)
        mine = [policy.act("nav", s, rng).id for s in states]
    load = out / "load.pl"
    goals = ",".join(
        f"(relrl:best_action(grid, nav, {_text(s)}, Id{i}, _) -> write(Id{i}) ; write(none)), nl"
        for i, s in enumerate(states)
    )
    res = subprocess.run(
        ["swipl", "-q", "-g", goals, "-t", "halt", str(load)],
        capture_output=True,
        text=True,
        check=True,
    )
    theirs = [None if x == "none" else int(x) for x in res.stdout.split()]
    assert theirs == mine


def _text(state: Term) -> str:
    # The states are grid(X, Y, GX, GY, N) of small integers: safe to write as text here.
    return f"grid({','.join(str(int(a)) for a in state.args)})"


@pytest.mark.parametrize(("decisions", "held"), [("step", ()), ("rstate", ("nav",))])
def test_exploration_holds_its_choices_when_configured(
    prolog, tmp_path, monkeypatch, decisions, held
):
    import pyrelrl.learn.pipeline as pipeline

    seen = []
    real = pipeline.explore

    def recording(*args, **kwargs):
        seen.append(tuple(kwargs["held"]))
        assert args[0] is envs[-1]  # the spec's exploration environment
        return real(*args, **kwargs)

    envs = []

    def exploration_env(config):
        envs.append(SPEC.make_env(config))
        return envs[-1]

    monkeypatch.setattr(pipeline, "explore", recording)
    monkeypatch.setattr(SPEC, "exploration_env", exploration_env)
    cfg = config(
        "r_actions.exploration=true",
        f'r_actions.exploration_decisions="{decisions}"',
        "training.episodes=0",
    )
    run(SPEC, cfg, tmp_path / "run", prolog=prolog, progress=False).policy.close()
    assert seen == [held] and len(envs) == 1
    assert ("exploration_decisions" in (tmp_path / "run" / "config.toml").read_text()) == bool(held)
