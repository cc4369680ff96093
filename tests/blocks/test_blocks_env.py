"""The Blocks World simulator and its scripted expert, in Python alone."""

from __future__ import annotations

import numpy as np
import pytest

from pyrelrl.blocks.env import (
    TABLE,
    BlocksEnv,
    apply_move,
    is_goal,
    legal_moves,
    random_configuration,
    tower_height,
)
from pyrelrl.blocks.experts import ExpertTeacher, expert_choice, expert_episodes, expert_move
from pyrelrl.engine import Term


def test_moves_take_a_clear_block_onto_a_clear_block_or_off_a_block_to_the_table():
    on = (TABLE, 1, TABLE, 3)  # 2 on 1, 4 on 3
    assert legal_moves(on) == [(2, TABLE), (2, 4), (4, TABLE), (4, 2)]
    assert apply_move(on, 4, 2) == (TABLE, 1, TABLE, 2)
    with pytest.raises(ValueError, match="illegal move"):
        apply_move(on, 1, TABLE)  # 1 is covered
    with pytest.raises(ValueError, match="illegal move"):
        apply_move((TABLE, TABLE, TABLE), 2, TABLE)  # already on the table


def test_the_tower_is_the_prefix_1_to_k_standing_in_order_on_the_table():
    assert tower_height((2, TABLE, TABLE)) == 0  # block 1 is on 2
    assert tower_height((TABLE, 1, TABLE, 2)) == 2  # 4 on 2 is not in order
    assert tower_height((TABLE, 1, 2, 3)) == 4 and is_goal((TABLE, 1, 2, 3))
    assert tower_height((TABLE, 3, 1)) == 1  # 3 on 1, 2 on 3: only 1 is placed


def test_an_episode_pays_ten_at_the_tower_and_minus_one_per_other_step():
    env = BlocksEnv(3)
    state, info = env.reset(options={"start": (2, TABLE, TABLE)})
    assert state == Term("blocks", [2, TABLE, TABLE]) and info == {"success": False}
    rewards = []
    for block, to in [(1, TABLE), (2, 1), (3, 2)]:
        _, reward, done, truncated, info = env.step({"stack": Term("move", block, to)})
        rewards.append(reward)
    assert rewards == [-1.0, -1.0, 10.0] and done and not truncated and info["success"]


def test_an_unsolved_episode_is_truncated_after_steps_per_block_times_n_moves():
    env = BlocksEnv(3, steps_per_block=2)
    env.reset(options={"start": (TABLE, TABLE, TABLE)})
    moves = [(2, 3), (2, TABLE)] * 3
    ends = [env.step({"stack": Term("move", *m)})[3] for m in moves]
    assert ends == [False] * 5 + [True]


@pytest.mark.parametrize("n", [3, 4, 5, 6, 8])
def test_random_starts_are_never_the_goal_and_the_expert_needs_at_most_2n_minus_1(n):
    env = BlocksEnv(n)
    for seed in range(300):
        env.reset(seed=seed)
        assert not is_goal(env.on)
        for _ in range(2 * n - 1):
            env.step({"stack": expert_move(env.on)})
            if is_goal(env.on):
                break
        assert is_goal(env.on), seed


def test_random_configurations_reach_every_shape_of_three_blocks():
    rng = np.random.default_rng(0)
    seen = {random_configuration(3, rng) for _ in range(2000)}
    assert len(seen) == 13  # every Blocks World state of three blocks


def test_the_expert_places_the_next_block_or_clears_it_then_its_place():
    assert expert_choice((2, TABLE, TABLE)) == (1, TABLE)  # the base to the table
    assert expert_choice((TABLE, 3, 1)) == (2, TABLE)  # clear 3, the next block
    assert expert_choice((TABLE, TABLE, 1)) == (3, TABLE)  # clear 1, the next block's place
    assert expert_choice((TABLE, 1, TABLE)) == (3, 2)


def test_demonstrations_are_seeded_and_the_teacher_answers_only_where_nothing_applies():
    a = expert_episodes(5, BlocksEnv(4), 0.3, seed=1)
    b = expert_episodes(5, BlocksEnv(4), 0.3, seed=1)
    assert [f.actions for f in a.frames] == [f.actions for f in b.frames]
    assert len(a.episodes) == 5 and all(ep[-1].done for ep in a.episodes)
    teacher = ExpertTeacher()
    state = Term("blocks", [2, TABLE, TABLE])
    assert teacher.advise("stack", state, (), {1: []}) is None
    assert teacher.advise("stack", state, (), {}) == Term("move", 1, TABLE)
    assert teacher.advise("stack", Term("blocks", [TABLE, 1, 2]), (), {}) is None
    assert teacher.asked == 1
