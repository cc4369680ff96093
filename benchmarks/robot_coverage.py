"""How far r-states seen on the training map reach on maps 2-3: the ceiling of any policy
whose r-actions are cloned or taught on map1 alone. Writes JSON.

    scripts/run python benchmarks/robot_coverage.py --laps 5 \
        --out benchmarks/results/robot_coverage.json

A cloned or taught r-action has its frame's whole r-state as preconditions (Algorithm 2), so
on a new map it applies only in r-states that occurred on map1. For each kind, map1 is driven
by the four scripted drivers on every task of the kind, lap after lap (lap ``k``, task ``i``:
noise seed ``1000 k + i``), and the r-states met are pooled. Then the planner expert drives
every task of maps 2 and 3 once (noise seed = task index, as the evaluation) and each of its
decisions counts as covered when its r-state is in the pool. ``1 - coverage`` estimates the
share of decisions at which a policy that drives the expert's route meets an r-state without
an r-action: the teacher's share with a teacher, a failed run without one. Rows are given
after every lap, so that the curve shows whether more map1 driving would close the gap.
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path
from typing import Any

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from pyrelrl.fileio import atomic_write_text  # noqa: E402
from pyrelrl.progress import Progress  # noqa: E402
from pyrelrl.robot.evaluation import kind_tasks  # noqa: E402
from pyrelrl.robot.maps import load_map  # noqa: E402
from pyrelrl.robot.recording import TRACE_DRIVERS, trace_states  # noqa: E402
from pyrelrl.robot.spec import SPEC  # noqa: E402
from pyrelrl.robot.traces import record_task  # noqa: E402

KINDS = ("chapter_navigate", "chapter_follow", "navigate", "follow")


def rstates_of(domain: Any, kind: str, robot_map: Any, task: int, driver: str, seed: int) -> list:
    """The r-state of every decision of one scripted run."""
    trace, _ = record_task(robot_map, task, driver, seed=seed)
    states = trace_states(trace, robot_map, driver)
    return [domain.rstate(kind, term) for term in states.terms]


def coverage(domain: Any, kind: str, laps: int, progress: bool) -> dict[str, Any]:
    map1 = load_map("map1")
    new = {name: load_map(name) for name in ("map2", "map3")}
    # The expert's decisions on the new maps, once.
    tests = {
        name: [rstates_of(domain, kind, m, i, "planner", seed=i) for i in kind_tasks(m, kind)]
        for name, m in new.items()
    }
    seen: set = set()
    frames = 0
    rows = []
    ids = kind_tasks(map1, kind)
    bar = Progress(laps * len(ids) * len(TRACE_DRIVERS), f"map1 {kind}", enabled=progress)
    for lap in range(laps):
        for i in ids:
            for driver in TRACE_DRIVERS:
                rs = rstates_of(domain, kind, map1, i, driver, seed=1000 * lap + i)
                seen.update(rs)
                frames += len(rs)
                bar.update(1)
        row: dict[str, Any] = {"laps": lap + 1, "map1_frames": frames, "map1_rstates": len(seen)}
        for name, runs in tests.items():
            decisions = [s for run in runs for s in run]
            distinct = set(decisions)
            row[name] = {
                "decisions": len(decisions),
                "covered": round(sum(s in seen for s in decisions) / len(decisions), 4),
                "rstates": len(distinct),
                "rstates_covered": round(len(distinct & seen) / len(distinct), 4),
            }
        rows.append(row)
    bar.close()
    return {"kind": kind, "rows": rows}


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--laps", type=int, default=5, help="map1 laps (4 drivers x every task)")
    ap.add_argument("--kinds", nargs="+", default=list(KINDS), choices=KINDS)
    ap.add_argument("--out", type=Path, default=Path("robot_coverage.json"))
    ap.add_argument("--no-progress", action="store_true")
    args = ap.parse_args()
    start = time.process_time()
    results = []
    with SPEC.make_domain() as domain:
        for kind in args.kinds:
            results.append(coverage(domain, kind, args.laps, not args.no_progress))
            last = results[-1]["rows"][-1]
            print(
                f"{kind}: {last['map1_rstates']} r-states in {last['map1_frames']} map1 frames;"
                f" expert decisions covered on map2 {last['map2']['covered']:.1%},"
                f" map3 {last['map3']['covered']:.1%}"
            )
    out = {
        "command": f"scripts/run python benchmarks/robot_coverage.py --laps {args.laps}",
        "drivers": list(TRACE_DRIVERS),
        "cpu_s": round(time.process_time() - start, 1),
        "results": results,
    }
    atomic_write_text(args.out, json.dumps(out, indent=1))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
