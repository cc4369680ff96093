"""``pyrelrl plot RUN...``: learning curves of any run folders, with seed bands.

Each run folder's ``metrics.jsonl`` gives one value per training episode (``--metric``: a
scalar of the rows such as ``success`` or ``steps``, ``reward`` summed over the kinds, or
``reward.<kind>``), smoothed by a trailing moving mean; its ``evaluations.jsonl``, when
present and holding the metric, gives the periodic greedy evaluations. Runs whose
``config.toml`` differ only by ``seed`` are one curve: the mean over the runs with their
minimum-maximum band. The PNG and a JSON of every plotted number are written atomically.
"""

from __future__ import annotations

import argparse
import json
import tomllib
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from pyrelrl.errors import InputError
from pyrelrl.fileio import atomic_savefig, atomic_write_text
from pyrelrl.learn.config import CONFIG_FILE
from pyrelrl.learn.runs import EVALUATIONS_FILE, METRICS_FILE


@dataclass(frozen=True)
class Run:
    """One run folder's rows and its configuration (None without ``config.toml``)."""

    folder: Path
    config: dict[str, Any] | None
    metrics: list[dict[str, Any]]
    evaluations: list[dict[str, Any]]

    @property
    def seed(self) -> Any:
        return None if self.config is None else self.config.get("seed")


def _rows(path: Path) -> list[dict[str, Any]]:
    rows = []
    for n, line in enumerate(path.read_text(encoding="utf-8").splitlines(), 1):
        if not line.strip():
            continue
        try:
            row = json.loads(line)
        except json.JSONDecodeError as e:
            raise InputError(f"not a JSON row ({e.msg})", path, n) from e
        if not isinstance(row, dict):
            raise InputError("not a JSON object", path, n)
        rows.append(row)
    return rows


def read_run(folder: Path) -> Run:
    """A run folder (see :mod:`pyrelrl.learn.runs`); a clear error when it is not one."""
    metrics = folder / METRICS_FILE
    if not metrics.is_file():
        raise InputError(f"not a run folder (no {METRICS_FILE})", folder)
    config_path = folder / CONFIG_FILE
    config = None
    if config_path.is_file():
        try:
            config = tomllib.loads(config_path.read_text(encoding="utf-8"))
        except tomllib.TOMLDecodeError as e:
            raise InputError(f"unreadable TOML ({e})", config_path) from e
    evaluations = folder / EVALUATIONS_FILE
    return Run(
        folder,
        config,
        _rows(metrics),
        _rows(evaluations) if evaluations.is_file() else [],
    )


def metric_value(row: dict[str, Any], key: str) -> float | None:
    """The metric of one row: a number or bool, ``reward`` (summed over kinds) or
    ``reward.<kind>``; None when the row lacks it."""
    head, _, kind = key.partition(".")
    value = row.get(head)
    if isinstance(value, dict):
        value = sum(value.values()) if not kind else value.get(kind)
    elif kind:
        value = None
    if isinstance(value, bool | int | float):
        return float(value)
    return None


def metric_keys(row: dict[str, Any]) -> list[str]:
    """Every key :func:`metric_value` answers for ``row``."""
    keys = []
    for k, v in row.items():
        if isinstance(v, dict):
            keys += [k, *(f"{k}.{kind}" for kind in v)]
        elif isinstance(v, bool | int | float) and k != "episode":
            keys.append(k)
    return sorted(keys)


def default_metric(run: Run) -> str:
    """The domain's success key when the rows carry it, else the reward."""
    from pyrelrl import registry

    name = run.config.get("domain") if run.config else None
    if isinstance(name, str) and registry.known(name):
        key = registry.get(name).success_key
        if key and run.metrics and metric_value(run.metrics[0], key) is not None:
            return key
    return "reward"


def group_by_config(runs: list[Run]) -> list[list[Run]]:
    """Runs whose configurations differ only by ``seed`` together, in order of appearance;
    a run without a configuration alone."""
    groups: dict[str, list[Run]] = {}
    for i, run in enumerate(runs):
        if run.config is None:
            key = f"#{i}"
        else:
            key = json.dumps({k: v for k, v in run.config.items() if k != "seed"}, sort_keys=True)
        groups.setdefault(key, []).append(run)
    return list(groups.values())


def _smooth(values: np.ndarray, window: int) -> np.ndarray:
    """Trailing moving mean (the first values average what there is)."""
    sums = np.cumsum(np.insert(values, 0, 0.0))
    idx = np.arange(1, len(values) + 1)
    lo = np.maximum(idx - window, 0)
    means: np.ndarray = (sums[idx] - sums[lo]) / (idx - lo)
    return means


def _band(series: list[np.ndarray]) -> dict[str, list[float]]:
    stack = np.vstack(series)
    return {
        "mean": np.round(stack.mean(axis=0), 6).tolist(),
        "min": np.round(stack.min(axis=0), 6).tolist(),
        "max": np.round(stack.max(axis=0), 6).tolist(),
    }


def _values(run: Run, key: str) -> np.ndarray:
    values = []
    for i, row in enumerate(run.metrics):
        v = metric_value(row, key)
        if v is None:
            raise InputError(
                f"no metric {key!r} in episode {row.get('episode', i)} "
                f"(known: {', '.join(metric_keys(row))})",
                run.folder / METRICS_FILE,
            )
        values.append(v)
    if not values:
        raise InputError("no episodes yet", run.folder / METRICS_FILE)
    return np.asarray(values, dtype=float)


def _evaluations(group: list[Run], key: str) -> dict[str, Any] | None:
    """The group's evaluations of the metric at the points every run evaluated."""
    per_run = []
    for run in group:
        points = {
            int(r["after_episodes"]): v
            for r in run.evaluations
            if "after_episodes" in r and (v := metric_value(r, key)) is not None
        }
        per_run.append(points)
    common = sorted(set.intersection(*(set(p) for p in per_run))) if per_run else []
    if not common:
        return None
    return {"after_episodes": common, **_band([np.array([p[x] for x in common]) for p in per_run])}


def _label(group: list[Run]) -> str:
    if len(group) == 1:
        return group[0].folder.name
    name = (group[0].config or {}).get("name", group[0].folder.name)
    return f"{name}: {len(group)} seeds ({', '.join(str(r.seed) for r in group)})"


def learning_curves(
    runs: list[Run], key: str, window: int | None = None, eval_key: str | None = None
) -> dict[str, Any]:
    """Every plotted number: per group of runs the smoothed training metric (mean, min,
    max over its runs, episodes all of them reached) and its greedy evaluations (of
    ``eval_key``, default ``key``: an evaluation may name its figure otherwise, e.g. the
    robot's ``success_rate`` against its episodes' ``success``)."""
    if not runs:
        raise InputError("give at least one run folder")
    if window is not None and window < 1:
        raise InputError(f"--window must be positive, got {window}")
    window = window or max(1, min(len(r.metrics) for r in runs) // 50)
    groups = []
    for group in group_by_config(runs):
        series = [_smooth(_values(r, key), window) for r in group]
        n = min(len(s) for s in series)
        groups.append(
            {
                "label": _label(group),
                "runs": [str(r.folder) for r in group],
                "seeds": [r.seed for r in group],
                "episodes": n,
                **_band([s[:n] for s in series]),
                "evaluations": _evaluations(group, eval_key or key),
            }
        )
    return {"metric": key, "eval_metric": eval_key or key, "window": window, "groups": groups}


def draw(curves: dict[str, Any], out: Path) -> None:
    """The PNG: training curves (bands where a group has several seeds) and, beside them,
    the greedy evaluations when there are any."""
    from pyrelrl.extras import require

    matplotlib = require("matplotlib", "pyrelrl plot")
    matplotlib.use("Agg")
    plt = require("matplotlib.pyplot", "pyrelrl plot")
    with_evals = any(g["evaluations"] for g in curves["groups"])
    fig, axes = plt.subplots(1, 2 if with_evals else 1, figsize=(11 if with_evals else 6.5, 4))
    train_ax = axes[0] if with_evals else axes
    for i, g in enumerate(curves["groups"]):
        colour = f"C{i % 10}"
        x = np.arange(1, g["episodes"] + 1)
        train_ax.plot(x, g["mean"], color=colour, lw=1.2, label=g["label"])
        if len(g["runs"]) > 1:
            train_ax.fill_between(x, g["min"], g["max"], color=colour, alpha=0.2, lw=0)
        ev = g["evaluations"]
        if with_evals and ev:
            axes[1].plot(ev["after_episodes"], ev["mean"], "o-", color=colour, ms=3)
            if len(g["runs"]) > 1:
                axes[1].fill_between(
                    ev["after_episodes"], ev["min"], ev["max"], color=colour, alpha=0.2, lw=0
                )
            if ev["after_episodes"][0] == 0:
                # What the traces alone gave (cloning + seeding): the level RL must beat.
                axes[1].axhline(ev["mean"][0], color=colour, ls="--", lw=0.8)
    metric, window = curves["metric"], curves["window"]
    train_ax.set_xlabel("training episodes")
    train_ax.set_ylabel(f"{metric} (moving mean of {window})" if window > 1 else metric)
    train_ax.set_title("training (band: min-max over seeds)")
    train_ax.legend(fontsize=7)
    if with_evals:
        axes[1].set_xlabel("training episodes")
        axes[1].set_ylabel(curves["eval_metric"])
        axes[1].set_title("greedy evaluations (dashed: before RL)")
    fig.tight_layout()
    atomic_savefig(fig, out, dpi=90)
    plt.close(fig)


def register(sub: argparse._SubParsersAction) -> None:
    plot = sub.add_parser(
        "plot",
        help="learning curves of run folders (seed bands for runs that differ by seed only)",
        description="Learning curves from run folders' metrics.jsonl and evaluations.jsonl; "
        "runs whose config.toml differ only by seed become one curve with a min-max band. "
        "Writes the PNG and a JSON of the plotted numbers beside it.",
    )
    plot.add_argument("runs", type=Path, nargs="+", metavar="RUN", help="run folders")
    plot.add_argument("--out", type=Path, default=Path("learning_curves.png"), help="PNG")
    plot.add_argument(
        "--metric",
        help="success, steps, reward, reward.<kind>, ... (default: the domain's success "
        "key when the rows have it, else reward)",
    )
    plot.add_argument("--window", type=int, help="moving-mean episodes (default: 1/50 of a run)")
    plot.add_argument(
        "--eval-metric",
        help="the greedy evaluations' figure (default: --metric), e.g. success_rate",
    )
    plot.add_argument(
        "--label",
        action="append",
        default=[],
        help="a curve's legend label, once per curve in the order of their first run "
        "(default: the configuration's name and seeds)",
    )
    plot.set_defaults(func=cmd_plot)


def cmd_plot(args: argparse.Namespace) -> int:
    runs = [read_run(folder) for folder in args.runs]
    curves = learning_curves(
        runs, args.metric or default_metric(runs[0]), args.window, args.eval_metric
    )
    if args.label:
        if len(args.label) != len(curves["groups"]):
            raise InputError(
                f"{len(args.label)} --label for {len(curves['groups'])} curves "
                f"({'; '.join(g['label'] for g in curves['groups'])})"
            )
        for group, label in zip(curves["groups"], args.label, strict=True):
            group["label"] = label
    data = args.out.with_suffix(".json")
    atomic_write_text(data, json.dumps(curves, indent=1) + "\n")
    draw(curves, args.out)
    print(
        f"{len(runs)} runs in {len(curves['groups'])} curves ({curves['metric']}, moving mean "
        f"of {curves['window']}): {args.out}, {data}"
    )
    return 0
