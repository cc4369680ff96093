"""KRK's ``quality`` seeding: Q from the tablebase's judgement of every offered r-action.

It is an **oracle**: the exact tablebase says how good each r-action is, beyond anything the
traces and their rewards show. The pipeline records that in the report and in the exported
``policy.json`` (``oracle_in_learner``).
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Any

from pyrelrl.krk.board import Position
from pyrelrl.krk.judgement import LOSS, r_action_wastes
from pyrelrl.krk.relational import KIND, term_position
from pyrelrl.krk.tablebase import Tablebase
from pyrelrl.learn.domain import Domain
from pyrelrl.learn.loop import offered
from pyrelrl.learn.qtable import QTable
from pyrelrl.learn.seeding import Demonstrations


@dataclass(frozen=True)
class QualityParams:
    """``[seeding] strategy = "quality"``: Q = base + scale / (1 + mean waste)."""

    base: float = -60.0
    """Pessimistic (below a mate's return), so that learning raises what works instead of
    leaving the experts' r-actions for unexplored ones."""
    scale: float = 50.0
    loss: float = field(default=LOSS, metadata={"min": 0.0})
    """Moves charged for a move that throws the win away (stalemate, rook lost)."""


@dataclass(frozen=True)
class QualitySeeding:
    """A greedy r-action policy plays a uniformly chosen instance of the r-action it picks,
    so what an r-action is worth in an r-state is the mean number of moves its instances
    waste (:func:`~pyrelrl.krk.judgement.move_delta`). For every (r-state, r-action) offered
    in a frame on the tablebase's board (every expert's frames, each position once: the
    weaker experts visit more varied positions), Q = base + scale / (1 + mean waste). The
    fallback is judged like any other r-action; the last resort, never offered beside
    them, is not seeded."""

    params: QualityParams
    tablebase: Tablebase
    oracle: bool = True

    def __call__(
        self, domain: Domain, tables: Mapping[str, QTable], demos: Demonstrations
    ) -> dict[str, Any]:
        p, tb, q = self.params, self.tablebase, tables[KIND]
        total: dict[tuple[Any, int], float] = {}
        count: dict[tuple[Any, int], int] = {}
        seen: set[Position] = set()
        for frame in demos.frames:
            n, pos = term_position(frame.state)
            if n != tb.n or pos in seen:
                continue
            seen.add(pos)
            rs, app = domain.rstate_and_actions(KIND, frame.state)
            for i, waste in r_action_wastes(
                tb, pos, offered(app, domain.last_resorts()), p.loss
            ).items():
                total[rs, i] = total.get((rs, i), 0.0) + waste
                count[rs, i] = count.get((rs, i), 0) + 1
        for key, c in count.items():
            q[key] = p.base + p.scale / (1.0 + total[key] / c)
        return {"frames": len(seen), "pairs": len(count), "tablebase": f"{tb.n}x{tb.n}"}
