"""``pyrelrl/RobotRaw-v0``: the robot with continuous wheel commands, for deep-RL baselines.

The same pymunk world, sensors, tasks and rewards as the relational views
(:class:`pyrelrl.robot.env.RobotEnv` made by the robot registry entry from the shipped
``navigate`` or ``follow`` configuration, map as keyword; its ``step_command`` is what the
continuous mode drives). Observation: the 181 laser and 4 sonar ranges (m), then the target
in the robot's frame: distance (m), sine and cosine of its bearing (the goal when navigating,
the leader when following). No route, no planner, no landmark: what the relational features
are made of is left to the network. Action: (v, omega) in [-1, 1]^2, scaled to the world's
limits (``V_MAX`` m/s, ``OMEGA_MAX`` rad/s).
"""

from __future__ import annotations

import math
from typing import Any

import gymnasium
import numpy as np
from gymnasium import spaces

from pyrelrl import registry
from pyrelrl.envs.configs import domain_config
from pyrelrl.envs.relational import robot_config
from pyrelrl.robot.env import RobotEnv
from pyrelrl.robot.sensors import LASER_RANGE, LASER_RAYS, SONAR_RANGE
from pyrelrl.robot.world import OMEGA_MAX, V_MAX

SONARS = 4
TARGET = 3


class RobotRawEnv(gymnasium.Env):
    """One task of the map per episode, driven by wheel commands (module docstring)."""

    metadata = {"render_modes": []}

    def __init__(self, map: str = "map1", task: str = "navigate") -> None:
        if task not in ("navigate", "follow"):
            raise ValueError(f"task must be navigate or follow, not {task!r}")
        config = domain_config("robot", {"environment.map": map}, robot_config(task))
        env = registry.get("robot").make_env(config)
        assert isinstance(env, RobotEnv)
        self.env = env
        far = max(LASER_RANGE, SONAR_RANGE)
        n = LASER_RAYS + SONARS
        low = np.array([0.0] * n + [0.0, -1.0, -1.0], dtype=np.float32)
        diagonal = math.hypot(*env.map.size)  # no target is farther inside the map
        high = np.array([far] * n + [diagonal, 1.0, 1.0], dtype=np.float32)
        self._low, self._high = low, high
        self.observation_space = spaces.Box(low, high, dtype=np.float32)
        self.action_space = spaces.Box(-1.0, 1.0, (2,), np.float32)

    def _obs(self) -> np.ndarray:
        o = self.env.obs
        assert o is not None
        x, y, th = o.pose
        tx, ty = o.leader if o.task.kind == "follow" and o.leader is not None else o.task.target
        bearing = math.atan2(ty - y, tx - x) - th
        target = [math.hypot(tx - x, ty - y), math.sin(bearing), math.cos(bearing)]
        obs = np.concatenate([o.laser, o.sonar, target]).astype(np.float32)
        return np.clip(obs, self._low, self._high)

    def reset(
        self, *, seed: int | None = None, options: dict[str, Any] | None = None
    ) -> tuple[np.ndarray, dict[str, Any]]:
        """A task of the map chosen by ``seed`` as in the relational view (or
        ``options["start"]``, a task index); the seed also drives the sensor noise."""
        super().reset(seed=seed)
        episode_seed = int(self.np_random.integers(2**31)) if seed is None else seed
        _, info = self.env.reset(seed=episode_seed, options=options)
        return self._obs(), info

    def step(self, action: Any) -> tuple[np.ndarray, float, bool, bool, dict[str, Any]]:
        a = np.clip(np.asarray(action, dtype=float).ravel(), -1.0, 1.0)
        _, reward, terminated, truncated, info = self.env.step_command(
            float(a[0]) * V_MAX, float(a[1]) * OMEGA_MAX
        )
        return self._obs(), reward, terminated, truncated, info
