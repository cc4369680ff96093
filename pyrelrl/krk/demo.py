"""The KRK part of ``make demo``: the shipped policy's configuration (``domains/krk/train.toml``)
trained through the pipeline with the demo's seed (the shipped policy's seed was chosen on
8x8; the demo keeps its own, which was not chosen) and, for time, 2 of its 8 iterations of
policy improvement by rollouts, then evaluated on 8x8 and on one other board size without
relearning, printed beside the chapter's targets."""

from __future__ import annotations

import json
import time
from collections.abc import Sequence
from pathlib import Path
from typing import Any

from pyrelrl.fileio import atomic_write_text
from pyrelrl.krk.evaluation import evaluate_on
from pyrelrl.krk.spec import SPEC, tablebase
from pyrelrl.learn.config import load_config
from pyrelrl.learn.pipeline import run

TARGETS = {
    "mate_rate": "100% (8x8, 50 moves, optimal defence)",
    "mean_moves_ratio": "<= 1.3x optimal dtm",
    "transfer": ">= 99% on every size 5..12",
}


def run_demo(
    out_dir: str | Path,
    seed: int = 0,
    *,
    overrides: Sequence[tuple[tuple[str, ...], Any]] = (),
    positions: int = 300,
    transfer_size: int = 10,
    progress: bool = True,
) -> dict[str, Any]:
    """Train on 8x8 into ``out_dir``, evaluate on 8x8 and ``transfer_size``; print and
    return a table (also written to ``out_dir/demo.json``). Same seed, same numbers."""
    t0 = time.perf_counter()
    out = Path(out_dir)
    path = SPEC.default_config()
    assert path is not None
    config = load_config(path, lambda _n: SPEC.schema(), [(("seed",), seed), *overrides])
    summary = run(SPEC, config, out, progress=progress)
    assert summary.policy is not None
    with summary.policy as policy:
        rows = [
            evaluate_on(policy, tablebase(n), positions=positions, seed=seed + 11).to_json()
            for n in (config.section("environment").size, transfer_size)
        ]
        r_states = len(policy.tables["krk"].rstates())
    result = {
        "seed": seed,
        "episodes": config.training.episodes,
        "rollout_iterations": config.section("rollouts").iterations,
        "trace_games": config.section("demonstrations").games,
        "r_actions": summary.prepare["cloning"]["induced"]["krk"],
        "r_states": r_states,
        "train_seconds": summary.training["seconds"],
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
        f"{result['train_seconds']:.0f}s, {result['rollout_iterations']} iterations of "
        f"rollouts (the shipped policy: 8) (total {result['total_seconds']:.0f}s)"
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
