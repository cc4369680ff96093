"""Training runs: many episodes, schedules, periodic evaluation, checkpoints, exact resume.

Every episode draws its environment seed and its learner RNG from (seed, episode index), so a
run resumed from a checkpoint at episode n continues exactly as the uninterrupted run would.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Protocol

import numpy as np

from pyrelrl.learn.agents import Agent
from pyrelrl.learn.checkpoint import check_resumable
from pyrelrl.learn.domain import Domain
from pyrelrl.learn.loop import EpisodeResult, RelationalEnv, Teacher, run_episode
from pyrelrl.learn.qtable import QTable
from pyrelrl.learn.runs import RunFolder
from pyrelrl.progress import Progress

Schedule = Callable[[int], tuple[float, float]]
"""episode index -> (alpha, epsilon) for that episode."""


class EpisodeHook(Protocol):
    """Work done after every training episode whose state goes into the checkpoints with the
    Q-tables (the model-based learners' model and planning, :mod:`pyrelrl.learn.modelbased`)."""

    def after_episode(self, episode: int, result: EpisodeResult) -> None: ...

    def state(self) -> dict[str, Any]: ...

    def restore(self, state: Mapping[str, Any]) -> None: ...


def episode_seed(seed: int, episode: int) -> int:
    """The environment seed of ``episode`` in a run seeded with ``seed``."""
    return int(np.random.SeedSequence([seed, episode, 0]).generate_state(1)[0])


def episode_rng(seed: int, episode: int) -> np.random.Generator:
    """The learner's RNG for ``episode`` (r-action and instantiation choices)."""
    return np.random.default_rng([seed, episode, 1])


def decay(start: float, floor: float, power: float, episodes: int) -> Callable[[int], float]:
    """``max(floor, start * (1 - episode / episodes) ** power)``; power 0 is constant."""

    def value(episode: int) -> float:
        frac = episode / max(episodes, 1)
        return max(floor, start * float((1.0 - frac) ** power))

    return value


@dataclass
class TrainResult:
    """Per-episode rows (reward per kind, steps, the env's scalar end-of-episode info), the
    periodic evaluations, and what the run carried in its checkpoints (``extra``)."""

    history: list[dict[str, Any]] = field(default_factory=list)
    evaluations: list[dict[str, Any]] = field(default_factory=list)
    resumed_from: int = 0
    extra: dict[str, Any] = field(default_factory=dict)


def summarise(result: EpisodeResult, episode: int) -> dict[str, Any]:
    """The metrics row of one episode."""
    row: dict[str, Any] = {
        "episode": episode,
        "steps": result.steps,
        "reward": {k: round(v, 6) for k, v in result.reward.items()},
        "no_action": sum(result.no_action.values()),
        "induced": sum(result.induced.values()),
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
    run: RunFolder | str | Path | None = None,
    checkpoint_every: int = 100,
    resume: bool = False,
    progress: bool = True,
    max_steps: int = 100_000,
    no_action_reward: float = -10.0,
    no_action: str = "end",
    teacher: Teacher | None = None,
    avoid_revisits: bool = False,
    schedules: Mapping[str, Schedule] | None = None,
    evaluate: Callable[[int], dict[str, Any]] | None = None,
    eval_every: int = 0,
    metric: Callable[[dict[str, Any]], float] | None = None,
    label: str = "training",
    stop_at: int | None = None,
    extra: Mapping[str, Any] | None = None,
    hook: EpisodeHook | None = None,
) -> TrainResult:
    """Train ``agents`` (one per kind) for ``episodes`` episodes.

    With ``run`` (a folder, or a :class:`RunFolder` already begun) every episode appends a row
    to ``metrics.jsonl`` and Q-tables plus learned clauses are checkpointed every
    ``checkpoint_every`` episodes; with ``resume`` the newest intact checkpoint is continued.
    ``schedules[kind](episode)`` gives (alpha, epsilon) before each episode; ``evaluate(n)``
    (called after every ``eval_every`` episodes, and before the first) returns the greedy
    policy's figures after n episodes. ``metric`` maps an episode row to a number shown in
    the progress bar. ``stop_at`` ends the run early after that episode, as an interruption
    would. ``extra`` is stored in every checkpoint and given back in ``TrainResult.extra``.
    ``no_action`` is :func:`~pyrelrl.learn.loop.run_episode`'s.
    ``hook.after_episode`` runs after each episode (before its evaluation and checkpoint);
    its ``state()`` is checkpointed and restored on resume.
    """
    folder = run if isinstance(run, RunFolder) or run is None else RunFolder(run)
    if folder is not None and not isinstance(run, RunFolder):
        folder.begin(resume=resume)
    out = TrainResult(extra=dict(extra or {}))
    start = 0
    state = folder.state() if (folder is not None and resume) else None
    if state is not None:
        check_resumable(state, seed, set(agents), folder.checkpoints)  # type: ignore[union-attr]
        start = _restore(state, domain, agents, out)
        if hook is not None:
            hook.restore(state["hook"])
        out.history = folder.metrics()  # type: ignore[union-attr]
        out.evaluations = folder.evaluations()  # type: ignore[union-attr]
    last = episodes if stop_at is None else min(stop_at, episodes)

    def evaluation(done: int) -> None:
        if evaluate is not None and eval_every > 0:
            row = {"after_episodes": done, **evaluate(done)}
            out.evaluations.append(row)
            if folder is not None:
                folder.append_evaluation(row)

    if start == 0 and not out.evaluations:
        evaluation(0)
    bar = Progress(episodes, label, enabled=progress, start=start)
    recent: list[float] = []
    for episode in range(start, last):
        for k, schedule in (schedules or {}).items():
            agent = agents[k]
            agent.alpha, agent.epsilon = schedule(episode)  # type: ignore[attr-defined]
        result = run_episode(
            env,
            domain,
            agents,
            episode_rng(seed, episode),
            seed=episode_seed(seed, episode),
            max_steps=max_steps,
            no_action_reward=no_action_reward,
            no_action=no_action,
            teacher=teacher,
            provenance=f"training episode {episode}",
            avoid_revisits=avoid_revisits,
        )
        if hook is not None:
            hook.after_episode(episode, result)
        row = summarise(result, episode)
        out.history.append(row)
        if folder is not None:
            folder.append_metrics(row)
        if metric is not None:
            recent = (recent + [metric(row)])[-100:]
            bar.update(1, score=float(np.mean(recent)))
        else:
            bar.update(1, steps=result.steps)
        done = episode + 1
        if eval_every > 0 and done % eval_every == 0:
            evaluation(done)
        if folder is not None and (done % checkpoint_every == 0 or done == last):
            folder.save(snapshot(done, seed, domain, agents, out.extra, hook))
    bar.close()
    return out


def snapshot(
    done: int,
    seed: int,
    domain: Domain,
    agents: Mapping[str, Agent],
    extra: Mapping[str, Any],
    hook: EpisodeHook | None = None,
) -> dict[str, Any]:
    """A checkpoint's payload after ``done`` episodes."""
    payload = {
        "episode": done,
        "seed": seed,
        "rng": "per-episode: default_rng([seed, episode, 1]); env seed from "
        "SeedSequence([seed, episode, 0])",
        "tables": {k: a.q.to_json() for k, a in agents.items()},
        "learned": list(domain.learned.entries) if domain.learned is not None else None,
        "extra": dict(extra),
    }
    if hook is not None:
        payload["hook"] = hook.state()
    return payload


def _restore(
    state: dict[str, Any], domain: Domain, agents: Mapping[str, Agent], out: TrainResult
) -> int:
    for k, a in agents.items():
        a.q = QTable.from_json(state["tables"][k])
    learned = state.get("learned")
    if learned is not None and domain.learned is not None:
        # Clauses induced after the checkpoint are dropped: the resumed run induces them again.
        domain.restore_learned(learned)
    out.extra = dict(state.get("extra", {}))
    out.resumed_from = int(state["episode"])
    return out.resumed_from
