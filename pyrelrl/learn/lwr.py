"""Continuous actions by locally weighted regression over expert registers (chapter, robot).

A register is (r-state, continuous state features, continuous command). For the r-state the
discrete policy is in, the continuous command is the kernel-weighted regression of the
commands of the registers of the same r-state, with a Gaussian kernel w = exp(-d^2) on the
scaled distance d between feature vectors.

A register can carry a prior weight (1 by default) that multiplies its kernel weight: e.g.
the robot's drivers of different speeds, sampled at a fixed rate, leave different numbers of
registers per metre, and weighting each register by its trace's metres per register makes
every trace count by the route it covers rather than the time it took.
"""

from __future__ import annotations

from collections import defaultdict
from collections.abc import Sequence
from typing import Any

import numpy as np

from pyrelrl.learn.domain import RState


class LWRDatabase:
    """Registers grouped by r-state, queried by locally weighted (linear) regression."""

    def __init__(
        self,
        scale: Sequence[float],
        *,
        ridge: float = 1e-3,
        linear: bool = True,
        min_weight: float = 1e-6,
    ) -> None:
        self.scale = np.asarray(scale, dtype=float)
        if np.any(self.scale <= 0):
            raise ValueError("LWR feature scales must be positive")
        self.ridge = ridge
        self.linear = linear
        self.min_weight = min_weight
        self._x: dict[RState, list[np.ndarray]] = defaultdict(list)
        self._y: dict[RState, list[np.ndarray]] = defaultdict(list)
        self._w: dict[RState, list[float]] = defaultdict(list)

    def add(
        self,
        rstate: RState,
        features: Sequence[float],
        command: Sequence[float],
        weight: float = 1.0,
    ) -> None:
        """One register; ``weight`` is its prior weight (positive)."""
        x = np.asarray(features, dtype=float)
        y = np.asarray(command, dtype=float)
        w = float(weight)
        if x.shape != self.scale.shape:
            raise ValueError(f"expected {self.scale.size} features, got {x.size}")
        if not (np.all(np.isfinite(x)) and np.all(np.isfinite(y))):
            raise ValueError("register with non-finite values")
        if not (np.isfinite(w) and w > 0):
            raise ValueError(f"register weight must be positive and finite, not {weight!r}")
        self._x[rstate].append(x)
        self._y[rstate].append(y)
        self._w[rstate].append(w)

    def __len__(self) -> int:
        return sum(len(v) for v in self._x.values())

    def count(self, rstate: RState) -> int:
        return len(self._x.get(rstate, ()))

    def predict(self, rstate: RState, features: Sequence[float]) -> np.ndarray | None:
        """The regressed command, or ``None`` when the r-state has no register or every
        register is too far away to carry weight (relative to the r-state's mean prior)."""
        xs = self._x.get(rstate)
        if not xs:
            return None
        X = np.stack(xs)
        Y = np.stack(self._y[rstate])
        prior = np.asarray(self._w[rstate], dtype=float)
        x = np.asarray(features, dtype=float)
        if x.shape != self.scale.shape:
            raise ValueError(f"expected {self.scale.size} features, got {x.size}")
        d = np.linalg.norm((X - x) / self.scale, axis=1)
        w = prior * np.exp(-(d**2))
        unit = float(prior.mean())
        total = w.sum()
        if total < self.min_weight * unit:
            return None
        mean: np.ndarray = (w[:, None] * Y).sum(axis=0) / total
        if not self.linear or len(xs) <= X.shape[1] + 1:
            return mean
        # Weighted least squares on centred, scaled features; the ridge keeps it well posed
        # and scales with the prior weights, so that it regularises the same at any unit.
        Z = np.hstack([np.ones((len(xs), 1)), (X - x) / self.scale])
        WZ = Z * w[:, None]
        A = Z.T @ WZ + self.ridge * unit * np.eye(Z.shape[1])
        beta = np.linalg.solve(A, WZ.T @ Y)
        pred = beta[0]
        lo, hi = Y.min(axis=0), Y.max(axis=0)
        # Never extrapolate outside what the experts did in this r-state.
        clipped: np.ndarray = np.clip(pred, lo, hi)
        return clipped

    def to_json(self) -> list[dict]:
        from pyrelrl.learn.qtable import term_to_json

        return [
            {
                "rstate": term_to_json(list(s)),
                "x": np.stack(self._x[s]).tolist(),
                "y": np.stack(self._y[s]).tolist(),
                "w": [round(v, 9) for v in self._w[s]],
            }
            for s in sorted(self._x, key=repr)
        ]

    @classmethod
    def from_json(cls, data: list[dict], scale: Sequence[float], **kw: Any) -> LWRDatabase:
        """Rows of :meth:`to_json`; rows without ``w`` weigh 1 per register."""
        from pyrelrl.learn.qtable import term_from_json

        db = cls(scale, **kw)
        for row in data:
            s = tuple(term_from_json(row["rstate"]))
            ws = row.get("w") or [1.0] * len(row["x"])
            for x, y, w in zip(row["x"], row["y"], ws, strict=True):
                db.add(s, x, y, w)
        return db
