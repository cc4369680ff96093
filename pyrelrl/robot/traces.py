"""Trace files (JSONL): one header line, then one line per control step.

Header: ``{"type": "header", "format": "pyrelrl-robot-trace", "version": 1, "map", "task_index",
"kind", "driver", "seed", "control_hz"}``. Step: ``{"type": "step", "t", "pose": [x, y, theta],
"laser": [181], "sonar": [4], "landmarks": [{kind, angle, distance, side, length,
orientation}], "features": {name: value}, "place", "v", "omega", "action"}``. An optional last
line ``{"type": "end", "success", "reason", "steps", "time_s", "hits", "penalty"}`` summarises.
Ranges are rounded to millimetres to keep files small.
"""

from __future__ import annotations

import json
import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from pyrelrl.errors import TraceError
from pyrelrl.fileio import atomic_write_text
from pyrelrl.robot.experts import discrete_action, make_driver
from pyrelrl.robot.landmarks import KINDS, Landmarks
from pyrelrl.robot.maps import PLACES, RobotMap, load_map
from pyrelrl.robot.observation import Controller
from pyrelrl.robot.places import PlaceClassifier, default_classifier
from pyrelrl.robot.run import RunResult, run_task
from pyrelrl.robot.sensors import LASER_RAYS, SONAR_ANGLES_DEG
from pyrelrl.robot.world import ACTIONS, CONTROL_HZ, World

FORMAT = "pyrelrl-robot-trace"
VERSION = 1


@dataclass
class TraceStep:
    """One decision of a trace."""

    t: float
    pose: tuple[float, float, float]
    laser: np.ndarray
    sonar: np.ndarray
    landmarks: Landmarks
    features: dict[str, float]
    place: str | None
    v: float
    omega: float
    action: str


@dataclass
class Trace:
    """A recorded episode: its header fields, steps and optional summary."""

    map: str
    task_index: int
    kind: str
    driver: str
    seed: int
    control_hz: int
    steps: list[TraceStep] = field(default_factory=list)
    summary: dict[str, Any] | None = None


def _step_dict(s: TraceStep) -> dict[str, Any]:
    return {
        "type": "step",
        "t": round(s.t, 3),
        "pose": [round(float(a), 4) for a in s.pose],
        "laser": [round(float(a), 3) for a in s.laser],
        "sonar": [round(float(a), 3) for a in s.sonar],
        "landmarks": [
            {k: (round(v, 4) if isinstance(v, float) else v) for k, v in lm.items()}
            for lm in s.landmarks.to_list()
        ],
        "features": {k: round(float(v), 4) for k, v in s.features.items()},
        "place": s.place,
        "v": round(s.v, 4),
        "omega": round(s.omega, 4),
        "action": s.action,
    }


def write_trace(path: str | Path, trace: Trace) -> None:
    """Write ``trace`` atomically as JSONL."""
    header = {
        "type": "header",
        "format": FORMAT,
        "version": VERSION,
        "map": trace.map,
        "task_index": trace.task_index,
        "kind": trace.kind,
        "driver": trace.driver,
        "seed": trace.seed,
        "control_hz": trace.control_hz,
    }
    lines = [json.dumps(header)]
    lines += [json.dumps(_step_dict(s), allow_nan=False) for s in trace.steps]
    if trace.summary is not None:
        lines.append(json.dumps({"type": "end", **trace.summary}, allow_nan=False))
    atomic_write_text(path, "\n".join(lines) + "\n")


class _Checker:
    def __init__(self, path: Path, line: int):
        self.path, self.line = path, line

    def fail(self, msg: str) -> TraceError:
        return TraceError(msg, self.path, self.line)

    def get(self, d: dict[str, Any], key: str) -> Any:
        if key not in d:
            raise self.fail(f"missing field {key!r}")
        return d[key]

    def num(self, d: dict[str, Any], key: str) -> float:
        v = self.get(d, key)
        if isinstance(v, bool) or not isinstance(v, (int, float)):
            raise self.fail(f"field {key!r}: expected a number, got {type(v).__name__}")
        if not math.isfinite(v):
            raise self.fail(f"field {key!r}: not a finite number")
        return float(v)

    def int_(self, d: dict[str, Any], key: str) -> int:
        v = self.get(d, key)
        if isinstance(v, bool) or not isinstance(v, int):
            raise self.fail(f"field {key!r}: expected an integer")
        return v

    def str_(self, d: dict[str, Any], key: str) -> str:
        v = self.get(d, key)
        if not isinstance(v, str):
            raise self.fail(f"field {key!r}: expected a string")
        return v

    def nums(self, d: dict[str, Any], key: str, n: int) -> np.ndarray:
        v = self.get(d, key)
        if not isinstance(v, list) or len(v) != n:
            raise self.fail(f"field {key!r}: expected a list of {n} numbers")
        for x in v:
            if isinstance(x, bool) or not isinstance(x, (int, float)) or not math.isfinite(x):
                raise self.fail(f"field {key!r}: contains a non-finite or non-numeric value")
        return np.array(v, dtype=float)


def _parse_landmarks(c: _Checker, items: Any) -> Landmarks:
    if not isinstance(items, list):
        raise c.fail("field 'landmarks': expected a list")
    out = []
    for it in items:
        if not isinstance(it, dict):
            raise c.fail("landmark: expected an object")
        kind = c.str_(it, "kind")
        if kind not in KINDS:
            raise c.fail(f"landmark kind {kind!r} unknown (known: {KINDS})")
        out.append(
            {
                "kind": kind,
                "angle": c.num(it, "angle"),
                "distance": c.num(it, "distance"),
                "side": c.str_(it, "side"),
                "length": c.num(it, "length"),
                "orientation": c.num(it, "orientation"),
            }
        )
    return Landmarks.from_list(out)


def _json_line(c: _Checker, text: str) -> dict[str, Any]:
    def no_const(name: str) -> Any:
        raise c.fail(f"{name} is not allowed in a trace")

    try:
        d = json.loads(text, parse_constant=no_const)
    except json.JSONDecodeError as e:
        raise c.fail(f"malformed or truncated JSON line: {e.msg}") from e
    if not isinstance(d, dict):
        raise c.fail("expected a JSON object")
    return d


def read_trace(path: str | Path) -> Trace:
    """Read and validate a trace; any defect raises TraceError naming file and line."""
    path = Path(path)
    try:
        text = path.read_text(encoding="utf-8")
    except OSError as e:
        raise TraceError(f"cannot read trace: {e}", path) from e
    lines = text.split("\n")
    if lines and lines[-1] == "":
        lines.pop()
    if not lines:
        raise TraceError("empty trace", path, 1)
    c = _Checker(path, 1)
    h = _json_line(c, lines[0])
    if h.get("type") != "header" or h.get("format") != FORMAT:
        raise c.fail(f"first line must be a {FORMAT} header")
    if c.int_(h, "version") != VERSION:
        raise c.fail(f"unsupported version {h['version']}")
    kind = c.str_(h, "kind")
    if kind not in ("navigate", "follow"):
        raise c.fail(f"field 'kind': unknown task kind {kind!r}")
    trace = Trace(
        c.str_(h, "map"),
        c.int_(h, "task_index"),
        kind,
        c.str_(h, "driver"),
        c.int_(h, "seed"),
        c.int_(h, "control_hz"),
    )
    for n, raw in enumerate(lines[1:], start=2):
        c = _Checker(path, n)
        d = _json_line(c, raw)
        typ = c.get(d, "type")
        if trace.summary is not None:
            raise c.fail("nothing may follow the 'end' line")
        if typ == "end":
            trace.summary = {k: v for k, v in d.items() if k != "type"}
            continue
        if typ != "step":
            raise c.fail(f"unknown record type {typ!r}")
        action = c.str_(d, "action")
        if action not in ACTIONS:
            raise c.fail(f"unknown action {action!r} (known: {ACTIONS})")
        place = c.get(d, "place")
        if place is not None and place not in PLACES:
            raise c.fail(f"unknown place {place!r}")
        feats = c.get(d, "features")
        if not isinstance(feats, dict):
            raise c.fail("field 'features': expected an object")
        features = {k: c.num(feats, k) for k in feats}
        pose = c.nums(d, "pose", 3)
        trace.steps.append(
            TraceStep(
                c.num(d, "t"),
                (float(pose[0]), float(pose[1]), float(pose[2])),
                c.nums(d, "laser", LASER_RAYS),
                c.nums(d, "sonar", len(SONAR_ANGLES_DEG)),
                _parse_landmarks(c, c.get(d, "landmarks")),
                features,
                place,
                c.num(d, "v"),
                c.num(d, "omega"),
                action,
            )
        )
    return trace


def record_task(
    robot_map: RobotMap | str | Path,
    task_index: int,
    driver: str = "planner",
    seed: int = 0,
    out: str | Path | None = None,
    max_steps: int = 2000,
    place_classifier: PlaceClassifier | None = None,
    controller: Controller | None = None,
) -> tuple[Trace, RunResult]:
    """Drive task ``task_index`` with a scripted driver (or ``controller``, e.g. a person's
    :class:`pyrelrl.robot.teleop.HandDriver`, named ``driver`` in the trace), recording every
    step (and writing the trace to ``out`` if given)."""
    m = robot_map if isinstance(robot_map, RobotMap) else load_map(robot_map)
    if not 0 <= task_index < len(m.tasks):
        raise IndexError(f"task index {task_index} out of range (map has {len(m.tasks)})")
    task = m.tasks[task_index]
    world = World(m)
    ctl = controller if controller is not None else make_driver(driver, m, task, seed)
    clf = place_classifier if place_classifier is not None else default_classifier()
    res = run_task(world, task, ctl, seed, max_steps, clf, keep_records=True)
    trace = Trace(m.name, task_index, task.kind, driver, seed, CONTROL_HZ)
    for rec in res.records:
        o = rec.obs
        trace.steps.append(
            TraceStep(
                o.time_s,
                o.pose,
                o.laser,
                o.sonar,
                o.landmarks,
                o.features,
                o.place,
                rec.v,
                rec.omega,
                discrete_action(rec.v, rec.omega),
            )
        )
    trace.summary = {
        "success": res.success,
        "reason": res.reason,
        "steps": res.steps,
        "time_s": res.time_s,
        "hits": res.hits,
        "penalty": res.penalty,
    }
    if out is not None:
        write_trace(out, trace)
    return trace, res
