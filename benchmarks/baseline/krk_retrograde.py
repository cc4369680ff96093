"""Exact KRK retrograde analysis over every placement at once, vectorised with numpy.

A placement is indexed ``(wk * N + wr) * N + bk`` with ``N = n * n`` and squares numbered
``file + rank * n``. Two int16 arrays (white to move, black to move) hold the result:
``ILLEGAL`` (-2), ``DRAW`` (-1), or the number of white moves to mate under best play.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

from pyrelrl.krk.board import KING_STEPS, MAX_SIZE, MIN_SIZE, ROOK_DIRS

ILLEGAL = -2
DRAW = -1
_UNKNOWN = -3
# Move counter of black positions that can never be lost by running out of safe moves.
_NEVER = 1000

IntArray = NDArray[np.int64]
BoolArray = NDArray[np.bool_]


class _Geometry:
    """Decoded coordinates of every placement plus square-pair tables for one board size."""

    def __init__(self, n: int) -> None:
        self.n = n
        self.sq_count = n * n
        sq = np.arange(self.sq_count)
        self.sq_file = sq % n
        self.sq_rank = sq // n
        df = np.abs(self.sq_file[:, None] - self.sq_file[None, :])
        dr = np.abs(self.sq_rank[:, None] - self.sq_rank[None, :])
        self.cheb = np.maximum(df, dr)
        # between[a, b, c]: c lies strictly between a and b on a shared file or rank.
        fa, fb, fc = (
            self.sq_file[:, None, None],
            self.sq_file[None, :, None],
            self.sq_file,
        )
        ra, rb, rc = (
            self.sq_rank[:, None, None],
            self.sq_rank[None, :, None],
            self.sq_rank,
        )
        same_file = (fa == fb) & (fc == fa) & (rc > np.minimum(ra, rb)) & (rc < np.maximum(ra, rb))
        same_rank = (ra == rb) & (rc == ra) & (fc > np.minimum(fa, fb)) & (fc < np.maximum(fa, fb))
        self.between = same_file | same_rank
        self.aligned = ((df == 0) | (dr == 0)) & (df + dr > 0)
        idx = np.arange(self.sq_count**3, dtype=np.int64)
        self.wk = idx // (self.sq_count * self.sq_count)
        self.wr = (idx // self.sq_count) % self.sq_count
        self.bk = idx % self.sq_count

    def rook_attacks(self, rook: IntArray, target: IntArray, blocker: IntArray) -> BoolArray:
        """Elementwise: a rook on ``rook`` hits ``target`` with only ``blocker`` in the way."""
        return self.aligned[rook, target] & ~self.between[rook, target, blocker]

    def step(self, sq: IntArray, df: int, dr: int) -> tuple[BoolArray, IntArray]:
        """Squares one step (df, dr) from ``sq``, and which of them are on the board."""
        f = self.sq_file[sq] + df
        r = self.sq_rank[sq] + dr
        ok = (f >= 0) & (f < self.n) & (r >= 0) & (r < self.n)
        return ok, np.where(ok, f + r * self.n, 0)

    def index(self, wk: IntArray, wr: IntArray, bk: IntArray) -> IntArray:
        """Placement index of the given square arrays."""
        return (wk * self.sq_count + wr) * self.sq_count + bk


def _black_moves(g: _Geometry) -> tuple[IntArray, BoolArray]:
    """Legal black moves per placement (captures included), and where taking the rook is one."""
    count = np.zeros(g.wk.shape, dtype=np.int64)
    capture = np.zeros(g.wk.shape, dtype=bool)
    for df, dr in KING_STEPS:
        ok, t = g.step(g.bk, df, dr)
        ok &= g.cheb[t, g.wk] > 1
        takes = ok & (t == g.wr)
        capture |= takes
        # With black gone from its square only the white king can shield the target.
        count += takes | (ok & (t != g.wr) & ~g.rook_attacks(g.wr, t, g.wk))
    return count, capture


def _white_predecessors(g: _Geometry, frontier: IntArray, legal_w: BoolArray) -> IntArray:
    """Legal white-to-move placements with a white move into one of ``frontier``."""
    wk, wr, bk = g.wk[frontier], g.wr[frontier], g.bk[frontier]
    found = []
    # White moves are reversible: the same king step or clear rook slide leads back.
    for df, dr in KING_STEPS:
        ok, src = g.step(wk, df, dr)
        p = g.index(src, wr, bk)
        found.append(p[ok & legal_w[np.where(ok, p, 0)]])
    for df, dr in ROOK_DIRS:
        alive = np.ones(frontier.shape, dtype=bool)
        cur = wr
        for _ in range(g.n - 1):
            ok, cur = g.step(cur, df, dr)
            alive &= ok & (cur != wk) & (cur != bk)
            if not alive.any():
                break
            p = g.index(wk, cur, bk)
            found.append(p[alive & legal_w[np.where(alive, p, 0)]])
    return np.concatenate(found)


def _black_predecessors(g: _Geometry, frontier: IntArray, legal_b: BoolArray) -> IntArray:
    """Black-to-move placements, one entry per black move leading into ``frontier``."""
    wk, wr, bk = g.wk[frontier], g.wr[frontier], g.bk[frontier]
    found = []
    for df, dr in KING_STEPS:
        ok, src = g.step(bk, df, dr)
        q = g.index(wk, wr, src)
        # The forward move is legal because the frontier position (white to move) is legal.
        found.append(q[ok & legal_b[np.where(ok, q, 0)]])
    return np.concatenate(found)


def solve(n: int) -> tuple[NDArray[np.int16], NDArray[np.int16]]:
    """Distance to mate in white moves for white to move and for black to move."""
    if not MIN_SIZE <= n <= MAX_SIZE:
        raise ValueError(f"board size must be in {MIN_SIZE}..{MAX_SIZE}, got {n}")
    g = _Geometry(n)
    legal_b = (g.wk != g.wr) & (g.wr != g.bk) & (g.cheb[g.wk, g.bk] > 1)
    check = legal_b & g.rook_attacks(g.wr, g.bk, g.wk)
    legal_w = legal_b & ~check
    count, capture = _black_moves(g)
    # Positions black can never lose by running out of safe moves never reach zero.
    counts = np.where(capture | (count == 0) | ~legal_b, _NEVER, count)

    wtm = np.where(legal_w, _UNKNOWN, ILLEGAL).astype(np.int16)
    btm = np.where(legal_b, _UNKNOWN, ILLEGAL).astype(np.int16)
    mated = check & (count == 0)
    btm[mated] = 0
    lost = np.flatnonzero(mated)
    depth = 0
    while lost.size:
        depth += 1
        preds = _white_predecessors(g, lost, legal_w)
        preds = np.unique(preds[wtm[preds] == _UNKNOWN])
        wtm[preds] = depth
        qs = _black_predecessors(g, preds, legal_b)
        qs = qs[btm[qs] == _UNKNOWN]
        uniq, hits = np.unique(qs, return_counts=True)
        counts[uniq] -= hits
        # Black is lost once its last escape turns into a white win; that one is the slowest.
        lost = uniq[counts[uniq] == 0]
        btm[lost] = depth
    wtm[wtm == _UNKNOWN] = DRAW
    btm[btm == _UNKNOWN] = DRAW
    return wtm, btm
