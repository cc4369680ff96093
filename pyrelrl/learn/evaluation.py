"""Greedy evaluation of a policy: episodes played by the one greedy rule, nothing learned."""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from pyrelrl.learn.agents import Agent
from pyrelrl.learn.domain import RState
from pyrelrl.learn.loop import EpisodeResult, RelationalEnv, run_episode
from pyrelrl.learn.policy import Policy
from pyrelrl.learn.train import episode_rng, episode_seed, summarise
from pyrelrl.progress import Progress


@dataclass
class Evaluation:
    """One row per episode (as in ``metrics.jsonl``), and with ``record`` the (r-state, id)
    the policy chose at every step, per kind."""

    rows: list[dict[str, Any]] = field(default_factory=list)
    picks: list[dict[str, list[tuple[RState, int]]]] = field(default_factory=list)
    results: list[EpisodeResult] = field(default_factory=list)

    def mean(self, key: str) -> float | None:
        """Mean of a numeric (or boolean) row field over the episodes that have it."""
        vals = [float(r[key]) for r in self.rows if isinstance(r.get(key), bool | int | float)]
        return float(np.mean(vals)) if vals else None

    def summary(self) -> dict[str, Any]:
        """Every numeric field's mean, the episode count and the steps without an r-action."""
        keys = sorted({k for r in self.rows for k, v in r.items() if _numeric(v)} - {"episode"})
        out: dict[str, Any] = {"episodes": len(self.rows)}
        out.update({k: self.mean(k) for k in keys})
        return out


def _numeric(v: Any) -> bool:
    return isinstance(v, bool | int | float)


def evaluate(
    env: RelationalEnv,
    policy: Policy,
    *,
    episodes: int | None = None,
    starts: Sequence[Any] | None = None,
    seed: int = 0,
    avoid_revisits: bool = False,
    max_steps: int = 100_000,
    no_action_reward: float = 0.0,
    record: bool = False,
    keep_results: bool = False,
    progress: bool = False,
    label: str = "evaluation",
    on_episode: Callable[[int, EpisodeResult], None] | None = None,
    agents: Callable[[], Mapping[str, Agent]] | None = None,
    first: int = 0,
) -> Evaluation:
    """Play ``episodes`` greedy episodes (or one per start of ``starts``, handed to
    ``env.reset(options={"start": ...})``); episode ``j`` is seeded like training episode
    ``j`` of a run seeded with ``seed``. ``on_episode(j, result)`` runs after each.
    ``agents()`` makes each episode's agents (default: the policy's greedy ones). With
    ``first``, episode ``j`` is played and numbered as episode ``first + j`` (one slice of a
    larger evaluation, say in another process)."""
    if starts is None and episodes is None:
        raise ValueError("evaluate needs episodes or starts")
    n = len(starts) if starts is not None else int(episodes)  # type: ignore[arg-type]
    out = Evaluation()
    bar = Progress(n, label, enabled=progress)
    for j in range(first, first + n):
        players = policy.agents(record=record) if agents is None else agents()
        result = run_episode(
            env,
            policy.domain,
            players,
            episode_rng(seed, j),
            seed=episode_seed(seed, j),
            options=None if starts is None else {"start": starts[j - first]},
            max_steps=max_steps,
            no_action_reward=no_action_reward,
            avoid_revisits=avoid_revisits,
        )
        out.rows.append(summarise(result, j))
        if record:
            out.picks.append({k: a.picks for k, a in players.items()})  # type: ignore[attr-defined]
        if keep_results:
            out.results.append(result)
        if on_episode is not None:
            on_episode(j, result)
        bar.update(1)
    bar.close()
    return out
