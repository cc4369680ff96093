"""The tablebase's judgement of white moves and r-actions: moves wasted against optimal
defence. Quality seeding (an oracle), ``krk aliasing`` and ``krk waste`` all use it."""

from __future__ import annotations

from typing import Any

import numpy as np

from pyrelrl.krk.board import Move, Position
from pyrelrl.krk.relational import term_move
from pyrelrl.krk.tablebase import Tablebase

#: Wasted moves charged for a move that throws the win away (stalemate, rook lost).
LOSS = 30.0


def move_delta(tb: Tablebase, pos: Position, move: Move, loss: float) -> float:
    """White moves a move wastes against optimal defence (0 for an optimal move), from the
    tablebase; ``loss`` for a move that throws the win away (stalemate, rook lost)."""
    board = tb.board
    after = board.apply(pos, move)
    if not board.black_moves(after):
        return 0.0 if board.in_check(after) else loss
    d_after = tb.dtm(after)
    d0 = tb.dtm(pos)
    if d_after is None or d0 is None:
        return loss
    return float(d_after - (d0 - 1))


def r_action_wastes(
    tb: Tablebase, pos: Position, app: dict[int, list[Any]], loss: float
) -> dict[int, float]:
    """Per applicable r-action, the mean :func:`move_delta` of its instances in ``pos``
    (what a greedy policy that plays a uniformly chosen instance wastes there)."""
    deltas: dict[Any, float] = {}
    out: dict[int, float] = {}
    for i, moves in app.items():
        vals = []
        for m in moves:
            d = deltas.get(m)
            if d is None:
                d = move_delta(tb, pos, term_move(m), loss)
                deltas[m] = d
            vals.append(d)
        out[i] = float(np.mean(vals))
    return out
