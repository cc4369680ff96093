"""Q seeding: how Q starts before any RL episode, from the experts' demonstrations.

A strategy is a callable ``strategy(domain, tables, demonstrations) -> report`` with an
``oracle`` attribute saying whether it uses knowledge beyond the traces and their rewards
(reported with every result). The built-in ones, by their ``[seeding] strategy`` name:

* ``returns``: replay each demonstration backwards through the one-step Q-learning update
  (the chapter's experiment 5);
* ``preference``: Q = base + scale * (chosen + 1/2) / (offered + 1), from how often one
  expert chose each r-action where it was offered;
* ``prior``: Q += weight * the share of the experts' frames in the r-state that chose it.

Domains add their own (KRK's tablebase judgement, an oracle) through their registry entry.
``post_bonus`` then adds fixed amounts to pairs whose r-action's postcondition requires a
given value.
"""

from __future__ import annotations

from collections import Counter
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any, Protocol

from pyrelrl.learn.cloning import Frame
from pyrelrl.learn.domain import Domain
from pyrelrl.learn.loop import offered
from pyrelrl.learn.qtable import QTable
from pyrelrl.learn.seeding_params import PreferenceParams, PriorParams, ReturnsParams


@dataclass(frozen=True)
class Transition:
    """A step of a trace: state, the expert's action per kind, reward, next state, done."""

    state: Any
    actions: Mapping[str, Any]
    reward: float | Mapping[str, float]
    next_state: Any
    done: bool


@dataclass
class Demonstrations:
    """What the experts showed: frames for cloning (in the order they are cloned) and
    episodes of transitions for seeding. ``sources`` names the trace files."""

    frames: list[Frame] = field(default_factory=list)
    episodes: list[list[Transition]] = field(default_factory=list)
    sources: list[str] = field(default_factory=list)

    def summary(self) -> dict[str, Any]:
        experts = Counter(f.expert for f in self.frames if f.expert)
        return {
            "frames": len(self.frames),
            "episodes": len(self.episodes),
            "transitions": sum(len(e) for e in self.episodes),
            "sources": list(self.sources),
            "frames_per_expert": dict(sorted(experts.items())),
        }


class SeedingStrategy(Protocol):
    """See the module docstring."""

    oracle: bool

    def __call__(
        self, domain: Domain, tables: Mapping[str, QTable], demos: Demonstrations
    ) -> dict[str, Any]: ...


def seed_q(
    domain: Domain,
    tables: Mapping[str, QTable],
    episodes: Iterable[Sequence[Transition]],
    *,
    alpha: float = 0.1,
    gamma: float = 0.9,
    sweeps: int = 1,
) -> dict[str, int]:
    """Apply the one-step Q-learning update to every expert transition, ``sweeps`` times,
    each episode replayed backwards so that rewards flow to earlier steps in one sweep.

    Transitions whose action no r-action covers are skipped (counted in the result).
    """
    episodes = [list(e) for e in episodes]
    skipped = dict.fromkeys(tables, 0)
    cache: dict[tuple[str, int, int], Any] = {}
    for _ in range(sweeps):
        for ei, episode in enumerate(episodes):
            for ti in range(len(episode) - 1, -1, -1):
                tr = episode[ti]
                for kind, q in tables.items():
                    key = (kind, ei, ti)
                    if key not in cache:
                        s, _ = domain.rstate_and_actions(kind, tr.state)
                        a = domain.covering(kind, tr.state, tr.actions[kind])
                        if tr.done:
                            s2, ids2 = (), []
                        else:
                            s2, app2 = domain.rstate_and_actions(kind, tr.next_state)
                            ids2 = sorted(app2)
                        cache[key] = (s, a, s2, ids2)
                    s, a, s2, ids2 = cache[key]
                    if a is None:
                        skipped[kind] += 1
                        continue
                    r = tr.reward[kind] if isinstance(tr.reward, Mapping) else tr.reward
                    target = r if tr.done or not ids2 else r + gamma * q.max(s2, ids2)
                    q[s, a] = q[s, a] + alpha * (target - q[s, a])
    return skipped


@dataclass(frozen=True)
class ReturnsSeeding:
    """``returns``: :func:`seed_q` over the demonstrations' episodes."""

    params: ReturnsParams
    oracle: bool = False

    def __call__(
        self, domain: Domain, tables: Mapping[str, QTable], demos: Demonstrations
    ) -> dict[str, Any]:
        p = self.params
        skipped = seed_q(
            domain, tables, demos.episodes, alpha=p.alpha, gamma=p.gamma, sweeps=p.sweeps
        )
        return {"skipped": skipped}


@dataclass(frozen=True)
class PreferenceSeeding:
    """``preference``: see the module docstring; fallback r-actions get ``fallback_value``."""

    params: PreferenceParams
    oracle: bool = False

    def __call__(
        self, domain: Domain, tables: Mapping[str, QTable], demos: Demonstrations
    ) -> dict[str, Any]:
        p = self.params
        fallbacks = domain.fallbacks()
        used = 0
        for kind, q in tables.items():
            chosen: Counter[tuple[Any, int]] = Counter()
            avail: Counter[tuple[Any, int]] = Counter()
            for f in demos.frames:
                if kind not in f.actions or (p.expert and f.expert != p.expert):
                    continue
                used += 1
                rs, app = domain.rstate_and_actions(kind, f.state)
                for rid, moves in offered(app, domain.last_resorts()).items():
                    avail[rs, rid] += 1
                    if f.actions[kind] in moves:
                        chosen[rs, rid] += 1
            for key, n in avail.items():
                fallback = key[1] in fallbacks
                q[key] = (
                    p.fallback_value
                    if fallback
                    else p.base + p.scale * (chosen[key] + 0.5) / (n + 1.0)
                )
        return {"frames": used}


@dataclass(frozen=True)
class PriorSeeding:
    """``prior``: see the module docstring (the covering r-action of each frame counts)."""

    params: PriorParams
    oracle: bool = False

    def __call__(
        self, domain: Domain, tables: Mapping[str, QTable], demos: Demonstrations
    ) -> dict[str, Any]:
        counts: dict[str, Counter[tuple[Any, int]]] = {k: Counter() for k in tables}
        for f in demos.frames:
            for k in tables:
                if k not in f.actions:
                    continue
                s, _ = domain.rstate_and_actions(k, f.state)
                rid = domain.covering(k, f.state, f.actions[k])
                if rid is not None:
                    counts[k][s, rid] += 1
        for k, q in tables.items():
            totals: Counter[Any] = Counter()
            for (s, _), n in counts[k].items():
                totals[s] += n
            for (s, rid), n in counts[k].items():
                q[s, rid] = q[s, rid] + self.params.weight * n / totals[s]
        return {"pairs": {k: len(c) for k, c in counts.items()}}


BUILTIN = {"returns": ReturnsSeeding, "preference": PreferenceSeeding, "prior": PriorSeeding}


def add_post_bonus(
    domain: Domain, tables: Mapping[str, QTable], bonus: Mapping[str, Mapping[str, float]]
) -> dict[str, int]:
    """Add ``bonus[feature][value]`` to every seeded pair whose r-action's postcondition
    requires ``feature`` = ``value``; returns how many pairs each entry changed."""
    changed: dict[str, int] = {}
    for feature, values in bonus.items():
        for value, delta in values.items():
            n = 0
            for kind, q in tables.items():
                ids = domain.r_actions_with_post(kind, feature, value)
                keys = [key for key in q.values if key[1] in ids]
                for key in keys:
                    q[key] = q[key] + delta
                n += len(keys)
            changed[f"{feature}={value}"] = n
    return changed
