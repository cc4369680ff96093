"""KRK's figures of a greedy policy: games from won start positions against a defence,
played by the core's :func:`~pyrelrl.learn.evaluate` (the one greedy rule).

Mate rate, moves against the tablebase's optimal dtm, the longest game, draws, timeouts and
games stuck without an r-action; ``positions = "all"`` plays one position per symmetry class
of every won position, weighted by the class size.
"""

from __future__ import annotations

import tempfile
import time
from collections.abc import Sequence
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from pyrelrl.errors import InputError
from pyrelrl.krk.board import Move, Position, transform_position
from pyrelrl.krk.game import MATE, ROOK_CAPTURED, STALEMATE, TIMEOUT
from pyrelrl.krk.relational import KIND, KRKEnv
from pyrelrl.krk.tablebase import Tablebase
from pyrelrl.learn import Policy, evaluate
from pyrelrl.learn.loop import EpisodeResult


@dataclass
class EvalResult:
    """Greedy play from a set of won positions against a defence."""

    size: int
    positions: int
    mate_rate: float
    mean_moves_ratio: float | None
    max_moves: int | None
    draws: int
    timeouts: int
    stuck: int
    mean_moves: float | None
    mean_dtm: float | None
    r_states: int
    r_actions: int
    defence: str
    seconds: float
    weighted: bool = False
    extra: dict[str, Any] = field(default_factory=dict)

    def to_json(self) -> dict[str, Any]:
        return asdict(self)

    def figures(self) -> dict[str, Any]:
        """Everything but the time taken (what is the same on every run and backend), with
        the number of games as ``episodes``, the generic evaluations' count."""
        out = self.to_json()
        del out["seconds"]
        return {"episodes": self.extra["games"], **out}


@dataclass
class GameLog:
    """One greedy game: its start, white's moves with the r-state and r-action of each, how
    it ended (``mate``, ``stalemate``, ``rook_captured``, ``timeout`` or ``stuck``), and
    whether white avoided moving back into a position of the game (``avoid_revisits``)."""

    start: Position
    weight: int
    moves: list[tuple[Position, Move, Any, int]]
    outcome: str
    avoid_revisits: bool = True


def canonical_won_positions(tb: Tablebase) -> list[tuple[Position, int]]:
    """One won white-to-move position per symmetry class, with the class size."""
    board = tb.board
    n = tb.n
    seen: set[int] = set()
    out: list[tuple[Position, int]] = []
    for i in tb.won_white_indices():
        i = int(i)
        if i in seen:
            continue
        pos = board.position_at(i, "w")
        orbit = {board.index(transform_position(pos, n, s)) for s in range(8)}
        seen.update(orbit)
        out.append((pos, len(orbit)))
    return out


def eval_positions(tb: Tablebase, positions: str | int, seed: int) -> list[tuple[Position, int]]:
    """``"all"`` (symmetry classes, weighted) or K uniformly sampled won positions."""
    if positions == "all":
        return canonical_won_positions(tb)
    k = int(positions)
    if k < 1:
        raise InputError(f"--positions must be 'all' or a positive count, got {positions!r}")
    rng = np.random.default_rng([seed, 7])
    pool = tb.won_white_indices()
    pick = rng.choice(pool.size, size=min(k, pool.size), replace=False)
    return [(tb.board.position_at(int(pool[j]), "w"), 1) for j in sorted(pick.tolist())]


def outcome_of(row: dict[str, Any]) -> str:
    """How an evaluated game (its row) ended, ``stuck`` when no r-action was left."""
    return "stuck" if row["no_action"] else str(row.get("outcome", TIMEOUT))


def evaluate_on(
    policy: Policy,
    tb: Tablebase,
    *,
    positions: str | int = 1000,
    seed: int = 0,
    defence: str = "optimal",
    max_moves: int = 50,
    progress: bool = False,
    starts: Sequence[tuple[Position, int]] | None = None,
    avoid_revisits: bool = True,
    record: list[GameLog] | None = None,
    workers: int = 1,
) -> EvalResult:
    """Play ``policy`` greedily on ``tb``'s board from won starts (``positions`` sampled with
    ``seed``, or ``starts`` with their weights); game j is seeded like evaluation episode j.

    With ``avoid_revisits`` white never moves back into a position of the same game while
    the r-actions offer another move. With ``record``, one :class:`GameLog` per game is
    appended to it. With ``workers`` > 1 the games are played in that many processes
    (:func:`~pyrelrl.experiments.sweep.run_sweep`), each loading the policy from its folder;
    every game is the one a single process plays.
    """
    t0 = time.perf_counter()
    starts = list(starts) if starts is not None else eval_positions(tb, positions, seed)
    if workers > 1:
        if record is not None or policy.folder is None:
            raise InputError("parallel evaluation needs a policy folder and no game record")
        rows = _parallel_rows(
            policy.folder, tb, starts, seed, defence, max_moves, avoid_revisits, workers, progress
        )
        return _figures(policy, tb, starts, rows, defence, avoid_revisits, positions == "all", t0)
    env = KRKEnv(tb, defence=defence, max_moves=max_moves)
    plies: list[list[tuple[Position, Move]]] = []

    def keep_plies(_j: int, _res: EpisodeResult) -> None:
        plies.append([(p.position, p.move) for p in env.game.history if p.position.stm == "w"])

    ev = evaluate(
        env,
        policy,
        starts=[pos for pos, _ in starts],
        seed=seed,
        avoid_revisits=avoid_revisits,
        no_action_reward=0.0,
        record=record is not None,
        progress=progress,
        label=f"eval {tb.n}x{tb.n}",
        on_episode=keep_plies if record is not None else None,
    )
    if record is not None:
        for (pos, w), row, white, picks in zip(starts, ev.rows, plies, ev.picks, strict=True):
            moves = [(p, m, s, a) for (p, m), (s, a) in zip(white, picks[KIND], strict=True)]
            record.append(GameLog(pos, w, moves, outcome_of(row), avoid_revisits))
    return _figures(policy, tb, starts, ev.rows, defence, avoid_revisits, positions == "all", t0)


#: Games per parallel slice and worker: enough slices to even out the workers' loads.
_SLICES_PER_WORKER = 4


def _parallel_rows(
    folder: Path,
    tb: Tablebase,
    starts: Sequence[tuple[Position, int]],
    seed: int,
    defence: str,
    max_moves: int,
    avoid_revisits: bool,
    workers: int,
    progress: bool,
) -> list[dict[str, Any]]:
    """The evaluation rows of ``starts``, played in slices by :func:`eval_slice` workers."""
    from pyrelrl.experiments.sweep import run_sweep

    size = max(1, -(-len(starts) // (workers * _SLICES_PER_WORKER)))
    trials = [
        {
            "id": f"slice{first}",
            "policy": str(Path(folder).resolve()),
            "size": tb.n,
            "first": first,
            "starts": [tb.board.index(pos) for pos, _ in starts[first : first + size]],
            "seed": seed,
            "defence": defence,
            "max_moves": max_moves,
            "avoid_revisits": avoid_revisits,
        }
        for first in range(0, len(starts), size)
    ]
    with tempfile.TemporaryDirectory(prefix="krk-eval-") as tmp:
        done = run_sweep(
            "pyrelrl.krk.evaluation:eval_slice", trials, tmp, workers=workers, progress=progress
        )
    return [row for t in trials for row in done[t["id"]]["rows"]]


#: A worker's open policies by folder: its slices share one policy and its answer cache.
_WORKER_POLICIES: dict[str, Policy] = {}


def eval_slice(trial: dict[str, Any]) -> dict[str, Any]:
    """One slice of a parallel :func:`evaluate_on` (a :func:`run_sweep` trial): the rows of
    its games, each seeded as in the whole evaluation."""
    from pyrelrl.krk.spec import tablebase

    folder = trial["policy"]
    policy = _WORKER_POLICIES.get(folder)
    if policy is None:
        policy = _WORKER_POLICIES[folder] = Policy.load(folder)
    tb = tablebase(int(trial["size"]))
    env = KRKEnv(tb, defence=trial["defence"], max_moves=int(trial["max_moves"]))
    ev = evaluate(
        env,
        policy,
        starts=[tb.board.position_at(int(i), "w") for i in trial["starts"]],
        seed=int(trial["seed"]),
        avoid_revisits=bool(trial["avoid_revisits"]),
        no_action_reward=0.0,
        first=int(trial["first"]),
    )
    return {"rows": ev.rows}


def _figures(
    policy: Policy,
    tb: Tablebase,
    starts: Sequence[tuple[Position, int]],
    rows: Sequence[dict[str, Any]],
    defence: str,
    avoid_revisits: bool,
    weighted: bool,
    t0: float,
) -> EvalResult:
    total = mates = draws = timeouts = stuck = 0
    ratios: list[tuple[float, int]] = []
    moves: list[tuple[float, int]] = []
    dtms: list[tuple[float, int]] = []
    for (_, w), row in zip(starts, rows, strict=True):
        total += w
        outcome = outcome_of(row)
        if outcome == "stuck":
            stuck += w
        elif outcome == MATE:
            mates += w
            ratios.append((row["moves"] / max(row["dtm"], 1), w))
            moves.append((row["moves"], w))
            dtms.append((row["dtm"], w))
        elif outcome in (STALEMATE, ROOK_CAPTURED):
            draws += w
        else:
            timeouts += w
    q = policy.tables[KIND]
    return EvalResult(
        size=tb.n,
        positions=total,
        mate_rate=mates / max(total, 1),
        mean_moves_ratio=_wmean(ratios),
        max_moves=int(max(m for m, _ in moves)) if moves else None,
        draws=draws,
        timeouts=timeouts,
        stuck=stuck,
        mean_moves=_wmean(moves),
        mean_dtm=_wmean(dtms),
        r_states=len({s for s, _ in q.values}),
        r_actions=len(policy.domain.r_action_ids(KIND)),
        defence=defence,
        seconds=time.perf_counter() - t0,
        weighted=weighted,
        extra={"games": len(starts), "avoid_revisits": avoid_revisits},
    )


def _wmean(xs: list[tuple[float, int]]) -> float | None:
    tw = sum(w for _, w in xs)
    return None if tw == 0 else sum(x * w for x, w in xs) / tw
