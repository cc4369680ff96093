"""Model-based learning in r-space: the learner that records its r-transitions, and the
planner that counts them into the run's model and plans on it between real episodes.

``[learning] algorithm`` = ``value_iteration`` | ``dyna`` | ``prioritized_sweeping``: every
kind so configured acts and learns as rQ-learning does (epsilon-greedy, one-step updates of
its real steps) and, after every episode, its steps go into the model (with the episode's
outcome) and the planner updates Q from the model (:mod:`pyrelrl.learn.planning`):

* ``value_iteration``: the estimated r-MDP solved (every ``solve_every`` episodes);
* ``dyna``: ``updates`` expected backups of pairs drawn uniformly (Dyna-Q);
* ``prioritized_sweeping``: the ``updates`` most urgent backups, starting from the pairs just
  experienced and spreading to their predecessors.

The model starts from the demonstrations when ``[planning] demonstrations`` (the initial
planning, before the first episode, is a solution or ``initial_updates`` backups), so that
``value_iteration`` with ``training.episodes = 0`` is the policy of the traces' model alone.
The model, the sweeping queues and the counters are checkpointed with the Q-tables.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from pyrelrl.learn.agents import RQLearning
from pyrelrl.learn.config import MODEL_BASED, PlanningConfig
from pyrelrl.learn.domain import RState
from pyrelrl.learn.loop import EpisodeResult
from pyrelrl.learn.model import RModel, Step, Tape
from pyrelrl.learn.planning import (
    Compiled,
    Queue,
    dyna_updates,
    prioritized_sweeping,
    value_iteration,
)

__all__ = ["MODEL_BASED", "Planner", "PlanningAgent"]


@dataclass
class PlanningAgent(RQLearning):
    """rQ-learning that also writes its steps to a :class:`~pyrelrl.learn.model.Tape`."""

    tape: Tape = field(default_factory=Tape)

    def start(self, s: RState, ids: Sequence[int], rng: np.random.Generator) -> int:
        self.tape.offer(s, ids)
        return super().start(s, ids, rng)

    def step(
        self, r: float, s2: RState, ids2: Sequence[int], done: bool, rng: np.random.Generator
    ) -> int | None:
        if self._s is not None and self._a is not None:
            self.tape.step(self._s, self._a, r, s2, ids2, done)
        return super().step(r, s2, ids2, done, rng)


class Planner:
    """The run's model and its planning (the episode hook of :func:`pyrelrl.learn.train`)."""

    def __init__(
        self,
        agents: Mapping[str, PlanningAgent],
        algorithms: Mapping[str, str],
        gammas: Mapping[str, float],
        params: PlanningConfig,
        seed: int,
        outcome: Callable[[Mapping[str, Any]], str],
        model: RModel | None = None,
    ) -> None:
        self.agents = agents
        self.algorithms = dict(algorithms)
        self.gammas = dict(gammas)
        self.params = params
        self.seed = seed
        self.outcome = outcome
        self.model = model or RModel()
        self.queues: dict[str, Queue] = {k: {} for k in self.algorithms}
        self.backups = dict.fromkeys(self.algorithms, 0)

    def start(self) -> dict[str, Any]:
        """Plan on the model as it stands (the demonstrations') before the first episode."""
        rng = np.random.default_rng([self.seed, 0, 3])
        for kind in self.algorithms:
            m = self.model.kind(kind)
            seeds = list(m.counts)
            self._plan(kind, seeds, rng, self.params.initial_updates, solve=True)
        return self.report()

    def after_episode(self, episode: int, result: EpisodeResult) -> None:
        """Count the episode into the model, then plan."""
        name = self.outcome(result.info)
        rng = np.random.default_rng([self.seed, episode, 2])
        solve = (episode + 1) % self.params.solve_every == 0
        for kind in self.algorithms:
            m = self.model.kind(kind)
            steps: list[Step] = self.agents[kind].tape.commit(m, name)
            seeds = [(m.index[st.s], st.a) for st in steps]
            self._plan(kind, seeds, rng, self.params.updates, solve=solve)

    def _plan(
        self,
        kind: str,
        seeds: list[tuple[int, int]],
        rng: np.random.Generator,
        updates: int,
        *,
        solve: bool,
    ) -> None:
        algorithm = self.algorithms[kind]
        p = self.params
        if algorithm == "value_iteration" and not solve:
            return
        agent = self.agents[kind]
        c = Compiled(self.model.kind(kind), agent.q, self.gammas[kind], p.prior)
        if algorithm == "value_iteration":
            sweeps, _ = value_iteration(c, tolerance=p.tolerance, max_sweeps=p.max_sweeps)
            self.backups[kind] += sweeps * len(c.modelled)
        elif algorithm == "dyna":
            dyna_updates(c, updates, p.alpha, rng)
            self.backups[kind] += updates if len(c.modelled) else 0
        else:
            self.backups[kind] += prioritized_sweeping(
                c, self.queues[kind], seeds, updates=updates, alpha=p.alpha, theta=p.theta
            )
        if p.unseen == "min":
            c.pessimistic_unseen()

    def report(self) -> dict[str, Any]:
        """What ``policy.json`` says of the planning."""
        return {
            "algorithms": dict(self.algorithms),
            "backups": dict(self.backups),
            "model": self.model.summary(),
        }

    # -- checkpoints -----------------------------------------------------------------------
    def state(self) -> dict[str, Any]:
        return {
            "model": self.model.to_json(),
            "queues": {
                k: [[i, a, p] for (i, a), p in sorted(q.items())] for k, q in self.queues.items()
            },
            "backups": dict(self.backups),
        }

    def restore(self, state: Mapping[str, Any]) -> None:
        self.model = RModel.from_json(state["model"])
        self.queues = {
            k: {(int(i), int(a)): float(p) for i, a, p in rows}
            for k, rows in state["queues"].items()
        }
        self.backups = {k: int(v) for k, v in state["backups"].items()}
