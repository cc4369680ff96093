"""``make demo``: a short KRK training and evaluation, then the shipped flight policy on the
chapter's Tables 1 and 2 (a few trials per turbulence level) beside the chapter's figures."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

from pyrelrl.fileio import atomic_write_text

# The best shipped flight policy; `pyrelrl flight tables` gives the full 100-trial tables.
FLIGHT_POLICY = "exp1_compact"


def run_demo(out: Path, *, seed: int = 0, flight_trials: int = 3) -> dict[str, Any]:
    """Run both parts; write ``demo.json`` into ``out`` and print the tables."""
    from pyrelrl.krk.demo import run_demo as run_krk

    krk = run_krk(out / "krk", seed=seed)
    flight = flight_tables(flight_trials, seed)
    summary = {"krk": krk, "flight": flight}
    atomic_write_text(out / "demo.json", json.dumps(summary, indent=1, default=str))
    print(f"\nwritten: {out / 'demo.json'}")
    return summary


def flight_tables(trials: int, seed: int) -> dict[str, Any]:
    """Average % of windows passed within 100 / 200 ft, ours beside the chapter's."""
    from pyrelrl.flight.evaluate import load_policy, shipped_policy_dir, tables
    from pyrelrl.flight.mission import builtin_mission

    policy = load_policy(shipped_policy_dir(FLIGHT_POLICY))
    result = tables(
        policy,
        (builtin_mission("eight_goals"), builtin_mission("four_goals")),
        trials=trials,
        seed=seed,
        progress=True,
    )
    print(
        f"\nflight: shipped policy {FLIGHT_POLICY}, {trials} trials per level "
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
