"""Exploration mode: act with the learned r-actions and ask a teacher where none applies."""

from __future__ import annotations

from collections.abc import Callable, Collection, Sequence
from dataclasses import dataclass, field

import numpy as np

from pyrelrl.learn.agents import Agent, HeldDecisions
from pyrelrl.learn.domain import Domain, RState
from pyrelrl.learn.loop import RelationalEnv, Teacher, run_episode
from pyrelrl.learn.qtable import QTable
from pyrelrl.progress import Progress


@dataclass
class UniformChooser:
    """An agent that never learns and picks an applicable r-action uniformly at random."""

    q: QTable = field(default_factory=QTable)
    learning: bool = False

    def start(self, s: RState, ids: Sequence[int], rng: np.random.Generator) -> int:
        return ids[int(rng.integers(len(ids)))]

    def step(
        self, r: float, s2: RState, ids2: Sequence[int], done: bool, rng: np.random.Generator
    ) -> int | None:
        return None if done or not ids2 else ids2[int(rng.integers(len(ids2)))]


@dataclass
class ExplorationReport:
    """New r-actions per exploratory episode and in total, per kind."""

    episodes: int = 0
    induced: dict[str, int] = field(default_factory=dict)
    per_episode: list[int] = field(default_factory=list)
    converged: bool = False


def explore(
    env: RelationalEnv,
    domain: Domain,
    teacher: Teacher,
    *,
    seed: int,
    patience: int = 20,
    max_episodes: int = 500,
    max_steps: int = 100_000,
    progress: bool = False,
    on_episode: Callable[[int, ExplorationReport], None] | None = None,
    held: Collection[str] = (),
) -> ExplorationReport:
    """Run exploratory episodes until ``patience`` consecutive ones add no r-action.

    The r-action to apply is chosen uniformly among the applicable ones (a learner with
    epsilon = 1 and no updates); its instantiation uniformly as always. Kinds in ``held``
    keep their choice until their r-state changes (:class:`~pyrelrl.learn.agents.HeldDecisions`).
    """
    report = ExplorationReport(induced=dict.fromkeys(env.kinds, 0))
    agents: dict[str, Agent] = {
        k: HeldDecisions(UniformChooser()) if k in held else UniformChooser() for k in env.kinds
    }
    quiet = 0
    bar = Progress(max_episodes, "exploring", enabled=progress)
    for episode in range(max_episodes):
        rng = np.random.default_rng([seed, episode, 2])
        result = run_episode(
            env,
            domain,
            agents,
            rng,
            seed=_episode_seed(seed, episode),
            teacher=teacher,
            max_steps=max_steps,
            provenance=f"exploration episode {episode}",
        )
        new = sum(result.induced.values())
        for k, n in result.induced.items():
            report.induced[k] += n
        report.episodes += 1
        report.per_episode.append(new)
        quiet = 0 if new else quiet + 1
        bar.update(1, new=new, total=sum(report.induced.values()), quiet=quiet)
        if on_episode is not None:
            on_episode(episode, report)
        if quiet >= patience:
            report.converged = True
            break
    bar.close()
    return report


def _episode_seed(seed: int, episode: int) -> int:
    return int(np.random.SeedSequence([seed, episode, 3]).generate_state(1)[0])
