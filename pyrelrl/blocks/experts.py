"""The scripted Blocks World expert: its demonstrations (for cloning and seeding) and a
teacher.

The expert builds the tower bottom up. If the next block to place (K+1, on a tower of height
K) and its place (block K, or the table) are both clear it puts the block there; otherwise
it moves to the table the top block of the stack that covers the next block, or else of the
stack that covers its place. Every block then moves at most twice: at most ``2N - 1`` moves.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np

from pyrelrl.blocks.env import TABLE, BlocksEnv, Support, clear, legal_moves, tower_height
from pyrelrl.engine import Term
from pyrelrl.learn import Frame
from pyrelrl.learn.seeding import Demonstrations, Transition


def top_of(on: Sequence[Support], block: int) -> int:
    """The clear block at the top of the stack that stands on ``block``."""
    while not clear(on, block):
        block = on.index(block) + 1
    return block


def expert_choice(on: Sequence[Support]) -> tuple[int, Support]:
    """The expert's ``(block, to)`` in a configuration that is not the goal."""
    k = tower_height(on)
    if k == len(on):
        raise ValueError(f"the tower is complete: {list(on)}")
    nxt = k + 1
    if not clear(on, nxt):
        return top_of(on, nxt), TABLE
    if k == 0:
        return nxt, TABLE
    if not clear(on, k):
        return top_of(on, k), TABLE
    return nxt, k


def expert_move(
    on: Sequence[Support], rng: np.random.Generator | None = None, noise: float = 0.0
) -> Term:
    """The expert's move as an action term; with ``noise`` (and ``rng``) that share of its
    moves is a uniformly random legal move."""
    if noise and rng is not None and rng.random() < noise:
        moves = legal_moves(on)
        block, to = moves[int(rng.integers(len(moves)))]
    else:
        block, to = expert_choice(on)
    return Term("move", block, to)


class ExpertTeacher:
    """The noiseless expert as a teacher, asked only where no r-action applies (exploration,
    training with ``training.teacher``); its answer is induced as a new r-action."""

    def __init__(self) -> None:
        self.asked = 0

    def advise(
        self, kind: str, state: Term, rstate: Any, applicable: Mapping[int, list[Any]]
    ) -> Term | None:
        if applicable:
            return None
        (on,) = state.args
        if tower_height(on) == len(on):
            return None  # the goal: nothing to do
        self.asked += 1
        return expert_move(on)


def expert_episodes(n: int, env: BlocksEnv, noise: float, seed: int) -> Demonstrations:
    """``n`` episodes of the scripted expert on ``env``: frames for cloning, transitions for
    seeding (``noise``: the share of random moves)."""
    demos = Demonstrations(sources=[f"scripted expert, noise {noise}, seed {seed}"])
    for e in range(n):
        rng = np.random.default_rng([seed, e])
        state, _ = env.reset(seed=seed * 1000 + e)
        episode = []
        for i in range(env.max_steps):
            actions = dict.fromkeys(env.kinds, expert_move(env.on, rng, noise))
            demos.frames.append(Frame(state, actions, f"expert episode {e}", i, "scripted"))
            nxt, reward, done, truncated, _ = env.step(actions)
            episode.append(Transition(state, actions, reward, nxt, done))
            state = nxt
            if done or truncated:
                break
        demos.episodes.append(episode)
    return demos


def expert_steps(env: BlocksEnv, seed: int) -> int:
    """How many moves the noiseless expert needs from ``env.reset(seed=seed)``."""
    env.reset(seed=seed)
    kind = env.kinds[0]
    for t in range(1, env.max_steps + 1):
        _, _, done, _, _ = env.step({kind: expert_move(env.on)})
        if done:
            return t
    raise AssertionError(f"the expert did not finish within {env.max_steps} steps")
