"""The Blocks World's registry entry: its configuration sections and how the pipeline makes
the environment, the expert's demonstrations, the teacher, sampled states and evaluations
from a configuration (``domains/blocks/train.toml``)."""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from pyrelrl.blocks.env import BlocksEnv, random_configuration, state_term
from pyrelrl.blocks.experts import ExpertTeacher, expert_episodes, expert_steps
from pyrelrl.learn import Policy, RunConfig, RunContext, episode_seed, evaluate
from pyrelrl.learn.seeding import Demonstrations
from pyrelrl.registry import DomainSpec

KIND = "stack"
MIN_BLOCKS, MAX_BLOCKS = 3, 10


@dataclass(frozen=True)
class Environment:
    """``[environment]``: how many blocks, and the episode limit per block."""

    blocks: int = field(default=4, metadata={"min": MIN_BLOCKS, "max": MAX_BLOCKS})
    steps_per_block: int = field(default=4, metadata={"min": 1})
    """An episode ends unsolved after ``steps_per_block * blocks`` moves."""


@dataclass(frozen=True)
class Experts:
    """``[demonstrations]``: the scripted expert's episodes for cloning and seeding."""

    episodes: int = field(default=20, metadata={"min": 0})
    noise: float = field(default=0.0, metadata={"min": 0.0, "max": 1.0})
    """The share of the expert's moves that are uniformly random legal moves."""
    seed: int = 100


@dataclass(frozen=True)
class Transfer:
    """``[transfer]``: after training, the greedy policy on other numbers of blocks without
    relearning (reported in ``policy.json``)."""

    blocks: tuple[int, ...] = ()
    episodes: int = field(default=100, metadata={"min": 1})
    seed: int = 1


def env_for(config: RunConfig, blocks: int | None = None) -> BlocksEnv:
    """The environment of ``config``, with another number of blocks if given."""
    env: Environment = config.section("environment")
    return BlocksEnv(env.blocks if blocks is None else blocks, (KIND,), env.steps_per_block)


def greedy_figures(
    env: BlocksEnv, policy: Policy, *, episodes: int, seed: int, progress: bool = False
) -> dict[str, Any]:
    """The greedy policy's mean success and steps on ``env``, beside the noiseless expert's
    steps from the same starts (episode ``j`` starts from ``reset(seed=episode_seed(seed,
    j))``, as :func:`pyrelrl.learn.evaluate` plays it)."""
    ev = evaluate(env, policy, episodes=episodes, seed=seed, progress=progress)
    expert = BlocksEnv(env.n, env.kinds, env.max_steps // env.n)
    steps = [expert_steps(expert, episode_seed(seed, j)) for j in range(episodes)]
    solved = [r["steps"] for r in ev.rows if r.get("success")]
    return {
        **ev.summary(),
        "blocks": env.n,
        "expert_steps": float(np.mean(steps)),
        "worst_steps": max(solved) if solved else None,
    }


class BlocksSpec(DomainSpec):
    name = "blocks"
    description = "Blocks World: stack 3 to 10 blocks into the one tower 1..N"
    sections = {"environment": Environment, "demonstrations": Experts, "transfer": Transfer}
    success_key = "success"

    def example_queries(self) -> list[str]:
        """Four blocks, 2 on 1 and 4 on 3: the r-state, the r-actions on offer with their
        moves, and the policy's choice."""
        s = "S = blocks([table, 1, table, 3])"
        return [
            f"{s}, relrl:rstate(blocks, stack, S, RS).",
            f"{s}, relrl:applicable(blocks, stack, S, Actions).",
            f"{s}, relrl:best_action(blocks, stack, S, Id, Moves).",
        ]

    def make_env(self, config: RunConfig) -> BlocksEnv:
        return env_for(config)

    def demonstrations(self, config: RunConfig, out: Path, *, progress: bool) -> Demonstrations:
        ex: Experts = config.section("demonstrations")
        return expert_episodes(ex.episodes, self.make_env(config), ex.noise, ex.seed)

    def teacher(self, env: Any, config: RunConfig) -> ExpertTeacher:
        return ExpertTeacher()

    def sample_states(self, kind: str, n: int, seed: int) -> list[Any]:
        """``n`` random configurations of 3 to 6 blocks in turn (the goal included: its
        features must have values too)."""
        rng = np.random.default_rng(seed)
        states = [state_term(random_configuration(3 + i % 4, rng)) for i in range(n - 1)]
        return [*states, state_term(("table", 1, 2, 3))] if n > 0 else []

    def evaluate(
        self, policy: Policy, config: RunConfig, *, episodes: int, seed: int, progress: bool
    ) -> dict[str, Any]:
        """Success rate and steps of the greedy policy on ``[environment] blocks`` blocks
        (``--set environment.blocks=6``), with the expert's steps from the same starts."""
        return greedy_figures(
            self.make_env(config), policy, episodes=episodes, seed=seed, progress=progress
        )

    def finish(self, ctx: RunContext) -> dict[str, Any]:
        tr: Transfer = ctx.config.section("transfer")
        figures = {
            f"{n} blocks": greedy_figures(
                env_for(ctx.config, n), ctx.policy, episodes=tr.episodes, seed=tr.seed
            )
            for n in tr.blocks
        }
        return {"transfer": figures} if figures else {}

    def demo(self, out: Path, *, seed: int) -> dict[str, Any]:
        from pyrelrl.blocks.demo import run_demo

        return run_demo(self, out, seed=seed)


SPEC = BlocksSpec()
