"""Continuous commands by locally weighted regression over the experts' registers.

A register is (r-state + discrete action, LWR features, expert command (v, omega), weight),
one per trace step; ``lwr.json`` beside a policy holds them. The features are what the
experts' commands are functions of (pure pursuit on the route point, speed from the leader
gap). The free ranges are left out: no expert looks at them, and at a 0.3 m bandwidth they
only split the neighbourhoods by wall geometry.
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
from pyrelrl.learn import Domain, LWRDatabase, RState
from pyrelrl.robot.recording import TraceStates
from pyrelrl.robot.traces import Trace

LWR_FEATURES = ("route_angle", "route_dist", "gap")
LWR_SCALE = (15.0, 0.3, 0.3)
LWR_FILE = "lwr.json"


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
    if not (math.isfinite(speed_power) and speed_power >= 0):
        raise ValueError(f"speed_power must be finite and >= 0, not {speed_power!r}")
    traces = list(traces)
    per = [metres_per_step(ts.trace) for ts in traces]
    moving = [p for p in per if p > 0]
    unit = float(np.mean(moving)) if moving else 1.0
    db = LWRDatabase(tuple(scale))
    for ts, p in zip(traces, per, strict=True):
        w = (p / unit) ** speed_power if p > 0 else 1.0
        for term, snap, st in zip(ts.terms, ts.snaps, ts.trace.steps, strict=True):
            rs = domain.rstate(kind, term)
            db.add(lwr_key(rs, st.action), snap.lwr_features(), (st.v, st.omega), w)
    return db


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
