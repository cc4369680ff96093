"""domains/blocks/rules.pl on both backends: the transition is the simulator's, the
relations have one value in every state and do not depend on N, and the expert's r-actions
meet the chapter's consistency condition."""

from __future__ import annotations

import numpy as np
import pytest

from pyrelrl.blocks.env import (
    TABLE,
    BlocksEnv,
    apply_move,
    legal_moves,
    random_configuration,
    state_term,
)
from pyrelrl.blocks.experts import expert_episodes
from pyrelrl.blocks.spec import KIND, SPEC
from pyrelrl.engine import Term, Var, qualified, t
from pyrelrl.learn import clone


def _configurations(count: int, sizes: range, seed: int) -> list[tuple]:
    rng = np.random.default_rng(seed)
    return [random_configuration(sizes[i % len(sizes)], rng) for i in range(count)]


@pytest.fixture
def domain(prolog):
    with SPEC.make_domain(prolog=prolog) as d:
        yield d


def test_transition_enumerates_exactly_the_simulators_moves_and_successors(domain):
    for on in _configurations(150, range(3, 8), seed=1):
        goal = qualified("blocks", t("transition", KIND, state_term(on), Var("A"), Var("S2")))
        rows = domain.prolog.query_all(goal)
        prolog_moves = [(r["A"], tuple(r["S2"].args[0])) for r in rows]
        expected = [(Term("move", b, to), apply_move(on, b, to)) for b, to in legal_moves(on)]
        assert sorted(prolog_moves, key=str) == sorted(expected, key=str), on


@pytest.mark.parametrize(
    ("on", "rstate"),
    [
        ((2, TABLE, TABLE), "[next(clear), target(clear), tower(empty)]"),
        ((3, TABLE, TABLE), "[next(clear), target(clear), tower(empty)]"),
        ((TABLE, 1, TABLE), "[next(clear), target(clear), tower(started)]"),
        ((TABLE, TABLE, TABLE, 2), "[next(covered), target(clear), tower(started)]"),
        ((TABLE, 3, 1, TABLE), "[next(clear), target(covered), tower(started)]"),
        ((TABLE, 1, TABLE, 3, 2), "[next(covered), target(covered), tower(started)]"),
        ((TABLE, 1, 2, 3, 4, 5), "[next(none), target(clear), tower(started)]"),
    ],
)
def test_the_r_state_names_the_roles_of_the_next_block_and_its_place(domain, on, rstate):
    rs = domain.rstate(KIND, state_term(on))
    assert "[" + ", ".join(map(str, rs)) + "]" == rstate


def test_every_sampled_state_of_3_to_8_blocks_falls_into_the_same_seven_r_states(domain):
    seen: dict[tuple, set[int]] = {}
    for on in _configurations(800, range(3, 9), seed=2):
        seen.setdefault(domain.rstate(KIND, state_term(on)), set()).add(len(on))
    assert len(seen) == 7  # 6 + the goal's, whatever the number of blocks
    goal = (Term("next", "none"), Term("target", "clear"), Term("tower", "started"))
    # Only [next(covered), target(covered), ...] needs a fourth block.
    assert all(sizes >= set(range(4, 9)) for rs, sizes in seen.items() if rs != goal)


def test_the_experts_r_actions_apply_in_all_or_none_of_an_r_states_instances(domain):
    report = clone(domain, expert_episodes(30, BlocksEnv(4), 0.0, seed=3).frames)
    assert report.induced == {KIND: 6}  # one per r-state the expert acts in
    samples = [state_term(on) for on in _configurations(400, range(3, 8), seed=4)]
    assert domain.consistency(KIND, samples) == []
    # Each induced r-action stands for every move with its postcondition.
    # The expert's r-action of [next(covered), target(clear), tower(started)] stands for
    # every move to the table that keeps the tower's height and uncovers the next block.
    for on, moves in [
        ((TABLE, TABLE, 2, TABLE), [Term("move", 3, TABLE)]),
        ((TABLE, TABLE, 2, 3, 4), [Term("move", 5, TABLE)]),
        ((TABLE, 5, 2, TABLE, 4, TABLE, 6), [Term("move", 3, TABLE)]),  # not 7, off 6
    ]:
        offered = domain.applicable(KIND, state_term(on))
        assert sorted((a for m in offered.values() for a in m), key=str) == moves, on
