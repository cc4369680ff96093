"""Held decisions (one learning update per r-transition) and what follows an r-state with no
applicable r-action (the episode ends, or the kind repeats its action and learns afresh)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from examples.gridworld.gridworld import SPEC, ExpertTeacher, GridEnv, expert_episodes
from pyrelrl.engine import Term
from pyrelrl.errors import ConfigError
from pyrelrl.learn import QTable, RQLearning, explore, run_episode
from pyrelrl.learn.agents import HeldDecisions
from pyrelrl.learn.config import Schema, config_from_table
from pyrelrl.learn.domain import Domain
from pyrelrl.learn.estimate import add_demonstrations
from pyrelrl.learn.exploration import UniformChooser
from pyrelrl.learn.model import RModel
from pyrelrl.learn.modelbased import PlanningAgent
from pyrelrl.learn.pipeline import make_agents, make_planner

ROOT = Path(__file__).resolve().parent.parent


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


def test_a_held_planner_tapes_r_transitions_and_plans_on_them():
    held = _config({"algorithm": "dyna", "decisions": "rstate", "decision_reward": -1.0})
    agents = make_agents(held, {"nav": QTable(0.0)})
    agent = agents["nav"]
    assert isinstance(agent, HeldDecisions) and isinstance(agent.inner, PlanningAgent)
    rng = np.random.default_rng(0)
    agent.start("s1", [3], rng)
    for _ in range(3):
        agent.step(2.0, "s1", [3], False, rng)
    agent.step(2.0, "s2", [5], False, rng)
    agent.step(10.0, "s2", [], True, rng)
    model = RModel()
    agent.inner.tape.commit(model.kind("nav"), "goal")
    m = model.kind("nav")
    assert m.transitions() == 2  # two decisions, not five steps
    assert m.successors("s1", 3) == [("s2", 1.0)] and m.mean_reward("s1", 3) == 7.0
    assert m.mean_reward("s2", 5) == 9.0
    assert make_planner(SPEC, held, agents) is not None
    with pytest.raises(ConfigError, match="step, rstate|one of"):
        _config({"decisions": "sometimes"})


def test_held_traces_count_one_decision_per_r_state_run(prolog):
    from pyrelrl.learn.cloning import clone

    demos = expert_episodes(5, GridEnv(6), 0.3, 100)
    with Domain(ROOT / "examples/gridworld/rules.pl", prolog=prolog) as d:
        clone(d, demos.frames, kinds=("nav",), progress=False)
        steps, decisions = RModel(), RModel()
        add_demonstrations(d, demos, ["nav"], steps)
        add_demonstrations(d, demos, ["nav"], decisions, held={"nav": -1.0})
    per_step, held = steps.kinds["nav"], decisions.kinds["nav"]

    def total(m):
        return sum(m.mean_reward(s, a) * m.visits(s, a) for s, a in m.pairs())

    n = held.transitions()
    assert 0 < n < per_step.transitions()
    # Every step's reward is in exactly one decision, and each decision pays its -1 once.
    assert total(held) == pytest.approx(total(per_step) - n)
    # A decision ends where the r-state changes (a self-loop only when the expert's
    # r-action changed inside one r-state).
    loops = sum(row.get(i, 0) for (i, _), row in held.counts.items())
    assert loops < n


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
