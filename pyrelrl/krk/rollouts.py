"""Policy improvement by rollouts: every offered r-action tried where the greedy policy goes,
and judged by the games that follow it. No oracle: only games the learner plays.

After the RL episodes, each iteration plays the greedy policy from ``starts`` won positions
drawn as training starts are, and collects every white-to-move position those games visit
(the policy's own distribution of positions). From each, every offered r-action is played
with up to ``instances`` of its moves, black answers as the environment does, and the greedy
policy plays on to the end; a game that is not mated counts ``fail_moves``. A pair's *waste*
in a position is its mean number of moves minus that of the best r-action offered there, and
its Q becomes the r-state's best value before the first rollout minus its mean waste over
every rollout so far. The next iteration plays the improved policy: this is approximate
policy iteration over r-states (the aliased positions of one r-state share one choice, so
the waste is averaged over the positions where the policy meets it). What ``quality``
seeding reads from the tablebase (waste against optimal play), this measures by playing.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field
from typing import Any, ClassVar

import numpy as np

from pyrelrl.krk.board import Position
from pyrelrl.krk.game import MATE, ONGOING, KRKGame
from pyrelrl.krk.relational import KIND, KRKEnv, position_term, term_move
from pyrelrl.learn import Policy
from pyrelrl.learn.evaluation import evaluate
from pyrelrl.learn.loop import offered
from pyrelrl.progress import Progress


@dataclass(frozen=True)
class Rollouts:
    """``[rollouts]``: policy improvement by rollouts after the RL episodes (off at 0)."""

    iterations: int = field(default=0, metadata={"min": 0})
    starts: int = field(default=300, metadata={"min": 1})
    """Greedy games per iteration whose visited positions are tried."""
    instances: int = field(default=3, metadata={"min": 1})
    """Moves of an r-action tried per position (all of them when it has fewer)."""
    fail_moves: float = field(default=80.0, metadata={"min": 0.0})
    """Moves charged for a rollout that does not end in mate (stalemate, lost rook,
    timeout)."""

    #: Absent from ``config.toml`` and the digest when every key is at its default, so that
    #: configurations written before this section existed keep their digests.
    omitted_at_defaults: ClassVar[bool] = True


def improve_by_rollouts(
    policy: Policy,
    env: KRKEnv,
    params: Rollouts,
    *,
    seed: int,
    avoid_revisits: bool,
    progress: bool = False,
) -> dict[str, Any]:
    """Run ``params.iterations`` iterations on ``policy``'s KRK Q-table, in place; returns
    what each did."""
    q = policy.tables[KIND]
    total: dict[tuple[Any, int], float] = {}
    count: dict[tuple[Any, int], int] = {}
    anchor: dict[Any, float] = {}
    done: list[dict[str, Any]] = []
    for it in range(params.iterations):
        t0 = time.monotonic()
        rng = np.random.default_rng([seed, it])
        positions = _visited(policy, env, rng, params.starts, seed, it, avoid_revisits)
        wastes = _wastes(policy, env, positions, rng, params, seed, it, avoid_revisits, progress)
        for rs, per_id in wastes:
            for i, w in per_id.items():
                total[rs, i] = total.get((rs, i), 0.0) + w
                count[rs, i] = count.get((rs, i), 0) + 1
            if rs not in anchor:
                anchor[rs] = max(q[rs, i] for i in per_id)
        for (rs, i), c in count.items():
            q[rs, i] = anchor[rs] - total[rs, i] / c
        done.append(
            {
                "iteration": it,
                "positions": len(positions),
                "pairs": len(count),
                "r_states": len(anchor),
                "seconds": round(time.monotonic() - t0, 2),
            }
        )
    return {"iterations": done, "params": params.__dict__}


def _visited(
    policy: Policy,
    env: KRKEnv,
    rng: np.random.Generator,
    starts: int,
    seed: int,
    it: int,
    avoid_revisits: bool,
) -> list[Position]:
    """The white-to-move positions of greedy games from ``starts`` training-like starts, each
    once, in the order met."""
    tb = env.tb
    first = [tb.sample_won_white(rng, env.min_dtm, env.max_dtm) for _ in range(starts)]
    seen: dict[Position, None] = {}

    def keep(_j: int, _res: Any) -> None:
        for ply in env.game.history:
            if ply.position.stm == "w":
                seen.setdefault(ply.position, None)

    evaluate(
        env,
        policy,
        starts=first,
        seed=seed * 1000 + 2 * it,
        avoid_revisits=avoid_revisits,
        on_episode=keep,
    )
    return list(seen)


def _wastes(
    policy: Policy,
    env: KRKEnv,
    positions: list[Position],
    rng: np.random.Generator,
    params: Rollouts,
    seed: int,
    it: int,
    avoid_revisits: bool,
    progress: bool,
) -> list[tuple[Any, dict[int, float]]]:
    """Per position: its r-state and each offered r-action's mean moves beyond the best."""
    tb, domain = env.tb, policy.domain
    last = domain.last_resorts()
    # A rollout is (moves, None) when its first move ended the game, else (None, index of
    # the continuation game played from the position after it).
    plans: list[tuple[Any, dict[int, list[tuple[float | None, int | None]]]]] = []
    continuations: list[Position] = []
    game = KRKGame(tb.n, tb, defence=env.game.defence, max_moves=env.game.max_moves)
    bar = Progress(len(positions), f"rollouts {it + 1}/{params.iterations}", enabled=progress)
    for pos in positions:
        rs, app = domain.rstate_and_actions(KIND, position_term(pos, tb.n))
        per_id: dict[int, list[tuple[float | None, int | None]]] = {}
        for rid, moves in sorted(offered(app, last).items()):
            k = len(moves)
            picks = range(k) if k <= params.instances else rng.choice(k, params.instances, False)
            cells: list[tuple[float | None, int | None]] = []
            for j in sorted(int(x) for x in picks):
                game.rng = np.random.default_rng([seed, it, len(continuations), j])
                game.reset(pos)
                outcome = game.play_white(term_move(moves[j]))
                if outcome == MATE:
                    cells.append((1.0, None))
                elif outcome != ONGOING:
                    cells.append((float(params.fail_moves), None))
                else:
                    assert game.position is not None
                    cells.append((None, len(continuations)))
                    continuations.append(game.position)
            per_id[rid] = cells
        plans.append((rs, per_id))
        bar.update(1)
    bar.close()
    rest = KRKEnv(tb, defence=env.game.defence, max_moves=max(1, env.game.max_moves - 1))
    rows = evaluate(
        rest,
        policy,
        starts=continuations,
        seed=seed * 1000 + 2 * it + 1,
        avoid_revisits=avoid_revisits,
    ).rows
    out = []
    for rs, per_id in plans:
        means = {
            i: float(np.mean([_moves(c, rows, params.fail_moves) for c in cells]))
            for i, cells in per_id.items()
        }
        if means:
            best = min(means.values())
            out.append((rs, {i: m - best for i, m in means.items()}))
    return out


def _moves(cell: tuple[float | None, int | None], rows: list[dict[str, Any]], fail: float) -> float:
    """A rollout's moves, the first included."""
    moves, index = cell
    if moves is not None:
        return moves
    assert index is not None
    row = rows[index]
    return 1.0 + float(row["moves"]) if row.get("outcome") == MATE else float(fail)
