"""Bridge benchmark: "r-state + all applicable r-action instantiations" calls per second
through janus and pyswip in the same run, plus Q-updates per second. Writes JSON.

    scripts/run python benchmarks/bridge.py --out benchmarks/results/bridge.json
"""

from __future__ import annotations

import argparse
import json
import platform
import sys
import time
from pathlib import Path
from typing import Any

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from pyrelrl.core_cli import sampler_for  # noqa: E402
from pyrelrl.engine import Term, get_prolog, t  # noqa: E402
from pyrelrl.learn import Domain, QTable, RQLearning  # noqa: E402
from pyrelrl.paths import domain_dir  # noqa: E402


def rate(fn, seconds: float) -> float:
    """Calls per second of ``fn`` over about ``seconds`` (after a short warm-up)."""
    for _ in range(50):
        fn()
    n, t0 = 0, time.perf_counter()
    while True:
        for _ in range(100):
            fn()
        n += 100
        dt = time.perf_counter() - t0
        if dt >= seconds:
            return n / dt


def toy_cases(prolog) -> list[tuple[str, Domain, str, Any]]:
    """The toy grid with every r-action (36, no postconditions) and cloned postcondition
    r-actions (kind navp)."""
    d = Domain(ROOT / "tests" / "toy" / "rules.pl", prolog=prolog)
    d.all_r_actions("nav")
    for x in range(6):
        for y in range(6):
            for m in ("north", "south", "east", "west"):
                d.induce("navp", Term("grid", x, y, 3, 3, 6), Term("move", m))
    s = Term("grid", 1, 4, 3, 3, 6)
    return [("toy-nav-36", d, "nav", s), ("toy-navp-post", d, "navp", s)]


def domain_cases(prolog) -> list[tuple[str, Domain, str, Any]]:
    """A sampled state of each shipped domain whose policy folder exists."""
    cases = []
    for name in ("krk", "flight", "robot"):
        rules = domain_dir(name) / "rules.pl"
        sample = sampler_for(name)
        if not rules.exists() or sample is None:
            continue
        d = Domain(rules, prolog=prolog)
        policies = sorted((domain_dir(name) / "policies").glob("*/learned.pl"))
        if policies:
            prolog.consult(policies[0])
        for kind in d.kinds():
            states = sample(kind, 1, 0)
            if states:
                cases.append((f"{name}-{kind}", d, kind, states[0]))
    return cases


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--out", type=Path, default=ROOT / "benchmarks" / "results" / "bridge.json")
    ap.add_argument("--seconds", type=float, default=2.0)
    args = ap.parse_args()
    results: dict[str, Any] = {"python": platform.python_version(), "cases": {}}
    for backend in ("janus", "pyswip"):
        prolog = get_prolog(backend)
        results["cases"].setdefault("trivial-query", {})[backend] = rate(
            lambda p=prolog: p.query_once(t("true")), args.seconds
        )
        cases = toy_cases(prolog) + domain_cases(prolog)
        for name, d, kind, state in cases:
            r = rate(lambda d=d, k=kind, s=state: d.rstate_and_actions(k, s), args.seconds)
            _, app = d.rstate_and_actions(kind, state)
            row = results["cases"].setdefault(name, {})
            row[backend] = r
            row["applicable"] = len(app)
            row["instantiations"] = sum(len(v) for v in app.values())
    for row in results["cases"].values():
        row["janus_over_pyswip"] = row["janus"] / row["pyswip"]
    # Q-updates per second (pure Python, no Prolog)
    rng = np.random.default_rng(0)
    agent = RQLearning(q=QTable())
    states = [(Term("f", i % 50),) for i in range(1000)]
    ids = list(range(6))
    agent.start(states[0], ids, rng)
    i = 0

    def update() -> None:
        nonlocal i
        i += 1
        agent.step(-1.0, states[i % 1000], ids, False, rng)

    results["q_updates_per_s"] = rate(update, args.seconds)
    args.out.parent.mkdir(parents=True, exist_ok=True)
    from pyrelrl.fileio import atomic_write_text

    atomic_write_text(args.out, json.dumps(results, indent=2))
    for name, row in results["cases"].items():
        print(
            f"{name:18s} janus {row['janus']:9.0f}/s  pyswip {row['pyswip']:9.0f}/s  "
            f"ratio {row['janus_over_pyswip']:.2f}"
        )
    print(f"Q-updates {results['q_updates_per_s']:.0f}/s -> {args.out}")


if __name__ == "__main__":
    main()
