"""The KRK run of ``make demo``: BC + Q seeding + Q(lambda) on 8x8 with ``krk train``'s
defaults (the shipped policy's configuration; it was trained with ``--seed 3``, chosen on
8x8, and the demo keeps seed 0, which was not chosen), then evaluation on 8x8 and on one
other board size without relearning, printed beside the chapter's targets."""

from __future__ import annotations

import json
import time
from pathlib import Path
from typing import Any

from pyrelrl.fileio import atomic_write_text
from pyrelrl.krk.learning import TrainConfig, evaluate, train_krk
from pyrelrl.krk.tablebase import Tablebase

TARGETS = {
    "mate_rate": "100% (8x8, 50 moves, optimal defence)",
    "mean_moves_ratio": "<= 1.3x optimal dtm",
    "transfer": ">= 99% on every size 5..12",
}


def run_demo(
    out_dir: str | Path,
    seed: int = 0,
    *,
    episodes: int = TrainConfig.episodes,
    trace_games: int = TrainConfig.trace_games,
    positions: int = 300,
    transfer_size: int = 10,
    progress: bool = True,
) -> dict[str, Any]:
    """Train on 8x8, evaluate on 8x8 and ``transfer_size``; print and return a table.

    Writes the policy and ``demo.json`` into ``out_dir``. Same seed, same numbers.
    """
    t0 = time.perf_counter()
    out = Path(out_dir)
    cfg = TrainConfig(
        size=8,
        episodes=episodes,
        seed=seed,
        trace_games=trace_games,
        eval_every=0,
        checkpoint_every=max(episodes, 1),
    )
    tb8 = Tablebase.load_or_build(8)
    domain, q, rep = train_krk(cfg, out, progress=progress, tb=tb8)
    rows = []
    for n in (8, transfer_size):
        tb = tb8 if n == 8 else Tablebase.load_or_build(n)
        r = evaluate(domain, q, tb, positions=positions, seed=seed + 11)
        rows.append(r.to_json())
    result = {
        "seed": seed,
        "episodes": episodes,
        "trace_games": trace_games,
        "r_actions": rep.clone["induced"],
        "r_states": len(q.rstates()),
        "train_seconds": rep.train_seconds,
        "total_seconds": time.perf_counter() - t0,
        "eval": rows,
        "targets": TARGETS,
    }
    atomic_write_text(out / "demo.json", json.dumps(result, indent=1))
    print_table(result)
    return result


def print_table(result: dict[str, Any]) -> None:
    """The demo's table: ours beside the targets."""
    print()
    print(
        f"KRK demo: {result['trace_games']} expert games -> {result['r_actions']} r-actions, "
        f"{result['r_states']} r-states; {result['episodes']} Q(lambda) episodes in "
        f"{result['train_seconds']:.0f}s (total {result['total_seconds']:.0f}s)"
    )
    print(
        f"{'board':>6} {'positions':>9} {'mate rate':>10} {'moves/dtm':>10} {'draws':>6} "
        f"{'timeouts':>8}   target"
    )
    for r in result["eval"]:
        ratio = "-" if r["mean_moves_ratio"] is None else f"{r['mean_moves_ratio']:.2f}"
        target = (
            f"{TARGETS['mate_rate']}, {TARGETS['mean_moves_ratio']}"
            if r["size"] == 8
            else TARGETS["transfer"]
        )
        print(
            f"{r['size']:>4}x{r['size']:<1} {r['positions']:>9} {r['mate_rate']:>10.1%} "
            f"{ratio:>10} {r['draws']:>6} {r['timeouts']:>8}   {target}"
        )
    print(
        "chapter (KRK is its running example; it reports no KRK numbers); a straightforward "
        "build here reached ~89% on 8x8 (docs/calibration.md)"
    )
