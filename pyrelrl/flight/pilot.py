"""A learned policy as a pilot: features -> stick, each controller deciding with
:meth:`pyrelrl.learn.Policy.act` (the one greedy rule)."""

from __future__ import annotations

from collections.abc import Mapping

import numpy as np

from pyrelrl.flight.terms import StateBuilder, action_label, stick_of, uses_path_error
from pyrelrl.learn import Policy


class PolicyPilot:
    """The greedy policy of ``kinds`` (aileron kind, elevation kind) as a controller for
    :func:`pyrelrl.flight.fly.fly_mission` (evaluation, plots).

    Where no r-action applies a controller keeps its previous stick label (``nil`` at the
    start) and the event is counted in ``no_action``: an evaluation flight goes on, where a
    training episode would end. Instances are drawn from a generator reseeded at
    ``reset(seed)`` (the flight r-actions have one instance each, so it is rarely used).
    """

    def __init__(self, policy: Policy, kinds: tuple[str, str], seed: int = 0) -> None:
        self.policy = policy
        self.kinds = kinds
        self.seed = seed
        self.builder = StateBuilder(uses_path_error(kinds))
        self.reset()

    def reset(self, seed: int | None = None) -> None:
        if seed is not None:
            self.seed = seed
        self.rng = np.random.default_rng([self.seed, 7])
        self.builder.reset()
        self.labels = dict.fromkeys(self.kinds, "nil")
        self.no_action = 0

    def __call__(self, f: Mapping[str, float]) -> tuple[float, float]:
        state = self.builder(f)
        for k in self.kinds:
            decision = self.policy.act(k, state, self.rng)
            if decision.id is None:
                self.no_action += 1
            else:
                self.labels[k] = action_label(decision.action)
        return stick_of(self.labels, self.kinds)
