"""What the masked raw twins share: one flat legal-action mask, in both of its forms."""

from __future__ import annotations

from typing import Any

import gymnasium
import numpy as np


class MaskedEnv(gymnasium.Env):
    """A ``Discrete``-action env whose legal actions are ``self.mask`` (int8, 1 = legal):
    ``info["action_mask"]`` (int8, for ``Discrete.sample(mask=...)``) and
    :meth:`action_masks` (bool, for sb3-contrib's MaskablePPO). An illegal action ends the
    episode with ``illegal_reward`` and ``info["invalid_action"] = True``."""

    metadata = {"render_modes": []}
    illegal_reward = -10.0

    def __init__(self, actions: int) -> None:
        self.action_space = gymnasium.spaces.Discrete(actions)
        self.mask = np.zeros(actions, dtype=np.int8)

    def action_masks(self) -> np.ndarray:
        return self.mask.astype(bool)

    def mask_info(self) -> dict[str, Any]:
        return {"action_mask": self.mask.copy()}

    def legal(self, action: Any) -> bool:
        a = int(action)
        return 0 <= a < self.mask.size and bool(self.mask[a])

    def illegal(self, obs: np.ndarray) -> tuple[np.ndarray, float, bool, bool, dict[str, Any]]:
        """The step of an illegal action."""
        self.mask[:] = 0
        return obs, self.illegal_reward, True, False, {"invalid_action": True, **self.mask_info()}
