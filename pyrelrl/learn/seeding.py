"""Q seeding: replay the experts' transitions through the Q-update before any learning."""

from __future__ import annotations

from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass
from typing import Any

from pyrelrl.learn.domain import Domain
from pyrelrl.learn.qtable import QTable


@dataclass(frozen=True)
class Transition:
    """A step of a trace: state, the expert's action per kind, reward, next state, done."""

    state: Any
    actions: Mapping[str, Any]
    reward: float | Mapping[str, float]
    next_state: Any
    done: bool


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
