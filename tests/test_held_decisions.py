"""Held decisions (one learning update per r-transition) and what follows an r-state with no
applicable r-action (the episode ends, or the kind repeats its action and learns afresh)."""

from __future__ import annotations

import numpy as np
import pytest

from examples.gridworld.gridworld import ExpertTeacher, GridEnv
from pyrelrl.engine import Term
from pyrelrl.errors import ConfigError
from pyrelrl.learn import QTable, RQLearning, explore, run_episode
from pyrelrl.learn.agents import HeldDecisions
from pyrelrl.learn.config import Schema, config_from_table
from pyrelrl.learn.exploration import UniformChooser
from pyrelrl.learn.pipeline import make_agents


def test_an_r_action_is_held_and_rewarded_once_per_r_transition():
    inner = RQLearning(q=QTable(0.0), alpha=1.0, gamma=0.5, epsilon=0.0)
    agent = HeldDecisions(inner, decision_reward=-1.0)
    rng = np.random.default_rng(0)
    a = agent.start("s1", [3], rng)
    assert a == 3
    # Three primitive steps in s1: the choice is kept and Q is untouched.
    for _ in range(3):
        assert agent.step(2.0, "s1", [3, 4], False, rng) == 3
    assert inner.q.values == {}
    # The r-state changes: one update with the summed reward plus the decision's cost.
    assert agent.step(2.0, "s2", [5], False, rng) == 5
    assert inner.q["s1", 3] == pytest.approx(4 * 2.0 - 1.0)
    # The end of the episode closes the decision in progress, even in the same r-state.
    assert agent.step(10.0, "s2", [], True, rng) is None
    assert inner.q["s2", 5] == pytest.approx(9.0)


def test_a_held_r_action_that_stops_applying_is_a_new_decision():
    inner = RQLearning(q=QTable(0.0), alpha=1.0, gamma=0.0, epsilon=0.0)
    agent = HeldDecisions(inner)
    rng = np.random.default_rng(0)
    agent.start("s", [1], rng)
    # Same r-state, but a teacher now offers only r-action 2.
    assert agent.step(-1.0, "s", [2], False, rng) == 2
    assert inner.q["s", 1] == pytest.approx(-1.0)


def test_the_learner_behind_exposes_what_the_training_loop_sets():
    inner = RQLearning(q=QTable(-1.0))
    agent = HeldDecisions(inner)
    agent.alpha, agent.epsilon, agent.learning = 0.3, 0.2, False
    agent.q = QTable(5.0)
    assert (inner.alpha, inner.epsilon, inner.learning, inner.q.initial) == (0.3, 0.2, False, 5.0)


def _config(learning: dict) -> object:
    return config_from_table({"domain": "toy", "learning": learning}, Schema())


def test_the_config_wraps_the_learner_and_leaves_old_digests_alone():
    plain = _config({"algorithm": "qlambda"})
    held = _config({"algorithm": "qlambda", "decisions": "rstate", "decision_reward": -1.0})
    assert "decisions" not in plain.to_toml()
    assert plain.digest() != held.digest()
    agents = make_agents(held, {"nav": QTable(-1.0)})
    assert isinstance(agents["nav"], HeldDecisions)
    assert agents["nav"].decision_reward == -1.0
    assert not isinstance(make_agents(plain, {"nav": QTable(-1.0)})["nav"], HeldDecisions)


def test_held_decisions_refuse_the_model_based_learners():
    with pytest.raises(ConfigError, match="rstate"):
        _config({"algorithm": "dyna", "decisions": "rstate"})
    with pytest.raises(ConfigError, match="step, rstate|one of"):
        _config({"decisions": "sometimes"})


def _toy_with_two_r_actions(toy):
    """r-actions for (east, north) -> east and (west, north) -> west only: walking towards
    (3, 2) from (0, 0) the agent meets (here, north), where none applies."""
    toy.induce("nav", Term("grid", 0, 0, 3, 2, 6), Term("move", "east"), "test")
    toy.induce("nav", Term("grid", 5, 0, 3, 2, 6), Term("move", "west"), "test")
    return toy


def test_no_action_continue_repeats_the_last_action_and_learns_afresh(toy):
    _toy_with_two_r_actions(toy)
    agent = RQLearning(q=QTable(0.0), alpha=1.0, gamma=0.0, epsilon=0.0)
    start = {"start": ((0, 0), (3, 2))}
    res = run_episode(
        GridEnv(),
        toy,
        {"nav": agent},
        np.random.default_rng(0),
        seed=1,
        options=start,
        no_action_reward=-10.0,
        no_action="continue",
    )
    # (here, north) at x=3 has no r-action: east is repeated to x=4, where west applies,
    # back to x=3, and so on until the time limit; each entry is one -10.
    assert res.truncated and not res.terminated
    assert res.no_action["nav"] >= 2
    east, west = sorted(toy.r_action_ids("nav"))
    assert agent.q[toy.rstate("nav", Term("grid", 2, 0, 3, 2, 6)), east] == pytest.approx(-11.0)
    assert agent.q[toy.rstate("nav", Term("grid", 4, 0, 3, 2, 6)), west] == pytest.approx(-11.0)
    ended = run_episode(
        GridEnv(),
        toy,
        {"nav": RQLearning()},
        np.random.default_rng(0),
        seed=1,
        options=start,
        no_action_reward=-10.0,
    )
    assert ended.terminated and ended.no_action["nav"] == 1 and ended.steps == 3


def test_the_training_config_names_what_follows_no_action():
    with pytest.raises(ConfigError, match="end, continue|one of"):
        config_from_table({"domain": "toy", "training": {"no_action": "pause"}}, Schema())
    assert "no_action =" not in config_from_table({"domain": "toy"}, Schema()).to_toml()


def test_held_exploration_keeps_a_uniform_choice_while_the_r_state_lasts():
    rng = np.random.default_rng(0)
    ids = list(range(8))
    plain = UniformChooser()
    plain.start("s", ids, rng)
    assert len({plain.step(0.0, "s", ids, False, rng) for _ in range(50)}) > 1
    held = HeldDecisions(UniformChooser())
    a = held.start("s", ids, rng)
    assert {held.step(0.0, "s", ids, False, rng) for _ in range(50)} == {a}


def test_exploration_with_held_choices_still_asks_the_teacher_until_nothing_new(toy):
    env = GridEnv()
    teacher = ExpertTeacher(env)
    report = explore(env, toy, teacher, seed=5, patience=10, max_episodes=300, held=("nav",))
    assert report.converged and report.per_episode[-10:] == [0] * 10
    assert report.induced["nav"] == len(toy.r_action_ids("nav")) == teacher.asked > 0
