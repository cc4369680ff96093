"""Ray casting agrees with pymunk; noise is seeded; the leader is visible."""

from __future__ import annotations

import math

import numpy as np
import pymunk

from pyrelrl.robot.maps import RobotMap
from pyrelrl.robot.sensors import LASER_ANGLES_DEG, LASER_RANGE, RayCaster, Sensors
from pyrelrl.robot.world import World


def test_laser_matches_pymunk_segment_query(map1: RobotMap) -> None:
    world = World(map1, sensor_noise=False)
    flt = pymunk.ShapeFilter(mask=pymunk.ShapeFilter.ALL_MASKS() ^ 0b01)  # skip the robot
    poses = [
        (1.0, 1.0, 0.3),
        (3.55, 4.0, -1.2),
        (7.5, 4.0, 2.0),
        (12.0, 6.0, -2.8),
        (6.0, 6.7, 0.1),
    ]
    for pose in poses:
        world.body.position = pose[:2]
        world.body.angle = pose[2]
        world.space.reindex_shapes_for_body(world.body)
        laser = world.sense().laser
        for k in range(181):
            a = pose[2] + math.radians(LASER_ANGLES_DEG[k])
            end = (pose[0] + LASER_RANGE * math.cos(a), pose[1] + LASER_RANGE * math.sin(a))
            q = world.space.segment_query_first(pose[:2], end, 0.0, flt)
            expected = LASER_RANGE if q is None else q.alpha * LASER_RANGE
            assert abs(laser[k] - expected) < 1e-6, (pose, k, laser[k], expected)


def test_noise_is_seeded_and_small(map1: RobotMap) -> None:
    c = RayCaster(map1.walls, map1.obstacles)
    clean = Sensors(c).read(3.0, 4.0, 0.0)
    a = Sensors(c, np.random.default_rng(5)).read(3.0, 4.0, 0.0)
    b = Sensors(c, np.random.default_rng(5)).read(3.0, 4.0, 0.0)
    assert np.array_equal(a.laser, b.laser) and np.array_equal(a.sonar, b.sonar)
    assert 0 < np.abs(a.laser - clean.laser).max() < 0.06
    assert a.laser.shape == (181,) and a.sonar.shape == (4,)


def test_sonars_look_backwards() -> None:
    # A wall 1 m behind the robot, nothing in front.
    c = RayCaster(np.array([[-1.0, -5.0, -1.0, 5.0]]), np.zeros((0, 3)))
    r = Sensors(c).read(0.0, 0.0, 0.0)
    assert np.all(r.laser == LASER_RANGE)
    # each cone's ray closest to straight back (2.5 or 22.5 degrees off) gives the nearest echo
    expected = 0.95 / np.cos(np.radians([2.5, 22.5, 22.5, 2.5]))
    assert np.allclose(r.sonar, expected, atol=1e-9)


def test_leader_is_visible(map1: RobotMap) -> None:
    task = next(t for t in map1.tasks if t.kind == "follow")
    world = World(map1, sensor_noise=False)
    world.reset(task, 0)
    lx, ly = world.leader.position
    x, y, th = world.pose
    bearing = math.degrees(math.atan2(ly - y, lx - x) - th)
    bearing = (bearing + 180) % 360 - 180
    k = int(round(bearing)) + 90
    assert 0 <= k < 181
    d = math.hypot(lx - x, ly - y)
    assert abs(world.sense().laser[k] - (d - 0.25)) < 0.05
