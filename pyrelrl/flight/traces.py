"""Flight traces: JSON Lines files of what a pilot saw and did, one line per control step.

Format (UTF-8, one JSON object per line, no NaN or infinity anywhere)::

    {"kind": "header", "format": "pyrelrl-flight-trace", "version": 1,
     "mission": "eight-goals", "window_ft": 100.0, "aircraft": "t6texan2", "turbulence": 10,
     "pilot": "pid", "seed": 0, "control_hz": 10}
    {"kind": "frame", "step": 0, "raw": {<every Reading field>: float},
     "features": {<every FEATURE_NAMES entry>: float}, "stick_x": 0.02, "stick_y": 0.24}
    ...
    {"kind": "end", "steps": 1234, "crashed": false, "crash_reason": "",
     "goals": [{"index": 0, "step": 280, "crossed": true, "lateral_ft": -19.2,
                "vertical_ft": 0.4}, ...]}

A frame holds the state *before* the decision and the stick chosen in it; ``step`` counts from 0
without gaps. The ``end`` line is mandatory, so a file cut short is reported as truncated rather
than read as a shorter flight. The reader rejects any deviation with a TraceError naming the file
and line.
"""

from __future__ import annotations

import json
import math
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from pyrelrl.errors import TraceError
from pyrelrl.fileio import atomic_write_text
from pyrelrl.flight.fly import Controller, FlightResult, fly_mission
from pyrelrl.flight.mission import Mission, builtin_mission
from pyrelrl.flight.navigation import FEATURE_NAMES, GoalResult
from pyrelrl.flight.pilots import make_pilot
from pyrelrl.flight.sim import AIRCRAFT, MAX_TURBULENCE, READING_FIELDS, FlightSim, Reading

FORMAT = "pyrelrl-flight-trace"
VERSION = 1


@dataclass(frozen=True)
class TraceHeader:
    """Conditions a trace was recorded under."""

    mission: str
    window_ft: float
    aircraft: str
    turbulence: int
    pilot: str
    seed: int
    control_hz: int


@dataclass(frozen=True)
class Frame:
    """One decision: raw state, features and the stick chosen."""

    step: int
    raw: dict[str, float]
    features: dict[str, float]
    stick_x: float
    stick_y: float


@dataclass
class Trace:
    """A whole recorded flight."""

    header: TraceHeader
    frames: list[Frame] = field(default_factory=list)
    steps: int = 0
    crashed: bool = False
    crash_reason: str = ""
    goals: list[GoalResult] = field(default_factory=list)


# -- writing ------------------------------------------------------------------------------------


def _goal_record(g: GoalResult) -> dict[str, Any]:
    return {
        "index": g.index,
        "step": g.step,
        "crossed": g.crossed,
        "lateral_ft": g.lateral_ft,
        "vertical_ft": g.vertical_ft,
    }


def trace_lines(trace: Trace) -> list[str]:
    """The JSONL lines of ``trace`` (without newlines)."""
    h = trace.header
    header = {"kind": "header", "format": FORMAT, "version": VERSION, **h.__dict__}
    lines = [json.dumps(header, allow_nan=False)]
    for fr in trace.frames:
        rec = {
            "kind": "frame",
            "step": fr.step,
            "raw": fr.raw,
            "features": fr.features,
            "stick_x": fr.stick_x,
            "stick_y": fr.stick_y,
        }
        lines.append(json.dumps(rec, allow_nan=False))
    end = {
        "kind": "end",
        "steps": trace.steps,
        "crashed": trace.crashed,
        "crash_reason": trace.crash_reason,
        "goals": [_goal_record(g) for g in trace.goals],
    }
    lines.append(json.dumps(end, allow_nan=False))
    return lines


def write_trace(path: str | Path, trace: Trace) -> None:
    """Write ``trace`` atomically (readers never see half a file)."""
    try:
        text = "\n".join(trace_lines(trace)) + "\n"
    except ValueError as exc:  # allow_nan=False: a non-finite number would be unreadable
        raise TraceError(f"cannot write a non-finite value: {exc}", path) from exc
    atomic_write_text(path, text)


# -- reading ------------------------------------------------------------------------------------


class _Checker:
    """Field validation bound to one file and line, so every error says where."""

    def __init__(self, path: str, line: int, rec: Mapping[str, Any], kind: str) -> None:
        self.path, self.line, self.rec, self.kind = path, line, rec, kind

    def fail(self, message: str) -> TraceError:
        return TraceError(message, self.path, self.line)

    def keys(
        self,
        expected: set[str] | tuple[str, ...],
        rec: Mapping[str, Any] | None = None,
        where: str = "",
    ) -> None:
        rec = self.rec if rec is None else rec
        for key in expected:
            if key not in rec:
                raise self.fail(f"{self.kind} record: missing field '{where}{key}'")
        for key in rec:
            if key not in expected:
                raise self.fail(f"{self.kind} record: unknown field '{where}{key}'")

    def get(self, key: str, rec: Mapping[str, Any] | None = None) -> Any:
        return (self.rec if rec is None else rec)[key]

    def integer(self, key: str, rec: Mapping[str, Any] | None = None, where: str = "") -> int:
        v = self.get(key, rec)
        if isinstance(v, bool) or not isinstance(v, int):
            raise self.fail(f"field '{where}{key}' must be an integer, not {type(v).__name__}")
        return v

    def number(self, key: str, rec: Mapping[str, Any] | None = None, where: str = "") -> float:
        v = self.get(key, rec)
        if isinstance(v, bool) or not isinstance(v, int | float):
            raise self.fail(f"field '{where}{key}' must be a number, not {type(v).__name__}")
        if not math.isfinite(v):
            raise self.fail(f"field '{where}{key}' must be finite")
        return float(v)

    def string(self, key: str) -> str:
        v = self.get(key)
        if not isinstance(v, str):
            raise self.fail(f"field '{key}' must be a string, not {type(v).__name__}")
        return v

    def boolean(self, key: str, rec: Mapping[str, Any] | None = None, where: str = "") -> bool:
        v = self.get(key, rec)
        if not isinstance(v, bool):
            raise self.fail(f"field '{where}{key}' must be true or false")
        return v

    def numbers(self, key: str, names: tuple[str, ...]) -> dict[str, float]:
        table = self.get(key)
        if not isinstance(table, dict):
            raise self.fail(f"field '{key}' must be an object, not {type(table).__name__}")
        self.keys(names, table, f"{key}.")
        return {n: self.number(n, table, f"{key}.") for n in names}


def _reject_constant(name: str) -> float:
    raise ValueError(f"{name} is not allowed")


_HEADER_KEYS = (
    "kind",
    "format",
    "version",
    "mission",
    "window_ft",
    "aircraft",
    "turbulence",
    "pilot",
    "seed",
    "control_hz",
)
_FRAME_KEYS = ("kind", "step", "raw", "features", "stick_x", "stick_y")
_END_KEYS = ("kind", "steps", "crashed", "crash_reason", "goals")
_GOAL_KEYS = ("index", "step", "crossed", "lateral_ft", "vertical_ft")


def _header(c: _Checker) -> TraceHeader:
    c.keys(_HEADER_KEYS)
    if c.get("format") != FORMAT:
        raise c.fail(f"not a flight trace: format {c.get('format')!r}, expected {FORMAT!r}")
    if c.integer("version") != VERSION:
        raise c.fail(f"unsupported trace version {c.get('version')} (this reader: {VERSION})")
    aircraft = c.string("aircraft")
    if aircraft not in AIRCRAFT:
        raise c.fail(f"unknown aircraft '{aircraft}' (known: {', '.join(AIRCRAFT)})")
    turbulence = c.integer("turbulence")
    if not 0 <= turbulence <= MAX_TURBULENCE:
        raise c.fail(f"turbulence {turbulence} outside 0..{MAX_TURBULENCE}")
    control_hz = c.integer("control_hz")
    window = c.number("window_ft")
    if control_hz <= 0 or window <= 0:
        raise c.fail("control_hz and window_ft must be positive")
    return TraceHeader(
        c.string("mission"),
        window,
        aircraft,
        turbulence,
        c.string("pilot"),
        c.integer("seed"),
        control_hz,
    )


def _goals(c: _Checker, window: float) -> list[GoalResult]:
    goals = c.get("goals")
    if not isinstance(goals, list):
        raise c.fail("field 'goals' must be a list")
    out = []
    for i, g in enumerate(goals):
        where = f"goals[{i}]."
        if not isinstance(g, dict):
            raise c.fail(f"field 'goals[{i}]' must be an object")
        c.keys(_GOAL_KEYS, g, where)
        lat, vert = c.number("lateral_ft", g, where), c.number("vertical_ft", g, where)
        out.append(
            GoalResult(
                c.integer("index", g, where),
                c.integer("step", g, where),
                c.boolean("crossed", g, where),
                lat,
                vert,
                abs(lat) <= window and abs(vert) <= window,
                abs(lat) <= 100 and abs(vert) <= 100,
                abs(lat) <= 200 and abs(vert) <= 200,
            )
        )
    return out


def read_trace(path: str | Path) -> Trace:
    """Read and validate a trace file written by :func:`write_trace`."""
    spath = str(path)
    try:
        text = Path(path).read_text(encoding="utf-8")
    except OSError as exc:
        raise TraceError(f"cannot read trace: {exc.strerror}", spath) from exc
    except UnicodeDecodeError as exc:
        raise TraceError("trace is not UTF-8 text", spath) from exc
    trace: Trace | None = None
    ended = False
    lineno = 0
    for lineno, line in enumerate(text.splitlines(), start=1):
        if not line.strip():
            raise TraceError("empty line", spath, lineno)
        try:
            rec = json.loads(line, parse_constant=_reject_constant)
        except ValueError as exc:  # JSONDecodeError (truncated, garbage) or NaN/Infinity
            raise TraceError(f"invalid JSON: {exc}", spath, lineno) from exc
        if not isinstance(rec, dict):
            raise TraceError("record must be a JSON object", spath, lineno)
        kind = rec.get("kind")
        c = _Checker(spath, lineno, rec, str(kind))
        if ended:
            raise c.fail("record after the 'end' record")
        if trace is None:
            if kind != "header":
                raise c.fail(f"first record must be the header, not {kind!r}")
            trace = Trace(_header(c))
        elif kind == "frame":
            c.keys(_FRAME_KEYS)
            step = c.integer("step")
            if step != len(trace.frames):
                raise c.fail(f"frame step {step}, expected {len(trace.frames)}")
            trace.frames.append(
                Frame(
                    step,
                    c.numbers("raw", READING_FIELDS),
                    c.numbers("features", FEATURE_NAMES),
                    c.number("stick_x"),
                    c.number("stick_y"),
                )
            )
        elif kind == "end":
            c.keys(_END_KEYS)
            trace.steps = c.integer("steps")
            if trace.steps < len(trace.frames):
                raise c.fail(f"'steps' {trace.steps} is less than the {len(trace.frames)} frames")
            trace.crashed = c.boolean("crashed")
            trace.crash_reason = c.string("crash_reason")
            trace.goals = _goals(c, trace.header.window_ft)
            ended = True
        else:
            raise c.fail(f"unknown record kind {kind!r} (header, frame or end)")
    if trace is None:
        raise TraceError("empty trace file", spath)
    if not ended:
        raise TraceError("trace ends without its 'end' record (truncated?)", spath, lineno)
    return trace


# -- recording ----------------------------------------------------------------------------------


def record_flight(
    mission: Mission | str,
    pilot: str | Controller = "pid",
    turbulence: int = 0,
    seed: int = 0,
    aircraft: str = "t6texan2",
    control_hz: int = 10,
    max_steps: int | None = None,
    sim: FlightSim | None = None,
) -> Trace:
    """Fly ``mission`` with ``pilot`` (a name from :func:`make_pilot` or a controller);
    ``sim`` (e.g. a configuration's, with its stick scaling) replaces ``aircraft`` and
    ``control_hz``."""
    if sim is not None:
        aircraft, control_hz = sim.aircraft, sim.control_hz
    m = builtin_mission(mission) if isinstance(mission, str) else mission
    controller = make_pilot(pilot, seed, control_hz) if isinstance(pilot, str) else pilot
    pilot_name = pilot if isinstance(pilot, str) else str(getattr(pilot, "name", "custom"))
    header = TraceHeader(m.name, m.window_ft, aircraft, turbulence, pilot_name, seed, control_hz)
    trace = Trace(header)

    def keep(
        step: int, reading: Reading, features: dict[str, float], stick: tuple[float, float]
    ) -> None:
        trace.frames.append(
            Frame(step, reading.as_dict(), dict(features), float(stick[0]), float(stick[1]))
        )

    sim = sim or FlightSim(aircraft, control_hz, seed)
    result: FlightResult = fly_mission(sim, m, controller, turbulence, seed, max_steps, keep)
    trace.steps = result.steps
    trace.crashed = result.crashed
    trace.crash_reason = result.crash_reason
    trace.goals = list(result.goals)
    return trace
