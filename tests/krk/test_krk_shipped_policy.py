"""The shipped policy played and inspected: its plain-swipl form chooses as Python does,
avoid_revisits breaks its 12x12 loops, recorded games and the waste and aliasing reports.
One loaded copy for the whole module (one open Domain per module)."""

from __future__ import annotations

from collections.abc import Iterator
from dataclasses import replace
from functools import partial

import numpy as np
import pytest

from pyrelrl.engine import Term
from pyrelrl.krk.evaluation import GameLog, evaluate_on
from pyrelrl.krk.judgement import LOSS, move_delta, r_action_wastes
from pyrelrl.krk.relational import KIND
from pyrelrl.krk.tablebase import Tablebase
from pyrelrl.learn import Policy
from tests.krk.krk_parity import POLICY, run_swipl


@pytest.fixture(scope="module")
def policy() -> Iterator[Policy]:
    with Policy.load(POLICY) as p:
        yield p


def test_plain_swipl_loads_the_policy_folder_and_chooses_as_python(policy):
    """``swipl load.pl`` (relrl, rules, learned r-actions, fallback.pl, policy.pl in order)
    answers relrl:best_action/5 with the r-action Python's Policy chooses."""
    goal = (
        "S = krk(8, sq(4,5), sq(0,0), sq(4,7)), "
        "relrl:best_action(krk, krk, S, Id, Moves), "
        "format('~w ~q~n', [Id, Moves])"
    )
    res = run_swipl(goal, [POLICY / "load.pl"])
    assert res.returncode == 0, res.stderr
    ident, moves = res.stdout.strip().split(" ", 1)
    state = Term("krk", 8, Term("sq", 4, 5), Term("sq", 0, 0), Term("sq", 4, 7))
    assert int(ident) == policy.act(KIND, state, np.random.default_rng(0)).id
    assert moves.startswith("[move(")


def test_avoiding_revisits_breaks_the_shipped_policys_loops(policy):
    """On 12x12 the bare greedy policy loops in aliased r-states; never moving back into a
    position of the same game, while another move is on offer, turns those games into mates
    (measured: 12 timeouts of 100 against none; 13 against 1 when ties were broken at
    random)."""
    tb = Tablebase.load_or_build(12)
    bare = evaluate_on(policy, tb, positions=100, seed=11, avoid_revisits=False)
    fresh = evaluate_on(policy, tb, positions=100, seed=11)
    assert fresh.extra["avoid_revisits"] and not bare.extra["avoid_revisits"]
    assert bare.timeouts > 0
    assert fresh.timeouts < bare.timeouts and fresh.mate_rate > bare.mate_rate
    assert fresh.draws == 0


def test_recorded_games_are_the_evaluated_ones_and_their_waste_adds_up(policy, tb8):
    """Recording changes no game; against optimal defence a mated game's wasted moves sum to
    its length beyond the start's dtm; no pick is better than the best offered r-action."""
    from pyrelrl.krk.onpolicy import waste_report

    d = policy.domain
    logs: list[GameLog] = []
    plain = evaluate_on(policy, tb8, positions=40, seed=5)
    recorded = evaluate_on(policy, tb8, positions=40, seed=5, record=logs)
    assert replace(recorded, seconds=0.0) == replace(plain, seconds=0.0)
    assert plain.mate_rate == 1.0 and [g.outcome for g in logs] == ["mate"] * 40
    for g in logs:
        assert g.moves[0][0] == g.start
        waste = sum(move_delta(tb8, p, m, LOSS) for p, m, _, _ in g.moves)
        assert waste == len(g.moves) - tb8.dtm(g.start)
    rep = waste_report(logs, tb8, d, after=5, top=8)
    assert rep["moves"] == sum(len(g.moves) for g in logs)
    assert rep["waste"] == pytest.approx(
        plain.mean_moves * 40 - sum(tb8.dtm(g.start) for g in logs)
    )
    rows = rep["rows"]
    assert [r["waste"] for r in rows] == sorted((r["waste"] for r in rows), reverse=True)
    assert all(r["excess"] >= 0.0 and r["picks"] > 0 for r in rows)
    assert rep["excess"] >= sum(r["excess"] for r in rows) - 1e-9


def test_waste_judges_each_move_against_what_the_game_offered(policy, tb5):
    """On 5x5 the shipped policy often has moves that lead back into a position of the game
    left out; the report judges every pick against the r-actions and instances that were on
    offer (the pick is always among them), not against every r-action of the position."""
    from pyrelrl.krk.onpolicy import waste_report
    from pyrelrl.krk.relational import leads_back, position_term
    from pyrelrl.learn.loop import offered

    d = policy.domain
    logs: list[GameLog] = []
    evaluate_on(policy, tb5, positions=40, seed=3, record=logs)
    filtered = 0
    excess = {"offered": 0.0, "all": 0.0}
    for g in logs:
        visited: set = set()
        for pos, move, _, rid in g.moves:
            _, app = d.rstate_and_actions("krk", position_term(pos, 5))
            every = offered(app, d.last_resorts())
            fresh = offered(
                app, d.last_resorts(), partial(leads_back, tb5.board, pos, visited=visited)
            )
            filtered += fresh != every
            assert rid in fresh
            for name, app_ in (("offered", fresh), ("all", every)):
                w = r_action_wastes(tb5, pos, app_, LOSS)
                excess[name] += (w[rid] - min(w.values())) * g.weight
            visited.add(tb5.board.apply(pos, move))
    assert filtered > 0 and excess["offered"] != pytest.approx(excess["all"])
    rep = waste_report(logs, tb5, d, top=50)
    assert rep["excess"] == pytest.approx(excess["offered"])
    plain = waste_report(logs, tb5, d, top=50, avoid_revisits=False)
    assert plain["excess"] == pytest.approx(excess["all"])
    assert all(r["excess"] >= 0.0 for r in rep["rows"])


def test_waste_judges_games_played_without_avoid_revisits_by_their_own_rule(policy, tb5):
    """Games played letting white move back are judged against everything offered: before
    the logs carried their rule, a pick whose every instance led back was looked up among
    the filtered r-actions and the report failed with a KeyError (5x5, 40 games)."""
    from pyrelrl.krk.onpolicy import waste_report

    d = policy.domain
    logs: list[GameLog] = []
    evaluate_on(policy, tb5, positions=40, seed=3, record=logs, avoid_revisits=False)
    assert logs and not any(g.avoid_revisits for g in logs)
    rep = waste_report(logs, tb5, d, top=50)
    assert rep == waste_report(logs, tb5, d, top=50, avoid_revisits=False)
    assert all(r["excess"] >= 0.0 for r in rep["rows"])


def test_aliasing_loss_is_lower_for_the_learned_picks_than_for_arbitrary_ones(policy, tb8):
    """On its own training board the learned Q-table picks better r-actions than one that
    rates every r-action the same (so the lowest id is picked)."""
    from pyrelrl.krk.aliasing import board_losses
    from pyrelrl.learn import QTable

    learned = board_losses(policy, tb8, 300, 3)
    arbitrary = board_losses(Policy(policy.domain, {KIND: QTable()}), tb8, 300, 3)
    assert sum(r.positions for r in learned.values()) == 300
    # Measured: 119 against 223 wasted moves.
    assert sum(r.loss for r in learned.values()) < 0.75 * sum(r.loss for r in arbitrary.values())
