"""Domain-independent commands: ``pyrelrl demo`` and ``pyrelrl check``."""

from __future__ import annotations

import argparse
import importlib
from collections import Counter
from pathlib import Path
from typing import Any

from pyrelrl.engine import FeatureError, get_prolog
from pyrelrl.learn import Domain


def register(sub: argparse._SubParsersAction) -> None:
    demo = sub.add_parser(
        "demo",
        help="short KRK training + evaluation, then the shipped "
        "flight policy beside the chapter's Tables 1 and 2",
    )
    demo.add_argument(
        "--out", type=Path, default=Path("runs/demo"), help="output folder (default: runs/demo)"
    )
    demo.add_argument("--seed", type=int, default=0)
    demo.add_argument(
        "--flight-trials",
        type=int,
        default=3,
        help="flights per turbulence level and mission (default 3)",
    )
    demo.set_defaults(func=cmd_demo)

    check = sub.add_parser(
        "check",
        help="load a rules file and check its r-states and r-actions",
        description="Load a domain's rules.pl (errors name file and line), list its kinds, "
        "features and r-actions, and, when the domain can sample states, count "
        "r-states, check that every feature has exactly one value and check the "
        "chapter's consistency condition for every r-action.",
    )
    check.add_argument("rules", type=Path, help="the domain's rules.pl")
    check.add_argument(
        "--learned",
        type=Path,
        action="append",
        default=[],
        help="learned r-action file(s) to consult as well",
    )
    check.add_argument(
        "--samples",
        type=int,
        default=2000,
        help="states to sample per kind (default 2000; 0 = no sampling)",
    )
    check.add_argument("--seed", type=int, default=0)
    check.add_argument("--backend", choices=["janus", "pyswip"], default=None)
    check.set_defaults(func=cmd_check)


def cmd_demo(args: argparse.Namespace) -> int:
    from pyrelrl.demo import run_demo

    run_demo(args.out, seed=args.seed, flight_trials=args.flight_trials)
    return 0


def sampler_for(module: str) -> Any | None:
    """``pyrelrl.<module>.relational.sample_states(kind, n, seed)`` if the domain has one."""
    try:
        rel = importlib.import_module(f"pyrelrl.{module}.relational")
    except ModuleNotFoundError:
        return None
    return getattr(rel, "sample_states", None)


def cmd_check(args: argparse.Namespace) -> int:
    prolog = get_prolog(args.backend)
    domain = Domain(args.rules, prolog=prolog)
    for extra in args.learned:
        prolog.consult(extra)
    print(f"{args.rules}: module {domain.module} loaded")
    sample = sampler_for(domain.module) if args.samples else None
    status = 0
    for kind in domain.kinds():
        ids = domain.r_action_ids(kind)
        print(f"kind {kind}: features {', '.join(domain.features(kind))}; {len(ids)} r-actions")
        if sample is None:
            continue
        states = sample(kind, args.samples, args.seed)
        rstates: Counter[Any] = Counter()
        bad = 0
        for state in states:
            try:
                rstates[domain.rstate(kind, state)] += 1
            except FeatureError as e:
                bad += 1
                if bad <= 5:
                    print(f"  feature problem: {e}")
        print(
            f"  {len(states)} sampled states -> {len(rstates)} r-states"
            + (f"; {bad} states without exactly one value per feature" if bad else "")
        )
        violations = domain.consistency(kind, states) if not bad else []
        for v in violations[:20]:
            print(
                f"  r-action {v.id} applies in {v.applicable} of {v.instances} sampled "
                f"instances of r-state {list(v.rstate)}"
            )
        if violations:
            print(
                f"  {len(violations)} consistency violations "
                f"(r-actions: {sorted({v.id for v in violations})})"
            )
        status = status or int(bool(bad or violations))
    return status
