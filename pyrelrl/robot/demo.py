"""The robot part of ``make demo``: the shipped navigate policy (learned on map1) on a few
tasks of the unseen map2, discrete against continuous, beside the chapter's claims."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

from pyrelrl.fileio import atomic_write_text
from pyrelrl.learn import Policy
from pyrelrl.robot.evaluation import evaluate_policy, expert_runs, kind_tasks, modes_with
from pyrelrl.robot.lwr import read_lwr, read_triangulation
from pyrelrl.robot.maps import load_map

CLAIMS = {
    "success_rate": ">= 95% on maps not trained on, every mode",
    "continuous": "lower path error and proximity penalty than discrete (target >= 30%), "
    "shorter time",
}
FIGURES = ("success_rate", "path_error", "proximity_penalty", "time_s")


def run_demo(out: Path, *, seed: int = 0, map_name: str = "map2", tasks: int = 3) -> dict[str, Any]:
    """Drive the first ``tasks`` navigate tasks of ``map_name`` in every mode; print the
    table and write ``demo.json`` into ``out``."""
    from pyrelrl.robot.spec import shipped_policy

    folder = shipped_policy("navigate")
    m = load_map(map_name)
    ids = kind_tasks(m, "navigate")[:tasks]
    lwr, tri = read_lwr(folder), read_triangulation(folder)
    experts = expert_runs(m, "navigate", ids)
    with Policy.load(folder) as policy:
        rows = {
            mode: evaluate_policy(
                policy,
                m,
                mode,
                lwr=lwr,
                triangulation=tri,
                tasks=ids,
                seed=seed,
                experts=experts,
                progress=True,
            )
            for mode in modes_with(tri)
        }
    disc, cont = rows["discrete"], rows["continuous"]
    lower = {
        k: 1.0 - cont[k] / disc[k] if disc[k] else None for k in ("path_error", "proximity_penalty")
    }
    result = {
        "policy": str(folder),
        "map": map_name,
        "tasks": ids,
        "seed": seed,
        "results": {mode: {k: r[k] for k in ("runs", *FIGURES)} for mode, r in rows.items()},
        "continuous_lower": lower,
        "claims": CLAIMS,
    }
    atomic_write_text(Path(out) / "demo.json", json.dumps(result, indent=1))
    print(
        f"\nrobot: shipped navigate policy (learned on map1) on {map_name} tasks {ids}, "
        "sensor-noise seed = task index (pyrelrl robot experiments for all 120 runs)"
    )
    print(f"{'mode':12}{'success':>9}{'path error':>12}{'penalty':>10}{'time s':>8}")
    for mode, r in rows.items():
        print(
            f"{mode:12}{r['success_rate']:>9.0%}{r['path_error']:>12.4f}"
            f"{r['proximity_penalty']:>10.1f}{r['time_s']:>8.1f}"
        )
    print(
        "continuous vs discrete: path error "
        + ", penalty ".join(f"{v:.0%} lower" if v is not None else "-" for v in lower.values())
        + f", time {cont['time_s']:.1f} s vs {disc['time_s']:.1f} s"
    )
    for k, v in CLAIMS.items():
        print(f"  chapter ({k}): {v}")
    return result
