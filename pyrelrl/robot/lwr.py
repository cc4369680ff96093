"""Continuous commands from the experts' registers, two ways.

``continuous`` (``lwr.json``): locally weighted regression. A register is (r-state + discrete
action, LWR features, expert command (v, omega), weight), one per trace step. The features
are what the experts' commands are functions of (pure pursuit on the route point, speed from
the leader gap). The free ranges are left out: no expert looks at them, and at a 0.3 m
bandwidth they only split the neighbourhoods by wall geometry.

``triangulated`` (``triangulation.json``): the chapter's method
(:mod:`pyrelrl.learn.triangulation`). A register is (r-state, the landmark vectors of the
state term: the goal or leader and the nearest door, wall, corner and obstacle, the
expert's command minus its discrete action's command); the policy's discrete command plus
the triangulated, kernel-weighted corrections of the same r-state is driven.
"""

from __future__ import annotations

import json
import math
from collections.abc import Iterable, Sequence
from pathlib import Path
from typing import Any

import numpy as np

from pyrelrl.engine import t
from pyrelrl.errors import ConfigError
from pyrelrl.learn import Domain, LWRDatabase, RState, TriangulatedRegisters
from pyrelrl.robot.recording import TraceStates
from pyrelrl.robot.traces import Trace
from pyrelrl.robot.world import DISCRETE_COMMANDS

LWR_FEATURES = ("route_angle", "route_dist", "gap")
LWR_SCALE = (15.0, 0.3, 0.3)
LWR_FILE = "lwr.json"
ANCHORS = ("goal", "door", "wall", "corner", "obstacle")
TRIANGULATION_FILE = "triangulation.json"
BANDWIDTH_M = 1.0  # the chapter's kernel exp(-d^2) with d in metres


def lwr_key(rstate: RState, action: str) -> RState:
    """LWR registers are grouped by r-state *and* the discrete action taken (so a
    go_forward never averages with a turn)."""
    return (*rstate, t("action", action))


def metres_per_step(trace: Trace) -> float:
    """Path length of a trace over its number of steps (its mean speed per decision)."""
    if len(trace.steps) < 2:
        return 0.0
    xy = np.array([st.pose[:2] for st in trace.steps], dtype=float)
    return float(np.hypot(*np.diff(xy, axis=0).T).sum()) / len(trace.steps)


def build_lwr(
    domain: Domain,
    traces: Iterable[TraceStates],
    kind: str,
    *,
    speed_power: float = 1.0,
    scale: Sequence[float] = LWR_SCALE,
) -> LWRDatabase:
    """The register database of the traces.

    Each register weighs its trace's metres per step, normalised to a mean of 1 over the
    traces, to the power ``speed_power``. At 1 each trace counts by the route it covers,
    not by how long it took (a slow driver leaves more registers per metre; see
    :mod:`pyrelrl.learn.lwr`); above 1 the faster demonstrations count more, so that the
    continuous policy drives like the faster drivers instead of like their average.
    """
    db = LWRDatabase(tuple(scale))
    traces = list(traces)
    for ts, w in zip(traces, trace_weights(traces, speed_power), strict=True):
        for term, snap, st in zip(ts.terms, ts.snaps, ts.trace.steps, strict=True):
            rs = domain.rstate(kind, term)
            db.add(lwr_key(rs, st.action), snap.lwr_features(), (st.v, st.omega), w)
    return db


def trace_weights(traces: Sequence[TraceStates], speed_power: float) -> list[float]:
    """Each trace's register weight: its metres per step over the mean of the traces', to
    the power ``speed_power`` (see :func:`build_lwr`)."""
    if not (math.isfinite(speed_power) and speed_power >= 0):
        raise ValueError(f"speed_power must be finite and >= 0, not {speed_power!r}")
    per = [metres_per_step(ts.trace) for ts in traces]
    moving = [p for p in per if p > 0]
    unit = float(np.mean(moving)) if moving else 1.0
    return [(p / unit) ** speed_power if p > 0 else 1.0 for p in per]


def anchors(term: Any) -> np.ndarray:
    """The landmark vectors (x ahead, y left; metres) of a state term, one row per
    :data:`ANCHORS` entry (NaN where none is detected): the goal or leader, and the nearest
    landmark of each type, as the chapter's relations name them."""
    out = np.full((len(ANCHORS), 2), np.nan)
    goal = term.args[1].args
    out[0] = _vector(goal[0], goal[1])
    for row, landmarks in enumerate(term.args[5:9], start=1):
        if landmarks:
            near = min(landmarks, key=lambda lm: lm.args[1])
            out[row] = _vector(near.args[0], near.args[1])
    return out


def _vector(angle_deg: float, dist: float) -> tuple[float, float]:
    a = math.radians(angle_deg)
    return dist * math.cos(a), dist * math.sin(a)


def build_triangulation(
    domain: Domain,
    traces: Iterable[TraceStates],
    kind: str,
    *,
    speed_power: float = 1.0,
    bandwidth: float = BANDWIDTH_M,
) -> TriangulatedRegisters:
    """The chapter's register database of the traces: per step, its r-state, its
    :func:`anchors` and the expert's (v, omega) minus the command of the discrete action the
    step was cloned as; weighted per trace as :func:`build_lwr`."""
    db = TriangulatedRegisters(len(ANCHORS), bandwidth=bandwidth)
    traces = list(traces)
    for ts, w in zip(traces, trace_weights(traces, speed_power), strict=True):
        for term, st in zip(ts.terms, ts.trace.steps, strict=True):
            base = DISCRETE_COMMANDS[st.action]
            db.add(
                domain.rstate(kind, term), anchors(term), (st.v - base[0], st.omega - base[1]), w
            )
    return db


def triangulation_to_json(db: TriangulatedRegisters) -> dict[str, Any]:
    """``triangulation.json``: anchor names, bandwidth and the registers."""
    return {"anchors": list(ANCHORS), "bandwidth": db.bandwidth, "registers": db.to_json()}


def read_triangulation(folder: Path) -> TriangulatedRegisters | None:
    """The chapter's registers of a policy folder (None when it has no
    ``triangulation.json``)."""
    path = folder / TRIANGULATION_FILE
    if not path.exists():
        return None
    try:
        data = json.loads(path.read_text(encoding="utf-8"))
        if list(data.get("anchors", ())) != list(ANCHORS):
            raise ValueError(
                f"registers have anchors {data.get('anchors')}, this version uses "
                f"{list(ANCHORS)}; train the policy again"
            )
        return TriangulatedRegisters.from_json(
            data["registers"], len(ANCHORS), bandwidth=float(data["bandwidth"])
        )
    except (KeyError, ValueError, TypeError, json.JSONDecodeError) as e:
        raise ConfigError(f"bad triangulation register file: {e}", path) from e


def lwr_to_json(db: LWRDatabase) -> dict[str, Any]:
    """``lwr.json``: feature names, scales and the registers (with their weights)."""
    return {
        "features": list(LWR_FEATURES),
        "scale": [float(v) for v in db.scale],
        "registers": db.to_json(),
    }


def read_lwr(folder: Path) -> LWRDatabase | None:
    """The registers of a policy folder (None when it has no ``lwr.json``)."""
    path = folder / LWR_FILE
    if not path.exists():
        return None
    try:
        data = json.loads(path.read_text(encoding="utf-8"))
        feats = data.get("features")
        if feats is not None and list(feats) != list(LWR_FEATURES):
            raise ValueError(
                f"registers have features {feats}, this version uses {list(LWR_FEATURES)};"
                " train the policy again"
            )
        lwr = LWRDatabase.from_json(data["registers"], data["scale"])
        if len(lwr.scale) != len(LWR_FEATURES):
            raise ValueError(f"{len(lwr.scale)} scales for {len(LWR_FEATURES)} features")
    except (KeyError, ValueError, TypeError, json.JSONDecodeError) as e:
        raise ConfigError(f"bad LWR register file: {e}", path) from e
    return lwr
