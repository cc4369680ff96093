"""KRK's policy improvement by rollouts (``[rollouts]``): no oracle, in place before the
export, reproducible, resumable, and it wastes fewer moves than the policy it starts from."""

from __future__ import annotations

import json
from pathlib import Path

from pyrelrl.krk.aliasing import board_losses
from pyrelrl.krk.rollouts import _moves
from pyrelrl.krk.spec import SPEC, tablebase
from pyrelrl.learn import Policy
from pyrelrl.learn.config import load_config, parse_override
from pyrelrl.learn.pipeline import run

HERE = Path(__file__).resolve().parent


def config(*overrides: str):
    return load_config(
        HERE / "rollouts.toml", lambda _n: SPEC.schema(), [parse_override(o) for o in overrides]
    )


def waste(folder: Path) -> float:
    """Moves the greedy pick wastes per won 5x5 position, judged by the tablebase (a
    diagnostic outside the learner)."""
    with Policy.load(folder) as policy:
        rows = board_losses(policy, tablebase(5), 300, seed=9)
    return sum(r.loss for r in rows.values()) / sum(r.positions for r in rows.values())


def test_rollouts_lower_the_waste_without_an_oracle_and_resume_exactly(tmp_path):
    plain = tmp_path / "plain"
    run(SPEC, config(), plain, progress=False).policy.close()  # type: ignore[union-attr]
    better = tmp_path / "better"
    on = ("rollouts.iterations=3", "rollouts.starts=40")
    run(SPEC, config(*on), better, progress=False).policy.close()  # type: ignore[union-attr]
    meta = json.loads((better / "policy.json").read_text())
    assert meta["oracle_in_learner"] is False
    its = meta["report"]["rollouts"]["iterations"]
    assert [i["iteration"] for i in its] == [0, 1, 2] and its[-1]["pairs"] > 0
    assert "report" not in json.loads((plain / "policy.json").read_text())
    # The same RL episodes, then the rollouts: some Q-values moved, and the picks waste less.
    assert (plain / "learned.pl").read_text() == (better / "learned.pl").read_text()
    assert (plain / "qtable.json").read_text() != (better / "qtable.json").read_text()
    assert waste(better) < waste(plain)
    # Stopped during the RL episodes and resumed: the rollouts run after the last episode,
    # and the folder ends as the uninterrupted run's.
    broken = tmp_path / "broken"
    run(SPEC, config(*on), broken, progress=False, stop_at=120).policy.close()  # type: ignore[union-attr]
    run(SPEC, config(*on), broken, progress=False, resume=True).policy.close()  # type: ignore[union-attr]
    for name in ("qtable.json", "policy.pl", "learned.pl"):
        assert (broken / name).read_text() == (better / name).read_text()


def test_a_rollout_counts_its_first_move_and_charges_a_failure():
    rows = [{"outcome": "mate", "moves": 4}, {"outcome": "timeout", "moves": 49}]
    assert _moves((1.0, None), rows, 80.0) == 1.0
    assert _moves((None, 0), rows, 80.0) == 5.0
    assert _moves((None, 1), rows, 80.0) == 80.0


def test_the_section_is_left_out_at_its_defaults_so_older_digests_hold():
    """Configurations written before ``[rollouts]`` existed keep their digests (their
    checkpoints resume, their recorded results match); a run that uses it records it."""
    off = config()
    assert "rollouts" not in off.to_table()
    assert "[rollouts]" not in off.to_toml()
    on = config("rollouts.iterations=1")
    assert on.to_table()["rollouts"]["iterations"] == 1
    assert on.digest() != off.digest() and on.differences(off) == ["rollouts"]
