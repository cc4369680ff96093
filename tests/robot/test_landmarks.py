"""Landmark extraction on hand-built scenes (noise-free and noisy)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from pyrelrl.robot.features import state_features
from pyrelrl.robot.landmarks import extract
from pyrelrl.robot.sensors import RayCaster, Sensors


def scan(walls, circles=(), seed: int | None = None, pose=(0.0, 0.0, 0.0)):
    c = RayCaster(np.array(walls, float), np.array(circles, float).reshape(-1, 3))
    rng = None if seed is None else np.random.default_rng(seed)
    return Sensors(c, rng).read(*pose)


@pytest.mark.parametrize("seed", [None, 1, 2])
def test_door_gap_ahead(seed: int | None) -> None:
    # Wall 3 m ahead with a 1.1 m gap (1.0 m free between the 0.1 m thick jambs), a room behind.
    walls = [[3, -4, 3, -0.55], [3, 0.55, 3, 4], [7, -4, 7, 4]]
    r = scan(walls, seed=seed)
    lm = extract(r.laser, r.sonar)
    assert len(lm.doors) == 1
    door = lm.doors[0]
    assert abs(door.angle) < 2.0 and abs(door.distance - 3.0) < 0.15
    assert 0.85 < door.length < 1.2
    # the jambs; the wall's far ends at +-4 m give two more discontinuities near +-53 degrees
    sides = [d.side for d in lm.discontinuities if abs(d.angle) < 30]
    assert sides == ["right", "left"]
    assert len(lm.discontinuities) == 4


def test_single_wall_length_and_orientation() -> None:
    r = scan([[2, -2, 2, 2]])
    lm = extract(r.laser)
    assert len(lm.walls) == 1
    w = lm.walls[0]
    assert 3.9 < w.length < 4.1  # 4 m plus the rounded 0.05 m wall ends
    assert abs(w.distance - 1.95) < 0.01 and abs(w.angle) < 1.0
    assert abs(abs(w.orientation) - 90.0) < 1.0
    assert lm.doors == [] and lm.corners == [] and lm.obstacles == []


def test_corner_between_two_walls() -> None:
    r = scan([[2, -3, 2, 1], [-1, 1, 2, 1]], seed=3)
    lm = extract(r.laser)
    assert len(lm.walls) == 2
    assert len(lm.corners) == 1
    c = lm.corners[0]
    assert abs(c.orientation - 90.0) < 5.0
    assert abs(c.angle - math.degrees(math.atan2(0.95, 1.95))) < 3.0
    assert abs(c.distance - math.hypot(1.95, 0.95)) < 0.1


def test_round_obstacle_and_sonar_obstacle() -> None:
    r = scan([[6, -8, 6, 8], [-0.8, -8, -0.8, 8]], circles=[[2.0, 0.0, 0.3]])
    lm = extract(r.laser, r.sonar)
    laser_obs = [o for o in lm.obstacles if o.side == "laser"]
    assert len(laser_obs) == 1 and abs(laser_obs[0].angle) < 2
    assert 1.6 < laser_obs[0].distance < 1.9
    sonar_obs = [o for o in lm.obstacles if o.side == "sonar"]
    assert {o.angle for o in sonar_obs} == {-170.0, -150.0, 150.0, 170.0}


def test_wall_seen_at_grazing_angle_has_no_discontinuity() -> None:
    # Corridor: walls 1 m either side running 20 m ahead (rays meet them almost edge-on).
    r = scan([[-1, 1, 20, 1], [-1, -1, 20, -1]], seed=4)
    lm = extract(r.laser)
    assert lm.discontinuities == [] and lm.doors == []
    assert len(lm.walls) == 2 and all(w.length > 4.0 for w in lm.walls)


def test_free_ahead_feature() -> None:
    r = scan([[2, -0.2, 2, 0.2], [6, -8, 6, 8]])
    f = state_features((0.0, 0.0, 0.0), r.laser, goal=(0.0, 3.0), leader=None)
    assert abs(f["free_ahead"] - 1.95) < 1e-6
    assert abs(f["goal_angle"] - 90.0) < 1e-9 and abs(f["goal_distance"] - 3.0) < 1e-9
    assert "leader_angle" not in f
