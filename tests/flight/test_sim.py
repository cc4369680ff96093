"""FlightSim: determinism, turbulence bounds, control directions and clean crashes."""

from __future__ import annotations

import math

import pytest

from pyrelrl.errors import ConfigError
from pyrelrl.flight.mission import Start
from pyrelrl.flight.sim import (
    MAX_GUST_HORIZONTAL_FPS,
    MAX_GUST_VERTICAL_FPS,
    Y_NEUTRAL,
    FlightSim,
    Reading,
    stick_to_surfaces,
    surfaces_to_stick,
)

START = Start(altitude_ft=5000, speed_kt=180, heading_deg=30)


def fly_wobbly(sim: FlightSim, seed: int, turbulence: int = 10, steps: int = 200) -> list[Reading]:
    sim.reset(START, turbulence, seed)
    return [
        sim.step(0.02 * math.sin(i / 10), Y_NEUTRAL + 0.02 * math.cos(i / 7)).reading
        for i in range(steps)
    ]


def test_same_seed_same_flight_even_on_a_reused_sim() -> None:
    a, b = FlightSim(seed=1), FlightSim(seed=99)
    first = fly_wobbly(a, 1)
    assert fly_wobbly(b, 1) == first
    assert fly_wobbly(a, 1) == first
    assert fly_wobbly(a, 2) != first


def test_start_condition_and_trim() -> None:
    sim = FlightSim()
    r = sim.reset(START)
    assert sim.trimmed and 0.0 < sim.trim_elevator < 0.1
    assert (r.north_ft, r.east_ft, r.alt_ft) == (0.0, 0.0, 5000.0)
    assert math.isclose(r.airspeed_kt, 180, abs_tol=0.5)
    assert math.isclose(r.yaw_deg, 30, abs_tol=1e-6)
    for _ in range(100):  # ten seconds hands off: trimmed level flight
        r = sim.step(0.0, Y_NEUTRAL).reading
    assert abs(r.alt_ft - 5000) < 30 and abs(r.roll_deg) < 3
    heading = math.radians(30)
    assert math.isclose(r.north_ft / r.east_ft, math.cos(heading) / math.sin(heading), rel_tol=0.05)
    assert math.isclose(r.t_s, 10.0, abs_tol=1e-6)


def test_pc7_starts_without_trim() -> None:
    sim = FlightSim("pc7")
    sim.reset(START)
    assert not sim.trimmed and sim.trim_elevator == pytest.approx(0.09)
    for _ in range(50):
        assert not sim.step(0.0, Y_NEUTRAL).crashed


@pytest.mark.parametrize("level", [0, 5, 10])
def test_turbulence_bounds(level: int) -> None:
    sim = FlightSim()
    sim.reset(START, level, seed=4)
    horiz, vert = [], []
    for _ in range(300):
        sim.step(0.0, Y_NEUTRAL)
        n, e, d = sim.gusts()
        horiz.append(math.hypot(n, e))
        vert.append(abs(d))
    h_max = MAX_GUST_HORIZONTAL_FPS * level / 10
    v_max = MAX_GUST_VERTICAL_FPS * level / 10
    assert max(horiz) <= h_max + 1e-9 and max(vert) <= v_max + 1e-9
    if level:  # redrawn each step and spread over the whole range
        assert max(horiz) > 0.9 * h_max and max(vert) > 0.9 * v_max
        assert len(set(vert)) > 250


def test_gusts_are_the_seeded_draws_of_the_turbulence_model() -> None:
    """Each step's gust is the seed's next random(), random(), uniform(-1, 1) (the
    turbulence model every shipped result was flown with), exactly."""
    import numpy as np

    sim = FlightSim()
    sim.reset(START, 7, seed=11)
    rng = np.random.default_rng(11)
    level = 7 / 10
    for _ in range(200):
        sim.step(0.0, Y_NEUTRAL)
        radius = MAX_GUST_HORIZONTAL_FPS * level * math.sqrt(rng.random())
        angle = 2 * math.pi * rng.random()
        down = MAX_GUST_VERTICAL_FPS * level * rng.uniform(-1, 1)
        assert sim.gusts() == (radius * math.cos(angle), radius * math.sin(angle), down)


def test_turbulence_level_checked() -> None:
    sim = FlightSim()
    for bad in (-1, 11, 2.5, True):
        with pytest.raises(ConfigError, match="turbulence"):
            sim.reset(START, bad)  # type: ignore[arg-type]


def test_stick_directions() -> None:
    sim = FlightSim()
    sim.reset(START)
    for _ in range(10):
        r = sim.step(0.15, Y_NEUTRAL).reading
    assert r.roll_deg > 20  # positive X rolls right
    sim.reset(START)
    for _ in range(10):
        r = sim.step(0.0, 0.45).reading
    assert r.pitch_deg < -3  # larger Y pushes the nose down
    sim.reset(START)
    for _ in range(10):
        r = sim.step(0.0, 0.05).reading
    assert r.pitch_deg > 3


def test_stick_mapping_documented_and_invertible() -> None:
    assert stick_to_surfaces(0.15, 0.25, 0.03) == pytest.approx((0.3, 0.03))
    assert stick_to_surfaces(0.0, 0.45, 0.03) == pytest.approx((0.0, 0.13))
    assert stick_to_surfaces(9.0, -9.0, 0.03) == (1.0, -1.0)
    assert surfaces_to_stick(*stick_to_surfaces(0.07, 0.18, 0.03), 0.03) == pytest.approx(
        (0.07, 0.18)
    )


def test_full_nose_down_dive_crashes_cleanly() -> None:
    sim = FlightSim(floor_ft=200)
    sim.reset(Start(altitude_ft=3000, speed_kt=180, heading_deg=0))
    result = None
    for _ in range(600):
        result = sim.step(0.0, 10.0)  # stick fully forward
        if result.crashed:
            break
    assert result is not None and result.crashed
    assert result.crash_reason
    again = sim.step(0.0, Y_NEUTRAL)  # a crashed sim stays crashed and does not raise
    assert again.crashed and again.reading == result.reading


def test_rolling_over_is_a_crash() -> None:
    sim = FlightSim()
    sim.reset(START)
    reasons = []
    for _ in range(100):
        out = sim.step(0.5, Y_NEUTRAL)
        if out.crashed:
            reasons.append(out.crash_reason)
            break
    assert reasons and "roll" in reasons[0]


def test_non_finite_stick_is_ignored() -> None:
    sim = FlightSim()
    sim.reset(START)
    out = sim.step(float("nan"), float("inf"))
    assert not out.crashed and all(math.isfinite(v) for v in out.reading.as_dict().values())


def test_bad_construction() -> None:
    with pytest.raises(ConfigError, match="unknown aircraft"):
        FlightSim("zeppelin")
    with pytest.raises(ConfigError, match="control_hz"):
        FlightSim(control_hz=7)
    with pytest.raises(RuntimeError):
        FlightSim().step(0.0, Y_NEUTRAL)
