"""Run one task with any controller and score it."""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np

from pyrelrl.robot.maps import RobotMap, Task
from pyrelrl.robot.metrics import path_error, proximity_penalty, resample
from pyrelrl.robot.observation import Observation
from pyrelrl.robot.places import PlaceClassifier
from pyrelrl.robot.planner import GridPlanner
from pyrelrl.robot.world import CONTROL_HZ, LEADER_SPEED, World

GOAL_RADIUS = 0.5
FOLLOW_LOST_M = 2.5  # follow fails once the leader is farther than this (after the grace period)
FOLLOW_GRACE_S = 2.0
FOLLOW_END_M = 1.6  # at the end the follower must be this close to the leader


@dataclass
class StepRecord:
    """One decision: what was seen, what was commanded, what happened."""

    obs: Observation
    v: float
    omega: float
    hit: bool
    penalty: float


@dataclass
class RunResult:
    """Outcome and metrics of one episode."""

    success: bool
    reason: str  # goal | leader_end | timeout | lost | stuck | broken
    steps: int
    time_s: float
    hits: int  # contact onsets (a long scrape counts once)
    hit_steps: int
    penalty: float
    path: np.ndarray
    path_error: float | None
    reference: np.ndarray | None
    records: list[StepRecord] = field(default_factory=list, repr=False)


def reference_path(world: World, task: Task, planner: GridPlanner | None = None) -> np.ndarray:
    """The planner's path (navigate) or the leader's path (follow)."""
    if task.kind == "follow":
        assert task.leader is not None
        return np.asarray(task.leader, dtype=float)
    assert task.goal is not None
    planner = planner or GridPlanner(world.map)
    p = planner.plan(task.start[:2], task.goal)
    return np.asarray(p if p else [task.start[:2], task.goal], dtype=float)


def leader_route_score(robot_map: RobotMap, task: Task) -> tuple[float, float]:
    """(proximity penalty, time in s) of a robot centre driven exactly along the leader's
    route at the leader's speed, one sample per control step.

    A follower that keeps to the route and the pace cannot score much better: in a corridor
    every step on the route costs what it costs the leader.
    """
    assert task.leader is not None
    route = np.asarray(task.leader, dtype=float)
    length = float(np.hypot(*np.diff(route, axis=0).T).sum())
    steps = max(1, round(length / LEADER_SPEED * CONTROL_HZ))
    clear = robot_map.clearance(resample(route, steps + 1)[1:])
    return float(sum(proximity_penalty(float(c)) for c in clear)), steps / CONTROL_HZ


def run_task(
    world: World,
    task: Task,
    controller: Callable[[Observation], tuple[float, float]],
    seed: int = 0,
    max_steps: int = 1500,
    place_classifier: PlaceClassifier | None = None,
    keep_records: bool = False,
    reference: np.ndarray | None = None,
    stop_when_stuck: bool = True,
) -> RunResult:
    """Reset ``world`` to ``task`` and drive it with ``controller`` until done."""
    world.reset(task, seed)
    path = [world.pose[:2]]
    hits = hit_steps = 0
    penalty = 0.0
    was_hit = False
    reason = "timeout"
    success = False
    records: list[StepRecord] = []
    for k in range(max_steps):
        reading = world.sense()
        leader = world.leader.position if world.leader is not None else None
        obs = Observation(
            k,
            world.time_s,
            world.pose,
            reading.laser,
            reading.sonar,
            task,
            leader,
            world.leader.finished if world.leader is not None else False,
            place_classifier,
        )
        v, omega = controller(obs)
        if getattr(controller, "quit", False):  # a person ended it, or nobody could answer
            reason = getattr(controller, "quit_reason", "ended")
            break
        info = world.step(float(v), float(omega))
        x, y, _ = world.pose
        path.append((x, y))
        hit_steps += info.hit
        hits += info.hit and not was_hit
        was_hit = info.hit
        centre_dist = world.clearance() + 0.25
        p = proximity_penalty(centre_dist)
        penalty += p
        if keep_records:
            records.append(StepRecord(obs, float(v), float(omega), info.hit, p))
        if info.broken:
            reason = "broken"
            break
        if task.kind == "navigate":
            gx, gy = task.target
            if math.hypot(gx - x, gy - y) <= GOAL_RADIUS:
                success, reason = True, "goal"
                break
        else:
            assert world.leader is not None
            lx, ly = world.leader.position
            gap = math.hypot(lx - x, ly - y)
            if world.time_s > FOLLOW_GRACE_S and gap > FOLLOW_LOST_M:
                reason = "lost"
                break
            if world.leader.finished and gap <= FOLLOW_END_M:
                success, reason = True, "leader_end"
                break
        if info.stuck and stop_when_stuck:
            reason = "stuck"
            break
    if reference is None:
        reference = reference_path(world, task)
    arr = np.asarray(path, dtype=float)
    err = path_error(arr, reference) if len(reference) > 1 else None
    return RunResult(
        success,
        reason,
        world.steps,
        world.time_s,
        int(hits),
        int(hit_steps),
        penalty,
        arr,
        err,
        reference,
        records,
    )
