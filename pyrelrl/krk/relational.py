"""KRK as a relational learning problem: state terms, the environment, the Prolog domain.

The ground position lives in Python (:mod:`pyrelrl.krk.board`); every relation lives in
``domains/krk/rules.pl``. A white-to-move position becomes the term
``krk(N, sq(F, R), sq(F, R), sq(F, R))`` (white king, white rook, black king, 0-based), and a
white move the term ``move(Piece, sq(F, R), sq(F, R))``.
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from pyrelrl.engine import Prolog, Term, Var, qualified, t, to_key
from pyrelrl.errors import InputError
from pyrelrl.krk.board import Board, Move, Position
from pyrelrl.krk.game import MATE, ONGOING, KRKGame
from pyrelrl.krk.tablebase import Tablebase
from pyrelrl.learn import Domain, Induced, RState
from pyrelrl.paths import domain_dir

KIND = "krk"


def rules_path() -> Path:
    """The shipped ``domains/krk/rules.pl``."""
    return domain_dir("krk") / "rules.pl"


def sq_term(sq: tuple[int, int]) -> Term:
    """``sq(File, Rank)`` for a 0-based square."""
    return Term("sq", sq[0], sq[1])


def position_term(pos: Position, n: int) -> Term:
    """The state term of a white-to-move position on an n x n board."""
    return Term("krk", n, sq_term(pos.wk), sq_term(pos.wr), sq_term(pos.bk))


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


def leads_back(board: Board, pos: Position, action: Any, visited: set[Position]) -> bool:
    """Whether the white move term ``action`` from ``pos`` leads to a position (black to
    move) in ``visited``: the rule of ``avoid_revisits``, for play and for its diagnostics."""
    return board.apply(pos, term_move(action)) in visited


class KRKDomain(Domain):
    """The krk rules module, with applicability computed by its signature index.

    ``krk:fast_rstate_and_actions/3`` returns exactly what ``relrl:rstate_and_actions/5``
    returns (tested), evaluating the relations once per legal move rather than once per
    r-action clause.
    """

    def __init__(
        self,
        rules: str | Path | None = None,
        *,
        prolog: Prolog | None = None,
        learned: str | Path | None = None,
        cache_size: int = 200_000,
    ) -> None:
        self._cache: dict[Any, tuple[RState, dict[int, list[Any]]]] = {}
        self._codes: dict[int, Term] = {}
        self._rstates: dict[RState, RState] = {}
        self.cache_size = cache_size
        self.calls = 0
        super().__init__(rules or rules_path(), prolog=prolog, learned=learned)
        self.reindex()

    def clear_cache(self) -> None:
        """Forget cached answers (after the r-action set changed)."""
        self._cache.clear()

    def reindex(self) -> None:
        """Rebuild the Prolog-side signature index (after clauses were added or removed)."""
        self._cache.clear()
        self.prolog.query_once(qualified(self.module, "reindex"))

    def reset_learned(self) -> None:
        """Retract induced r-actions and rebuild the index."""
        super().reset_learned()
        if hasattr(self, "module"):
            self.reindex()

    def attach_learned(self, path: str | Path, *, load: bool = True) -> None:
        """As :meth:`Domain.attach_learned`, then reindex."""
        super().attach_learned(path, load=load)
        self.reindex()

    def consult_extra(self, path: str | Path) -> None:
        """As :meth:`Domain.consult_extra`, then reindex."""
        super().consult_extra(path)
        self.reindex()

    def induce(self, kind: str, state: Any, action: Any, provenance: str = "") -> Induced:
        """As :meth:`Domain.induce`, keeping the signature index and cache up to date."""
        res = super().induce(kind, state, action, provenance)
        if res.new:
            self._cache.clear()
            self.prolog.query_once(qualified(self.module, t("index_r_action", res.id)))
        return res

    def r_actions_with_post(self, feature: str, value: str) -> frozenset[int]:
        """Ids of the induced r-actions whose postcondition requires ``feature`` = ``value``."""
        res = self.prolog.query_once(
            t(
                "findall",
                Var("Id"),
                qualified(self.module, t("r_action_post", Var("Id"), feature, value)),
                Var("Ids"),
            )
        )
        assert res is not None
        return frozenset(int(i) for i in res["Ids"])

    def r_action_posts(self, ids: Iterable[int]) -> dict[int, tuple[str, dict[str, str]]]:
        """Per induced r-action of ``ids``, the piece it moves and its postcondition (feature
        -> required value); r-actions without a signature row (hand-written, fallback) are
        left out."""
        out: dict[int, tuple[str, dict[str, str]]] = {}
        for rid in ids:
            res = self.prolog.query_once(
                t(
                    ",",
                    qualified(self.module, t("r_action_piece", rid, Var("P"))),
                    t(
                        "findall",
                        [Var("F"), Var("V")],
                        qualified(self.module, t("r_action_post", rid, Var("F"), Var("V"))),
                        Var("Rows"),
                    ),
                )
            )
            if res is not None:
                out[rid] = (str(res["P"]), {str(f): str(v) for f, v in res["Rows"]})
        return out

    def _move(self, code: int) -> Term:
        m = self._codes.get(code)
        if m is None:
            piece = "rook" if code >> 16 else "king"
            frm, to = (code >> 8) & 255, code & 255
            m = Term("move", piece, Term("sq", frm >> 4, frm & 15), Term("sq", to >> 4, to & 15))
            self._codes[code] = m
        return m

    def rstate_and_actions(self, kind: str, state: Any) -> tuple[RState, dict[int, list[Any]]]:
        """r-state and applicable r-actions (fast path and cache for kind krk).

        Relations are pure functions of the state term, so answers are cached per state
        until the r-action set changes.
        """
        if kind != KIND:
            return super().rstate_and_actions(kind, state)
        hit = self._cache.get(state)
        if hit is not None:
            return hit
        self.calls += 1
        res = self.prolog.query_once(
            qualified(self.module, t("fast_rstate_and_codes", state, Var("R"), Var("A")))
        )
        assert res is not None
        rs = to_key(res["R"])
        rs = self._rstates.setdefault(rs, rs)
        move = self._move
        app = {p.args[0]: [move(c) for c in p.args[1]] for p in res["A"]}
        if len(self._cache) >= self.cache_size:
            self._cache.pop(next(iter(self._cache)))
        self._cache[state] = (rs, app)
        return rs, app

    def applicable(self, kind: str, state: Any) -> dict[int, list[Any]]:
        """Applicable r-actions (fast path for kind krk)."""
        return self.rstate_and_actions(kind, state)[1]

    def generic_rstate_and_actions(self, state: Any) -> tuple[RState, dict[int, list[Any]]]:
        """The library's own (slow, clause by clause) answer, for tests."""
        return Domain.rstate_and_actions(self, KIND, state)


@dataclass(frozen=True)
class Rewards:
    """Reward scheme: mate, every white move, and every failure (draw, capture, timeout)."""

    mate: float = 100.0
    step: float = -1.0
    fail: float = -100.0


class KRKEnv:
    """A :class:`~pyrelrl.learn.loop.RevisitingEnv` over :class:`KRKGame`.

    Starts are uniformly drawn won white-to-move positions (or ``starts`` in turn when
    given); black answers by the tablebase (``optimal``) or at random. Every episode's black
    replies are driven by a generator seeded from the episode seed. ``revisits`` tells
    whether a white move leads to a position (black to move) already met in this game.
    """

    kinds = (KIND,)

    def __init__(
        self,
        tablebase: Tablebase,
        *,
        defence: str = "optimal",
        max_moves: int = 50,
        rewards: Rewards | None = None,
        starts: Sequence[Position] | None = None,
        min_dtm: int = 1,
        max_dtm: int | None = None,
    ) -> None:
        self.tb = tablebase
        self.n = tablebase.n
        self.game = KRKGame(self.n, tablebase, defence=defence, max_moves=max_moves)
        self.rewards = rewards or Rewards()
        self.starts = list(starts) if starts is not None else None
        self.next_start: Position | None = None
        self.min_dtm = min_dtm
        self.max_dtm = max_dtm
        self._visited: set[Position] = set()  # positions (black to move) of this game

    def reset(self, *, seed: int | None = None) -> tuple[Any, dict[str, Any]]:
        """Start an episode; returns (state term, info)."""
        rng = np.random.default_rng(seed)
        self.game.rng = rng
        start = self.next_start
        self.next_start = None
        if start is None and self.starts is not None:
            start = self.starts[int(rng.integers(len(self.starts)))]
        if start is None:
            start = self.tb.sample_won_white(rng, self.min_dtm, self.max_dtm)
        pos = self.game.reset(start)
        self._visited = set()
        return position_term(pos, self.n), {"dtm": self.game.start_dtm}

    def revisits(self, kind: str, action: Any) -> bool:
        """Whether the white move ``action`` leads to a position met earlier in this game."""
        pos = self.game.position
        assert pos is not None
        return leads_back(self.game.board, pos, action, self._visited)

    def step(self, actions: Mapping[str, Any]) -> tuple[Any, float, bool, bool, dict[str, Any]]:
        """Play white's move and black's answer."""
        move = term_move(actions[KIND])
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
