"""``pyrelrl repl DOMAIN [--policy DIR]``: the SWI-Prolog toplevel on a domain's knowledge.

A real ``swipl`` process (this one is replaced by it): with ``--policy`` it consults the
policy folder's ``load.pl`` (relrl, the rules, the learned r-actions, the extra rules and
the Q-values, as a plain ``swipl load.pl`` would), without it relrl and the rules alone.
The domain's example queries (:meth:`pyrelrl.registry.DomainSpec.example_queries`) are
printed first.
"""

from __future__ import annotations

import argparse
import os
import shutil
import sys
from pathlib import Path

from pyrelrl import registry
from pyrelrl.errors import ConfigError, InputError


def load_files(spec: registry.DomainSpec, policy: Path | None) -> list[Path]:
    """What ``swipl`` consults: the policy's ``load.pl``, or relrl and the rules."""
    from pyrelrl.learn.policy import LOAD_FILE, read_meta
    from pyrelrl.paths import prolog_dir

    if policy is None:
        return [prolog_dir() / "relrl.pl", spec.rules()]
    meta = read_meta(policy)
    if meta.get("domain") != spec.name:
        raise ConfigError(f"a policy of domain {meta.get('domain')!r}, not {spec.name!r}", policy)
    load = policy / LOAD_FILE
    if not load.is_file():
        raise ConfigError(f"the policy folder lacks {LOAD_FILE}", policy)
    return [load]


def banner(spec: registry.DomainSpec, policy: Path | None) -> str:
    """The lines printed before the toplevel starts."""
    if policy is None:
        what = (
            f"relrl and the rules of {spec.name} ({spec.rules()}); no policy: only "
            "hand-written r-actions apply (give --policy DIR for learned ones and Q-values)"
        )
    else:
        what = f"the policy {policy} of {spec.name} (its load.pl)"
    lines = [f"pyrelrl repl: SWI-Prolog with {what}.", "Try:"]
    lines += [f"  ?- {q}" for q in spec.example_queries()]
    lines.append("(halt. or Ctrl-D leaves)")
    return "\n".join(lines)


def swipl_argv(files: list[Path]) -> list[str]:
    """The command line of the toplevel (quiet: the examples stay in view)."""
    swipl = shutil.which("swipl")
    if swipl is None:
        raise InputError("SWI-Prolog's swipl is not on PATH (scripts/run puts the project's first)")
    return [swipl, "-q", *map(str, files)]


def register(sub: argparse._SubParsersAction) -> None:
    repl = sub.add_parser(
        "repl",
        help="the SWI-Prolog toplevel with a domain's rules (and a policy) loaded",
        description="A real swipl: with --policy it consults the policy folder's load.pl "
        "(relrl, rules, learned r-actions, extra rules, Q-values), without it relrl and the "
        "rules alone; the domain's example queries are printed first.",
    )
    repl.add_argument("domain", nargs="?", help="a registered domain (default: the policy's)")
    repl.add_argument("--policy", type=Path, help="a policy folder (its load.pl)")
    repl.set_defaults(func=cmd_repl)


def cmd_repl(args: argparse.Namespace) -> int:
    from pyrelrl.learn.policy import read_meta

    name = args.domain
    if name is None:
        if args.policy is None:
            raise InputError("give a domain or --policy DIR")
        name = read_meta(args.policy).get("domain")
        if not isinstance(name, str):
            raise ConfigError("the policy names no domain", args.policy)
    spec = registry.get(name)
    argv = swipl_argv(load_files(spec, args.policy))
    print(banner(spec, args.policy), flush=True)
    sys.stderr.flush()
    os.execv(argv[0], argv)
    return 0  # not reached: execv replaces this process
