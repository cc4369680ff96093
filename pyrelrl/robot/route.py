"""Route tracking and the scripted teacher of the robot domain.

Every decision looks at the next point of a global route, ``ROUTE_LOOKAHEAD`` m ahead along
it: the grid planner's path for navigation (planned again when the robot strays), the
leader's trail for following. The teacher answers with the planner expert's discrete choice
for that point, and turns in place when the lane ahead is blocked.
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Mapping
from typing import Any, Protocol

import numpy as np

from pyrelrl.engine import Term
from pyrelrl.learn import RState
from pyrelrl.robot.experts import _densify, discrete_action
from pyrelrl.robot.maps import Task
from pyrelrl.robot.observation import Observation
from pyrelrl.robot.planner import GridPlanner
from pyrelrl.robot.state import Snapshot, snapshot, state_term

ROUTE_LOOKAHEAD = 0.6  # m, as the reference expert's pure pursuit
REPLAN_DEVIATION = 0.8  # m off the route => plan again (navigate)
BLOCKED_M = 0.45  # m: free_ahead(blocked) below this in rules.pl; the teacher never drives on
FRONT_HALF_DEG = 22.5  # half width of the front sector of rules.pl


class Route:
    """A polyline followed with a forward-only progress index; gives the route point."""

    def __init__(self, points: Iterable[tuple[float, float]], lookahead: float = ROUTE_LOOKAHEAD):
        self.path = _densify(np.asarray(list(points), dtype=float).reshape(-1, 2))
        self.lookahead = lookahead
        self.idx = 0
        self.progress_m = 0.0

    def extend(self, point: tuple[float, float]) -> None:
        """Append a point (the leader's new position) if it moved more than 5 cm."""
        last = self.path[-1]
        if math.hypot(point[0] - last[0], point[1] - last[1]) > 0.05:
            seg = np.vstack([self.path[-1:], np.asarray(point, dtype=float)[None]])
            self.path = np.vstack([self.path, _densify(seg)[1:]])

    def distances(self, x: float, y: float) -> np.ndarray:
        """Distance from (x, y) to each route point from the progress index on."""
        rest = self.path[self.idx :]
        return np.hypot(rest[:, 0] - x, rest[:, 1] - y)

    def update(self, x: float, y: float, dist: np.ndarray | None = None) -> tuple[float, float]:
        """Advance the index to the nearest point ahead and return the route point.

        ``dist``: :meth:`distances` from (x, y) if the caller has them already; the window,
        the point ahead and the deviation all read that one array.
        """
        p = self.path
        if dist is None:
            dist = self.distances(x, y)
        step = int(dist[:40].argmin())
        if step:
            q = p[self.idx : self.idx + step + 1]
            dq = q[1:] - q[:-1]  # np.diff
            self.progress_m += float(np.add.reduce(np.hypot(dq[:, 0], dq[:, 1])))
        self.idx += step
        rest = p[self.idx :]
        far = dist[step:] >= self.lookahead
        k = int(far.argmax())  # the first point far enough, if any
        q = rest[k] if far[k] else rest[-1]
        return (float(q[0]), float(q[1]))


class RouteTracker:
    """The route of one task: planned (navigate, re-planned when far off) or the leader's
    trail (follow). Call :meth:`update` once per decision."""

    def __init__(self, task: Task, planner: GridPlanner | None):
        self.task = task
        self.planner = planner
        if task.kind == "navigate":
            assert task.goal is not None and planner is not None
            self.route = Route(self._plan(task.start[:2]))
        else:
            self.route = Route([task.start[:2]])
        self.point = task.start[:2]
        self.progress_m = 0.0

    def _plan(self, start: tuple[float, float]) -> list[tuple[float, float]]:
        assert self.task.goal is not None and self.planner is not None
        path = self.planner.plan(start, self.task.goal)
        return path if path else [start, self.task.goal]

    def update(
        self, pose: tuple[float, float, float], leader: tuple[float, float] | None
    ) -> tuple[float, float]:
        x, y, _ = pose
        dist = None
        if self.task.kind == "navigate":
            dist = self.route.distances(x, y)
            if float(dist[dist.argmin()]) > REPLAN_DEVIATION:
                done = self.route.progress_m
                self.route = Route(self._plan((x, y)))
                self.route.progress_m = done
                dist = None
        elif leader is not None:
            self.route.extend(leader)
        self.point = self.route.update(x, y, dist)
        self.progress_m = self.route.progress_m
        return self.point


def observe(obs: Observation, tracker: RouteTracker) -> tuple[Snapshot, Term]:
    """Snapshot and state term of an :class:`Observation` (advances the route tracker)."""
    point = tracker.update(obs.pose, obs.leader)
    snap = snapshot(
        obs.pose, obs.laser, obs.place, obs.task, point, obs.leader, obs.leader_finished
    )
    return snap, state_term(snap, obs.landmarks)


def route_action(snap: Snapshot) -> str:
    """The scripted teacher's discrete action: pure pursuit on the route point (as the
    planner expert), backing off when the leader is too close, and never driving into a
    blocked lane (:func:`blocked_turn`)."""
    if snap.leader is not None and snap.leader[1] < 0.7:
        return "go_back"
    if snap.free[0] < BLOCKED_M:
        return blocked_turn(snap)
    err = math.radians(snap.route[0])
    if abs(err) > 0.9:
        return "turn_left" if err > 0 else "turn_right"
    v = 0.4 * (1.0 - 0.5 * abs(err) / 0.9)
    omega = 2.0 * v * math.sin(err) / max(snap.route[1], 1e-6)
    return discrete_action(v, min(max(omega, -1.0), 1.0))  # np.clip, minus its overhead


def blocked_turn(snap: Snapshot) -> str:
    """The teacher's answer when the lane ahead is blocked: turn in place (always safe for a
    round robot) towards the route point when it lies outside the front sector, otherwise
    away from the nearer side.

    The experts never reach a blocked lane, so the teacher is asked there; pure pursuit
    alone would answer go_forward whenever the route point is roughly ahead and push the
    robot into the wall end next to a door (the map2/map3 failures of issue 5).
    """
    a = snap.route[0] - 360.0 * round(snap.route[0] / 360.0)
    if a >= FRONT_HALF_DEG or a < -FRONT_HALF_DEG:  # rules.pl's front is [-22.5, 22.5)
        return "turn_left" if a > 0 else "turn_right"
    _, left, right = snap.free
    return "turn_right" if left < right else "turn_left"


class Snapshots(Protocol):
    """Anything that knows the snapshot of its current decision (the environment)."""

    snap: Snapshot | None


class RouteTeacher:
    """Scripted teacher: asked only when no r-action applies; answers with
    :func:`route_action` for the environment's current decision."""

    def __init__(self, env: Snapshots):
        self.env = env
        self.asked = 0

    def advise(
        self, kind: str, state: Any, rstate: RState, applicable: Mapping[int, list[Any]]
    ) -> str | None:
        if applicable:
            return None
        self.asked += 1
        assert self.env.snap is not None
        return route_action(self.env.snap)
