"""The toy grid environment that drives tests of the relational engine."""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

import numpy as np

from pyrelrl.engine import Term

MOVES = {"north": (0, 1), "south": (0, -1), "east": (1, 0), "west": (-1, 0)}


class GridEnv:
    """An N x N grid; reach the goal. -1 per step, +10 at the goal, 4N steps at most."""

    def __init__(self, n: int = 6, kinds: tuple[str, ...] = ("nav",)) -> None:
        self.n = n
        self.kinds = kinds
        self.max_steps = 4 * n
        self.rng = np.random.default_rng(0)
        self.pos = (0, 0)
        self.goal = (0, 0)
        self.t = 0

    def state(self) -> Term:
        return Term("grid", *self.pos, *self.goal, self.n)

    def reset(self, *, seed: int | None = None) -> tuple[Any, dict[str, Any]]:
        if seed is not None:
            self.rng = np.random.default_rng(seed)
        cells = self.rng.choice(self.n * self.n, size=2, replace=False)
        self.pos = divmod(int(cells[0]), self.n)
        self.goal = divmod(int(cells[1]), self.n)
        self.t = 0
        return self.state(), {"distance": self.distance()}

    def distance(self) -> int:
        return abs(self.pos[0] - self.goal[0]) + abs(self.pos[1] - self.goal[1])

    def step(self, actions: Mapping[str, Any]):
        action = actions[self.kinds[0]]
        dx, dy = MOVES[action.args[0]]
        x = min(self.n - 1, max(0, self.pos[0] + dx))
        y = min(self.n - 1, max(0, self.pos[1] + dy))
        self.pos = (x, y)
        self.t += 1
        reached = self.pos == self.goal
        reward = 10.0 if reached else -1.0
        truncated = not reached and self.t >= self.max_steps
        return self.state(), reward, reached, truncated, {"success": reached, "steps": self.t}


def expert_move(
    pos: tuple[int, int], goal: tuple[int, int], rng: np.random.Generator, noise: float = 0.0
) -> Term:
    """A scripted expert: close the x gap first, then y; with ``noise`` a random move."""
    if noise and rng.random() < noise:
        return Term("move", list(MOVES)[int(rng.integers(4))])
    if goal[0] != pos[0]:
        return Term("move", "east" if goal[0] > pos[0] else "west")
    return Term("move", "north" if goal[1] > pos[1] else "south")


class ExpertTeacher:
    """A scripted teacher: the noiseless expert, asked only when no r-action applies."""

    def __init__(self, env: GridEnv) -> None:
        self.env = env
        self.asked = 0

    def advise(self, kind, state, rstate, applicable):
        if applicable:
            return None
        self.asked += 1
        x, y, gx, gy, _ = state.args
        return expert_move((x, y), (gx, gy), np.random.default_rng(0))
