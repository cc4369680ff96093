"""The domain-independent Prolog library (prolog/relrl.pl) through pyrelrl.learn.Domain."""

from __future__ import annotations

import subprocess

import pytest

from pyrelrl.engine import FeatureError, PrologLoadError, PrologTimeout, Term, t
from pyrelrl.learn import Domain, QTable, export_policy
from pyrelrl.paths import prolog_dir
from tests.conftest import TOY_RULES


def grid(x, y, gx, gy, n=6):
    return Term("grid", x, y, gx, gy, n)


def move(d):
    return Term("move", d)


@pytest.fixture
def toy(prolog, tmp_path):
    d = Domain(TOY_RULES, prolog=prolog, learned=tmp_path / "learned.pl")
    d.reset_learned()
    yield d
    d.reset_learned()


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


def test_precondition_index_answers_like_calling_every_clause(toy, prolog):
    """relrl indexes r-actions whose bodies start with feature goals; the answers must be
    exactly those of calling each r_action clause (exact, partial and general bodies)."""
    from pyrelrl.engine import Var

    S, A = Var("S"), Var("A")
    toy.all_r_actions("nav")
    for x in range(6):
        toy.induce("navp", grid(x, 2, 3, 3), move("north"))
    # partial preconditions, a non-feature goal, and a cut: every shape of body
    partial = t(":-", t("r_action", 200, "nav", S, move("north")), t("goal_y", S, "north"))
    other = t(
        ":-",
        t("r_action", 201, "nav", S, move("east")),
        t(",", t("goal_x", S, "east"), t("wall", S, "no")),
    )
    cut = t(":-", t("r_action", 202, "nav", S, move("west")), t(",", "!", t("goal_x", S, "west")))
    for clause in (partial, other, cut):
        prolog.assertz(clause, module=toy.module)
    for x in range(6):
        for y in range(6):
            for gx, gy in ((3, 3), (0, 5)):
                s = grid(x, y, gx, gy)
                naive = {}
                for kind, goal in (
                    ("nav", t("r_action", Var("I"), "nav", s, A)),
                    ("navp", t("r_action", Var("I"), "navp", s, A, Var("_"))),
                ):
                    rows = prolog.query_all(goal, module=toy.module)
                    naive[kind] = {}
                    for r in rows:
                        naive[kind].setdefault(r["I"], set()).add(r["A"])
                for kind in ("nav", "navp"):
                    got = {i: set(v) for i, v in toy.applicable(kind, s).items()}
                    assert got == naive[kind], (kind, s)
