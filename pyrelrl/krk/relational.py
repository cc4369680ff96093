"""KRK as a relational learning problem: state terms, the environment, the Prolog domain.

The ground position lives in Python (:mod:`pyrelrl.krk.board`); every relation lives in
``domains/krk/rules.pl``. A white-to-move position becomes the term
``krk(N, sq(F, R), sq(F, R), sq(F, R))`` (white king, white rook, black king, 0-based), and a
white move the term ``move(Piece, sq(F, R), sq(F, R))``.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from pyrelrl.engine import Prolog, Term
from pyrelrl.errors import InputError
from pyrelrl.krk.board import Board, Move, Position
from pyrelrl.krk.fastpath import KRKDomain
from pyrelrl.krk.game import MATE, ONGOING, KRKGame
from pyrelrl.krk.tablebase import Tablebase
from pyrelrl.paths import domain_dir

KIND = "krk"
#: Answers a KRK Domain keeps: games and training revisit the same positions over and over.
CACHE_SIZE = 200_000


def rules_path() -> Path:
    """The shipped ``domains/krk/rules.pl``."""
    return domain_dir("krk") / "rules.pl"


def fallback_path() -> Path:
    """The shipped fallback r-actions ``domains/krk/fallback.pl`` (consulted after cloning:
    ``[r_actions] extra = ["fallback.pl"]``)."""
    return domain_dir("krk") / "fallback.pl"


def sq_term(sq: tuple[int, int]) -> Term:
    """``sq(File, Rank)`` for a 0-based square."""
    # Integer arguments need no freezing: the raw constructor (games build terms every ply).
    return Term.from_args("sq", (int(sq[0]), int(sq[1])))


def position_term(pos: Position, n: int) -> Term:
    """The state term of a white-to-move position on an n x n board."""
    return Term.from_args("krk", (int(n), sq_term(pos.wk), sq_term(pos.wr), sq_term(pos.bk)))


def _sq_of(term: Any) -> tuple[int, int]:
    if not isinstance(term, Term) or term.name != "sq" or term.arity != 2:
        raise InputError(f"not a square term sq(F, R): {term!r}")
    f, r = term.args
    if not isinstance(f, int) or not isinstance(r, int):
        raise InputError(f"square coordinates must be integers: {term!r}")
    return (f, r)


def term_position(term: Any) -> tuple[int, Position]:
    """(board size, white-to-move position) of a state term; :class:`InputError` if malformed."""
    if not isinstance(term, Term) or term.name != "krk" or term.arity != 4:
        raise InputError(f"not a KRK state term krk(N, WK, WR, BK): {term!r}")
    n = term.args[0]
    if not isinstance(n, int):
        raise InputError(f"board size must be an integer: {term!r}")
    return n, Position(_sq_of(term.args[1]), _sq_of(term.args[2]), _sq_of(term.args[3]), "w")


def move_term(move: Move) -> Term:
    """``move(Piece, From, To)``."""
    return Term("move", move.piece, sq_term(move.frm), sq_term(move.to))


def term_move(term: Any) -> Move:
    """Inverse of :func:`move_term`; :class:`InputError` if malformed."""
    if not isinstance(term, Term) or term.name != "move" or term.arity != 3:
        raise InputError(f"not a move term move(Piece, From, To): {term!r}")
    piece = term.args[0]
    if piece not in ("king", "rook"):
        raise InputError(f"move piece must be king or rook: {term!r}")
    return Move(piece, _sq_of(term.args[1]), _sq_of(term.args[2]))


#: Move terms already converted by :func:`cached_move` (the fast path shares its move terms,
#: so these lookups compare by identity).
_MOVES: dict[Term, Move] = {}


def cached_move(term: Any) -> Move:
    """:func:`term_move`, remembered per move term (games ask for the same ones every ply)."""
    move = _MOVES.get(term)
    if move is None:
        move = term_move(term)
        if len(_MOVES) < 1_000_000:
            _MOVES[term] = move
    return move


def leads_back(board: Board, pos: Position, action: Any, visited: set[Position]) -> bool:
    """Whether the white move term ``action`` from ``pos`` leads to a position (black to
    move) in ``visited``: the rule of ``avoid_revisits``, for play and for its diagnostics."""
    if not visited:
        return False
    return board.apply(pos, cached_move(action)) in visited


def krk_domain(
    rules: str | Path | None = None,
    *,
    prolog: Prolog | None = None,
    learned: str | Path | None = None,
    cache_size: int = CACHE_SIZE,
    fast: bool = True,
) -> KRKDomain:
    """The krk rules module as a :class:`KRKDomain`, caching answers by default; ``fast``
    answers the per-step call through ``domains/krk/fast.pl`` (``False``: relrl's generic
    index, the same answers)."""
    return KRKDomain(
        rules or rules_path(), prolog=prolog, learned=learned, cache_size=cache_size, fast=fast
    )


@dataclass(frozen=True)
class Rewards:
    """Reward scheme: mate, every white move, and every failure (draw, capture, timeout)."""

    mate: float = 100.0
    step: float = -1.0
    fail: float = -100.0


class KRKEnv:
    """A :class:`~pyrelrl.learn.loop.RevisitingEnv` over :class:`KRKGame`.

    Starts are uniformly drawn won white-to-move positions (or
    ``reset(options={"start": position})``'s); black answers by the tablebase
    (``optimal``) or at random. Every episode's black replies are driven by a generator
    seeded from the episode seed. ``revisits`` tells whether a white move leads to a
    position (black to move) already met in this game.
    """

    kinds = (KIND,)

    def __init__(
        self,
        tablebase: Tablebase,
        *,
        defence: str = "optimal",
        max_moves: int = 50,
        rewards: Rewards | None = None,
        min_dtm: int = 1,
        max_dtm: int | None = None,
    ) -> None:
        self.tb = tablebase
        self.n = tablebase.n
        self.game = KRKGame(self.n, tablebase, defence=defence, max_moves=max_moves)
        self.rewards = rewards or Rewards()
        self.min_dtm = min_dtm
        self.max_dtm = max_dtm
        self._visited: set[Position] = set()  # positions (black to move) of this game

    def reset(
        self, *, seed: int | None = None, options: dict[str, Any] | None = None
    ) -> tuple[Any, dict[str, Any]]:
        """Start an episode (from ``options["start"]``, a white-to-move :class:`Position`,
        when given); returns (state term, info)."""
        rng = np.random.default_rng(seed)
        self.game.rng = rng
        start = (options or {}).get("start")
        if start is None:
            start = self.tb.sample_won_white(rng, self.min_dtm, self.max_dtm)
        pos = self.game.reset(start)
        self._visited = set()
        return position_term(pos, self.n), {"dtm": self.game.start_dtm}

    def revisits(self, kind: str, action: Any) -> bool:
        """Whether the white move ``action`` leads to a position met earlier in this game."""
        if not self._visited:  # the first move of a game (asked once per instance on offer)
            return False
        pos = self.game.position
        assert pos is not None
        return leads_back(self.game.board, pos, action, self._visited)

    def step(self, actions: Mapping[str, Any]) -> tuple[Any, float, bool, bool, dict[str, Any]]:
        """Play white's move and black's answer."""
        move = cached_move(actions[KIND])
        before = self.game.position
        outcome = self.game.play_white(move)
        assert before is not None
        self._visited.add(self.game.board.apply(before, move))
        r = self.rewards
        info: dict[str, Any] = {}
        if outcome == ONGOING:
            assert self.game.position is not None
            return position_term(self.game.position, self.n), r.step, False, False, info
        info = {
            "outcome": outcome,
            "mate": outcome == MATE,
            "moves": self.game.white_moves_made,
            "dtm": self.game.start_dtm,
        }
        reward = r.step + (r.mate if outcome == MATE else r.fail)
        state = position_term(self.game.position, self.n) if self.game.position else None
        return state, reward, True, False, info


def sample_states(kind: str, n: int, seed: int, size: int = 8) -> list[Term]:
    """``n`` won white-to-move 8x8 positions as state terms (for ``pyrelrl check``)."""
    if kind != KIND:
        return []
    tb = Tablebase.load_or_build(size)
    rng = np.random.default_rng(seed)
    return [position_term(tb.sample_won_white(rng), size) for _ in range(n)]
