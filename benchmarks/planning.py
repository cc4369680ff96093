"""Model-based learning in r-space against rQ: greedy-success curves per episode, and how many
episodes each method needs to reach rQ's final greedy success.

    scripts/run python benchmarks/planning.py --domain gridworld --seeds 0 1 2
    scripts/run python benchmarks/planning.py --report        # planning.md and the plots

Every method of a domain trains from the same configuration (below: the domain's own, with
the seed-dependent keys set per seed), so the cloned r-actions and the seeded Q are the same;
only ``[learning] algorithm`` changes:

* ``rq``: the configuration's own learner (rQ-learning or Watkins Q(lambda));
* ``dyna``, ``prioritized_sweeping``: rQ-learning planning on the model between episodes;
* ``value_iteration``: the model of the traces alone solved, zero RL episodes.

Each run's greedy evaluations (``evaluations.jsonl``, every ``eval_every`` episodes on
``eval_episodes`` episodes of the evaluation seed ``seed + 1``) go to
``benchmarks/results/planning_<domain>.json``; a run already there under the same
configuration digest is not repeated. The target of a domain is rQ's final success, the mean
over its seeds; a method's episodes to it are those of its first evaluation at or above it.
"""

from __future__ import annotations

import argparse
import json
import platform
import sys
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from pyrelrl import registry  # noqa: E402
from pyrelrl.fileio import atomic_write_text  # noqa: E402
from pyrelrl.learn.config import load_config, parse_override  # noqa: E402
from pyrelrl.learn.pipeline import run  # noqa: E402

RESULTS = ROOT / "benchmarks" / "results"
METHODS = {
    "rq": [],
    "dyna": ["learning.algorithm=dyna"],
    "prioritized_sweeping": ["learning.algorithm=prioritized_sweeping"],
    "value_iteration": ["learning.algorithm=value_iteration", "training.episodes=0"],
}


@dataclass(frozen=True)
class Setting:
    """One experiment: a domain's configuration and the figure that counts as success."""

    domain: str
    config: str
    metric: str
    overrides: tuple[str, ...] = ()
    seed_keys: tuple[str, ...] = ("seed",)
    """Keys set to ``base + seed`` per seed (base: the value in ``seed_base``)."""
    seed_base: dict[str, int] = field(default_factory=dict)
    register: str = ""
    """``module:ATTR`` of a domain outside the registry (the grid world)."""
    per_method: dict[str, tuple[str, ...]] = field(default_factory=dict)
    """Overrides of one method only (a smaller episode budget where rQ's is costly)."""


GRID, BLOCKS = "examples/gridworld/train.toml", "domains/blocks/train.toml"
PER_SEED = ("seed", "demonstrations.seed")
EVERY_10 = ("training.eval_every=10", "training.eval_episodes=50")
NO_SEEDING = ("seeding.alpha=0.0",)  # the returns replayed with step 0: Q stays at q_init
SETTINGS = {
    "gridworld": Setting(
        "gridworld",
        GRID,
        "success",
        EVERY_10,
        PER_SEED,
        {"demonstrations.seed": 100},
        "examples.gridworld.gridworld:SPEC",
    ),
    "gridworld_noseed": Setting(
        "gridworld",
        GRID,
        "success",
        EVERY_10 + NO_SEEDING,
        PER_SEED,
        {"demonstrations.seed": 100},
        "examples.gridworld.gridworld:SPEC",
    ),
    "blocks": Setting(
        "blocks", BLOCKS, "success", EVERY_10, PER_SEED, {"demonstrations.seed": 100}
    ),
    "blocks_noseed": Setting(
        "blocks", BLOCKS, "success", EVERY_10 + NO_SEEDING, PER_SEED, {"demonstrations.seed": 100}
    ),
    "krk": Setting("krk", "benchmarks/planning/krk.toml", "mate_rate"),
    "robot": Setting(
        "robot",
        "domains/robot/train.toml",
        "success_rate",
        ("training.episodes=40", "training.eval_every=10", "training.eval_episodes=6"),
    ),
    "flight": Setting(
        "flight",
        "domains/flight/train.toml",
        "pct_within_100ft",
        ("training.episodes=60", "training.eval_every=20", "training.eval_episodes=3"),
    ),
    # The chapter's features, where rQ needs its 1,500 flights: the best learner of
    # domains/flight/README.md (intervening teacher, exploration on eight_goals) with Q
    # started from the experts' vote, so that the first evaluation is cloning alone. The
    # model-based learners get a fifth of rQ's budget: 5x fewer flights is the goal.
    "flight_chapter": Setting(
        "flight",
        "domains/flight/experiments/exp1_rspace_continue.toml",
        "pct_within_100ft",
        (
            'environment.exploration_mission="eight_goals"',
            "demonstrations.teacher_intervenes=true",
            'seeding.strategy="prior"',
            "seeding.weight=3",
            "training.eval_every=250",
            "training.eval_episodes=10",
        ),
        per_method={
            "dyna": ("training.episodes=300", "training.eval_every=100"),
            "prioritized_sweeping": ("training.episodes=300", "training.eval_every=100"),
        },
    ),
}
"""Experiments by name (``_noseed``: the same without Q seeding, so that rQ's Q starts flat
and only the model carries what the traces' returns say)."""


def overrides(setting: Setting, method: str, seed: int) -> list[str]:
    per_seed = [f"{k}={setting.seed_base.get(k, 0) + seed}" for k in setting.seed_keys]
    return [*setting.overrides, *per_seed, *METHODS[method], *setting.per_method.get(method, ())]


def results_path(domain: str) -> Path:
    return RESULTS / f"planning_{domain}.json"


def load_results(domain: str) -> dict[str, Any]:
    path = results_path(domain)
    return json.loads(path.read_text()) if path.is_file() else {"domain": domain, "runs": {}}


def one_run(name: str, method: str, seed: int, work: Path) -> dict[str, Any]:
    setting = SETTINGS[name]
    spec = registry.get(setting.domain)
    sets = overrides(setting, method, seed)
    config = load_config(
        ROOT / setting.config,
        lambda n: registry.get(n).schema(),
        [parse_override(o) for o in sets],
    )
    out = work / name / method / f"seed{seed}"
    t0 = time.monotonic()
    summary = run(spec, config, out, progress=False)
    seconds = time.monotonic() - t0
    assert summary.policy is not None
    summary.policy.close()
    curve = [
        {"after_episodes": e["after_episodes"], "success": e.get(setting.metric)}
        | {k: v for k, v in e.items() if isinstance(v, int | float) and k != "after_episodes"}
        for e in summary.evaluations
    ]
    return {
        "method": method,
        "seed": seed,
        "overrides": sets,
        "config_sha256": config.digest(),
        "oracle_in_learner": bool(summary.prepare.get("seeding", {}).get("oracle", False)),
        "seconds": round(seconds, 1),
        "prepare_seconds": summary.prepare.get("seconds"),
        "training": summary.training,
        "planning": summary.prepare.get("planning", {}).get("backups"),
        "curve": curve,
    }


def experiment(name: str, seeds: list[int], methods: list[str], work: Path) -> None:
    setting = SETTINGS[name]
    if setting.register and setting.domain not in registry.names():
        module, _, attr = setting.register.partition(":")
        registry.register(getattr(__import__(module, fromlist=[attr]), attr))
    data = load_results(name)
    data.update(
        {
            "domain": setting.domain,
            "config": setting.config,
            "metric": setting.metric,
            "overrides": list(setting.overrides),
            "command": f"scripts/run python benchmarks/planning.py --domain {name}",
            "machine": f"{platform.node()} ({platform.processor() or platform.machine()})",
        }
    )
    for method in methods:
        for seed in seeds:
            key = f"{method}/{seed}"
            sets = overrides(setting, method, seed)
            config = load_config(
                ROOT / setting.config,
                lambda n: registry.get(n).schema(),
                [parse_override(o) for o in sets],
            )
            old = data["runs"].get(key)
            if old is not None and old["config_sha256"] == config.digest():
                continue
            print(f"{name} {key} ...", file=sys.stderr, flush=True)
            result = one_run(name, method, seed, work)
            print(f"  {result['curve'][-1]}", file=sys.stderr)
            # Re-read before writing: another process may be running other methods of the
            # same experiment (one per core) and have saved its runs meanwhile.
            saved = load_results(name)
            saved.update({k: v for k, v in data.items() if k != "runs"})
            saved["runs"][key] = data["runs"][key] = result
            atomic_write_text(results_path(name), json.dumps(saved, indent=1) + "\n")


# -- the report ----------------------------------------------------------------------------


def first_at(curve: list[dict[str, Any]], target: float) -> int | None:
    for point in curve:
        if point["success"] is not None and point["success"] >= target - 1e-9:
            return int(point["after_episodes"])
    return None


def summarise(data: dict[str, Any]) -> dict[str, Any]:
    """Per method: final success (mean, worst), episodes to rQ's final success."""
    runs = data["runs"]
    rq = [r for r in runs.values() if r["method"] == "rq"]
    if not rq:
        return {}
    target = sum(r["curve"][-1]["success"] for r in rq) / len(rq)
    budget = max(r["curve"][-1]["after_episodes"] for r in rq)
    out: dict[str, Any] = {"target": round(target, 4), "budget": budget, "methods": {}}
    for method in METHODS:
        mine = sorted((r for r in runs.values() if r["method"] == method), key=lambda r: r["seed"])
        if not mine:
            continue
        reach = [first_at(r["curve"], target) for r in mine]
        finals = [r["curve"][-1]["success"] for r in mine]
        bounded = [budget if x is None else x for x in reach]
        out["methods"][method] = {
            "seeds": [r["seed"] for r in mine],
            "episodes_to_target": reach,
            "episodes_mean": sum(bounded) / len(bounded),
            "episodes_worst": None if None in reach else max(bounded),
            "reached": sum(x is not None for x in reach),
            "final_mean": sum(finals) / len(finals),
            "final_worst": min(finals),
            "start_mean": sum(r["curve"][0]["success"] for r in mine) / len(mine),
            "episodes_trained": max(r["curve"][-1]["after_episodes"] for r in mine),
        }
    base = out["methods"]["rq"]["episodes_mean"]
    for row in out["methods"].values():
        mean = row["episodes_mean"]
        row["speedup"] = (
            None
            if row["reached"] < len(row["seeds"])
            else ("inf" if mean == 0 and base > 0 else (base / mean if mean > 0 else 1.0))
        )
    return out


def report() -> None:
    lines = [
        "# Model-based learning in r-space against rQ (`benchmarks/planning.py`)",
        "",
        "Episodes until the greedy policy first reaches the target: rQ's final success, the "
        "mean over its seeds. `value_iteration` solves the model of the traces alone (0 "
        "episodes). Mean (worst) over seeds; `-` where a seed never reached it within "
        "its episodes (the mean then counts rQ's budget).",
        "",
        "| experiment | metric | target | method | seeds | episodes trained | "
        "episodes to target, mean (worst) | reached | start | final, mean (worst) | "
        "speedup vs rQ |",
        "|---|---|---|---|---|---|---|---|---|---|---|",
    ]
    summaries = {}
    for domain in SETTINGS:
        data = load_results(domain)
        if not data["runs"]:
            continue
        s = summarise(data)
        summaries[domain] = s
        data["summary"] = s
        atomic_write_text(results_path(domain), json.dumps(data, indent=1) + "\n")
        for method, row in s.get("methods", {}).items():
            worst = "-" if row["episodes_worst"] is None else row["episodes_worst"]
            sp = row["speedup"]
            sp = "-" if sp is None else (sp if isinstance(sp, str) else f"{sp:.1f}x")
            lines.append(
                f"| {domain} | {data['metric']} | {s['target']:.3f} | {method} | "
                f"{len(row['seeds'])} | {row['episodes_trained']} | "
                f"{row['episodes_mean']:.0f} ({worst}) | "
                f"{row['reached']}/{len(row['seeds'])} | {row['start_mean']:.3f} | "
                f"{row['final_mean']:.3f} ({row['final_worst']:.3f}) | {sp} |"
            )
        plot(domain, data)
    atomic_write_text(RESULTS / "planning.md", "\n".join(lines) + "\n")
    print("\n".join(lines))


def plot(domain: str, data: dict[str, Any]) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(6.4, 4.0))
    colours = {"rq": "C0", "dyna": "C1", "prioritized_sweeping": "C2", "value_iteration": "C3"}
    for run_ in data["runs"].values():
        xs = [p["after_episodes"] for p in run_["curve"]]
        ys = [p["success"] for p in run_["curve"]]
        style = "o" if len(xs) == 1 else "-"
        ax.plot(xs, ys, style, color=colours[run_["method"]], alpha=0.6, lw=1)
    for method, colour in colours.items():
        ax.plot([], [], color=colour, label=method)
    target = data.get("summary", {}).get("target")
    if target is not None:
        ax.axhline(target, color="grey", ls=":", lw=1, label="target (rQ final)")
    ax.set_xlabel("training episodes")
    ax.set_ylabel(f"greedy {data['metric']}")
    ax.set_title(f"{domain}: one line per seed")
    ax.legend(fontsize=8, loc="lower right")
    fig.tight_layout()
    fig.savefig(RESULTS / f"planning_{domain}.png", dpi=110)
    plt.close(fig)


def main(argv: list[str] | None = None) -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--domain", choices=sorted(SETTINGS))
    ap.add_argument("--seeds", type=int, nargs="+", default=[0, 1, 2])
    ap.add_argument("--methods", nargs="+", default=list(METHODS), choices=list(METHODS))
    ap.add_argument("--work", type=Path, default=ROOT / "runs" / "planning")
    ap.add_argument("--report", action="store_true", help="summarise every domain's results")
    args = ap.parse_args(argv)
    if args.domain:
        experiment(args.domain, args.seeds, args.methods, args.work)
    if args.report or not args.domain:
        report()


if __name__ == "__main__":
    main()
