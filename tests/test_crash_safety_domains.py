"""Crash safety through the generic CLI for every domain: ``pyrelrl train`` is SIGKILLed at
seeded moments (mid-training shortly after a checkpoint, during the start-up of a resumed run),
resumed with ``--resume`` each time, and must end with exactly the Q-table, learned r-actions,
policy and metrics of an uninterrupted run with the same seed (which checkpoints only after
preparation and at the end)."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from tests.domain_runs import EPISODES, crash_and_resume, outputs, run, train_cmd, trained


def _check(domain: str, broken: Path, whole: Path, seen: list[int | None], total: int) -> None:
    # Each kill left an intact checkpoint strictly before the end; the kills moved forward.
    assert all(s is not None and 0 < s < total for s in seen), seen
    assert seen[0] < seen[-1], seen
    training = json.loads((broken / "policy.json").read_text())["training"]
    assert training["resumed_from"] == seen[-1]
    assert training["episodes"] == total
    mine, reference = outputs(domain, broken), outputs(domain, whole)
    for name in reference:
        assert mine[name] == reference[name], f"{domain}: {name} differs after kill -9 + resume"


@pytest.mark.parametrize(
    ("domain", "seed"), [("krk", 11), ("flight", 12), ("robot", 13), ("blocks", 14)]
)
def test_kill_9_and_resume_through_the_cli_gives_the_uninterrupted_policy(
    domain, seed, tmp_path, tmp_path_factory
):
    whole = trained(domain, "janus", tmp_path_factory)
    broken = tmp_path / "broken"
    seen = crash_and_resume(domain, broken, seed)
    assert len(seen) == 3
    _check(domain, broken, whole, seen, EPISODES[domain])


@pytest.mark.parametrize("domain", ["flight", "robot", "blocks"])
def test_the_reference_runs_induce_r_actions_during_training(domain, tmp_path_factory):
    """The crash tests are only strong if training itself changes the learned file (the
    teacher induces r-actions), which a resume must then roll back to its checkpoint."""
    learned = (trained(domain, "janus", tmp_path_factory) / "learned.pl").read_text()
    assert "from training episode" in learned


@pytest.mark.slow
@pytest.mark.parametrize(
    ("domain", "seed", "episodes"), [("krk", 21, 1500), ("flight", 22, 120), ("robot", 23, 40)]
)
def test_many_kills_resumed_on_alternating_backends(domain, seed, episodes, tmp_path):
    """Longer runs, six kills, and every other start (and the last) on pyswip: a checkpoint
    written under one backend resumes exactly under the other."""
    whole = tmp_path / "whole"
    run(train_cmd(domain, whole, episodes=episodes), "janus")
    broken = tmp_path / "broken"
    plan = ("mid", "startup", "mid", "mid", "startup", "mid")
    seen = crash_and_resume(
        domain, broken, seed, plan=plan, episodes=episodes, backends=("janus", "pyswip")
    )
    assert len(seen) == len(plan)
    _check(domain, broken, whole, seen, episodes)


def test_a_non_positive_checkpoint_interval_is_refused_naming_the_key(tmp_path, capsys):
    from pyrelrl.cli import main

    out = tmp_path / "o"
    argv = ["train", "krk", "--out", str(out), "--set", "training.checkpoint_every=0"]
    assert main(argv) == 2
    assert "key 'training.checkpoint_every' must be >= 1" in capsys.readouterr().err
    assert not out.exists()  # refused before anything was written
