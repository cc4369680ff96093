"""The chapter's Figures 11-12 as bar charts: path error, proximity penalty and time per map,
the discrete against the continuous modes (LWR regression, and the chapter's triangulated
corrections where the experiments ran them), one PNG per task, from the rows of an
``experiments.json`` (:func:`pyrelrl.robot.experiments.run_experiments`).

The proximity penalty is negative (the closer to obstacles, the more negative); its bars
show the magnitude, so that for every panel lower is better.
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

from pyrelrl.errors import InputError
from pyrelrl.extras import require
from pyrelrl.fileio import atomic_savefig

MEASURES = (
    ("path_error", "path error", lambda v: v),
    ("proximity_penalty", "|proximity penalty|", abs),
    ("time_s", "time (s)", lambda v: v),
)
MODES = ("discrete", "continuous", "triangulated")
COLOURS = {"discrete": "tab:red", "continuous": "tab:blue", "triangulated": "tab:green"}


def read_experiments(path: Path) -> dict[str, Any]:
    """An ``experiments.json``; a clear error when it is not one."""
    try:
        data = json.loads(path.read_text(encoding="utf-8"))
    except FileNotFoundError:
        raise InputError("no such file", path) from None
    except json.JSONDecodeError as e:
        raise InputError(f"invalid JSON ({e.msg})", path, e.lineno) from e
    if not isinstance(data, dict) or not isinstance(data.get("results"), list):
        raise InputError("not the experiments.json of pyrelrl robot experiments", path)
    return data


def modes_of(data: dict[str, Any], task: str) -> list[str]:
    """The modes of :data:`MODES` that ``data`` has rows of for ``task`` (discrete and
    continuous always; triangulated only where the experiments ran it)."""
    present = {r["mode"] for r in data["results"] if r["task"] == task}
    return [m for m in MODES if m in present or m != "triangulated"]


def bar_values(data: dict[str, Any], task: str) -> dict[str, dict[str, list[float]]]:
    """measure -> mode -> one value per map (maps in the order of :func:`maps_of`)."""
    rows = {(r["map"], r["mode"]): r for r in data["results"] if r["task"] == task}
    maps = maps_of(data, task)
    out: dict[str, dict[str, list[float]]] = {}
    for key, _, show in MEASURES:
        out[key] = {}
        for mode in modes_of(data, task):
            missing = [m for m in maps if (m, mode) not in rows]
            if missing:
                raise InputError(f"no {task} {mode} row for map(s) {', '.join(missing)}")
            out[key][mode] = [float(show(rows[m, mode][key])) for m in maps]
    return out


def maps_of(data: dict[str, Any], task: str) -> list[str]:
    return sorted({r["map"] for r in data["results"] if r["task"] == task})


def bar_figures(data: dict[str, Any], out: Path) -> list[Path]:
    """``bars_<task>.png`` in ``out`` for every task of ``data``: three panels (path error,
    proximity penalty, time), a group of bars per map (one per mode), each continuous bar
    labelled with its change against the discrete one."""
    matplotlib = require("matplotlib", "the robot's bar charts")
    matplotlib.use("Agg")
    plt = require("matplotlib.pyplot", "the robot's bar charts")
    files = []
    for task in sorted({r["task"] for r in data["results"]}):
        maps, values, modes = maps_of(data, task), bar_values(data, task), modes_of(data, task)
        fig, axes = plt.subplots(1, len(MEASURES), figsize=(4 * len(MEASURES), 3.6))
        for ax, (key, label, _) in zip(axes, MEASURES, strict=True):
            width = 0.76 / len(modes)
            for j, mode in enumerate(modes):
                xs = [i + (j - (len(modes) - 1) / 2) * width for i in range(len(maps))]
                bars = ax.bar(xs, values[key][mode], width, label=mode, color=COLOURS[mode])
                if mode != "discrete":
                    for bar, d, c in zip(
                        bars, values[key]["discrete"], values[key][mode], strict=True
                    ):
                        change = f"{(c - d) / d:+.0%}" if d else ""
                        ax.annotate(
                            change,
                            (bar.get_x() + bar.get_width() / 2, bar.get_height()),
                            ha="center",
                            va="bottom",
                            fontsize=7,
                        )
            ax.set_xticks(range(len(maps)), maps)
            ax.set_title(label)
        axes[0].legend(fontsize=8)
        fig.suptitle(f"{task}: discrete vs continuous actions (lower is better)")
        fig.tight_layout()
        path = out / f"bars_{task}.png"
        atomic_savefig(fig, path, dpi=90)
        plt.close(fig)
        files.append(path)
    return files
