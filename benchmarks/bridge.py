"""Bridge benchmark: "r-state + all applicable r-action instantiations" calls per second
through janus and pyswip in the same run, plus Q-updates per second. Writes JSON.

    scripts/run python benchmarks/bridge.py --out benchmarks/results/bridge.json

``krk_index`` compares, on the same sampled 8x8 positions with the shipped policy's learned
r-actions and fallback.pl consulted and no cache, three paths giving the same answers (checked
on every sampled position): relrl's generic path (its signature index, through
``Domain.rstate_and_actions``; ``KRKDomain(fast=False)``, KRK's path before issue 24), KRK's
fast path (``domains/krk/fast.pl`` through ``KRKDomain``, the default), and a frozen copy of
an older fast path KRK once kept for itself (``benchmarks/baseline/krk_index.pl``).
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

from pyrelrl import registry  # noqa: E402
from pyrelrl.engine import Prolog, Term, Var, get_prolog, qualified, t, to_key  # noqa: E402
from pyrelrl.learn import Domain, QTable, RQLearning  # noqa: E402
from pyrelrl.paths import domain_dir  # noqa: E402

BASELINE_KRK_INDEX = ROOT / "benchmarks" / "baseline" / "krk_index.pl"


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


def sampler_for(name: str) -> Any | None:
    """The registered domain's state sampler ``(kind, n, seed) -> states``, if it has one."""
    spec = registry.get(name)
    return spec.sample_states if spec.has_sampler() else None


def toy_rules() -> Path:
    """The template grid world's rules (examples/gridworld/)."""
    return ROOT / "examples" / "gridworld" / "rules.pl"


def toy_cases(prolog) -> list[tuple[str, Domain, str, Any]]:
    """The toy grid with every r-action (36, no postconditions) and cloned postcondition
    r-actions (kind navp)."""
    d = Domain(toy_rules(), prolog=prolog)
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
    for name in registry.names():
        rules = registry.get(name).rules()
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


class FrozenKRKIndex:
    """The old ``KRKDomain.rstate_and_actions`` without its cache: the frozen index's
    ``fast_rstate_and_codes/3`` through the generic query path, moves decoded from their
    integer codes."""

    def __init__(self, prolog: Prolog) -> None:
        self.prolog = prolog
        prolog.consult(BASELINE_KRK_INDEX)
        self._codes: dict[int, Term] = {}
        self._rstates: dict[Any, Any] = {}

    def _move(self, code: int) -> Term:
        m = self._codes.get(code)
        if m is None:
            piece = "rook" if code >> 16 else "king"
            frm, to = (code >> 8) & 255, code & 255
            m = Term("move", piece, Term("sq", frm >> 4, frm & 15), Term("sq", to >> 4, to & 15))
            self._codes[code] = m
        return m

    def rstate_and_actions(self, state: Any) -> tuple[Any, dict[int, list[Any]]]:
        res = self.prolog.query_once(
            qualified("krk_index_baseline", t("fast_rstate_and_codes", state, Var("R"), Var("A")))
        )
        assert res is not None
        rs = to_key(res["R"])
        rs = self._rstates.setdefault(rs, rs)
        move = self._move
        return rs, {p.args[0]: [move(c) for c in p.args[1]] for p in res["A"]}


def krk_index_rates(prolog: Prolog, passes: int = 6, positions: int = 200) -> dict[str, Any]:
    """KRK calls per second, shipped policy + fallbacks, cache off: relrl's generic path,
    KRK's fast path and the frozen old fast path, alternating passes over the same positions
    (each path's best pass counts: other work on the machine only ever slows a pass down)."""
    from pyrelrl.krk.relational import KIND, fallback_path, krk_domain, sample_states

    def per_second(fn: Any, states: list[Any]) -> float:
        t0 = time.perf_counter()
        for s in states:
            fn(s)
        return len(states) / (time.perf_counter() - t0)

    with krk_domain(prolog=prolog, cache_size=0) as d:
        d.consult_extra(domain_dir("krk") / "policies" / "default" / "learned.pl")
        d.consult_extra(fallback_path())
        old = FrozenKRKIndex(prolog)
        states = sample_states(KIND, positions, 0)
        sizes = []

        def generic(s: Any) -> Any:
            d.fast = False
            return d.rstate_and_actions(KIND, s)

        def fast(s: Any) -> Any:
            d.fast = True
            return d.rstate_and_actions(KIND, s)

        for s in states:
            new = generic(s)
            assert old.rstate_and_actions(s) == new, s  # the same answers
            assert fast(s) == new, s
            sizes.append((len(new[1]), sum(len(v) for v in new[1].values())))
        runs: dict[str, list[float]] = {"new_generic": [], "old_fast": [], "krk_fast": []}
        for _ in range(passes):
            runs["new_generic"].append(per_second(generic, states))
            runs["old_fast"].append(per_second(old.rstate_and_actions, states))
            runs["krk_fast"].append(per_second(fast, states))
        d.reset_learned()
    row: dict[str, Any] = {k: max(v) for k, v in runs.items()}
    row["new_over_old"] = row["new_generic"] / row["old_fast"]
    row["krk_fast_over_generic"] = row["krk_fast"] / row["new_generic"]
    row["passes"] = {k: [round(x, 1) for x in v] for k, v in runs.items()}
    row["positions"] = positions
    row["mean_applicable"] = float(np.mean([a for a, _ in sizes]))
    row["mean_instantiations"] = float(np.mean([n for _, n in sizes]))
    return row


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
        for d in {id(c[1]): c[1] for c in cases}.values():
            d.close()  # one open Domain per module: the next backend shares the engine
        del cases
        results.setdefault("krk_index", {})[backend] = krk_index_rates(prolog)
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
    for backend, row in results["krk_index"].items():
        print(
            f"krk index {backend:7s} new generic {row['new_generic']:7.0f}/s  "
            f"old fast {row['old_fast']:7.0f}/s  new/old {row['new_over_old']:.2f}  "
            f"krk fast {row['krk_fast']:7.0f}/s  "
            f"krk fast/generic {row['krk_fast_over_generic']:.2f}"
        )
    print(f"Q-updates {results['q_updates_per_s']:.0f}/s -> {args.out}")


if __name__ == "__main__":
    main()
