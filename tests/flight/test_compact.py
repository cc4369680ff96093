"""The compact rule set (not the chapter's): features, state slots, shaping, discrete pilot."""

from __future__ import annotations

import math

import pytest

from pyrelrl import registry
from pyrelrl.engine import Term, t
from pyrelrl.flight import terms
from pyrelrl.flight.env import Rewards
from pyrelrl.flight.fly import fly_mission
from pyrelrl.flight.mission import Mission
from pyrelrl.flight.pilots import (
    DiscretePilot,
    arc_bank,
    discrete_bank_command,
    discrete_path_error,
    make_pilot,
)
from pyrelrl.flight.sections import kinds_of
from pyrelrl.flight.sim import FlightSim
from pyrelrl.learn import Domain
from pyrelrl.learn.config import load_config


@pytest.fixture
def domain(prolog) -> Domain:
    return Domain(terms.rules_path(), prolog=prolog)


def state(dist=5000.0, elev=0.0, orient=0.0, roll=0.0, trend=0.0, bank_err=0.0, etrend=0.0):
    return Term("flight", dist, elev, orient, roll, trend, bank_err, etrend)


def feats(**kw: float) -> dict[str, float]:
    f = {
        "distance_ft": 5000.0,
        "elevation_deg": 0.0,
        "orientation_deg": 0.0,
        "roll_deg": 0.0,
        "roll_trend_deg": 0.0,
        "bank_error_deg": 0.0,
        "los_elevation_deg": 0.0,
        "flight_path_deg": 0.0,
        "roll_rate_dps": 0.0,
        "airspeed_kt": 180.0,
        "goal_index": 0.0,
    }
    f.update(kw)
    return f


def test_compact_rstates(domain: Domain) -> None:
    assert terms.rule_set("compact") == ("al_c", "el_c")
    s = state(elev=0.7, roll=-36, trend=-1.5, bank_err=16, etrend=0.05)
    assert domain.rstate("al_c", s) == (t("bank_error", "far_right"), t("plane_rol_trend", "dec"))
    assert domain.rstate("el_c", s) == (
        t("bank_level", "steep"),
        t("elevation_trend", "std"),
        t("path_error", "up"),
    )
    assert domain.all_r_actions("al_c") == 75 and domain.all_r_actions("el_c") == 225


@pytest.mark.parametrize(
    ("value", "expected"),
    [
        (3.5, "far_up"),
        (3.0, "up"),
        (0.6, "up"),
        (0.5, "in_front"),
        (-0.5, "in_front"),
        (-0.6, "down"),
        (-3.0, "down"),
        (-3.1, "far_down"),
    ],
)
def test_path_error_bands(domain: Domain, value: float, expected: str) -> None:
    rs = dict((a.name, a.args[0]) for a in domain.rstate("el_c", state(elev=value)))
    assert rs["path_error"] == expected


@pytest.mark.parametrize(
    ("roll", "expected"), [(15.0, "level"), (-15.5, "banked"), (35.0, "banked"), (-35.5, "steep")]
)
def test_bank_level_bands(domain: Domain, roll: float, expected: str) -> None:
    rs = dict((a.name, a.args[0]) for a in domain.rstate("el_c", state(roll=roll)))
    assert rs["bank_level"] == expected


def test_compact_state_slots_and_shaping() -> None:
    f = feats(
        distance_ft=5000.0,
        elevation_deg=20.0,
        los_elevation_deg=20.0,
        flight_path_deg=2.0,
        orientation_deg=30.0,
        roll_deg=10.0,
        bank_error_deg=-35.0,
    )
    s = terms.StateBuilder(path=True)(f)
    assert s.args[1] == pytest.approx(10.0)  # line of sight clipped to 12 deg, minus 2
    assert s.args[5] == pytest.approx(10.0 - 40.0)  # commanded bank limited to 40 deg
    plain = terms.StateBuilder()(f)
    assert plain.args[1] == 20.0 and plain.args[5] == -35.0
    near = feats(distance_ft=500.0, orientation_deg=30.0, roll_deg=10.0)
    assert discrete_bank_command(near) == 0.0 and terms.compact_bank_error(near) == 10.0
    r = Rewards(shaping=2.0)
    assert r.shaped("el_c", f) == pytest.approx(-2.0)
    assert r.shaped("el_c", feats(los_elevation_deg=2.5)) == pytest.approx(-2 * math.sqrt(0.5))
    assert r.shaped("al_c", f) == pytest.approx(-2.0)
    assert r.shaped("el_x", f) == pytest.approx(-2.0) and Rewards().shaped("el_c", f) == 0


def test_discrete_bank_is_no_more_than_the_turn_needs() -> None:
    # 134 kt, 45 degrees off at 9,700 ft (the 4-goal mission after its climb): the arc through
    # the goal needs 13 degrees of bank; the heading-error law alone would ask for 45.
    far = feats(distance_ft=9700.0, orientation_deg=45.0, airspeed_kt=134.0)
    assert arc_bank(far) == pytest.approx(13.05, abs=0.05)
    assert discrete_bank_command(far) == pytest.approx(2 * arc_bank(far))
    assert discrete_bank_command({**far, "orientation_deg": -45.0}) < 0
    assert discrete_bank_command({**far, "airspeed_kt": 180.0}) == 40.0  # faster: wider arc
    # Close and far off: the 40-degree limit; a small error: the heading-error law (2 x 3 deg).
    assert discrete_bank_command(feats(distance_ft=2000.0, orientation_deg=-80.0)) == -40.0
    assert discrete_bank_command(feats(distance_ft=2000.0, orientation_deg=3.0)) == 6.0
    # A goal behind the wing line turns as hard as one 90 degrees off.
    behind = feats(distance_ft=3000.0, orientation_deg=170.0)
    assert arc_bank(behind) == arc_bank(feats(distance_ft=3000.0, orientation_deg=90.0))


def test_discrete_path_command_leads_the_line_of_sight() -> None:
    assert discrete_path_error(feats(los_elevation_deg=1.0, flight_path_deg=0.5)) == 1.5
    assert discrete_path_error(feats(los_elevation_deg=-9.0, flight_path_deg=1.0)) == -13.0


def test_discrete_pilot_uses_the_executed_stick_values(four_goals: Mission) -> None:
    sticks = set()

    def hook(step, reading, features, stick) -> None:
        sticks.add(stick)

    pilot = make_pilot("discrete")
    assert isinstance(pilot, DiscretePilot)
    result = fly_mission(FlightSim(), four_goals, pilot, 10, seed=1, on_step=hook)
    assert not result.crashed and result.completed
    assert {x for x, _ in sticks} <= set(terms.X_VALUES.values())
    assert {y for _, y in sticks} <= set(terms.Y_VALUES.values())
    # Measured: all four goals within 200 ft and two or three within 100 ft.
    assert result.within_200_rate >= 0.75 and result.within_100_rate >= 0.5


def test_compact_config_is_valid() -> None:
    spec = registry.get("flight")
    config = load_config(
        spec.folder() / "experiments" / "exp1_compact.toml", lambda n: registry.get(n).schema()
    )
    assert kinds_of(config) == ("al_c", "el_c")
    experts = config.section("demonstrations")
    assert experts.teacher == "discrete" and set(experts.pilots) == {"discrete"}
    assert config.training.episodes <= 1500
