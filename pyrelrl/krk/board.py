"""Rules of king and rook against king (KRK) on an n x n board, with per-size lookup tables."""

from __future__ import annotations

from functools import cache
from typing import NamedTuple

from pyrelrl.errors import InputError

MIN_SIZE = 4
MAX_SIZE = 16

Square = tuple[int, int]
"""A square as (file, rank), both 0-based: (0, 0) is a1."""

KING_STEPS: tuple[Square, ...] = (
    (1, 0),
    (1, 1),
    (0, 1),
    (-1, 1),
    (-1, 0),
    (-1, -1),
    (0, -1),
    (1, -1),
)
ROOK_DIRS: tuple[Square, ...] = ((1, 0), (0, 1), (-1, 0), (0, -1))


class Move(NamedTuple):
    """One move: ``piece`` is ``"king"`` or ``"rook"``; ``frm`` and ``to`` are squares."""

    piece: str
    frm: Square
    to: Square


class Position(NamedTuple):
    """White king, white rook, black king and the side to move (``"w"`` or ``"b"``)."""

    wk: Square
    wr: Square
    bk: Square
    stm: str


def square_name(sq: Square) -> str:
    """Algebraic name of a square: (0, 0) -> ``"a1"``, (11, 11) -> ``"l12"``."""
    return f"{chr(97 + sq[0])}{sq[1] + 1}"


def chebyshev(a: Square, b: Square) -> int:
    """King distance between two squares."""
    return max(abs(a[0] - b[0]), abs(a[1] - b[1]))


def transform(sq: Square, n: int, sym: int) -> Square:
    """Image of ``sq`` under symmetry ``sym`` (0..7) of the n x n square; 0 is the identity."""
    f, r = sq
    if sym & 4:
        f, r = r, f
    if sym & 1:
        f = n - 1 - f
    if sym & 2:
        r = n - 1 - r
    return (f, r)


def transform_position(pos: Position, n: int, sym: int) -> Position:
    """Apply board symmetry ``sym`` to every piece of ``pos``."""
    return Position(
        transform(pos.wk, n, sym),
        transform(pos.wr, n, sym),
        transform(pos.bk, n, sym),
        pos.stm,
    )


class Board:
    """Move generation and rule checks for one board size; build it with :meth:`of`."""

    def __init__(self, n: int = 8) -> None:
        if not isinstance(n, int) or isinstance(n, bool) or not MIN_SIZE <= n <= MAX_SIZE:
            raise InputError(f"board size must be an integer in {MIN_SIZE}..{MAX_SIZE}, got {n!r}")
        self.n = n
        self.squares: tuple[Square, ...] = tuple((f, r) for r in range(n) for f in range(n))
        self._names = {sq: square_name(sq) for sq in self.squares}
        self._by_name = {name: sq for sq, name in self._names.items()}
        # Precomputed (target, Move) pairs: generation then only filters, never allocates moves.
        self._king_moves: dict[Square, tuple[tuple[Square, Move], ...]] = {}
        self._rook_rays: dict[Square, tuple[tuple[tuple[Square, Move], ...], ...]] = {}
        # A square together with its neighbours: the squares a king there controls or occupies.
        self._near: dict[Square, frozenset[Square]] = {}
        for sq in self.squares:
            steps = [(sq[0] + df, sq[1] + dr) for df, dr in KING_STEPS]
            targets = [t for t in steps if self.on_board(t)]
            self._king_moves[sq] = tuple((t, Move("king", sq, t)) for t in targets)
            self._near[sq] = frozenset([sq, *targets])
            rays = []
            for df, dr in ROOK_DIRS:
                ray = []
                t = (sq[0] + df, sq[1] + dr)
                while self.on_board(t):
                    ray.append((t, Move("rook", sq, t)))
                    t = (t[0] + df, t[1] + dr)
                if ray:
                    rays.append(tuple(ray))
            self._rook_rays[sq] = tuple(rays)
        # Squares strictly between two aligned squares; absent key = not on a common line.
        self._between: dict[tuple[Square, Square], frozenset[Square]] = {}
        for a in self.squares:
            for ray in self._rook_rays[a]:
                passed: list[Square] = []
                for t, _ in ray:
                    self._between[(a, t)] = frozenset(passed)
                    passed.append(t)

    @staticmethod
    @cache
    def of(n: int = 8) -> Board:
        """The shared board of size ``n`` (tables are built once per size)."""
        return Board(n)

    # --- squares and names -------------------------------------------------------------------

    def on_board(self, sq: Square) -> bool:
        """Whether ``sq`` lies on this board."""
        return 0 <= sq[0] < self.n and 0 <= sq[1] < self.n

    def name(self, sq: Square) -> str:
        """Algebraic name of a square of this board."""
        return self._names[sq]

    def parse(self, name: str, path: str | None = None, line: int | None = None) -> Square:
        """Square named ``name``; :class:`InputError` if malformed or off this board."""
        sq = self.parse_or_none(name)
        if sq is None:
            raise InputError(f"{name!r} is not a square of the {self.n}x{self.n} board", path, line)
        return sq

    def index(self, pos: Position) -> int:
        """Index of the piece placement in the tablebase arrays (side to move not included)."""
        n = self.n
        sq_count = n * n
        wk = pos.wk[0] + pos.wk[1] * n
        wr = pos.wr[0] + pos.wr[1] * n
        bk = pos.bk[0] + pos.bk[1] * n
        return (wk * sq_count + wr) * sq_count + bk

    def position_at(self, index: int, stm: str) -> Position:
        """Inverse of :meth:`index`."""
        n = self.n
        sq_count = n * n
        wk, rest = divmod(index, sq_count * sq_count)
        wr, bk = divmod(rest, sq_count)
        return Position((wk % n, wk // n), (wr % n, wr // n), (bk % n, bk // n), stm)

    def parse_or_none(self, name: object) -> Square | None:
        """Square named ``name``, or None if it is not one of this board."""
        return self._by_name.get(name) if isinstance(name, str) else None

    # --- rules -------------------------------------------------------------------------------

    def rook_attacks(self, rook: Square, target: Square, blocker: Square) -> bool:
        """Whether a rook on ``rook`` attacks ``target`` when only ``blocker`` can block it."""
        between = self._between.get((rook, target))
        return between is not None and blocker not in between

    def legal(self, pos: Position) -> bool:
        """Three distinct on-board squares, kings apart, and the side not to move not in check."""
        if pos.stm not in ("w", "b"):
            return False
        wk, wr, bk = pos.wk, pos.wr, pos.bk
        if not (self.on_board(wk) and self.on_board(wr) and self.on_board(bk)):
            return False
        if wk == wr or wr == bk or bk in self._near[wk]:
            return False
        # Only black can ever be in check; with white to move that would mean black left it.
        return pos.stm == "b" or not self.rook_attacks(wr, bk, wk)

    def in_check(self, pos: Position) -> bool:
        """Whether the side to move is in check (only black can be)."""
        return pos.stm == "b" and self.rook_attacks(pos.wr, pos.bk, pos.wk)

    def white_moves(self, pos: Position) -> list[Move]:
        """Legal white moves; the rook slides until a king blocks it and never captures."""
        wk, wr, bk = pos.wk, pos.wr, pos.bk
        near_bk = self._near[bk]
        out = [m for t, m in self._king_moves[wk] if t != wr and t not in near_bk]
        for ray in self._rook_rays[wr]:
            for t, m in ray:
                if t == wk or t == bk:
                    break
                out.append(m)
        return out

    def black_moves(self, pos: Position) -> list[Move]:
        """Legal black king moves, including capturing an unprotected rook."""
        wk, wr = pos.wk, pos.wr
        near_wk = self._near[wk]
        between = self._between
        out = []
        for t, m in self._king_moves[pos.bk]:
            if t in near_wk:
                continue
            if t != wr:
                # The black king no longer blocks the rook's line once it has moved away.
                line = between.get((wr, t))
                if line is not None and wk not in line:
                    continue
            out.append(m)
        return out

    def moves(self, pos: Position) -> list[Move]:
        """Legal moves of the side to move."""
        return self.white_moves(pos) if pos.stm == "w" else self.black_moves(pos)

    def is_capture(self, pos: Position, move: Move) -> bool:
        """Whether ``move`` is black taking the rook (which ends the game as a draw)."""
        return pos.stm == "b" and move.to == pos.wr

    def is_checkmate(self, pos: Position) -> bool:
        """Black to move, in check, with no legal move."""
        return self.in_check(pos) and not self.black_moves(pos)

    def is_stalemate(self, pos: Position) -> bool:
        """Side to move not in check and without a legal move."""
        return not self.in_check(pos) and not self.moves(pos)

    def apply(self, pos: Position, move: Move) -> Position:
        """Position after a legal non-capturing ``move`` (legality is the caller's business)."""
        if pos.stm == "w":
            if move.piece == "king":
                return Position(move.to, pos.wr, pos.bk, "b")
            return Position(pos.wk, move.to, pos.bk, "b")
        if move.to == pos.wr:
            raise ValueError("black captures the rook: the game is over, there is no position")
        return Position(pos.wk, pos.wr, move.to, "w")

    def is_legal_move(self, pos: Position, move: Move) -> bool:
        """Whether ``move`` is legal in the legal position ``pos``."""
        return move in self.moves(pos)

    def describe(self, pos: Position) -> dict[str, str]:
        """Piece placement by algebraic names, as used in traces."""
        return {
            "wk": self.name(pos.wk),
            "wr": self.name(pos.wr),
            "bk": self.name(pos.bk),
        }
