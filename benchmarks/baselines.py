"""Deep-RL baselines beside rQ + BC, on the same tasks, with the same evaluations.

    scripts/run python -m pip install -e '.[baselines]'
    scripts/run python benchmarks/baselines.py run blocks --method ppo_raw --seeds 0 1 2
    scripts/run python benchmarks/baselines.py run blocks --method ours --seeds 0 1 2
    scripts/run python benchmarks/baselines.py run krk --method ours_few_demos --seeds 0 1 2
    scripts/run python benchmarks/baselines.py report          # baselines.md + one PNG per domain

Methods: ``ppo_raw`` (PPO, or MaskablePPO where actions are masked, on the raw twin:
primitive observations and actions), ``ppo_relational`` (MaskablePPO on the relational view:
the r-state and the shipped policy's r-action ids) and ``ours`` (the pipeline's
``domains/<domain>/train.toml``, KRK's ``train_oracle.toml``: cloning, seeding, rQ /
Q(lambda), with ``training.episodes`` set to each point of the curve; ``ours_no_oracle``
with seeding from the traces' returns instead of an oracle; ``ours_few_demos`` with no RL
episode, no oracle and only the task's
``demo_points`` expert episodes: how few demonstrations cloning needs). Every method is
scored by greedy play on the same evaluation episodes (the same starts and seeds as
``pyrelrl eval`` and each domain's transfer figures).
Learners use sb3's defaults except ``n_steps`` (see :data:`TASKS`); torch on one CPU thread.

Results accumulate per (domain, method, seed) in
``benchmarks/results/baselines_<domain>_<method>.json``; ``report`` writes ``baselines.md``,
``baselines_summary.json`` and ``baselines_<domain>.png`` (greedy success against
training episodes, mean over seeds with the min-max band).
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from pyrelrl.fileio import atomic_write_text  # noqa: E402

RESULTS = ROOT / "benchmarks" / "results"
Episodes = list[tuple[int, dict[str, Any] | None]]


@dataclass(frozen=True)
class EvalSet:
    """One evaluation: an env id with keywords, its episodes and what counts as success."""

    label: str
    env_id: str
    kwargs: dict[str, Any]
    episodes: Callable[[Any], Episodes]
    score: str = "success"  # the final info field averaged over the episodes


@dataclass(frozen=True)
class Task:
    """A domain's comparison: the training envs, the evaluation sets, the step budget."""

    domain: str
    raw: tuple[str, dict[str, Any]]
    relational: tuple[str, dict[str, Any]]
    raw_evals: tuple[EvalSet, ...]
    relational_evals: tuple[EvalSet, ...]
    steps: int
    first_eval: int
    n_steps: int = 2048
    continuous_raw: bool = False
    ours_points: tuple[int, ...] = (0,)
    no_oracle: dict[str, Any] | None = None
    """The ``[seeding]`` table of ``ours_no_oracle``, for a domain whose shipped seeding is
    an oracle (KRK's tablebase ``quality``)."""
    demo_points: tuple[int, ...] = ()
    """``ours_few_demos``: the numbers of expert episodes (``demo_key``) of its curve, no RL
    episodes and no oracle: how few demonstrations cloning needs."""
    demo_key: str = ""
    config: str = ""
    """The domain folder's configuration ``ours`` trains from ("": its ``train.toml``)."""


# -- evaluation episodes, as each domain's own evaluation draws them --------------------------
def blocks_episodes(_env: Any, n: int = 100) -> Episodes:
    from pyrelrl.learn import episode_seed

    return [(episode_seed(1, j), None) for j in range(n)]  # [transfer] seed = 1


def krk_episodes(env: Any, n: int = 100) -> Episodes:
    from pyrelrl.krk.evaluation import eval_positions
    from pyrelrl.learn import episode_seed

    tb = env.unwrapped.env.tb
    return [(episode_seed(1, j), {"start": p}) for j, (p, _) in enumerate(eval_positions(tb, n, 1))]


def robot_episodes(env: Any) -> Episodes:
    return [(i, {"start": i}) for i in env.unwrapped.env.task_ids]  # noise seed = task index


def flight_episodes(_env: Any, n: int = 3) -> Episodes:
    from pyrelrl.flight.evaluation import trial_seed

    return [(trial_seed(1, i), None) for i in range(n)]


def _sets(
    env_id: str,
    key: str,
    values: list[Any],
    episodes: Callable[[Any], Episodes],
    fixed: dict[str, Any] | None = None,
    score: str = "success",
    label: Callable[[Any], str] = str,
) -> tuple[EvalSet, ...]:
    return tuple(
        EvalSet(label(v), env_id, {**(fixed or {}), key: v}, episodes, score) for v in values
    )


def _blocks(v: Any) -> str:
    return f"{v} blocks"


BLOCKS = [5, 6, 4]
"""Trained on 4 blocks; scored on 5 and 6 (the transfer) and on 4 (what was trained)."""


TASKS: dict[str, Task] = {
    "blocks": Task(
        "blocks",
        ("pyrelrl/BlocksRaw-v0", {"blocks": 4, "slots": 6}),
        ("pyrelrl/Blocks-v0", {"blocks": 4}),
        _sets(
            "pyrelrl/BlocksRaw-v0", "blocks", BLOCKS, blocks_episodes, {"slots": 6}, label=_blocks
        ),
        _sets("pyrelrl/Blocks-v0", "blocks", BLOCKS, blocks_episodes, label=_blocks),
        steps=100_000,
        first_eval=1_000,
        n_steps=1024,
        ours_points=(0, 100, 300),
    ),
    "krk": Task(
        "krk",
        ("pyrelrl/KRKRaw-v0", {"size": 8}),
        ("pyrelrl/KRK-v0", {"size": 8}),
        _sets("pyrelrl/KRKRaw-v0", "size", [8], krk_episodes, score="mate", label=lambda v: "8x8"),
        _sets("pyrelrl/KRK-v0", "size", [8], krk_episodes, score="mate", label=lambda v: "8x8"),
        steps=100_000,
        first_eval=2_000,
        n_steps=2048,
        ours_points=(0, 3000),
        no_oracle={"strategy": "returns", "alpha": 0.1, "gamma": 0.95, "sweeps": 3},
        demo_points=(5, 10, 20, 50, 100, 200),
        demo_key="demonstrations.games",
        # What the KRK rows were measured with: train.toml until the no-oracle pipeline with
        # rollouts replaced it (domains/krk/README.md).
        config="train_oracle.toml",
    ),
    "robot": Task(
        "robot",
        ("pyrelrl/RobotRaw-v0", {"map": "map1"}),
        ("pyrelrl/RobotNavigate-v0", {"map": "map1"}),
        _sets("pyrelrl/RobotRaw-v0", "map", ["map1", "map2", "map3"], robot_episodes),
        _sets("pyrelrl/RobotNavigate-v0", "map", ["map1", "map2", "map3"], robot_episodes),
        steps=50_000,
        first_eval=5_000,
        continuous_raw=True,
        ours_points=(0, 100),
    ),
    "flight": Task(
        "flight",
        ("pyrelrl/FlightRaw-v0", {}),
        ("pyrelrl/Flight-v0", {}),
        (EvalSet("w100", "pyrelrl/FlightRaw-v0", {}, flight_episodes, "w100"),),
        (EvalSet("w100", "pyrelrl/Flight-v0", {}, flight_episodes, "w100"),),
        steps=50_000,
        first_eval=5_000,
        continuous_raw=True,
        ours_points=(0,),
    ),
}


# -- the deep-RL learners ---------------------------------------------------------------------
def make_env(env_id: str, kwargs: dict[str, Any]) -> Any:
    import gymnasium

    import pyrelrl.envs  # noqa: F401  (registers the ids)

    return gymnasium.make(env_id, **kwargs)


def greedy_score(model: Any, env: Any, eval_set: EvalSet, normalize: Any) -> float:
    """Mean final ``info[score]`` of the model's deterministic play over the set's episodes."""
    from pyrelrl.envs.gym import NoActionAtStart

    masked = hasattr(env.unwrapped, "action_masks")
    scores = []
    for seed, options in eval_set.episodes(env):
        try:
            obs, info = env.reset(seed=seed, options=options)
        except NoActionAtStart:  # a failure, as an unseen r-state is for ours
            scores.append(0.0)
            continue
        done = False
        while not done:
            x = normalize(obs) if normalize is not None else obs
            if masked:
                action, _ = model.predict(
                    x, deterministic=True, action_masks=env.unwrapped.action_masks()
                )
            else:
                action, _ = model.predict(x, deterministic=True)
            obs, _, terminated, truncated, info = env.step(action)
            done = terminated or truncated
        scores.append(float(info.get(eval_set.score, 0.0)))
    return float(np.mean(scores))


def eval_points(first: int, steps: int) -> list[int]:
    """Steps at which a curve is evaluated: ``first`` times 1, 2, 5, 10, 20, ... up to
    ``steps``, and ``steps`` (fine early, where the learners differ most)."""
    points, k = [], 0
    while (p := first * (10 ** (k // 3)) * (1, 2, 5)[k % 3]) < steps:
        points.append(p)
        k += 1
    return [*points, steps]


def train_ppo(task: Task, method: str, seed: int, steps: int) -> dict[str, Any]:
    """One seed of PPO / MaskablePPO: the curve of greedy scores at :func:`eval_points`."""
    import torch
    from sb3_contrib import MaskablePPO
    from stable_baselines3 import PPO
    from stable_baselines3.common.callbacks import BaseCallback
    from stable_baselines3.common.vec_env import DummyVecEnv, VecNormalize

    torch.set_num_threads(1)
    raw = method == "ppo_raw"
    env_id, kwargs = task.raw if raw else task.relational
    evals = task.raw_evals if raw else task.relational_evals
    continuous = raw and task.continuous_raw
    venv: Any = DummyVecEnv([lambda: make_env(env_id, kwargs)])
    if continuous:  # what a user of sb3 does with unscaled sensor readings
        venv = VecNormalize(venv, norm_obs=True, norm_reward=True)
    algo = PPO if continuous else MaskablePPO
    model = algo("MlpPolicy", venv, n_steps=task.n_steps, seed=seed, device="cpu", verbose=0)
    eval_envs = [make_env(e.env_id, e.kwargs) for e in evals]
    curve: list[dict[str, Any]] = []

    def evaluate(episodes: int) -> None:
        norm = venv.normalize_obs if continuous else None
        scores = {
            e.label: greedy_score(model, env, e, norm)
            for e, env in zip(evals, eval_envs, strict=True)
        }
        point = {"steps": int(model.num_timesteps), "episodes": episodes, "success": scores}
        curve.append({**point, "seconds": round(time.perf_counter() - start, 1)})
        print(f"  {task.domain} {method} seed {seed}: {curve[-1]}", flush=True)

    class Curve(BaseCallback):  # type: ignore[misc]
        episodes = 0
        points = eval_points(task.first_eval, steps)

        def _on_step(self) -> bool:
            self.episodes += int(np.sum(self.locals["dones"]))
            if self.points and self.num_timesteps >= self.points[0]:
                self.points.pop(0)
                evaluate(self.episodes)
            return True

    start = time.perf_counter()
    evaluate(0)
    cb = Curve()
    model.learn(steps, callback=cb)
    if curve[-1]["steps"] != model.num_timesteps:
        evaluate(cb.episodes)
    for env in eval_envs:
        env.close()
    venv.close()
    return {
        "algorithm": algo.__name__,
        "train_env": {"id": env_id, **kwargs},
        "steps": int(model.num_timesteps),
        "episodes": cb.episodes,
        "seconds": round(time.perf_counter() - start, 1),
        "curve": curve,
    }


# -- ours: the pipeline, scored by each domain's own evaluation --------------------------------
def ours_scores(domain: str, policy: Any, config: Any) -> dict[str, float]:
    """The domain's own greedy figures on the evaluation sets' episodes."""
    from pyrelrl import registry
    from pyrelrl.envs.configs import domain_config

    spec: Any = registry.get(domain)
    if domain == "blocks":
        from pyrelrl.blocks.spec import env_for, greedy_figures

        return {
            f"{n} blocks": greedy_figures(env_for(config, n), policy, episodes=100, seed=1)[
                "success"
            ]
            for n in BLOCKS
        }
    if domain == "krk":
        return {
            "8x8": spec.evaluate(policy, config, episodes=100, seed=1, progress=False)["mate_rate"]
        }
    if domain == "robot":
        out = {}
        for m in ("map1", "map2", "map3"):
            cfg = domain_config("robot", {"evaluation.map": m, "seed": config.seed})
            # No teacher: an unseen r-state ends the run, as it ends the PPO view's episode.
            out[m] = spec.evaluation(policy, cfg, seed=0, teacher="none")["success_rate"]
        return out
    figures = spec.evaluate(policy, config, episodes=3, seed=1, progress=False)
    return {"w100": figures["pct_within_100ft"] / 100.0}


def ours_config(task: Task, overrides: dict[str, Any], oracle: bool) -> Any:
    """The shipped configuration with ``overrides``; without ``oracle`` its ``[seeding]``
    table replaced by the task's ``no_oracle`` one."""
    from pyrelrl import registry
    from pyrelrl.config import read_toml
    from pyrelrl.envs.configs import domain_config
    from pyrelrl.learn.config import apply_overrides, config_from_table

    spec = registry.get(task.domain)
    path = spec.default_config()
    assert path is not None
    if task.config:
        path = path.with_name(task.config)
    if oracle:
        return domain_config(task.domain, overrides, config=path)
    assert task.no_oracle is not None
    data = read_toml(path, "training config")
    data["seeding"] = dict(task.no_oracle)
    apply_overrides(data, [(tuple(k.split(".")), v) for k, v in overrides.items()])
    return config_from_table(data, spec.schema(), path)


def train_ours(
    task: Task, seed: int, out: Path, oracle: bool = True, few_demos: bool = False
) -> dict[str, Any]:
    """The pipeline once per curve point, seed ``seed``: ``training.episodes`` = the point,
    or with ``few_demos`` no RL and the point's number of expert episodes (no oracle)."""
    from pyrelrl import registry
    from pyrelrl.learn import run

    spec = registry.get(task.domain)
    curve = []
    start = time.perf_counter()
    prepare: dict[str, Any] = {}
    if few_demos:
        points = [(0, {task.demo_key: n}, f"_d{n}") for n in task.demo_points]
    else:
        points = [(e, {}, "") for e in task.ours_points]
    variant = "_few_demos" if few_demos else "" if oracle else "_no_oracle"
    for episodes, more, tag in points:
        overrides = {"seed": seed, "training.episodes": episodes, "training.eval_every": 0}
        config = ours_config(task, overrides | more, oracle)
        folder = out / f"{task.domain}{variant}_s{seed}_e{episodes}{tag}"
        summary = run(spec, config, folder, progress=False)
        assert summary.policy is not None
        try:
            scores = ours_scores(task.domain, summary.policy, config)
        finally:
            summary.policy.close()
        prepare = summary.prepare
        demos = prepare.get("demonstrations", {}).get("episodes", 0)
        explored = prepare.get("exploration", {}).get("episodes", 0)
        curve.append(
            {
                "episodes": episodes,
                "demonstration_episodes": demos,
                "exploration_episodes": explored,
                "teacher_inductions": summary.training.get("induced_by_teacher", 0),
                "success": scores,
            }
        )
        print(f"  {task.domain} ours{variant} seed {seed}: {curve[-1]}", flush=True)
    seeding = prepare.get("seeding", {})
    changed = "" if oracle else f", [seeding] = {task.no_oracle}"
    if few_demos:
        changed += f", training.episodes = 0, {task.demo_key} in {list(task.demo_points)}"
    return {
        "algorithm": f"pipeline (domains/{task.domain}/{task.config or 'train.toml'}{changed})",
        "oracle_in_learner": bool(seeding.get("oracle")),
        "seconds": round(time.perf_counter() - start, 1),
        "curve": curve,
    }


# -- results ------------------------------------------------------------------------------------
def result_path(domain: str, method: str) -> Path:
    """One file per (domain, method), so that methods can run in parallel processes."""
    return RESULTS / f"baselines_{domain}_{method}.json"


def load_results(domain: str) -> dict[str, Any]:
    """Every method's results of ``domain``: ``{"domain", "methods": {method: ...}}``."""
    methods = {}
    for m in METHODS:
        path = result_path(domain, m)
        if path.is_file():
            methods[m] = json.loads(path.read_text(encoding="utf-8"))
    return {"domain": domain, "methods": methods}


def store(domain: str, method: str, seed: int, row: dict[str, Any], budget: dict[str, Any]) -> None:
    path = result_path(domain, method)
    entry = json.loads(path.read_text(encoding="utf-8")) if path.is_file() else {"seeds": {}}
    entry["budget"] = budget
    entry["seeds"][str(seed)] = row
    atomic_write_text(path, json.dumps(entry, indent=1) + "\n")


def run_command(args: argparse.Namespace) -> None:
    task = TASKS[args.domain]
    steps = args.steps or task.steps
    for seed in args.seeds:
        if args.method.startswith("ours"):
            if args.method != "ours" and task.no_oracle is None:
                raise SystemExit(f"{task.domain}'s shipped configuration uses no oracle")
            few = args.method == "ours_few_demos"
            if few and not task.demo_points:
                raise SystemExit(f"{task.domain} has no demonstration points")
            row = train_ours(
                task, seed, Path(args.work), oracle=args.method == "ours", few_demos=few
            )
            if few:
                budget = {"expert_episodes": list(task.demo_points), "truncated": False}
            else:
                budget = {"points": list(task.ours_points), "truncated": False}
        else:
            row = train_ppo(task, args.method, seed, steps)
            budget = {
                "steps": steps,
                "planned_steps": task.steps,
                "eval_points": eval_points(task.first_eval, steps),
                "n_steps": task.n_steps,
                "truncated": steps < task.steps,
            }
        store(task.domain, args.method, seed, row, budget)


# -- the report ---------------------------------------------------------------------------------
MEASURED = {
    "blocks": "100 episodes per set from the starts of the `[transfer]` figures "
    "(`reset(seed=episode_seed(1, j))`); every learner trains on 4 blocks. The raw twin is "
    "padded to 6 slots so that one network can be scored on 5 and 6 blocks.",
    "krk": "mate rate on 100 won 8x8 positions (`eval_positions(tb, 100, seed=1)`, drawn as KRK's "
    "own evaluation draws them), optimal defence, 50 moves. Every variant of ours, and the "
    "relational view's actions, include the hand-written fallback r-action 900001 "
    "(`domains/krk/fallback.pl`), which alone mates 79% of these positions (84.2% of 1,000; "
    "`pyrelrl train krk --set demonstrations.games=0 --set training.episodes=0`, then "
    "`pyrelrl krk eval --positions 100 --seed 1`): with 5 expert games most r-states are "
    "still the fallback's.",
    "robot": "each navigate task of the map once, sensor-noise seed = task index (one lap "
    "of the robot's own evaluation, seed 0); success = the goal within 1500 decisions. "
    "Ours is evaluated without a teacher (`--teacher none`): an r-state where no r-action "
    "applies ends the run as a failure, as it ends the PPO view's episode. The relational "
    "view acts with the shipped navigate policy's r-actions, cloned from 15 traces and "
    "taught during its 100 training episodes, which its episode count does not include. "
    "The PPO budgets were cut to 20,000 steps (robot episodes last up to 1,500 steps).",
    "flight": "share of goals crossed within 100 ft, 3 flights of the 8-goal mission at "
    "turbulence 10 (the trial seeds of the flight's own evaluation, seed 1). Ours is "
    "`domains/flight/train.toml` (the compact rules: a documented deviation from the chapter's "
    "features) with 0 RL episodes: 5 pilots' traces and exploration. The relational view "
    "acts with the shipped compact policy's r-actions, which its episode count does not "
    "include.",
}
"""What each domain's success is, for the report."""

METHODS = ("ours", "ours_no_oracle", "ours_few_demos", "ppo_relational", "ppo_raw")
LABELS = {
    "ours": "rQ + BC (pipeline)",
    "ours_no_oracle": "rQ + BC, seeding from returns (no oracle)",
    "ours_few_demos": "BC from few expert games, no RL, no oracle",
    "ppo_relational": "MaskablePPO, relational view",
    "ppo_raw": "PPO / MaskablePPO, raw twin",
}


def total_episodes(point: dict[str, Any]) -> int:
    """Every episode a point cost: RL, plus the experts' and exploration's for ours."""
    return int(
        point["episodes"]
        + point.get("demonstration_episodes", 0)
        + point.get("exploration_episodes", 0)
    )


def first_reaching(curve: list[dict[str, Any]], label: str, level: float) -> int | None:
    for point in curve:
        if point["success"][label] >= level - 1e-9:
            return total_episodes(point)
    return None


def reaching(seeds: list[dict[str, Any]], label: str, level: float) -> dict[str, Any]:
    """Episodes each seed's curve took to reach ``level``: mean and worst (None unless every
    seed reached it), and how many did."""
    reach = [first_reaching(s["curve"], label, level) for s in seeds]
    done = [r for r in reach if r is not None]
    full = len(done) == len(reach)
    return {
        "level": level,
        "mean": float(np.mean(done)) if full else None,
        "worst": max(done) if full else None,
        "reached": len(done),
    }


def summarise(data: dict[str, Any]) -> list[dict[str, Any]]:
    """Per evaluation set and method: final success (mean, worst over seeds), the episodes
    it took to reach each baseline's final mean success (``to``), and for ours the ratio of
    a baseline's episodes to ours (``ratio``), and where the baseline never reached ours'
    worst seed's final success in its budget, the lower bound: its episodes / ours' to that
    level (``ratio_at_least``)."""
    methods = {m: data["methods"][m] for m in METHODS if m in data["methods"]}
    first = next(iter(methods.values()))
    labels = list(first["seeds"].values())[0]["curve"][0]["success"]
    rows = []
    for label in labels:
        seeds = {m: list(e["seeds"].values()) for m, e in methods.items()}
        finals = {m: [s["curve"][-1]["success"][label] for s in v] for m, v in seeds.items()}
        levels = {m: float(np.mean(v)) for m, v in finals.items() if m.startswith("ppo")}
        for m in methods:
            row: dict[str, Any] = {
                "set": label,
                "method": m,
                "seeds": len(seeds[m]),
                "final_mean": float(np.mean(finals[m])),
                "final_worst": float(np.min(finals[m])),
                "to": {b: reaching(seeds[m], label, lv) for b, lv in levels.items()},
                "budget_episodes": float(
                    np.mean([total_episodes(s["curve"][-1]) for s in seeds[m]])
                ),
                "budget": methods[m]["budget"],
            }
            if m.startswith("ours"):
                row["ratio"], row["ratio_at_least"] = ratios(row, seeds, label)
            rows.append(row)
    return rows


def ratios(
    ours: dict[str, Any],
    seeds: dict[str, list[dict[str, Any]]],
    label: str,
) -> tuple[dict[str, float | None], dict[str, float | None]]:
    """Ours against each baseline (see :func:`summarise`)."""
    ratio: dict[str, float | None] = {}
    at_least: dict[str, float | None] = {}
    own = reaching(seeds[ours["method"]], label, ours["final_worst"])
    for b, to in ours["to"].items():
        base = reaching(seeds[b], label, to["level"])
        good = to["level"] > 0 and base["mean"] and to["mean"]
        ratio[b] = base["mean"] / to["mean"] if good else None
        beyond = reaching(seeds[b], label, ours["final_worst"])
        budget = float(np.mean([total_episodes(s["curve"][-1]) for s in seeds[b]]))
        at_least[b] = budget / own["mean"] if beyond["reached"] == 0 and own["mean"] else None
    return ratio, at_least


def _times(x: float) -> str:
    """A baseline's episodes over ours: below 1, the baseline needed fewer."""
    return f"{x:.0f}x" if x >= 1 else f"{x:.2f}x (the baseline needed fewer)"


def _fmt(x: float | None, pct: bool = True) -> str:
    if x is None:
        return "-"
    return f"{100 * x:.1f}%" if pct else f"{x:,.0f}"


def plot(domain: str, data: dict[str, Any], path: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    methods = data["methods"]
    labels = list(next(iter(methods.values()))["seeds"].values())[0]["curve"][0]["success"]
    fig, axes = plt.subplots(1, len(labels), figsize=(5 * len(labels), 3.6), squeeze=False)
    for ax, label in zip(axes[0], labels, strict=True):
        for m in METHODS:
            if m not in methods:
                continue
            curves = [s["curve"] for s in methods[m]["seeds"].values()]
            n = min(len(c) for c in curves)
            x = np.array([[total_episodes(c[i]) for i in range(n)] for c in curves]).mean(0)
            y = np.array([[c[i]["success"][label] for i in range(n)] for c in curves])
            line = ax.plot(
                x, y.mean(0), marker="o", ms=3, label=f"{LABELS[m]} ({len(curves)} seeds)"
            )
            ax.fill_between(x, y.min(0), y.max(0), color=line[0].get_color(), alpha=0.2)
        ax.set_xscale("symlog", linthresh=10)
        ax.set_ylim(-0.02, 1.02)
        ax.set_xlabel("training episodes (ours: + expert and exploration episodes)")
        ax.set_ylabel("greedy success")
        ax.set_title(f"{domain}: {label}")
        ax.grid(alpha=0.3)
    axes[0][0].legend(fontsize=7, loc="best")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def _reach(to: dict[str, Any], seeds: int) -> str:
    if to["mean"] is not None:
        return f"{_fmt(to['mean'], False)} ({_fmt(to['worst'], False)})"
    return f"not by {seeds - to['reached']} of {seeds} seeds"


def _budget(b: dict[str, Any]) -> str:
    if "steps" in b:
        text = f"{b['steps']:,} steps"
    elif "expert_episodes" in b:
        text = f"expert episodes {b['expert_episodes']}, no RL"
    else:
        text = f"RL episodes {b['points']}"
    if b.get("truncated"):
        text += f" (TRUNCATED: planned {b['planned_steps']:,})"
    return text


def domain_lines(domain: str, rows: list[dict[str, Any]]) -> list[str]:
    """The report's section of one domain: the table, then ours against each baseline."""
    baselines = [b for b in ("ppo_relational", "ppo_raw") if b in rows[0]["to"]]
    head = " | ".join(f"episodes to {LABELS[b]}'s final" for b in baselines)
    lines = [
        f"## {domain}",
        "",
        f"Success: {MEASURED[domain]}",
        "",
        f"![{domain}](baselines_{domain}.png)",
        "",
        f"| set | method | seeds | final success mean (worst) | {head} | episodes trained "
        "| budget |",
        "|---" * (6 + len(baselines)) + "|",
    ]
    for r in rows:
        reach = " | ".join(_reach(r["to"][b], r["seeds"]) for b in baselines)
        lines.append(
            f"| {r['set']} | {LABELS[r['method']]} | {r['seeds']} | "
            f"{_fmt(r['final_mean'])} ({_fmt(r['final_worst'])}) | {reach} | "
            f"{_fmt(r['budget_episodes'], False)} | {_budget(r['budget'])} |"
        )
    lines += [
        "",
        "Ours against each baseline (a baseline's episodes / ours, means over seeds):",
        "",
    ]
    for r in rows:
        if not r["method"].startswith("ours"):
            continue
        parts = []
        for b in baselines:
            lv = _fmt(r["to"][b]["level"])
            if r["ratio"][b] is not None:
                parts.append(f"{_times(r['ratio'][b])} to {LABELS[b]}'s final {lv}")
            if r["ratio_at_least"][b] is not None:
                parts.append(
                    f"at least {r['ratio_at_least'][b]:.0f}x: {LABELS[b]} never reached "
                    f"ours' worst-seed {_fmt(r['final_worst'])} in its budget"
                )
        lines.append(f"- {r['set']}, {LABELS[r['method']]}: " + ("; ".join(parts) or "-"))
    return [*lines, ""]


def report_command(args: argparse.Namespace) -> None:
    lines = [
        "# Deep-RL baselines beside rQ + BC",
        "",
        "Written by `scripts/run python benchmarks/baselines.py report` from",
        "`baselines_<domain>_<method>.json` (the module docstring of `benchmarks/baselines.py`",
        "says how each method is trained). Success: greedy play on the same evaluation episodes",
        "for every method; mean and worst over seeds. *Episodes to a baseline's final*: the",
        "first evaluated point of a curve at or above that baseline's final mean success",
        "(ours: RL + expert demonstration + exploration episodes; a baseline: its evaluation",
        "points are 1-2-5 steps apart, so its count is an upper bound at that resolution).",
        "",
    ]
    summary = {}
    for domain in TASKS:
        data = load_results(domain)
        if not data["methods"]:
            continue
        rows = summarise(data)
        plot(domain, data, RESULTS / f"baselines_{domain}.png")
        lines += domain_lines(domain, rows)
        summary[domain] = rows
    atomic_write_text(RESULTS / "baselines.md", "\n".join(lines) + "\n")
    atomic_write_text(RESULTS / "baselines_summary.json", json.dumps(summary, indent=1) + "\n")
    print("\n".join(lines))


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    sub = parser.add_subparsers(dest="command", required=True)
    r = sub.add_parser("run", help="train and evaluate one method on one domain")
    r.add_argument("domain", choices=sorted(TASKS))
    r.add_argument("--method", choices=METHODS, required=True)
    r.add_argument("--seeds", type=int, nargs="+", default=[0, 1, 2])
    r.add_argument("--steps", type=int, default=None, help="PPO step budget (default: the task's)")
    r.add_argument("--work", default="runs/baselines", help="run folders of ours")
    sub.add_parser("report", help="baselines.md and the PNGs from the JSON results")
    args = parser.parse_args(argv)
    (run_command if args.command == "run" else report_command)(args)


if __name__ == "__main__":
    main()
