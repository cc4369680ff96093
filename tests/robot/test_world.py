"""Physics: clearance against walls, hits, stuck and tunnelling detection, the leader."""

from __future__ import annotations

import math

from pyrelrl.robot.maps import RobotMap, Task
from pyrelrl.robot.world import CONTROL_HZ, DISCRETE_COMMANDS, World


def test_pushing_into_a_wall_keeps_clearance(map1: RobotMap) -> None:
    # Facing the outer wall y = 0 from 1 m away, at an angle, full speed for 10 s.
    world = World(map1)
    for heading in (-90.0, -60.0, -30.0):
        world.reset(Task("navigate", (10.0, 1.0, heading), (10.0, 2.0)), 0)
        hits = 0
        min_clear = math.inf
        for _ in range(10 * CONTROL_HZ):
            info = world.step(0.6, 0.0)
            hits += info.hit
            min_clear = min(min_clear, world.clearance())
        assert hits > 0
        assert min_clear > -0.01, (heading, min_clear)  # surface-to-surface, 0.24 m from centre
        assert world.pose[1] >= 0.05 + 0.24


def test_free_driving_is_exact(map1: RobotMap) -> None:
    world = World(map1)
    world.reset(Task("navigate", (2.0, 4.0, 0.0), (5.0, 4.0)), 0)
    for _ in range(20):
        info = world.step(0.3, 0.0)
        assert not info.hit
    x, y, th = world.pose
    assert abs(x - (2.0 + 0.3 * 2.0)) < 0.02 and abs(y - 4.0) < 1e-6 and abs(th) < 1e-9
    for _ in range(10):
        world.step(*DISCRETE_COMMANDS["turn_left"])
    assert abs(world.pose[2] - 0.8) < 0.02
    assert world.time_s == 3.0


def test_stuck_and_tunnelling(map1: RobotMap) -> None:
    world = World(map1)
    world.reset(Task("navigate", (10.0, 0.4, -90.0), (10.0, 2.0)), 0)
    stuck = [world.step(0.4, 0.0).stuck for _ in range(40)]
    assert not stuck[0] and stuck[-1]
    world.reset(Task("navigate", (10.0, 1.0, 0.0), (10.0, 2.0)), 0)
    assert not world.step(0.0, 0.0).broken
    world.body.position = (10.0, 3.4)  # teleported through the wall y = 3
    assert world.step(0.0, 0.0).broken
    world.reset(Task("navigate", (10.0, 1.0, 0.0), (10.0, 2.0)), 0)
    world.body.position = (-3.0, 2.0)
    assert world.step(0.0, 0.0).broken


def test_leader_moves_along_its_path_and_waits(map1: RobotMap) -> None:
    task = Task("follow", (1.0, 4.0, 0.0), leader=((2.0, 4.0), (5.0, 4.0)))
    world = World(map1)
    world.reset(task, 0)
    for _ in range(10):
        world.step(0.3, 0.0)  # keep up: the leader walks at 0.3 m/s too
    assert abs(world.leader.position[0] - 2.3) < 0.02
    for _ in range(30):
        world.step(0.0, 0.0)  # fall behind: the leader pauses at 1.8 m
    lx = world.leader.position[0]
    assert lx - world.pose[0] < 1.9
    for _ in range(10):
        world.step(0.0, 0.0)
    assert world.leader.position[0] == lx and not world.leader.finished
