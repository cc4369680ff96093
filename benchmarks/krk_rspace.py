"""The KRK representation's own limit: T_R from every won 8x8 position, the r-space optimal
policy, and how it plays (pyrelrl.krk.rspace explains the estimate).

    scripts/run python benchmarks/krk_rspace.py --sample 300     # the cost, on 300 classes
    scripts/run python benchmarks/krk_rspace.py --workers 2      # everything (~10-20 min)

Writes ``benchmarks/results/krk_rspace.json`` and ``krk_rspace.md`` (the sample run writes
``krk_rspace_sample.json``). Uses the shipped policy's r-actions (its learned.pl and
fallback.pl) and no Q-value of it, except where its own choices are compared.
"""

from __future__ import annotations

import argparse
import json
import platform
import sys
import time
from pathlib import Path
from typing import Any

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from pyrelrl.fileio import atomic_write_text  # noqa: E402
from pyrelrl.krk import rspace  # noqa: E402
from pyrelrl.krk.evaluation import evaluate_on  # noqa: E402
from pyrelrl.krk.relational import KIND  # noqa: E402
from pyrelrl.krk.tablebase import Tablebase  # noqa: E402
from pyrelrl.learn import Policy  # noqa: E402
from pyrelrl.learn.model import terminal  # noqa: E402

POLICY = ROOT / "domains" / "krk" / "policies" / "default"
RESULTS = ROOT / "benchmarks" / "results"


def main(argv: list[str] | None = None) -> dict[str, Any]:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--sample", type=int, default=0, help="only this many symmetry classes")
    ap.add_argument("--gamma", type=float, default=1.0)
    ap.add_argument("--eval", default="all", help="'all' (symmetry classes) or a count")
    ap.add_argument("--symmetry-sample", type=int, default=200)
    ap.add_argument("--seed", type=int, default=0)
    args = ap.parse_args(argv)
    tb = Tablebase.load_or_build(8)
    rng = np.random.default_rng(args.seed)
    out: dict[str, Any] = {
        "command": "scripts/run python benchmarks/krk_rspace.py " + " ".join(argv or sys.argv[1:]),
        "policy": str(POLICY.relative_to(ROOT)),
        "machine": f"{platform.node()}, {args.workers} worker processes (shared cores)",
        "gamma": args.gamma,
        "timings": {},
    }
    t = out["timings"]

    t0 = time.monotonic()
    won = tb.won_white_indices()
    probe = rng.choice(won, size=args.symmetry_sample, replace=False).tolist()
    bad = rspace.symmetric(POLICY, tb, probe)
    t["symmetry_check_s"] = round(time.monotonic() - t0, 1)
    out["symmetry"] = {"sampled": len(probe), "asymmetric": bad}
    if bad:
        raise SystemExit(f"r-states are not symmetric in {len(bad)} sampled positions: {bad[:5]}")

    t0 = time.monotonic()
    canon, firsts, sizes = rspace.canonical(tb)
    t["classes_s"] = round(time.monotonic() - t0, 1)
    out["positions"] = int(len(won))
    out["classes"] = int(len(firsts))
    pick = np.arange(len(firsts))
    if args.sample:
        pick = np.sort(rng.choice(len(firsts), size=args.sample, replace=False))
    indices, weights = firsts[pick].tolist(), sizes[pick].tolist()

    t0 = time.monotonic()
    got = rspace.parallel_views(POLICY, 8, indices, args.workers)
    t["views_s"] = round(time.monotonic() - t0, 1)
    t["views_per_position_ms"] = round(1000 * t["views_s"] / len(indices), 2)
    out["instances"] = {
        "offered_r_actions_mean": float(np.mean([len(app) for _, app in got])),
        "moves_per_r_action_mean": float(np.mean([len(m) for _, app in got for m in app.values()])),
    }
    rstate_of = {i: s for i, (s, _) in zip(indices, got, strict=True)}
    if args.sample:  # successors outside the sample: one placeholder r-state
        unknown = terminal("outside_sample")
        rstate_of = _Default(rstate_of, unknown)

    t0 = time.monotonic()
    est = rspace.estimate(tb, indices, weights, got, rstate_of, canon)
    t["estimate_s"] = round(time.monotonic() - t0, 1)
    m = est.model
    out["r_mdp"] = {
        "rstates": len(m.decision_states()),
        "pairs": len(m.counts),
        "successor_entries": sum(len(r) for r in m.counts.values()),
    }
    if args.sample:
        path = RESULTS / "krk_rspace_sample.json"
        atomic_write_text(path, json.dumps(out, indent=1) + "\n")
        print(json.dumps(out, indent=1))
        return out

    t0 = time.monotonic()
    q, solved = rspace.solve(m, gamma=args.gamma)
    t["solve_s"] = round(time.monotonic() - t0, 1)
    out["solve"] = solved
    rows, waste = rspace.aliasing_rows(est, q)
    out["aliasing"] = {"waste_per_position": waste, "rows": rows}
    q_waste = rspace.waste_policy(est)
    rows, waste = rspace.aliasing_rows(est, q_waste)
    out["aliasing_waste_policy"] = {"waste_per_position": waste, "rows": rows}
    out["floor_waste_per_position"] = rspace.floor_waste(est)

    with Policy.load(POLICY) as policy:
        shipped_q = policy.tables[KIND]
        out["shipped_in_r_mdp"] = _compare(est, q, shipped_q)
        out["shipped_waste_per_position"] = rspace.aliasing_rows(est, shipped_q, top=0)[1]
        for name, table in (("play", q), ("play_waste_policy", q_waste)):
            policy.tables = {KIND: table}
            for revisits in (False, True):
                t0 = time.monotonic()
                res = evaluate_on(
                    policy, tb, positions=args.eval, seed=args.seed, avoid_revisits=revisits
                )
                key = name + ("_avoiding_revisits" if revisits else "")
                out[key] = res.figures()
                t[f"{key}_s"] = round(time.monotonic() - t0, 1)
    atomic_write_text(RESULTS / "krk_rspace.json", json.dumps(out, indent=1) + "\n")
    atomic_write_text(RESULTS / "krk_rspace.md", markdown(out))
    print(markdown(out))
    return out


class _Default(dict):  # type: ignore[type-arg]
    def __init__(self, data: dict[int, Any], default: Any) -> None:
        super().__init__(data)
        self.default = default

    def __missing__(self, key: int) -> Any:
        return self.default


def _compare(est: rspace.Estimate, q: Any, shipped: Any) -> dict[str, Any]:
    """How often the shipped policy's greedy r-action is the r-space optimal one (weighted by
    positions), and the r-MDP's value of its choice against the optimum."""
    same = total = 0
    gap = 0.0
    for s, w, wastes in est.wastes:
        ids = sorted(wastes)
        best = max(q[s, a] for a in ids)
        opt = min(a for a in ids if q[s, a] == best)
        top = max(shipped[s, a] for a in ids)
        mine = min(a for a in ids if shipped[s, a] == top)
        total += w
        same += w * (mine == opt)
        gap += w * (best - q[s, mine])
    return {"same_choice_share": same / total, "q_gap_per_position": gap / total}


def markdown(out: dict[str, Any]) -> str:
    play, safe = out["play"], out["play_avoiding_revisits"]
    wplay, wsafe = out["play_waste_policy"], out["play_waste_policy_avoiding_revisits"]
    lines = [
        "# KRK: the r-space optimal policy over the shipped r-states and r-actions",
        "",
        f"`{out['command']}`. T_R and R_R estimated from all {out['positions']:,} won 8x8 "
        f"positions ({out['classes']:,} symmetry classes, weighted by size: the r-states and "
        f"offered r-actions were the same under all 8 symmetries in "
        f"{out['symmetry']['sampled']} sampled positions), uniformly over each r-state's "
        "positions, each r-action's moves and black's optimal replies; rewards -1 per white "
        f"move, +100 mate, -100 stalemate or lost rook; value iteration with gamma "
        f"{out['gamma']}. The r-MDP: {out['r_mdp']['rstates']:,} r-states, "
        f"{out['r_mdp']['pairs']:,} (r-state, r-action) pairs.",
        "",
        "| policy | mate rate | moves / optimal | longest | draws | timeouts |",
        "|---|---|---|---|---|---|",
        _row("r-space optimal, plain (history-free)", play),
        _row("r-space optimal, avoiding revisits (as krk eval)", safe),
        _row("least one-step waste per r-state (tablebase), plain", wplay),
        _row("least one-step waste per r-state (tablebase), avoiding revisits", wsafe),
        "| shipped policy (oracle-seeded Q(lambda), avoiding revisits; policy.json) "
        "| 1.000 | 1.223 | 31 | 0 | 0 |",
        "",
        "Moves one decision wastes against optimal defence beyond the best offered "
        "r-action of its position (tablebase), mean over all won positions: r-space "
        f"optimal {out['aliasing']['waste_per_position']:.3f}, least one-step waste "
        f"{out['aliasing_waste_policy']['waste_per_position']:.3f}, shipped policy "
        f"{out['shipped_waste_per_position']:.3f}; the best offered r-action of each "
        f"position itself wastes {out['floor_waste_per_position']:.3f} (its moves are "
        "drawn at random). The shipped policy picks the r-space optimal r-action in "
        f"{100 * out['shipped_in_r_mdp']['same_choice_share']:.1f}% of the positions.",
        "",
        "Where one r-action per r-state loses most (aliasing: its instances want other "
        "r-actions), for the least-one-step-waste policy:",
        "",
        "| r-state | share of positions | r-action | moves wasted per position | "
        "where another is better | share of all waste |",
        "|---|---|---|---|---|---|",
    ]
    for r in out["aliasing_waste_policy"]["rows"][:20]:
        lines.append(
            f"| {r['rstate']} | {100 * r['share']:.2f}% | {r['r_action']} | "
            f"{r['waste_per_position']:.2f} | {100 * r['share_where_another_is_better']:.0f}% | "
            f"{100 * r['waste_share']:.1f}% |"
        )
    t = out["timings"]
    lines += ["", "Timings (s, shared cores): " + ", ".join(f"{k} {v}" for k, v in t.items())]
    return "\n".join(lines) + "\n"


def _row(name: str, f: dict[str, Any]) -> str:
    ratio = f.get("mean_moves_ratio")
    return (
        f"| {name} | {f['mate_rate']:.3f} | {ratio:.3f} | {f.get('max_moves')} | "
        f"{f.get('draws')} | {f.get('timeouts')} |"
        if ratio is not None
        else f"| {name} | {f['mate_rate']:.3f} | - | - | {f.get('draws')} | {f.get('timeouts')} |"
    )


if __name__ == "__main__":
    main()
