"""KRK episodes: white moves are chosen by the caller, black replies by a fixed defence."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from pyrelrl.errors import InputError
from pyrelrl.krk.board import Board, Move, Position
from pyrelrl.krk.tablebase import Tablebase

ONGOING = "ongoing"
MATE = "mate"
STALEMATE = "stalemate"
ROOK_CAPTURED = "rook_captured"
TIMEOUT = "timeout"
OUTCOMES = (ONGOING, MATE, STALEMATE, ROOK_CAPTURED, TIMEOUT)
DEFENCES = ("optimal", "random")


@dataclass(frozen=True)
class Ply:
    """One half-move of an episode: the position before it and the move made."""

    position: Position
    move: Move


class KRKGame:
    """One KRK episode at a time: :meth:`reset`, then :meth:`play_white` until it ends."""

    def __init__(
        self,
        n: int = 8,
        tablebase: Tablebase | None = None,
        defence: str = "optimal",
        max_moves: int = 50,
        rng: np.random.Generator | None = None,
    ) -> None:
        if defence not in DEFENCES:
            raise InputError(f"defence must be one of {DEFENCES}, got {defence!r}")
        if tablebase is not None and tablebase.n != n:
            raise InputError(f"tablebase is for {tablebase.n}x{tablebase.n}, game is {n}x{n}")
        if defence == "optimal" and tablebase is None:
            raise InputError("the optimal defence needs a tablebase")
        if max_moves < 1:
            raise InputError(f"max_moves must be at least 1, got {max_moves}")
        self.board = Board.of(n)
        self.n = n
        self.tablebase = tablebase
        self.defence = defence
        self.max_moves = max_moves
        self.rng = rng if rng is not None else np.random.default_rng()
        self.position: Position | None = None
        self.outcome = ONGOING
        self.white_moves_made = 0
        self.history: list[Ply] = []
        self.start_dtm: int | None = None

    def reset(self, position: Position | None = None) -> Position:
        """Start from ``position`` (white to move) or a uniformly sampled won one."""
        if position is None:
            if self.tablebase is None:
                raise InputError("sampling a start position needs a tablebase")
            position = self.tablebase.sample_won_white(self.rng)
        if position.stm != "w" or not self.board.legal(position):
            raise InputError(f"start position must be legal with white to move: {position}")
        self.position = position
        self.outcome = ONGOING
        self.white_moves_made = 0
        self.history = []
        self.start_dtm = self.tablebase.dtm(position) if self.tablebase is not None else None
        return position

    def _current(self) -> Position:
        if self.position is None:
            raise RuntimeError("call reset() first")
        if self.outcome != ONGOING:
            raise RuntimeError(f"the game is over ({self.outcome})")
        return self.position

    def white_moves(self) -> list[Move]:
        """Legal white moves in the current position."""
        return self.board.white_moves(self._current())

    def black_reply(self, pos: Position) -> Move:
        """The defence's move in ``pos`` (black to move, at least one legal move)."""
        if self.defence == "optimal":
            assert self.tablebase is not None
            choices = self.tablebase.best_black_moves(pos)
        else:
            choices = self.board.black_moves(pos)
        return choices[int(self.rng.integers(len(choices)))]

    def play_white(self, move: Move) -> str:
        """Play ``move`` for white, let black answer, and return the outcome so far."""
        pos = self._current()
        board = self.board
        if not board.is_legal_move(pos, move):
            raise InputError(f"illegal white move {move} in {pos}")
        self.history.append(Ply(pos, move))
        self.white_moves_made += 1
        pos = board.apply(pos, move)
        self.position = pos
        replies = board.black_moves(pos)
        if not replies:
            self.outcome = MATE if board.in_check(pos) else STALEMATE
            return self.outcome
        reply = self.black_reply(pos)
        self.history.append(Ply(pos, reply))
        if board.is_capture(pos, reply):
            self.outcome = ROOK_CAPTURED
            return self.outcome
        self.position = board.apply(pos, reply)
        if self.white_moves_made >= self.max_moves:
            self.outcome = TIMEOUT
        return self.outcome
