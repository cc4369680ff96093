"""Learning curves of a run (the chapter's Figures 4 and 5): per block of training flights,
the share of goals passed within 100/200 ft and how many flights passed every goal on each
controller's axis, from the run's ``metrics.jsonl`` rows."""

from __future__ import annotations

from pathlib import Path
from typing import Any

from pyrelrl.fileio import atomic_savefig


def learning_curves(history: list[dict[str, Any]], block: int) -> dict[str, Any]:
    """Per block of flights: mean within-100/200 rates and how many flights passed every goal
    within 100 ft laterally (aileron) and vertically (elevation), as in Figures 4-5.
    ``no_action_ends`` counts the flights that met an r-state without an r-action: their end,
    unless ``[training] no_action = "continue"`` flew them on."""
    blocks = []
    for start in range(0, len(history), block):
        rows = history[start : start + block]

        def mean(key: str, rows: list[dict[str, Any]] = rows) -> float:
            return round(sum(float(r.get(key, 0.0)) for r in rows) / len(rows), 4)

        blocks.append(
            {
                "first": start + 1,
                "last": start + len(rows),
                "pct_within_100ft": round(100 * mean("w100"), 2),
                "pct_within_200ft": round(100 * mean("w200"), 2),
                "pct_lateral_100ft": round(100 * mean("lat100"), 2),
                "pct_vertical_100ft": round(100 * mean("vert100"), 2),
                "all_goals_aileron": sum(bool(r.get("all_lat100")) for r in rows),
                "all_goals_elevation": sum(bool(r.get("all_vert100")) for r in rows),
                "crashes": sum(bool(r.get("crashed")) for r in rows),
                "no_action_ends": sum(int(r.get("no_action", 0)) > 0 for r in rows),
                "mean_steps": mean("steps"),
            }
        )
    return {"block": block, "flights": len(history), "blocks": blocks}


def plot_curves(curves: dict[str, Any], path: Path, title: str) -> bool:
    """PNG of the learning curves; False (and no file) when matplotlib is missing."""
    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        return False
    blocks = curves["blocks"]
    if not blocks:
        return False
    x = [b["last"] for b in blocks]
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(10, 4))
    a1.plot(x, [b["all_goals_aileron"] for b in blocks], "o-", label="aileron")
    a1.plot(x, [b["all_goals_elevation"] for b in blocks], "s-", label="elevation")
    a1.set_xlabel("flights")
    a1.set_ylabel(f"flights passing every goal (per {curves['block']})")
    a1.legend()
    a2.plot(x, [b["pct_within_100ft"] for b in blocks], "o-", label="within 100 ft")
    a2.plot(x, [b["pct_within_200ft"] for b in blocks], "s-", label="within 200 ft")
    a2.set_xlabel("flights")
    a2.set_ylabel("% of goals")
    a2.legend()
    fig.suptitle(title)
    fig.tight_layout()
    path.parent.mkdir(parents=True, exist_ok=True)
    atomic_savefig(fig, path, dpi=90)
    plt.close(fig)
    return True
