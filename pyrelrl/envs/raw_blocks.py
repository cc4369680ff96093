"""``pyrelrl/BlocksRaw-v0``: the Blocks World with primitive moves, for deep-RL baselines.

The same simulator and rewards as the relational view (:class:`pyrelrl.blocks.env.BlocksEnv`,
made by the Blocks registry entry from ``domains/blocks/train.toml`` with ``blocks`` as
keyword). Observation: what each block stands on (0 = the table, ``b`` = block ``b``,
``slots + 1`` = no such block). Action: ``block * (slots + 1) + destination`` over blocks
``0..slots-1`` (block ``i + 1``) and destinations 0 (the table) or ``b`` (block ``b``), the
legal moves masked. ``slots`` (default: ``blocks``) pads both to a larger world, so that one
network can be trained on 4 blocks and evaluated on 5 or 6 (``slots=6``), the transfer the
relational policy makes.
"""

from __future__ import annotations

from typing import Any

import numpy as np
from gymnasium import spaces

from pyrelrl import registry
from pyrelrl.blocks.env import TABLE, BlocksEnv, legal_moves
from pyrelrl.engine import Term
from pyrelrl.envs.configs import domain_config
from pyrelrl.envs.masked import MaskedEnv


class BlocksRawEnv(MaskedEnv):
    """Blocks World, primitive masked moves (module docstring)."""

    def __init__(self, blocks: int = 4, slots: int | None = None) -> None:
        config = domain_config("blocks", {"environment.blocks": blocks})
        env = registry.get("blocks").make_env(config)
        assert isinstance(env, BlocksEnv)
        self.env = env
        self.slots = blocks if slots is None else slots
        if self.slots < blocks:
            raise ValueError(f"slots ({self.slots}) below the number of blocks ({blocks})")
        self.width = self.slots + 1
        super().__init__(self.slots * self.width)
        self.observation_space = spaces.MultiDiscrete([self.slots + 2] * self.slots)

    def _support(self, s: Any) -> int:
        return 0 if s == TABLE else int(s)

    def _obs(self) -> np.ndarray:
        obs = np.full(self.slots, self.slots + 1, dtype=np.int64)
        obs[: self.env.n] = [self._support(s) for s in self.env.on]
        return obs

    def _legal(self) -> None:
        self.mask[:] = 0
        for block, to in legal_moves(self.env.on):
            self.mask[(block - 1) * self.width + self._support(to)] = 1

    def reset(
        self, *, seed: int | None = None, options: dict[str, Any] | None = None
    ) -> tuple[np.ndarray, dict[str, Any]]:
        """A random non-goal start drawn with ``seed`` as the relational view draws it (or
        ``options["start"]``, a tuple of supports)."""
        super().reset(seed=seed)
        episode_seed = int(self.np_random.integers(2**31)) if seed is None else seed
        _, info = self.env.reset(seed=episode_seed, options=options)
        self._legal()
        return self._obs(), {**info, **self.mask_info()}

    def step(self, action: Any) -> tuple[np.ndarray, float, bool, bool, dict[str, Any]]:
        if not self.legal(action):
            return self.illegal(self._obs())
        block, dest = divmod(int(action), self.width)
        to: Any = TABLE if dest == 0 else dest
        _, reward, terminated, truncated, info = self.env.step(
            {self.env.kinds[0]: Term("move", block + 1, to)}
        )
        if terminated or truncated:
            self.mask[:] = 0
        else:
            self._legal()
        return self._obs(), float(reward), terminated, truncated, {**info, **self.mask_info()}
