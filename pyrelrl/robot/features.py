"""Continuous state features: free range ahead, goal and leader bearing/distance."""

from __future__ import annotations

import math

import numpy as np

from pyrelrl.robot.sensors import LASER_ANGLES_DEG

AHEAD_CONE_DEG = 15.0
_AHEAD = np.abs(LASER_ANGLES_DEG) <= AHEAD_CONE_DEG


def relative(pose: tuple[float, float, float], point: tuple[float, float]) -> tuple[float, float]:
    """(angle deg in robot frame, distance m) of a world point seen from pose."""
    x, y, th = pose
    dx, dy = point[0] - x, point[1] - y
    a = math.atan2(dy, dx) - th
    a = (a + math.pi) % (2 * math.pi) - math.pi
    return math.degrees(a), math.hypot(dx, dy)


def state_features(
    pose: tuple[float, float, float],
    laser: np.ndarray,
    goal: tuple[float, float] | None,
    leader: tuple[float, float] | None,
) -> dict[str, float]:
    """Features for the r-state; goal/leader entries are NaN-free and absent when unknown."""
    f = {"free_ahead": float(np.min(laser[_AHEAD]))}
    if goal is not None:
        f["goal_angle"], f["goal_distance"] = relative(pose, goal)
    if leader is not None:
        f["leader_angle"], f["leader_distance"] = relative(pose, leader)
    return f
