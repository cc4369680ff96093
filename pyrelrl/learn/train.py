"""Training runs: many episodes, checkpoints every so often, exact resumption.

Every episode draws its environment seed and its learner RNG from (seed, episode index), so a
run resumed from a checkpoint at episode n continues exactly as the uninterrupted run would.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from pyrelrl.learn.agents import Agent
from pyrelrl.learn.checkpoint import check_resumable, load_checkpoint, save_checkpoint
from pyrelrl.learn.domain import Domain
from pyrelrl.learn.loop import EpisodeResult, RelationalEnv, Teacher, run_episode
from pyrelrl.learn.qtable import QTable
from pyrelrl.progress import Progress


def episode_seed(seed: int, episode: int) -> int:
    """The environment seed of ``episode`` in a run seeded with ``seed``."""
    return int(np.random.SeedSequence([seed, episode, 0]).generate_state(1)[0])


def episode_rng(seed: int, episode: int) -> np.random.Generator:
    """The learner's RNG for ``episode`` (r-action and instantiation choices)."""
    return np.random.default_rng([seed, episode, 1])


@dataclass
class TrainResult:
    """Per-episode summaries (reward per kind, steps, the env's scalar end-of-episode info)."""

    history: list[dict[str, Any]] = field(default_factory=list)
    resumed_from: int = 0


def summarise(result: EpisodeResult) -> dict[str, Any]:
    row: dict[str, Any] = {
        "steps": result.steps,
        "reward": {k: round(v, 6) for k, v in result.reward.items()},
        "no_action": sum(result.no_action.values()),
    }
    for k, v in result.info.items():
        if isinstance(v, bool | int | float | str):
            row[k] = v
    return row


def train(
    env: RelationalEnv,
    domain: Domain,
    agents: Mapping[str, Agent],
    *,
    episodes: int,
    seed: int,
    checkpoint_dir: str | Path | None = None,
    checkpoint_every: int = 100,
    resume: bool = False,
    progress: bool = True,
    max_steps: int = 100_000,
    no_action_reward: float = -10.0,
    teacher: Teacher | None = None,
    metric: Callable[[dict[str, Any]], float] | None = None,
    label: str = "training",
) -> TrainResult:
    """Train ``agents`` (one per kind) for ``episodes`` episodes.

    With ``checkpoint_dir``, Q-tables, learned clauses and history are saved every
    ``checkpoint_every`` episodes; with ``resume`` the newest intact checkpoint is loaded first.
    ``metric`` maps an episode summary to a number shown in the progress bar (e.g. success).
    """
    out = TrainResult()
    start = 0
    if resume and checkpoint_dir is not None:
        state = load_checkpoint(checkpoint_dir)
        if state is not None:
            check_resumable(state, seed, set(agents), checkpoint_dir)
            start = _restore(state, domain, agents, out)
    bar = Progress(episodes, label, enabled=progress, start=start)
    recent: list[float] = []
    for episode in range(start, episodes):
        result = run_episode(
            env,
            domain,
            agents,
            episode_rng(seed, episode),
            seed=episode_seed(seed, episode),
            max_steps=max_steps,
            no_action_reward=no_action_reward,
            teacher=teacher,
            provenance=f"training episode {episode}",
        )
        row = summarise(result)
        out.history.append(row)
        if metric is not None:
            recent = (recent + [metric(row)])[-100:]
            bar.update(1, score=float(np.mean(recent)))
        else:
            bar.update(1, steps=result.steps)
        done = episode + 1
        if checkpoint_dir is not None and (done % checkpoint_every == 0 or done == episodes):
            save_checkpoint(checkpoint_dir, _snapshot(done, seed, domain, agents, out))
    bar.close()
    return out


def _snapshot(
    done: int, seed: int, domain: Domain, agents: Mapping[str, Agent], out: TrainResult
) -> dict[str, Any]:
    learned = None
    if domain.learned is not None:
        learned = {"path": str(domain.learned.path), "entries": list(domain.learned.entries)}
    return {
        "episode": done,
        "seed": seed,
        "rng": "per-episode: default_rng([seed, episode, 1]); env seed from "
        "SeedSequence([seed, episode, 0])",
        "tables": {k: a.q.to_json() for k, a in agents.items()},
        "learned": learned,
        "history": out.history,
    }


def _restore(
    state: dict[str, Any], domain: Domain, agents: Mapping[str, Agent], out: TrainResult
) -> int:
    for k, a in agents.items():
        a.q = QTable.from_json(state["tables"][k])
    learned = state.get("learned")
    if learned is not None and domain.learned is not None:
        # Clauses induced after the checkpoint are dropped: the resumed run induces them again.
        domain.reset_learned()
        domain.learned.entries = list(learned["entries"])
        domain.learned.save()
        domain.prolog.consult(domain.learned.path)
    out.history = list(state["history"])
    out.resumed_from = int(state["episode"])
    return out.resumed_from
