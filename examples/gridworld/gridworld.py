"""The grid world as a pyrelrl domain: the smallest complete one, and the template to copy.

The knowledge is in ``rules.pl`` beside this file (hand-written r-actions in
``fallback.pl``). This module holds what is the domain's own and not knowledge: the
simulator, a scripted expert (its demonstrations and a teacher) and :class:`GridSpec`, the
registry entry that tells the pipeline how to make them from a configuration
(``train.toml``). ``docs/new-domain.md`` walks through it. From the repository root,
without installing anything::

    export PYRELRL_DOMAINS=examples/gridworld/gridworld.py:SPEC
    scripts/run pyrelrl train gridworld --out runs/grid
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from pyrelrl.engine import Term
from pyrelrl.learn import Frame, RunConfig, RunContext, evaluate
from pyrelrl.learn.seeding import Demonstrations, Transition
from pyrelrl.registry import DomainSpec

MOVES = {"north": (0, 1), "south": (0, -1), "east": (1, 0), "west": (-1, 0)}


class GridEnv:
    """An N x N grid; reach the goal. -1 per step, +10 at the goal, 4N steps at most.

    The state term is ``grid(X, Y, GX, GY, N)`` (what ``rules.pl`` reads). ``kinds`` is the
    one kind whose r-actions move the agent. ``reset(options={"start": (pos, goal)})``
    starts from given cells, for evaluations from fixed starts.
    """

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

    def reset(
        self, *, seed: int | None = None, options: dict[str, Any] | None = None
    ) -> tuple[Term, dict[str, Any]]:
        if seed is not None:
            self.rng = np.random.default_rng(seed)
        start = (options or {}).get("start")
        if start is not None:
            self.pos, self.goal = tuple(start[0]), tuple(start[1])
        else:
            cells = self.rng.choice(self.n * self.n, size=2, replace=False)
            self.pos = divmod(int(cells[0]), self.n)
            self.goal = divmod(int(cells[1]), self.n)
        self.t = 0
        # An episode that ends before its first step (no r-action applies) reports this.
        return self.state(), {"success": False}

    def distance(self) -> int:
        return abs(self.pos[0] - self.goal[0]) + abs(self.pos[1] - self.goal[1])

    def step(self, actions: Mapping[str, Any]) -> tuple[Term, float, bool, bool, dict[str, Any]]:
        dx, dy = MOVES[actions[self.kinds[0]].args[0]]
        x = min(self.n - 1, max(0, self.pos[0] + dx))
        y = min(self.n - 1, max(0, self.pos[1] + dy))
        self.pos = (x, y)
        self.t += 1
        reached = self.pos == self.goal
        reward = 10.0 if reached else -1.0
        truncated = not reached and self.t >= self.max_steps
        return self.state(), reward, reached, truncated, {"success": reached}


def expert_move(
    pos: tuple[int, int],
    goal: tuple[int, int],
    rng: np.random.Generator | None = None,
    noise: float = 0.0,
) -> Term:
    """The scripted expert: close the x gap first, then y; with ``noise`` (and ``rng``) that
    share of its moves is random."""
    if noise and rng is not None and rng.random() < noise:
        return Term("move", list(MOVES)[int(rng.integers(4))])
    if goal[0] != pos[0]:
        return Term("move", "east" if goal[0] > pos[0] else "west")
    return Term("move", "north" if goal[1] > pos[1] else "south")


class ExpertTeacher:
    """The noiseless expert as a teacher: asked only where no r-action applies (exploration,
    and training with ``training.teacher``); its answer is induced as a new r-action."""

    def __init__(self, env: GridEnv) -> None:
        self.env = env  # a teacher may need the simulator; this one reads the state term
        self.asked = 0

    def advise(
        self, kind: str, state: Term, rstate: Any, applicable: Mapping[int, list[Any]]
    ) -> Term | None:
        if applicable:
            return None
        self.asked += 1
        x, y, gx, gy, _ = state.args
        return expert_move((x, y), (gx, gy))


def expert_episodes(n: int, env: GridEnv, noise: float, seed: int) -> Demonstrations:
    """``n`` episodes of the scripted expert on ``env``: frames for cloning, transitions for
    seeding (``noise``: the share of random moves)."""
    demos = Demonstrations(sources=[f"scripted expert, noise {noise}, seed {seed}"])
    for e in range(n):
        rng = np.random.default_rng([seed, e])
        state, _ = env.reset(seed=seed * 1000 + e)
        episode = []
        for i in range(env.max_steps):
            actions = dict.fromkeys(env.kinds, expert_move(env.pos, env.goal, rng, noise))
            demos.frames.append(Frame(state, actions, f"expert episode {e}", i, "scripted"))
            nxt, reward, done, truncated, _ = env.step(actions)
            episode.append(Transition(state, actions, reward, nxt, done))
            state = nxt
            if done or truncated:
                break
        demos.episodes.append(episode)
    return demos


# -- the registry entry: the configuration sections and how to make everything from them --


@dataclass(frozen=True)
class Environment:
    """``[environment]``: the board and the kind learned on it."""

    size: int = field(default=6, metadata={"min": 2})
    kind: str = field(default="nav", metadata={"choices": ("nav", "navp")})


@dataclass(frozen=True)
class Experts:
    """``[demonstrations]``: the scripted expert's episodes for cloning and seeding."""

    episodes: int = field(default=20, metadata={"min": 0})
    noise: float = field(default=0.0, metadata={"min": 0.0, "max": 1.0})
    seed: int = 100


@dataclass(frozen=True)
class Transfer:
    """``[transfer]``: after training, the greedy policy on other board sizes without
    relearning (reported in ``policy.json``)."""

    sizes: tuple[int, ...] = ()
    episodes: int = field(default=100, metadata={"min": 1})
    seed: int = 1


class GridSpec(DomainSpec):
    name = "gridworld"
    description = "reach a goal cell on an N x N grid (the template domain)"
    sections = {"environment": Environment, "demonstrations": Experts, "transfer": Transfer}
    success_key = "success"

    def folder(self) -> Path:
        return Path(__file__).resolve().parent

    def make_env(self, config: RunConfig) -> GridEnv:
        env: Environment = config.section("environment")
        return GridEnv(env.size, (env.kind,))

    def demonstrations(self, config: RunConfig, out: Path, *, progress: bool) -> Demonstrations:
        ex: Experts = config.section("demonstrations")
        return expert_episodes(ex.episodes, self.make_env(config), ex.noise, ex.seed)

    def teacher(self, env: Any, config: RunConfig) -> ExpertTeacher:
        return ExpertTeacher(env)

    def sample_states(self, kind: str, n: int, seed: int) -> list[Any]:
        env = GridEnv(kinds=(kind,))
        return [env.reset(seed=seed * 100_000 + i)[0] for i in range(n)]

    def finish(self, ctx: RunContext) -> dict[str, Any]:
        tr: Transfer = ctx.config.section("transfer")
        kinds = ctx.policy.kinds
        figures = {
            f"{n}x{n}": evaluate(
                GridEnv(n, kinds), ctx.policy, episodes=tr.episodes, seed=tr.seed
            ).summary()
            for n in tr.sizes
        }
        return {"transfer": figures} if figures else {}


SPEC = GridSpec()
