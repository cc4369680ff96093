"""KRK speed benchmark (issue 24 part 2): evaluation and tablebases, old code against new in
the same run. Writes ``benchmarks/results/krk_speed.json``.

    scripts/run python benchmarks/krk_speed.py [--subset 2000] [--workers 2]

* ``tablebase``: build time, peak RSS and array bytes of each board size, every build in a
  fresh process (so that its peak RSS is its own), today's retrograde
  (``pyrelrl.krk.retrograde``) and the frozen one from before issue 24
  (``benchmarks/baseline/krk_retrograde.py``, up to ``--tb-old-max``); the arrays of both are
  asserted equal on the sizes both build.
* ``eval8``: the shipped policy played from every won 8x8 position (``krk eval --positions
  all``: one start per symmetry class, weighted). The old path (relrl's generic answer path,
  the frozen evaluation environment of ``benchmarks/baseline/krk_eval.py``) and the new one
  play a fixed random subset of ``--subset`` of those starts in alternating blocks (their
  rows must be identical, game for game); the new path also plays it in ``--workers``
  processes and plays every start, alone and in parallel (same figures). The old path's time
  for every start is its subset time scaled per game, labelled as scaled (an estimate: a
  larger run finds more answers in its cache, which helps the old, slower path more).
* ``eval_large``: the shipped policy on ``--large-positions`` sampled won positions (seed 0)
  of boards 13..16: mate rate and time (tablebases from the cache, built when missing).
"""

from __future__ import annotations

import argparse
import json
import platform
import subprocess
import sys
import time
from pathlib import Path
from typing import Any

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from pyrelrl.fileio import atomic_write_text  # noqa: E402
from pyrelrl.krk.evaluation import _figures, canonical_won_positions, evaluate_on  # noqa: E402
from pyrelrl.krk.spec import tablebase  # noqa: E402
from pyrelrl.learn import Policy  # noqa: E402
from pyrelrl.learn.evaluation import evaluate  # noqa: E402
from pyrelrl.paths import domain_dir  # noqa: E402

POLICY = domain_dir("krk") / "policies" / "default"
OLD_RETROGRADE = ROOT / "benchmarks" / "baseline" / "krk_retrograde.py"

# Run in a fresh interpreter: build one tablebase, report time, peak RSS and array bytes.
_BUILD = """
import importlib.util, json, resource, sys, time
import numpy as np
n, which, out = int(sys.argv[1]), sys.argv[2], sys.argv[3]
if which == "old":
    spec = importlib.util.spec_from_file_location("krk_retrograde_old", sys.argv[4])
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    solve = mod.solve
else:
    from pyrelrl.krk.retrograde import solve
t0 = time.perf_counter()
wtm, btm = solve(n)
seconds = time.perf_counter() - t0
np.savez(out, wtm=wtm, btm=btm)
print(json.dumps({"seconds": seconds,
                  "peak_rss_mb": resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024,
                  "array_bytes": int(wtm.nbytes + btm.nbytes),
                  "max_dtm": int(max(wtm.max(), btm.max()))}))
"""


def build_in_process(n: int, which: str, tmp: Path) -> tuple[dict[str, Any], Path]:
    """One tablebase build in a fresh interpreter: its figures and the file of its arrays."""
    out = tmp / f"tb_{which}_{n}.npz"
    cmd = [sys.executable, "-c", _BUILD, str(n), which, str(out), str(OLD_RETROGRADE)]
    res = subprocess.run(cmd, capture_output=True, text=True, check=True, cwd=ROOT)
    return json.loads(res.stdout.strip().splitlines()[-1]), out


def tablebase_rows(sizes: list[int], old_max: int, tmp: Path) -> dict[str, Any]:
    """Build figures per size, old and new, arrays asserted equal where both ran."""
    rows: dict[str, Any] = {}
    for n in sizes:
        new, new_file = build_in_process(n, "new", tmp)
        row: dict[str, Any] = {"new": new, "placements": (n * n) ** 3}
        if n <= old_max:
            old, old_file = build_in_process(n, "old", tmp)
            with np.load(new_file) as a, np.load(old_file) as b:
                assert np.array_equal(a["wtm"], b["wtm"]) and np.array_equal(a["btm"], b["btm"])
            row["old"] = old
            row["old_over_new_seconds"] = old["seconds"] / new["seconds"]
            row["identical"] = True
            old_file.unlink()
        new_file.unlink()
        rows[str(n)] = row
        print(f"tablebase {n}x{n}: {json.dumps(row)}", flush=True)
    return rows


def _rows(
    policy: Policy, env: Any, fast: bool, starts: list[Any], seed: int, first: int
) -> list[dict[str, Any]]:
    """The greedy evaluation's rows of ``starts`` in ``env``, on the fast or generic path."""
    policy.domain.fast = fast  # type: ignore[attr-defined]
    return evaluate(
        env,
        policy,
        starts=[p for p, _ in starts],
        seed=seed,
        avoid_revisits=True,
        no_action_reward=0.0,
        first=first,
    ).rows


def old_eval_rows(
    policy: Policy, tb: Any, starts: list[Any], seed: int, first: int
) -> list[dict[str, Any]]:
    """The evaluation before issue 24: generic answers (``fast=False``) and the frozen
    environment of ``benchmarks/baseline/krk_eval.py``."""
    sys.path.insert(0, str(ROOT / "benchmarks" / "baseline"))
    from krk_eval import KRKEnv as OldEnv

    return _rows(policy, OldEnv(tb, defence="optimal", max_moves=50), False, starts, seed, first)


def new_eval_rows(
    policy: Policy, tb: Any, starts: list[Any], seed: int, first: int
) -> list[dict[str, Any]]:
    """Today's evaluation (what :func:`evaluate_on` plays, one process)."""
    from pyrelrl.krk.relational import KRKEnv

    return _rows(policy, KRKEnv(tb, max_moves=50), True, starts, seed, first)


def eval8(subset: int, workers: int, full: bool, blocks: int = 8) -> dict[str, Any]:
    """Old and new evaluation of every won 8x8 position (see the module docstring).

    The subset is played in ``blocks`` blocks, old and new alternating (which goes first
    alternating too), by one policy whose answer cache each path fills with its own keys, so
    that the load of the machine weighs on both alike; every block's rows must be equal."""
    tb = tablebase(8)
    everything = canonical_won_positions(tb)
    rng = np.random.default_rng(24)
    pick = sorted(rng.choice(len(everything), size=min(subset, len(everything)), replace=False))
    starts = [everything[i] for i in pick]
    out: dict[str, Any] = {
        "starts_all": len(everything),
        "positions_all": sum(w for _, w in everything),
        "subset": len(starts),
        "blocks": blocks,
    }
    t_old = t_new = 0.0
    rows: list[dict[str, Any]] = []
    step = -(-len(starts) // blocks)
    with Policy.load(POLICY) as pol:
        for b, first in enumerate(range(0, len(starts), step)):
            block = starts[first : first + step]
            got = {}
            for which in ("old", "new") if b % 2 == 0 else ("new", "old"):
                play = old_eval_rows if which == "old" else new_eval_rows
                t0 = time.perf_counter()
                got[which] = play(pol, tb, block, 0, first)
                dt = time.perf_counter() - t0
                if which == "old":
                    t_old += dt
                else:
                    t_new += dt
            assert got["old"] == got["new"], first  # the same games, ply for ply
            rows += got["new"]
        fig = _figures(pol, tb, starts, rows, "optimal", True, False, 0.0).figures()
    with Policy.load(POLICY) as pol:
        check = evaluate_on(pol, tb, starts=starts, seed=0, max_moves=50)
        assert check.figures() == fig
    out["subset_old_seconds"] = t_old
    out["subset_new_seconds"] = t_new
    out["subset_single_core_speedup"] = t_old / t_new
    out["subset_figures"] = fig
    with Policy.load(POLICY) as pol:
        t0 = time.perf_counter()
        par = evaluate_on(pol, tb, starts=starts, seed=0, max_moves=50, workers=workers)
        t_par = time.perf_counter() - t0
        assert par.figures() == fig
    out["workers"] = workers
    out["subset_new_parallel_seconds"] = t_par
    out["subset_parallel_speedup"] = t_old / t_par
    print(f"eval8 subset: {json.dumps(out)}", flush=True)
    if full:
        with Policy.load(POLICY) as pol:
            t0 = time.perf_counter()
            res = evaluate_on(pol, tb, positions="all", seed=0, max_moves=50)
            t_full = time.perf_counter() - t0
        with Policy.load(POLICY) as pol:
            t0 = time.perf_counter()
            res_par = evaluate_on(pol, tb, positions="all", seed=0, max_moves=50, workers=workers)
            t_full_par = time.perf_counter() - t0
        assert res_par.figures() == res.figures()
        old_scaled = t_old / len(starts) * len(everything)
        out["all"] = {
            "figures": res.figures(),
            "new_seconds": t_full,
            "new_parallel_seconds": t_full_par,
            "old_seconds_scaled_from_subset": old_scaled,
            "single_core_speedup_vs_scaled_old": old_scaled / t_full,
            "parallel_speedup_vs_scaled_old": old_scaled / t_full_par,
        }
        print(f"eval8 all: {json.dumps(out['all'])}", flush=True)
    return out


def eval_large(sizes: list[int], positions: int, workers: int) -> dict[str, Any]:
    """The shipped policy's mate rate on larger boards (new path, ``workers`` processes)."""
    rows: dict[str, Any] = {}
    for n in sizes:
        t0 = time.perf_counter()
        tb = tablebase(n)
        t_tb = time.perf_counter() - t0
        with Policy.load(POLICY) as pol:
            t0 = time.perf_counter()
            res = evaluate_on(pol, tb, positions=positions, seed=0, workers=workers)
            t_eval = time.perf_counter() - t0
        fig = res.figures()
        rows[str(n)] = {
            "tablebase_load_or_build_seconds": t_tb,
            "eval_seconds": t_eval,
            "workers": workers,
            **{k: fig[k] for k in ("positions", "mate_rate", "mean_moves_ratio", "draws")},
            **{k: fig[k] for k in ("timeouts", "stuck", "mean_moves", "mean_dtm", "max_moves")},
        }
        print(f"eval {n}x{n}: {json.dumps(rows[str(n)])}", flush=True)
    return rows


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--out", type=Path, default=ROOT / "benchmarks/results/krk_speed.json")
    ap.add_argument("--subset", type=int, default=2000, help="starts the old path plays")
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--no-full", action="store_true", help="skip the new path's full run")
    ap.add_argument("--tb-sizes", default="8,12,13,14,16")
    ap.add_argument("--tb-old-max", type=int, default=14)
    ap.add_argument("--large-sizes", default="13,14,15,16")
    ap.add_argument("--large-positions", type=int, default=500)
    ap.add_argument("--skip", default="", help="comma-separated sections to skip")
    args = ap.parse_args()
    skip = set(filter(None, args.skip.split(",")))
    results: dict[str, Any] = {"python": platform.python_version(), "machine_cores": 2}
    if args.out.exists():  # keep the sections this run skips
        results = json.loads(args.out.read_text()) | results
    import tempfile

    if "tablebase" not in skip:
        with tempfile.TemporaryDirectory(prefix="krk-tb-") as tmp:
            sizes = [int(x) for x in args.tb_sizes.split(",")]
            results["tablebase"] = tablebase_rows(sizes, args.tb_old_max, Path(tmp))
    if "eval8" not in skip:
        results["eval8"] = eval8(args.subset, args.workers, not args.no_full)
    if "eval_large" not in skip:
        sizes = [int(x) for x in args.large_sizes.split(",")]
        results["eval_large"] = eval_large(sizes, args.large_positions, args.workers)
    args.out.parent.mkdir(parents=True, exist_ok=True)
    atomic_write_text(args.out, json.dumps(results, indent=2) + "\n")
    print(f"-> {args.out}")


if __name__ == "__main__":
    main()
