"""The chapter's 120 experiments: every map x (10 navigate + 10 follow tasks) x (discrete,
continuous) with the policies learned on map1, plus the continuous commands made the
chapter's way (``triangulated``, when the folder has ``triangulation.json``); a summary
JSON, a Markdown table, the paths (expert, discrete, continuous) and the bar charts of
Figures 11-12 (:mod:`pyrelrl.robot.figures`).

One map x policy is one trial (:func:`experiment_trial`): the planner expert's runs and the
policy in every mode. With ``workers`` > 1 or ``backend="ray"`` the trials run through
:func:`~pyrelrl.experiments.sweep.run_sweep` (each worker loads the policy with its own
Prolog); the driver writes every output file, so the outputs equal the serial run's.
"""

from __future__ import annotations

import json
import tempfile
from pathlib import Path
from typing import Any

import numpy as np

from pyrelrl.experiments.sweep import check_backend, run_sweep
from pyrelrl.fileio import atomic_savefig, atomic_write_text
from pyrelrl.learn import Policy
from pyrelrl.progress import Progress
from pyrelrl.robot.evaluation import (
    MODES,
    evaluate_policy,
    expert_runs,
    kind_tasks,
    modes_with,
    summary,
    task_row,
)
from pyrelrl.robot.figures import bar_figures
from pyrelrl.robot.lwr import read_lwr, read_triangulation
from pyrelrl.robot.maps import RobotMap, load_map
from pyrelrl.robot.run import leader_route_score
from pyrelrl.robot.state import task_kind

MAPS = ("map1", "map2", "map3")
TRIAL = f"{__name__}:experiment_trial"


def experiment_trial(trial: dict[str, Any]) -> str:
    """One map x policy (``trial["map"]`` to load, named ``trial["name"]`` in the summary,
    ``trial["kind"]``, ``trial["policy"]`` folder, ``trial["tasks"]``: the first that many
    tasks of the kind, or all): the expert's and the policy's runs, ``experts``, ``results``
    (one per mode) and ``paths``, as JSON text (:func:`_trial_figures` reads it)."""
    m = load_map(trial["map"])
    kind, folder = trial["kind"], Path(trial["policy"])
    ids = kind_tasks(m, kind)[: trial.get("tasks")]
    experts: list[dict[str, Any]] = []
    results: list[dict[str, Any]] = []
    # One open Domain per module: the policy is closed before the next trial loads one.
    with Policy.load(folder) as pol:
        lwr, tri = read_lwr(folder), read_triangulation(folder)
        exp = expert_runs(m, kind, ids)
        erows = [task_row(i, r) for i, r in sorted(exp.items())]
        experts.append({"map": trial["name"], "task": kind, "mode": "expert", **summary(erows)})
        if task_kind(kind) == "follow":
            experts.append(_leader_route_summary(m, kind, sorted(exp)))
        paths: dict[str, Any] = {"expert": [exp[i].path.tolist() for i in sorted(exp)]}
        for mode in modes_with(tri):
            res = evaluate_policy(
                pol,
                m,
                mode,
                lwr=lwr,
                triangulation=tri,
                tasks=ids,
                experts=exp,
                keep_paths=True,
            )
            paths[mode] = res.pop("paths")
            results.append(res)
    # Text, not a dict: a sweep stores results with sorted keys, and experiments.json keeps
    # the evaluation's own key order.
    return json.dumps({"experts": experts, "results": results, "paths": paths})


def _trial_figures(text: str) -> dict[str, Any]:
    """What :func:`experiment_trial` returned, read back (keys in their order)."""
    figures: dict[str, Any] = json.loads(text)
    return figures


def _map_ref(name: str) -> str:
    """A map as a worker loads it: a map file made absolute (a worker's folder may differ)."""
    p = Path(name)
    return str(p.resolve()) if p.exists() else name


def run_experiments(
    out: str | Path,
    policies: dict[str, Path],
    maps: tuple[str, ...] = MAPS,
    plots: bool = True,
    progress: bool = True,
    *,
    tasks: int | None = None,
    workers: int = 1,
    backend: str = "processes",
    address: str | None = None,
) -> dict[str, Any]:
    """Every map x policy (by task kind) x mode, beside the planner expert and, for follow,
    the leader's own route; writes ``experiments.json``, ``summary.md`` and the plots
    (``paths_<map>_<task>.png``, ``bars_<task>.png``).

    ``tasks``: only the first that many tasks of each kind on each map (a quick run).
    ``workers`` > 1 or ``backend="ray"`` (at ``address``, else a local Ray of ``workers``
    CPUs) runs the map x policy trials in parallel; the files are the serial run's.
    """
    check_backend(backend, address)
    if tasks is not None and tasks < 1:
        raise ValueError(f"tasks must be at least 1, not {tasks}")
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    units = [(name, kind, folder) for name in maps for kind, folder in policies.items()]
    trials: list[dict[str, Any]] = [
        {
            "id": f"{k}-{name}-{kind}",
            "name": name,
            "map": _map_ref(name),
            "kind": kind,
            "policy": str(Path(folder).resolve()),
            "tasks": tasks,
        }
        for k, (name, kind, folder) in enumerate(units)
    ]
    done = _run_trials(trials, workers, backend, address, progress)
    results: list[dict[str, Any]] = []
    expert_summary: list[dict[str, Any]] = []
    all_paths: dict[tuple[str, str], dict[str, Any]] = {}
    for trial, (name, kind, _folder) in zip(trials, units, strict=True):
        one = _trial_figures(done[trial["id"]])
        results.extend(one["results"])
        expert_summary.extend(one["experts"])
        all_paths[(name, kind)] = one["paths"]
    table = summary_table(results, expert_summary)
    data = {
        "results": results,
        "experts": expert_summary,
        "averages": _averages(results),
        "table": table,
    }
    atomic_write_text(out / "experiments.json", json.dumps(data, indent=1))
    atomic_write_text(out / "summary.md", table + "\n")
    if plots:
        plot_paths(out, all_paths)
        bar_figures(data, out)
    return data


def _run_trials(
    trials: list[dict[str, Any]], workers: int, backend: str, address: str | None, progress: bool
) -> dict[str, Any]:
    """{id: result}: in this process one after the other (``workers`` 1, local processes),
    else through :func:`run_sweep`, whose result files go to a temporary folder (the
    trials name policy folders, not their contents, so stored results must not outlive
    the run)."""
    if workers <= 1 and backend == "processes":
        bar = Progress(len(trials), "experiments", enabled=progress)
        done: dict[str, Any] = {}
        for t in trials:
            done[t["id"]] = experiment_trial(t)
            rates = [r["success_rate"] for r in _trial_figures(done[t["id"]])["results"]]
            bar.update(1, success=float(np.mean(rates)))
        bar.close()
        return done
    with tempfile.TemporaryDirectory(prefix="pyrelrl-robot-experiments-") as tmp:
        return run_sweep(
            TRIAL,
            trials,
            tmp,
            workers=workers,
            progress=progress,
            backend=backend,
            address=address,
        )


def _leader_route_summary(robot_map: RobotMap, kind: str, ids: list[int]) -> dict[str, Any]:
    """The follow tasks' floor: the leader's own route driven at its pace."""
    scores = [leader_route_score(robot_map, robot_map.tasks[i]) for i in ids]
    return {
        "map": robot_map.name,
        "task": task_kind(kind),
        "mode": "leader route",
        "runs": len(ids),
        "success_rate": None,
        "path_error": 0.0,
        "proximity_penalty": float(np.mean([p for p, _ in scores])),
        "time_s": round(float(np.mean([t for _, t in scores])), 2),
    }


def _averages(results: list[dict[str, Any]]) -> dict[str, Any]:
    avg: dict[str, Any] = {}
    for mode in MODES:
        rows = [r for r in results if r["mode"] == mode]
        if not rows:
            continue
        avg[mode] = {
            k: float(np.mean([r[k] for r in rows if r[k] is not None]))
            for k in ("success_rate", "path_error", "proximity_penalty", "time_s")
            if any(r[k] is not None for r in rows)
        }
    return avg


def summary_table(results: list[dict[str, Any]], experts: list[dict[str, Any]]) -> str:
    """A Markdown table: one line per map x task x mode."""
    lines = [
        "| map | task | mode | runs | success | path error | proximity penalty | time s |",
        "|---|---|---|---|---|---|---|---|",
    ]

    def fmt(v: float | None, p: str) -> str:
        return "-" if v is None else format(v, p)

    for r in sorted(experts + results, key=lambda r: (r["map"], r["task"], r["mode"])):
        lines.append(
            f"| {r['map']} | {r['task']} | {r['mode']} | {r['runs']} | "
            f"{fmt(r['success_rate'], '.0%')} | {fmt(r['path_error'], '.4f')} | "
            f"{fmt(r['proximity_penalty'], '.1f')} | {fmt(r['time_s'], '.1f')} |"
        )
    return "\n".join(lines)


def plot_paths(out: Path, all_paths: dict[tuple[str, str], dict[str, Any]]) -> list[Path]:
    """One PNG per map and task kind: walls, obstacles and every task's paths."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    files = []
    for (name, kind), entry in all_paths.items():
        m = load_map(name)
        fig, ax = plt.subplots(figsize=(m.size[0] * 0.6 + 1, m.size[1] * 0.6 + 1))
        for x1, y1, x2, y2 in m.walls:
            ax.plot([x1, x2], [y1, y2], color="black", lw=2)
        for x, y, r in m.obstacles:
            ax.add_patch(plt.Circle((x, y), r, color="gray"))
        styles = {
            "expert": ("tab:green", "-"),
            "discrete": ("tab:red", "--"),
            "continuous": ("tab:blue", "-"),
            "triangulated": ("tab:purple", ":"),
        }
        for label, (color, ls) in styles.items():
            for k, path in enumerate(entry.get(label, [])):
                p = np.asarray(path)
                ax.plot(p[:, 0], p[:, 1], color=color, ls=ls, lw=1, label=label if k == 0 else None)
        ax.set_aspect("equal")
        ax.set_xlim(0, m.size[0])
        ax.set_ylim(0, m.size[1])
        ax.set_title(f"{name} {kind}: the expert and the policy's modes")
        ax.legend(loc="upper right", fontsize=7)
        f = out / f"paths_{name}_{kind}.png"
        atomic_savefig(fig, f, dpi=80, bbox_inches="tight")
        plt.close(fig)
        files.append(f)
    return files
