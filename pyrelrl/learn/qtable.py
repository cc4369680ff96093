"""The Q-table over (r-state, r-action id) pairs, with JSON round-trip of Prolog terms."""

from __future__ import annotations

import math
from collections.abc import Iterable, Sequence
from typing import Any

import numpy as np

from pyrelrl.engine import String, Term
from pyrelrl.learn.rstates import RState, canonical_rstate


class QTable:
    """Q-values with a default for unseen pairs (the chapter initialises them to -1)."""

    def __init__(self, initial: float = -1.0) -> None:
        self.initial = float(initial)
        self.values: dict[tuple[RState, int], float] = {}

    def __getitem__(self, key: tuple[RState, int]) -> float:
        return self.values.get(key, self.initial)

    def __setitem__(self, key: tuple[RState, int], value: float) -> None:
        if not math.isfinite(value):
            raise ValueError(f"non-finite Q-value {value} for {key}")
        self.values[key] = float(value)

    def __len__(self) -> int:
        return len(self.values)

    def max(self, s: RState, ids: Iterable[int]) -> float:
        """max over ``ids`` of Q(s, id); the initial value when ``ids`` is empty."""
        get, initial = self.values.get, self.initial
        return max([get((s, a), initial) for a in ids], default=initial)

    def greedy(self, s: RState, ids: Sequence[int], rng: np.random.Generator) -> int:
        """The best id in ``s`` among ``ids``; ties broken uniformly at random."""
        get, initial = self.values.get, self.initial
        qs = [get((s, a), initial) for a in ids]
        best = max(qs)
        tied = [a for a, q in zip(ids, qs, strict=True) if q == best]
        return tied[0] if len(tied) == 1 else tied[int(rng.integers(len(tied)))]

    def rstates(self) -> list[RState]:
        """Every r-state that has at least one Q-value, in a stable order."""
        return sorted({s for s, _ in self.values}, key=repr)

    def policy(self) -> dict[RState, int]:
        """The greedy r-action per r-state over the pairs seen (lowest id on ties)."""
        best: dict[RState, tuple[float, int]] = {}
        for (s, a), q in self.values.items():
            cur = best.get(s)
            if cur is None or q > cur[0] or (q == cur[0] and a < cur[1]):
                best[s] = (q, a)
        return {s: a for s, (_, a) in best.items()}

    # -- serialisation --------------------------------------------------------------------
    def to_json(self) -> dict[str, Any]:
        rows = [
            [term_to_json(list(s)), a, q]
            for (s, a), q in sorted(self.values.items(), key=lambda kv: (repr(kv[0][0]), kv[0][1]))
        ]
        return {"initial": self.initial, "entries": rows}

    @classmethod
    def from_json(cls, data: dict[str, Any]) -> QTable:
        table = cls(float(data["initial"]))
        for s, a, q in data["entries"]:
            table.values[(canonical_rstate(term_from_json(s)), int(a))] = float(q)
        return table


def term_to_json(value: Any) -> Any:
    """Prolog value (decoded) -> JSON-safe structure, exactly invertible."""
    if isinstance(value, Term):
        return {"f": value.name, "a": [term_to_json(a) for a in value.args]}
    if isinstance(value, String):
        return {"s": str(value)}
    if isinstance(value, list | tuple):
        return [term_to_json(v) for v in value]
    return value


def term_from_json(value: Any) -> Any:
    """Inverse of :func:`term_to_json` (lists come back as tuples, so they hash)."""
    if isinstance(value, dict):
        if "f" in value:
            return Term(value["f"], *[term_from_json(a) for a in value["a"]])
        return String(value["s"])
    if isinstance(value, list):
        return tuple(term_from_json(v) for v in value)
    return value
