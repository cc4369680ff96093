"""Scripted pilots fly the shipped missions; worse pilots are reproducible for a seed."""

from __future__ import annotations

import pytest

from pyrelrl.errors import ConfigError
from pyrelrl.flight.fly import fly_mission
from pyrelrl.flight.mission import Mission
from pyrelrl.flight.pilots import PILOT_NAMES, ImperfectPilot, PidPilot, make_pilot
from pyrelrl.flight.sim import Y_NEUTRAL, FlightSim


@pytest.mark.parametrize("mission_name", ["eight_goals", "four_goals"])
@pytest.mark.parametrize("turbulence", [0, 10])
def test_pid_pilot_passes_most_windows(
    mission_name: str, turbulence: int, request: pytest.FixtureRequest
) -> None:
    mission: Mission = request.getfixturevalue(mission_name)
    result = fly_mission(FlightSim(seed=3), mission, PidPilot(), turbulence, seed=3)
    assert not result.crashed and result.completed
    # Measured: 100% within 100 ft on both missions at every level; leave margin for platforms.
    assert result.within_200_rate >= 0.6
    assert result.within_100_rate >= 0.5
    assert len(result.trajectory) == result.steps + 1


def test_flight_is_reproducible(four_goals: Mission) -> None:
    runs = [
        fly_mission(FlightSim(), four_goals, make_pilot("novice", seed=5), 10, seed=5)
        for _ in range(2)
    ]
    assert runs[0].goals == runs[1].goals and runs[0].trajectory == runs[1].trajectory


def test_any_callable_controller_and_step_limit(four_goals: Mission) -> None:
    seen = []
    result = fly_mission(
        FlightSim(),
        four_goals,
        lambda f: (0.0, Y_NEUTRAL),
        max_steps=50,
        on_step=lambda step, r, f, stick: seen.append((step, stick)),
    )
    assert result.steps == 50 and not result.completed and result.within_200_rate == 0
    assert seen[0] == (0, (0.0, Y_NEUTRAL)) and seen[-1][0] == 49


def test_crashing_controller_is_reported(four_goals: Mission) -> None:
    result = fly_mission(FlightSim(), four_goals, lambda f: (0.0, 2.0), max_steps=2000)
    assert result.crashed and result.crash_reason and result.steps < 2000


def test_imperfect_pilot_delays_and_adds_noise() -> None:
    calls = iter([(0.1, 0.1), (0.2, 0.2), (0.3, 0.3)])
    lag = ImperfectPilot(lambda f: next(calls), "lag", delay_steps=2)
    assert [lag({}) for _ in range(3)] == [(0.0, Y_NEUTRAL), (0.0, Y_NEUTRAL), (0.1, 0.1)]
    noisy = ImperfectPilot(lambda f: (0.0, Y_NEUTRAL), "noisy", 0.02, 0.02, seed=1)
    a = [noisy({}) for _ in range(5)]
    noisy.reset()
    assert [noisy({}) for _ in range(5)] == a and len(set(a)) == 5


def test_make_pilot_names() -> None:
    for name in PILOT_NAMES:
        assert callable(make_pilot(name))
    with pytest.raises(ConfigError, match="unknown pilot"):
        make_pilot("ace")


@pytest.mark.slow
@pytest.mark.parametrize("pilot", PILOT_NAMES)
def test_pilot_quality_over_seeds(pilot: str, eight_goals: Mission, four_goals: Mission) -> None:
    rates = []
    for mission in (eight_goals, four_goals):
        for seed in range(3):
            r = fly_mission(FlightSim(), mission, make_pilot(pilot, seed), 10, seed)
            assert not r.crashed
            rates.append(r.within_200_rate)
    floor = 0.9 if pilot == "pid" else 0.4
    assert sum(rates) / len(rates) >= floor
