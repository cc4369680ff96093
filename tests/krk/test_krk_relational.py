"""KRK relations in Prolog, move generation, relrl's index on KRK, cloning and consistency."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from pyrelrl.engine import Term, Var, qualified, t
from pyrelrl.errors import InputError
from pyrelrl.krk.board import Board, Move, Position
from pyrelrl.krk.demonstrations import frames, read_trace_games, with_optimal_ties
from pyrelrl.krk.relational import (
    KIND,
    fallback_path,
    krk_domain,
    move_term,
    position_term,
    term_move,
    term_position,
)
from pyrelrl.krk.tablebase import Tablebase
from pyrelrl.learn import Domain, QTable, clone
from pyrelrl.learn.seeding import Demonstrations, add_post_bonus
from pyrelrl.paths import domain_dir
from tests.krk.krk_index import P, clause_by_clause, indexed, legal_positions

POLICY = domain_dir("krk") / "policies" / "default"


@pytest.fixture
def dom(prolog, tmp_path):
    d = krk_domain(prolog=prolog, learned=tmp_path / "learned.pl")
    yield d
    if not d.closed:
        d.reset_learned()
        d.close()


def feats(d: Domain, s: Term) -> dict[str, object]:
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
    board = Board.of(n)
    for pos in legal_positions(n, 40, n):
        rows = dom.prolog.query_all(
            t("transition", KIND, position_term(pos, n), Var("M"), Var("_")), module="krk"
        )
        assert sorted(term_move(r["M"]) for r in rows) == sorted(board.white_moves(pos))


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
    st = clone(dom, frames(games, "tiny.jsonl"))
    white = sum(p.side == "w" for g in games for p in g)
    induced, covered = st.induced[KIND], st.covered.get(KIND, 0)
    assert st.frames == white and induced + covered == white and induced >= 1
    text = (tmp_path / "learned.pl").read_text()
    assert "from tiny.jsonl game 0 ply 0 (optimal)" in text
    assert "transition(krk" in text and "box_change(" in text
    # Every expert move is now an instance of an r-action, and a second pass adds nothing.
    for g in games:
        for p in g:
            if p.side == "w":
                _, app = dom.rstate_and_actions(KIND, position_term(p.position, 5))
                assert any(move_term(p.move) in ms for ms in app.values())
    assert clone(dom, frames(games)).induced == {KIND: 0}
    # The index (extended clause by clause while cloning) answers exactly what calling every
    # clause does.
    rng = np.random.default_rng(0)
    for _ in range(30):
        s = position_term(tb5.sample_won_white(rng), 5)
        assert indexed(dom, s) == clause_by_clause(dom, s)


@pytest.mark.parametrize("n", [5, 8, 12])
def test_post_signature_hook_agrees_with_the_post_features(dom, tb5, tb8, n):
    """krk:post_signature/4 (relrl's hook, which relrl uses instead of the separate post
    features) gives, for every legal move, exactly the one value of each post feature."""
    for pos in legal_positions(n, 15, n):
        s = position_term(pos, n)
        s2 = Var("S2")
        rows = dom.prolog.query_all(
            t(
                ",",
                qualified("krk", t("transition", KIND, s, Var("M"), s2)),
                t(
                    ",",
                    qualified("krk", t("post_signature", KIND, s, s2, Var("Hook"))),
                    t(
                        ",",
                        t(
                            "findall",
                            Var("V"),
                            t(
                                ",",
                                qualified("krk", t("post_feature", KIND, Var("F"))),
                                t("call", t(":", "krk", Var("F")), s, s2, Var("V")),
                            ),
                            Var("Each"),
                        ),
                        qualified("relrl", t("post_values", "krk", KIND, s, s2, Var("Relrl"))),
                    ),
                ),
            )
        )
        assert rows
        for r in rows:
            assert len(r["Each"]) == 12 and r["Hook"] == r["Each"] == r["Relrl"]


def test_consistency_on_sampled_positions(dom, tb5, tmp_path):
    path = tmp_path / "t.jsonl"
    _trace(tb5, path, games=20)
    clone(dom, frames(read_trace_games([path])))
    dom.consult_extra(fallback_path())
    rng = np.random.default_rng(2)
    states = [position_term(tb5.sample_won_white(rng), 5) for _ in range(150)]
    violations = dom.consistency(KIND, states)
    # Fallback r-actions have no preconditions, but a position without any safe king (or
    # rook) move exists, so even they can be missing in a few instances.
    fallback = [v for v in violations if v.id in dom.fallbacks()]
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


def test_move_delta_and_optimal_ties(tb5):
    from pyrelrl.krk.judgement import move_delta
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


def _quality(dom: Domain, tb: Tablebase, games: list, q: QTable) -> dict:
    from pyrelrl.krk.quality import QualityParams, QualitySeeding

    return QualitySeeding(QualityParams(), tb)(dom, {KIND: q}, Demonstrations(frames(games)))


def test_quality_seed_ranks_the_optimal_class_first(dom, tb5, tmp_path):
    from pyrelrl.krk.judgement import move_delta

    path = tmp_path / "t.jsonl"
    _trace(tb5, path, games=10)
    games = with_optimal_ties(read_trace_games([path]), tb5)
    clone(dom, frames(games))
    q = QTable(-62.0)
    assert _quality(dom, tb5, games, q)["frames"] > 0 and len(q) > 0
    assert all(-60.0 <= v <= -10.0 for _, v in q.values.items())
    # Seeded from one position, an r-action all of whose instances are optimal gets the top
    # value and one whose instances all lose the rook or stalemate the bottom.
    pos = games[0][0].position
    one = QTable(-62.0)
    assert _quality(dom, tb5, [[games[0][0]]], one)["frames"] == 1
    rs, app = dom.rstate_and_actions(KIND, position_term(pos, 5))
    best = {move_term(m) for m in tb5.best_white_moves(pos)}
    tops = [i for i, ms in app.items() if i not in dom.fallbacks() and set(ms) <= best]
    assert tops and all(one[rs, i] == pytest.approx(-10.0) for i in tops)
    # The fallback is judged by its moves like every other r-action; the last resort, never
    # offered beside them, is not seeded at all.
    dom.consult_extra(fallback_path())
    fb = QTable(-62.0)
    _quality(dom, tb5, [[games[0][0]]], fb)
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
    path = tmp_path / "t.jsonl"
    _trace(tb5, path, games=10)
    games = with_optimal_ties(read_trace_games([path]), tb5)
    clone(dom, frames(games))
    shrinks = dom.r_actions_with_post(KIND, "box_change", "shrinks")
    grows = dom.r_actions_with_post(KIND, "box_change", "grows")
    # Read back from the clauses themselves: r_action_post/5 agrees with the clause bodies.
    checked = 0
    posts = dom.r_action_posts(KIND, dom.r_action_ids(KIND))
    for i in dom.r_action_ids(KIND):
        res = dom.prolog.query_once(
            t("clause", t("r_action", i, KIND, Var("S1"), Var("A"), Var("S2")), Var("B")),
            module="krk",
        )
        if res is not None:
            values = _post_values(res["B"], "box_change")
            assert ("shrinks" in values, "grows" in values) == (i in shrinks, i in grows)
            # Only induced r-actions have a signature row, and so a generalized action and post
            # (r-action 0 of the rules is hand-written in another shape).
            assert (i in posts) == bool(values) == (i != 0)
            if values:
                general, post = posts[i]
                assert [post["box_change"]] == values and general.name == "move"
                assert general.args[0] == res["A"].args[0]
                assert all(isinstance(a, Var) for a in general.args[1:])
                assert {"outcome", "box_change", "kings_change"} <= post.keys()
                assert len(post) == 12
            checked += 1
    assert checked > len(shrinks) + len(grows) and shrinks and grows
    # train.toml's [seeding.post_bonus] box_change = { shrinks = ..., grows = ... }
    plain, prior = QTable(-62.0), QTable(-62.0)
    _quality(dom, tb5, games, plain)
    _quality(dom, tb5, games, prior)
    changed = add_post_bonus(dom, {KIND: prior}, {"box_change": {"shrinks": 2.5, "grows": -1.5}})
    up, down = changed["box_change=shrinks"], changed["box_change=grows"]
    assert plain.values.keys() == prior.values.keys()
    for key, v in plain.values.items():
        delta = 2.5 if key[1] in shrinks else -1.5 if key[1] in grows else 0.0
        assert prior[key] == pytest.approx(v + delta)
    assert up == sum(k[1] in shrinks for k in plain.values) > 0
    assert down == sum(k[1] in grows for k in plain.values) > 0


def test_r_action_post_answers_once_from_a_fresh_index(dom, tb5):
    """The first r_action_post/5 query builds the index; each post feature of an induced
    r-action is answered once (KRK's own index once left a choice point that re-ran every
    caller's goal, answering each r-action twice), and r-action 0 has no rows."""
    s = position_term(tb5.sample_won_white(np.random.default_rng(3)), 5)
    king = [m for m in _moves(dom, s) if m.args[0] == "king"][0]
    res = dom.induce(KIND, s, king)
    assert res.new
    rid = res.id

    def count(goal: Term) -> int:
        res = dom.prolog.query_once(t("aggregate_all", "count", goal, Var("N")))
        assert res is not None
        return res["N"]

    dom.prolog.query_once(
        t("retractall", qualified("relrl", t("compiled_gen_", "krk", KIND, Var("_"))))
    )
    assert count(qualified("relrl", t("r_action_post", "krk", KIND, rid, Var("F"), Var("V")))) == 12
    assert count(qualified("relrl", t("r_action_post", "krk", KIND, 0, Var("F"), Var("V")))) == 0
    assert count(qualified("relrl", t("r_action_general", "krk", KIND, rid, Var("G")))) == 1
    assert count(qualified("relrl", t("compiled_gen_", "krk", KIND, Var("_")))) == 1


def _moves(d: Domain, s: Term) -> list[Term]:
    rows = d.prolog.query_all(t("transition", KIND, s, Var("M"), Var("_")), module="krk")
    return [r["M"] for r in rows]


def test_a_second_training_in_one_process_keeps_the_signature_index(prolog, tmp_path, tb5):
    """Cloning into a fresh domain after an earlier run in the same Prolog engine: every
    induced r-action still goes to the signature rows of relrl's index. One r_action clause
    with another body module (the fallback file used to be one) makes SWI-Prolog report every
    later body as krk:Body; KRK's own index used to miss them all, and cloning and play ran
    3-7 times slower. That the fallback itself keeps bodies plain is tested in a clean swipl
    (test_krk_cli).
    """
    from pyrelrl.krk.demonstrations import expert_traces
    from pyrelrl.krk.sections import Experts

    def count(d: Domain, name: str, arity: int) -> int:
        d.rstate_and_actions(KIND, position_term(tb5.sample_won_white(np.random.default_rng(0)), 5))
        args = [Var(f"_{i}") for i in range(arity)]
        args[1 if name in ("sig_", "exact_", "post_exact_") else 0] = "krk"
        args[2 if name in ("sig_", "exact_", "post_exact_") else 1] = KIND
        res = d.prolog.query_once(
            t("aggregate_all", "count", qualified("relrl", Term(name, *args)), Var("N"))
        )
        assert res is not None
        return res["N"]

    def qualified_body(d: Domain, rid: int) -> bool:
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
        d = krk_domain(prolog=prolog, learned=tmp_path / f"run{run}" / "learned.pl")
        induced = clone(d, frames(expert_traces(tb5, Experts(games=3), run))).induced[KIND]
        d.consult_extra(fallback_path())
        assert induced > 0
        if run == 1:  # after the old-style file: krk:Body from then on (the engine is shared)
            assert qualified_body(d, 1)
        assert count(d, "sig_", 7) == induced
        # fallback 900001: the rest of its body runs.
        assert count(d, "subset_", 5) == 1 and count(d, "general_", 4) == 0
        assert count(d, "sig_test_", 4) == 1  # fallback 900002, answered from the signatures
        d.consult_extra(extra)
        assert count(d, "post_subset_", 6) == 1  # 900009: no precondition, one post feature
        d.reset_learned()
        d.close()


def test_indexed_answers_are_every_clauses_with_the_shipped_policy(prolog):
    """With the shipped learned r-actions and fallbacks (signature rows, signature_test/3,
    clauses called as they stand), relrl's index answers exactly what calling every clause
    does, on the training board and on others; relrl:applicable/4 agrees too."""
    with krk_domain(prolog=prolog, cache_size=0) as d:
        d.consult_extra(POLICY / "learned.pl")
        d.consult_extra(fallback_path())
        assert len(d.r_action_ids(KIND)) == 7661  # learned + fallbacks (no Exhibit 1)
        for n, count in ((8, 25), (5, 8), (12, 8)):
            for s in (position_term(p, n) for p in legal_positions(n, count, n)):
                got = indexed(d, s)
                assert got == clause_by_clause(d, s), s
                assert d.applicable(KIND, s) == got[1]
        d.reset_learned()


def test_fallbacks_cover_nothing_so_cloning_still_induces(dom):
    """fallback/1 r-actions are offered like any other but never cover an expert's move:
    cloning after fallback.pl induces where only they apply."""
    dom.consult_extra(fallback_path())
    assert dom.fallbacks() == {900001, 900002}
    s = P("a1", "h4", "e6")
    _, app = indexed(dom, s)
    assert {900001, 900002} <= app.keys()
    m = next(m for m in app[900002] if term_move(m).piece == "king")
    assert dom.covering(KIND, s, m) is None
    res = dom.induce(KIND, s, m, "test")
    assert res.new and res.id == 900003
    assert dom.covering(KIND, s, m) == 900003
    assert dom.induce(KIND, s, m).id == 900003
    assert {900001, 900002, 900003} <= dom.rstate_and_actions(KIND, s)[1].keys()
    # Without the declaration the last resort would cover it.
    fact = qualified("krk", t("fallback", 900002))
    dom.prolog.retract(fact)
    try:
        other = next(
            x for x in app[900002] if term_move(x).piece == "rook" and x not in app.get(900001, [])
        )
        assert dom.covering(KIND, s, other) == 900002
    finally:
        dom.prolog.assertz(fact)
    assert dom.covering(KIND, s, other) is None


def test_signature_test_r_action_answers_what_its_clause_does(dom, tb8):
    """r-action 900002 is declared signature_test(krk, 900002, safe_signature): the index
    answers it from the post signatures, and that is exactly its clause's answer."""
    dom.consult_extra(fallback_path())
    for s in (position_term(p, 8) for p in legal_positions(8, 20, 4)):
        _, app = indexed(dom, s)
        rows = dom.prolog.query_all(
            t("r_action", 900002, KIND, s, Var("A"), Var("_")), module="krk"
        )
        assert sorted(map(str, app.get(900002, []))) == sorted({str(r["A"]) for r in rows})
