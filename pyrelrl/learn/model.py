"""The estimated r-MDP: counts of r-transitions and rewards over (r-state, r-action id) pairs.

The chapter's r-transition P(s'_R | a_R, s_R) (Definition 3) is estimated by counting: every
time r-action ``a`` is taken in r-state ``s`` and the next decision is made in r-state ``s'``,
``count[s, a, s']`` grows by one and the reward is added to ``reward[s, a]``. Episodes end in
r-states of their own, ``[terminal(Outcome)]`` (:func:`terminal`): the outcome is the
domain's name for how the episode ended (:meth:`~pyrelrl.registry.DomainSpec.terminal_outcome`,
e.g. ``mate`` or ``crash``), ``no_action`` when a kind was left without an r-action. A time
limit is not an outcome: a truncated episode's last step goes to its real next r-state, as the
learners bootstrap it. The r-actions on offer in each r-state are kept too (their union over
the instances seen), so that a solver knows which pairs compete.

Every r-state is interned to an index in the order it was first met; a model serialised and
read back keeps that order, so that solvers over the indices compute bit for bit the same.
"""

from __future__ import annotations

from collections.abc import Iterable, Iterator, Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any

from pyrelrl.engine import Term
from pyrelrl.learn.domain import RState
from pyrelrl.learn.qtable import term_from_json, term_to_json

TERMINAL = "terminal"
NO_ACTION = "no_action"
END = "end"
TRACE_END = "trace_end"
"""The outcome of a trace's last step (traces carry no final info)."""
PENDING = "__pending__"
"""Placeholder outcome of a terminal step until the episode's final info names it."""


def terminal(outcome: str) -> RState:
    """The r-state an episode ends in: ``[terminal(Outcome)]``."""
    return (Term(TERMINAL, outcome),)


def is_terminal(s: RState) -> bool:
    """Whether ``s`` is an outcome r-state (no decision is made there)."""
    return len(s) == 1 and isinstance(s[0], Term) and s[0].name == TERMINAL


def outcome_name(info: Mapping[str, Any]) -> str:
    """The default name of how an episode ended, from its final info: a string ``outcome``
    or ``reason`` field (KRK's ``mate``, the robot's ``goal``), ``crash`` when ``crashed``,
    ``goal`` when ``success``, else ``end``."""
    for key in ("outcome", "reason"):
        value = info.get(key)
        if isinstance(value, str) and value:
            return value
    if info.get("crashed") is True:
        return "crash"
    if info.get("success") is True:
        return "goal"
    return END


@dataclass
class KindModel:
    """Counts of one kind's r-transitions (see the module docstring)."""

    states: list[RState] = field(default_factory=list)
    index: dict[RState, int] = field(default_factory=dict)
    counts: dict[tuple[int, int], dict[int, int]] = field(default_factory=dict)
    """(state index, r-action id) -> {next state index: count}, in insertion order."""
    rewards: dict[tuple[int, int], list[float]] = field(default_factory=dict)
    """(state index, r-action id) -> [sum of rewards, count]."""
    offered: dict[int, set[int]] = field(default_factory=dict)
    """state index -> every r-action id offered there in some instance (or taken)."""

    def intern(self, s: RState) -> int:
        """The index of ``s``, new ones appended."""
        i = self.index.get(s)
        if i is None:
            i = self.index[s] = len(self.states)
            self.states.append(s)
        return i

    def offer(self, s: RState, ids: Iterable[int]) -> None:
        """Record that ``ids`` were on offer in an instance of ``s``."""
        self.offered.setdefault(self.intern(s), set()).update(ids)

    def add(self, s: RState, a: int, r: float, s2: RState, n: int = 1) -> None:
        """``n`` observations of ``a`` taken in ``s``, reward ``r`` each, next r-state ``s2``."""
        i, j = self.intern(s), self.intern(s2)
        self.offered.setdefault(i, set()).add(a)
        row = self.counts.setdefault((i, a), {})
        row[j] = row.get(j, 0) + n
        acc = self.rewards.setdefault((i, a), [0.0, 0])
        acc[0] += r * n
        acc[1] += n

    def merge(self, other: KindModel) -> None:
        """Add every count of ``other`` to this model."""
        for i, ids in other.offered.items():
            self.offer(other.states[i], ids)
        for (i, a), row in other.counts.items():
            s = other.states[i]
            ri = self.intern(s)
            mine = self.counts.setdefault((ri, a), {})
            for j, n in row.items():
                k = self.intern(other.states[j])
                mine[k] = mine.get(k, 0) + n
            total, visits = other.rewards[i, a]
            acc = self.rewards.setdefault((ri, a), [0.0, 0])
            acc[0] += total
            acc[1] += visits

    # -- reading ---------------------------------------------------------------------------
    def visits(self, s: RState, a: int) -> int:
        """How often ``a`` was taken in ``s``."""
        i = self.index.get(s)
        acc = None if i is None else self.rewards.get((i, a))
        return 0 if acc is None else int(acc[1])

    def pairs(self) -> list[tuple[RState, int]]:
        """Every (r-state, r-action id) taken at least once, in insertion order."""
        return [(self.states[i], a) for i, a in self.counts]

    def successors(self, s: RState, a: int) -> list[tuple[RState, float]]:
        """(next r-state, probability) of ``a`` in ``s``, most probable first."""
        i = self.index.get(s)
        row = {} if i is None else self.counts.get((i, a), {})
        total = sum(row.values())
        out = [(self.states[j], n / total) for j, n in row.items()]
        return sorted(out, key=lambda sp: (-sp[1], repr(sp[0])))

    def mean_reward(self, s: RState, a: int) -> float | None:
        """The mean reward observed for ``a`` in ``s`` (None when never taken)."""
        i = self.index.get(s)
        acc = None if i is None else self.rewards.get((i, a))
        return None if acc is None else acc[0] / acc[1]

    def offered_in(self, s: RState) -> list[int]:
        """The ids offered in ``s`` (sorted), those taken there included."""
        i = self.index.get(s)
        return [] if i is None else sorted(self.offered.get(i, ()))

    def decision_states(self) -> list[RState]:
        """The r-states where a decision was made or offered (outcomes left out)."""
        return [s for s in self.states if not is_terminal(s)]

    def transitions(self) -> int:
        """The number of observed steps."""
        return sum(int(acc[1]) for acc in self.rewards.values())

    # -- serialisation ---------------------------------------------------------------------
    def to_json(self) -> dict[str, Any]:
        return {
            "states": [term_to_json(list(s)) for s in self.states],
            "counts": [
                [i, a, [[j, n] for j, n in row.items()]] for (i, a), row in self.counts.items()
            ],
            "rewards": [[i, a, acc[0], acc[1]] for (i, a), acc in self.rewards.items()],
            "offered": [[i, sorted(ids)] for i, ids in self.offered.items()],
        }

    @classmethod
    def from_json(cls, data: Mapping[str, Any]) -> KindModel:
        m = cls()
        for s in data["states"]:
            m.intern(tuple(term_from_json(s)))
        for i, a, row in data["counts"]:
            m.counts[int(i), int(a)] = {int(j): int(n) for j, n in row}
        for i, a, total, n in data["rewards"]:
            m.rewards[int(i), int(a)] = [float(total), int(n)]
        for i, ids in data["offered"]:
            m.offered[int(i)] = {int(x) for x in ids}
        return m


@dataclass
class RModel:
    """The estimated r-MDP of every kind, and where its counts came from."""

    kinds: dict[str, KindModel] = field(default_factory=dict)
    sources: list[str] = field(default_factory=list)

    def kind(self, kind: str) -> KindModel:
        """The model of ``kind`` (created empty when new)."""
        return self.kinds.setdefault(kind, KindModel())

    def merge(self, other: RModel) -> None:
        for k, m in other.kinds.items():
            self.kind(k).merge(m)
        self.sources.extend(other.sources)

    def summary(self) -> dict[str, Any]:
        """Sizes per kind (for ``policy.json``)."""
        return {
            "sources": list(self.sources),
            "kinds": {
                k: {
                    "rstates": len(m.decision_states()),
                    "pairs": len(m.counts),
                    "transitions": m.transitions(),
                    "outcomes": sorted(str(s[0].args[0]) for s in m.states if is_terminal(s)),
                }
                for k, m in sorted(self.kinds.items())
            },
        }

    def to_json(self) -> dict[str, Any]:
        return {
            "sources": list(self.sources),
            "kinds": {k: m.to_json() for k, m in self.kinds.items()},
        }

    @classmethod
    def from_json(cls, data: Mapping[str, Any]) -> RModel:
        return cls(
            {k: KindModel.from_json(v) for k, v in data["kinds"].items()},
            list(data.get("sources", [])),
        )


@dataclass
class Step:
    """One decision of an episode: r-action ``a`` in ``s``, reward ``r``, next r-state."""

    s: RState
    a: int
    r: float
    s2: RState


@dataclass
class Tape:
    """One kind's steps of the current episode, committed to a model when it ends (the
    outcome of a terminal step is known only from the episode's final info)."""

    steps: list[Step] = field(default_factory=list)
    offers: list[tuple[RState, tuple[int, ...]]] = field(default_factory=list)

    def offer(self, s: RState, ids: Sequence[int]) -> None:
        if s and ids:
            self.offers.append((s, tuple(ids)))

    def step(
        self, s: RState, a: int, r: float, s2: RState, ids2: Sequence[int], done: bool
    ) -> None:
        """Record the step the learner is told about (the episode loop's ``step`` call)."""
        if done:
            # s2 == (): the environment ended the episode; else a kind had no r-action left.
            s2 = terminal(PENDING) if s2 == () else terminal(NO_ACTION)
        else:
            self.offer(s2, ids2)
        self.steps.append(Step(s, a, float(r), s2))

    def commit(self, model: KindModel, outcome: str) -> list[Step]:
        """Add the episode to ``model`` (naming its terminal outcome) and start a new one;
        returns the committed steps."""
        for s, ids in self.offers:
            model.offer(s, ids)
        pending = terminal(PENDING)
        done = [
            Step(st.s, st.a, st.r, terminal(outcome) if st.s2 == pending else st.s2)
            for st in self.steps
        ]
        for st in done:
            model.add(st.s, st.a, st.r, st.s2)
        self.steps, self.offers = [], []
        return done


def iter_facts(model: RModel) -> Iterator[Term]:
    """The model as ``r_transition/5``, ``r_reward/5`` and ``r_offered/3`` terms (kinds and
    r-states in a stable order, so that the same counts give the same file)."""
    for kind in sorted(model.kinds):
        m = model.kinds[kind]
        order = sorted(range(len(m.states)), key=lambda i: repr(m.states[i]))
        for i in order:
            s = list(m.states[i])
            ids = m.offered_in(m.states[i])
            if ids and not is_terminal(m.states[i]):
                yield Term("r_offered", kind, s, ids)
            for a in sorted(a for a in m.offered.get(i, ()) if (i, a) in m.counts):
                total, n = m.rewards[i, a]
                yield Term("r_reward", kind, s, a, total, n)
                row = m.counts[i, a]
                for j in sorted(row, key=lambda j: repr(m.states[j])):
                    yield Term("r_transition", kind, s, a, list(m.states[j]), row[j])
