"""``pyrelrl explain`` (a policy as a decision list, its aliasing report) and ``pyrelrl
model`` (a policy folder's ``model.pl``, estimated from its episodes and traces)."""

from __future__ import annotations

import argparse
import json
from pathlib import Path

from pyrelrl.errors import InputError
from pyrelrl.fileio import atomic_write_text


def register(sub: argparse._SubParsersAction) -> None:
    ex = sub.add_parser(
        "explain",
        help="a policy folder as a decision list, one entry per r-state",
        description="Per r-state, most visited first: its relations, the chosen r-action's "
        "clause and where it was induced, the Q-values and visits of the alternatives, and "
        "the r-states it leads to by the folder's model.pl (pyrelrl model writes one). "
        "--aliasing adds the r-states whose instances the chosen r-action takes to "
        "different returns.",
    )
    ex.add_argument("--policy", type=Path, required=True, help="policy or run folder")
    ex.add_argument("--kind", action="append", default=[], help="only this kind (repeatable)")
    ex.add_argument("--format", choices=["md", "pl"], default="md")
    ex.add_argument("--top", type=int, default=None, help="only the N most visited r-states")
    ex.add_argument("--aliasing", action="store_true", help="add the aliasing report (md)")
    ex.add_argument("--out", type=Path, help="write here instead of stdout")
    ex.set_defaults(func=cmd_explain)

    mo = sub.add_parser(
        "model",
        help="estimate a policy folder's r-MDP into its model.pl",
        description="Counts r-transitions and rewards from greedy episodes of the folder's "
        "policy in its training environment (config.toml) and from the traces its "
        "configuration reads; writes model.pl, records how in policy.json and makes "
        "load.pl consult it.",
    )
    mo.add_argument("--policy", type=Path, required=True, help="policy or run folder")
    mo.add_argument("--episodes", type=int, default=100)
    mo.add_argument("--seed", type=int, default=0)
    mo.add_argument(
        "--no-demonstrations", action="store_true", help="count the policy's episodes only"
    )
    mo.add_argument("--quiet", action="store_true")
    mo.set_defaults(func=cmd_model)


def cmd_explain(args: argparse.Namespace) -> int:
    from pyrelrl.explain import Explainer, markdown, prolog_text
    from pyrelrl.learn.policy import Policy

    if args.top is not None and args.top < 1:
        raise InputError(f"--top must be positive, got {args.top}")
    with Policy.load(args.policy) as policy:
        kinds = args.kind or list(policy.kinds)
        unknown = [k for k in kinds if k not in policy.tables]
        if unknown:
            raise InputError(
                f"the policy has no kind {', '.join(unknown)} (it has {', '.join(policy.kinds)})"
            )
        ex = Explainer(policy)
        if args.format == "md":
            text = markdown(ex, kinds, top=args.top, aliasing=args.aliasing)
        else:
            text = prolog_text(ex, kinds, top=args.top)
    if args.out is not None:
        atomic_write_text(args.out, text)
    else:
        print(text, end="")
    return 0


def cmd_model(args: argparse.Namespace) -> int:
    from pyrelrl.learn.estimate import estimate_folder

    if args.episodes < 0:
        raise InputError(f"--episodes must not be negative, got {args.episodes}")
    record = estimate_folder(
        args.policy,
        episodes=args.episodes,
        seed=args.seed,
        demonstrations=not args.no_demonstrations,
        progress=not args.quiet,
    )
    print(json.dumps(record, indent=1))
    return 0
