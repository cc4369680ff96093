"""Helpers shared by the KRK tests: the clause-by-clause reference answer relrl's index must
reproduce, the learner's uncached answer, positions from square names, and random legal
positions."""

from __future__ import annotations

import numpy as np

from pyrelrl.engine import Term, Var, qualified, t
from pyrelrl.krk.board import Board, Position
from pyrelrl.krk.relational import KIND, position_term
from pyrelrl.learn import Domain


def clause_by_clause(d: Domain, s: Term) -> tuple[tuple, dict[int, list]]:
    """What calling every r_action clause of kind krk gives in ``s``, in relrl's format: the
    reference the index must reproduce exactly."""
    pairs, app = Var("Pairs"), Var("App")
    ident, action = Var("I"), Var("A")
    goal = t(
        ",",
        t(
            "findall",
            t("-", ident, action),
            t(
                ",",
                t(
                    ";",
                    qualified(d.module, t("r_action", ident, KIND, s, action, Var("_"))),
                    qualified(d.module, t("r_action", ident, KIND, s, action)),
                ),
                t("ground", action),
            ),
            Var("P0"),
        ),
        t(",", t("sort", Var("P0"), pairs), t("group_pairs_by_key", pairs, app)),
    )
    res = d.prolog.query_once(goal)
    assert res is not None
    return d.rstate(KIND, s), {p.args[0]: list(p.args[1]) for p in res["App"]}


def indexed(d: Domain, s: Term) -> tuple[tuple, dict[int, list]]:
    """The learner's answer, uncached."""
    d.clear_cache()
    return d.rstate_and_actions(KIND, s)


def P(wk: str, wr: str, bk: str, n: int = 8) -> Term:
    """The white-to-move state term of squares given by name, e.g. P("e6", "a7", "e8")."""
    b = Board.of(n)
    return position_term(Position(b.parse(wk), b.parse(wr), b.parse(bk), "w"), n)


def legal_positions(n: int, k: int, seed: int) -> list[Position]:
    """``k`` legal white-to-move positions (won or not) of the n x n board, no tablebase."""
    board = Board.of(n)
    rng = np.random.default_rng(seed)
    out: list[Position] = []
    while len(out) < k:
        sq = [tuple(int(v) for v in rng.integers(0, n, 2)) for _ in range(3)]
        pos = Position(sq[0], sq[1], sq[2], "w")
        if board.legal(pos):
            out.append(pos)
    return out
