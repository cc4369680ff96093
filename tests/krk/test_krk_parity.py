"""The one greedy rule: on the shipped policy, Python's ``Policy.act`` chooses the r-action
that ``relrl:best_action/5`` answers in Prolog (``best_fresh_action/6`` with a list of
visited positions, for ``avoid_revisits``), position by position.

Both run in one engine: the policy folder is loaded by ``Policy.load`` (once per backend for
the whole module) and its ``policy.pl`` (q/3 and q_default/2 facts) consulted beside it.
Prolog answers a whole chunk of positions in one query. The every-position sweep is in
``test_krk_parity_all.py`` (slow tier).
"""

from __future__ import annotations

import json
from collections.abc import Iterator
from functools import partial

import numpy as np
import pytest

from pyrelrl.engine import BACKENDS, Term, Var, get_prolog, t
from pyrelrl.krk.board import Board, Position
from pyrelrl.krk.relational import KIND, position_term, term_move
from pyrelrl.krk.tablebase import Tablebase
from pyrelrl.learn import Domain, Policy, offered
from tests.krk.krk_index import P, clause_by_clause, indexed, legal_positions
from tests.krk.krk_parity import POLICY, compare, loaded, sampled_won


@pytest.fixture(scope="module", params=BACKENDS)
def shipped(request: pytest.FixtureRequest) -> Iterator[Policy]:
    """The shipped policy with its policy.pl facts, on one backend, for the whole module."""
    yield from loaded(get_prolog(request.param))


def test_python_and_prolog_choose_alike_on_sampled_positions(shipped, tb8):
    for n, positions in (
        (8, sampled_won(tb8, 600, 1)),
        (10, legal_positions(10, 150, 2)),
        (12, legal_positions(12, 150, 3)),
    ):
        res = compare(shipped, n, positions, seed=n)
        assert res["plain_disagree"] == res["fresh_disagree"] == 0, (n, res)
        # The visited lists do change the choice, so the second rule is really exercised.
        assert res["fresh_changed_choice"] > len(positions) // 3, (n, res)


def test_shipped_policy_answers_best_action(shipped):
    assert len(shipped.tables[KIND]) > 100
    meta = json.loads((POLICY / "policy.json").read_text())
    assert meta["domain"] == "krk" and meta["oracle_in_learner"] is False
    assert meta["extra_rules"] == ["../../fallback.pl"]
    s = P("e6", "a1", "e8")
    res = shipped.domain.prolog.query_once(
        t("best_action", "krk", KIND, s, Var("Id"), Var("Ms")), module="relrl"
    )
    assert res is not None and res["Ms"]
    assert res["Id"] == shipped.act(KIND, s, np.random.default_rng(0)).id


def test_prolog_best_fresh_action_leaves_out_what_leads_back(shipped):
    """relrl:best_fresh_action/6 is the Prolog side of avoid_revisits: with the successors
    of the best r-action's moves visited, it answers what Python's rule keeps and ranks
    first."""
    d, q = shipped.domain, shipped.tables[KIND]
    tb = Tablebase.load_or_build(8)
    board = tb.board
    rng = np.random.default_rng(6)
    checked = 0
    while checked < 5:
        pos = tb.sample_won_white(rng)
        s = position_term(pos, 8)
        rs, app = d.rstate_and_actions(KIND, s)
        if len(app) < 2:
            continue

        best = _best_fresh(d, s, [])["Id"]
        assert q[rs, best] == max(q[rs, i] for i in app)
        after = {board.apply(pos, term_move(m)) for m in app[best]}
        second = _best_fresh(d, s, [position_term(p, 8) for p in after])
        kept = offered(app, d.last_resorts(), partial(_leads, board, pos, into=after))
        assert best not in kept and second["Id"] in kept
        assert q[rs, second["Id"]] == max(q[rs, i] for i in kept)
        assert sorted(map(str, second["Ms"])) == sorted(map(str, kept[second["Id"]]))
        # Every successor visited: nothing fresh anywhere, so the plain best action.
        every = [position_term(board.apply(pos, m), 8) for m in board.white_moves(pos)]
        assert _best_fresh(d, s, every)["Id"] == best
        checked += 1


def test_a_cornered_white_king_walks_out_by_the_last_resort(shipped):
    """5x5, white king a1 kept in its corner by the black king on b3: the learned r-action
    met there and the moves of fallback 900001 are all rook moves, so under avoid_revisits
    the game would loop once every rook move led back (before the last resort, that was
    every 5x5 failure). The last resort 900002 (every safe move) is offered exactly then, in
    Python and in Prolog, and walks the king out.
    """
    d = shipped.domain
    assert d.last_resorts() == {900002}
    tb = Tablebase.load_or_build(5)
    board = tb.board
    pos = Position((0, 0), (4, 0), (1, 2), "w")  # WK a1, WR e1, BK b3
    s = position_term(pos, 5)
    _, app = d.rstate_and_actions(KIND, s)
    assert 900002 in app
    regular = [term_move(m) for i, ms in app.items() if i != 900002 for m in ms]
    assert {m.piece for m in regular} == {"rook"}
    assert 900002 not in offered(app, d.last_resorts())
    rook_after = {board.apply(pos, m) for m in regular}
    lead_back = partial(_leads, board, pos, into=rook_after)
    kept = offered(app, d.last_resorts(), lead_back)
    assert list(kept) == [900002]
    assert "king" in {term_move(m).piece for m in kept[900002]}
    fresh = _best_fresh(d, s, [position_term(p, 5) for p in rook_after])
    assert fresh["Id"] == 900002
    assert sorted(map(str, fresh["Ms"])) == sorted(map(str, kept[900002]))
    assert _best_fresh(d, s, [])["Id"] != 900002
    # The index answers 900002 from the post signatures (signature_test/3): still exactly
    # what its clause gives, like every other r-action.
    rng = np.random.default_rng(2)
    for _ in range(8):
        s = position_term(tb.sample_won_white(rng), 5)
        assert indexed(d, s) == clause_by_clause(d, s)


def _best_fresh(d: Domain, s: Term, visited: list[Term]) -> dict:
    goal = t("best_fresh_action", "krk", KIND, s, visited, Var("Id"), Var("Ms"))
    return d.prolog.query_once(goal, module="relrl")


def _leads(board: Board, pos: Position, move: Term, into: set[Position]) -> bool:
    return board.apply(pos, term_move(move)) in into
