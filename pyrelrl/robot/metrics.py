"""Episode metrics from the chapter: proximity penalty and normalised squared path error.

Proximity reference point: the penalty bands (-100 below 0.3 m, -3 for 0.3-1 m, -1 for 1-2 m,
0 beyond) are applied to the distance from the robot's *centre* to the nearest wall or obstacle
surface, the same reference as the laser ranges. Measured from the robot's surface, a centred
pass through a 1 m door (0.25 m gap each side) would cost -100; from the centre it costs -3 and
-100 means the robot is practically touching. The leader robot is not an obstacle here.
"""

from __future__ import annotations

import numpy as np

PENALTY_BANDS = ((0.3, -100.0), (1.0, -3.0), (2.0, -1.0))


def proximity_penalty(distance: float) -> float:
    """Penalty of one step whose centre is ``distance`` m from the nearest surface."""
    for limit, value in PENALTY_BANDS:
        if distance < limit:
            return value
    return 0.0


def resample(path: np.ndarray | list, n: int) -> np.ndarray:
    """``n`` points equally spaced by arc length along a polyline."""
    p = np.asarray(path, dtype=float).reshape(-1, 2)
    if len(p) == 1:
        return np.repeat(p, n, axis=0)
    seg = np.hypot(*np.diff(p, axis=0).T)
    cum = np.concatenate([[0.0], np.cumsum(seg)])
    if cum[-1] <= 0:
        return np.repeat(p[:1], n, axis=0)
    s = np.linspace(0.0, cum[-1], n)
    return np.column_stack([np.interp(s, cum, p[:, 0]), np.interp(s, cum, p[:, 1])])


def path_error(path: np.ndarray | list, reference: np.ndarray | list, n: int = 100) -> float:
    """Mean squared distance between both paths resampled to ``n`` points, over L_ref**2.

    0 for identical paths; dimensionless, so short and long tasks are comparable.
    """
    a, b = resample(path, n), resample(reference, n)
    ref = np.asarray(reference, dtype=float).reshape(-1, 2)
    length = float(np.hypot(*np.diff(ref, axis=0).T).sum()) if len(ref) > 1 else 0.0
    mse = float(((a - b) ** 2).sum(axis=1).mean())
    return mse / max(length, 1e-9) ** 2
