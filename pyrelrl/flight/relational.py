"""The flight domain as relational RL: state terms, the environment, traces -> frames, teachers.

State term (read by ``domains/flight/rules.pl``)::

    flight(Dist, Elev, Orient, Roll, RollTrend, BankErr, ElevTrend)

built from :meth:`pyrelrl.flight.navigation.Navigator.features` (numbers only; Prolog does the
discretisation). ``ElevTrend`` is the change of ``Elev`` since the previous step for the same
goal (0 at the first step of each goal).

Rule sets: ``chapter`` = kinds ``al`` + ``el`` (Exhibits 5 and 4, the faithful reproduction),
``extended`` = ``al_x`` + ``el_x`` (bank error instead of plane_rol; finer elevation bands and
an elevation trend), ``compact`` = ``al_c`` + ``el_c`` (inner-loop features only: bank error
and roll trend; flight-path error, its trend and the bank level). The first kind of a set
drives stick X (ailerons), the second stick Y.

Rewards (chapter): +20 when a goal is crossed within 100 ft, -1 for every other step, -10 for a
crash (and, applied by the episode loop, for an r-state without applicable r-action). With
``per_axis`` (the default of the shipped experiments) the aileron controller earns its +20 when
the lateral miss is within 100 ft and the elevation controller when the vertical miss is: the two
problems are learned separately, so each is credited for its own axis.
"""

from __future__ import annotations

import math
import sys
from collections.abc import Callable, Iterable, Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any, TextIO

import numpy as np

from pyrelrl.engine import Term
from pyrelrl.errors import ConfigError
from pyrelrl.flight.fly import Controller, default_max_steps
from pyrelrl.flight.mission import Mission
from pyrelrl.flight.navigation import GoalResult, Navigator
from pyrelrl.flight.pilots import discrete_bank_command, discrete_path_error, make_pilot
from pyrelrl.flight.sim import FlightSim
from pyrelrl.flight.traces import Trace
from pyrelrl.learn import Domain, Frame, QTable, Transition
from pyrelrl.paths import domain_dir

RULE_SETS: dict[str, tuple[str, str]] = {
    "chapter": ("al", "el"),
    "extended": ("al_x", "el_x"),
    "compact": ("al_c", "el_c"),
}
AXIS: dict[str, str] = {"al": "x", "al_x": "x", "al_c": "x", "el": "y", "el_x": "y", "el_c": "y"}

# Mirrors of the Prolog stick bands (tests check they agree with rules.pl).
X_LABELS = ("farleft", "left", "nil", "right", "farright")
Y_LABELS = ("fardown", "down", "nil", "up", "farup")
X_VALUES = {"farleft": -0.15, "left": -0.05, "nil": -0.01, "right": 0.05, "farright": 0.15}
Y_VALUES = {"fardown": 0.45, "down": 0.35, "nil": 0.25, "up": 0.15, "farup": 0.05}


def uses_path_error(kinds: Iterable[str]) -> bool:
    """True for a rule set whose Elev slot is the :func:`path_error` (the compact set)."""
    return "el_c" in kinds


def rules_path() -> Path:
    """The shipped flight rules (works from a checkout and an installed wheel)."""
    return domain_dir("flight") / "rules.pl"


def rule_set(name: str) -> tuple[str, str]:
    """(aileron kind, elevation kind) of a rule set."""
    try:
        return RULE_SETS[name]
    except KeyError:
        raise ConfigError(f"unknown rule set '{name}' (known: {', '.join(RULE_SETS)})") from None


def _band5(v: float, inner: float, outer: float, labels: Sequence[str]) -> str:
    if v > outer:
        return labels[4]
    if v > inner:
        return labels[3]
    if v >= -inner:
        return labels[2]
    if v >= -outer:
        return labels[1]
    return labels[0]


def stick_x_label(x: float) -> str:
    """Chapter band of stick X: farleft < -0.1 <= left < -0.03 <= nil <= 0.03 < right ..."""
    return _band5(x, 0.03, 0.1, X_LABELS)


def stick_y_label(y: float) -> str:
    """Chapter band of stick Y: farup < 0.1 <= up < 0.2 <= nil <= 0.3 < down <= 0.4 < fardown."""
    return _band5(y - 0.25, 0.05, 0.15, ("farup", "up", "nil", "down", "fardown"))


def stick_action(kind: str, stick: tuple[float, float]) -> Term:
    """The ``move_stick(Label)`` action of ``kind`` for a continuous stick (X, Y)."""
    if AXIS[kind] == "x":
        return Term("move_stick", stick_x_label(stick[0]))
    return Term("move_stick", stick_y_label(stick[1]))


def action_label(action: Any) -> str:
    """The label of a ``move_stick(Label)`` term."""
    if not isinstance(action, Term) or action.name != "move_stick" or len(action.args) != 1:
        raise ValueError(f"not a move_stick/1 action: {action!r}")
    return str(action.args[0])


def path_error(f: Mapping[str, float]) -> float:
    """Compact rule set, Elev slot: the discrete pilot's flight-path error
    (:func:`pyrelrl.flight.pilots.discrete_path_error`)."""
    return discrete_path_error(f)


def compact_bank_error(f: Mapping[str, float]) -> float:
    """Compact rule set, BankErr slot: bank minus the discrete pilot's commanded bank
    (:func:`pyrelrl.flight.pilots.discrete_bank_command`)."""
    return f["roll_deg"] - discrete_bank_command(f)


class StateBuilder:
    """Features -> state term, remembering what the trend of the elevation needs.

    With ``path=True`` (the compact rule set) the Elev slot (and its trend) is the
    :func:`path_error` and the BankErr slot the :func:`compact_bank_error`; otherwise they
    are the chapter's unclipped ``elevation_deg`` and the plain ``bank_error_deg``.
    """

    def __init__(self, path: bool = False) -> None:
        self.path = path
        self.reset()

    def reset(self) -> None:
        self._prev_elev: float | None = None
        self._goal = -1.0

    def __call__(self, f: Mapping[str, float]) -> Term:
        elev = path_error(f) if self.path else f["elevation_deg"]
        goal = f["goal_index"]
        trend = 0.0 if self._prev_elev is None or goal != self._goal else elev - self._prev_elev
        self._prev_elev, self._goal = elev, goal
        bank_err = compact_bank_error(f) if self.path else f["bank_error_deg"]
        return Term(
            "flight",
            f["distance_ft"],
            elev,
            f["orientation_deg"],
            f["roll_deg"],
            f["roll_trend_deg"],
            bank_err,
            trend,
        )


# -- rewards ------------------------------------------------------------------------------------


@dataclass(frozen=True)
class Rewards:
    """The chapter's reward scheme (see the module docstring)."""

    goal: float = 20.0
    step: float = -1.0
    crash: float = -10.0
    tolerance_ft: float = 100.0
    per_axis: bool = True
    shaping: float = 0.0

    def shaped(self, kind: str, f: Mapping[str, float]) -> float:
        """Extra per-step penalty (extended experiments only): ``-shaping`` times the
        controller's own error, |orientation| / 30 deg for ailerons and |elevation| / 10 deg
        for the elevator, each capped at 1 (compact kinds: |bank error| / 30 deg and
        sqrt(|path error| / 10 deg), steepest near 0 where the elevator has to chatter
        between two stick values). Zero in the chapter's scheme."""
        if not self.shaping:
            return 0.0
        if kind == "al_c":  # compact set: the error of the controller's own loop
            return -self.shaping * min(1.0, abs(compact_bank_error(f)) / 30.0)
        if kind == "el_c":
            return -self.shaping * math.sqrt(min(1.0, abs(path_error(f)) / 10.0))
        if AXIS[kind] == "x":
            return -self.shaping * min(1.0, abs(f["orientation_deg"]) / 30.0)
        return -self.shaping * min(1.0, abs(f["elevation_deg"]) / 10.0)

    def for_goal(self, kind: str, g: GoalResult | None) -> float:
        """Reward of ``kind`` for a step on which ``g`` was passed (or None)."""
        if g is None or not g.crossed:
            return self.step
        tol = self.tolerance_ft
        if self.per_axis:
            miss = abs(g.lateral_ft) if AXIS[kind] == "x" else abs(g.vertical_ft)
            return self.goal if miss <= tol else self.step
        ok = abs(g.lateral_ft) <= tol and abs(g.vertical_ft) <= tol
        return self.goal if ok else self.step


def outcome_info(goals: Sequence[GoalResult], n_goals: int, crashed: bool) -> dict[str, Any]:
    """Scalar end-of-flight figures (copied into the training history)."""
    n = max(1, n_goals)
    return {
        "goals_passed": len(goals),
        "w100": sum(g.within_100 for g in goals) / n,
        "w200": sum(g.within_200 for g in goals) / n,
        "lat100": sum(abs(g.lateral_ft) <= 100 for g in goals) / n,
        "vert100": sum(abs(g.vertical_ft) <= 100 for g in goals) / n,
        "all100": len(goals) == n_goals and all(g.within_100 for g in goals),
        "all_lat100": len(goals) == n_goals and all(abs(g.lateral_ft) <= 100 for g in goals),
        "all_vert100": len(goals) == n_goals and all(abs(g.vertical_ft) <= 100 for g in goals),
        "crashed": crashed,
    }


# -- the environment ----------------------------------------------------------------------------


class FlightEnv:
    """A mission flown by two relational controllers (``RelationalEnv`` protocol)."""

    def __init__(
        self,
        mission: Mission,
        kinds: tuple[str, str] = ("al", "el"),
        *,
        turbulence: int = 0,
        aircraft: str = "t6texan2",
        control_hz: int = 10,
        rewards: Rewards | None = None,
        max_steps: int | None = None,
    ) -> None:
        if len(kinds) != 2 or AXIS.get(kinds[0]) != "x" or AXIS.get(kinds[1]) != "y":
            raise ConfigError(f"kinds must be (aileron kind, elevation kind), not {kinds}")
        self.mission = mission
        self.kinds = tuple(kinds)
        self.turbulence = turbulence
        self.rewards = rewards or Rewards()
        self.sim = FlightSim(aircraft, control_hz)
        self.max_steps = max_steps or default_max_steps(mission, control_hz)
        self.builder = StateBuilder(uses_path_error(self.kinds))
        self.nav = Navigator(mission)
        self.features: dict[str, float] = {}
        self.steps = 0
        self.episode = 0
        self.trajectory: list[tuple[float, float, float]] = []

    def reset(self, *, seed: int | None = None) -> tuple[Term, dict[str, Any]]:
        """Start the mission (the seed drives the turbulence)."""
        reading = self.sim.reset(self.mission.start, self.turbulence, 0 if seed is None else seed)
        self.nav = Navigator(self.mission)
        self.nav.reset(reading)
        self.builder.reset()
        self.steps = 0
        self.episode += 1
        self.trajectory = [(reading.north_ft, reading.east_ft, reading.alt_ft)]
        self.features = self.nav.features(reading)
        return self.builder(self.features), {}

    def stick(self, actions: Mapping[str, Any]) -> tuple[float, float]:
        """Stick (X, Y) that executes one action per kind."""
        return (
            X_VALUES[action_label(actions[self.kinds[0]])],
            Y_VALUES[action_label(actions[self.kinds[1]])],
        )

    def step(
        self, actions: Mapping[str, Any]
    ) -> tuple[Term, dict[str, float], bool, bool, dict[str, Any]]:
        """Hold the chosen stick for one control period."""
        out = self.sim.step(*self.stick(actions))
        self.steps += 1
        r = out.reading
        self.trajectory.append((r.north_ft, r.east_ft, r.alt_ft))
        n = len(self.mission.waypoints)
        if out.crashed:
            info = outcome_info(self.nav.results, n, True)
            info["crash_reason"] = out.crash_reason
            reward = dict.fromkeys(self.kinds, self.rewards.crash)
            return self.builder(self.features), reward, True, False, info
        passed = self.nav.update(r)
        self.features = self.nav.features(r)
        rw = self.rewards
        reward = {k: rw.for_goal(k, passed) + rw.shaped(k, self.features) for k in self.kinds}
        done = self.nav.done
        truncated = not done and self.steps >= self.max_steps
        # Always filled: an episode can also end because a controller has no r-action.
        info = outcome_info(self.nav.results, n, False)
        return self.builder(self.features), reward, done, truncated, info


# -- traces -> frames and transitions -----------------------------------------------------------


def trace_frames(trace: Trace, kinds: Sequence[str], source: str = "") -> list[Frame]:
    """BC frames: state term and the expert's stick as a ``move_stick`` label per kind."""
    builder = StateBuilder(uses_path_error(kinds))
    frames = []
    for fr in trace.frames:
        state = builder(fr.features)
        stick = (fr.stick_x, fr.stick_y)
        frames.append(Frame(state, {k: stick_action(k, stick) for k in kinds}, source, fr.step))
    return frames


def trace_transitions(
    trace: Trace, kinds: Sequence[str], rewards: Rewards | None = None
) -> list[Transition]:
    """Q-seeding transitions of a trace with the environment's rewards."""
    rewards = rewards or Rewards()
    frames = trace_frames(trace, kinds)
    feats = [fr.features for fr in trace.frames]
    by_step = {g.step: g for g in trace.goals}
    out = []
    for i, fr in enumerate(frames):
        last = i == len(frames) - 1
        if last and trace.crashed:
            reward = dict.fromkeys(kinds, rewards.crash)
        else:
            g = by_step.get(i + 1)
            after = feats[i + 1] if not last else feats[i]
            reward = {k: rewards.for_goal(k, g) + rewards.shaped(k, after) for k in kinds}
        nxt = frames[i + 1].state if not last else fr.state
        out.append(Transition(fr.state, fr.actions, reward, nxt, last))
    return out


# -- teachers -----------------------------------------------------------------------------------


class ScriptedTeacher:
    """An expert pilot that answers when no r-action applies (exploration mode).

    The pilot is run on every step (so its integrator stays current); its stick is only
    returned as advice where the learned r-actions leave a controller without choice.
    """

    def __init__(self, env: FlightEnv, pilot: str | Controller = "pid") -> None:
        self.env = env
        self.pilot = make_pilot(pilot) if isinstance(pilot, str) else pilot
        self._key: tuple[int, int] | None = None
        self._stick = (0.0, 0.25)
        self.asked = 0

    def _current(self) -> tuple[float, float]:
        key = (self.env.episode, self.env.steps)
        if key != self._key:
            if self.env.steps == 0:
                reset = getattr(self.pilot, "reset", None)
                if callable(reset):
                    reset()
            self._stick = self.pilot(self.env.features)
            self._key = key
        return self._stick

    def advise(
        self, kind: str, state: Any, rstate: Any, applicable: Mapping[int, list[Any]]
    ) -> Any | None:
        stick = self._current()
        if applicable:
            return None
        self.asked += 1
        return stick_action(kind, stick)


class InteractiveTeacher:
    """A person at a terminal: shown the situation and the five stick choices, asked for one.

    The answer is validated against the fixed labels (a number 1-5 or a label name); it is
    data, never Prolog text. An empty answer or ``q`` gives no advice (the flight then ends
    for lack of an r-action, as without a teacher). ``always`` asks on every step, not only
    where no r-action applies.
    """

    def __init__(
        self,
        env: FlightEnv | None = None,
        *,
        input_fn: Callable[[str], str] = input,
        out: TextIO | None = None,
        always: bool = False,
        max_tries: int = 5,
    ) -> None:
        self.env = env
        self.input_fn = input_fn
        self.out = out or sys.stdout
        self.always = always
        self.max_tries = max_tries
        self.asked = 0

    def describe(self, kind: str, rstate: Any, applicable: Mapping[int, list[Any]]) -> str:
        """The prompt text: numbers, r-state, applicable r-actions and the choices."""
        lines = [f"--- {kind} controller ({'stick X' if AXIS[kind] == 'x' else 'stick Y'})"]
        if self.env is not None and self.env.features:
            f = self.env.features
            lines.append(
                f"goal {int(f['goal_index']) + 1}: distance {f['distance_ft']:.0f} ft, "
                f"elevation {f['elevation_deg']:+.1f} deg, orientation "
                f"{f['orientation_deg']:+.1f} deg, roll {f['roll_deg']:+.1f} deg "
                f"(trend {f['roll_trend_deg']:+.1f}), airspeed {f['airspeed_kt']:.0f} kt"
            )
        lines.append("r-state: " + ", ".join(str(a) for a in rstate))
        if applicable:
            acts = ", ".join(f"{i}: {action_label(a[0])}" for i, a in sorted(applicable.items()))
            lines.append(f"applicable r-actions: {acts}")
        else:
            lines.append("no r-action applies here: choose the stick")
        labels = X_LABELS if AXIS[kind] == "x" else Y_LABELS
        lines.append(
            "choices: "
            + "  ".join(f"{i}={lab}" for i, lab in enumerate(labels, 1))
            + "  (empty or q = no advice)"
        )
        return "\n".join(lines)

    def parse(self, kind: str, answer: str) -> str | None:
        """Validated label for ``answer``; ``None`` for no advice; ValueError when invalid."""
        labels = X_LABELS if AXIS[kind] == "x" else Y_LABELS
        a = answer.strip().lower()
        if a in ("", "q"):
            return None
        if a.isdigit() and 1 <= int(a) <= len(labels):
            return labels[int(a) - 1]
        if a in labels:
            return a
        raise ValueError(f"'{answer.strip()}' is not one of 1-{len(labels)} or {', '.join(labels)}")

    def advise(
        self, kind: str, state: Any, rstate: Any, applicable: Mapping[int, list[Any]]
    ) -> Any | None:
        if applicable and not self.always:
            return None
        self.asked += 1
        print(self.describe(kind, rstate, applicable), file=self.out)
        for _ in range(self.max_tries):
            try:
                answer = self.input_fn(f"{kind}> ")
            except EOFError:
                return None
            try:
                label = self.parse(kind, answer)
            except ValueError as exc:
                print(f"invalid choice: {exc}", file=self.out)
                continue
            return None if label is None else Term("move_stick", label)
        print("too many invalid answers: no advice", file=self.out)
        return None


# -- a learned policy as a pilot ----------------------------------------------------------------


class PolicyPilot:
    """Greedy relational policy as a features -> stick controller (for eval and plots).

    Ties (and r-states never updated) are broken uniformly by a generator reseeded at
    ``reset(seed)``. Where no r-action applies the controller keeps its previous label and
    counts the event in ``no_action``.
    """

    def __init__(
        self, domain: Domain, tables: Mapping[str, QTable], kinds: tuple[str, str], seed: int = 0
    ) -> None:
        self.domain = domain
        self.tables = tables
        self.kinds = kinds
        self.seed = seed
        self.builder = StateBuilder(uses_path_error(kinds))
        self.reset()

    def reset(self, seed: int | None = None) -> None:
        if seed is not None:
            self.seed = seed
        self.rng = np.random.default_rng([self.seed, 7])
        self.builder.reset()
        self.labels = {self.kinds[0]: "nil", self.kinds[1]: "nil"}
        self.no_action = 0

    def __call__(self, f: Mapping[str, float]) -> tuple[float, float]:
        state = self.builder(f)
        for k in self.kinds:
            s, app = self.domain.rstate_and_actions(k, state)
            if not app:
                self.no_action += 1
                continue
            ids = sorted(app)
            rid = self.tables[k].greedy(s, ids, self.rng) if k in self.tables else ids[0]
            acts = app[rid]
            act = acts[0] if len(acts) == 1 else acts[int(self.rng.integers(len(acts)))]
            self.labels[k] = action_label(act)
        return X_VALUES[self.labels[self.kinds[0]]], Y_VALUES[self.labels[self.kinds[1]]]


def count_by_kind(domain: Domain, kinds: Iterable[str]) -> dict[str, int]:
    """Number of r-actions per kind currently in the domain."""
    return {k: len(domain.r_action_ids(k)) for k in kinds}


def sample_states(kind: str, n: int, seed: int) -> list[Term]:
    """``n`` state terms for ``kind`` from a scripted flight of the 8-goal mission at maximum
    turbulence (for ``pyrelrl check``, the soak benchmark and the property tests)."""
    from pyrelrl.flight.traces import record_flight

    trace = record_flight("eight_goals", pilot="pid-noisy", turbulence=10, seed=seed)
    frames = trace_frames(trace, [kind])
    rng = np.random.default_rng(seed)
    picks = rng.choice(len(frames), size=min(n, len(frames)), replace=False)
    return [frames[int(i)].state for i in sorted(picks)]
