"""White players that produce expert traces: tablebase-optimal, noisy-optimal and a heuristic."""

from __future__ import annotations

from typing import Protocol

import numpy as np

from pyrelrl.errors import InputError
from pyrelrl.krk.board import Board, Move, Position, chebyshev
from pyrelrl.krk.tablebase import Tablebase


class Expert(Protocol):
    """Anything that picks a legal white move; ``name`` is written into traces."""

    name: str

    def choose(self, board: Board, pos: Position, rng: np.random.Generator) -> Move:
        """A legal white move in ``pos`` (white to move, not over)."""
        ...


def _pick(moves: list[Move], rng: np.random.Generator) -> Move:
    return moves[int(rng.integers(len(moves)))]


class OptimalExpert:
    """Fastest mate from the tablebase, ties broken uniformly with the given rng."""

    def __init__(self, tablebase: Tablebase, name: str = "optimal") -> None:
        self.tablebase = tablebase
        self.name = name

    def choose(self, board: Board, pos: Position, rng: np.random.Generator) -> Move:
        """A uniformly chosen fastest-mating move."""
        return _pick(self.tablebase.best_white_moves(pos), rng)


class NoisyExpert:
    """Optimal play, except that with probability ``eps`` a uniformly random move.

    With ``keep_win`` the random move is drawn among those that keep the position won, so the
    expert is slow but never throws the win away.
    """

    def __init__(
        self,
        tablebase: Tablebase,
        eps: float = 0.3,
        keep_win: bool = False,
        name: str | None = None,
    ) -> None:
        if not 0.0 <= eps <= 1.0:
            raise InputError(f"eps must lie in [0, 1], got {eps}")
        self.tablebase = tablebase
        self.optimal = OptimalExpert(tablebase)
        self.eps = eps
        self.keep_win = keep_win
        default = f"noisy-safe-{eps:g}" if keep_win else f"noisy-{eps:g}"
        self.name = name if name is not None else default

    def choose(self, board: Board, pos: Position, rng: np.random.Generator) -> Move:
        """Random move with probability eps, else an optimal one."""
        if rng.random() >= self.eps:
            return self.optimal.choose(board, pos, rng)
        moves = board.white_moves(pos)
        if self.keep_win:
            won = [m for m in moves if self.tablebase.dtm(board.apply(pos, m)) is not None]
            moves = won or moves
        return _pick(moves, rng)


def confinement_area(n: int, wr: tuple[int, int], bk: tuple[int, int]) -> int:
    """Squares of the rectangle the rook's file and rank fence the black king into."""
    if bk[0] == wr[0] or bk[1] == wr[1]:
        return n * n  # on the rook's line the king is not fenced in along it
    cols = wr[0] if bk[0] < wr[0] else n - 1 - wr[0]
    rows = wr[1] if bk[1] < wr[1] else n - 1 - wr[1]
    return cols * rows


class HeuristicExpert:
    """One-ply lookahead without a tablebase: mate, keep the rook, shrink the box, approach.

    It often mates but is far from optimal, which is what a weaker teacher should be.
    """

    def __init__(self, name: str = "heuristic") -> None:
        self.name = name

    def score(self, board: Board, pos: Position, move: Move) -> float:
        """Higher is better for white."""
        after = board.apply(pos, move)
        replies = board.black_moves(after)
        if not replies:
            return 1e9 if board.in_check(after) else -1e9
        if any(m.to == after.wr for m in replies):
            return -1e8
        n = board.n
        area = confinement_area(n, after.wr, after.bk)
        edge = min(after.bk[0], after.bk[1], n - 1 - after.bk[0], n - 1 - after.bk[1])
        # Keeping the rook near its king stops black from chasing it away and undoing the box.
        guard = 1 if chebyshev(after.wk, after.wr) == 1 else 0
        return (
            -10.0 * area
            - 3.0 * len(replies)
            - 2.0 * chebyshev(after.wk, after.bk)
            - 4.0 * edge
            + 3.0 * guard
        )

    def choose(self, board: Board, pos: Position, rng: np.random.Generator) -> Move:
        """A best-scoring move, ties broken uniformly."""
        moves = board.white_moves(pos)
        scores = np.array([self.score(board, pos, m) for m in moves])
        best = np.flatnonzero(scores == scores.max())
        return moves[int(best[rng.integers(best.size)])]


class RandomExpert:
    """Uniformly random legal moves: a floor for comparisons."""

    def __init__(self, name: str = "random") -> None:
        self.name = name

    def choose(self, board: Board, pos: Position, rng: np.random.Generator) -> Move:
        """A uniformly random legal move."""
        return _pick(board.white_moves(pos), rng)
