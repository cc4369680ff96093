"""``pyrelrl/FlightRaw-v0``: the flight with a continuous stick, for deep-RL baselines.

The same JSBSim aircraft, mission, turbulence, navigator and rewards as the relational view
(:class:`pyrelrl.flight.env.FlightEnv` with the shipped configuration's ``[environment]`` and
``[rewards]``, mission and turbulence as keywords), summed over the two controllers as the
relational view sums them. Observation: the navigator's continuous features
(:data:`pyrelrl.flight.navigation.FEATURE_NAMES`, unscaled: normalise them in the learner).
Action: the stick (X, Y) in [-1, 1]^2, mapped linearly onto the span of the chapter's stick
labels (X -0.15..0.15, Y 0.05..0.45), so the raw and the relational learner command the same
envelope of the aircraft; only the five-value discretisation is the relational one's.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

import gymnasium
import numpy as np
from gymnasium import spaces

from pyrelrl.envs.configs import domain_config
from pyrelrl.flight.env import FlightEnv
from pyrelrl.flight.navigation import FEATURE_NAMES
from pyrelrl.flight.sections import environment, kinds_of, mission_of, rewards
from pyrelrl.flight.terms import X_VALUES, Y_VALUES

STICK = "stick"
X_SPAN = (min(X_VALUES.values()), max(X_VALUES.values()))
Y_SPAN = (min(Y_VALUES.values()), max(Y_VALUES.values()))


class StickFlightEnv(FlightEnv):
    """:class:`FlightEnv` whose step takes ``{"stick": (X, Y)}`` instead of one labelled
    action per kind (everything else, rewards included, is the parent's)."""

    def stick(self, actions: Mapping[str, Any]) -> tuple[float, float]:
        x, y = actions[STICK]
        return float(x), float(y)


def _span(a: float, span: tuple[float, float]) -> float:
    lo, hi = span
    return lo + (min(1.0, max(-1.0, a)) + 1.0) / 2.0 * (hi - lo)


class FlightRawEnv(gymnasium.Env):
    """A mission flown with a continuous stick (module docstring)."""

    metadata = {"render_modes": []}

    def __init__(self, mission: str = "eight_goals", turbulence: int = 10) -> None:
        config = domain_config(
            "flight", {"environment.mission": mission, "environment.turbulence": turbulence}
        )
        env = environment(config)
        self.env = StickFlightEnv(
            mission_of(config),
            kinds_of(config),
            turbulence=env.turbulence,
            rewards=rewards(config),
            sim=env.sim(),
        )
        self.observation_space = spaces.Box(-np.inf, np.inf, (len(FEATURE_NAMES),), np.float32)
        self.action_space = spaces.Box(-1.0, 1.0, (2,), np.float32)

    def _obs(self) -> np.ndarray:
        f = self.env.features
        return np.array([f[name] for name in FEATURE_NAMES], dtype=np.float32)

    def reset(
        self, *, seed: int | None = None, options: dict[str, Any] | None = None
    ) -> tuple[np.ndarray, dict[str, Any]]:
        """The mission's start; the seed drives the turbulence, as in the relational view."""
        super().reset(seed=seed)
        episode_seed = int(self.np_random.integers(2**31)) if seed is None else seed
        _, info = self.env.reset(seed=episode_seed)
        return self._obs(), info

    def step(self, action: Any) -> tuple[np.ndarray, float, bool, bool, dict[str, Any]]:
        a = np.asarray(action, dtype=float).ravel()
        stick = (_span(float(a[0]), X_SPAN), _span(float(a[1]), Y_SPAN))
        _, reward, terminated, truncated, info = self.env.step({STICK: stick})
        total = float(sum(reward.values()))
        return self._obs(), total, terminated, truncated, info
