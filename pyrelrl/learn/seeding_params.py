"""The parameters of the built-in seeding strategies (``[seeding]`` keys beside ``strategy``;
the strategies themselves live in :mod:`pyrelrl.learn.seeding`)."""

from __future__ import annotations

from dataclasses import dataclass, field


@dataclass(frozen=True)
class ReturnsParams:
    """Replay each demonstration backwards through the one-step Q-learning update."""

    alpha: float = field(default=0.1, metadata={"min": 0.0, "max": 1.0})
    gamma: float = field(default=0.9, metadata={"min": 0.0, "max": 1.0})
    sweeps: int = field(default=1, metadata={"min": 1})


@dataclass(frozen=True)
class PreferenceParams:
    """Q = base + scale * (chosen + 1/2) / (offered + 1) from one expert's choices."""

    expert: str = ""
    """Only frames of this expert ("" = every expert)."""
    base: float = 50.0
    scale: float = 50.0
    fallback_value: float = -1.0
    """Q of fallback r-actions (declared ``fallback/1`` in the rules)."""


@dataclass(frozen=True)
class PriorParams:
    """Q += weight * (share of the experts' frames in the r-state that chose the r-action)."""

    weight: float = 1.0


BUILTIN_STRATEGIES: dict[str, type | None] = {
    "none": None,
    "returns": ReturnsParams,
    "preference": PreferenceParams,
    "prior": PriorParams,
}
