"""The chapter's Exhibit 1 on a board: its r-state's extension and where it applies.

The chapter: the r-state "kings in opposition and rook divides kings" covers more than 3,000
positions, and Exhibit 1's r-action (a rook move after which the rook is not threatened and
the three pieces form an L) applies in more than 1,000 of them. ``domains/krk/exhibit1.pl``
states the r-action; this module counts both on the exact tablebase's legal positions, and
checks the r-action against Figure 1's manoeuvre found by plain move generation (a safe rook
check along the black king's line across the kings'), which must agree position by position.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

from pyrelrl.engine import Prolog, Term, Var, qualified
from pyrelrl.krk.board import Board, Move, Position, chebyshev
from pyrelrl.krk.relational import position_term, rules_path, term_move, term_position
from pyrelrl.learn import Domain
from pyrelrl.paths import domain_dir

R_ACTION = 0
"""Exhibit 1's id in ``exhibit1.pl`` (the chapter numbers it 2)."""


def exhibit1_path() -> Path:
    """``domains/krk/exhibit1.pl``."""
    return domain_dir("krk") / "exhibit1.pl"


def divides(pos: Position) -> bool:
    """rook_divides/2: the rook's file strictly between the kings' files, or its rank
    strictly between their ranks."""
    wk, wr, bk = pos.wk, pos.wr, pos.bk
    return any(min(wk[a], bk[a]) < wr[a] < max(wk[a], bk[a]) for a in (0, 1))


def figure1_moves(board: Board, pos: Position) -> set[Move]:
    """Figure 1's manoeuvre by move generation: with the kings in opposition and the rook
    between them, the rook moves onto the black king's line across the kings' and is not
    left next to the black king unguarded."""
    wk, bk = pos.wk, pos.bk
    on_file = wk[0] == bk[0] and abs(wk[1] - bk[1]) == 2
    on_rank = wk[1] == bk[1] and abs(wk[0] - bk[0]) == 2
    if not (on_file or on_rank) or not divides(pos):
        return set()
    axis = 1 if on_file else 0  # kings on a file: the rook goes to the black king's rank
    return {
        m
        for m in board.white_moves(pos)
        if m.piece == "rook"
        and m.to[axis] == bk[axis]
        and not (chebyshev(m.to, bk) == 1 and chebyshev(m.to, wk) != 1)
    }


def exhibit1_report(n: int, *, prolog: Prolog | None = None) -> dict[str, Any]:
    """Counts on the n x n board: ``rstate_extension`` (legal white-to-move positions with
    the kings in opposition and the rook dividing them), ``applies_positions`` (those where
    Exhibit 1 has an instance), its instances, the same restricted to won positions, and
    ``figure1_disagreements`` (positions where the r-action's moves differ from
    :func:`figure1_moves`; 0 when the r-action is the manoeuvre)."""
    from pyrelrl.krk.spec import tablebase

    board = Board.of(n)
    tb = tablebase(n)
    with Domain(rules_path(), prolog=prolog) as domain:
        domain.consult_extra(exhibit1_path())
        res = domain.prolog.query_once(
            qualified(domain.module, Term("exhibit1_extension", n, Var("Ps")))
        )
    assert res is not None, "exhibit1_extension/2 is det"
    extension = applies = instances = won_ext = won_applies = 0
    disagreements: list[str] = []
    for p in res["Ps"]:
        _, pos = term_position(p.args[0])
        moves = {term_move(m) for m in p.args[1]}
        won = tb.result(pos) == "win"
        extension += 1
        won_ext += won
        if moves:
            applies += 1
            won_applies += won
            instances += len(moves)
        if moves != figure1_moves(board, pos) and len(disagreements) < 10:
            disagreements.append(str(position_term(pos, n)))
    return {
        "size": n,
        "r_action": R_ACTION,
        "rstate": ["opposition(yes)", "rook_divides(yes)"],
        "positions": "legal, white to move",
        "rstate_extension": extension,
        "applies_positions": applies,
        "instances": instances,
        "won_rstate_extension": won_ext,
        "won_applies_positions": won_applies,
        "figure1_disagreements": disagreements,
        "chapter": {"rstate_extension": "more than 3,000", "applies_positions": "more than 1,000"},
    }
