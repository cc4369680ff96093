"""The representation's own limit on KRK: the r-MDP of every won 8x8 position, solved exactly.

Chapter Definition 3 defines the r-transition ``T_R(s' | a, s)`` uniformly over instances:
here over every won white-to-move position of r-state ``s`` where r-action ``a`` is offered
(each position once), over ``a``'s instances there (the moves, each with the same share) and
over black's optimal replies by the tablebase (each fastest-losing reply with the same
share). A white move that mates ends in ``[terminal(mate)]`` (reward ``-1 + 100``), one that
stalemates or lets the win go (the rook lost under optimal defence) in ``[terminal(draw)]``
(``-1 - 100``), any other costs ``-1``. Solving that r-MDP (value iteration, undiscounted by
default) gives the r-space optimal policy of Definition 5 over these r-states and r-actions:
the best any learner could reach with them, judged on the r-MDP's own terms. It is then
played in real games, and per r-state the tablebase says how much its one r-action wastes
against the best r-action of each instance (aliasing: instances that want different ones).

The r-states and offered r-actions of the positions are computed in worker processes (one
Prolog engine each). When every sampled position's r-state and offered r-actions are the same
under the board's eight symmetries, one position per symmetry class stands for its class,
weighted by its size, which gives the same counts as every position.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from concurrent.futures import ProcessPoolExecutor
from dataclasses import dataclass, field
from multiprocessing import get_context
from pathlib import Path
from typing import Any

import numpy as np

from pyrelrl.engine.terms import show
from pyrelrl.krk.board import Position, transform_position
from pyrelrl.krk.relational import KIND, position_term, term_move
from pyrelrl.krk.tablebase import Tablebase
from pyrelrl.learn import Policy, QTable
from pyrelrl.learn.domain import RState
from pyrelrl.learn.loop import offered
from pyrelrl.learn.model import KindModel, terminal
from pyrelrl.learn.planning import Compiled, value_iteration

MATE, DRAW = terminal("mate"), terminal("draw")
View = tuple[RState, dict[int, list[Any]]]


def views(folder: str, size: int, indices: Sequence[int]) -> list[View]:
    """The r-state and offered r-actions (with their moves) of each won position ``indices``
    under the policy of ``folder`` (worker processes run this)."""
    tb = Tablebase.load_or_build(size)
    out = []
    with Policy.load(folder) as policy:
        d = policy.domain
        last = d.last_resorts()
        for i in indices:
            pos = tb.board.position_at(int(i), "w")
            s, app = d.rstate_and_actions(KIND, position_term(pos, size))
            out.append((s, offered(app, last)))
    return out


def parallel_views(
    folder: Path, size: int, indices: Sequence[int], workers: int, chunk: int = 2000
) -> list[View]:
    """:func:`views` of ``indices`` in ``workers`` processes (in order)."""
    parts = [list(indices[k : k + chunk]) for k in range(0, len(indices), chunk)]
    if workers <= 1:
        return [v for part in parts for v in views(str(folder), size, part)]
    with ProcessPoolExecutor(workers, mp_context=get_context("spawn")) as pool:
        done = pool.map(views, [str(folder)] * len(parts), [size] * len(parts), parts)
        return [v for part in done for v in part]


def symmetric(folder: Path, tb: Tablebase, sample: Sequence[int]) -> list[int]:
    """The sampled positions whose r-state or offered r-actions (ids and instance counts)
    change under some board symmetry (empty: the relations are symmetric)."""
    board, n = tb.board, tb.n
    images = [
        board.index(transform_position(board.position_at(int(i), "w"), n, sym))
        for i in sample
        for sym in range(8)
    ]
    got = views(str(folder), n, images)
    bad = []
    for k, i in enumerate(sample):
        keys = {
            (s, tuple((a, len(m)) for a, m in sorted(app.items())))
            for s, app in got[8 * k : 8 * k + 8]
        }
        if len(keys) > 1:
            bad.append(int(i))
    return bad


def canonical(tb: Tablebase) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(won index -> its class's first index, the classes' first indices, their sizes)."""
    board, n = tb.board, tb.n
    won = tb.won_white_indices()
    canon = np.full(len(tb.codes("w")), -1, dtype=np.int64)
    firsts, sizes = [], []
    for i in won.tolist():
        if canon[i] >= 0:
            continue
        pos = board.position_at(i, "w")
        orbit = {board.index(transform_position(pos, n, s)) for s in range(8)}
        for j in orbit:
            canon[j] = i
        firsts.append(i)
        sizes.append(len(orbit))
    return canon, np.array(firsts, dtype=np.int64), np.array(sizes, dtype=np.int64)


@dataclass
class Estimate:
    """T_R and R_R of every pair, and per position the mean waste of each offered r-action."""

    model: KindModel = field(default_factory=KindModel)
    wastes: list[tuple[RState, int, dict[int, float]]] = field(default_factory=list)
    """(r-state, weight, {id: mean moves wasted by its instances}) per position."""


def estimate(
    tb: Tablebase,
    indices: Sequence[int],
    weights: Sequence[int],
    got: Sequence[View],
    rstate_of: dict[int, RState],
    canon: np.ndarray,
    *,
    mate: float = 100.0,
    fail: float = -100.0,
    step: float = -1.0,
    loss: float = 30.0,
) -> Estimate:
    """Count the r-transitions of the positions ``indices`` (weighted) into an
    :class:`Estimate` (see the module docstring); ``rstate_of`` maps a class's first index
    to its r-state, ``canon`` any won index to its class's first index."""
    board = tb.board
    out = Estimate()
    m = out.model
    for i, w, (s, app) in zip(indices, weights, got, strict=True):
        pos = board.position_at(int(i), "w")
        d0 = tb.dtm(pos)
        assert d0 is not None
        m.offer(s, sorted(app))
        wastes: dict[int, float] = {}
        cache: dict[Any, tuple[list[tuple[RState, float]], float, float]] = {}
        for a, moves in app.items():
            share = w / len(moves)
            total = 0.0
            for mv in moves:
                if mv not in cache:
                    cache[mv] = _successors(tb, pos, term_move(mv), d0, rstate_of, canon, loss)
                succ, waste, outcome = cache[mv]
                total += waste
                r = step + (mate if outcome > 0 else fail if outcome < 0 else 0.0)
                for s2, p in succ:
                    m.add(s, a, r, s2, n=share * p)  # type: ignore[arg-type]
            wastes[a] = total / len(moves)
        out.wastes.append((s, int(w), wastes))
    return out


def _successors(
    tb: Tablebase,
    pos: Position,
    move: Any,
    d0: int,
    rstate_of: dict[int, RState],
    canon: np.ndarray,
    loss: float,
) -> tuple[list[tuple[RState, float]], float, float]:
    """(next r-states with probabilities, moves wasted, +1 mate / -1 draw / 0 going on)."""
    board = tb.board
    after = board.apply(pos, move)
    if not board.black_moves(after):
        if board.in_check(after):
            return [(MATE, 1.0)], 0.0, 1.0
        return [(DRAW, 1.0)], loss, -1.0
    d_after = tb.dtm(after)
    if d_after is None:
        return [(DRAW, 1.0)], loss, -1.0
    replies = tb.best_black_moves(after)
    p = 1.0 / len(replies)
    succ: dict[RState, float] = {}
    for reply in replies:
        nxt = board.apply(after, reply)
        s2 = rstate_of[int(canon[board.index(nxt)])]
        succ[s2] = succ.get(s2, 0.0) + p
    return sorted(succ.items(), key=lambda sp: repr(sp[0])), float(d_after - (d0 - 1)), 0.0


def solve(
    model: KindModel, *, gamma: float = 1.0, initial: float = -1e3
) -> tuple[QTable, dict[str, Any]]:
    """The r-space optimal Q (value iteration to convergence) of an estimated r-MDP."""
    q = QTable(initial)
    c = Compiled(model, q, gamma)
    c.values[:] = 0.0  # every pair is modelled: start from 0 (optimistic for -1 per move)
    c.v = c.state_values()
    sweeps, delta = value_iteration(c, tolerance=1e-9, max_sweeps=100_000)
    return q, {"sweeps": sweeps, "last_change": delta, "pairs": len(c.modelled), "gamma": gamma}


def waste_policy(est: Estimate) -> QTable:
    """The r-space policy that the tablebase would pick with one r-action per r-state: Q of
    a pair = minus the mean moves its instances waste over the positions of the r-state
    where it is offered (uniformly weighted, as T_R): the best memoryless choice by the
    one-step judgement, not by the r-MDP's values."""
    sums: dict[tuple[RState, int], list[float]] = {}
    for s, w, wastes in est.wastes:
        for a, x in wastes.items():
            acc = sums.setdefault((s, a), [0.0, 0.0])
            acc[0] += w * x
            acc[1] += w
    q = QTable(-1e3)
    for key, (total, weight) in sums.items():
        q[key] = -total / weight
    return q


def floor_waste(est: Estimate) -> float:
    """The moves per position the best offered r-action of each position wastes (the
    r-actions' own limit: their instances are drawn at random; no r-state policy does
    better)."""
    total = sum(w * min(x.values()) for _, w, x in est.wastes)
    return total / sum(w for _, w, _ in est.wastes)


def aliasing_rows(est: Estimate, q: QTable, top: int = 25) -> tuple[list[dict[str, Any]], float]:
    """Per r-state: the share of won positions, the moves its r-space optimal r-action wastes
    beyond the best offered r-action of each instance (tablebase), and how often another
    r-action is strictly better there. Sorted by the waste they account for; returns the
    rows and the mean waste per position."""
    rows: dict[RState, list[float]] = {}
    total_w = 0
    total_loss = 0.0
    for s, w, wastes in est.wastes:
        ids = sorted(wastes)
        best_q = max(q[s, a] for a in ids)
        pick = min(a for a in ids if q[s, a] == best_q)
        lost = wastes[pick] - min(wastes.values())
        row = rows.setdefault(s, [0.0, 0.0, 0.0, float(pick)])
        row[0] += w
        row[1] += w * lost
        row[2] += w * (lost > 1e-9)
        total_w += w
        total_loss += w * lost
    out = []
    for s, (w, lost, worse, pick) in rows.items():
        out.append(
            {
                "rstate": ", ".join(show(x) for x in s),
                "share": w / total_w,
                "positions": int(w),
                "r_action": int(pick),
                "value": round(q[s, int(pick)], 3),
                "waste_per_position": lost / w,
                "share_where_another_is_better": worse / w,
                "waste_share": lost / total_loss if total_loss else 0.0,
            }
        )
    out.sort(key=lambda r: -r["waste_share"])
    return out[:top], total_loss / total_w if total_w else math.nan
