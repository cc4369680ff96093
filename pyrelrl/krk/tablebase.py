"""Exact KRK tablebase: queries, best moves, summaries, CSV export and an on-disk cache."""

from __future__ import annotations

import io
import os
import time
import zipfile
from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from numpy.typing import NDArray

from pyrelrl.errors import InputError
from pyrelrl.fileio import atomic_write_bytes, atomic_write_text
from pyrelrl.krk import retrograde
from pyrelrl.krk.board import MAX_SIZE, MIN_SIZE, Board, Move, Position

FORMAT_VERSION = 1


def cache_dir() -> Path:
    """Folder of cached tablebases: ``$PYRELRL_CACHE/krk`` or ``~/.cache/pyrelrl/krk``."""
    base = os.environ.get("PYRELRL_CACHE")
    root = Path(base) if base else Path.home() / ".cache" / "pyrelrl"
    return root / "krk"


def cache_path(n: int) -> Path:
    """Where the tablebase of size ``n`` is cached."""
    return cache_dir() / f"tb_{n}.npz"


@dataclass(frozen=True)
class SideSummary:
    """Counts for one side to move: legal positions, draws, and wins by distance to mate."""

    legal: int
    draws: int
    wins: dict[int, int]

    @property
    def max_dtm(self) -> int | None:
        """Longest distance to mate, or None if nothing is won."""
        return max(self.wins) if self.wins else None


class Tablebase:
    """Distance to mate (white moves) of every legal KRK position on one board size."""

    def __init__(self, n: int, wtm: NDArray[np.int16], btm: NDArray[np.int16]) -> None:
        self.board = Board.of(n)
        self.n = n
        size = (n * n) ** 3
        for name, arr in (("wtm", wtm), ("btm", btm)):
            if arr.shape != (size,) or arr.dtype != np.int16:
                raise ValueError(
                    f"{name} must be int16 of shape ({size},), got {arr.dtype} {arr.shape}"
                )
        self._wtm = wtm
        self._btm = btm
        self.build_seconds: float | None = None

    # --- construction and cache ------------------------------------------------------------

    @classmethod
    def build(cls, n: int) -> Tablebase:
        """Solve the board of size ``n`` from scratch."""
        Board.of(n)  # validates n with an InputError
        start = time.perf_counter()
        wtm, btm = retrograde.solve(n)
        tb = cls(n, wtm, btm)
        tb.build_seconds = time.perf_counter() - start
        return tb

    def save(self, path: str | Path) -> None:
        """Write the tablebase as a compressed ``.npz`` (atomically)."""
        buf = io.BytesIO()
        np.savez_compressed(
            buf,
            version=np.int64(FORMAT_VERSION),
            n=np.int64(self.n),
            wtm=self._wtm,
            btm=self._btm,
        )
        atomic_write_bytes(path, buf.getvalue())

    @classmethod
    def load(cls, path: str | Path) -> Tablebase:
        """Read a file written by :meth:`save`; :class:`InputError` if unreadable or wrong."""
        try:
            with np.load(path, allow_pickle=False) as data:
                version = int(data["version"])
                n = int(data["n"])
                wtm = data["wtm"]
                btm = data["btm"]
        except (OSError, ValueError, KeyError, EOFError, zipfile.BadZipFile) as exc:
            raise InputError(f"cannot read KRK tablebase: {exc}", path) from exc
        if version != FORMAT_VERSION:
            raise InputError(f"tablebase format {version}, expected {FORMAT_VERSION}", path)
        if not MIN_SIZE <= n <= MAX_SIZE:
            raise InputError(f"tablebase board size {n} outside {MIN_SIZE}..{MAX_SIZE}", path)
        size = (n * n) ** 3
        for name, arr in (("wtm", wtm), ("btm", btm)):
            if arr.shape != (size,) or arr.dtype != np.int16:
                raise InputError(
                    f"array {name} has {arr.dtype} {arr.shape}, not int16 ({size},)",
                    path,
                )
            if arr.min() < retrograde.ILLEGAL:
                raise InputError(f"array {name} holds codes below {retrograde.ILLEGAL}", path)
        return cls(n, wtm, btm)

    @classmethod
    def load_or_build(cls, n: int = 8, path: str | Path | None = None) -> Tablebase:
        """Cached tablebase of size ``n``; a missing or damaged cache file is rebuilt."""
        target = Path(path) if path is not None else cache_path(n)
        if target.exists():
            try:
                tb = cls.load(target)
                if tb.n == n:
                    return tb
            except InputError:
                pass  # a cache is disposable: rebuild and overwrite it below
        tb = cls.build(n)
        tb.save(target)
        return tb

    # --- queries -------------------------------------------------------------------------------

    def _code(self, pos: Position) -> int:
        if not self.board.legal(pos):
            raise InputError(f"illegal {self.n}x{self.n} KRK position {pos}")
        table = self._wtm if pos.stm == "w" else self._btm
        return int(table[self.board.index(pos)])

    def dtm(self, pos: Position) -> int | None:
        """White moves to mate under best play, or None for a draw."""
        code = self._code(pos)
        return None if code == retrograde.DRAW else code

    def result(self, pos: Position) -> str:
        """``"win"`` or ``"draw"`` (for white)."""
        return "draw" if self._code(pos) == retrograde.DRAW else "win"

    def best_white_moves(self, pos: Position) -> list[Move]:
        """White moves that mate fastest; every legal move when the position is a draw."""
        if pos.stm != "w":
            raise InputError(f"best_white_moves needs white to move, got {pos}")
        code = self._code(pos)
        moves = self.board.white_moves(pos)
        if code == retrograde.DRAW:
            return moves
        n, sc = self.n, self.n * self.n
        wk, wr, bk = pos.wk, pos.wr, pos.bk
        bk_i = bk[0] + bk[1] * n
        # Successor indices by arithmetic, looked up in one fancy-indexing call (~4x faster).
        king_rest = (wr[0] + wr[1] * n) * sc + bk_i
        rook_base = (wk[0] + wk[1] * n) * sc * sc + bk_i
        idx = [
            (m.to[0] + m.to[1] * n) * sc * sc + king_rest
            if m.piece == "king"
            else rook_base + (m.to[0] + m.to[1] * n) * sc
            for m in moves
        ]
        best = self._btm[idx] == code - 1
        return [m for m, ok in zip(moves, best.tolist(), strict=True) if ok]

    def best_black_moves(self, pos: Position) -> list[Move]:
        """Longest resistance when lost; when drawing, captures first, else moves that keep it."""
        if pos.stm != "b":
            raise InputError(f"best_black_moves needs black to move, got {pos}")
        code = self._code(pos)
        moves = self.board.black_moves(pos)
        wr = pos.wr
        if code == retrograde.DRAW:
            captures = [m for m in moves if m.to == wr]
            if captures:
                return captures
        moves = [m for m in moves if m.to != wr]
        if not moves:
            return []
        n, sc = self.n, self.n * self.n
        base = ((pos.wk[0] + pos.wk[1] * n) * sc + wr[0] + wr[1] * n) * sc
        keep = self._wtm[[base + m.to[0] + m.to[1] * n for m in moves]] == code
        # Replies that keep a draw share its code DRAW; a lost position's slowest share ``code``.
        return [m for m, ok in zip(moves, keep.tolist(), strict=True) if ok]

    # --- bulk views ----------------------------------------------------------------------------

    def codes(self, stm: str) -> NDArray[np.int16]:
        """Read-only array of codes (-2 illegal, -1 draw, else dtm) indexed by Board.index."""
        arr = self._wtm if stm == "w" else self._btm
        view = arr.view()
        view.flags.writeable = False
        return view

    def won_white_indices(self, min_dtm: int = 1, max_dtm: int | None = None) -> NDArray[np.int64]:
        """Placement indices of won white-to-move positions with dtm in the given range."""
        hi = np.iinfo(np.int16).max if max_dtm is None else max_dtm
        return np.flatnonzero((self._wtm >= max(min_dtm, 1)) & (self._wtm <= hi))

    def won_white_positions(
        self, min_dtm: int = 1, max_dtm: int | None = None
    ) -> Iterator[Position]:
        """Every won white-to-move position (in index order)."""
        for i in self.won_white_indices(min_dtm, max_dtm):
            yield self.board.position_at(int(i), "w")

    def sample_won_white(
        self, rng: np.random.Generator, min_dtm: int = 1, max_dtm: int | None = None
    ) -> Position:
        """A uniformly drawn won white-to-move position with dtm in the given range."""
        pool = self.won_white_indices(min_dtm, max_dtm)
        if pool.size == 0:
            raise InputError(
                f"no won position with dtm in {min_dtm}..{max_dtm} on {self.n}x{self.n}"
            )
        return self.board.position_at(int(pool[rng.integers(pool.size)]), "w")

    def summary(self) -> dict[str, SideSummary]:
        """Counts per distance to mate for each side to move (``"w"`` and ``"b"``)."""
        out = {}
        for stm, arr in (("w", self._wtm), ("b", self._btm)):
            values, counts = np.unique(arr[arr >= 0], return_counts=True)
            out[stm] = SideSummary(
                legal=int(np.count_nonzero(arr >= retrograde.DRAW)),
                draws=int(np.count_nonzero(arr == retrograde.DRAW)),
                wins={int(v): int(c) for v, c in zip(values, counts, strict=True)},
            )
        return out

    def write_csv(self, path: str | Path) -> None:
        """One row per legal position: ``wk,wr,bk,stm,result,dtm`` (dtm empty for draws)."""
        names = [self.board.name(self.board.position_at(s, "w").bk) for s in range(self.n**2)]
        sq_count = self.n * self.n
        lines = ["wk,wr,bk,stm,result,dtm"]
        for stm, arr in (("w", self._wtm), ("b", self._btm)):
            legal = np.flatnonzero(arr >= retrograde.DRAW)
            codes = arr[legal].tolist()
            wk, rest = np.divmod(legal, sq_count * sq_count)
            wr, bk = np.divmod(rest, sq_count)
            for a, b, c, code in zip(wk.tolist(), wr.tolist(), bk.tolist(), codes, strict=True):
                tail = "draw," if code == retrograde.DRAW else f"win,{code}"
                lines.append(f"{names[a]},{names[b]},{names[c]},{stm},{tail}")
        atomic_write_text(path, "\n".join(lines) + "\n")
