"""The chapter's continuous actions: the discrete r-action's command plus the kernel-weighted
corrections of the expert registers of the same r-state, weighted by triangulation.

A register is (r-state, anchors, correction, prior weight). The anchors are ``K`` landmark
vectors ``(x, y)`` in the agent's frame (NaN where that landmark is absent), e.g. the goal and
the nearest door, wall, corner and obstacle. The correction is what the expert commanded minus
the command of the discrete action its step was cloned as.

Triangulation: a landmark seen at ``u`` from this agent and at ``v`` from the register's agent
puts, with the two landmarks laid on each other, the register's agent at ``u - v`` from this
one. The mean of ``u - v`` over the landmarks both saw estimates where the register's agent
stood; its length ``d`` in units of ``bandwidth`` gives the chapter's Gaussian kernel
``w = exp(-d^2)`` (times the register's prior weight). Registers that share no landmark with
the agent carry no weight. The chosen r-action's command plus the weighted mean of the
corrections is the continuous command; without a register of weight the command stays
discrete.

Why corrections and not the experts' commands: the chapter adds the weighted values to the
discrete r-action's values; adding the commands themselves would double every speed, while
adding how the expert deviated from its own coarse action refines the coarse action as the
chapter says, and is zero where the experts drove exactly the discrete command.
"""

from __future__ import annotations

from collections import defaultdict
from collections.abc import Sequence
from typing import Any

import numpy as np

from pyrelrl.learn.domain import RState


class TriangulatedRegisters:
    """Registers grouped by r-state, queried by triangulation and a Gaussian kernel."""

    def __init__(self, anchors: int, *, bandwidth: float = 1.0, min_weight: float = 1e-6):
        if anchors < 1:
            raise ValueError(f"need at least one anchor, not {anchors}")
        if not (np.isfinite(bandwidth) and bandwidth > 0):
            raise ValueError(f"bandwidth must be positive and finite, not {bandwidth!r}")
        self.anchors = anchors
        self.bandwidth = float(bandwidth)
        self.min_weight = min_weight
        self._a: dict[RState, list[np.ndarray]] = defaultdict(list)
        self._c: dict[RState, list[np.ndarray]] = defaultdict(list)
        self._w: dict[RState, list[float]] = defaultdict(list)

    def add(
        self,
        rstate: RState,
        anchors: np.ndarray,
        correction: Sequence[float],
        weight: float = 1.0,
    ) -> None:
        """One register: ``anchors`` of shape (K, 2), NaN rows for absent landmarks."""
        a = np.asarray(anchors, dtype=float)
        c = np.asarray(correction, dtype=float)
        w = float(weight)
        if a.shape != (self.anchors, 2):
            raise ValueError(f"anchors must have shape ({self.anchors}, 2), not {a.shape}")
        if not np.all(np.isfinite(c)):
            raise ValueError("register with a non-finite correction")
        if not (np.isfinite(w) and w > 0):
            raise ValueError(f"register weight must be positive and finite, not {weight!r}")
        self._a[rstate].append(a)
        self._c[rstate].append(c)
        self._w[rstate].append(w)

    def __len__(self) -> int:
        return sum(len(v) for v in self._a.values())

    def count(self, rstate: RState) -> int:
        return len(self._a.get(rstate, ()))

    def distances(self, rstate: RState, anchors: np.ndarray) -> np.ndarray:
        """Triangulated distance (metres, not scaled) from the agent to every register of
        ``rstate``; ``inf`` for a register that shares no landmark with the agent."""
        regs = self._a.get(rstate)
        if not regs:
            return np.zeros(0)
        A = np.stack(regs)  # (n, K, 2)
        u = np.asarray(anchors, dtype=float)
        if u.shape != (self.anchors, 2):
            raise ValueError(f"anchors must have shape ({self.anchors}, 2), not {u.shape}")
        shared = ~np.isnan(A[:, :, 0]) & ~np.isnan(u[None, :, 0])  # (n, K)
        diff = np.where(shared[:, :, None], u[None] - A, 0.0)
        n = shared.sum(axis=1)
        offset = diff.sum(axis=1) / np.maximum(n, 1)[:, None]
        d = np.hypot(offset[:, 0], offset[:, 1])
        return np.where(n > 0, d, np.inf)

    def correction(self, rstate: RState, anchors: np.ndarray) -> np.ndarray | None:
        """The weighted mean correction, or None when no register of ``rstate`` carries
        weight (relative to the r-state's mean prior weight)."""
        d = self.distances(rstate, anchors)
        if d.size == 0:
            return None
        prior = np.asarray(self._w[rstate], dtype=float)
        w = prior * np.exp(-((d / self.bandwidth) ** 2))
        total = float(w.sum())
        if total < self.min_weight * float(prior.mean()):
            return None
        C = np.stack(self._c[rstate])
        mean: np.ndarray = (w[:, None] * C).sum(axis=0) / total
        return mean

    def to_json(self) -> list[dict[str, Any]]:
        from pyrelrl.learn.qtable import term_to_json

        def row(a: np.ndarray) -> list[list[float] | None]:
            return [None if np.isnan(p[0]) else [round(float(v), 6) for v in p] for p in a]

        return [
            {
                "rstate": term_to_json(list(s)),
                "anchors": [row(a) for a in self._a[s]],
                "correction": [[round(float(v), 6) for v in c] for c in self._c[s]],
                "w": [round(v, 9) for v in self._w[s]],
            }
            for s in sorted(self._a, key=repr)
        ]

    @classmethod
    def from_json(
        cls, data: list[dict[str, Any]], anchors: int, **kw: Any
    ) -> TriangulatedRegisters:
        """Rows of :meth:`to_json` (an absent landmark is ``null``)."""
        from pyrelrl.learn.qtable import term_from_json

        db = cls(anchors, **kw)
        nan = [float("nan")] * 2
        for row in data:
            s = tuple(term_from_json(row["rstate"]))
            for a, c, w in zip(row["anchors"], row["correction"], row["w"], strict=True):
                db.add(s, np.array([nan if p is None else p for p in a], dtype=float), c, w)
        return db
