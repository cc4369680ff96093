"""KRK benchmark: relational (BC + Q seeding + Q(lambda)) against flat tabular Q-learning.

Writes ``benchmarks/results/krk.json`` (learning curves, episodes to 90% mate rate, the
transfer table 5..12, bridge cost per step) and ``benchmarks/results/krk_curves.png``.

    scripts/run python benchmarks/krk.py [--episodes 3000] [--flat-episodes 200000] [--workers 2]
        [--backend processes|ray] [--address ADDR] [--set KEY=VALUE ...] [--out JSON]

``--config`` trains from another configuration than ``domains/krk/train.toml`` and ``--set``
overrides one of its keys for every seed, e.g. the pipeline with no oracle in the learner (Q
seeded from the traced games' returns instead of the tablebase):

    scripts/run python benchmarks/krk.py --flat-episodes 0 \
        --config domains/krk/train_no_oracle.toml \
        --out benchmarks/results/krk_no_oracle.json --policy-dir runs/krk_no_oracle

The curves' PNG is named after ``--out`` (``krk.json`` -> ``krk_curves.png``).

Every seed trains through the pipeline from ``domains/krk/train.toml`` (the shipped policy's
configuration) with the episodes, expert games and periodic evaluation given here. Ten
training seeds (``--seed`` and ``--extra-seeds``) are trained in parallel, since a single
seed's rate on the larger boards says little: each seed is a trial of
:func:`~pyrelrl.experiments.sweep.run_sweep` (:func:`seed_trial`), on local processes or on
Ray (docs/cluster.md), which trains on the worker's disk and returns its figures and its
policy folder's text files; this process writes the folders (``--policy-dir``, the other
seeds in ``seed<S>/`` under it). Each seed is also played from every won 8x8 position, and
the seed a user would ship knowing only the training board (every position mated, the
fewest moves) is reported with its transfer row. About 70 min on 2 cores;
``--flat-episodes 0`` skips the flat baseline.
"""

from __future__ import annotations

import argparse
import json
import os
import sys
import tempfile
import time
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
# The sweep's workers import this file as benchmarks.krk (TRIAL): from the checkout.
sys.path.insert(0, str(ROOT))

from pyrelrl.experiments.sweep import BACKENDS, TEXT_FILES, run_sweep  # noqa: E402
from pyrelrl.fileio import atomic_savefig, atomic_write_text  # noqa: E402
from pyrelrl.krk.evaluation import eval_positions, evaluate_on  # noqa: E402
from pyrelrl.krk.flat import FlatQ  # noqa: E402
from pyrelrl.krk.relational import KIND, position_term  # noqa: E402
from pyrelrl.krk.spec import SPEC  # noqa: E402
from pyrelrl.krk.tablebase import Tablebase  # noqa: E402
from pyrelrl.learn import Policy, episode_seed  # noqa: E402
from pyrelrl.learn.config import load_config, parse_override  # noqa: E402
from pyrelrl.learn.export import relocated  # noqa: E402
from pyrelrl.learn.pipeline import run  # noqa: E402

Overrides = list[tuple[tuple[str, ...], Any]]

RESULTS = ROOT / "benchmarks" / "results"
TRIAL = "benchmarks.krk:seed_trial"


def first_reaching(curve: list[dict[str, Any]], level: float) -> int | None:
    """First episode count whose greedy mate rate is at least ``level``."""
    for p in curve:
        if p["mate_rate"] >= level:
            return int(p["episode"])
    return None


def flat_curve(
    tb: Tablebase, episodes: int, every: int, starts: list[Any], seed: int
) -> tuple[list[dict[str, Any]], float]:
    """Learning curve of flat Q-learning with the same rewards, evaluated like the policy."""
    agent = FlatQ(tb, alpha=0.1, gamma=0.95, epsilon=0.1)
    curve = [{"episode": 0, "mate_rate": agent.evaluate(starts, seed + 2)}]
    t0 = time.perf_counter()
    for ep in range(episodes):
        agent.episode(None, episode_seed(seed, ep))
        if (ep + 1) % every == 0:
            curve.append({"episode": ep + 1, "mate_rate": agent.evaluate(starts, seed + 2)})
            print(f"flat Q: episode {ep + 1}: {curve[-1]['mate_rate']:.3f}", flush=True)
    return curve, time.perf_counter() - t0


def bridge_cost(domain: Any, tb: Tablebase, k: int = 300) -> dict[str, float]:
    """Microseconds per uncached r-state + applicable r-actions query (one per step): the
    learner's integer view, and relrl:applicable/4 with its answer as terms."""
    rng = np.random.default_rng(5)
    states = [position_term(tb.sample_won_white(rng), tb.n) for _ in range(k)]
    domain.clear_cache()
    t0 = time.perf_counter()
    for s in states:
        domain.rstate_and_actions(KIND, s)
    fast = (time.perf_counter() - t0) / k * 1e6
    t0 = time.perf_counter()
    for s in states[:30]:
        domain.applicable(KIND, s)
    generic = (time.perf_counter() - t0) / 30 * 1e6
    return {"fast_index_us_per_step": fast, "relrl_applicable_us_per_step": generic}


def plot(
    path: Path, rel: list[dict[str, Any]], flat: list[dict[str, Any]], trace_games: int
) -> None:
    """Learning curves: greedy mate rate against episodes (expert games count as episodes)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(7, 4))
    ax.plot(
        [trace_games + p["episode"] for p in rel],
        [p["mate_rate"] for p in rel],
        "o-",
        label=f"relational: {trace_games} expert games + Q(lambda) episodes",
    )
    if any(p["episode"] > 0 for p in flat):  # --flat-episodes 0 leaves only the start
        ax.plot(
            [max(p["episode"], 1) for p in flat],
            [p["mate_rate"] for p in flat],
            "s-",
            label="flat tabular Q-learning episodes",
        )
    ax.axhline(0.9, color="grey", ls="--", lw=0.8)
    ax.set_xscale("log")
    ax.set_xlabel("episodes (8x8, optimal defence, 50-move limit)")
    ax.set_ylabel("greedy mate rate (300 sampled won positions)")
    ax.set_ylim(0, 1.02)
    ax.legend(loc="center right")
    fig.tight_layout()
    atomic_savefig(fig, path, dpi=110)


SIZES = range(5, 13)


def transfer_table(
    policy: Policy,
    tb8: Tablebase,
    positions: int,
    seed: int,
    seed_label: int,
    sizes: Sequence[int] = SIZES,
) -> list[dict[str, Any]]:
    """The policy, learned on 8x8, on every board size in ``sizes`` without relearning."""
    rows = []
    for n in sizes:
        tb = tb8 if n == 8 else Tablebase.load_or_build(n)
        r = evaluate_on(policy, tb, positions=positions, seed=seed)
        rows.append(r.to_json())
        print(
            f"seed {seed_label}, {n}x{n}: mate {r.mate_rate:.3f} ratio {r.mean_moves_ratio}",
            flush=True,
        )
    return rows


def train_and_transfer(
    config_path: Path,
    overrides: Overrides,
    policy_dir: Path,
    positions: int,
    eval_seed: int,
    check_positions: str | int = "all",
    sizes: Sequence[int] = SIZES,
) -> dict[str, Any]:
    """One training seed through the pipeline, from ``config_path`` with ``overrides``, into
    ``policy_dir``: its report, the greedy curve of its periodic evaluations, its figures on
    the 8x8 positions ``check_positions`` and its transfer table."""
    config = load_config(config_path, lambda _n: SPEC.schema(), overrides)
    tb8 = Tablebase.load_or_build(8)
    summary = run(SPEC, config, policy_dir, progress=False)
    assert summary.policy is not None
    with summary.policy as policy:
        every8 = evaluate_on(policy, tb8, positions=check_positions, seed=eval_seed)
        print(
            f"seed {config.seed}, {check_positions} won 8x8 positions: mate "
            f"{every8.mate_rate:.5f} ratio {every8.mean_moves_ratio:.4f} longest "
            f"{every8.max_moves}",
            flush=True,
        )
        transfer = transfer_table(policy, tb8, positions, eval_seed, config.seed, sizes)
        r_states = len(policy.tables[KIND].rstates())
    curve = [
        {
            "episode": e["after_episodes"],
            "mate_rate": e["mate_rate"],
            "ratio": e["mean_moves_ratio"],
        }
        for e in summary.evaluations
    ]
    return {
        "report": {
            "config": config.to_table(),
            "prepare": summary.prepare,
            "training": summary.training,
            "curve": curve,
        },
        "r_states_in_q": r_states,
        "all_8x8": every8.to_json(),
        "transfer": transfer,
    }


def seed_trial(trial: dict[str, Any]) -> dict[str, Any]:
    """A sweep trial: :func:`train_and_transfer` of one seed (``trial["config"]``,
    ``trial["overrides"]`` as [key, value] pairs, ``"positions"``, ``"eval_seed"``,
    ``"check_positions"``, ``"sizes"``) into a temporary folder on the worker's disk. The
    result adds the run folder's text files and where they were (``files``, ``origin``: see
    :func:`write_policy`), so the driver needs no disk shared with the worker."""
    overrides: Overrides = [(tuple(key), value) for key, value in trial["overrides"]]
    with tempfile.TemporaryDirectory(prefix="pyrelrl-krk-seed-") as tmp:
        folder = Path(tmp)
        result = train_and_transfer(
            Path(trial["config"]),
            overrides,
            folder,
            trial["positions"],
            trial["eval_seed"],
            trial["check_positions"],
            trial["sizes"],
        )
        # The folder's own text files (policy, learned.pl, metrics); not its checkpoints,
        # which nothing here resumes from.
        result["files"] = {
            f.name: f.read_text() for f in sorted(folder.iterdir()) if f.suffix in TEXT_FILES
        }
        result["origin"] = str(folder.resolve())
    return result


def write_policy(result: dict[str, Any], folder: Path) -> None:
    """Write a :func:`seed_trial` result's run folder files into ``folder``, the policy's
    paths to its rules rebased from where the worker trained it."""
    folder.mkdir(parents=True, exist_ok=True)
    for name, text in relocated(result["files"], result["origin"], folder).items():
        atomic_write_text(folder / name, text)


def train_seeds(
    trials: list[dict[str, Any]],
    folders: list[Path],
    *,
    workers: int,
    backend: str = "processes",
    address: str | None = None,
) -> list[dict[str, Any]]:
    """Run the :func:`seed_trial` trials (in ``workers`` processes, or on Ray at
    ``address``), write each one's policy folder into ``folders`` and return their results
    (without the files), in the trials' order."""
    with tempfile.TemporaryDirectory(prefix="pyrelrl-krk-seeds-") as tmp:
        done = run_sweep(
            TRIAL, trials, tmp, workers=workers, progress=False, backend=backend, address=address
        )
    runs = []
    for trial, folder in zip(trials, folders, strict=True):
        result = done[trial["id"]]
        write_policy(result, folder)
        runs.append({k: v for k, v in result.items() if k not in ("files", "origin")})
    return runs


def seed_trials(
    config_path: Path,
    seeds: list[int],
    base: Overrides,
    eval_every: int,
    positions: int,
    eval_seed: int,
    check_positions: str | int = "all",
    sizes: Sequence[int] = SIZES,
) -> list[dict[str, Any]]:
    """One :func:`seed_trial` per training seed; only the first evaluates periodically."""
    return [
        {
            "id": f"seed{x}",
            "config": str(config_path.resolve()),
            "overrides": [
                [list(key), value]
                for key, value in [
                    *base,
                    (("seed",), x),
                    (("training", "eval_every"), eval_every if i == 0 else 0),
                ]
            ],
            "positions": positions,
            "eval_seed": eval_seed,
            "check_positions": check_positions,
            "sizes": list(sizes),
        }
        for i, x in enumerate(seeds)
    ]


def select_on_8x8(runs: dict[str, dict[str, Any]]) -> str | None:
    """The training seed a user would ship knowing only the training board: among those
    that mate in every won 8x8 position, the lowest mean moves ratio (ties: the lower seed)."""
    full = [s for s, r in runs.items() if r["all_8x8"]["mate_rate"] == 1.0]
    return min(full, key=lambda s: (runs[s]["all_8x8"]["mean_moves_ratio"], int(s)), default=None)


def curves_png(out: Path) -> Path:
    """The curves' PNG beside the JSON ``out``: ``krk.json`` -> ``krk_curves.png``."""
    return out.with_name(f"{out.stem}_curves.png")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--episodes", type=int, default=3000)
    ap.add_argument("--trace-games", type=int, default=2000)
    ap.add_argument(
        "--flat-episodes", type=int, default=200_000, help="flat Q-learning budget (0: skip it)"
    )
    ap.add_argument("--eval-every", type=int, default=500)
    ap.add_argument("--eval-positions", type=int, default=300)
    ap.add_argument("--transfer-positions", type=int, default=500)
    ap.add_argument(
        "--transfer-seed",
        type=int,
        default=None,
        help="sample of the transfer positions (--seed + 11)",
    )
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument(
        "--extra-seeds",
        default="1,2,3,4,5,6,7,8,9",
        help="training seeds whose transfer tables are reported too ('' for none)",
    )
    ap.add_argument(
        "--workers", type=int, default=2, help="training seeds run in parallel (default 2)"
    )
    ap.add_argument(
        "--backend",
        choices=BACKENDS,
        default="processes",
        help="where the seeds run: local processes (default) or Ray (docs/cluster.md)",
    )
    ap.add_argument(
        "--address",
        metavar="ADDR",
        default=None,
        help="with --backend ray: the Ray cluster's address (default: start a local Ray)",
    )
    ap.add_argument(
        "--check-positions",
        default="all",
        help="the 8x8 positions each seed is played from to choose one: 'all' (default, every "
        "won position) or a sample size (a quick run)",
    )
    ap.add_argument(
        "--config",
        type=Path,
        default=SPEC.default_config(),
        help="training configuration (default: domains/krk/train.toml)",
    )
    ap.add_argument(
        "--set",
        dest="sets",
        action="append",
        default=[],
        metavar="KEY=VALUE",
        help="override one key of train.toml for every seed (TOML value, repeatable)",
    )
    ap.add_argument("--out", type=Path, default=RESULTS / "krk.json")
    ap.add_argument("--policy-dir", type=Path, default=RESULTS / "krk_policy")
    ap.add_argument("--plot-only", action="store_true", help="redraw the PNG from --out")
    args = ap.parse_args()
    if args.flat_episodes < 0:
        ap.error("--flat-episodes must be 0 (skip) or positive")
    if args.workers < 1:
        ap.error("--workers must be at least 1")
    if args.address is not None and args.backend != "ray":
        ap.error("--address needs --backend ray")
    if args.check_positions != "all" and not (
        args.check_positions.isdigit() and int(args.check_positions) > 0
    ):
        ap.error("--check-positions must be 'all' or a positive count")
    if args.plot_only:
        old = json.loads(args.out.read_text())
        plot(
            curves_png(args.out),
            old["relational_curve"],
            old["flat_curve"],
            old["episodes_to_90"]["relational_trace_games"],
        )
        return

    tb8 = Tablebase.load_or_build(8)
    base: Overrides = [
        (("training", "episodes"), args.episodes),
        (("demonstrations", "games"), args.trace_games),
        (("training", "eval_episodes"), args.eval_positions),
        *(parse_override(text) for text in args.sets),
    ]
    extras = [int(x) for x in args.extra_seeds.split(",") if x.strip()]
    transfer_seed = args.seed + 11 if args.transfer_seed is None else args.transfer_seed
    seeds = [args.seed, *extras]
    check: str | int = "all" if args.check_positions == "all" else int(args.check_positions)
    trials = seed_trials(
        args.config, seeds, base, args.eval_every, args.transfer_positions, transfer_seed, check
    )
    folders = [args.policy_dir, *(args.policy_dir / f"seed{x}" for x in extras)]
    if args.backend == "ray" and args.address is None:
        # A local Ray's workers inherit this environment: they import benchmarks.krk from
        # the checkout whichever folder the driver was started in.
        old = os.environ.get("PYTHONPATH")
        os.environ["PYTHONPATH"] = str(ROOT) + (os.pathsep + old if old else "")
    runs = train_seeds(
        trials, folders, workers=args.workers, backend=args.backend, address=args.address
    )
    for x, one in zip(seeds, runs, strict=True):
        rates = " ".join(f"{r['mate_rate']:.3f}" for r in one["transfer"])
        print(f"seed {x}: transfer 5..12 {rates}", flush=True)
    main_run = runs[0]
    rep = main_run["report"]
    rel_curve = rep["curve"]
    transfer = main_run["transfer"]
    # The larger boards move by several points with the training seed alone.
    named = {str(x): r for x, r in zip(seeds, runs, strict=True)}
    by_seed = {s: [r["mate_rate"] for r in one["transfer"]] for s, one in named.items()}
    chosen = select_on_8x8(named)
    # Measured here, with no training running beside it.
    with Policy.load(args.policy_dir) as policy:
        cost = bridge_cost(policy.domain, tb8)
    starts = eval_positions(tb8, args.eval_positions, args.seed + 1)
    flat, flat_s = flat_curve(
        tb8, args.flat_episodes, max(args.flat_episodes // 10, 1), starts, args.seed
    )
    rel90 = first_reaching(rel_curve, 0.9)
    flat90 = first_reaching(flat, 0.9)
    result = {
        "config": rep["config"],
        "config_file": str(args.config.resolve().relative_to(ROOT))
        if args.config.resolve().is_relative_to(ROOT)
        else str(args.config),
        "sets": args.sets,
        "oracle_in_learner": bool(rep["prepare"].get("seeding", {}).get("oracle", False)),
        "clone": rep["prepare"]["cloning"],
        "r_states_in_q": main_run["r_states_in_q"],
        "train_seconds": rep["training"]["seconds"],
        "relational_curve": rel_curve,
        "flat_curve": flat,
        "flat_seconds": flat_s,
        "episodes_to_90": {
            # RL episodes after cloning and seeding; the expert games count as episodes too.
            "relational_rl": rel90,
            "relational_trace_games": args.trace_games,
            "relational_total": None if rel90 is None else rel90 + args.trace_games,
            "flat": flat90,
            "flat_budget": args.flat_episodes,
            # A lower bound when flat Q-learning never got there within its budget.
            "factor": (
                None
                if rel90 is None or not args.flat_episodes
                else (flat90 if flat90 is not None else args.flat_episodes)
                / (rel90 + args.trace_games)
            ),
            "factor_is_lower_bound": flat90 is None and bool(args.flat_episodes),
        },
        "transfer": transfer,
        "transfer_sizes": list(SIZES),
        "transfer_positions": args.transfer_positions,
        "transfer_positions_seed": transfer_seed,
        "transfer_mate_rate_by_training_seed": by_seed,
        "transfer_worst_seed": [min(col) for col in zip(*by_seed.values(), strict=True)],
        "transfer_mean_over_seeds": [
            sum(col) / len(col) for col in zip(*by_seed.values(), strict=True)
        ],
        # Every seed on every won 8x8 position, and the one chosen on 8x8 alone: whether
        # shipping that seed meets the transfer target is what a user would see.
        "all_8x8_by_training_seed": {
            s: {k: r["all_8x8"][k] for k in ("mate_rate", "mean_moves_ratio", "max_moves")}
            for s, r in named.items()
        },
        "seed_chosen_on_8x8": chosen,
        "chosen_seed_transfer": None if chosen is None else by_seed[chosen],
        "bridge": cost,
        "targets": {
            "mate_rate_8x8": 1.0,
            "mean_moves_ratio": 1.3,
            "transfer_min": 0.99,
            "episodes_factor": 50,
        },
    }
    args.out.parent.mkdir(parents=True, exist_ok=True)
    atomic_write_text(args.out, json.dumps(result, indent=1))
    plot(curves_png(args.out), rel_curve, flat, args.trace_games)
    print(json.dumps(result["episodes_to_90"], indent=1))


if __name__ == "__main__":
    main()
