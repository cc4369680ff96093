"""Frozen copy of KRK's evaluation environment before the fast path (issue 24), for
benchmarks/krk_speed.py only: :class:`KRKEnv` converting every move term afresh (its
``revisits`` and ``step`` as they were), played by the core's evaluation with a plain
generic :class:`~pyrelrl.learn.Domain` answer path. Never used by pyrelrl.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

import numpy as np

from pyrelrl.krk.board import Board, Position
from pyrelrl.krk.game import MATE, ONGOING, KRKGame
from pyrelrl.krk.relational import KIND, Rewards, position_term, term_move
from pyrelrl.krk.tablebase import Tablebase


def leads_back(board: Board, pos: Position, action: Any, visited: set[Position]) -> bool:
    """The old rule of ``avoid_revisits``: the move term converted on every call."""
    return board.apply(pos, term_move(action)) in visited


class KRKEnv:
    """The old :class:`pyrelrl.krk.relational.KRKEnv` (evaluation uses reset, revisits and
    step only)."""

    kinds = (KIND,)

    def __init__(self, tablebase: Tablebase, *, defence: str = "optimal", max_moves: int = 50):
        self.tb = tablebase
        self.n = tablebase.n
        self.game = KRKGame(self.n, tablebase, defence=defence, max_moves=max_moves)
        self.rewards = Rewards()
        self._visited: set[Position] = set()

    def reset(
        self, *, seed: int | None = None, options: dict[str, Any] | None = None
    ) -> tuple[Any, dict[str, Any]]:
        rng = np.random.default_rng(seed)
        self.game.rng = rng
        start = (options or {}).get("start")
        if start is None:
            start = self.tb.sample_won_white(rng)
        pos = self.game.reset(start)
        self._visited = set()
        return position_term(pos, self.n), {"dtm": self.game.start_dtm}

    def revisits(self, kind: str, action: Any) -> bool:
        pos = self.game.position
        assert pos is not None
        return leads_back(self.game.board, pos, action, self._visited)

    def step(self, actions: Mapping[str, Any]) -> tuple[Any, float, bool, bool, dict[str, Any]]:
        move = term_move(actions[KIND])
        before = self.game.position
        outcome = self.game.play_white(move)
        assert before is not None
        self._visited.add(self.game.board.apply(before, move))
        r = self.rewards
        info: dict[str, Any] = {}
        if outcome == ONGOING:
            assert self.game.position is not None
            return position_term(self.game.position, self.n), r.step, False, False, info
        info = {
            "outcome": outcome,
            "mate": outcome == MATE,
            "moves": self.game.white_moves_made,
            "dtm": self.game.start_dtm,
        }
        reward = r.step + (r.mate if outcome == MATE else r.fail)
        state = position_term(self.game.position, self.n) if self.game.position else None
        return state, reward, True, False, info
