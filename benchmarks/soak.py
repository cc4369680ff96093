"""Soak: many "r-state + applicable r-actions" calls per backend in one process; resident
memory growth after warm-up and slowdown between the first and the last 10% of the calls.

    scripts/run python benchmarks/soak.py --calls 1000000 --out benchmarks/results/soak.json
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

from pyrelrl import registry  # noqa: E402
from pyrelrl.engine import Term, get_prolog  # noqa: E402
from pyrelrl.fileio import atomic_write_text  # noqa: E402
from pyrelrl.learn import Domain  # noqa: E402
from pyrelrl.paths import domain_dir  # noqa: E402


def rss_mb() -> float:
    with open("/proc/self/statm") as f:
        pages = int(f.read().split()[1])
    return pages * 4096 / 2**20


def workloads(prolog) -> list[tuple[str, Domain, str, list[Any]]]:
    """The toy grid plus sampled states of every shipped domain that can sample."""
    toy = Domain(ROOT / "examples" / "gridworld" / "rules.pl", prolog=prolog)
    toy.all_r_actions("nav")
    states = [Term("grid", x, y, 3, 2, 6) for x in range(6) for y in range(6)]
    out = [("toy", toy, "nav", states)]
    for name in registry.names():
        spec = registry.get(name)
        if not spec.has_sampler():
            continue
        sample, rules = spec.sample_states, spec.rules()
        d = Domain(rules, prolog=prolog)
        for learned in sorted((domain_dir(name) / "policies").glob("*/learned.pl"))[:1]:
            prolog.consult(learned)
        for kind in d.kinds():
            s = sample(kind, 200, 0)
            if s:
                out.append((name, d, kind, s))
    return out


def soak(backend: str, calls: int) -> dict[str, Any]:
    prolog = get_prolog(backend)
    loads = workloads(prolog)
    errors = 0
    timings: list[float] = []
    rss_start = None
    # whole rounds over the workloads, so that every timing chunk mixes them alike
    chunk = max(1, calls // 20 // len(loads)) * len(loads)
    for i in range(calls):
        name, d, kind, states = loads[i % len(loads)]
        if i == min(5000, calls // 10):
            rss_start = rss_mb()
        if i % chunk == 0:
            t0 = time.perf_counter()
        try:
            d.rstate_and_actions(kind, states[(i // len(loads)) % len(states)])
        except Exception:
            errors += 1
        if i % chunk == chunk - 1:
            timings.append((time.perf_counter() - t0) / chunk)
    tenth = max(1, len(timings) // 10)
    first = sum(timings[:tenth]) / tenth
    last = sum(timings[-tenth:]) / tenth
    return {
        "backend": backend,
        "calls": calls,
        "workloads": sorted({f"{n}-{k}" for n, _, k, _ in loads}),
        "errors": errors,
        "rss_start_mb": rss_start,
        "rss_end_mb": rss_mb(),
        "rss_growth_mb": rss_mb() - (rss_start or rss_mb()),
        "first_us": first * 1e6,
        "last_us": last * 1e6,
        "slowdown": last / first,
    }


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--calls", type=int, default=1_000_000, help="calls per backend")
    ap.add_argument("--out", type=Path, default=ROOT / "benchmarks" / "results" / "soak.json")
    args = ap.parse_args()
    runs = [soak(b, args.calls) for b in ("janus", "pyswip")]
    atomic_write_text(args.out, json.dumps({"runs": runs}, indent=2))
    for r in runs:
        print(
            f"{r['backend']:7s} {r['calls']} calls, {r['errors']} errors, "
            f"RSS +{r['rss_growth_mb']:.1f} MB, {r['first_us']:.0f} -> {r['last_us']:.0f} us "
            f"(x{r['slowdown']:.2f})"
        )


if __name__ == "__main__":
    main()
