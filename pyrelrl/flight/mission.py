"""Waypoint missions: the public TOML format, strictly validated.

Format (all distances in feet, angles in degrees)::

    name = "eight-goals"
    window_ft = 100          # half-size of the square window around each waypoint
    [start]
    altitude_ft = 5000       # above sea level (the terrain is at 0 ft)
    speed_kt = 180           # calibrated airspeed
    heading_deg = 0          # 0 = north, clockwise
    [[waypoint]]
    north_ft = 8000          # relative to the start point
    east_ft = 0
    altitude_ft = 5200       # above sea level, like the start altitude

Every table accepts exactly these keys; anything else is a :class:`ConfigError` naming the file
and the key, so that a typo never silently changes a mission.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from pyrelrl.config import read_toml
from pyrelrl.errors import ConfigError
from pyrelrl.paths import domain_dir

# Through pyrelrl.paths, so that it works in a checkout and from an installed wheel.
MISSIONS_DIR = domain_dir("flight") / "missions"


@dataclass(frozen=True)
class Start:
    """Where and how the flight begins: in the air, wings level, at the origin of the frame."""

    altitude_ft: float
    speed_kt: float
    heading_deg: float


@dataclass(frozen=True)
class Waypoint:
    """Centre of a window; north/east relative to the start point, altitude above sea level."""

    north_ft: float
    east_ft: float
    altitude_ft: float


@dataclass(frozen=True)
class Mission:
    """A named sequence of waypoints flown in order from a start condition."""

    name: str
    window_ft: float
    start: Start
    waypoints: tuple[Waypoint, ...]
    path: Path | None = None

    def leg_origins(self) -> list[tuple[float, float, float]]:
        """Point each leg starts from: the start point, then each previous waypoint."""
        origins = [(0.0, 0.0, self.start.altitude_ft)]
        origins += [(w.north_ft, w.east_ft, w.altitude_ft) for w in self.waypoints[:-1]]
        return origins

    def length_ft(self) -> float:
        """Sum of the straight leg lengths (3-D)."""
        total = 0.0
        for (n0, e0, a0), w in zip(self.leg_origins(), self.waypoints, strict=True):
            total += math.dist((n0, e0, a0), (w.north_ft, w.east_ft, w.altitude_ft))
        return total


_TOP_KEYS = {"name", "window_ft", "start", "waypoint"}
_START_KEYS = ("altitude_ft", "speed_kt", "heading_deg")
_WAYPOINT_KEYS = ("north_ft", "east_ft", "altitude_ft")


def _number(table: Mapping[str, Any], key: str, where: str, path: str) -> float:
    if key not in table:
        raise ConfigError(f"missing key '{where}{key}'", path)
    value = table[key]
    # bool is an int subclass in Python; `true` is never a sensible distance.
    if isinstance(value, bool) or not isinstance(value, int | float):
        raise ConfigError(f"key '{where}{key}' must be a number, not {type(value).__name__}", path)
    if not math.isfinite(value):
        raise ConfigError(f"key '{where}{key}' must be finite, not {value}", path)
    return float(value)


def _table(value: Any, where: str, path: str) -> Mapping[str, Any]:
    if not isinstance(value, dict):
        raise ConfigError(f"key '{where}' must be a table, not {type(value).__name__}", path)
    return value


def _no_unknown(
    table: Mapping[str, Any], allowed: set[str] | tuple[str, ...], where: str, path: str
) -> None:
    for key in table:
        if key not in allowed:
            raise ConfigError(f"unknown key '{where}{key}'", path)


def parse_mission(data: Mapping[str, Any], path: str | Path = "<mission>") -> Mission:
    """Validate a decoded TOML document and build the :class:`Mission` it describes."""
    spath = str(path)
    _no_unknown(data, _TOP_KEYS, "", spath)
    if "name" not in data:
        raise ConfigError("missing key 'name'", spath)
    name = data["name"]
    if not isinstance(name, str) or not name.strip():
        raise ConfigError("key 'name' must be a non-empty string", spath)
    window = _number(data, "window_ft", "", spath)
    if window <= 0:
        raise ConfigError(f"key 'window_ft' must be positive, not {window:g}", spath)

    if "start" not in data:
        raise ConfigError("missing key 'start'", spath)
    start_t = _table(data["start"], "start", spath)
    _no_unknown(start_t, _START_KEYS, "start.", spath)
    alt, speed, heading = (_number(start_t, k, "start.", spath) for k in _START_KEYS)
    if alt <= 0:
        raise ConfigError(f"key 'start.altitude_ft' must be positive, not {alt:g}", spath)
    if speed <= 0:
        raise ConfigError(f"key 'start.speed_kt' must be positive, not {speed:g}", spath)
    start = Start(alt, speed, heading % 360.0)

    if "waypoint" not in data:
        raise ConfigError("missing key 'waypoint' (a mission needs at least one)", spath)
    wps = data["waypoint"]
    if not isinstance(wps, list) or not wps:
        raise ConfigError("key 'waypoint' must be a non-empty array of tables", spath)
    waypoints = []
    for i, raw in enumerate(wps):
        where = f"waypoint[{i}]."
        wt = _table(raw, where.rstrip("."), spath)
        _no_unknown(wt, _WAYPOINT_KEYS, where, spath)
        north, east, w_alt = (_number(wt, k, where, spath) for k in _WAYPOINT_KEYS)
        if w_alt <= 0:
            raise ConfigError(f"key '{where}altitude_ft' must be positive, not {w_alt:g}", spath)
        waypoints.append(Waypoint(north, east, w_alt))
    return Mission(name, window, start, tuple(waypoints), Path(path) if path else None)


def load_mission(path: str | Path) -> Mission:
    """Read and validate a mission TOML file; every problem is a ConfigError naming the file."""
    path = Path(path)
    return parse_mission(read_toml(path, "mission"), path)


def builtin_mission(name: str) -> Mission:
    """A mission shipped in ``domains/flight/missions`` by file stem (``eight_goals``)."""
    path = MISSIONS_DIR / f"{name.replace('-', '_')}.toml"
    if not path.is_file():
        known = sorted(p.stem for p in MISSIONS_DIR.glob("*.toml"))
        raise ConfigError(f"no shipped mission '{name}' (known: {', '.join(known)})", path)
    return load_mission(path)


def mission_named(ref: str) -> Mission:
    """A mission file (a ``.toml`` path or any existing file), else a shipped mission's stem."""
    if ref.endswith(".toml") or Path(ref).exists():
        return load_mission(ref)
    return builtin_mission(ref)
