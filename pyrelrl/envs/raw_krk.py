"""``pyrelrl/KRKRaw-v0``: KRK with primitive moves, for deep-RL baselines.

The same game, defence and rewards as the relational view (:class:`pyrelrl.krk.relational.
KRKEnv`, made by the KRK registry entry from ``domains/krk/train.toml`` with the board size
as keyword), without the abstraction: the observation is the three pieces' squares (white
king, white rook, black king; file and rank each, 0-based), and the action a fixed index over
every (piece, from, to) move the board's geometry allows (king steps and rook lines from
every square), the legal ones masked. No revisit rule, no fallback, no r-action: what a
user of a deep-RL library would start from.
"""

from __future__ import annotations

from typing import Any

import numpy as np
from gymnasium import spaces

from pyrelrl import registry
from pyrelrl.envs.configs import domain_config
from pyrelrl.envs.masked import MaskedEnv
from pyrelrl.krk.board import KING_STEPS, ROOK_DIRS, Move, Position
from pyrelrl.krk.relational import KIND, KRKEnv, move_term


def all_moves(n: int) -> list[Move]:
    """Every (piece, from, to) of an n x n board: king steps, then rook lines."""
    squares = [(f, r) for f in range(n) for r in range(n)]
    inside = range(n)
    moves = [
        Move("king", s, (s[0] + df, s[1] + dr))
        for s in squares
        for df, dr in KING_STEPS
        if s[0] + df in inside and s[1] + dr in inside
    ]
    for s in squares:
        for df, dr in ROOK_DIRS:
            f, r = s[0] + df, s[1] + dr
            while f in inside and r in inside:
                moves.append(Move("rook", s, (f, r)))
                f, r = f + df, r + dr
    return moves


class KRKRawEnv(MaskedEnv):
    """KRK for white against the configured defence, primitive moves (module docstring)."""

    def __init__(self, size: int = 8) -> None:
        config = domain_config("krk", {"environment.size": size})
        env = registry.get("krk").make_env(config)
        assert isinstance(env, KRKEnv)
        self.env: KRKEnv = env
        self.n: int = env.n
        self.moves: list[Move] = all_moves(self.n)
        self._index: dict[Move, int] = {m: i for i, m in enumerate(self.moves)}
        super().__init__(len(self.moves))
        self.illegal_reward = env.rewards.fail
        self.observation_space = spaces.MultiDiscrete([self.n] * 6)

    def _obs(self, pos: Position | None) -> np.ndarray:
        if pos is None:
            return np.zeros(6, dtype=np.int64)
        return np.array([*pos.wk, *pos.wr, *pos.bk], dtype=np.int64)

    def _legal(self) -> None:
        self.mask[:] = 0
        for move in self.env.game.white_moves():
            self.mask[self._index[move]] = 1

    def reset(
        self, *, seed: int | None = None, options: dict[str, Any] | None = None
    ) -> tuple[np.ndarray, dict[str, Any]]:
        """A won position (``options["start"]``, a white-to-move Position, when given),
        drawn with ``seed`` as the relational view draws it."""
        super().reset(seed=seed)
        episode_seed = int(self.np_random.integers(2**31)) if seed is None else seed
        _, info = self.env.reset(seed=episode_seed, options=options)
        self._legal()
        return self._obs(self.env.game.position), {**info, **self.mask_info()}

    def step(self, action: Any) -> tuple[np.ndarray, float, bool, bool, dict[str, Any]]:
        position = self.env.game.position
        if not self.legal(action):
            return self.illegal(self._obs(position))
        move = self.moves[int(action)]
        _, reward, terminated, truncated, info = self.env.step({KIND: move_term(move)})
        if terminated:
            self.mask[:] = 0
            return self._obs(None), float(reward), True, truncated, {**info, **self.mask_info()}
        self._legal()
        obs = self._obs(self.env.game.position)
        return obs, float(reward), False, truncated, {**info, **self.mask_info()}
