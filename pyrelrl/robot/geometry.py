"""Vectorised distance helpers shared by the map validator, planner and penalty."""

from __future__ import annotations

import numpy as np

# Walls are capsules of this half-thickness around their centre line (0.1 m thick walls).
WALL_HALF_THICKNESS = 0.05


def point_segment_distance(points: np.ndarray, segments: np.ndarray) -> np.ndarray:
    """Distances (P, S) from points (P, 2) to segment centre lines (S, 4)."""
    p = np.asarray(points, dtype=float).reshape(-1, 2)
    s = np.asarray(segments, dtype=float).reshape(-1, 4)
    if len(s) == 0:
        return np.full((len(p), 0), np.inf)
    a = s[:, :2]
    d = s[:, 2:] - a
    dd = np.maximum((d * d).sum(axis=1), 1e-12)
    rel = p[:, None, :] - a[None, :, :]
    t = np.clip((rel * d[None]).sum(axis=2) / dd[None], 0.0, 1.0)
    foot = a[None] + t[..., None] * d[None]
    return np.hypot(*(p[:, None, :] - foot).transpose(2, 0, 1))


def clearance(
    points: np.ndarray,
    walls: np.ndarray,
    circles: np.ndarray,
    half_thickness: float = WALL_HALF_THICKNESS,
) -> np.ndarray:
    """Distance from each point (P, 2) to the nearest wall or obstacle surface (negative inside)."""
    p = np.asarray(points, dtype=float).reshape(-1, 2)
    best = np.full(len(p), np.inf)
    if len(walls):
        best = np.minimum(best, point_segment_distance(p, walls).min(axis=1) - half_thickness)
    c = np.asarray(circles, dtype=float).reshape(-1, 3)
    if len(c):
        dc = np.hypot(p[:, None, 0] - c[None, :, 0], p[:, None, 1] - c[None, :, 1]) - c[None, :, 2]
        best = np.minimum(best, dc.min(axis=1))
    return best


def wrap_angle(a: float) -> float:
    """Angle in radians wrapped to [-pi, pi)."""
    return (a + np.pi) % (2.0 * np.pi) - np.pi
