"""Navigator: window crossing, the give-up rule, and the sign conventions of the features."""

from __future__ import annotations

import dataclasses

import pytest

from pyrelrl.flight.mission import Mission, Start, Waypoint
from pyrelrl.flight.navigation import (
    FEATURE_NAMES,
    Navigator,
    commanded_bank,
    feature_tuple,
    wrap_deg,
)
from pyrelrl.flight.sim import READING_FIELDS, Reading

MISSION = Mission(
    "line",
    100.0,
    Start(5000, 180, 0),
    (Waypoint(1000, 0, 5000), Waypoint(2000, 1000, 5100)),
)


def at(north: float, east: float, alt: float = 5000.0, **kw: float) -> Reading:
    values = dict.fromkeys(READING_FIELDS, 0.0)
    values.update(north_ft=north, east_ft=east, alt_ft=alt, v_north_fps=300.0, airspeed_kt=180)
    values.update(kw)
    return Reading(**values)


def test_crossing_interpolates_the_miss() -> None:
    nav = Navigator(MISSION)
    nav.reset(at(0, 0))
    assert nav.update(at(900, 40, 5030)) is None
    res = nav.update(at(1100, 60, 5050))  # pierces the plane north = 1000 at east 50, alt 5040
    assert res is not None and res.crossed and res.index == 0
    assert res.lateral_ft == pytest.approx(50) and res.vertical_ft == pytest.approx(40)
    assert res.within_window and res.within_100 and res.within_200
    assert nav.goal_index == 1 and not nav.done


def test_lateral_sign_and_bands() -> None:
    nav = Navigator(MISSION)
    nav.reset(at(0, 0))
    res = nav.update(at(1001, -150, 5000))
    assert res is not None and res.lateral_ft == pytest.approx(-150, rel=1e-2)  # left of leg
    assert not res.within_100 and res.within_200
    assert res.miss_ft == pytest.approx(150, rel=1e-3)


def test_distance_growth_gives_the_goal_up() -> None:
    nav = Navigator(MISSION, grow_steps=20, grace_steps=20)
    nav.reset(at(0, 0))
    results = [nav.update(at(0, 300 + 10 * i)) for i in range(60)]  # flying away east
    given_up = [r for r in results if r is not None]
    assert len(given_up) == 1
    g = given_up[0]
    assert not g.crossed and g.index == 0 and nav.goal_index == 1
    assert g.step == 20 + 20  # grace, then 20 growing steps
    # Closest approach was the start point: 1000 ft short, reported as the horizontal miss.
    assert g.vertical_ft == 0 and g.lateral_ft == pytest.approx(1000)


def test_mission_done_after_last_goal() -> None:
    nav = Navigator(MISSION)
    nav.reset(at(0, 0))
    nav.update(at(1010, 0))
    # Leg 2 runs north-east: its window plane is perpendicular to that direction.
    assert nav.update(at(1500, 500, 5100)) is None
    res = nav.update(at(2010, 1010, 5100))
    assert res is not None and res.crossed and res.lateral_ft == pytest.approx(0, abs=1e-6)
    assert nav.done and nav.update(at(3000, 3000)) is None
    assert len(nav.results) == 2


def test_feature_signs() -> None:
    nav = Navigator(MISSION)
    nav.reset(at(0, 0))
    f = nav.features(at(0, 100, 4900, yaw_deg=0.0, roll_deg=-10.0))
    assert f["orientation_deg"] < 0  # goal to the left
    assert f["elevation_deg"] > 0 and f["alt_error_ft"] == pytest.approx(100)
    assert f["distance_ft"] == pytest.approx((1000**2 + 100**2 + 100**2) ** 0.5)
    assert f["cross_track_ft"] == pytest.approx(100)  # right of the leg line
    assert f["commanded_bank_deg"] == commanded_bank(f["orientation_deg"])
    assert f["bank_error_deg"] == pytest.approx(-10 - f["commanded_bank_deg"])
    assert f["along_track_ft"] == pytest.approx(-1000)
    nose_up = nav.features(at(0, 0, 4900, pitch_deg=10.0))
    assert nose_up["elevation_pitch_deg"] < 0 < nose_up["elevation_deg"]


def test_roll_trend_is_change_per_step() -> None:
    nav = Navigator(MISSION)
    nav.reset(at(0, 0, roll_deg=2.0))
    assert nav.features(at(0, 0, roll_deg=2.0))["roll_trend_deg"] == 0
    r = at(30, 0, roll_deg=5.0)
    nav.update(r)
    assert nav.features(r)["roll_trend_deg"] == pytest.approx(3.0)


def test_feature_tuple_order() -> None:
    nav = Navigator(MISSION)
    r = at(0, 0)
    nav.reset(r)
    f = nav.features(r)
    assert list(f) == list(FEATURE_NAMES)
    assert feature_tuple(f) == tuple(f[n] for n in FEATURE_NAMES)
    assert all(isinstance(v, float) for v in feature_tuple(f))


def test_helpers() -> None:
    assert wrap_deg(190) == -170 and wrap_deg(-190) == 170 and wrap_deg(0) == 0
    assert commanded_bank(100) == 45 and commanded_bank(-100) == -45
    assert commanded_bank(5) == 10
    assert dataclasses.is_dataclass(MISSION)
