"""Where a policy's own games waste moves: a diagnostic over greedy play, never a training signal.

``pyrelrl krk aliasing`` judges the policy's pick in uniformly sampled positions. The games a
policy loses are decided elsewhere, in the positions its own play leads to: on 12x12, loops
of a few r-actions in which no exact position repeats (so ``avoid_revisits`` does not see
them). This module plays the greedy policy exactly as ``krk eval`` does, judges every white
move by the tablebase (moves wasted against optimal defence) and sums, per (r-state,
r-action) pair, the moves wasted and how often the pair was picked late in lost games.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import asdict, dataclass, field
from functools import partial
from typing import Any

from pyrelrl.engine.terms import show
from pyrelrl.krk.evaluation import GameLog
from pyrelrl.krk.game import MATE
from pyrelrl.krk.judgement import LOSS, move_delta, r_action_wastes
from pyrelrl.krk.relational import KIND, leads_back, position_term
from pyrelrl.krk.tablebase import Tablebase
from pyrelrl.learn import Domain
from pyrelrl.learn.loop import offered


@dataclass
class PairRow:
    """One (r-state, r-action) pair of the policy's games."""

    rstate: str
    r_action: int
    picks: int = 0
    waste: float = 0.0
    late_lost_picks: int = 0
    excess: float = 0.0
    bests: dict[int, int] = field(default_factory=dict)

    @property
    def best(self) -> int | None:
        """The r-action most often best among those offered where this pair was picked."""
        return max(self.bests, key=lambda i: (self.bests[i], -i)) if self.bests else None


def waste_report(
    logs: Sequence[GameLog],
    tb: Tablebase,
    domain: Domain,
    *,
    after: int = 25,
    top: int = 20,
    avoid_revisits: bool | None = None,
) -> dict[str, Any]:
    """Per (r-state, r-action) pair of ``logs`` (games on ``tb``'s board): the picks, the
    moves wasted (summed over the pair's moves, weighted like the games), the picks after
    move ``after`` of lost games, and the excess: what the picked r-action's instances waste
    on average beyond the best r-action offered in the same position. A large excess means
    the policy ranks the r-actions of that r-state wrongly for this board; a large waste with
    a small excess, that no r-action of the r-state does better. Rows are sorted by waste.

    What was offered is what each game was played with: where it avoided revisits (as
    ``krk eval`` plays by default) the instances leading back into a position of the same
    game are left out, and so are r-actions left without one. ``avoid_revisits`` overrides
    each game's own rule, to compare the two."""
    last = domain.last_resorts()
    board = tb.board
    rows: dict[tuple[Any, int], PairRow] = {}
    outcomes: dict[str, int] = {}
    games = moves = late = 0
    total = 0.0
    for g in logs:
        games += g.weight
        outcomes[g.outcome] = outcomes.get(g.outcome, 0) + g.weight
        lost = g.outcome != MATE
        avoid = g.avoid_revisits if avoid_revisits is None else avoid_revisits
        visited: set[Any] = set()
        for i, (pos, move, rs, rid) in enumerate(g.moves):
            row = rows.get((rs, rid))
            if row is None:
                row = rows[(rs, rid)] = PairRow(", ".join(show(a) for a in rs), rid)
            w = move_delta(tb, pos, move, LOSS) * g.weight
            _, app = domain.rstate_and_actions(KIND, position_term(pos, tb.n))
            revisits = partial(leads_back, board, pos, visited=visited) if avoid else None
            value = r_action_wastes(tb, pos, offered(app, last, revisits), LOSS)
            visited.add(board.apply(pos, move))
            best = min(value, key=lambda j: (value[j], j))
            row.excess += (value[rid] - value[best]) * g.weight
            row.bests[best] = row.bests.get(best, 0) + g.weight
            row.picks += g.weight
            row.waste += w
            total += w
            moves += g.weight
            if lost and i >= after:
                row.late_lost_picks += g.weight
                late += g.weight
    ranked = sorted(rows.values(), key=lambda r: (-r.waste, r.r_action, r.rstate))[:top]
    shown = {r.r_action for r in ranked} | {r.best for r in ranked if r.best is not None}
    fallbacks = domain.fallbacks()
    posts = {
        rid: (str(general.args[0]), {f: str(v) for f, v in post.items()})
        for rid, (general, post) in domain.r_action_posts(KIND, shown).items()
    }
    return {
        "size": tb.n,
        "games": games,
        "outcomes": dict(sorted(outcomes.items())),
        "moves": moves,
        "waste": total,
        "waste_per_move": total / moves if moves else 0.0,
        "after": after,
        "late_lost_moves": late,
        "late_lost_share_of_rows": sum(r.late_lost_picks for r in ranked) / late if late else 0.0,
        "pairs": len(rows),
        "excess": sum(r.excess for r in rows.values()),
        "rows": [_row_json(r, posts, fallbacks) for r in ranked],
    }


def _row_json(
    r: PairRow, posts: dict[int, tuple[str, dict[str, str]]], fallbacks: frozenset[int]
) -> dict[str, Any]:
    d = asdict(r)
    del d["bests"]
    d["best"] = r.best
    d["post"] = posts.get(r.r_action, ("", {}))[1]
    d["label"] = r_action_label(r.r_action, posts, fallbacks)
    d["best_label"] = None if r.best is None else r_action_label(r.best, posts, fallbacks)
    return d


def r_action_label(
    rid: int, posts: dict[int, tuple[str, dict[str, str]]], fallbacks: frozenset[int]
) -> str:
    """A short description of an r-action: the piece, and what its postcondition says of the
    move's outcome, the box and the kings' distance (``fallback`` for the fallback's, and
    ``hand-written`` for r-actions of another shape)."""
    if rid in fallbacks:
        return f"fallback {rid}"
    if rid not in posts:
        return "hand-written"
    piece, post = posts[rid]
    return f"{piece}: " + " ".join(post[k] for k in ("outcome", "box_change", "kings_change"))
