"""[environment] control_hz / aileron_gain / elevator_gain: validated, reach the simulator,
and stay out of a configuration (and its digest) at their defaults."""

from __future__ import annotations

import pytest

from pyrelrl.envs.configs import domain_config
from pyrelrl.errors import ConfigError
from pyrelrl.flight.sections import environment
from pyrelrl.flight.sim import ELEVATOR_GAIN, FlightSim, stick_to_surfaces


def test_defaults_leave_the_configuration_and_digest_as_they_were() -> None:
    config = domain_config("flight")
    assert "control_hz" not in config.to_toml() and "elevator_gain" not in config.to_toml()
    changed = domain_config("flight", {"environment.elevator_gain": 0.25})
    assert "elevator_gain = 0.25" in changed.to_toml()
    assert changed.digest() != config.digest()


def test_settings_reach_the_simulator() -> None:
    env = environment(
        domain_config("flight", {"environment.control_hz": 20, "environment.aileron_gain": 1.0})
    )
    sim = env.sim()
    assert isinstance(sim, FlightSim)
    assert (sim.control_hz, sim.aileron_gain, sim.elevator_gain) == (20, 1.0, ELEVATOR_GAIN)
    assert stick_to_surfaces(0.1, 0.35, 0.0, 1.0, 0.25) == pytest.approx((0.1, 0.025))


@pytest.mark.parametrize(
    ("key", "value", "message"),
    [
        ("environment.control_hz", 7, "must be one of 1, 2, 3"),
        ("environment.elevator_gain", 0.0, "elevator_gain"),
    ],
)
def test_bad_settings_name_the_key(key: str, value: object, message: str) -> None:
    with pytest.raises(ConfigError, match=message):
        domain_config("flight", {key: value})
