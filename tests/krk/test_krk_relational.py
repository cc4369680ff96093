"""KRK relations in Prolog, move generation, the fast index, cloning and consistency."""

from __future__ import annotations

import json
from functools import partial
from pathlib import Path

import numpy as np
import pytest

from pyrelrl.engine import Term, Var, qualified, t
from pyrelrl.errors import InputError
from pyrelrl.krk.board import Board, Move, Position
from pyrelrl.krk.learning import clone_games, fallback_path, read_trace_games
from pyrelrl.krk.relational import (
    KIND,
    KRKDomain,
    move_term,
    position_term,
    term_move,
    term_position,
)
from pyrelrl.krk.tablebase import Tablebase


@pytest.fixture
def dom(prolog, tmp_path):
    d = KRKDomain(prolog=prolog, learned=tmp_path / "learned.pl")
    yield d
    d.reset_learned()


def P(wk: str, wr: str, bk: str, n: int = 8) -> Term:
    b = Board.of(n)
    return position_term(Position(b.parse(wk), b.parse(wr), b.parse(bk), "w"), n)


def feats(d: KRKDomain, s: Term) -> dict[str, object]:
    return {a.name: a.args[0] for a in d.rstate(KIND, s)}


def test_relations_on_hand_made_positions(dom):
    # Kings in opposition on the e-file, rook on the 7th rank dividing them: Figure 1's setup.
    f = feats(dom, P("e6", "a7", "e8"))
    assert f["opposition"] == "yes" and f["rook_divides"] == "yes"
    assert f["bk_edge"] == "edge" and f["box"] == Term("box", 1, 5)
    assert f["king_dist"] == "d2" and f["rook_threatened"] == "no"
    f = feats(dom, P("c3", "b7", "a8"))
    assert f["bk_edge"] == "corner" and f["rook_threatened"] == "yes"
    assert f["rook_protected"] == "no" and f["opposition"] == "no"
    f = feats(dom, P("c6", "b7", "a8"))
    assert f["rook_threatened"] == "no" and f["rook_protected"] == "yes"
    # Kings a knight's move apart with the rook between them: the L pattern.
    f = feats(dom, P("d6", "h7", "e8"))
    assert f["l_pattern"] == "yes" and f["opposition"] == "no"
    # Black king on the rook's rank (white king blocks): not fenced in.
    f = feats(dom, P("c4", "a4", "e4"))
    assert f["box"] == "open" and f["wk_box"] == "line"
    f = feats(dom, P("e4", "d5", "f6"))
    assert f["box"] == Term("box", 3, 4) and f["wk_box"] == "outside"
    assert f["bk_edge"] == "mid"
    assert feats(dom, P("a1", "h2", "e5"))["bk_edge"] == "centre"


def test_relations_are_board_size_independent(dom):
    # The same local picture near a corner gives the same r-state on 6x6 and 12x12.
    assert dom.rstate(KIND, P("c3", "b2", "a1", 6)) == dom.rstate(KIND, P("c3", "b2", "a1", 12))


def test_wk_behind_on_hand_made_positions(dom):
    # Rook a6 fences the black king on e7 into files b-h, ranks 7-8 (towards h and 8).
    assert feats(dom, P("e5", "a6", "e7"))["wk_behind"] == "none"  # pushing it to the edge
    assert feats(dom, P("g5", "a6", "e7"))["wk_behind"] == "one"  # beyond it on the files
    assert feats(dom, P("h8", "a6", "e7"))["wk_behind"] == "both"
    # Rook c4, black king e3: box d-h x 1-3; the white king on f1 pushes it back to the rook.
    assert feats(dom, P("f1", "c4", "e3"))["wk_behind"] == "both"
    assert feats(dom, P("c4", "a4", "e4"))["wk_behind"] == "open"  # on the rook's rank
    # Relative, so the same picture means the same on every board size.
    for n in (5, 8, 12):
        assert feats(dom, P("d3", "c2", "b1", n))["wk_behind"] == "none"
        assert feats(dom, P("a3", "c2", "b1", n))["wk_behind"] == "one"
    assert feats(dom, P("f4", "k7", "g6", 12))["wk_behind"] == "both"
    assert feats(dom, P("f4", "k7", "g6", 12))["box"] == Term("box", 4, 5)


def test_postconditions_check_mate_stalemate(dom):
    def sig(s, m):
        res = dom.prolog.query_once(qualified("krk", t("move_signature", s, m, Var("P"))))
        return {a.name: a.args[0] for a in res["P"]}

    board = Board.of(8)
    mv = lambda p, a, b: move_term(Move(p, board.parse(a), board.parse(b)))  # noqa: E731
    assert sig(P("e6", "a1", "e8"), mv("rook", "a1", "a8"))["outcome"] == "mate"
    assert sig(P("e6", "a7", "e8"), mv("rook", "a7", "a8"))["outcome"] == "mate"
    assert sig(P("a6", "h1", "a8"), mv("rook", "h1", "b1"))["outcome"] == "stalemate"
    assert sig(P("b6", "h2", "a8"), mv("rook", "h2", "h7"))["outcome"] == "quiet"
    s = sig(P("e6", "a1", "e8"), mv("rook", "a1", "a7"))
    assert s["box_change"] == "shrinks" and s["outcome"] == "quiet"
    s = sig(P("c3", "b2", "a1"), mv("king", "c3", "d4"))
    assert s["outcome"] == "hanging" and s["kings_change"] == "farther"
    # The rook crosses to the g-file (box a-f x 1-3, larger): the white king on f1 is no
    # longer beyond the black king on the files, only on the ranks.
    s = sig(P("f1", "c4", "e3"), mv("rook", "c4", "g4"))
    assert s["wk_behind_after"] == "one" and s["box_change"] == "grows"


@pytest.mark.parametrize("n", [5, 8, 12])
def test_prolog_moves_equal_python_moves(dom, n):
    tb_free = Board.of(n)
    rng = np.random.default_rng(n)
    checked = 0
    while checked < 40:
        sq = [tuple(int(v) for v in rng.integers(0, n, 2)) for _ in range(3)]
        pos = Position(sq[0], sq[1], sq[2], "w")
        if not tb_free.legal(pos):
            continue
        rows = dom.prolog.query_all(
            t("transition", KIND, position_term(pos, n), Var("M"), Var("_")), module="krk"
        )
        assert sorted(term_move(r["M"]) for r in rows) == sorted(tb_free.white_moves(pos))
        checked += 1


def test_term_round_trip_and_bad_terms():
    pos = Position((1, 2), (3, 4), (6, 7), "w")
    assert term_position(position_term(pos, 8)) == (8, pos)
    m = Move("rook", (3, 4), (3, 0))
    assert term_move(move_term(m)) == m
    with pytest.raises(InputError):
        term_move(Term("move", "queen", Term("sq", 0, 0), Term("sq", 0, 1)))
    with pytest.raises(InputError):
        term_position(Term("krk", 8, Term("sq", 0, 0)))


def _trace(tb: Tablebase, path: Path, games: int = 3) -> None:
    from pyrelrl.krk.experts import OptimalExpert
    from pyrelrl.krk.traces import generate_traces, write_traces

    plies, _ = generate_traces(tb, OptimalExpert(tb), games, seed=3)
    write_traces(path, plies)


def test_induction_from_tiny_trace_and_fast_index(dom, tb5, tmp_path):
    path = tmp_path / "tiny.jsonl"
    _trace(tb5, path)
    games = read_trace_games([path])
    st = clone_games(dom, games, "tiny.jsonl")
    white = sum(p.side == "w" for g in games for p in g)
    assert st.frames == white and st.induced + st.covered == white and st.induced >= 1
    text = (tmp_path / "learned.pl").read_text()
    assert "from tiny.jsonl game 0 ply 0 (optimal)" in text
    assert "transition(krk" in text and "box_change(" in text
    # Every expert move is now an instance of an r-action, and a second pass adds nothing.
    for g in games:
        for p in g:
            if p.side == "w":
                _, app = dom.rstate_and_actions(KIND, position_term(p.position, 5))
                assert any(move_term(p.move) in ms for ms in app.values())
    assert clone_games(dom, games).induced == 0
    # The signature index answers exactly what relrl's clause-by-clause applicable/4 does.
    rng = np.random.default_rng(0)
    for _ in range(30):
        s = position_term(tb5.sample_won_white(rng), 5)
        dom.clear_cache()
        assert dom.rstate_and_actions(KIND, s) == dom.generic_rstate_and_actions(s)


def test_fast_post_key_matches_post_features(dom, tb5):
    rng = np.random.default_rng(1)
    for _ in range(20):
        s = position_term(tb5.sample_won_white(rng), 5)
        rows = dom.prolog.query_all(
            t(
                ",",
                t("transition", KIND, s, Var("M"), Var("S2")),
                t(
                    ",",
                    t("post_key_fast", s, Var("S2"), Var("K")),
                    t(
                        "findall",
                        Var("V"),
                        t(
                            ",",
                            t("post_feature", KIND, Var("F")),
                            t("post_val", s, Var("S2"), Var("F"), Var("V")),
                        ),
                        Var("K2"),
                    ),
                ),
            ),
            module="krk",
        )
        assert rows and all(r["K"] == r["K2"] for r in rows)


def test_consistency_on_sampled_positions(dom, tb5, tmp_path):
    path = tmp_path / "t.jsonl"
    _trace(tb5, path, games=20)
    clone_games(dom, read_trace_games([path]))
    dom.consult_extra(fallback_path())
    rng = np.random.default_rng(2)
    states = [position_term(tb5.sample_won_white(rng), 5) for _ in range(150)]
    violations = dom.consistency(KIND, states)
    # Fallback r-actions have no preconditions, but a position without any safe king (or
    # rook) move exists, so even they can be missing in a few instances.
    fallback = [v for v in violations if v.id >= 900001]
    assert sum(v.instances - v.applicable for v in fallback) <= 0.05 * len(states)
    # Postconditions make some induced r-actions instance-dependent (the chapter's caveat);
    # the checker names them, each with how often it applied.
    assert all(0 < v.applicable < v.instances for v in violations)


@pytest.mark.parametrize(
    ("squares", "cls", "to"),
    [
        # Rook d4 guarded, black king e5 next to it: every shrinking rook move would land on
        # the black king's line, the kings cannot come closer and the white king already
        # stands next to its rook, so hold: the one safe move that neither lets the box grow
        # nor takes the kings apart (Kf3 leaves the rook hanging).
        (("e3", "d4", "e5"), "hold", "d3"),
        # Both shrinking rook moves (Re6, Rf4) leave the rook unguarded within the black
        # king's reach and the kings, two apart, cannot come closer, so guard: the king
        # move towards the rook that keeps the kings two apart (Kc4, Kc5 touch the black king).
        (("b4", "f6", "d5"), "guard", "c3"),
    ],
)
def test_fallback_neither_squeezes_nor_approaches_where_it_cannot(dom, squares, cls, to):
    """The fallback's later classes each give one king move here, never any safe move."""
    dom.consult_extra(fallback_path())
    s = P(*squares)
    got = dom.prolog.query_once(t("fallback_class", s, Var("C")), module="krk")["C"]
    assert str(got) == cls
    _, app = dom.rstate_and_actions(KIND, s)
    b = Board.of(8)
    assert [term_move(m) for m in app[900001]] == [Move("king", b.parse(squares[0]), b.parse(to))]
    assert len(app[900002]) > 1  # the safe moves a last "any safe move" class would offer


def test_fallback_squeezes_only_where_the_rook_stays_out_of_reach(dom):
    """White king a1, rook h4, black king e6: six rook moves shrink the box, but after Rc4,
    Rd4, Rf4 or Rg4 the black king answers by attacking the rook, which then has to run and
    give the box back. The fallback's squeezes are Rb4 and Rh5, beyond its next step."""
    dom.consult_extra(fallback_path())
    s = P("a1", "h4", "e6")
    b = Board.of(8)
    _, app = dom.rstate_and_actions(KIND, s)
    assert sorted(term_move(m) for m in app[900001]) == [
        Move("rook", b.parse("h4"), b.parse(x)) for x in ("b4", "h5")
    ]

    def shrinks(m: Term) -> bool:
        post = dom.prolog.query_once(t("move_signature", s, m, Var("P")), module="krk")["P"]
        return any(a.name == "box_change" and str(a.args[0]) == "shrinks" for a in post)

    rook = [m for m in app[900002] if term_move(m).piece == "rook"]
    assert {term_move(m).to for m in rook if shrinks(m)} == {
        b.parse(x) for x in ("b4", "c4", "d4", "f4", "g4", "h5")
    }


def test_fallback_squeezes_where_the_white_king_can_guard_the_rook(dom, tb8):
    """White king b3, rook c4, black king e6: after Rd4 or Rc5 the black king can attack the
    rook (Ke5, Kd6), but the white king guards it the move after (Kc3, Kb4). Both are optimal
    moves, which the fallback used to refuse for a hold class that wasted moves."""
    dom.consult_extra(fallback_path())
    s = P("b3", "c4", "e6")
    got = dom.prolog.query_once(t("fallback_class", s, Var("C")), module="krk")["C"]
    assert str(got) == "squeeze"
    b = Board.of(8)
    _, app = dom.rstate_and_actions(KIND, s)
    moves = sorted(term_move(m) for m in app[900001])
    assert moves == [Move("rook", b.parse("c4"), b.parse(x)) for x in ("c5", "d4")]
    p = Position(b.parse("b3"), b.parse("c4"), b.parse("e6"), "w")
    assert all(tb8.dtm(b.apply(p, m)) == tb8.dtm(p) - 1 for m in moves)
    # Out of the white king's reach the same squeeze stays refused.
    far = P("a1", "c4", "e6")
    _, app = dom.rstate_and_actions(KIND, far)
    assert Move("rook", b.parse("c4"), b.parse("d4")) not in {term_move(m) for m in app[900001]}


def test_shipped_policy_answers_best_action(prolog):
    from pyrelrl.krk.learning import load_policy
    from pyrelrl.paths import domain_dir

    folder = domain_dir("krk") / "policies" / "default"
    d, q = load_policy(folder)
    assert len(q) > 100
    meta = json.loads((folder / "README.json").read_text())
    assert meta["size"] == 8
    s = P("e6", "a1", "e8")
    res = d.prolog.query_once(
        t("best_action", "krk", KIND, s, Var("Id"), Var("Ms")), module="relrl"
    )
    assert res is not None and res["Ms"]


def test_move_delta_and_optimal_ties(tb5):
    from pyrelrl.krk.learning import move_delta, with_optimal_ties
    from pyrelrl.krk.traces import TracePly

    board = tb5.board
    rng = np.random.default_rng(4)
    for _ in range(20):
        pos = tb5.sample_won_white(rng)
        best = set(tb5.best_white_moves(pos))
        for m in board.white_moves(pos):
            d = move_delta(tb5, pos, m, loss=30.0)
            assert (d == 0.0) == (m in best) and d >= 0.0
    # A mating move wastes nothing, a stalemating one costs the loss (5x5, kings b3 / a1).
    pos = Position(board.parse("b3"), board.parse("e2"), board.parse("a1"), "w")
    kinds = set()
    for m in board.white_moves(pos):
        after = board.apply(pos, m)
        if not board.black_moves(after):
            mate = board.in_check(after)
            kinds.add(mate)
            assert move_delta(tb5, pos, m, 30.0) == (0.0 if mate else 30.0)
    assert kinds == {True, False}
    ply = TracePly(0, 0, 5, pos, tb5.best_white_moves(pos)[0], "optimal")
    (game,) = with_optimal_ties([[ply]], tb5)
    assert {p.move for p in game} == set(tb5.best_white_moves(pos))
    assert [p.expert for p in game].count("optimal") == 1


def test_quality_seed_ranks_the_optimal_class_first(dom, tb5, tmp_path):
    from pyrelrl.krk.learning import move_delta, quality_seed, with_optimal_ties
    from pyrelrl.learn import QTable

    path = tmp_path / "t.jsonl"
    _trace(tb5, path, games=10)
    games = with_optimal_ties(read_trace_games([path]), tb5)
    clone_games(dom, games)
    q = QTable(-62.0)
    frames = quality_seed(dom, q, games, tb5)
    assert frames > 0 and len(q) > 0
    assert all(-60.0 <= v <= -10.0 for _, v in q.values.items())
    # Seeded from one position, an r-action all of whose instances are optimal gets the top
    # value and one whose instances all lose the rook or stalemate the bottom.
    pos = games[0][0].position
    one = QTable(-62.0)
    assert quality_seed(dom, one, [[games[0][0]]], tb5) == 1
    rs, app = dom.rstate_and_actions(KIND, position_term(pos, 5))
    best = {move_term(m) for m in tb5.best_white_moves(pos)}
    tops = [i for i, ms in app.items() if i < 900001 and set(ms) <= best]
    assert tops and all(one[rs, i] == pytest.approx(-10.0) for i in tops)
    # The fallback is judged by its moves like every other r-action; the last resort, never
    # offered beside them, is not seeded at all.
    dom.consult_extra(fallback_path())
    fb = QTable(-62.0)
    quality_seed(dom, fb, [[games[0][0]]], tb5)
    rs, app = dom.rstate_and_actions(KIND, position_term(pos, 5))
    waste = np.mean([move_delta(tb5, pos, term_move(m), 30.0) for m in app[900001]])
    assert fb[rs, 900001] == pytest.approx(-60.0 + 50.0 / (1.0 + waste))
    assert (rs, 900002) not in fb.values


def _post_values(body: object, name: str) -> list[str]:
    """The last arguments of the ``name`` goals of a clause body (conjunctions walked)."""
    if not isinstance(body, Term):
        return []
    if body.name in (",", ":"):
        return [v for a in body.args for v in _post_values(a, name)]
    return [str(body.args[-1])] if body.name == name else []


def test_box_change_prior_moves_exactly_the_r_actions_whose_postcondition_says_so(
    dom, tb5, tmp_path
):
    from pyrelrl.krk.learning import add_box_change_prior, quality_seed, with_optimal_ties
    from pyrelrl.learn import QTable

    path = tmp_path / "t.jsonl"
    _trace(tb5, path, games=10)
    games = with_optimal_ties(read_trace_games([path]), tb5)
    clone_games(dom, games)
    shrinks = dom.r_actions_with_post("box_change", "shrinks")
    grows = dom.r_actions_with_post("box_change", "grows")
    # Read back from the clauses themselves: r_action_post/3 agrees with the clause bodies.
    checked = 0
    posts = dom.r_action_posts(dom.r_action_ids(KIND))
    for i in dom.r_action_ids(KIND):
        res = dom.prolog.query_once(
            t("clause", t("r_action", i, KIND, Var("S1"), Var("A"), Var("S2")), Var("B")),
            module="krk",
        )
        if res is not None:
            values = _post_values(res["B"], "box_change")
            assert ("shrinks" in values, "grows" in values) == (i in shrinks, i in grows)
            # Only induced r-actions (ids 1..) have a signature row, and so a piece and post.
            assert (i in posts) == bool(values) == (0 < i < 900001)
            if values:
                piece, post = posts[i]
                assert [post["box_change"]] == values and piece == str(res["A"].args[0])
                assert {"outcome", "box_change", "kings_change"} <= post.keys()
            checked += 1
    assert checked > len(shrinks) + len(grows) and shrinks and grows
    plain, prior = QTable(-62.0), QTable(-62.0)
    quality_seed(dom, plain, games, tb5)
    quality_seed(dom, prior, games, tb5)
    assert add_box_change_prior(dom, plain, 0.0, 0.0) == (0, 0)
    up, down = add_box_change_prior(dom, prior, 2.5, 1.5)
    assert plain.values.keys() == prior.values.keys()
    for key, v in plain.values.items():
        delta = 2.5 if key[1] in shrinks else -1.5 if key[1] in grows else 0.0
        assert prior[key] == pytest.approx(v + delta)
    assert up == sum(k[1] in shrinks for k in plain.values) > 0
    assert down == sum(k[1] in grows for k in plain.values) > 0


def test_reindex_and_r_action_post_answer_once(dom):
    """reindex/0 once left a choice point that re-ran every caller's goal on backtracking,
    so the first r_action_post/3 query in a fresh swipl answered each r-action twice."""
    for goal in (
        qualified("krk", "reindex"),
        qualified("krk", t("r_action_post", 0, Var("F"), Var("V"))),
    ):
        res = dom.prolog.query_once(t("aggregate_all", "count", goal, Var("N")))
        assert res is not None and res["N"] in (0, 1)
    res = dom.prolog.query_once(
        t("aggregate_all", "count", qualified("krk", t("index_size", Var("_"))), Var("N"))
    )
    assert res is not None and res["N"] == 1


def test_prolog_best_fresh_action_leaves_out_what_leads_back(prolog):
    """relrl:best_fresh_action/6 is the Prolog side of avoid_revisits: with the successors
    of the best r-action's moves visited, it answers what Python's rule keeps and ranks
    first."""
    from pyrelrl.krk.learning import load_policy
    from pyrelrl.learn import offered
    from pyrelrl.paths import domain_dir

    folder = domain_dir("krk") / "policies" / "default"
    d, q = load_policy(folder)
    d.prolog.consult(folder / "policy.pl")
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


def test_a_cornered_white_king_walks_out_by_the_last_resort(prolog):
    """5x5, white king a1 kept in its corner by the black king on b3: the learned r-action
    met there and the moves of fallback 900001 are all rook moves, so under avoid_revisits
    the game would loop once every rook move led back (before the last resort, that was
    every 5x5 failure). The last resort 900002 (every safe move) is offered exactly then, in
    Python and in Prolog, and walks the king out.
    """
    from pyrelrl.krk.learning import load_policy
    from pyrelrl.learn import offered
    from pyrelrl.paths import domain_dir

    folder = domain_dir("krk") / "policies" / "default"
    d, q = load_policy(folder)
    d.prolog.consult(folder / "policy.pl")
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
    # The index answers 900002 from the move keys (key_r_action): still exactly its clause.
    rng = np.random.default_rng(2)
    for _ in range(8):
        s = position_term(tb.sample_won_white(rng), 5)
        d.clear_cache()
        assert d.rstate_and_actions(KIND, s) == d.generic_rstate_and_actions(s)


def _best_fresh(d: KRKDomain, s: Term, visited: list[Term]) -> dict:
    goal = t("best_fresh_action", "krk", KIND, s, visited, Var("Id"), Var("Ms"))
    return d.prolog.query_once(goal, module="relrl")


def _leads(board: Board, pos: Position, move: Term, into: set[Position]) -> bool:
    return board.apply(pos, term_move(move)) in into


def test_a_second_training_in_one_process_keeps_the_signature_index(prolog, tmp_path, tb5):
    """Cloning into a fresh domain after an earlier run in the same Prolog engine: every
    induced r-action still goes to the signature index. One r_action clause with another
    body module (the fallback file used to be one) makes SWI-Prolog report every later body
    as krk:Body; the index used to miss them all, and cloning and play ran 3-7 times slower.
    That the fallback itself keeps bodies plain is tested in a clean swipl (test_krk_cli).
    """
    from pyrelrl.krk.learning import expert_traces, make_domain

    def count(d: KRKDomain, name: str, arity: int) -> int:
        head = Term(name, *[Var(f"_{i}") for i in range(arity)])
        res = d.prolog.query_once(
            t("predicate_property", qualified("krk", head), t("number_of_clauses", Var("N")))
        )
        return res["N"] if res else 0

    def qualified_body(d: KRKDomain, rid: int) -> bool:
        head = t("r_action", rid, KIND, Var("S"), Var("M"), Var("S2"))
        res = d.prolog.query_once(t("clause", qualified("krk", head), Var("B")))
        body = res["B"]
        return isinstance(body, Term) and body.name == ":" and body.arity == 2

    # An extra r-action file in the old style: head and goals qualified from module user.
    extra = tmp_path / "extra.pl"
    extra.write_text(
        ":- multifile krk:r_action/5.\n:- dynamic krk:r_action/5.\n"
        "krk:r_action(900009, krk, S1, M, S2) :- krk:transition(krk, S1, M, S2), "
        "krk:outcome(S1, S2, mate).\n"
    )
    for run in range(2):
        d = make_domain(tmp_path / f"run{run}", fresh=True, prolog=prolog)
        st = clone_games(d, expert_traces(tb5, 3, run), "traces")
        d.consult_extra(fallback_path())
        assert st.induced > 0
        if run == 1:  # after the old-style file: krk:Body from then on (the engine is shared)
            assert qualified_body(d, 1)
        assert count(d, "r_sig", 5) == st.induced
        assert count(d, "generic_r_action", 1) == 2  # r-action 0 of the rules, fallback 900001
        assert count(d, "key_sig", 2) == 1  # fallback 900002, answered from the move keys
        d.consult_extra(extra)
    d.reset_learned()
