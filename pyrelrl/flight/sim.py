"""JSBSim wrapper: an aircraft already in the air, flown by the chapter's stick (X, Y).

Controls. Only ailerons and elevator move; throttle stays at its trim value, flaps up, gear up.

- ``aileron-cmd-norm = clip(AILERON_GAIN * X, -1, 1)`` with ``AILERON_GAIN = 2``: the chapter's
  extreme X values (+-0.15) give aileron +-0.3, about 50 deg/s of roll at 180 kt on the T-6,
  its ``left``/``right`` values (+-0.05) about 17 deg/s; positive X rolls right.
- ``elevator-cmd-norm = clip(trim + ELEVATOR_GAIN * (Y - Y_NEUTRAL), -1, 1)`` with
  ``ELEVATOR_GAIN = 0.5`` and ``Y_NEUTRAL = 0.25`` (the middle of the chapter's ``nil`` band):
  larger Y pushes the nose down, like JSBSim's positive elevator. ``trim`` is the elevator that
  holds level flight at the start condition (``do_trim`` for the T-6; the PC-7 does not trim in
  JSBSim 1.3.3, so it uses the measured elevator 0.09 at full throttle).

Turbulence level L in 0..10: every control step the air mass gets a fresh random velocity offset
(``atmosphere/gust-{north,east,down}-fps``): vertical uniform in +-L ft/s, horizontal uniform in a
disc of radius L/2 ft/s, drawn from a numpy Generator seeded at :meth:`FlightSim.reset`.

A crash ends the flight: altitude below ``floor_ft`` (default 200 ft; the terrain is at 0 ft),
airspeed above the aircraft's overspeed or below its stall speed (T-6: 320 / 70 kt, PC-7:
300 / 65 kt), |roll| > 120 deg or |pitch| > 60 deg (beyond recovery for these pilots), a
non-finite state or a JSBSim exception. :meth:`FlightSim.step` reports it and never raises.
"""

from __future__ import annotations

import contextlib
import math
import os
import sys
from collections.abc import Iterator
from dataclasses import dataclass, fields

import numpy as np

from pyrelrl.errors import ConfigError
from pyrelrl.extras import lazy
from pyrelrl.flight.mission import Start


def _quiet(module: object) -> None:
    # The package __init__ has set JSBSIM_DEBUG=0 before the import; debug_lvl covers the rest.
    module.FGJSBBase().debug_lvl = 0  # type: ignore[attr-defined]


# jsbsim is the flight extra: imported when the first aircraft is built (pyrelrl.extras).
jsbsim = lazy("jsbsim", "the flight domain", _quiet)

AILERON_GAIN = 2.0
ELEVATOR_GAIN = 0.5
Y_NEUTRAL = 0.25
MAX_GUST_VERTICAL_FPS = 10.0
MAX_GUST_HORIZONTAL_FPS = 5.0
MAX_TURBULENCE = 10

# WGS84, to turn latitude/longitude offsets into a flat north/east frame in feet.
_A_FT = 6378137.0 / 0.3048
_E2 = 6.69437999014e-3


@dataclass(frozen=True)
class AircraftSetup:
    """How an aircraft starts: trim it, or use the documented fallback controls."""

    throttle: float
    fallback_elevator: float
    try_trim: bool
    stall_kt: float
    overspeed_kt: float


AIRCRAFT: dict[str, AircraftSetup] = {
    # T-6: do_trim(1) gives throttle ~0.57 and elevator ~+0.034 at 180 kt / 5,000 ft.
    "t6texan2": AircraftSetup(0.57, 0.034, True, 70.0, 320.0),
    # PC-7: do_trim raises TrimFailureError; elevator 0.09 at full throttle holds ~level.
    "pc7": AircraftSetup(1.0, 0.09, False, 65.0, 300.0),
}


@dataclass(frozen=True)
class Reading:
    """Raw state after a control step, in the mission frame (origin = start point)."""

    t_s: float
    north_ft: float
    east_ft: float
    alt_ft: float
    roll_deg: float
    pitch_deg: float
    yaw_deg: float
    roll_rate_dps: float
    pitch_rate_dps: float
    yaw_rate_dps: float
    airspeed_kt: float
    v_north_fps: float
    v_east_fps: float
    v_down_fps: float
    climb_fps: float
    alpha_deg: float
    aileron: float
    elevator: float

    def as_dict(self) -> dict[str, float]:
        """Field name -> value, in declaration order."""
        # vars() holds exactly the fields, in order; asdict() would deep-copy every float.
        return dict(vars(self))


READING_FIELDS: tuple[str, ...] = tuple(f.name for f in fields(Reading))


@dataclass(frozen=True)
class StepResult:
    """Outcome of one control step; ``crash_reason`` is empty unless ``crashed``."""

    reading: Reading
    crashed: bool
    crash_reason: str = ""


@contextlib.contextmanager
def _quiet_stdout() -> Iterator[None]:
    """Hide JSBSim's C++ chatter (e.g. the trim report), which ignores debug_lvl."""
    sys.stdout.flush()
    try:
        fd = sys.stdout.fileno()
    except (AttributeError, OSError, ValueError):
        fd = 1
    saved = os.dup(fd)
    try:
        with open(os.devnull, "w") as null:
            os.dup2(null.fileno(), fd)
            try:
                yield
            finally:
                os.dup2(saved, fd)
    finally:
        os.close(saved)


def stick_to_surfaces(
    x: float,
    y: float,
    trim: float,
    aileron_gain: float = AILERON_GAIN,
    elevator_gain: float = ELEVATOR_GAIN,
) -> tuple[float, float]:
    """(aileron, elevator) commands in [-1, 1] for stick (X, Y); see the module docstring."""
    aileron = min(1.0, max(-1.0, aileron_gain * x))
    elevator = min(1.0, max(-1.0, trim + elevator_gain * (y - Y_NEUTRAL)))
    return aileron, elevator


def surfaces_to_stick(aileron: float, elevator: float, trim: float) -> tuple[float, float]:
    """Inverse of :func:`stick_to_surfaces` inside the unclipped range."""
    return aileron / AILERON_GAIN, Y_NEUTRAL + (elevator - trim) / ELEVATOR_GAIN


class FlightSim:
    """One JSBSim aircraft flown at ``control_hz`` decisions per second."""

    def __init__(
        self,
        aircraft: str = "t6texan2",
        control_hz: int = 10,
        seed: int = 0,
        sim_hz: int = 120,
        floor_ft: float = 200.0,
        aileron_gain: float = AILERON_GAIN,
        elevator_gain: float = ELEVATOR_GAIN,
    ) -> None:
        if aircraft not in AIRCRAFT:
            raise ConfigError(f"unknown aircraft '{aircraft}' (known: {', '.join(AIRCRAFT)})")
        if control_hz <= 0 or sim_hz % control_hz:
            raise ConfigError(f"control_hz {control_hz} must be a positive divisor of {sim_hz}")
        self.aircraft = aircraft
        self.control_hz = control_hz
        self.sim_hz = sim_hz
        self.floor_ft = floor_ft
        self.aileron_gain = aileron_gain
        self.elevator_gain = elevator_gain
        self.seed = seed
        self.setup = AIRCRAFT[aircraft]
        self._substeps = sim_hz // control_hz
        self._fdm = self._new_fdm()
        self._rng = np.random.default_rng(seed)
        self.turbulence = 0
        self.trim_elevator = self.setup.fallback_elevator
        self.trimmed = False
        self.crashed = False
        self.crash_reason = ""
        self._m_ft = self._n_ft = 1.0
        self._reading: Reading | None = None
        self._t0 = 0.0

    # -- set-up ---------------------------------------------------------------------------------

    def reset(self, start: Start, turbulence: int = 0, seed: int | None = None) -> Reading:
        """Put the aircraft at ``start`` (wings level, trimmed) and reseed the gusts."""
        if isinstance(turbulence, bool) or not isinstance(turbulence, int):
            raise ConfigError(f"turbulence must be an integer 0..10, not {turbulence!r}")
        if not 0 <= turbulence <= MAX_TURBULENCE:
            raise ConfigError(f"turbulence must be in 0..{MAX_TURBULENCE}, not {turbulence}")
        if seed is not None:
            self.seed = seed
        self._rng = np.random.default_rng(self.seed)
        self.turbulence = turbulence
        self.crashed = False
        self.crash_reason = ""
        # A fresh FGFDMExec (about 3 ms): reusing one through run_ic() leaves actuator and engine
        # state behind, so two flights with the same seed would differ in the last digits.
        self._fdm = fdm = self._new_fdm()
        lat0 = 0.0
        s2 = math.sin(math.radians(lat0)) ** 2
        self._m_ft = _A_FT * (1 - _E2) / (1 - _E2 * s2) ** 1.5
        self._n_ft = _A_FT / math.sqrt(1 - _E2 * s2)
        self._lat0, self._lon0 = lat0, 0.0
        for prop in ("north", "east", "down"):
            fdm[f"atmosphere/gust-{prop}-fps"] = 0.0
        ic = {
            "ic/lat-geod-deg": lat0,
            "ic/long-gc-deg": 0.0,
            "ic/terrain-elevation-ft": 0.0,
            "ic/h-sl-ft": start.altitude_ft,
            "ic/psi-true-deg": start.heading_deg,
            "ic/theta-deg": 0.0,
            "ic/phi-deg": 0.0,
            "ic/p-rad_sec": 0.0,
            "ic/q-rad_sec": 0.0,
            "ic/r-rad_sec": 0.0,
            # Last: setting other ic/ values recomputes the airspeed.
            "ic/vc-kts": start.speed_kt,
        }
        for key, value in ic.items():
            fdm[key] = value
        self._set_engine_and_config(self.setup.throttle)
        fdm["fcs/aileron-cmd-norm"] = 0.0
        fdm["fcs/elevator-cmd-norm"] = 0.0
        fdm["fcs/pitch-trim-cmd-norm"] = 0.0
        fdm["fcs/roll-trim-cmd-norm"] = 0.0
        fdm["fcs/rudder-cmd-norm"] = 0.0
        fdm.run_ic()
        self._set_engine_and_config(self.setup.throttle)
        self.trim_elevator, self.trimmed = self._trim()
        # The trim lives in the stick mapping, so the trim tab goes back to zero.
        fdm["fcs/pitch-trim-cmd-norm"] = 0.0
        fdm["fcs/elevator-cmd-norm"] = self.trim_elevator
        fdm["fcs/aileron-cmd-norm"] = 0.0
        self._t0 = fdm.get_sim_time()
        self._reading = self._read()
        return self._reading

    def _new_fdm(self) -> jsbsim.FGFDMExec:
        fdm = jsbsim.FGFDMExec(jsbsim.get_default_root_dir())
        fdm.set_debug_level(0)
        if not fdm.load_model(self.aircraft):
            raise ConfigError(f"JSBSim could not load aircraft '{self.aircraft}'")
        fdm.set_dt(1.0 / self.sim_hz)
        # Property nodes written at every control step: a node's setter costs a seventh of
        # fdm[name] = value, which looks the name up each time.
        pm = fdm.get_property_manager()
        self._aileron, self._elevator, *self._gust = (
            pm.get_node(name)
            for name in (
                "fcs/aileron-cmd-norm",
                "fcs/elevator-cmd-norm",
                "atmosphere/gust-north-fps",
                "atmosphere/gust-east-fps",
                "atmosphere/gust-down-fps",
            )
        )
        return fdm

    def _set_engine_and_config(self, throttle: float) -> None:
        fdm = self._fdm
        fdm["propulsion/set-running"] = -1
        fdm["fcs/throttle-cmd-norm"] = throttle
        fdm["fcs/mixture-cmd-norm"] = 1.0
        fdm["fcs/advance-cmd-norm"] = 1.0
        fdm["gear/gear-cmd-norm"] = 0.0
        fdm["gear/gear-pos-norm"] = 0.0  # otherwise the gear starts down
        fdm["fcs/flap-cmd-norm"] = 0.0

    def _trim(self) -> tuple[float, bool]:
        fdm = self._fdm
        if self.setup.try_trim:
            try:
                with _quiet_stdout():
                    fdm.do_trim(1)
                elevator = fdm["fcs/elevator-cmd-norm"] + fdm["fcs/pitch-trim-cmd-norm"]
                return float(elevator), True
            except jsbsim.TrimFailureError:
                # A failed trim leaves the state wherever its iterations stopped.
                fdm["fcs/pitch-trim-cmd-norm"] = 0.0
                fdm.run_ic()
                self._set_engine_and_config(self.setup.throttle)
        return self.setup.fallback_elevator, False

    # -- flying ---------------------------------------------------------------------------------

    @property
    def reading(self) -> Reading:
        """The latest reading (after :meth:`reset` or :meth:`step`)."""
        if self._reading is None:
            raise RuntimeError("FlightSim.reset() must be called before reading the state")
        return self._reading

    @property
    def dt(self) -> float:
        """Seconds per control step."""
        return 1.0 / self.control_hz

    def step(self, stick_x: float, stick_y: float) -> StepResult:
        """Hold the stick for one control period; never raises on a crash."""
        if self._reading is None:
            raise RuntimeError("FlightSim.reset() must be called before step()")
        if self.crashed:
            return StepResult(self._reading, True, self.crash_reason)
        fdm = self._fdm
        x = float(stick_x) if math.isfinite(stick_x) else 0.0
        y = float(stick_y) if math.isfinite(stick_y) else Y_NEUTRAL
        aileron, elevator = stick_to_surfaces(
            x, y, self.trim_elevator, self.aileron_gain, self.elevator_gain
        )
        self._aileron.set_double_value(aileron)
        self._elevator.set_double_value(elevator)
        self._draw_gusts()
        reason = ""
        try:
            for _ in range(self._substeps):
                if not fdm.run():
                    reason = "simulation stopped"
                    break
        except (
            RuntimeError,
            ArithmeticError,
            ValueError,
        ) as exc:  # jsbsim.BaseError is a RuntimeError
            reason = f"simulation error: {type(exc).__name__}"
        self._reading = self._read()
        if not reason:
            reason = self._crash_check(self._reading)
        if reason:
            self.crashed = True
            self.crash_reason = reason
        return StepResult(self._reading, self.crashed, reason)

    def _draw_gusts(self) -> None:
        level = self.turbulence / MAX_TURBULENCE
        if level == 0:
            return
        # One draw of three doubles: the same numbers as random(), random(), uniform(-1, 1)
        # (numpy's uniform is low + (high - low) * the next double), at a third of the cost.
        u_radius, u_angle, u_down = self._rng.random(3).tolist()
        radius = MAX_GUST_HORIZONTAL_FPS * level * math.sqrt(u_radius)
        angle = 2 * math.pi * u_angle
        north, east, down = self._gust
        north.set_double_value(radius * math.cos(angle))
        east.set_double_value(radius * math.sin(angle))
        down.set_double_value(MAX_GUST_VERTICAL_FPS * level * (-1.0 + 2.0 * u_down))

    def gusts(self) -> tuple[float, float, float]:
        """Current air-mass offset (north, east, down) in ft/s."""
        f = self._fdm
        return (
            f["atmosphere/gust-north-fps"],
            f["atmosphere/gust-east-fps"],
            f["atmosphere/gust-down-fps"],
        )

    def _crash_check(self, r: Reading) -> str:
        if not all(map(math.isfinite, vars(r).values())):
            return "non-finite state"
        if r.alt_ft < self.floor_ft:
            return f"altitude {r.alt_ft:.0f} ft below floor {self.floor_ft:.0f} ft"
        if r.airspeed_kt > self.setup.overspeed_kt:
            return f"overspeed {r.airspeed_kt:.0f} kt"
        if r.airspeed_kt < self.setup.stall_kt:
            return f"stall {r.airspeed_kt:.0f} kt"
        if abs(r.roll_deg) > 120:
            return f"roll {r.roll_deg:.0f} deg beyond recovery"
        if abs(r.pitch_deg) > 60:
            return f"pitch {r.pitch_deg:.0f} deg beyond recovery"
        return ""

    def _read(self) -> Reading:
        f = self._fdm
        north = math.radians(f["position/lat-geod-deg"] - self._lat0) * self._m_ft
        east = math.radians(f["position/long-gc-deg"] - self._lon0) * self._n_ft
        return Reading(
            t_s=f.get_sim_time() - self._t0,
            north_ft=north,
            east_ft=east,
            alt_ft=f["position/h-sl-ft"],
            roll_deg=f["attitude/phi-deg"],
            pitch_deg=f["attitude/theta-deg"],
            yaw_deg=f["attitude/psi-deg"],
            roll_rate_dps=math.degrees(f["velocities/p-rad_sec"]),
            pitch_rate_dps=math.degrees(f["velocities/q-rad_sec"]),
            yaw_rate_dps=math.degrees(f["velocities/r-rad_sec"]),
            airspeed_kt=f["velocities/vc-kts"],
            v_north_fps=f["velocities/v-north-fps"],
            v_east_fps=f["velocities/v-east-fps"],
            v_down_fps=f["velocities/v-down-fps"],
            climb_fps=f["velocities/h-dot-fps"],
            alpha_deg=f["aero/alpha-deg"],
            aileron=f["fcs/aileron-cmd-norm"],
            elevator=f["fcs/elevator-cmd-norm"],
        )
