"""The domain-independent Prolog library (prolog/relrl.pl) through pyrelrl.learn.Domain."""

from __future__ import annotations

import subprocess

import pytest

from pyrelrl.engine import FeatureError, PrologLoadError, PrologTimeout, Term, Var, qualified, t
from pyrelrl.errors import DomainInUseError
from pyrelrl.learn import Domain, QTable, export_policy
from pyrelrl.paths import prolog_dir
from tests.conftest import TOY_RULES


def grid(x, y, gx, gy, n=6):
    return Term("grid", x, y, gx, gy, n)


def move(d):
    return Term("move", d)


def test_rstate_is_sorted_set_of_feature_atoms(toy):
    assert toy.kinds() == ["nav", "navp"]
    assert toy.rstate("navp", grid(0, 3, 4, 3)) == (
        Term("goal_x", "east"),
        Term("goal_y", "here"),
        Term("wall", "yes"),
    )


def test_induction_new_then_existing_and_file(toy, tmp_path):
    s = grid(1, 1, 4, 0)
    first = toy.induce("nav", s, move("east"), "expert.jsonl frame 7")
    assert first.new and first.id == 1
    assert not toy.induce("nav", grid(2, 4, 5, 1), move("east")).new  # same r-state
    second = toy.induce("nav", s, move("south"))
    assert second.new and second.id == 2
    rs, app = toy.rstate_and_actions("nav", s)
    assert app == {1: [move("east")], 2: [move("south")]}
    text = (tmp_path / "learned.pl").read_text()
    assert "% r-action 1, kind nav, from expert.jsonl frame 7" in text
    assert "grid:(r_action(1, nav, A, move(east))" in text


def test_postcondition_r_action_has_every_satisfying_instantiation(toy):
    s = grid(1, 1, 4, 0)
    induced = toy.induce("navp", s, move("east"))
    assert induced.new
    app = toy.applicable("navp", s)
    # generalized move(_) with postcondition progress(closer): east and south both qualify
    assert app == {induced.id: [move("east"), move("south")]}
    assert not toy.induce("navp", s, move("south")).new
    away = toy.induce("navp", s, move("west"))
    assert away.new and toy.applicable("navp", s)[away.id] == [move("north"), move("west")]


def test_learned_file_is_consultable_in_a_fresh_engine(toy, tmp_path):
    toy.induce("nav", grid(1, 1, 4, 0), move("east"), "t.jsonl frame 1")
    toy.induce("navp", grid(1, 1, 4, 0), move("east"), "t.jsonl frame 1")
    goal = (
        "relrl:applicable(grid, navp, grid(1,1,4,0,6), A), print(A), nl, "
        "relrl:applicable(grid, nav, grid(1,1,4,0,6), B), print(B), nl"
    )
    out = subprocess.run(
        [
            "swipl",
            "-q",
            "-g",
            goal,
            "-t",
            "halt",
            str(prolog_dir() / "relrl.pl"),
            str(TOY_RULES),
            str(tmp_path / "learned.pl"),
        ],
        capture_output=True,
        text=True,
        check=True,
    )
    lines = out.stdout.split()
    assert lines == ["[1-[move(east),move(south)]]", "[1-[move(east)]]"]  # ids per kind


def test_all_r_actions_is_the_full_cross_product(toy):
    n = toy.all_r_actions("nav")
    assert n == 3 * 3 * 4
    assert len(toy.r_action_ids("nav")) == 36
    assert toy.all_r_actions("nav") == 0  # idempotent


def test_consistency_checker_flags_r_actions_that_depend_on_more_than_the_r_state(toy, prolog):
    toy.induce("nav", grid(1, 1, 4, 0), move("east"))
    states = [grid(x, y, 5, 0) for x in range(5) for y in range(1, 6)]
    assert toy.consistency("nav", states) == []
    # A hand-made r-action whose precondition looks at the exact x: not a function of r-state
    prolog.assertz(
        t(
            ":-",
            t(
                "r_action",
                99,
                "nav",
                Term("grid", 2, Var_("_"), Var_("_"), Var_("_"), Var_("_")),
                move("north"),
            ),
            "true",
        ),
        module=toy.module,
    )
    violations = toy.consistency("nav", states)
    assert {v.id for v in violations} == {99}
    assert all(0 < v.applicable < v.instances for v in violations)


def Var_(name):  # noqa: N802
    from pyrelrl.engine import Var

    return Var(name)


def test_policy_export_answers_in_plain_swipl(toy, tmp_path):
    s = grid(1, 1, 4, 0)
    east = toy.induce("nav", s, move("east")).id
    south = toy.induce("nav", s, move("south")).id
    rs = toy.rstate("nav", s)
    q = QTable()
    q[rs, east] = -0.5
    q[rs, south] = 2.0
    export_policy(toy, {"nav": q}, tmp_path)
    goal = "relrl:best_action(grid, nav, grid(1,1,4,0,6), Id, Moves), print(Id-Moves), nl"
    out = subprocess.run(
        [
            "swipl",
            "-q",
            "-g",
            goal,
            "-t",
            "halt",
            str(prolog_dir() / "relrl.pl"),
            str(TOY_RULES),
            str(tmp_path / "learned.pl"),
            str(tmp_path / "policy.pl"),
        ],
        capture_output=True,
        text=True,
        check=True,
    )
    assert out.stdout.strip() == f"{south}-[move(south)]"
    facts = (tmp_path / "policy.pl").read_text()
    assert f"grid:best_r_action([goal_x(east), goal_y(south)], {south})." in facts


BAD_FEATURES = """
:- module(bad_features_{b}, []).
:- dynamic r_action/4.
:- multifile r_action/4.
feature(k, {name}).
fails(_, _) :- fail.
two(_, V) :- member(V, [a, b]).
throws(_, _) :- throw(custom_problem).
loops(S, V) :- loops(S, V).
unbound(_, _).
"""


@pytest.mark.parametrize(
    "name,error",
    [
        ("fails", "has no value"),
        ("two", "several values"),
        ("unbound", "non-ground"),
    ],
)
def test_feature_must_yield_exactly_one_ground_value(prolog, backend, tmp_path, name, error):
    rules = tmp_path / "bad.pl"
    rules.write_text(BAD_FEATURES.format(b=f"{backend}_{name}", name=name))
    d = Domain(rules, prolog=prolog)
    with pytest.raises(FeatureError, match=error) as info:
        d.rstate("k", 1)
    assert name in info.value.feature
    with pytest.raises(FeatureError, match=error):  # the learner's fast path too
        d.rstate_and_actions("k", 1)


def test_feature_that_throws_or_loops(prolog, backend, tmp_path):
    from pyrelrl.engine import PrologError

    for name in ("throws", "loops"):
        rules = tmp_path / f"{name}.pl"
        rules.write_text(BAD_FEATURES.format(b=f"{backend}_{name}", name=name))
        d = Domain(rules, prolog=prolog, feature_timeout=0.3)
        expected = PrologTimeout if name == "loops" else PrologError
        with pytest.raises(expected):
            d.rstate("k", 1)


def test_domain_declaration_problems_are_reported(prolog, backend, tmp_path):
    rules = tmp_path / "incomplete.pl"
    rules.write_text(
        f":- module(incomplete_{backend}, []).\nfeature(k, missing_feature).\n"
        "r_action(1, k, _, go).\n"
    )
    with pytest.raises(PrologLoadError) as info:
        Domain(rules, prolog=prolog)
    assert "undefined_feature(k, missing_feature/2)" in str(info.value)
    assert "not_dynamic(r_action/4)" in str(info.value)
    assert info.value.path == str(rules)


def _naive(prolog, module, s) -> dict[str, dict[int, set]]:
    """Per kind, what calling every r_action clause gives in state ``s``."""
    A = Var("A")
    naive: dict[str, dict[int, set]] = {}
    for kind, goal in (
        ("nav", t("r_action", Var("I"), "nav", s, A)),
        ("navp", t("r_action", Var("I"), "navp", s, A, Var("_"))),
    ):
        naive[kind] = {}
        for r in prolog.query_all(t(",", qualified(module, goal), t("ground", A))):
            naive[kind].setdefault(r["I"], set()).add(r["A"])
    return naive


def _check_every_state(toy, prolog) -> None:
    for x in range(6):
        for y in range(6):
            for gx, gy in ((3, 3), (0, 5)):
                s = grid(x, y, gx, gy)
                naive = _naive(prolog, toy.module, s)
                both = toy.rstates_and_actions(("nav", "navp"), s)  # one round trip
                for kind in ("nav", "navp"):
                    got = {i: set(v) for i, v in toy.applicable(kind, s).items()}
                    assert got == naive[kind], (kind, s)
                    rs, app = toy.rstate_and_actions(kind, s)
                    assert {i: set(v) for i, v in app.items()} == naive[kind], (kind, s)
                    assert both[kind] == (rs, app), (kind, s)


def test_precondition_index_answers_like_calling_every_clause(toy, prolog):
    """relrl indexes r-actions whose bodies start with feature goals; the answers must be
    exactly those of calling each r_action clause (exact, partial and general bodies; the
    induced postcondition form, other postcondition forms and a signature_test/3 one), both
    while induction extends the index clause by clause and after a rebuild."""
    S, S2 = Var("S"), Var("S2")
    toy.all_r_actions("nav")
    for x in range(6):
        toy.induce("navp", grid(x, 2, 3, 3), move("north"))
        toy.induce("navp", grid(x, 0, 3, 3), move("west"))
    _check_every_state(toy, prolog)  # the index as induce/5 extended it
    # partial preconditions, a non-feature goal, and a cut: every shape of body
    partial = t(":-", t("r_action", 200, "nav", S, move("north")), t("goal_y", S, "north"))
    other = t(
        ":-",
        t("r_action", 201, "nav", S, move("east")),
        t(",", t("goal_x", S, "east"), t("wall", S, "no")),
    )
    cut = t(":-", t("r_action", 202, "nav", S, move("west")), t(",", "!", t("goal_x", S, "west")))

    def post(rid, pre, action, *rest):
        goals = [*pre, t("transition", "navp", S, action, S2), *rest]
        body = goals[-1]
        for g in reversed(goals[:-1]):
            body = t(",", g, body)
        return t(":-", t("r_action", rid, "navp", S, action, S2), body)

    closer = t("progress", S, S2, "closer")
    post_clauses = [
        post(210, [t("goal_y", S, "north")], move("north"), closer),  # some features, post
        post(211, [t("goal_x", S, "here"), t("goal_y", S, "here"), t("wall", S, "no")], Var("A")),
        post(212, [], move(Var("D")), t("progress", S, S2, "same")),  # no preconditions
        post(213, [], Var("A"), closer),  # answered by its signature test instead
        post(214, [], Var("A"), closer, t("progress", S, S2, "same")),  # never holds
    ]
    for clause in (partial, other, cut, *post_clauses):
        prolog.assertz(clause, module=toy.module)
    declarations = [
        t("signature_test", "navp", 213, "closer_signature"),
        t("closer_signature", ["closer"]),
    ]
    for fact in declarations:
        prolog.assertz(fact, module=toy.module)
    try:
        _check_every_state(toy, prolog)
        assert toy.r_actions_with_post("navp", "progress", "same") >= {212}
        posts = toy.r_action_posts("navp", [210, 211, 212, 213])
        assert posts[210][1] == {"progress": "closer"} and posts[211][1] == {}
        assert posts[212][0] == move(posts[212][0].args[0]) and 213 not in posts
    finally:
        for fact in declarations:
            prolog.retract(fact, module=toy.module)


def test_memoised_answers_follow_every_change_of_the_r_actions(toy, prolog):
    """view/6 keeps the numbered answer per r-state for a kind whose r-actions test the
    r-state alone (nav); a new r-action, or one whose body also tests the state itself,
    must show at once."""
    s, near = grid(1, 4, 3, 3), grid(0, 4, 3, 3)  # different states, one r-state
    assert toy.rstate("nav", s) == toy.rstate("nav", near)
    assert toy.rstates_and_actions(("nav", "navp"), s)["nav"][1] == {}
    north = toy.induce("nav", s, move("north")).id
    assert toy.rstates_and_actions(("nav", "navp"), near)["nav"][1] == {north: [move("north")]}
    east = toy.induce("nav", near, move("east")).id
    assert toy.rstates_and_actions(("nav", "navp"), s)["nav"][1] == {
        north: [move("north")],
        east: [move("east")],
    }
    # A body that tests the state beyond its r-state: the memo must not answer for it.
    S = Var("S")
    only_x1 = t(":-", t("r_action", 77, "nav", S, move("south")), t("arg", 1, S, 1))
    prolog.assertz(only_x1, module=toy.module)
    assert 77 in toy.rstates_and_actions(("nav", "navp"), s)["nav"][1]
    assert 77 not in toy.rstates_and_actions(("nav", "navp"), grid(2, 4, 3, 3))["nav"][1]
    assert toy.rstate("nav", grid(2, 4, 3, 3)) == toy.rstate("nav", s)


def test_fallbacks_are_offered_but_never_cover(toy, prolog):
    """A fallback/1 r-action applies like any other, but covering ignores it, so cloning
    still induces where only a fallback covers the expert's action."""
    S = Var("S")
    prolog.assertz(t(":-", t("r_action", 300, "nav", S, move("north")), "true"), module=toy.module)
    prolog.assertz(t("fallback", 300), module=toy.module)
    try:
        assert toy.fallbacks() == {300}
        s = grid(1, 1, 4, 0)
        assert toy.rstate_and_actions("nav", s)[1] == {300: [move("north")]}
        assert toy.covering("nav", s, move("north")) is None
        res = toy.induce("nav", s, move("north"))
        assert res.new and res.id == 301
        assert toy.covering("nav", s, move("north")) == 301
        assert toy.rstate_and_actions("nav", s)[1] == {300: [move("north")], 301: [move("north")]}
    finally:
        prolog.retract(t("fallback", 300), module=toy.module)


def test_answer_cache_is_opt_in_and_dropped_when_r_actions_change(toy, prolog):
    toy.close()
    s = grid(1, 1, 4, 0)
    with Domain(TOY_RULES, prolog=prolog, cache_size=2) as d:
        assert d.rstate_and_actions("nav", s) == (d.rstate("nav", s), {})
        calls = d.calls
        d.rstate_and_actions("nav", s)
        assert d.calls == calls  # answered from the cache
        d.induce("nav", s, move("east"))
        assert d.rstate_and_actions("nav", s)[1] == {1: [move("east")]}
        for x in range(4):  # at most cache_size answers are kept
            d.rstate_and_actions("nav", grid(x, 2, 4, 0))
        assert len(d._cache) == 2
        d.reset_learned()
    with Domain(TOY_RULES, prolog=prolog) as d:
        d.rstate_and_actions("nav", s)
        d.rstate_and_actions("nav", s)
        assert d.calls == 2 and not d._cache  # off by default


def test_a_second_live_domain_on_one_module_is_refused(toy, prolog, tmp_path):
    """The engine is shared: a second Domain on the module would erase the first one's
    learned r-actions. It is refused until the first is closed or garbage-collected."""
    toy.induce("nav", grid(1, 1, 4, 0), move("east"))
    with pytest.raises(DomainInUseError, match=r"'grid'.*close\(\)"):
        Domain(TOY_RULES, prolog=prolog)
    copy = tmp_path / "copy.pl"
    copy.write_text(TOY_RULES.read_text())
    with pytest.raises(DomainInUseError, match="grid"):
        Domain(copy, prolog=prolog)  # another file of the same module
    assert toy.r_action_ids("nav") == [1]  # untouched
    toy.close()
    toy.close()  # idempotent
    with pytest.raises(DomainInUseError, match="closed"):
        toy.induce("nav", grid(1, 1, 4, 0), move("south"))
    with Domain(TOY_RULES, prolog=prolog) as d:
        assert d.r_action_ids("nav") == []  # a new Domain starts from the rules file
    assert d.closed
    d = Domain(TOY_RULES, prolog=prolog)
    del d  # garbage-collected: does not count
    Domain(TOY_RULES, prolog=prolog).close()


def test_post_features_are_strict_on_the_fast_path(prolog, backend, tmp_path):
    """A post feature (or post_signature/4) with no value, several or a non-ground one
    raises when relrl computes post signatures, as a feature does for the r-state."""
    for name, error in (("fails", "has no value"), ("two", "several values")):
        rules = tmp_path / f"post_{name}.pl"
        rules.write_text(BAD_POST.format(b=f"{backend}_{name}", name=name, hook=""))
        with Domain(rules, prolog=prolog) as d:
            with pytest.raises(FeatureError, match=error) as info:
                d.rstate_and_actions("k", 1)
            assert name in info.value.feature
            assert d.rstate("k", 1) == (Term("f", "a"),)
    rules = tmp_path / "post_hook.pl"
    rules.write_text(
        BAD_POST.format(b=f"{backend}_hook", name="ok", hook="post_signature(k, _, _, [_]).")
    )
    with Domain(rules, prolog=prolog) as d:
        with pytest.raises(FeatureError, match="non-ground") as info:
            d.applicable("k", 1)
        assert "post_signature" in info.value.feature


BAD_POST = """
:- module(bad_post_{b}, []).
:- dynamic r_action/4, r_action/5.
:- multifile r_action/4, r_action/5.
feature(k, f).
post_feature(k, {name}).
f(_, a).
transition(k, S, go, S).
ok(_, _, x).
fails(_, _, _) :- fail.
two(_, _, V) :- member(V, [x, y]).
{hook}
r_action(1, k, S, go, S2) :- f(S, a), transition(k, S, go, S2), {name}(S, S2, x).
"""


def test_a_q_table_read_back_shares_the_domains_r_states(toy):
    """Q-tables from files and the Domain's answers hold one object per r-state, so the
    greedy rule's lookups find their keys by identity."""
    rs, _ = toy.rstate_and_actions("nav", grid(1, 4, 3, 3))
    q = QTable()
    q[rs, 3] = 0.5
    again = QTable.from_json(q.to_json())
    (key, rid), value = next(iter(again.values.items()))
    assert key is rs and (rid, value) == (3, 0.5)
