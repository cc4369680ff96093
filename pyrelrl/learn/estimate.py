"""Estimating the r-MDP: from the experts' traces, and from episodes a policy plays.

Both feed :class:`~pyrelrl.learn.model.RModel` counts. A trace step counts for the r-action
that covers the expert's action (the one cloning and seeding credit; a fallback only when
nothing else covers it); its last step ends in ``[terminal(trace_end)]``, since traces carry no
final info. A played episode counts the policy's own decisions, its terminal outcome named
by ``outcome(info)`` (the domain's :meth:`~pyrelrl.registry.DomainSpec.terminal_outcome`).
"""

from __future__ import annotations

import json
import tempfile
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from pyrelrl.fileio import atomic_write_text
from pyrelrl.learn.domain import Domain, RState
from pyrelrl.learn.evaluation import evaluate
from pyrelrl.learn.loop import EpisodeResult, RelationalEnv, offered
from pyrelrl.learn.model import TRACE_END, RModel, Tape, outcome_name, terminal
from pyrelrl.learn.policy import GreedyAgent, Policy
from pyrelrl.learn.seeding import Demonstrations
from pyrelrl.progress import Progress

Outcome = Callable[[Mapping[str, Any]], str]


def add_demonstrations(
    domain: Domain,
    demos: Demonstrations,
    kinds: Sequence[str],
    model: RModel,
    *,
    held: Mapping[str, float] | None = None,
    progress: bool = False,
) -> dict[str, int]:
    """Count every step of ``demos.episodes`` into ``model``; returns the steps per kind no
    r-action covers (left out).

    A kind in ``held`` (kind -> its ``decision_reward``) learns held decisions, so its model
    counts r-transitions as :class:`~pyrelrl.learn.agents.HeldDecisions` gives them: the
    trace's consecutive steps in one r-state under one covering r-action are one decision,
    their rewards summed plus the decision reward."""
    held = held or {}
    skipped = dict.fromkeys(kinds, 0)
    last = domain.last_resorts()
    bar = Progress(len(demos.episodes), "model from traces", enabled=progress)
    for episode in demos.episodes:
        for kind in kinds:
            m = model.kind(kind)
            is_held, cost = kind in held, held.get(kind, 0.0)
            hold: tuple[RState, int, float] | None = None  # the decision being held
            s2: RState | None = None
            for tr in episode:
                s, app = domain.rstate_and_actions(kind, tr.state)
                m.offer(s, sorted(offered(app, last)))
                action = tr.actions[kind]
                a = domain.covering(kind, tr.state, action)
                if a is None:
                    a = min((i for i, acts in app.items() if action in acts), default=None)
                if hold is not None and (hold[0], hold[1]) != (s, a):
                    m.add(hold[0], hold[1], hold[2] + cost, s)
                    hold = None
                if a is None:
                    skipped[kind] += 1
                    continue
                r = float(tr.reward[kind] if isinstance(tr.reward, Mapping) else tr.reward)
                if tr.done:
                    s2 = terminal(TRACE_END)
                else:
                    s2, app2 = domain.rstate_and_actions(kind, tr.next_state)
                    m.offer(s2, sorted(offered(app2, last)))
                if not is_held:
                    m.add(s, a, r, s2)
                    continue
                hold = (s, a, r + (hold[2] if hold is not None else 0.0))
                if tr.done or s2 != s:
                    m.add(s, a, hold[2] + cost, s2)
                    hold = None
            if hold is not None and s2 is not None:
                m.add(hold[0], hold[1], hold[2] + cost, s2)
        bar.update(1)
    bar.close()
    model.sources.append(
        f"{len(demos.episodes)} demonstration episodes: {', '.join(demos.sources)}"
    )
    return skipped


@dataclass
class RecordingGreedy(GreedyAgent):
    """The greedy agent of a policy that also writes its decisions to a :class:`Tape`."""

    tape: Tape = field(default_factory=Tape)
    _s: RState | None = None
    _a: int | None = None

    def start(self, s: RState, ids: Sequence[int], rng: np.random.Generator) -> int:
        a = super().start(s, ids, rng)
        self.tape.offer(s, ids)
        self._s, self._a = s, a
        return a

    def step(
        self, r: float, s2: RState, ids2: Sequence[int], done: bool, rng: np.random.Generator
    ) -> int | None:
        assert self._s is not None and self._a is not None
        self.tape.step(self._s, self._a, r, s2, ids2, done)
        a2 = super().step(r, s2, ids2, done, rng)
        if a2 is not None:
            self._s, self._a = s2, a2
        return a2


def add_episodes(
    env: RelationalEnv,
    policy: Policy,
    model: RModel,
    *,
    episodes: int,
    seed: int,
    outcome: Outcome = outcome_name,
    avoid_revisits: bool = False,
    max_steps: int = 100_000,
    no_action_reward: float = -10.0,
    progress: bool = False,
    label: str = "",
) -> dict[str, int]:
    """Play ``episodes`` greedy episodes of ``policy`` (seeded as evaluation episodes of
    ``seed`` are) and count them into ``model``; returns how they ended."""
    outcomes: dict[str, int] = {}
    made: list[dict[str, RecordingGreedy]] = []

    def recording() -> dict[str, RecordingGreedy]:
        made.append({k: RecordingGreedy(q) for k, q in policy.tables.items()})
        return made[-1]

    def count(_j: int, result: EpisodeResult) -> None:
        name = outcome(result.info)
        outcomes[name] = outcomes.get(name, 0) + 1
        for k, agent in made.pop().items():
            agent.tape.commit(model.kind(k), name)

    evaluate(
        env,
        policy,
        episodes=episodes,
        seed=seed,
        avoid_revisits=avoid_revisits,
        max_steps=max_steps,
        no_action_reward=no_action_reward,
        progress=progress,
        label="model from episodes",
        on_episode=count,
        agents=recording,
    )
    model.sources.append(
        f"{episodes} greedy episodes of the policy (evaluation seed {seed})"
        + (f", {label}" if label else "")
    )
    return dict(sorted(outcomes.items()))


def estimate_folder(
    folder: str | Path,
    *,
    episodes: int,
    seed: int = 0,
    demonstrations: bool = True,
    progress: bool = False,
) -> dict[str, Any]:
    """Write ``model.pl`` into a policy folder: counted from ``episodes`` greedy episodes of
    its policy in its training environment (``config.toml``) and, with ``demonstrations``,
    the traces its configuration reads. Records how in ``policy.json`` (``model``) and makes
    ``load.pl`` consult the model. Returns that record."""
    from pyrelrl import registry
    from pyrelrl.learn.config import CONFIG_FILE, load_config
    from pyrelrl.learn.export import MODEL_LINE
    from pyrelrl.learn.modelfile import MODEL_FILE, write_model
    from pyrelrl.learn.policy import LOAD_FILE, META_FILE, read_meta

    folder = Path(folder)
    meta = read_meta(folder)
    spec = registry.get(str(meta.get("domain")))
    config = load_config(folder / CONFIG_FILE, lambda name: registry.get(name).schema())
    model = RModel()
    record: dict[str, Any] = {"file": MODEL_FILE}
    with Policy.load(folder) as policy:
        kinds = list(policy.kinds)
        if demonstrations:
            with tempfile.TemporaryDirectory() as tmp:  # traces a domain records go here
                demos = spec.demonstrations(config, Path(tmp), progress=progress)
                record["trace_steps_uncovered"] = add_demonstrations(
                    policy.domain, demos, kinds, model, progress=progress
                )
        t = config.training
        record["outcomes"] = add_episodes(
            spec.make_env(config),
            policy,
            model,
            episodes=episodes,
            seed=seed,
            outcome=spec.terminal_outcome,
            avoid_revisits=t.avoid_revisits,
            max_steps=t.max_steps,
            no_action_reward=t.no_action_reward,
            progress=progress,
            label="in its training environment (config.toml)",
        )
        write_model(policy.domain.prolog, policy.domain.module, model, folder)
    record.update(model.summary())
    meta["model"] = record
    atomic_write_text(folder / META_FILE, json.dumps(meta, indent=1, default=str) + "\n")
    load = folder / LOAD_FILE
    text = load.read_text(encoding="utf-8")
    if MODEL_LINE not in text:
        atomic_write_text(load, text.rstrip("\n") + "\n" + MODEL_LINE)
    return record
