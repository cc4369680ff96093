"""Fly a whole mission with any controller (features -> stick) and collect the outcome."""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field

from pyrelrl.flight.mission import Mission
from pyrelrl.flight.navigation import GoalResult, Navigator
from pyrelrl.flight.sim import FlightSim, Reading

Controller = Callable[[Mapping[str, float]], tuple[float, float]]
# Called once per decision with (step, reading, features, stick) before the stick is applied.
StepHook = Callable[[int, Reading, dict[str, float], tuple[float, float]], None]


@dataclass
class FlightResult:
    """Per-goal outcome, crash flag and path of one flight."""

    mission: str
    goals: list[GoalResult]
    goal_count: int
    crashed: bool
    crash_reason: str
    steps: int
    trajectory: list[tuple[float, float, float]] = field(repr=False)

    def _rate(self, attr: str) -> float:
        # Goals never reached (crash, step limit) count as missed.
        return sum(getattr(g, attr) for g in self.goals) / self.goal_count

    @property
    def within_100_rate(self) -> float:
        """Fraction of the mission's goals passed within 100 ft (both axes)."""
        return self._rate("within_100")

    @property
    def within_200_rate(self) -> float:
        """Fraction of the mission's goals passed within 200 ft (both axes)."""
        return self._rate("within_200")

    @property
    def within_window_rate(self) -> float:
        """Fraction of goals passed within the mission's own window."""
        return self._rate("within_window")

    @property
    def completed(self) -> bool:
        """Every goal passed or given up, without a crash."""
        return not self.crashed and len(self.goals) == self.goal_count


def default_max_steps(mission: Mission, control_hz: int) -> int:
    """Twice the time the legs take at 120 kt, plus a minute: generous but finite."""
    seconds = 2.0 * mission.length_ft() / (120 * 1.68781) + 60.0
    return math.ceil(seconds * control_hz)


def fly_mission(
    sim: FlightSim,
    mission: Mission,
    controller: Controller,
    turbulence: int = 0,
    seed: int = 0,
    max_steps: int | None = None,
    on_step: StepHook | None = None,
) -> FlightResult:
    """Reset ``sim`` to the mission start and fly until done, crashed or ``max_steps``.

    A controller with a ``reset()`` method is reset first so that flights are independent.
    """
    reset = getattr(controller, "reset", None)
    if callable(reset):
        reset()
    limit = max_steps if max_steps is not None else default_max_steps(mission, sim.control_hz)
    reading = sim.reset(mission.start, turbulence, seed)
    nav = Navigator(mission)
    nav.reset(reading)
    trajectory = [(reading.north_ft, reading.east_ft, reading.alt_ft)]
    crashed, reason, steps = False, "", 0
    features = nav.features(reading)
    while not nav.done and steps < limit:
        stick = controller(features)
        if on_step is not None:
            on_step(steps, reading, features, stick)
        outcome = sim.step(*stick)
        steps += 1
        reading = outcome.reading
        trajectory.append((reading.north_ft, reading.east_ft, reading.alt_ft))
        if outcome.crashed:
            crashed, reason = True, outcome.crash_reason
            break
        nav.update(reading)
        features = nav.features(reading)
    return FlightResult(
        mission.name,
        list(nav.results),
        len(mission.waypoints),
        crashed,
        reason,
        steps,
        trajectory,
    )
