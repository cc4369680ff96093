"""The chapter's Tables 1 and 2: a policy on the 8-goal and 4-goal missions at turbulence
0, 5 and 10, our percentages beside the chapter's."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

from pyrelrl.errors import ConfigError
from pyrelrl.fileio import atomic_write_text
from pyrelrl.flight.evaluation import evaluate
from pyrelrl.flight.mission import Mission, builtin_mission
from pyrelrl.learn import Policy, RunConfig

# The chapter's Tables 1 and 2: per goal (% within 100 ft, % within 200 ft) at turbulence 0/5/10.
CHAPTER_TABLE1: dict[int, list[tuple[float, float]]] = {
    0: [(0, 100), (100, 100), (0, 100), (0, 0), (0, 100), (0, 0), (100, 100), (0, 100)],
    5: [(31, 75), (16, 41), (53, 62), (23, 35), (57, 91), (16, 33), (47, 74), (35, 58)],
    10: [(49, 89), (26, 46), (51, 70), (27, 46), (59, 95), (24, 47), (33, 66), (45, 61)],
}
CHAPTER_TABLE2: dict[int, list[tuple[float, float]]] = {
    0: [(0, 100), (100, 100), (100, 100), (0, 100)],
    5: [(66, 99), (17, 39), (38, 70), (51, 77)],
    10: [(74, 100), (29, 44), (46, 70), (39, 58)],
}
TURBULENCE_LEVELS = (0, 5, 10)


def chapter_average(table: dict[int, list[tuple[float, float]]], level: int) -> tuple[float, float]:
    rows = table[level]
    return (sum(r[0] for r in rows) / len(rows), sum(r[1] for r in rows) / len(rows))


def tables(
    policy: Policy,
    config: RunConfig,
    missions: tuple[Mission, Mission],
    *,
    trials: int = 100,
    seed: int = 0,
    progress: bool = False,
    workers: int = 1,
    backend: str = "processes",
    address: str | None = None,
) -> dict[str, Any]:
    """Tables 1 and 2 (all turbulence levels) with the chapter's figures beside ours."""
    out: dict[str, Any] = {"trials": trials, "seed": seed, "policy": str(policy.folder)}
    for key, mission, chapter in (
        ("table1", missions[0], CHAPTER_TABLE1),
        ("table2", missions[1], CHAPTER_TABLE2),
    ):
        levels = {}
        for level in TURBULENCE_LEVELS:
            r = evaluate(
                policy,
                config,
                mission,
                turbulence=level,
                trials=trials,
                seed=seed,
                progress=progress,
                workers=workers,
                backend=backend,
                address=address,
            )
            ch = chapter[level] if len(chapter[level]) == len(mission.waypoints) else None
            r["chapter_per_goal"] = ch
            r["chapter_average"] = chapter_average(chapter, level)
            levels[str(level)] = r
        out[key] = {"mission": mission.name, "levels": levels}
    return out


def format_tables(result: dict[str, Any]) -> str:
    """Plain-text rendering: ours vs the chapter's, per goal and on average."""
    lines = []
    for key, title in (("table1", "Table 1"), ("table2", "Table 2")):
        t = result[key]
        lines.append(
            f"{title}: mission {t['mission']}, {result['trials']} trials per level "
            f"(ours / chapter, % within 100 ft | 200 ft)"
        )
        head = "Stage   " + "".join(
            f"| T{lv:<2} 100ft/ch.     200ft/ch.".ljust(27) for lv in TURBULENCE_LEVELS
        )
        lines.append(head)
        levels = t["levels"]
        n = len(levels["0"]["per_goal"])
        for i in range(n):
            cells = []
            for lv in TURBULENCE_LEVELS:
                r = levels[str(lv)]
                g = r["per_goal"][i]
                ch = r["chapter_per_goal"]
                c100 = f"{ch[i][0]:g}" if ch else "-"
                c200 = f"{ch[i][1]:g}" if ch else "-"
                cells.append(
                    f"| {g['pct_within_100ft']:5.1f}/{c100:<6} "
                    f"{g['pct_within_200ft']:5.1f}/{c200:<6}"
                )
            lines.append(f"Goal{i + 1:<4}" + "".join(cells))
        cells = []
        for lv in TURBULENCE_LEVELS:
            r = levels[str(lv)]
            a100, a200 = r["chapter_average"]
            cells.append(
                f"| {r['pct_within_100ft']:5.1f}/{a100:<6g} {r['pct_within_200ft']:5.1f}/{a200:<6g}"
            )
        lines.append("Aver.   " + "".join(cells))
        crashes = ", ".join(f"T{lv}: {levels[str(lv)]['crashes']}" for lv in TURBULENCE_LEVELS)
        lines.append(f"crashes {crashes}")
        lines.append("")
    return "\n".join(lines)


DEMO_TRIALS = 3


def demo_tables(out: Path, *, seed: int = 0, trials: int = DEMO_TRIALS) -> dict[str, Any]:
    """``make demo``'s flight part: the best shipped policy on Tables 1 and 2 with a few
    trials per level, printed beside the chapter's averages (``out/tables.json``)."""
    from pyrelrl import registry
    from pyrelrl.flight.evaluation import open_policy

    folder = registry.get("flight").default_policy()
    if folder is None:
        raise ConfigError("no shipped flight policy to show")
    policy, config = open_policy(folder)
    with policy:
        result = tables(
            policy,
            config,
            (builtin_mission("eight_goals"), builtin_mission("four_goals")),
            trials=trials,
            seed=seed,
            progress=True,
        )
    atomic_write_text(Path(out) / "tables.json", json.dumps(result, indent=1) + "\n")
    print(
        f"\nflight: shipped policy {folder.name}, {trials} trials per level "
        "(pyrelrl flight tables --trials 100 for the full tables)"
    )
    print(
        f"{'table':8}{'turbulence':>11}{'ours 100ft':>12}{'chapter':>9}"
        f"{'ours 200ft':>12}{'chapter':>9}{'crashes':>9}"
    )
    for key, title in (("table1", "Table 1"), ("table2", "Table 2")):
        for level, r in result[key]["levels"].items():
            c100, c200 = r["chapter_average"]
            print(
                f"{title:8}{level:>11}{r['pct_within_100ft']:>12.1f}{c100:>9.2f}"
                f"{r['pct_within_200ft']:>12.1f}{c200:>9.2f}{r['crashes']:>9}"
            )
    return result
