"""Experiments side by side: the chapter's Figures 4 (aileron) and 5 (elevation).

Each run folder written by ``pyrelrl flight train`` holds ``curves.json`` (per block of
flights) and ``policy.json`` (the run's name, its final r-action counts; a results folder
with ``config.toml`` instead gives the name and seed, no counts). Blocks can differ in size
between runs, so the figures plot the *share* of a block's flights that passed every goal
within 100 ft on that controller's axis (the chapter plots counts per 500 flights).

Runs of the same experiment (training seeds of one configuration) are one curve: the mean
over the seeds with a band from the worst to the best seed, at the blocks every seed has.
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

from pyrelrl.config import read_toml
from pyrelrl.errors import ConfigError
from pyrelrl.fileio import atomic_savefig, atomic_write_text
from pyrelrl.learn.config import CONFIG_FILE


def load_run(folder: str | Path) -> dict[str, Any]:
    """Name, r-action counts and learning curve of one finished training run."""
    folder = Path(folder)
    curves = _read_json(folder, "curves.json")
    if (folder / "policy.json").is_file() or not (folder / CONFIG_FILE).is_file():
        meta = _read_json(folder, "policy.json")
    else:
        # A results folder that kept only the curves and the configuration: no counts.
        config = read_toml(folder / CONFIG_FILE, "training config")
        meta = {k: config[k] for k in ("name", "seed", "description") if k in config}
    blocks = []
    for b in curves.get("blocks", []):
        n = b["last"] - b["first"] + 1
        blocks.append(
            {
                "last": b["last"],
                "aileron": round(100 * b["all_goals_aileron"] / n, 2),
                "elevation": round(100 * b["all_goals_elevation"] / n, 2),
                "within_100ft": b["pct_within_100ft"],
                "within_200ft": b["pct_within_200ft"],
                "crashes": b["crashes"],
            }
        )
    return {
        "folder": str(folder),
        "experiment": meta.get("name", folder.name),
        "seed": meta.get("seed"),
        "description": meta.get("description", ""),
        "flights": curves.get("flights", 0),
        "r_actions": meta.get("r_actions", {}),
        "seconds": meta.get("training", {}).get("seconds"),
        "blocks": blocks,
    }


def _read_json(folder: Path, name: str) -> Any:
    path = folder / name
    if not path.is_file():
        raise ConfigError(f"{path}: missing; is {folder} a finished `flight train` run?")
    try:
        return json.loads(path.read_text(encoding="utf-8"))
    except json.JSONDecodeError as exc:
        raise ConfigError(f"{path}:{exc.lineno}: not valid JSON ({exc.msg})") from None


def summary_table(runs: list[dict[str, Any]]) -> str:
    """Markdown: one row per run, its r-actions and its first and last block."""
    lines = [
        "| experiment | seed | flights | r-actions "
        "| first block: all goals al / el %, within 100 ft % "
        "| last block: all goals al / el %, within 100 / 200 ft %, crashes |",
        "|---|---|---|---|---|---|",
    ]
    for r in runs:
        counts = " + ".join(f"{v} {k}" for k, v in r["r_actions"].items()) or "-"
        seed = "-" if r["seed"] is None else r["seed"]
        if not r["blocks"]:
            lines.append(f"| {r['experiment']} | {seed} | {r['flights']} | {counts} | - | - |")
            continue
        f, la = r["blocks"][0], r["blocks"][-1]
        lines.append(
            f"| {r['experiment']} | {seed} | {r['flights']} | {counts} "
            f"| {f['aileron']:g} / {f['elevation']:g}, {f['within_100ft']:g} "
            f"| {la['aileron']:g} / {la['elevation']:g}, {la['within_100ft']:g} / "
            f"{la['within_200ft']:g}, {la['crashes']} |"
        )
    return "\n".join(lines)


def seed_groups(runs: list[dict[str, Any]]) -> list[dict[str, Any]]:
    """Runs grouped by experiment, in first-seen order: their seeds and, at each block end
    that every seed has, the mean, worst and best over the seeds of both axes."""
    groups: dict[str, list[dict[str, Any]]] = {}
    for r in runs:
        groups.setdefault(r["experiment"], []).append(r)
    out = []
    for name, members in groups.items():
        ends = sorted(set.intersection(*({b["last"] for b in r["blocks"]} for r in members)))
        blocks = []
        for end in ends:
            at = [next(b for b in r["blocks"] if b["last"] == end) for r in members]
            row: dict[str, Any] = {"last": end}
            for key in ("aileron", "elevation", "within_100ft"):
                vals = [b[key] for b in at]
                row[key] = {
                    "mean": round(sum(vals) / len(vals), 2),
                    "min": min(vals),
                    "max": max(vals),
                }
            blocks.append(row)
        out.append({"experiment": name, "seeds": [r["seed"] for r in members], "blocks": blocks})
    return out


def plot_comparison(runs: list[dict[str, Any]], path: str | Path, title: str = "") -> bool:
    """Two panels as Figures 4 and 5; False (and no file) when matplotlib is missing."""
    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        return False
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.2), sharey=True)
    for ax, key, heading in (
        (axes[0], "aileron", "Figure 4: aileron (lateral within 100 ft at every goal)"),
        (axes[1], "elevation", "Figure 5: elevation (vertical within 100 ft at every goal)"),
    ):
        for g in seed_groups(runs):
            x = [b["last"] for b in g["blocks"]]
            n = len(g["seeds"])
            name = g["experiment"] + (f" (mean of {n} seeds, band worst-best)" if n > 1 else "")
            (line,) = ax.plot(x, [b[key]["mean"] for b in g["blocks"]], "o-", label=name, ms=3)
            if n > 1:
                lo = [b[key]["min"] for b in g["blocks"]]
                hi = [b[key]["max"] for b in g["blocks"]]
                ax.fill_between(x, lo, hi, color=line.get_color(), alpha=0.2, lw=0)
        ax.set_title(heading, fontsize=9)
        ax.set_xlabel("flights")
        ax.grid(alpha=0.3)
    axes[0].set_ylabel("% of a block's flights passing every goal")
    axes[1].legend(fontsize=8)
    if title:
        fig.suptitle(title)
    fig.tight_layout()
    atomic_savefig(fig, Path(path), dpi=90)
    plt.close(fig)
    return True


def compare(folders: list[str | Path], out: str | Path) -> dict[str, Any]:
    """Write ``OUT.json``, ``OUT.md`` and ``OUT.png`` comparing the runs; return the JSON."""
    if not folders:
        raise ConfigError("compare needs at least one run folder")
    runs = [load_run(f) for f in folders]
    out = Path(out)
    out.parent.mkdir(parents=True, exist_ok=True)
    result: dict[str, Any] = {"runs": runs, "groups": seed_groups(runs)}
    atomic_write_text(out.with_suffix(".json"), json.dumps(result, indent=1) + "\n")
    atomic_write_text(out.with_suffix(".md"), summary_table(runs) + "\n")
    result["png"] = (
        str(out.with_suffix(".png")) if plot_comparison(runs, out.with_suffix(".png")) else None
    )
    return result
