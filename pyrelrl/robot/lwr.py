"""LWR registers with a prior weight per register (robot continuous mode).

The robot's registers come from drivers of different speeds sampled at a fixed 10 Hz: a
driver at 0.25 m/s leaves 2.2 times as many registers per metre of route as one at 0.55 m/s,
so a plain kernel average over the registers near a situation is biased towards the slow
drivers. :class:`WeightedLWR` multiplies the Gaussian kernel exp(-d^2) by a prior weight per
register; :func:`pyrelrl.robot.relational.build_lwr` gives every register of a trace the
trace's metres per register, so that every trace counts by the route length it covers,
not by the time it took.
"""

from __future__ import annotations

from collections import defaultdict
from collections.abc import Sequence
from typing import Any

import numpy as np

from pyrelrl.learn import LWRDatabase
from pyrelrl.learn.domain import RState


class WeightedLWR(LWRDatabase):
    """:class:`~pyrelrl.learn.LWRDatabase` whose kernel weights are multiplied by a prior
    weight per register (1 by default, which gives the plain database's answers)."""

    def __init__(self, scale: Sequence[float], **kw: Any) -> None:
        super().__init__(scale, **kw)
        self._w: dict[RState, list[float]] = defaultdict(list)

    def add(
        self,
        rstate: RState,
        features: Sequence[float],
        command: Sequence[float],
        weight: float = 1.0,
    ) -> None:
        w = float(weight)
        if not (np.isfinite(w) and w > 0):
            raise ValueError(f"register weight must be positive and finite, not {weight!r}")
        super().add(rstate, features, command)
        self._w[rstate].append(w)

    def predict(self, rstate: RState, features: Sequence[float]) -> np.ndarray | None:
        """As :meth:`LWRDatabase.predict`, with weights prior * exp(-d^2); the minimum
        total weight is relative to the mean prior weight of the r-state."""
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
        mean = (w[:, None] * Y).sum(axis=0) / total
        if not self.linear or len(xs) <= X.shape[1] + 1:
            return mean
        Z = np.hstack([np.ones((len(xs), 1)), (X - x) / self.scale])
        WZ = Z * w[:, None]
        # The ridge scales with the weights so that it regularises as in the plain database.
        A = Z.T @ WZ + self.ridge * unit * np.eye(Z.shape[1])
        beta = np.linalg.solve(A, WZ.T @ Y)
        # Never extrapolate outside what the experts did in this r-state.
        return np.clip(beta[0], Y.min(axis=0), Y.max(axis=0))

    def to_json(self) -> list[dict]:
        rows = super().to_json()
        keys = sorted(self._x, key=repr)
        for row, key in zip(rows, keys, strict=True):
            row["w"] = [round(v, 9) for v in self._w[key]]
        return rows

    @classmethod
    def from_json(cls, data: list[dict], scale: Sequence[float], **kw: Any) -> WeightedLWR:
        """Rows of :meth:`to_json`; rows without ``w`` (plain registers) weigh 1."""
        from pyrelrl.learn.qtable import term_from_json

        db = cls(scale, **kw)
        for row in data:
            s = tuple(term_from_json(row["rstate"]))
            ws = row.get("w") or [1.0] * len(row["x"])
            for x, y, w in zip(row["x"], row["y"], ws, strict=True):
                db.add(s, x, y, w)
        return db
