"""The Blocks World simulator: N numbered blocks on a table, one tower 1..N to build.

A configuration is a tuple ``on`` where ``on[i - 1]`` is what block ``i`` stands on: a block
number or ``"table"``. The state term handed to Prolog is ``blocks([S1, ..., SN])`` (what
``domains/blocks/rules.pl`` reads). A move ``move(X, To)`` takes a clear block ``X`` onto
another clear block ``To`` or onto the table (not from the table). The goal: block 1 on the
table and block ``i + 1`` on block ``i`` for every ``i``, in that order.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np

from pyrelrl.engine import Term

TABLE = "table"
Support = int | str
On = tuple[Support, ...]

GOAL_REWARD = 10.0
STEP_REWARD = -1.0


def clear(on: Sequence[Support], block: int) -> bool:
    """Whether no block stands on ``block``."""
    return block not in on


def legal_moves(on: Sequence[Support]) -> list[tuple[int, Support]]:
    """Every legal ``(block, to)`` of ``on``, blocks in increasing order, the table first."""
    tops = [b for b in range(1, len(on) + 1) if clear(on, b)]
    moves: list[tuple[int, Support]] = []
    for x in tops:
        if on[x - 1] != TABLE:
            moves.append((x, TABLE))
        moves.extend((x, y) for y in tops if y != x)
    return moves


def apply_move(on: Sequence[Support], block: int, to: Support) -> On:
    """The configuration after a move; a ``ValueError`` if it is not legal."""
    if (block, to) not in legal_moves(on):
        raise ValueError(f"illegal move move({block}, {to}) in {list(on)}")
    out = list(on)
    out[block - 1] = to
    return tuple(out)


def tower_height(on: Sequence[Support]) -> int:
    """How many blocks 1..K already stand in order on the table."""
    below: Support = TABLE
    for k, support in enumerate(on):
        if support != below:
            return k
        below = k + 1
    return len(on)


def is_goal(on: Sequence[Support]) -> bool:
    return tower_height(on) == len(on)


def random_configuration(n: int, rng: np.random.Generator) -> On:
    """Blocks in random order, each onto the table or onto the top of a random stack (the
    goal is possible; :meth:`BlocksEnv.reset` skips it)."""
    on: list[Support] = [TABLE] * n
    tops: list[int] = []
    for b in rng.permutation(n) + 1:
        choice = int(rng.integers(len(tops) + 1))
        if choice < len(tops):
            on[int(b) - 1] = tops[choice]
            tops[choice] = int(b)
        else:
            tops.append(int(b))
    return tuple(on)


def state_term(on: Sequence[Support]) -> Term:
    """``blocks([S1, ..., SN])``."""
    return Term("blocks", list(on))


class BlocksEnv:
    """Blocks World for one kind, ``stack``: +10 on reaching the tower, -1 per other step, at
    most ``steps_per_block * n`` steps.

    ``reset(options={"start": on})`` starts from a given configuration (a sequence of
    supports), for evaluations from fixed starts; random starts are never the goal.
    """

    def __init__(
        self, n: int = 4, kinds: tuple[str, ...] = ("stack",), steps_per_block: int = 4
    ) -> None:
        if n < 1:
            raise ValueError(f"a Blocks World needs a block, not {n}")
        self.n = n
        self.kinds = kinds
        self.max_steps = steps_per_block * n
        self.rng = np.random.default_rng(0)
        self.on: On = (TABLE,) * n
        self.t = 0

    def state(self) -> Term:
        return state_term(self.on)

    def reset(
        self, *, seed: int | None = None, options: dict[str, Any] | None = None
    ) -> tuple[Term, dict[str, Any]]:
        if seed is not None:
            self.rng = np.random.default_rng(seed)
        start = (options or {}).get("start")
        if start is not None:
            if len(start) != self.n:
                raise ValueError(f"a start of {len(start)} blocks for a world of {self.n}")
            self.on = tuple(start)
        else:
            self.on = random_configuration(self.n, self.rng)
            while is_goal(self.on):
                self.on = random_configuration(self.n, self.rng)
        self.t = 0
        # An episode that ends before its first step (no r-action applies) reports this.
        return self.state(), {"success": False}

    def step(self, actions: Mapping[str, Any]) -> tuple[Term, float, bool, bool, dict[str, Any]]:
        block, to = actions[self.kinds[0]].args
        self.on = apply_move(self.on, block, to)
        self.t += 1
        done = is_goal(self.on)
        reward = GOAL_REWARD if done else STEP_REWARD
        truncated = not done and self.t >= self.max_steps
        return self.state(), reward, done, truncated, {"success": done}
