"""The episode loop: simulator state -> Prolog r-state -> learner -> r-action -> primitive action.

An environment is Gymnasium-like but relational: ``reset`` and ``step`` return a ground *state
term* (what the domain's feature predicates read) instead of an observation array, and
``step`` takes one primitive action per kind (the flight domain has two controllers, ``al``
and ``el``, learned as separate problems on the same flights).
"""

from __future__ import annotations

from collections.abc import Callable, Collection, Mapping
from dataclasses import dataclass, field
from typing import Any, Protocol

import numpy as np

from pyrelrl.learn.agents import Agent
from pyrelrl.learn.domain import Domain, RState


class RelationalEnv(Protocol):
    """The environment side of the loop."""

    kinds: tuple[str, ...]

    def reset(
        self, *, seed: int | None = None, options: dict[str, Any] | None = None
    ) -> tuple[Any, dict[str, Any]]:
        """Start an episode; return (state term, info). ``options`` (Gymnasium's convention)
        may carry ``{"start": ...}``, a start state of the environment's own choosing, for
        evaluations from given starts; environments without them need not accept it."""
        ...

    def step(
        self, actions: Mapping[str, Any]
    ) -> tuple[Any, float | Mapping[str, float], bool, bool, dict[str, Any]]:
        """Apply one primitive action per kind; return (state, reward, terminated, truncated,
        info). The reward may be one number for all kinds or one per kind."""
        ...


class RevisitingEnv(RelationalEnv, Protocol):
    """An environment that can tell whether an action leads back to a state of this episode.

    Deterministic domains where looping is the typical failure (a KRK rook shuttling between
    two checks) implement it; :func:`run_episode` uses it with ``avoid_revisits``.
    """

    def revisits(self, kind: str, action: Any) -> bool:
        """Whether ``action`` (for ``kind``) leads to a state already met in this episode."""
        ...


class Teacher(Protocol):
    """Someone (a scripted expert or a person) who can say what to do in a state."""

    def advise(
        self, kind: str, state: Any, rstate: RState, applicable: Mapping[int, list[Any]]
    ) -> Any | None:
        """A primitive action for ``kind``; asked whenever no r-action applies, and also
        allowed to intervene (return an action) when some do. ``None`` means no advice."""
        ...


@dataclass
class EpisodeResult:
    """What one episode did."""

    steps: int = 0
    reward: dict[str, float] = field(default_factory=dict)
    terminated: bool = False
    truncated: bool = False
    no_action: dict[str, int] = field(default_factory=dict)
    induced: dict[str, int] = field(default_factory=dict)
    info: dict[str, Any] = field(default_factory=dict)


def choose_instance(actions: list[Any], rng: np.random.Generator) -> Any:
    """One ground instantiation of the chosen r-action, uniformly at random."""
    return actions[0] if len(actions) == 1 else actions[int(rng.integers(len(actions)))]


def offered(
    app: dict[int, list[Any]],
    last_resorts: Collection[int] = (),
    revisits: Callable[[Any], bool] | None = None,
) -> dict[int, list[Any]]:
    """The applicable r-actions the agent may choose from.

    With ``revisits``, instances that lead back are dropped, and so are r-actions left
    without one. ``last_resorts`` (a domain's ``last_resort/1`` facts) are offered only when
    no other r-action is: when none other applies or, with ``revisits``, when every other
    instance leads back and a last resort has one that does not. When everything leads back
    nothing is dropped: looping is better than stopping.
    """
    if revisits is None and not last_resorts:
        return app
    regular = {i: v for i, v in app.items() if i not in last_resorts}
    if revisits is None:
        return regular or app
    # Last resorts are checked only when needed: in KRK theirs are every safe move.
    fresh = _fresh(regular, revisits)
    if fresh:
        return fresh
    last = {i: v for i, v in app.items() if i in last_resorts}
    return _fresh(last, revisits) or regular or app


def _fresh(app: dict[int, list[Any]], revisits: Callable[[Any], bool]) -> dict[int, list[Any]]:
    kept = {}
    for rid, instances in app.items():
        fresh = [a for a in instances if not revisits(a)]
        if fresh:
            kept[rid] = fresh
    return kept


def run_episode(
    env: RelationalEnv,
    domain: Domain,
    agents: Mapping[str, Agent],
    rng: np.random.Generator,
    *,
    seed: int | None = None,
    no_action_reward: float = -10.0,
    max_steps: int = 100_000,
    teacher: Teacher | None = None,
    provenance: str = "",
    avoid_revisits: bool = False,
    options: dict[str, Any] | None = None,
    no_action: str = "end",
) -> EpisodeResult:
    """Play one episode with one agent per kind; learn when the agents' ``learning`` is on.

    When a kind has no applicable r-action the teacher (if any) is asked and a new r-action
    is induced from the answer; without a teacher, or without an answer, that kind receives
    ``no_action_reward`` (the chapter's -10) as the end of its learning episode. With
    ``no_action="end"`` the whole episode ends there; with ``"continue"`` the kind repeats its
    last primitive action and its learner starts afresh at the next r-state where some
    r-action applies, as a greedy evaluation flies on (at the first step, with no action to
    repeat, the episode still ends).

    With ``avoid_revisits`` (the env must be a :class:`RevisitingEnv`) the agent chooses only
    among instances that do not lead back to a state of this episode, while there are any.
    The domain's last-resort r-actions are offered only as :func:`offered` says.
    """
    if avoid_revisits and not callable(getattr(env, "revisits", None)):
        raise TypeError(f"avoid_revisits needs an env with revisits(), not {type(env).__name__}")
    if no_action not in ("end", "continue"):
        raise ValueError(f"no_action must be 'end' or 'continue', not {no_action!r}")
    kinds = tuple(agents)
    out = EpisodeResult(
        reward=dict.fromkeys(kinds, 0.0),
        no_action=dict.fromkeys(kinds, 0),
        induced=dict.fromkeys(kinds, 0),
    )
    state, info = env.reset(seed=seed) if options is None else env.reset(seed=seed, options=options)
    chosen: dict[str, int] = {}
    views: dict[str, tuple[RState, dict[int, list[Any]]]] = {}
    for k, view in _views(domain, kinds, state, teacher, out, provenance, 0).items():
        views[k] = _offer(env, domain, k, view, avoid_revisits)
        s, app = views[k]
        if app:
            chosen[k] = agents[k].start(s, sorted(app), rng)
    if len(chosen) < len(kinds):
        for k in kinds:
            if k not in chosen:
                out.no_action[k] += 1
                out.reward[k] += no_action_reward
        out.terminated = True
        out.info = info  # the episode's figures (e.g. success: False) still count
        return out
    actions: dict[str, Any] = {}
    idle: set[str] = set()  # kinds repeating their last action (no_action="continue")
    while True:
        for k in kinds:
            if k not in idle:
                actions[k] = choose_instance(views[k][1][chosen[k]], rng)
        state, reward, terminated, truncated, info = env.step(actions)
        out.steps += 1
        if out.steps >= max_steps:
            truncated = True
        rewards = reward if isinstance(reward, Mapping) else dict.fromkeys(kinds, reward)
        stop = terminated or truncated
        next_views = {}
        if not terminated:
            for k, view in _views(
                domain, kinds, state, teacher, out, provenance, out.steps
            ).items():
                next_views[k] = _offer(env, domain, k, view, avoid_revisits)
        stuck = [k for k in kinds if not terminated and not next_views[k][1] and k not in idle]
        for k in kinds:
            r = float(rewards[k])
            if k in stuck:
                r += no_action_reward
                out.no_action[k] += 1
            out.reward[k] += r
            if k in idle:
                if not terminated and next_views[k][1]:
                    idle.discard(k)
                    s2, app2 = next_views[k]
                    chosen[k] = agents[k].start(s2, sorted(app2), rng)
                continue
            if terminated:
                agents[k].step(r, (), [], True, rng)
                continue
            s2, app2 = next_views[k]
            ids2 = sorted(app2)
            if k in stuck and no_action == "continue":
                agents[k].step(r, s2, ids2, True, rng)
                idle.add(k)
            elif stuck and no_action == "end":
                # Without an r-action for one controller the flight cannot go on.
                agents[k].step(r, s2, ids2, True, rng)
            elif truncated:
                # A time limit is not a terminal state: bootstrap, then stop.
                agents[k].step(r, s2, ids2, False, rng)
            else:
                nxt = agents[k].step(r, s2, ids2, False, rng)
                assert nxt is not None  # the agent chooses while r-actions are on offer
                chosen[k] = nxt
        ended = bool(stuck) and no_action == "end"
        if ended or stop:
            out.terminated = terminated or ended
            out.truncated = truncated and not out.terminated
            out.info = info
            return out
        views = next_views


def _offer(
    env: Any,
    domain: Domain,
    kind: str,
    view: tuple[RState, dict[int, list[Any]]],
    avoid_revisits: bool,
) -> tuple[RState, dict[int, list[Any]]]:
    s, app = view
    revisits = (lambda a: env.revisits(kind, a)) if avoid_revisits else None
    return s, offered(app, domain.last_resorts(), revisits)


def _views(
    domain: Domain,
    kinds: tuple[str, ...],
    state: Any,
    teacher: Teacher | None,
    out: EpisodeResult,
    provenance: str,
    step: int,
) -> dict[str, tuple[RState, dict[int, list[Any]]]]:
    """Every kind's r-state and applicable r-actions in one Prolog call, then the teacher's
    say per kind (inducing for one kind never changes another kind's r-actions)."""
    answers = domain.rstates_and_actions(kinds, state)
    if teacher is None:
        return answers
    return {k: _taught(domain, k, state, answers[k], teacher, out, provenance, step) for k in kinds}


def _taught(
    domain: Domain,
    kind: str,
    state: Any,
    answer: tuple[RState, dict[int, list[Any]]],
    teacher: Teacher,
    out: EpisodeResult,
    provenance: str,
    step: int,
) -> tuple[RState, dict[int, list[Any]]]:
    s, app = answer
    advice = teacher.advise(kind, state, s, app)
    if advice is None:
        return s, app
    induced = domain.induce(kind, state, advice, f"{provenance} step {step}".strip())
    if induced.new:
        out.induced[kind] += 1
        app = domain.applicable(kind, state)
    # The teacher's choice is what happens now: keep only the r-action that covers it.
    return s, {induced.id: [advice]} if induced.id in app else app
