"""Scripted expert pilots: features -> stick (X, Y) in the chapter's stick units.

The base pilot is a PID autopilot: the heading error gives a bank command (the law in
:func:`pyrelrl.flight.navigation.commanded_bank`), a PD loop on bank gives the aileron; the angle
between the flight path and the line of sight to the goal drives a PI loop on the elevator, with
pitch-rate damping and extra back pressure in turns (a banked wing lifts less vertically). Worse
pilots wrap it: stick noise, reaction delay, lower gains. Every pilot is a callable with
``reset()``, so any features -> stick function (e.g. a learned relational policy) can replace it.
"""

from __future__ import annotations

import math
from collections import deque
from collections.abc import Callable, Mapping
from dataclasses import dataclass

import numpy as np

from pyrelrl.errors import ConfigError
from pyrelrl.flight.navigation import commanded_bank
from pyrelrl.flight.sim import AILERON_GAIN, ELEVATOR_GAIN, Y_NEUTRAL

Stick = tuple[float, float]
Controller = Callable[[Mapping[str, float]], Stick]

STICK_X_LIMIT = 1.0 / AILERON_GAIN  # beyond this the aileron saturates anyway


@dataclass
class PidGains:
    """Gains of :class:`PidPilot` (surface units per degree / degree-second)."""

    roll_p: float = 0.025
    roll_d: float = 0.006
    path_p: float = 0.03
    path_i: float = 0.01
    pitch_d: float = 0.01
    turn_comp: float = 0.15
    max_path_deg: float = 12.0
    max_bank_deg: float = 45.0


class PidPilot:
    """Well-tuned autopilot flying straight at each goal."""

    name = "pid"

    def __init__(self, gains: PidGains | None = None, control_hz: int = 10) -> None:
        self.gains = gains or PidGains()
        self.dt = 1.0 / control_hz
        self.reset()

    def reset(self) -> None:
        """Forget the integrator (start of a flight)."""
        self._integral = 0.0

    def __call__(self, f: Mapping[str, float]) -> Stick:
        g = self.gains
        bank_cmd = max(-g.max_bank_deg, min(g.max_bank_deg, commanded_bank(f["orientation_deg"])))
        aileron = g.roll_p * (bank_cmd - f["roll_deg"]) - g.roll_d * f["roll_rate_dps"]

        # Aim the velocity vector at the goal; the integral absorbs trim changes as speed bleeds.
        los = max(-g.max_path_deg, min(g.max_path_deg, f["los_elevation_deg"]))
        error = los - f["flight_path_deg"]
        self._integral = max(-40.0, min(40.0, self._integral + error * self.dt))
        roll = math.radians(max(-70.0, min(70.0, f["roll_deg"])))
        nose_up = (
            g.path_p * error
            + g.path_i * self._integral
            - g.pitch_d * f["pitch_rate_dps"]
            + g.turn_comp * (1.0 / math.cos(roll) - 1.0)
        )
        x = aileron / AILERON_GAIN
        y = Y_NEUTRAL - nose_up / ELEVATOR_GAIN  # positive elevator (larger Y) = nose down
        return clip_stick(x, y)


def clip_stick(x: float, y: float) -> Stick:
    """Stick limited to the range in which the surfaces respond."""
    y_span = 2.0 / ELEVATOR_GAIN
    x = max(-STICK_X_LIMIT, min(STICK_X_LIMIT, x))
    y = max(Y_NEUTRAL - y_span, min(Y_NEUTRAL + y_span, y))
    return x, y


class ImperfectPilot:
    """A base pilot seen through stick noise (Gaussian) and a reaction delay (whole steps)."""

    def __init__(
        self,
        base: Controller,
        name: str,
        noise_x: float = 0.0,
        noise_y: float = 0.0,
        delay_steps: int = 0,
        seed: int = 0,
    ) -> None:
        if delay_steps < 0 or noise_x < 0 or noise_y < 0:
            raise ConfigError("noise and delay of a pilot must not be negative")
        self.base = base
        self.name = name
        self.noise = (noise_x, noise_y)
        self.delay_steps = delay_steps
        self.seed = seed
        self.reset()

    def reset(self, seed: int | None = None) -> None:
        """Restart the delay line and the noise stream."""
        if seed is not None:
            self.seed = seed
        self._rng = np.random.default_rng(self.seed)
        self._queue: deque[Stick] = deque()
        reset = getattr(self.base, "reset", None)
        if callable(reset):
            reset()

    def __call__(self, f: Mapping[str, float]) -> Stick:
        self._queue.append(self.base(f))
        # Until the first decision comes through the delay line the stick stays centred.
        x, y = self._queue.popleft() if len(self._queue) > self.delay_steps else (0.0, Y_NEUTRAL)
        nx, ny = self.noise
        if nx:
            x += float(self._rng.normal(0.0, nx))
        if ny:
            y += float(self._rng.normal(0.0, ny))
        return clip_stick(x, y)


# The chapter's five executed stick values per axis (mirrors rules.pl / relational.py).
_X_STEPS = (-0.15, -0.05, -0.01, 0.05, 0.15)
_Y_STEPS = (0.45, 0.35, 0.25, 0.15, 0.05)  # fardown .. farup
DISCRETE_LEVEL_NEAR_FT = 600.0
DISCRETE_PATH_CLIP_DEG = 12.0
DISCRETE_PATH_GAIN = 2.0  # commanded path = this x the line of sight: converges before the goal
DISCRETE_MAX_BANK_DEG = 40.0  # the farup stick value cannot hold the path at 45 deg of bank
DISCRETE_ARC_FACTOR = 2.0  # bank for an arc of half the radius that would just reach the goal
_G_FTPS2 = 32.174
_FT_PER_S_PER_KT = 1.68781


def arc_bank(f: Mapping[str, float]) -> float:
    """Bank (deg, unsigned) of a level turn along the circular arc from the aircraft, tangent to
    its heading, through the goal (radius = distance / (2 sin |heading error|)); a goal behind
    the wing line counts as 90 degrees off."""
    off = math.radians(min(abs(f["orientation_deg"]), 90.0))
    v = f["airspeed_kt"] * _FT_PER_S_PER_KT
    return math.degrees(math.atan(v * v * 2.0 * math.sin(off) / (_G_FTPS2 * f["distance_ft"])))


def discrete_bank_command(f: Mapping[str, float]) -> float:
    """Commanded bank of the discrete pilot and the compact rule set: the least of the
    heading-error law, DISCRETE_ARC_FACTOR x :func:`arc_bank` and DISCRETE_MAX_BANK_DEG, 0 within
    DISCRETE_LEVEL_NEAR_FT of the goal.

    The arc term is why: every degree of bank beyond what the turn needs costs height that the
    five executed elevator values cannot win back at the speed left after a climb (with the
    heading-error law alone the 4-goal mission's 45-degree turn at 9,700 ft flew at 38 degrees
    of bank and arrived 100-190 ft low).
    """
    if f["distance_ft"] < DISCRETE_LEVEL_NEAR_FT:
        return 0.0
    heading_law = commanded_bank(f["orientation_deg"])
    bank = min(abs(heading_law), DISCRETE_ARC_FACTOR * arc_bank(f), DISCRETE_MAX_BANK_DEG)
    return math.copysign(bank, heading_law)


def discrete_path_error(f: Mapping[str, float]) -> float:
    """Commanded flight path (DISCRETE_PATH_GAIN x the line of sight to the goal, within
    +-DISCRETE_PATH_CLIP_DEG) minus the flight path (deg, positive = climb more). With gain 1
    (pure pursuit) the height error only vanishes at the goal, so the 0.5-degree dead band of
    the elevator bands left the aircraft up to 85 ft low at the window."""
    clip = DISCRETE_PATH_CLIP_DEG
    return max(-clip, min(clip, DISCRETE_PATH_GAIN * f["los_elevation_deg"])) - f["flight_path_deg"]


def _band(v: float, inner: float, outer: float) -> int:
    """-2..2: the five symmetric bands (edges belong to the inner band)."""
    if v > outer:
        return 2
    if v > inner:
        return 1
    if v >= -inner:
        return 0
    return -1 if v >= -outer else -2


class DiscretePilot:
    """A scripted expert that flies with the chapter's five stick values per axis only.

    Not the chapter's (an extension for the compact rule set): ailerons are the PID roll loop
    quantised to the nearest stick band, with the commanded bank of
    :func:`discrete_bank_command` (no more bank than the turn to the goal needs, at most 40 deg,
    0 within 600 ft of the goal: wings level through the window); the elevator is a bang-bang
    PD law on the flight-path error of :func:`discrete_path_error` (twice the line of sight,
    clipped to +-12 deg): one stick step
    up per band of error (0.5 / 3 deg), one per band of its trend (0.1 deg per step) and one
    each for a bank beyond 15 and beyond 35 deg. Holding the path then means alternating two
    neighbouring stick values, which a discrete relational policy can copy (the smooth PID's
    stick lies between two executed values, so its votes are split).
    """

    name = "discrete"

    def __init__(self, control_hz: int = 10) -> None:
        self._roll = PidPilot(control_hz=control_hz)
        self.reset()

    def reset(self) -> None:
        self._prev: float | None = None
        self._goal = -1.0

    def __call__(self, f: Mapping[str, float]) -> Stick:
        g = self._roll.gains
        aileron = (
            g.roll_p * (discrete_bank_command(f) - f["roll_deg"]) - g.roll_d * f["roll_rate_dps"]
        )
        x = _X_STEPS[_band(aileron / AILERON_GAIN, 0.03, 0.1) + 2]
        err = discrete_path_error(f)
        same = self._prev is not None and f["goal_index"] == self._goal
        trend = err - self._prev if same and self._prev is not None else 0.0
        self._prev, self._goal = err, f["goal_index"]
        bank = abs(f["roll_deg"])
        up = (
            _band(err, 0.5, 3.0)
            + (1 if trend > 0.1 else -1 if trend < -0.1 else 0)
            + (bank > 15.0)
            + (bank > 35.0)
        )
        y = _Y_STEPS[max(-2, min(2, up)) + 2]
        return x, y


PILOT_NAMES = ("pid", "pid-noisy", "pid-laggy", "novice", "discrete")


def make_pilot(name: str, seed: int = 0, control_hz: int = 10) -> Controller:
    """A scripted pilot by name: ``pid`` (best), ``pid-noisy``, ``pid-laggy``, ``novice``;
    ``discrete`` flies with the five executed stick values only (see :class:`DiscretePilot`)."""
    if name == "pid":
        return PidPilot(control_hz=control_hz)
    if name == "discrete":
        return DiscretePilot(control_hz)
    steps = max(1, round(0.3 * control_hz))  # a 0.3 s reaction time
    if name == "pid-noisy":
        return ImperfectPilot(PidPilot(control_hz=control_hz), name, 0.02, 0.03, 0, seed)
    if name == "pid-laggy":
        return ImperfectPilot(PidPilot(control_hz=control_hz), name, 0.0, 0.0, steps, seed)
    if name == "novice":
        soft = PidGains(roll_p=0.015, roll_d=0.003, path_p=0.02, path_i=0.005, turn_comp=0.08)
        return ImperfectPilot(PidPilot(soft, control_hz), name, 0.03, 0.04, steps, seed)
    raise ConfigError(f"unknown pilot '{name}' (known: {', '.join(PILOT_NAMES)})")
