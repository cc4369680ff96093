"""The target of the Blocks World: trained on 4 blocks from domains/blocks/train.toml (noisy
demonstrations, cloning, seeding, a short rQ phase), the greedy policy solves every one of
500 episodes on 5 blocks and 500 on 6 without relearning, on both backends."""

from __future__ import annotations

import json

import numpy as np

from pyrelrl.blocks.env import (
    TABLE,
    BlocksEnv,
    apply_move,
    is_goal,
    random_configuration,
    state_term,
    tower_height,
)
from pyrelrl.blocks.experts import expert_steps
from pyrelrl.blocks.spec import KIND, SPEC
from pyrelrl.learn import Policy, episode_seed, evaluate, load_config
from pyrelrl.learn.pipeline import run


def progresses(on: tuple, successor: tuple) -> bool:
    """Whether a move lowers ``rank``: a policy making only such moves cannot loop."""
    return rank(successor) < rank(on)


def rank(on: tuple) -> tuple[int, int, int]:
    """(minus the tower's height K, the blocks above the next block K+1 or above its place,
    the misplaced blocks plus the misplaced blocks standing on a block)."""
    k = tower_height(on)

    def above(block: int | str) -> set[int]:
        out: set[int] = set()
        while block != TABLE and block in on:
            block = on.index(block) + 1
            out.add(block)
        return out

    cover = above(k + 1) | above(TABLE if k == 0 else k)
    misplaced = range(k + 1, len(on) + 1)
    stacked = [b for b in misplaced if on[b - 1] != TABLE]
    return -k, len(cover), len(misplaced) + len(stacked)


def test_trained_on_4_blocks_the_greedy_policy_solves_5_and_6(prolog, tmp_path):
    config = load_config(SPEC.default_config(), lambda _name: SPEC.schema())
    summary = run(SPEC, config, tmp_path / "run", prolog=prolog, progress=False)
    summary.policy.close()
    assert summary.prepare["demonstrations"]["sources"] == ["scripted expert, noise 0.3, seed 100"]
    report = json.loads((tmp_path / "run" / "policy.json").read_text())["report"]
    assert {k: v["success"] for k, v in report["transfer"].items()} == {
        "5 blocks": 1.0,
        "6 blocks": 1.0,
    }
    with Policy.load(tmp_path / "run", prolog=prolog) as policy:
        for n in (5, 6):
            ev = evaluate(BlocksEnv(n), policy, episodes=500, seed=11)
            assert ev.mean("success") == 1.0, n
            expert = [expert_steps(BlocksEnv(n), episode_seed(11, j)) for j in range(500)]
            assert ev.mean("steps") <= 1.05 * np.mean(expert), n
        # Why it transfers: wherever the greedy rule chooses, on 4 to 8 blocks, every
        # instance of the chosen r-action is a move that cannot be part of a loop.
        rng = np.random.default_rng(0)
        for i in range(250):
            on = random_configuration(4 + i % 5, rng)
            if is_goal(on):
                continue
            decision = policy.act(KIND, state_term(on), rng)
            assert decision.id is not None, on
            for move in decision.offered[decision.id]:
                assert progresses(on, apply_move(on, *move.args)), (on, decision)
