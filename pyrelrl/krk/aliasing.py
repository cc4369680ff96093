"""Where a policy's r-states alias across board sizes: a diagnostic, never a training signal.

An r-state stands for positions of every board size. The policy picks one r-action per
r-state, and what that r-action is worth can change with the size: on 8x8 a king move in a
``king_dist(far)`` r-state may be as good as a squeeze, on 12x12, where "far" means up to 11
squares, it wastes moves. For sampled won positions of a training and a target size this
module measures, per r-state, how many moves the policy's pick wastes beyond the best
r-action applicable in the same position (both judged by the tablebase against optimal
defence), so that a relation designer sees which r-states to split.
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import asdict, dataclass, field
from typing import Any

from pyrelrl.engine.terms import show
from pyrelrl.krk.evaluation import eval_positions
from pyrelrl.krk.judgement import LOSS, r_action_wastes
from pyrelrl.krk.relational import KIND, position_term
from pyrelrl.krk.tablebase import Tablebase
from pyrelrl.learn import Policy
from pyrelrl.learn.loop import offered
from pyrelrl.progress import Progress


@dataclass
class BoardLoss:
    """Per r-state sums over one board's sampled positions."""

    positions: int = 0
    loss: float = 0.0
    picks: dict[int, int] = field(default_factory=dict)
    bests: dict[int, int] = field(default_factory=dict)

    def mean(self) -> float:
        """Moves lost per position of this r-state."""
        return self.loss / self.positions if self.positions else 0.0


def board_losses(
    policy: Policy,
    tb: Tablebase,
    positions: int,
    seed: int,
    *,
    progress: bool = False,
) -> dict[Any, BoardLoss]:
    """For ``positions`` sampled won positions of ``tb``'s board (white to move), per
    r-state: how often it occurs, the moves the greedy pick wastes beyond the best offered
    r-action (each r-action judged by the mean waste of its instances, the move among them
    being chosen uniformly), and which r-actions were picked (by the policy's greedy rule)
    and best."""
    out: dict[Any, BoardLoss] = {}
    starts = eval_positions(tb, positions, seed)
    bar = Progress(len(starts), f"aliasing {tb.n}x{tb.n}", enabled=progress)
    domain = policy.domain
    last = domain.last_resorts()
    for pos, _ in starts:
        rs, app = domain.rstate_and_actions(KIND, position_term(pos, tb.n))
        app = offered(app, last)
        if not app:
            bar.update(1)
            continue
        value = r_action_wastes(tb, pos, app, LOSS)
        ids = sorted(app)
        pick = policy.choose(KIND, rs, ids)
        best = min(ids, key=lambda i: value[i])
        row = out.setdefault(rs, BoardLoss())
        row.positions += 1
        row.loss += value[pick] - value[best]
        row.picks[pick] = row.picks.get(pick, 0) + 1
        row.bests[best] = row.bests.get(best, 0) + 1
        bar.update(1)
    bar.close()
    return out


def _top(counts: dict[int, int]) -> int | None:
    return max(counts, key=lambda i: (counts[i], -i)) if counts else None


@dataclass
class AliasRow:
    """One r-state of the target board."""

    rstate: str
    target_share: float
    target_loss: float
    train_loss: float | None
    train_positions: int
    target_pick: int | None
    target_best: int | None

    @property
    def cost(self) -> float:
        """Wasted moves per sampled target position that this r-state accounts for."""
        return self.target_share * self.target_loss


def aliasing_report(
    train: dict[Any, BoardLoss], target: dict[Any, BoardLoss], top: int = 20
) -> dict[str, Any]:
    """Compare the two boards' per-r-state losses; rows sorted by their cost on the target."""
    n_target = sum(r.positions for r in target.values())
    n_train = sum(r.positions for r in train.values())
    rows = []
    for rs, r in target.items():
        tr = train.get(rs)
        rows.append(
            AliasRow(
                rstate=", ".join(show(a) for a in rs),
                target_share=r.positions / n_target,
                target_loss=r.mean(),
                train_loss=None if tr is None else tr.mean(),
                train_positions=0 if tr is None else tr.positions,
                target_pick=_top(r.picks),
                target_best=_top(r.bests),
            )
        )
    rows.sort(key=lambda a: -a.cost)
    unseen = sum(r.positions for rs, r in target.items() if rs not in train)
    return {
        "train_positions": n_train,
        "target_positions": n_target,
        "train_loss_per_position": _per(train.values(), n_train),
        "target_loss_per_position": _per(target.values(), n_target),
        "target_share_unseen_on_train": unseen / n_target if n_target else 0.0,
        "rows": [asdict(a) | {"cost": a.cost} for a in rows[:top]],
    }


def _per(rows: Iterable[BoardLoss], n: int) -> float:
    return sum(r.loss for r in rows) / n if n else 0.0
