"""The flight environment of the episode loop: a mission flown by two relational controllers.

Rewards (chapter): +20 when a goal is crossed within 100 ft, -1 for every other step, -10 for a
crash (and, applied by the episode loop as ``[training] no_action_reward``, for an r-state
without applicable r-action). With ``per_axis`` (the default of the shipped experiments) the
aileron controller earns its +20 when the lateral miss is within 100 ft and the elevation
controller when the vertical miss is: the two problems are learned separately, so each is
credited for its own axis.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any

from pyrelrl.engine import Term
from pyrelrl.errors import ConfigError
from pyrelrl.flight.fly import default_max_steps
from pyrelrl.flight.mission import Mission
from pyrelrl.flight.navigation import GoalResult, Navigator
from pyrelrl.flight.sim import FlightSim
from pyrelrl.flight.terms import (
    AXIS,
    StateBuilder,
    action_label,
    compact_bank_error,
    path_error,
    stick_of,
    uses_path_error,
)


@dataclass(frozen=True)
class Rewards:
    """``[rewards]``: the chapter's reward scheme (see the module docstring)."""

    goal: float = 20.0
    step: float = -1.0
    crash: float = -10.0
    tolerance_ft: float = field(default=100.0, metadata={"min": 0.0})
    per_axis: bool = True
    shaping: float = field(default=0.0, metadata={"min": 0.0})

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
    """Scalar end-of-flight figures (copied into the run's ``metrics.jsonl``)."""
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
        sim: FlightSim | None = None,
    ) -> None:
        if len(kinds) != 2 or AXIS.get(kinds[0]) != "x" or AXIS.get(kinds[1]) != "y":
            raise ConfigError(f"kinds must be (aileron kind, elevation kind), not {kinds}")
        self.mission = mission
        self.kinds = tuple(kinds)
        self.turbulence = turbulence
        self.rewards = rewards or Rewards()
        self.sim = sim or FlightSim(aircraft, control_hz)
        self.max_steps = max_steps or default_max_steps(mission, self.sim.control_hz)
        self.builder = StateBuilder(uses_path_error(self.kinds))
        self.nav = Navigator(mission)
        self.features: dict[str, float] = {}
        self.steps = 0
        self.episode = 0
        self.trajectory: list[tuple[float, float, float]] = []

    def reset(
        self, *, seed: int | None = None, options: dict[str, Any] | None = None
    ) -> tuple[Term, dict[str, Any]]:
        """Start the mission (the seed drives the turbulence; there are no other starts)."""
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
        return stick_of({k: action_label(actions[k]) for k in self.kinds}, self.kinds)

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
