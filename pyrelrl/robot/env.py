"""The robot's relational environment and its rewards.

Rewards: +100 at the goal (navigate within 0.5 m; follow: leader finished and within 1.6 m),
-20 on touching anything (the episode then ends during training), and 0 otherwise as in the
chapter, *plus* (deviation, documented) a progress reward of ``PROGRESS_GAIN`` per metre
gained along the route and a step cost ``STEP_COST``: with the chapter's sparse reward alone
a tiny step cost lets the agent spin in place (docs/calibration.md, "Robot probe").
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from typing import Any

from pyrelrl.engine import Term
from pyrelrl.robot.maps import RobotMap
from pyrelrl.robot.observation import Observation
from pyrelrl.robot.places import PlaceClassifier, default_classifier
from pyrelrl.robot.planner import GridPlanner
from pyrelrl.robot.route import RouteTracker, observe
from pyrelrl.robot.run import FOLLOW_END_M, FOLLOW_GRACE_S, FOLLOW_LOST_M, GOAL_RADIUS
from pyrelrl.robot.state import Snapshot, task_kind
from pyrelrl.robot.world import DISCRETE_COMMANDS, World

PROGRESS_GAIN = 10.0  # reward per metre gained along the route (deviation, see docstring)
STEP_COST = 0.1  # reward per decision (deviation)
HIT_REWARD = -20.0
GOAL_REWARD = 100.0
MAX_STEPS = 1500


def progress_reward(before_m: float, after_m: float) -> float:
    """The shaping reward of one decision that moved the route progress from ``before_m``
    to ``after_m`` (also what the experts' transitions earn when Q is seeded)."""
    return PROGRESS_GAIN * (after_m - before_m) - STEP_COST


class RobotEnv:
    """A :class:`~pyrelrl.learn.loop.RelationalEnv` over :class:`World`: one task of the
    map per episode (chosen by the episode seed, or ``options={"start": task index}``), one
    decision per control step (10 Hz), discrete commands of :data:`DISCRETE_COMMANDS`."""

    def __init__(
        self,
        robot_map: RobotMap,
        kind: str = "navigate",
        *,
        classifier: PlaceClassifier | None = None,
        tasks: list[int] | None = None,
        max_steps: int = MAX_STEPS,
        end_on_hit: bool = True,
    ):
        self.map = robot_map
        self.kind = kind
        self.kinds: tuple[str, ...] = (kind,)
        self.task_kind = task_kind(kind)
        self.task_ids = (
            tasks
            if tasks is not None
            else [i for i, tk in enumerate(robot_map.tasks) if tk.kind == self.task_kind]
        )
        if not self.task_ids:
            raise ValueError(f"map {robot_map.name} has no {self.task_kind} task")
        self.world = World(robot_map)
        self.planner = GridPlanner(robot_map)
        self.classifier = classifier or default_classifier()
        self.max_steps = max_steps
        self.end_on_hit = end_on_hit
        self.snap: Snapshot | None = None
        self.obs: Observation | None = None

    def _observe(self) -> Term:
        w = self.world
        reading = w.sense()
        leader = w.leader.position if w.leader is not None else None
        assert self.task is not None
        self.obs = Observation(
            w.steps,
            w.time_s,
            w.pose,
            reading.laser,
            reading.sonar,
            self.task,
            leader,
            w.leader.finished if w.leader is not None else False,
            self.classifier,
        )
        self.snap, term = observe(self.obs, self.tracker)
        return term

    def reset(
        self, *, seed: int | None = None, options: dict[str, Any] | None = None
    ) -> tuple[Term, dict[str, Any]]:
        seed = 0 if seed is None else int(seed)
        start = (options or {}).get("start")
        if start is not None and start not in self.task_ids:
            raise ValueError(f"task {start} is not one of this environment's {self.task_ids}")
        self.task_index = self.task_ids[seed % len(self.task_ids)] if start is None else start
        self.task = self.map.tasks[self.task_index]
        self.world.reset(self.task, seed)
        self.tracker = RouteTracker(self.task, self.planner)
        self.was_hit = False
        return self._observe(), {"task": self.task_index}

    def step(self, actions: Mapping[str, Any]) -> tuple[Term, float, bool, bool, dict[str, Any]]:
        action = actions[self.kind]
        v, omega = DISCRETE_COMMANDS[str(action)]
        return self.step_command(v, omega)

    def step_command(
        self, v: float, omega: float
    ) -> tuple[Term, float, bool, bool, dict[str, Any]]:
        """Apply a continuous command for one control period."""
        before = self.tracker.progress_m
        info = self.world.step(v, omega)
        state = self._observe()
        reward = progress_reward(before, self.tracker.progress_m)
        out: dict[str, Any] = {"success": False, "task": self.task_index}
        terminated = False
        hit_onset = info.hit and not self.was_hit
        self.was_hit = info.hit
        if hit_onset:
            reward += HIT_REWARD
            terminated = self.end_on_hit
            out["reason"] = "hit"
        assert self.obs is not None
        x, y, _ = self.obs.pose  # the world's pose, read once by _observe
        if self.task.kind == "navigate":
            gx, gy = self.task.target
            if math.hypot(gx - x, gy - y) <= GOAL_RADIUS:
                reward += GOAL_REWARD
                terminated, out["success"], out["reason"] = True, True, "goal"
        else:
            assert self.world.leader is not None
            lx, ly = self.world.leader.position
            gap = math.hypot(lx - x, ly - y)
            if self.world.leader.finished and gap <= FOLLOW_END_M:
                reward += GOAL_REWARD
                terminated, out["success"], out["reason"] = True, True, "leader_end"
            elif self.world.time_s > FOLLOW_GRACE_S and gap > FOLLOW_LOST_M:
                reward += HIT_REWARD  # losing the leader ends the episode like a crash
                terminated, out["reason"] = True, "lost"
        if info.broken or info.stuck:
            reward += HIT_REWARD
            terminated, out["reason"] = True, "broken" if info.broken else "stuck"
        truncated = not terminated and self.world.steps >= self.max_steps
        if truncated:
            out["reason"] = "timeout"
        out["steps"] = self.world.steps
        return state, float(reward), terminated, truncated, out
