"""Scripted drivers: planner + pure pursuit for navigation, trail following for the leader.

Discrete label rule (:func:`discrete_action`): normalise the command by the reference speeds,
a = v / 0.4 m/s and b = omega / 1.0 rad/s; if |b| > |a| the action is a turn (turn_left for
omega > 0, turn_right otherwise), else go_forward for v >= 0 and go_back for v < 0. A stopped
robot (both zero) is labelled go_forward.
"""

from __future__ import annotations

import itertools
import math
from dataclasses import dataclass

import numpy as np

from pyrelrl.robot.maps import RobotMap, Task
from pyrelrl.robot.observation import Observation
from pyrelrl.robot.planner import GridPlanner

V_REF = 0.4
OMEGA_REF = 1.0


def discrete_action(v: float, omega: float) -> str:
    """Discrete label of a continuous command (rule in the module docstring)."""
    a, b = v / V_REF, omega / OMEGA_REF
    if abs(b) > abs(a):
        return "turn_left" if omega > 0 else "turn_right"
    return "go_back" if v < 0 else "go_forward"


@dataclass(frozen=True)
class DriverStyle:
    """Parameters that make one scripted driver better or worse than another."""

    v_max: float = 0.4
    omega_max: float = 1.0
    lookahead: float = 0.6
    turn_in_place: float = 0.9  # rad of heading error above which the robot stops and turns
    v_noise: float = 0.0  # std of Gaussian noise added to v (m/s)
    omega_noise: float = 0.0  # std of noise on omega (rad/s)
    follow_gap: float = 1.0  # m kept behind the leader


DRIVERS: dict[str, DriverStyle] = {
    "planner": DriverStyle(),
    "planner_slow": DriverStyle(v_max=0.25, lookahead=0.5),
    "planner_fast": DriverStyle(v_max=0.55, omega_max=1.3, lookahead=0.8, turn_in_place=1.2),
    "planner_noisy": DriverStyle(v_noise=0.06, omega_noise=0.3),
    # A poor expert for the mixed-quality experiments: its turn rate is mostly noise, so
    # many of its frames clone turns where the others drive on.
    "planner_erratic": DriverStyle(v_noise=0.1, omega_noise=1.2),
}


def _wrap(a: float) -> float:
    return (a + math.pi) % (2 * math.pi) - math.pi


def _densify(p: np.ndarray, spacing: float = 0.05) -> np.ndarray:
    """Insert points so that no two neighbours are farther apart than ``spacing``.

    Pure pursuit searches vertices; a long bare segment would let it pick a point behind.
    """
    if len(p) < 2:
        return p
    out = [p[:1]]
    for a, b in itertools.pairwise(p):
        n = max(1, int(np.ceil(np.hypot(*(b - a)) / spacing)))
        f = np.arange(1, n + 1)[:, None] / n
        out.append(a + f * (b - a))
    return np.vstack(out)


class PurePursuit:
    """Follows a polyline; remembers its progress so that it never jumps backwards."""

    def __init__(self, path: list[tuple[float, float]] | np.ndarray, style: DriverStyle):
        self.path = _densify(np.asarray(path, dtype=float).reshape(-1, 2))
        self.style = style
        self.idx = 0

    def extend(self, point: tuple[float, float]) -> None:
        seg = np.vstack([self.path[-1:], np.asarray(point, dtype=float)[None]])
        self.path = np.vstack([self.path, _densify(seg)[1:]])

    def deviation(self, x: float, y: float) -> float:
        d = np.hypot(self.path[:, 0] - x, self.path[:, 1] - y)
        return float(d[self.idx :].min())

    def command(self, pose: tuple[float, float, float], v_cap: float) -> tuple[float, float]:
        x, y, th = pose
        p = self.path
        window = p[self.idx : self.idx + 40]
        d = np.hypot(window[:, 0] - x, window[:, 1] - y)
        self.idx += int(np.argmin(d))
        rest = p[self.idx :]
        dr = np.hypot(rest[:, 0] - x, rest[:, 1] - y)
        far = np.flatnonzero(dr >= self.style.lookahead)
        tx, ty = rest[far[0]] if len(far) else rest[-1]
        err = _wrap(math.atan2(ty - y, tx - x) - th)
        s = self.style
        if abs(err) > s.turn_in_place:
            return 0.0, math.copysign(s.omega_max, err)
        dist = max(math.hypot(tx - x, ty - y), 1e-6)
        v = min(s.v_max, v_cap) * (1.0 - 0.5 * abs(err) / s.turn_in_place)
        omega = 2.0 * v * math.sin(err) / dist
        return v, float(np.clip(omega, -s.omega_max, s.omega_max))


class PlannerExpert:
    """Navigates to the goal along an A* path, or follows the leader's trail at ~1 m."""

    def __init__(
        self,
        robot_map: RobotMap,
        task: Task,
        style: DriverStyle | str = "planner",
        seed: int = 0,
        planner: GridPlanner | None = None,
    ):
        self.style = DRIVERS[style] if isinstance(style, str) else style
        self.task = task
        self.planner = planner or GridPlanner(robot_map)
        self.rng = np.random.default_rng(seed)
        start = task.start[:2]
        if task.kind == "navigate":
            assert task.goal is not None
            path = self.planner.plan(start, task.goal)
            self.pursuit = PurePursuit(path if path else [start, task.goal], self.style)
        else:
            self.pursuit = PurePursuit([start], self.style)

    def __call__(self, obs: Observation) -> tuple[float, float]:
        x, y, _ = obs.pose
        s = self.style
        if self.task.kind == "navigate":
            gx, gy = self.task.target
            dgoal = math.hypot(gx - x, gy - y)
            if dgoal < 0.2:
                return 0.0, 0.0
            if self.pursuit.deviation(x, y) > 0.8:
                path = self.planner.plan((x, y), (gx, gy))
                if path:
                    self.pursuit = PurePursuit(path, s)
            v, w = self.pursuit.command(obs.pose, v_cap=0.15 + 0.6 * dgoal)
        else:
            assert obs.leader is not None
            lx, ly = obs.leader
            last = self.pursuit.path[-1]
            if math.hypot(lx - last[0], ly - last[1]) > 0.05:
                self.pursuit.extend((lx, ly))
            gap = math.hypot(lx - x, ly - y)
            if gap < s.follow_gap - 0.3:
                return -0.1, 0.0  # the leader came too close: back off a little
            v_cap = float(np.clip(0.8 * (gap - s.follow_gap), 0.0, s.v_max))
            if v_cap <= 0.0:
                return 0.0, 0.0
            v, w = self.pursuit.command(obs.pose, v_cap=v_cap)
        if s.v_noise or s.omega_noise:
            v += float(self.rng.normal(0.0, s.v_noise)) if v else 0.0
            w += float(self.rng.normal(0.0, s.omega_noise))
        return v, w


def make_driver(
    name: str, robot_map: RobotMap, task: Task, seed: int = 0, planner: GridPlanner | None = None
) -> PlannerExpert:
    """A scripted driver by name (see :data:`DRIVERS`)."""
    if name not in DRIVERS:
        raise KeyError(f"unknown driver {name!r}; known: {sorted(DRIVERS)}")
    return PlannerExpert(robot_map, task, DRIVERS[name], seed, planner)
