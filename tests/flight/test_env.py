"""The flight environment, rewards, trace conversion, the teachers and the policy pilot."""

from __future__ import annotations

import io

import numpy as np
import pytest

from pyrelrl.engine import Term, t
from pyrelrl.errors import ConfigError
from pyrelrl.flight.demonstrations import trace_frames, trace_transitions
from pyrelrl.flight.env import FlightEnv, Rewards
from pyrelrl.flight.fly import fly_mission
from pyrelrl.flight.mission import parse_mission
from pyrelrl.flight.navigation import GoalResult
from pyrelrl.flight.pilot import PolicyPilot
from pyrelrl.flight.sim import FlightSim
from pyrelrl.flight.teachers import InteractiveTeacher, ScriptedTeacher
from pyrelrl.flight.terms import Y_LABELS, rules_path, stick_x_label, stick_y_label
from pyrelrl.flight.traces import record_flight
from pyrelrl.learn import Domain, Policy, QTable, clone, make_agent, run_episode

SHORT = {
    "name": "short",
    "window_ft": 100,
    "start": {"altitude_ft": 5000, "speed_kt": 180, "heading_deg": 0},
    "waypoint": [{"north_ft": 4000, "east_ft": 300, "altitude_ft": 5050}],
}


@pytest.fixture(scope="module")
def short():
    return parse_mission(SHORT, "short.toml")


def goal(lat: float, vert: float, crossed: bool = True) -> GoalResult:
    return GoalResult(
        0,
        10,
        crossed,
        lat,
        vert,
        False,
        abs(lat) <= 100 and abs(vert) <= 100,
        abs(lat) <= 200 and abs(vert) <= 200,
    )


def test_rewards_per_axis_and_joint() -> None:
    r = Rewards()
    assert r.for_goal("al", None) == -1.0
    assert r.for_goal("al", goal(50, 300)) == 20.0
    assert r.for_goal("el", goal(50, 300)) == -1.0
    assert r.for_goal("el", goal(150, 30)) == 20.0
    assert r.for_goal("al", goal(10, 10, crossed=False)) == -1.0
    joint = Rewards(per_axis=False)
    assert joint.for_goal("al", goal(50, 300)) == -1.0
    assert joint.for_goal("el_x", goal(50, 90)) == 20.0
    assert (
        Rewards(shaping=0.5).shaped("al", {"orientation_deg": 60.0, "elevation_deg": 0.0}) == -0.5
    )


def test_env_flies_and_reports(short) -> None:
    env = FlightEnv(short, ("al", "el"), turbulence=5)
    s, _ = env.reset(seed=3)
    assert s.name == "flight" and len(s.args) == 7
    total = 0.0
    done = trunc = False
    info: dict = {}
    while not (done or trunc):
        s, reward, done, trunc, info = env.step(
            {"al": t("move_stick", "nil"), "el": t("move_stick", "nil")}
        )
        total += reward["al"]
    assert env.steps > 100 and done
    assert info["goals_passed"] == 1 and not info["crashed"]
    with pytest.raises(ConfigError):
        FlightEnv(short, ("el", "al"))


def test_trace_frames_and_transitions(short) -> None:
    trace = record_flight(short, "pid", 0, 0)
    frames = trace_frames(trace, ("al", "el"), "x.jsonl")
    assert len(frames) == len(trace.frames)
    f0 = trace.frames[0]
    assert frames[0].actions["al"] == t("move_stick", stick_x_label(f0.stick_x))
    assert frames[0].actions["el"] == t("move_stick", stick_y_label(f0.stick_y))
    trs = trace_transitions(trace, ("al", "el"))
    rewards = [tr.reward["al"] for tr in trs]
    g = trace.goals[0]
    assert rewards[g.step - 1] == (20.0 if abs(g.lateral_ft) <= 100 else -1.0)
    assert rewards.count(-1.0) >= len(rewards) - 1
    assert trs[-1].done and not any(tr.done for tr in trs[:-1])


def test_scripted_teacher_where_nothing_applies_or_intervening(short, prolog) -> None:
    d = Domain(rules_path(), prolog=prolog)
    env = FlightEnv(short, ("al", "el"))
    teacher = ScriptedTeacher(env, "pid")
    s, _ = env.reset(seed=0)
    assert teacher.advise("al", s, (), {1: [t("move_stick", "nil")]}) is None
    advice = teacher.advise("el", s, (), {})
    assert isinstance(advice, Term) and advice.args[0] in Y_LABELS
    agents = {k: make_agent("q", QTable(-1.0)) for k in env.kinds}
    res = run_episode(env, d, agents, np.random.default_rng(0), seed=0, teacher=teacher)
    assert res.induced["al"] >= 1 and res.induced["el"] >= 1
    # Intervening: it acts where no applicable r-action moves the stick as it would.
    keen = ScriptedTeacher(env, "pid", intervenes=True)
    s, _ = env.reset(seed=0)
    own = keen.advise("al", s, (), {})
    assert keen.advise("al", s, (), {1: [own], 2: [t("move_stick", "zz")]}) is None
    assert keen.advise("al", s, (), {2: [t("move_stick", "zz")]}) == own


def test_interactive_teacher_with_scripted_stdin(short) -> None:
    env = FlightEnv(short, ("al", "el"))
    env.reset(seed=0)
    answers = iter(["7", "sideways", "(foo) :- halt.", "4"])
    out = io.StringIO()
    teacher = InteractiveTeacher(env, input_fn=lambda _p: next(answers), out=out)
    rstate = (t("distance_goal", "far"),)
    assert teacher.advise("al", None, rstate, {}) == t("move_stick", "right")
    text = out.getvalue()
    assert "choices: 1=farleft" in text and "distance" in text
    assert text.count("invalid choice") == 3
    # Applicable r-actions: not asked unless `always`.
    assert teacher.advise("al", None, rstate, {3: [t("move_stick", "nil")]}) is None
    answers2 = iter(["up", ""])
    t2 = InteractiveTeacher(env, input_fn=lambda _p: next(answers2), out=io.StringIO(), always=True)
    assert t2.advise("el", None, rstate, {3: [t("move_stick", "nil")]}) == t("move_stick", "up")
    assert t2.advise("el", None, rstate, {}) is None  # empty answer: no advice

    def eof(_p: str) -> str:
        raise EOFError

    assert (
        InteractiveTeacher(env, input_fn=eof, out=io.StringIO()).advise("al", None, rstate, {})
        is None
    )


def test_bc_then_policy_pilot_flies(short, prolog) -> None:
    d = Domain(rules_path(), prolog=prolog)
    trace = record_flight(short, "pid", 0, 0)
    clone(d, trace_frames(trace, ("al_x", "el_x")))
    pilot = PolicyPilot(Policy(d, {"al_x": QTable(), "el_x": QTable()}), ("al_x", "el_x"), 1)
    res = fly_mission(FlightSim(), short, pilot, 0, 1)
    assert len(res.goals) == 1 and not res.crashed


def test_policy_pilot_is_the_greedy_rule_and_keeps_its_label(short, prolog) -> None:
    """Ties go to the lowest id (no random draw); a controller without an applicable r-action
    keeps its previous label and the step is counted."""
    d = Domain(rules_path(), prolog=prolog)
    d.all_r_actions("al")  # five r-actions (one per label) in every aileron r-state
    d.all_r_actions("el")
    env = FlightEnv(short, ("al", "el"))
    state, _ = env.reset(seed=0)
    rs, app = d.rstate_and_actions("al", state)
    ids = sorted(app)
    q = QTable(-1.0)
    q[rs, ids[3]] = 5.0
    q[rs, ids[1]] = 5.0  # tied with ids[3]: the lower id wins, whatever the generator
    el = d.applicable("el", state)
    pilot = PolicyPilot(Policy(d, {"al": q, "el": QTable(-1.0)}), ("al", "el"))
    for seed in range(5):
        pilot.reset(seed)
        pilot(env.features)
        assert pilot.labels["al"] == app[ids[1]][0].args[0]
        # Every elevation pair unlearned: all tied at q_init, so the lowest id.
        assert pilot.labels["el"] == el[min(el)][0].args[0]
    d.reset_learned()  # no r-action applies any more
    pilot.reset(0)
    pilot.labels = {"al": "left", "el": "up"}
    assert pilot(env.features) == (-0.05, 0.15) and pilot.no_action == 2


class _FaultyFDM:
    """Wraps the JSBSim executive: one property reads as ``value`` or ``run()`` raises."""

    def __init__(self, fdm, prop: str | None = None, value: float = 0.0, raise_on_run=False):
        self.fdm, self.prop, self.value, self.raise_on_run = fdm, prop, value, raise_on_run

    def __getitem__(self, key: str) -> float:
        return self.value if key == self.prop else self.fdm[key]

    def __setitem__(self, key: str, value: float) -> None:
        self.fdm[key] = value

    def run(self) -> bool:
        if self.raise_on_run:
            raise RuntimeError("JSBSim diverged")
        return self.fdm.run()

    def get_sim_time(self) -> float:
        return self.fdm.get_sim_time()


@pytest.mark.parametrize(
    ("fault", "reason"),
    [
        ({"prop": "velocities/vc-kts", "value": float("nan")}, "non-finite state"),
        ({"prop": "position/h-sl-ft", "value": 20.0}, "below floor"),
        ({"raise_on_run": True}, "simulation error: RuntimeError"),
    ],
)
def test_simulator_faults_end_the_flight_with_the_crash_reward(short, fault, reason) -> None:
    env = FlightEnv(short, ("al", "el"), rewards=Rewards(crash=-10.0))
    env.reset(seed=0)
    nil = {"al": t("move_stick", "nil"), "el": t("move_stick", "nil")}
    env.step(nil)
    env.sim._fdm = _FaultyFDM(env.sim._fdm, **fault)
    _, reward, done, truncated, info = env.step(nil)
    assert done and not truncated and reward == {"al": -10.0, "el": -10.0}
    assert info["crashed"] and reason in info["crash_reason"]
    env.reset(seed=1)  # a fresh flight after the fault
