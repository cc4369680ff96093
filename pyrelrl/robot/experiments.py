"""The chapter's 120 experiments: every map x (10 navigate + 10 follow tasks) x (discrete,
continuous) with the policies learned on map1; a summary JSON, a Markdown table, the paths
and the bar charts of Figures 11-12 (:mod:`pyrelrl.robot.figures`)."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import numpy as np

from pyrelrl.fileio import atomic_savefig, atomic_write_text
from pyrelrl.learn import Policy
from pyrelrl.progress import Progress
from pyrelrl.robot.evaluation import MODES, evaluate_policy, expert_runs, summary, task_row
from pyrelrl.robot.figures import bar_figures
from pyrelrl.robot.lwr import read_lwr
from pyrelrl.robot.maps import RobotMap, load_map
from pyrelrl.robot.run import leader_route_score
from pyrelrl.robot.state import task_kind

MAPS = ("map1", "map2", "map3")


def run_experiments(
    out: str | Path,
    policies: dict[str, Path],
    maps: tuple[str, ...] = MAPS,
    plots: bool = True,
    progress: bool = True,
) -> dict[str, Any]:
    """Every map x policy (by task kind) x mode, beside the planner expert and, for follow,
    the leader's own route; writes ``experiments.json``, ``summary.md`` and the plots
    (``paths_<map>_<task>.png``, ``bars_<task>.png``)."""
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    results: list[dict[str, Any]] = []
    expert_summary: list[dict[str, Any]] = []
    bar = Progress(len(maps) * len(policies) * len(MODES), "experiments", enabled=progress)
    all_paths: dict[tuple[str, str], dict[str, Any]] = {}
    for name in maps:
        m = load_map(name)
        for kind, folder in policies.items():
            # One open Domain per module: each policy is closed before the next loads.
            with Policy.load(folder) as pol:
                lwr = read_lwr(folder)
                exp = expert_runs(m, kind)
                erows = [task_row(i, r) for i, r in sorted(exp.items())]
                expert_summary.append(
                    {"map": name, "task": kind, "mode": "expert", **summary(erows)}
                )
                if task_kind(kind) == "follow":
                    expert_summary.append(_leader_route_summary(m, kind, sorted(exp)))
                entry: dict[str, Any] = {"expert": [exp[i].path.tolist() for i in sorted(exp)]}
                for mode in MODES:
                    res = evaluate_policy(pol, m, mode, lwr=lwr, experts=exp, keep_paths=True)
                    entry[mode] = res.pop("paths")
                    results.append(res)
                    bar.update(1, success=res["success_rate"])
            all_paths[(name, kind)] = entry
    bar.close()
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
        }
        for label, (color, ls) in styles.items():
            for k, path in enumerate(entry[label]):
                p = np.asarray(path)
                ax.plot(p[:, 0], p[:, 1], color=color, ls=ls, lw=1, label=label if k == 0 else None)
        ax.set_aspect("equal")
        ax.set_xlim(0, m.size[0])
        ax.set_ylim(0, m.size[1])
        ax.set_title(f"{name} {kind}: expert, discrete and continuous policies")
        ax.legend(loc="upper right", fontsize=7)
        f = out / f"paths_{name}_{kind}.png"
        atomic_savefig(fig, f, dpi=80, bbox_inches="tight")
        plt.close(fig)
        files.append(f)
    return files
