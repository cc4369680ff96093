"""Mission progress (which window is next, how close each was passed) and continuous features.

A goal is *passed* when the aircraft crosses the vertical plane through the waypoint that is
perpendicular to the leg (previous waypoint -> this one, seen from above). The miss is measured
where the path pierces that plane, linearly interpolated between two control steps: ``lateral``
(horizontal, positive = right of the waypoint looking along the leg) and ``vertical`` (positive =
above). A goal is also given up when the distance to it has grown for ``grow_steps`` consecutive
steps, counted only once ``grace_steps`` steps have passed since the previous goal (the chapter's
rule, 20 and 20: without the grace a turn of 80 degrees or more, during which the distance grows
while the aircraft rolls into the turn, would skip the goal). Its miss is then the closest
approach.

The features are plain floats; the Prolog rules discretise them. The chapter's set is
``distance_ft``, ``elevation_deg``, ``orientation_deg``, ``roll_deg`` and ``roll_trend_deg``; the
rest serve improved rule sets (e.g. the bank error against a heading-error bank law).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from pyrelrl.flight.mission import Mission
from pyrelrl.flight.sim import Reading

# Bank law shared by the PID pilot and the bank-error feature: bank = gain * heading error.
BANK_GAIN = 2.0
MAX_BANK_DEG = 45.0

FEATURE_NAMES: tuple[str, ...] = (
    "distance_ft",  # 3-D distance to the current goal
    "elevation_deg",  # line of sight to the goal above the flight path (positive = goal above)
    "elevation_pitch_deg",  # line of sight to the goal above the nose (pitch attitude)
    "orientation_deg",  # bearing to the goal minus heading, -180..180, negative = goal left
    "roll_deg",  # bank, negative = left wing down
    "roll_trend_deg",  # change of bank since the previous step (deg per step)
    "commanded_bank_deg",  # bank the heading-error law asks for
    "bank_error_deg",  # roll minus commanded bank (positive = banked too far right)
    "los_elevation_deg",  # line of sight to the goal above the horizon
    "flight_path_deg",  # climb angle of the velocity vector
    "pitch_deg",
    "roll_rate_dps",
    "pitch_rate_dps",
    "climb_fps",
    "airspeed_kt",
    "alt_error_ft",  # goal altitude minus altitude
    "cross_track_ft",  # offset from the leg line, positive = right of it
    "along_track_ft",  # distance past the window plane, negative = not reached yet
    "goal_index",
)


def wrap_deg(angle: float) -> float:
    """Angle folded into [-180, 180)."""
    return (angle + 180.0) % 360.0 - 180.0


def commanded_bank(orientation_deg: float) -> float:
    """Bank (deg) a proportional heading-error law commands, limited to +-MAX_BANK_DEG."""
    return max(-MAX_BANK_DEG, min(MAX_BANK_DEG, BANK_GAIN * orientation_deg))


@dataclass(frozen=True)
class GoalResult:
    """How one waypoint was passed (or given up)."""

    index: int
    step: int
    crossed: bool  # False = given up after the distance grew (closest approach reported)
    lateral_ft: float
    vertical_ft: float
    within_window: bool  # both |lateral| and |vertical| <= the mission's window_ft
    within_100: bool
    within_200: bool

    @property
    def miss_ft(self) -> float:
        """Straight-line distance from the waypoint where it was passed."""
        return math.hypot(self.lateral_ft, self.vertical_ft)


def _within(lateral: float, vertical: float, tol: float) -> bool:
    return abs(lateral) <= tol and abs(vertical) <= tol


class Navigator:
    """Tracks the current goal of a mission from successive readings."""

    def __init__(self, mission: Mission, grow_steps: int = 20, grace_steps: int = 20) -> None:
        self.mission = mission
        self.grow_steps = grow_steps
        self.grace_steps = grace_steps
        self.results: list[GoalResult] = []
        self.goal_index = 0
        self._origins = mission.leg_origins()
        self._prev: Reading | None = None
        self._prev_roll = 0.0
        self._last_roll = 0.0
        self._step = 0
        self._activate(0)

    @property
    def done(self) -> bool:
        """True once every waypoint has been passed or given up."""
        return self.goal_index >= len(self.mission.waypoints)

    def reset(self, reading: Reading) -> None:
        """Start the mission again from ``reading`` (normally right after FlightSim.reset)."""
        self.results = []
        self._step = 0
        self._activate(0)
        self._prev = reading
        self._prev_roll = reading.roll_deg
        self._last_roll = reading.roll_deg
        self._best = (self._distance(reading), *self._offsets(reading)[1:])
        self._last_dist = self._best[0]

    def _activate(self, index: int) -> None:
        self.goal_index = index
        self._grow = 0
        self._active_since = self._step
        self._best = (math.inf, 0.0, 0.0)
        self._last_dist = math.inf
        if index >= len(self.mission.waypoints):
            return
        w = self.mission.waypoints[index]
        on, oe, _ = self._origins[index]
        dn, de = w.north_ft - on, w.east_ft - oe
        length = math.hypot(dn, de)
        if length < 1e-6:  # a purely vertical leg: use the start heading as its direction
            h = math.radians(self.mission.start.heading_deg)
            dn, de, length = math.cos(h), math.sin(h), 1.0
        self._dir = (dn / length, de / length)

    def _offsets(self, r: Reading) -> tuple[float, float, float]:
        """(along, lateral, vertical) of the aircraft relative to the current waypoint."""
        w = self.mission.waypoints[self.goal_index]
        pn, pe = r.north_ft - w.north_ft, r.east_ft - w.east_ft
        dn, de = self._dir
        along = pn * dn + pe * de
        lateral = pe * dn - pn * de  # positive = right of the leg looking along it
        return along, lateral, r.alt_ft - w.altitude_ft

    def _distance(self, r: Reading) -> float:
        w = self.mission.waypoints[self.goal_index]
        return math.dist((r.north_ft, r.east_ft, r.alt_ft), (w.north_ft, w.east_ft, w.altitude_ft))

    def _result(self, crossed: bool, lateral: float, vertical: float) -> GoalResult:
        window = self.mission.window_ft
        return GoalResult(
            self.goal_index,
            self._step,
            crossed,
            lateral,
            vertical,
            _within(lateral, vertical, window),
            _within(lateral, vertical, 100.0),
            _within(lateral, vertical, 200.0),
        )

    def update(self, reading: Reading) -> GoalResult | None:
        """Advance by one control step; returns the goal passed on this step, if any."""
        self._step += 1
        self._prev_roll = self._last_roll
        self._last_roll = reading.roll_deg
        prev, self._prev = self._prev, reading
        if self.done or prev is None:
            return None
        along0, lat0, vert0 = self._offsets(prev)
        along1, lat1, vert1 = self._offsets(reading)
        result: GoalResult | None = None
        if along0 < 0.0 <= along1:
            f = -along0 / (along1 - along0)
            result = self._result(True, lat0 + f * (lat1 - lat0), vert0 + f * (vert1 - vert0))
        else:
            dist = self._distance(reading)
            if dist < self._best[0]:
                self._best = (dist, lat1, vert1)
            in_grace = self._step - self._active_since <= self.grace_steps
            self._grow = self._grow + 1 if dist > self._last_dist and not in_grace else 0
            self._last_dist = dist
            if self._grow >= self.grow_steps:
                # Closest approach split like a window miss: horizontal and vertical parts.
                _, lat_b, vert_b = self._best
                horiz = math.copysign(math.sqrt(max(0.0, self._best[0] ** 2 - vert_b**2)), lat_b)
                result = self._result(False, horiz, vert_b)
        if result is not None:
            self.results.append(result)
            self._activate(self.goal_index + 1)
            if not self.done:
                self._last_dist = self._distance(reading)
                self._best = (self._last_dist, *self._offsets(reading)[1:])
        return result

    def features(self, reading: Reading) -> dict[str, float]:
        """Continuous features for the current goal (the last goal once the mission is done)."""
        index = min(self.goal_index, len(self.mission.waypoints) - 1)
        w = self.mission.waypoints[index]
        dn, de = w.north_ft - reading.north_ft, w.east_ft - reading.east_ft
        dz = w.altitude_ft - reading.alt_ft
        horiz = math.hypot(dn, de)
        los = math.degrees(math.atan2(dz, horiz))
        ground = math.hypot(reading.v_north_fps, reading.v_east_fps)
        gamma = math.degrees(math.atan2(-reading.v_down_fps, max(ground, 1e-6)))
        orientation = wrap_deg(math.degrees(math.atan2(de, dn)) - reading.yaw_deg)
        bank_cmd = commanded_bank(orientation)
        if self.done:
            along, lateral = 0.0, 0.0
        else:
            along, lateral, _ = self._offsets(reading)
        return {
            "distance_ft": math.hypot(horiz, dz),
            "elevation_deg": wrap_deg(los - gamma),
            "elevation_pitch_deg": wrap_deg(los - reading.pitch_deg),
            "orientation_deg": orientation,
            "roll_deg": reading.roll_deg,
            "roll_trend_deg": reading.roll_deg - self._prev_roll,
            "commanded_bank_deg": bank_cmd,
            "bank_error_deg": reading.roll_deg - bank_cmd,
            "los_elevation_deg": los,
            "flight_path_deg": gamma,
            "pitch_deg": reading.pitch_deg,
            "roll_rate_dps": reading.roll_rate_dps,
            "pitch_rate_dps": reading.pitch_rate_dps,
            "climb_fps": reading.climb_fps,
            "airspeed_kt": reading.airspeed_kt,
            "alt_error_ft": dz,
            "cross_track_ft": lateral,
            "along_track_ft": along,
            "goal_index": float(index),
        }


def feature_tuple(features: dict[str, float]) -> tuple[float, ...]:
    """The features in :data:`FEATURE_NAMES` order."""
    return tuple(float(features[name]) for name in FEATURE_NAMES)
