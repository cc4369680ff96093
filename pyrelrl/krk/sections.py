"""KRK's own sections of the training TOML (``domains/krk/train.toml``).

``[environment]`` is the board and the game, ``[demonstrations]`` the experts whose games are
cloned and used for seeding, ``[rewards]`` what a game pays. Every key is optional; the
defaults are those of the shipped policy.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from pyrelrl.krk.board import MAX_SIZE, MIN_SIZE
from pyrelrl.krk.game import DEFENCES
from pyrelrl.krk.relational import Rewards

__all__ = ["Environment", "Experts", "Rewards"]


@dataclass(frozen=True)
class Environment:
    """``[environment]``: the board and the game white learns on."""

    size: int = field(default=8, metadata={"min": MIN_SIZE, "max": MAX_SIZE})
    defence: str = field(default="optimal", metadata={"choices": DEFENCES})
    """Black's replies: the tablebase's (``optimal``) or uniformly random ones."""
    max_moves: int = field(default=50, metadata={"min": 1})
    """White moves after which a game is a timeout."""
    min_dtm: int = field(default=1, metadata={"min": 1})
    """Training games start from won positions at least this many moves from mate."""
    max_dtm: int | None = field(default=None, metadata={"min": 1})
    """... and at most this many (none: any won position)."""


@dataclass(frozen=True)
class Experts:
    """``[demonstrations]``: the expert games that are cloned and used for seeding.

    Generated games are split between three experts, always in this order: the tablebase's
    optimal player (the rest), a noisy one that plays a random win-keeping move with
    probability ``noise`` (share ``noisy``), and a one-ply heuristic without a tablebase
    (share ``heuristic``).
    """

    games: int = field(default=2000, metadata={"min": 0})
    noisy: float = field(default=0.25, metadata={"min": 0.0, "max": 1.0})
    heuristic: float = field(default=0.25, metadata={"min": 0.0, "max": 1.0})
    noise: float = field(default=0.3, metadata={"min": 0.0, "max": 1.0})
    seed: int | None = None
    """RNG seed of the generated games (none: the run's ``seed``); expert i of the three
    plays from ``seed * 10 + i``."""
    clone_ties: bool = True
    """After every white move on the training board, the tablebase expert's other
    fastest-mating moves as extra frames (expert ``optimal-tie``): cloning then sees every
    move the optimal expert would have been content with."""
    files: tuple[str, ...] = ()
    """JSONL trace files (``pyrelrl krk traces``) instead of generated games, relative to
    the configuration file."""
