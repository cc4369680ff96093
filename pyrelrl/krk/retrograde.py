"""Exact KRK retrograde analysis over every placement at once, vectorised with numpy.

A placement is indexed ``(wk * N + wr) * N + bk`` with ``N = n * n`` and squares numbered
``file + rank * n``. Two int16 arrays (white to move, black to move) hold the result:
``ILLEGAL`` (-2), ``DRAW`` (-1), or the number of white moves to mate under best play.

Memory stays near a few bytes per placement (16.7 M placements on 16x16): the whole-board
relations are computed as broadcast boolean arrays over the axes (wk, wr, bk) instead of
from per-placement square arrays, and each round of the analysis works on the frontier's
flat indices only.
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
    """Square-pair tables for one board size and the neighbour tables of every step."""

    def __init__(self, n: int) -> None:
        self.n = n
        s = self.sq_count = n * n
        sq = np.arange(s)
        f, r = sq % n, sq // n
        df = np.abs(f[:, None] - f[None, :])
        dr = np.abs(r[:, None] - r[None, :])
        self.cheb = np.maximum(df, dr)
        # between[a, b, c]: c lies strictly between a and b on a shared file or rank.
        fa, fb, fc = f[:, None, None], f[None, :, None], f
        ra, rb, rc = r[:, None, None], r[None, :, None], r
        same_file = (fa == fb) & (fc == fa) & (rc > np.minimum(ra, rb)) & (rc < np.maximum(ra, rb))
        same_rank = (ra == rb) & (rc == ra) & (fc > np.minimum(fa, fb)) & (fc < np.maximum(fa, fb))
        self.between = same_file | same_rank
        self.aligned = ((df == 0) | (dr == 0)) & (df + dr > 0)
        # The square one step (df, dr) away from each square, -1 off the board.
        self.king_nbr = [self._neighbours(f, r, a, b) for a, b in KING_STEPS]
        self.rook_nbr = [self._neighbours(f, r, a, b) for a, b in ROOK_DIRS]

    def _neighbours(self, f: IntArray, r: IntArray, df: int, dr: int) -> IntArray:
        f1, r1 = f + df, r + dr
        ok = (f1 >= 0) & (f1 < self.n) & (r1 >= 0) & (r1 < self.n)
        return np.where(ok, f1 + r1 * self.n, -1)

    def decode(self, idx: IntArray) -> tuple[IntArray, IntArray, IntArray]:
        """(wk, wr, bk) square arrays of flat placement indices."""
        s = self.sq_count
        return idx // (s * s), (idx // s) % s, idx % s

    def index(self, wk: IntArray, wr: IntArray, bk: IntArray) -> IntArray:
        """Placement index of the given square arrays."""
        return (wk * self.sq_count + wr) * self.sq_count + bk


def _legal_and_check(g: _Geometry) -> tuple[BoolArray, BoolArray]:
    """(legal with black to move, black in check), shaped (wk, wr, bk)."""
    s = g.sq_count
    eye = np.eye(s, dtype=bool)
    legal_b = ~eye[:, :, None] & ~eye[None, :, :] & (g.cheb > 1)[:, None, :]
    # rook_attacks(wr, bk, wk): aligned[wr, bk] and wk not between them.
    check = legal_b & g.aligned[None, :, :] & ~np.transpose(g.between, (2, 0, 1))
    return legal_b, check


def _black_moves(g: _Geometry) -> tuple[NDArray[np.int16], BoolArray]:
    """Legal black moves per placement (captures included), and where taking the rook is
    one; shaped (wk, wr, bk)."""
    s = g.sq_count
    count = np.zeros((s, s, s), dtype=np.int16)
    capture = np.zeros((s, s, s), dtype=bool)
    wr_sq = np.arange(s)
    for nbr in g.king_nbr:
        on = nbr >= 0
        t = np.where(on, nbr, 0)
        # ok[wk, bk]: the step is on the board and not next to the white king.
        ok = on[None, :] & (g.cheb[:, t] > 1)
        takes = ok[:, None, :] & (t[None, :] == wr_sq[:, None])[None, :, :]
        capture |= takes
        # With black gone from its square only the white king can shield the target:
        # rook_attacks(wr, t, wk) = aligned[wr, t] and wk not between[wr, t, wk].
        attacked = g.aligned[:, t][None, :, :] & ~np.transpose(g.between[:, t, :], (2, 0, 1))
        count += takes | (ok[:, None, :] & (t[None, :] != wr_sq[:, None])[None, :, :] & ~attacked)
    return count, capture


def _white_predecessors(g: _Geometry, frontier: IntArray, legal_w: BoolArray) -> IntArray:
    """Legal white-to-move placements with a white move into one of ``frontier``."""
    wk, wr, bk = g.decode(frontier)
    found = []
    # White moves are reversible: the same king step or clear rook slide leads back.
    for nbr in g.king_nbr:
        src = nbr[wk]
        ok = src >= 0
        p = g.index(src, wr, bk)
        found.append(p[ok & legal_w[np.where(ok, p, 0)]])
    for nbr in g.rook_nbr:
        alive = np.ones(frontier.shape, dtype=bool)
        cur = wr
        for _ in range(g.n - 1):
            cur = nbr[cur]
            alive &= (cur >= 0) & (cur != wk) & (cur != bk)
            if not alive.any():
                break
            p = g.index(wk, cur, bk)
            found.append(p[alive & legal_w[np.where(alive, p, 0)]])
    return np.concatenate(found)


def _black_predecessors(g: _Geometry, frontier: IntArray, legal_b: BoolArray) -> IntArray:
    """Black-to-move placements, one entry per black move leading into ``frontier``."""
    wk, wr, bk = g.decode(frontier)
    found = []
    for nbr in g.king_nbr:
        src = nbr[bk]
        ok = src >= 0
        q = g.index(wk, wr, src)
        # The forward move is legal because the frontier position (white to move) is legal.
        found.append(q[ok & legal_b[np.where(ok, q, 0)]])
    return np.concatenate(found)


def _unique(idx: IntArray, size: int) -> IntArray:
    """np.unique(idx) for indices below ``size``, by a mark array when that is cheaper than
    sorting (the large frontiers of large boards)."""
    if idx.size * 8 < size:
        return np.unique(idx)
    mark = np.zeros(size, dtype=bool)
    mark[idx] = True
    return np.flatnonzero(mark)


def _hits(idx: IntArray, size: int) -> tuple[IntArray, IntArray]:
    """np.unique(idx, return_counts=True) for indices below ``size``, by np.bincount when
    that is cheaper than sorting."""
    if idx.size * 8 < size:
        return np.unique(idx, return_counts=True)
    hits = np.bincount(idx, minlength=size)
    uniq = np.flatnonzero(hits)
    return uniq, hits[uniq]


def solve(n: int) -> tuple[NDArray[np.int16], NDArray[np.int16]]:
    """Distance to mate in white moves for white to move and for black to move."""
    if not MIN_SIZE <= n <= MAX_SIZE:
        raise ValueError(f"board size must be in {MIN_SIZE}..{MAX_SIZE}, got {n}")
    g = _Geometry(n)
    legal_b3, check3 = _legal_and_check(g)
    count3, capture3 = _black_moves(g)
    legal_b = legal_b3.ravel()
    check = check3.ravel()
    legal_w = legal_b & ~check
    count = count3.ravel()
    # Positions black can never lose by running out of safe moves never reach zero.
    counts = np.where(capture3.ravel() | (count == 0) | ~legal_b, np.int16(_NEVER), count)
    del legal_b3, check3, count3, capture3

    size = legal_b.size
    wtm = np.where(legal_w, _UNKNOWN, ILLEGAL).astype(np.int16)
    btm = np.where(legal_b, _UNKNOWN, ILLEGAL).astype(np.int16)
    mated = check & (count == 0)
    btm[mated] = 0
    lost = np.flatnonzero(mated)
    del check, count, mated
    depth = 0
    while lost.size:
        depth += 1
        preds = _white_predecessors(g, lost, legal_w)
        preds = _unique(preds[wtm[preds] == _UNKNOWN], size)
        wtm[preds] = depth
        qs = _black_predecessors(g, preds, legal_b)
        qs = qs[btm[qs] == _UNKNOWN]
        # One escape fewer per black move into a new white win.
        uniq, hits = _hits(qs, size)
        counts[uniq] -= hits
        # Black is lost once its last escape turns into a white win; that one is the slowest.
        lost = uniq[counts[uniq] == 0]
        btm[lost] = depth
    wtm[wtm == _UNKNOWN] = DRAW
    btm[btm == _UNKNOWN] = DRAW
    return wtm, btm
