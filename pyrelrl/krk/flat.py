"""The flat baseline: tabular Q-learning over ground (position, move) pairs, no relations.

``benchmarks/krk.py`` compares it with the relational pipeline (same rewards, same
defence, same evaluation starts).
"""

from __future__ import annotations

from typing import Any

import numpy as np

from pyrelrl.krk.board import Move, Position
from pyrelrl.krk.game import MATE, KRKGame
from pyrelrl.krk.relational import Rewards
from pyrelrl.krk.tablebase import Tablebase
from pyrelrl.learn import episode_seed


class FlatQ:
    """Tabular Q-learning over ground (position index, move) pairs, pure Python."""

    def __init__(
        self,
        tb: Tablebase,
        *,
        alpha: float = 0.1,
        gamma: float = 0.95,
        epsilon: float = 0.1,
        q_init: float = -1.0,
    ) -> None:
        self.tb = tb
        self.board = tb.board
        self.q: dict[int, dict[Move, float]] = {}
        self.alpha, self.gamma, self.epsilon, self.q_init = alpha, gamma, epsilon, q_init

    def _row(self, pos: Position) -> dict[Move, float]:
        key = self.board.index(pos)
        row = self.q.get(key)
        if row is None:
            row = {m: self.q_init for m in self.board.white_moves(pos)}
            self.q[key] = row
        return row

    def _choose(self, row: dict[Move, float], rng: np.random.Generator, eps: float) -> Move:
        moves = list(row)
        if eps > 0 and rng.random() < eps:
            return moves[int(rng.integers(len(moves)))]
        best = max(row.values())
        tied = [m for m in moves if row[m] == best]
        return tied[int(rng.integers(len(tied)))]

    def episode(
        self,
        start: Position | None,
        seed: int,
        *,
        learn: bool = True,
        max_moves: int = 50,
        defence: str = "optimal",
        rewards: Rewards | None = None,
    ) -> dict[str, Any]:
        """One episode (learning or greedy)."""
        r = rewards or Rewards()
        rng = np.random.default_rng(seed)
        game = KRKGame(self.tb.n, self.tb, defence=defence, max_moves=max_moves, rng=rng)
        pos = game.reset(start)
        eps = self.epsilon if learn else 0.0
        while True:
            row = self._row(pos)
            m = self._choose(row, rng, eps)
            outcome = game.play_white(m)
            if outcome == "ongoing":
                assert game.position is not None
                pos2 = game.position
                target = r.step + self.gamma * max(self._row(pos2).values())
                if learn:
                    row[m] += self.alpha * (target - row[m])
                pos = pos2
                continue
            reward = r.step + (r.mate if outcome == MATE else r.fail)
            if learn:
                row[m] += self.alpha * (reward - row[m])
            return {"outcome": outcome, "moves": game.white_moves_made, "dtm": game.start_dtm}

    def evaluate(self, starts: list[tuple[Position, int]], seed: int) -> float:
        """Greedy mate rate over ``starts``."""
        mates = 0
        for j, (pos, _) in enumerate(starts):
            if self.episode(pos, episode_seed(seed, j), learn=False)["outcome"] == MATE:
                mates += 1
        return mates / max(len(starts), 1)
