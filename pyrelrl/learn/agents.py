"""Tabular learners over r-states and r-action ids: rQ-learning, SARSA and Watkins Q(lambda).

Each learner sees only r-states and the ids of the applicable r-actions; the episode loop
(:mod:`pyrelrl.learn.loop`) turns the chosen id into a ground action by picking one of its
instantiations uniformly at random (chapter Algorithm 1). All learners share one interface:

* ``start(s, ids, rng) -> id`` at the first step of an episode;
* ``step(r, s2, ids2, done, rng) -> id | None`` after each transition: learn from it and
  choose the next r-action (``None`` when the episode is over).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Protocol

import numpy as np

from pyrelrl.learn.domain import RState
from pyrelrl.learn.qtable import QTable


class Agent(Protocol):
    """What the episode loop drives (see the module docstring)."""

    q: QTable
    learning: bool

    def start(self, s: RState, ids: Sequence[int], rng: np.random.Generator) -> int: ...

    def step(
        self, r: float, s2: RState, ids2: Sequence[int], done: bool, rng: np.random.Generator
    ) -> int | None: ...


def epsilon_greedy(
    q: QTable, s: RState, ids: Sequence[int], epsilon: float, rng: np.random.Generator
) -> tuple[int, bool]:
    """(chosen id, whether it was the greedy choice)."""
    if epsilon > 0 and rng.random() < epsilon:
        a = ids[int(rng.integers(len(ids)))]
        return a, q[s, a] == q.max(s, ids)
    return q.greedy(s, ids, rng), True


@dataclass
class RQLearning:
    """rQ-learning (chapter Algorithm 1): off-policy one-step Q-learning in r-space."""

    q: QTable = field(default_factory=QTable)
    alpha: float = 0.1
    gamma: float = 0.9
    epsilon: float = 0.1
    learning: bool = True
    _s: RState | None = None
    _a: int | None = None

    def start(self, s: RState, ids: Sequence[int], rng: np.random.Generator) -> int:
        a, _ = epsilon_greedy(self.q, s, ids, self._eps(), rng)
        self._s, self._a = s, a
        return a

    def step(
        self, r: float, s2: RState, ids2: Sequence[int], done: bool, rng: np.random.Generator
    ) -> int | None:
        s, a = _pair(self._s, self._a)
        if self.learning:
            target = r if done or not ids2 else r + self.gamma * self.q.max(s2, ids2)
            self.q[s, a] = self.q[s, a] + self.alpha * (target - self.q[s, a])
        if done or not ids2:
            return None
        a2, _ = epsilon_greedy(self.q, s2, ids2, self._eps(), rng)
        self._s, self._a = s2, a2
        return a2

    def _eps(self) -> float:
        return self.epsilon if self.learning else 0.0


@dataclass
class Sarsa:
    """SARSA in r-space: on-policy, the target uses the r-action actually chosen next."""

    q: QTable = field(default_factory=QTable)
    alpha: float = 0.1
    gamma: float = 0.9
    epsilon: float = 0.1
    learning: bool = True
    _s: RState | None = None
    _a: int | None = None

    def start(self, s: RState, ids: Sequence[int], rng: np.random.Generator) -> int:
        a, _ = epsilon_greedy(self.q, s, ids, self._eps(), rng)
        self._s, self._a = s, a
        return a

    def step(
        self, r: float, s2: RState, ids2: Sequence[int], done: bool, rng: np.random.Generator
    ) -> int | None:
        s, a = _pair(self._s, self._a)
        a2 = None
        if not done and ids2:
            a2, _ = epsilon_greedy(self.q, s2, ids2, self._eps(), rng)
        if self.learning:
            target = r if a2 is None else r + self.gamma * self.q[s2, a2]
            self.q[s, a] = self.q[s, a] + self.alpha * (target - self.q[s, a])
        self._s, self._a = s2, a2
        return a2

    def _eps(self) -> float:
        return self.epsilon if self.learning else 0.0


@dataclass
class WatkinsQLambda:
    """Watkins's Q(lambda) in r-space with replacing eligibility traces, cut after
    exploratory choices."""

    q: QTable = field(default_factory=QTable)
    alpha: float = 0.1
    gamma: float = 0.9
    epsilon: float = 0.1
    lam: float = 0.9
    learning: bool = True
    trace_cutoff: float = 1e-4
    _s: RState | None = None
    _a: int | None = None
    _e: dict[tuple[RState, int], float] = field(default_factory=dict)

    def start(self, s: RState, ids: Sequence[int], rng: np.random.Generator) -> int:
        self._e.clear()
        a, _ = epsilon_greedy(self.q, s, ids, self._eps(), rng)
        self._s, self._a = s, a
        return a

    def step(
        self, r: float, s2: RState, ids2: Sequence[int], done: bool, rng: np.random.Generator
    ) -> int | None:
        s, a = _pair(self._s, self._a)
        a2: int | None = None
        greedy = False
        if not done and ids2:
            a2, greedy = epsilon_greedy(self.q, s2, ids2, self._eps(), rng)
        if self.learning:
            target = r if a2 is None else r + self.gamma * self.q.max(s2, ids2)
            delta = target - self.q[s, a]
            self._e[(s, a)] = 1.0
            decay = self.gamma * self.lam if greedy else 0.0
            # The table's dict directly: one lookup per traced pair instead of three.
            values, initial, step = self.q.values, self.q.initial, self.alpha * delta
            for key, e in list(self._e.items()):
                value = values.get(key, initial) + step * e
                if not math.isfinite(value):
                    raise ValueError(f"non-finite Q-value {value} for {key}")
                values[key] = value
                e *= decay
                if e < self.trace_cutoff:
                    del self._e[key]
                else:
                    self._e[key] = e
        self._s, self._a = s2, a2
        return a2

    def _eps(self) -> float:
        return self.epsilon if self.learning else 0.0


class HeldDecisions:
    """Decisions in r-space: an r-action is held while the r-state stays the same.

    The wrapped learner sees one transition per r-state change (Definition 4's r-MDP, whose
    steps are r-transitions), not one per primitive step: its reward is the sum of the
    primitive rewards over the hold plus ``decision_reward`` (the r-MDP's own step cost), and
    it discounts by gamma once per decision. At 10 Hz a flight holds an aileron r-state about
    30 steps, so the per-step reading carries a goal's +20 back 0.9**30 of the way; this one
    carries it back one r-state per decision.
    """

    def __init__(self, inner: Agent, decision_reward: float = 0.0) -> None:
        self.inner = inner
        self.decision_reward = decision_reward
        self._s: RState | None = None
        self._a: int | None = None
        self._reward = 0.0

    # The training loop reads and sets these on the learner itself (schedules, checkpoints).
    q = property(lambda self: self.inner.q, lambda self, v: setattr(self.inner, "q", v))
    learning = property(
        lambda self: self.inner.learning, lambda self, v: setattr(self.inner, "learning", v)
    )
    alpha = property(
        lambda self: self.inner.alpha,
        lambda self, v: setattr(self.inner, "alpha", v),
    )
    epsilon = property(
        lambda self: self.inner.epsilon,
        lambda self, v: setattr(self.inner, "epsilon", v),
    )

    def start(self, s: RState, ids: Sequence[int], rng: np.random.Generator) -> int:
        self._s, self._a, self._reward = s, self.inner.start(s, ids, rng), 0.0
        return self._a

    def step(
        self, r: float, s2: RState, ids2: Sequence[int], done: bool, rng: np.random.Generator
    ) -> int | None:
        self._reward += r
        if not done and s2 == self._s and self._a in ids2:
            return self._a
        total, self._reward = self._reward + self.decision_reward, 0.0
        self._s, self._a = s2, self.inner.step(total, s2, ids2, done, rng)
        return self._a


def _pair(s: RState | None, a: int | None) -> tuple[RState, int]:
    if s is None or a is None:
        raise RuntimeError("step() before start(): an episode starts with start()")
    return s, a


ALGORITHMS: dict[str, type[RQLearning] | type[Sarsa] | type[WatkinsQLambda]] = {
    "q": RQLearning,
    "sarsa": Sarsa,
    "qlambda": WatkinsQLambda,
}


def make_agent(algorithm: str, q: QTable | None = None, **hyper: float) -> Agent:
    """An agent by name (``q``, ``sarsa``, ``qlambda``) with the chapter's defaults."""
    try:
        cls = ALGORITHMS[algorithm]
    except KeyError:
        raise ValueError(
            f"unknown algorithm {algorithm!r}; expected one of {', '.join(ALGORITHMS)}"
        ) from None
    agent: Agent = cls(q=q or QTable(), **hyper)  # type: ignore[arg-type]
    return agent
