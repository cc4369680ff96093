"""Solving the estimated r-MDP over interned indices with numpy: value iteration, Dyna-Q
backups and prioritized sweeping, all writing Q over (r-state, r-action id) pairs.

:class:`Compiled` lays one kind's :class:`~pyrelrl.learn.model.KindModel` out as arrays: a
*pair* per (r-state, offered r-action id), grouped by r-state, the modelled ones with their
mean reward and their successors' probabilities (CSR). The value of an r-state is the
highest Q of its pairs (the greedy rule), an outcome r-state's is 0, and a pair never taken
keeps the Q-table's value for it. A backup of a modelled pair is the expected one-step
return ``R(s, a) + gamma * sum_s' P(s' | s, a) V(s')``, moved towards by ``alpha``. With a
``prior`` of k pseudo-visits the target is shrunk towards the table's value of an unknown
pair, ``(n * target + k * q_init) / (n + k)`` for a pair taken n times: a pair seen once
no longer outranks one seen a hundred times on one lucky outcome (the limit n = 0 is the
value an untaken pair has anyway).
"""

from __future__ import annotations

import heapq
from collections.abc import Iterable

import numpy as np

from pyrelrl.learn.model import KindModel, is_terminal
from pyrelrl.learn.qtable import QTable

Queue = dict[tuple[int, int], float]
"""Prioritized sweeping's queue: (state index, r-action id) -> priority."""


class Compiled:
    """One kind's model and Q-values as arrays (see the module docstring)."""

    def __init__(self, model: KindModel, q: QTable, gamma: float, prior: float = 0.0) -> None:
        self.model = model
        self.q = q
        self.gamma = gamma
        self.prior = prior
        ns = len(model.states)
        states: list[int] = []
        actions: list[int] = []
        lo = np.zeros(ns, dtype=np.int64)
        hi = np.zeros(ns, dtype=np.int64)
        self.terminal = np.array([is_terminal(s) for s in model.states], dtype=bool)
        for i in range(ns):
            lo[i] = len(actions)
            if not self.terminal[i]:
                for a in sorted(model.offered.get(i, ())):
                    states.append(i)
                    actions.append(a)
            hi[i] = len(actions)
        self.lo, self.hi = lo, hi
        self.pair_state = np.array(states, dtype=np.int64)
        self.pair_action = np.array(actions, dtype=np.int64)
        self.pair_index = {(i, a): p for p, (i, a) in enumerate(zip(states, actions, strict=True))}
        n = len(actions)
        self.reward = np.zeros(n)
        self.visits = np.zeros(n)
        ptr = np.zeros(n + 1, dtype=np.int64)
        succ: list[int] = []
        prob: list[float] = []
        for p in range(n):
            key = (states[p], actions[p])
            row = model.counts.get(key)
            if row:
                total, count = model.rewards[key]
                self.reward[p] = total / count
                self.visits[p] = count
                tot = sum(row.values())
                for j, c in row.items():
                    succ.append(j)
                    prob.append(c / tot)
            ptr[p + 1] = len(succ)
        self.ptr = ptr
        self.succ = np.array(succ, dtype=np.int64)
        self.prob = np.array(prob)
        self.modelled = np.flatnonzero(ptr[1:] > ptr[:-1])
        self.src = np.repeat(np.arange(n), np.diff(ptr))  # the pair of each successor entry
        self.values = np.array(
            [q[model.states[i], a] for i, a in zip(states, actions, strict=True)], dtype=float
        )
        self.has_pairs = np.flatnonzero(hi > lo)
        self.v = self.state_values()
        self._pred: tuple[np.ndarray, np.ndarray] | None = None

    # -- values ----------------------------------------------------------------------------
    def state_values(self) -> np.ndarray:
        """V per r-state: the greedy maximum over its pairs; outcomes 0; r-states without a
        pair the Q-table's value of an unknown pair."""
        v = np.full(len(self.model.states), self.q.initial)
        v[self.terminal] = 0.0
        if len(self.has_pairs):
            v[self.has_pairs] = np.maximum.reduceat(self.values, self.lo[self.has_pairs])
        return v

    def targets(self, pairs: np.ndarray | None = None) -> np.ndarray:
        """The backed-up values of the modelled ``pairs`` (all modelled pairs when None)."""
        n = len(self.values)
        expect = np.bincount(self.src, weights=self.prob * self.v[self.succ], minlength=n)
        full = self.reward + self.gamma * expect
        if self.prior:
            full = (self.visits * full + self.prior * self.q.initial) / (self.visits + self.prior)
        return full[self.modelled if pairs is None else pairs]

    def target(self, p: int) -> float:
        lo, hi = self.ptr[p], self.ptr[p + 1]
        full = float(self.reward[p] + self.gamma * (self.prob[lo:hi] @ self.v[self.succ[lo:hi]]))
        if self.prior:
            n = self.visits[p]
            return float((n * full + self.prior * self.q.initial) / (n + self.prior))
        return full

    def backup(self, p: int, alpha: float) -> float:
        """Move pair ``p`` towards its target; returns the change."""
        old = self.values[p]
        self.values[p] = old + alpha * (self.target(p) - old)
        i = self.pair_state[p]
        self.v[i] = self.values[self.lo[i] : self.hi[i]].max()
        return float(self.values[p] - old)

    def predecessors(self, i: int) -> np.ndarray:
        """The modelled pairs that lead to r-state ``i`` with a positive probability."""
        if self._pred is None:
            order = np.argsort(self.succ, kind="stable")
            starts = np.searchsorted(self.succ[order], np.arange(len(self.model.states) + 1))
            self._pred = (self.src[order], starts)
        pairs, starts = self._pred
        return pairs[starts[i] : starts[i + 1]]

    # -- writing back ----------------------------------------------------------------------
    def write(self, pairs: Iterable[int] | None = None) -> int:
        """Copy the values of the modelled ``pairs`` (default: all) into the Q-table."""
        n = 0
        states = self.model.states
        for p in self.modelled if pairs is None else pairs:
            self.q[states[self.pair_state[p]], int(self.pair_action[p])] = float(self.values[p])
            n += 1
        return n

    def pessimistic_unseen(self) -> int:
        """Give every pair on offer but never taken the lowest modelled value (so it is
        chosen only where nothing taken is on offer); returns how many were set."""
        if not len(self.modelled):
            return 0
        low = float(self.values[self.modelled].min())
        taken = np.zeros(len(self.values), dtype=bool)
        taken[self.modelled] = True
        n = 0
        states = self.model.states
        for p in np.flatnonzero(~taken):
            key = (states[self.pair_state[p]], int(self.pair_action[p]))
            if key not in self.q.values:
                self.q[key] = low
                n += 1
        return n


def value_iteration(
    c: Compiled, *, tolerance: float = 1e-6, max_sweeps: int = 1000
) -> tuple[int, float]:
    """Synchronous value iteration over every modelled pair, from the current values,
    until no value moves more than ``tolerance``; writes the Q-table. Returns (sweeps,
    the last largest change)."""
    delta = 0.0
    sweeps = 0
    while sweeps < max_sweeps:
        sweeps += 1
        new = c.targets()
        delta = float(np.abs(new - c.values[c.modelled]).max()) if len(new) else 0.0
        c.values[c.modelled] = new
        c.v = c.state_values()
        if delta <= tolerance:
            break
    c.write()
    return sweeps, delta


def dyna_updates(c: Compiled, updates: int, alpha: float, rng: np.random.Generator) -> int:
    """Dyna-Q's planning: ``updates`` backups of modelled pairs drawn uniformly (expected
    backups over the model's successors); writes the Q-table. Returns the pairs changed."""
    if not len(c.modelled) or updates <= 0:
        return 0
    picks = c.modelled[rng.integers(len(c.modelled), size=updates)]
    for p in picks:
        c.backup(int(p), alpha)
    changed = np.unique(picks)
    c.write(changed)
    return len(changed)


def push(
    queue: Queue, heap: list[tuple[float, int, int]], key: tuple[int, int], prio: float
) -> None:
    """Queue ``key`` with ``prio`` unless it is queued already with a higher one."""
    if prio > queue.get(key, 0.0):
        queue[key] = prio
        heapq.heappush(heap, (-prio, key[0], key[1]))


def prioritized_sweeping(
    c: Compiled,
    queue: Queue,
    seeds: Iterable[tuple[int, int]],
    *,
    updates: int,
    alpha: float,
    theta: float,
) -> int:
    """Prioritized sweeping (Moore and Atkeson): the ``seeds`` pairs (just experienced) are
    queued by how much their backup would change them, then the ``updates`` most urgent
    pairs are backed up, each queueing the pairs that lead to its r-state. ``queue``
    carries the leftover priorities to the next call. Writes the Q-table; returns the
    number of backups."""
    heap = [(-p, i, a) for (i, a), p in queue.items()]
    heapq.heapify(heap)
    for key in seeds:
        p = c.pair_index.get(key)
        if p is not None and c.ptr[p + 1] > c.ptr[p]:
            prio = abs(c.target(p) - c.values[p])
            if prio > theta:
                push(queue, heap, key, prio)
    done = 0
    changed: set[int] = set()
    while heap and done < updates:
        neg, i, a = heapq.heappop(heap)
        if queue.get((i, a)) != -neg:
            continue  # a stale entry: the pair was re-queued with a higher priority
        del queue[i, a]
        p = c.pair_index[i, a]
        c.backup(p, alpha)
        changed.add(p)
        done += 1
        for pb in c.predecessors(i):
            prio = abs(c.target(int(pb)) - c.values[pb])
            if prio > theta:
                push(queue, heap, (int(c.pair_state[pb]), int(c.pair_action[pb])), prio)
    for key in [k for k, p in queue.items() if p <= theta]:
        del queue[key]
    c.write(sorted(changed))
    return done
