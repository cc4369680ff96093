"""The Blocks World through the command line (``pyrelrl.cli.main`` on the test's backend) and
a plain ``swipl``: check, eval of the shipped policy on 6 blocks, the reliability run, the
exported policy queried in Prolog, and configuration errors."""

from __future__ import annotations

import json
import subprocess
from pathlib import Path

import numpy as np
import pytest

from pyrelrl.blocks.spec import KIND, SPEC
from pyrelrl.cli import main
from pyrelrl.engine import Term
from pyrelrl.learn import Policy

HERE = Path(__file__).resolve().parent
SHIPPED = SPEC.folder() / "policies" / "default"


@pytest.fixture
def pyrelrl(prolog, backend, monkeypatch, capsys):
    """``pyrelrl ARGS...`` in this process on the test's backend; returns (code, out, err)."""
    monkeypatch.setenv("PYRELRL_PROLOG", backend)

    def run(*args: str | int | Path) -> tuple[int, str, str]:
        capsys.readouterr()
        code = main([str(a) for a in args])
        res = capsys.readouterr()
        return code, res.out, res.err

    return run


def test_check_samples_states_of_3_to_6_blocks_and_finds_no_feature_problem(pyrelrl):
    code, out, _ = pyrelrl("check", "blocks", "--samples", "300")
    assert code == 0
    assert "kind stack: features tower, next, target; 0 r-actions" in out
    assert "300 sampled states -> 7 r-states" in out
    assert "consistency: every r-action applies in all or none" in out


def test_the_shipped_policy_solves_6_blocks_and_agrees_with_swipl(pyrelrl, prolog):
    six = ("--set", "environment.blocks=6")
    code, out, _ = pyrelrl("eval", "blocks", "--episodes", 200, "--seed", 3, *six, "--quiet")
    assert code == 0
    figures = json.loads(out)
    assert figures["episodes"] == 200 and figures["success"] == 1.0 and figures["blocks"] == 6
    assert figures["steps"] <= figures["expert_steps"] + 0.5

    state = Term("blocks", ["table", 1, "table", 3])  # 4 on 3: the next block is covered
    with Policy.load(SHIPPED, prolog=prolog) as policy:
        decision = policy.act(KIND, state, np.random.default_rng(0))
    assert decision.action == Term("move", 4, "table")
    goals = [
        "relrl:rstate(blocks, stack, blocks([table,1,table,3]), R), print(R), nl",
        "relrl:best_action(blocks, stack, blocks([table,1,table,3]), Id, M), print(Id-M), nl",
    ]
    res = subprocess.run(
        ["swipl", "-q", *(a for g in goals for a in ("-g", g)), "-t", "halt", SHIPPED / "load.pl"],
        capture_output=True,
        text=True,
        check=True,
    )
    rstate, best = res.stdout.split()
    assert rstate == "[next(covered),target(clear),tower(started)]"
    assert best == f"{decision.id}-[move(4,table)]"  # Prolog's greedy choice is Python's


def test_the_reliability_run_trains_in_seconds_and_its_teacher_induces(pyrelrl, tmp_path):
    out = tmp_path / "rel"
    config = HERE / "reliability.toml"
    code, stdout, _ = pyrelrl("train", "blocks", "--config", config, "--out", out, "--quiet")
    assert code == 0 and "300 episodes" in stdout
    assert "from training episode" in (out / "learned.pl").read_text()
    rows = [json.loads(line) for line in (out / "metrics.jsonl").open()]
    assert len(rows) == 300 and np.mean([r["success"] for r in rows[-100:]]) > 0.7


@pytest.mark.parametrize(
    ("setting", "message"),
    [
        ("environment.blocks=2", "key 'environment.blocks' must be >= 3, not 2"),
        ("demonstrations.noise=1.5", "key 'demonstrations.noise' must be <= 1.0, not 1.5"),
        ("environment.size=4", "unknown key 'environment.size'"),
    ],
)
def test_configuration_mistakes_name_the_key(pyrelrl, tmp_path, setting, message):
    code, _, err = pyrelrl("train", "blocks", "--out", tmp_path / "x", "--set", setting)
    assert code == 2 and message in err
    assert not (tmp_path / "x").exists()
