"""A Gymnasium environment over one kind of a relational domain, with an action mask.

Observation: the multi-hot vector of the r-state over the kind's declared feature values
(``feature_value/2``). Action: an index into the r-action ids of the kind that exist when the
environment is made (stable across episodes). ``info["action_mask"]`` marks the applicable
ones; a masked-out action is never replaced by another: it ends the episode with the
no-applicable-r-action penalty and ``info["invalid_action"] = True``. The chosen r-action's
ground instantiation is drawn uniformly, as in rQ-learning, so a deep-RL baseline sees the
same abstraction as the tabular learners.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from typing import Any

import gymnasium
import numpy as np
from gymnasium import spaces

from pyrelrl.engine import Term, Var, t
from pyrelrl.learn.domain import Domain
from pyrelrl.learn.loop import RelationalEnv, choose_instance


class RelationalGymEnv(gymnasium.Env):
    """Gymnasium ``Env`` for ``kind``; other kinds (if any) act through ``others``."""

    metadata = {"render_modes": []}

    def __init__(
        self,
        env: RelationalEnv,
        domain: Domain,
        kind: str,
        *,
        others: Mapping[str, Callable[[Any], Any]] | None = None,
        no_action_reward: float = -10.0,
    ) -> None:
        self.env = env
        self.domain = domain
        self.kind = kind
        self.others = dict(others or {})
        missing = set(env.kinds) - {kind} - set(self.others)
        if missing:
            raise ValueError(f"no controller given for kinds {sorted(missing)}")
        self.no_action_reward = no_action_reward
        self.vocab: list[Term] = []
        for feature in domain.features(kind):
            rows = domain.prolog.query_all(
                t("feature_value", feature, Var("V")), module=domain.module
            )
            if not rows:
                raise ValueError(f"feature {feature} of kind {kind} declares no feature_value/2")
            self.vocab += [Term(feature, r["V"]) for r in rows]
        self._index = {atom: i for i, atom in enumerate(self.vocab)}
        self.ids = domain.r_action_ids(kind)
        if not self.ids:
            raise ValueError(f"kind {kind} has no r-actions yet (clone traces first)")
        self.observation_space = spaces.MultiBinary(len(self.vocab))
        self.action_space = spaces.Discrete(len(self.ids))
        self._state: Any = None
        self._app: dict[int, list[Any]] = {}

    def _observe(self, state: Any) -> tuple[np.ndarray, dict[str, Any]]:
        rstate, self._app = self.domain.rstate_and_actions(self.kind, state)
        obs = np.zeros(len(self.vocab), dtype=np.int8)
        for atom in rstate:
            obs[self._index[atom]] = 1
        mask = np.array([i in self._app for i in self.ids], dtype=bool)
        return obs, {"action_mask": mask, "rstate": rstate}

    def reset(self, *, seed: int | None = None, options: dict | None = None):
        super().reset(seed=seed)
        self._state, info = self.env.reset(seed=seed)
        obs, extra = self._observe(self._state)
        return obs, {**info, **extra}

    def step(self, action: int):
        rid = self.ids[int(action)]
        if rid not in self._app:
            return (
                np.zeros(len(self.vocab), dtype=np.int8),
                self.no_action_reward,
                True,
                False,
                {"invalid_action": True, "action_mask": np.zeros(len(self.ids), bool)},
            )
        actions = {self.kind: choose_instance(self._app[rid], self.np_random)}
        for k, controller in self.others.items():
            actions[k] = controller(self._state)
        self._state, reward, terminated, truncated, info = self.env.step(actions)
        r = float(reward[self.kind] if isinstance(reward, Mapping) else reward)
        if terminated:
            return (
                np.zeros(len(self.vocab), dtype=np.int8),
                r,
                True,
                truncated,
                {**info, "action_mask": np.zeros(len(self.ids), dtype=bool)},
            )
        obs, extra = self._observe(self._state)
        if not extra["action_mask"].any():
            return obs, r + self.no_action_reward, True, truncated, {**info, **extra}
        return obs, r, False, truncated, {**info, **extra}
