"""KRK's registry entry: what the one pipeline needs to train, evaluate and check KRK.

The knowledge is ``domains/krk/rules.pl`` (and ``fallback.pl``, consulted after cloning);
the training configuration is ``domains/krk/train.toml``. This module only says how to make
the environment, the experts' demonstrations, the tablebase's ``quality`` seeding and KRK's
evaluation figures from a configuration.
"""

from __future__ import annotations

from functools import cache
from pathlib import Path
from typing import TYPE_CHECKING, Any

from pyrelrl.engine import Prolog
from pyrelrl.krk import relational
from pyrelrl.krk.demonstrations import krk_demonstrations
from pyrelrl.krk.evaluation import evaluate_on
from pyrelrl.krk.quality import QualityParams, QualitySeeding
from pyrelrl.krk.relational import CACHE_SIZE, KRKEnv, Rewards, krk_domain
from pyrelrl.krk.rollouts import Rollouts, improve_by_rollouts
from pyrelrl.krk.sections import Environment, Experts
from pyrelrl.krk.tablebase import Tablebase
from pyrelrl.learn import Domain, Policy, RunConfig
from pyrelrl.learn.seeding import Demonstrations, SeedingStrategy
from pyrelrl.registry import DomainSpec

if TYPE_CHECKING:
    from pyrelrl.learn.pipeline import RunContext


@cache
def tablebase(n: int) -> Tablebase:
    """The (cached) tablebase of the n x n board."""
    return Tablebase.load_or_build(n)


class KRKSpec(DomainSpec):
    """King and rook against king (see the module docstring)."""

    name = "krk"
    description = "king and rook against king: mate from won positions, 5x5 to 16x16"
    sections = {
        "environment": Environment,
        "demonstrations": Experts,
        "rewards": Rewards,
        "rollouts": Rollouts,
    }
    strategies = {"quality": QualityParams}
    success_key = "mate"

    def make_domain(
        self, *, prolog: Prolog | None = None, learned: Path | None = None, cache_size: int = 0
    ) -> Domain:
        return krk_domain(prolog=prolog, learned=learned, cache_size=cache_size or CACHE_SIZE)

    def example_queries(self) -> list[str]:
        """Ke6 Ra1 / ke8 (0-based squares, white to move): the r-state, the r-actions on
        offer with their moves, and the policy's choice."""
        s = "S = krk(8, sq(4,5), sq(0,0), sq(4,7))"
        return [
            f"{s}, relrl:rstate(krk, krk, S, RS).",
            f"{s}, relrl:applicable(krk, krk, S, Actions).",
            f"{s}, relrl:best_action(krk, krk, S, Id, Moves).",
        ]

    def make_env(self, config: RunConfig) -> KRKEnv:
        env: Environment = config.section("environment")
        return KRKEnv(
            tablebase(env.size),
            defence=env.defence,
            max_moves=env.max_moves,
            rewards=config.section("rewards"),
            min_dtm=env.min_dtm,
            max_dtm=env.max_dtm,
        )

    def demonstrations(self, config: RunConfig, out: Path, *, progress: bool) -> Demonstrations:
        ex: Experts = config.section("demonstrations")
        return krk_demonstrations(
            tablebase(config.section("environment").size),
            ex,
            config.seed if ex.seed is None else ex.seed,
            config.section("rewards"),
            [config.resolve(f) for f in ex.files],
        )

    def seeding_strategy(self, name: str, params: Any, config: RunConfig) -> SeedingStrategy:
        if name == "quality":
            return QualitySeeding(params, tablebase(config.section("environment").size))
        return super().seeding_strategy(name, params, config)

    def sample_states(self, kind: str, n: int, seed: int) -> list[Any]:
        return relational.sample_states(kind, n, seed)

    def evaluate(
        self, policy: Policy, config: RunConfig, *, episodes: int, seed: int, progress: bool
    ) -> dict[str, Any]:
        """KRK's figures (``krk eval``'s, without the time taken) from ``episodes`` won
        positions sampled with ``seed``."""
        env: Environment = config.section("environment")
        res = evaluate_on(
            policy,
            tablebase(env.size),
            positions=episodes,
            seed=seed,
            defence=env.defence,
            max_moves=env.max_moves,
            avoid_revisits=config.training.avoid_revisits,
            progress=progress,
        )
        return res.figures()

    def finish(self, ctx: RunContext) -> dict[str, Any]:
        """``[rollouts]``: improve the greedy policy by rollouts after the RL episodes
        (:mod:`pyrelrl.krk.rollouts`), before it is exported."""
        params: Rollouts = ctx.config.section("rollouts")
        if params.iterations == 0:
            return {}
        report = improve_by_rollouts(
            ctx.policy,
            self.make_env(ctx.config),
            params,
            seed=ctx.config.seed,
            avoid_revisits=ctx.config.training.avoid_revisits,
            progress=ctx.progress,
        )
        return {"rollouts": report}

    def add_commands(self, subparsers: Any) -> None:
        from pyrelrl.krk import cli

        cli.register(subparsers)

    def demo(self, out: Path, *, seed: int) -> dict[str, Any]:
        from pyrelrl.krk.demo import run_demo

        return run_demo(out, seed, overrides=[(("rollouts", "iterations"), 2)])


SPEC = KRKSpec()
