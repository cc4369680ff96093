"""Domain-independent commands: ``domains``, ``train``, ``sweep``, ``eval``, ``check``, ``demo``,
``repl`` (:mod:`pyrelrl.repl`), ``plot`` (:mod:`pyrelrl.plots`), and ``explain`` / ``model``
(registered from :mod:`pyrelrl.explain_cli`).

Each works for every registered domain (see :mod:`pyrelrl.registry`); the domains' own
command groups (``pyrelrl krk ...``) come from their registry entries.
"""

from __future__ import annotations

import argparse
import json
import sys
from collections import Counter
from pathlib import Path
from typing import Any

from pyrelrl import registry
from pyrelrl.errors import ConfigError, InputError
from pyrelrl.experiments.sweep import BACKENDS
from pyrelrl.fileio import atomic_write_text


def add_set_option(
    parser: argparse.ArgumentParser,
    help: str = "override a configuration key (TOML value syntax); repeatable",
) -> None:
    """``--set SECTION.KEY=VALUE`` (into ``args.overrides``), for every command that reads a
    training configuration."""
    parser.add_argument(
        "--set",
        dest="overrides",
        action="append",
        default=[],
        metavar="SECTION.KEY=VALUE",
        help=help,
    )


def register(sub: argparse._SubParsersAction) -> None:
    d = sub.add_parser("domains", help="list the registered domains")
    d.set_defaults(func=cmd_domains)

    tr = sub.add_parser(
        "train",
        help="train a domain from a TOML configuration into a run folder",
        description="Demonstrations -> cloning -> exploration -> seeding -> RL -> export, "
        "as the configuration says (docs/core-api.md). The run folder gets config.toml, "
        "metrics.jsonl, checkpoints/ and the exported policy.",
    )
    tr.add_argument("domain", nargs="?", help="a registered domain (default: the config's)")
    tr.add_argument("--config", type=Path, help="training TOML (default: the domain's own)")
    tr.add_argument("--out", type=Path, required=True, help="run folder")
    add_set_option(tr)
    tr.add_argument("--resume", action="store_true", help="continue the newest checkpoint")
    tr.add_argument("--quiet", action="store_true", help="no progress bars")
    tr.add_argument(
        "--tensorboard",
        type=Path,
        metavar="DIR",
        help="also log every metrics row to TensorBoard event files in DIR (extra: tensorboard)",
    )
    tr.set_defaults(func=cmd_train)

    ev = sub.add_parser("eval", help="greedy evaluation of a policy folder")
    ev.add_argument("domain", nargs="?", help="a registered domain (default: the policy's)")
    ev.add_argument("--policy", type=Path, help="policy folder (default: the domain's shipped)")
    ev.add_argument("--episodes", type=int, default=100)
    ev.add_argument("--seed", type=int, default=0)
    add_set_option(ev, "override a key of the policy's config.toml (e.g. environment.size=10)")
    ev.add_argument("--json", type=Path, help="write the figures here")
    ev.add_argument("--quiet", action="store_true")
    ev.set_defaults(func=cmd_eval)

    sw = sub.add_parser(
        "sweep",
        help="train configurations x seeds in parallel (local processes or a Ray cluster)",
        description="One training run per configuration and seed, each as `pyrelrl train` "
        "would run it, as trials of a crash-proof sweep: run it again after a crash and "
        "only the unfinished runs run. Every run's folder (policy, learned.pl, "
        "metrics.jsonl, config.toml) is written by this process into OUT/<config>-seed<S>/, "
        "so Ray workers need no shared disk (docs/cluster.md).",
    )
    sw.add_argument("configs", nargs="+", type=Path, help="training TOML files")
    sw.add_argument("--seeds", type=int, nargs="+", default=[0], help="seeds (default 0)")
    sw.add_argument("--out", type=Path, required=True, help="folder of the run folders")
    add_set_option(sw, "override a key of every configuration (TOML value syntax)")
    sw.add_argument("--workers", type=int, default=2, help="parallel runs (default 2)")
    sw.add_argument("--backend", choices=BACKENDS, default="processes")
    sw.add_argument(
        "--address", metavar="ADDR", help="with --backend ray: the cluster (default: local Ray)"
    )
    sw.add_argument("--quiet", action="store_true", help="no progress bar")
    sw.set_defaults(func=cmd_sweep)

    demo = sub.add_parser(
        "demo", help="short training and evaluation of every domain that has a demo part"
    )
    demo.add_argument("--out", type=Path, default=Path("runs/demo"))
    demo.add_argument("--seed", type=int, default=0)
    demo.add_argument("--only", action="append", default=[], help="run only these domains")
    demo.set_defaults(func=cmd_demo)

    check = sub.add_parser(
        "check",
        help="load a domain's rules and check its r-states and r-actions",
        description="Load a domain's rules (every error with its file and line), list its "
        "kinds, features and r-actions, and, when the domain can sample states, count "
        "r-states, check that every feature has exactly one value, report r-states no "
        "r-action covers and check the chapter's consistency condition for every r-action.",
    )
    check.add_argument("target", help="a registered domain's name, or a rules .pl file")
    check.add_argument(
        "--learned",
        type=Path,
        action="append",
        default=[],
        help="learned r-action file(s) to consult as well",
    )
    check.add_argument("--policy", type=Path, help="also load a policy folder's r-actions")
    check.add_argument(
        "--samples",
        type=int,
        default=2000,
        help="states to sample per kind (default 2000; 0 = no sampling)",
    )
    check.add_argument(
        "--sampler",
        metavar="DOMAIN",
        help="sample states with this registered domain (for an edited copy of its rules)",
    )
    check.add_argument("--seed", type=int, default=0)
    check.add_argument("--backend", choices=["janus", "pyswip"], default=None)
    check.set_defaults(func=cmd_check)

    from pyrelrl import plots, repl

    repl.register(sub)
    plots.register(sub)
    register_explain(sub)


def register_explain(sub: argparse._SubParsersAction) -> None:
    """``pyrelrl explain`` and ``pyrelrl model`` (:mod:`pyrelrl.explain_cli`)."""
    from pyrelrl import explain_cli

    explain_cli.register(sub)


def cmd_domains(args: argparse.Namespace) -> int:
    for name in registry.names():
        spec = registry.get(name)
        config = spec.default_config()
        policy = spec.default_policy()
        print(f"{name}: {spec.description}")
        print(f"  rules   {spec.rules()}")
        print(f"  config  {config if config else '-'}")
        print(f"  policy  {policy if policy else '-'}")
        print(f"  sampler {'yes' if spec.has_sampler() else 'no'}")
    return 0


def _load_config(domain: str | None, path: Path | None, overrides: list[str]) -> Any:
    from pyrelrl.learn.config import load_config, parse_override

    if path is None:
        if domain is None:
            raise InputError("give a domain or --config FILE")
        path = registry.get(domain).default_config()
        if path is None:
            raise ConfigError(f"domain {domain} ships no default configuration; give --config")
    config = load_config(
        path, lambda name: registry.get(name).schema(), [parse_override(o) for o in overrides]
    )
    if domain is not None and config.domain != domain:
        raise ConfigError(
            f"the configuration is for domain {config.domain!r}, not {domain!r}", path
        )
    return config


def cmd_train(args: argparse.Namespace) -> int:
    from pyrelrl.learn.pipeline import run

    config = _load_config(args.domain, args.config, args.overrides)
    log = None
    if args.tensorboard is not None:
        from pyrelrl.tensorboard_log import TensorboardLog

        log = TensorboardLog(args.tensorboard)
    try:
        summary = run(
            registry.get(config.domain),
            config,
            args.out,
            resume=args.resume,
            progress=not args.quiet,
            on_row=log,
        )
    finally:
        if log is not None:
            log.close()
    t = summary.training
    policy = summary.policy
    assert policy is not None
    counts = {k: len(policy.domain.r_action_ids(k)) for k in policy.kinds}
    policy.close()
    print(
        f"{config.domain} {config.name}: {t['episodes']} episodes "
        f"(resumed from {t['resumed_from']}), r-actions {counts} "
        f"({t['induced_by_teacher']} induced by the teacher during training); "
        f"policy in {args.out}"
    )
    return 0


def cmd_sweep(args: argparse.Namespace) -> int:
    from pyrelrl.experiments.sweep import run_sweep, write_run_files

    if args.workers < 1:
        raise InputError("--workers must be at least 1")
    trials = []
    for path in args.configs:
        for seed in args.seeds:
            overrides = [*args.overrides, f"seed={seed}"]
            _load_config(None, path, overrides)  # every error before the first run starts
            trials.append(
                {
                    "id": f"{path.stem}-seed{seed}",
                    "config": str(path.resolve()),
                    "overrides": overrides,
                }
            )
    results = run_sweep(
        "pyrelrl.experiments.sweep:train_trial",
        trials,
        args.out / "trials",
        workers=args.workers,
        progress=not args.quiet,
        backend=args.backend,
        address=args.address,
    )
    for trial in trials:
        result = results[trial["id"]]
        folder = write_run_files(result, args.out / trial["id"])
        print(f"{trial['id']}: {result['training']['episodes']} episodes -> {folder}")
    return 0


def cmd_eval(args: argparse.Namespace) -> int:
    from pyrelrl.learn.config import CONFIG_FILE
    from pyrelrl.learn.policy import Policy, read_meta

    folder = args.policy
    if folder is None:
        if args.domain is None:
            raise InputError("give a domain or --policy DIR")
        folder = registry.get(args.domain).default_policy()
        if folder is None:
            raise ConfigError(f"domain {args.domain} ships no default policy; give --policy")
    meta = read_meta(folder)
    name = args.domain or meta.get("domain")
    if not isinstance(name, str):
        raise ConfigError("the policy names no domain", folder)
    config = _load_config(name, folder / CONFIG_FILE, args.overrides)
    if args.episodes < 1:
        raise InputError(f"--episodes must be positive, got {args.episodes}")
    with Policy.load(folder) as policy:
        figures = registry.get(name).evaluate(
            policy, config, episodes=args.episodes, seed=args.seed, progress=not args.quiet
        )
    data = {
        "domain": name,
        "policy": str(folder),
        "seed": args.seed,
        "overrides": list(args.overrides),
        **figures,
    }
    text = json.dumps(data, indent=1, default=str)
    if args.json is not None:
        atomic_write_text(args.json, text + "\n")
    print(text)
    return 0


def cmd_demo(args: argparse.Namespace) -> int:
    from pyrelrl.demo import run_demo

    run_demo(args.out, seed=args.seed, only=args.only)
    return 0


def cmd_check(args: argparse.Namespace) -> int:
    from pyrelrl.engine import FeatureError, PrologLoadError, get_prolog
    from pyrelrl.learn.domain import Domain
    from pyrelrl.learn.policy import read_meta

    target = Path(args.target)
    if target.suffix == ".pl" or target.exists():
        rules, spec = target, registry.for_rules(target)
    else:
        spec = registry.get(args.target)
        rules = spec.rules()
    if args.sampler is not None:
        spec = registry.get(args.sampler)
    prolog = get_prolog(args.backend)
    extra = list(args.learned)
    if args.policy is not None:
        meta = read_meta(args.policy)
        extra += [args.policy / meta["learned"], *(args.policy / e for e in meta["extra_rules"])]
    try:
        domain = Domain(rules, prolog=prolog)
        for path in extra:
            domain.consult_extra(path)
    except PrologLoadError as e:
        for text in e.errors:
            print(text.strip(), file=sys.stderr)
        print(f"{len(e.errors)} problem(s) loading {e.path or rules}", file=sys.stderr)
        return 2
    with domain:
        print(f"{rules}: module {domain.module} loaded")
        if spec is None or args.samples == 0:
            why = (
                "sampling off (--samples 0)"
                if args.samples == 0
                else ("no registered domain has this rules file, so no states can be sampled")
            )
            print(f"  {why}: only the declarations were checked")
        status = 0
        for kind in domain.kinds():
            ids = domain.r_action_ids(kind)
            print(f"kind {kind}: features {', '.join(domain.features(kind))}; {len(ids)} r-actions")
            if spec is None or args.samples == 0:
                continue
            states = spec.sample_states(kind, args.samples, args.seed)
            if states is None:
                print(f"  domain {spec.name} has no state sampler: nothing sampled")
                continue
            if not states:
                print(f"  domain {spec.name} samples no states of kind {kind}")
                continue
            status |= _check_kind(domain, kind, states, FeatureError)
    return status


def _check_kind(domain: Any, kind: str, states: list[Any], feature_error: type) -> int:
    rstates: Counter[Any] = Counter()
    uncovered: Counter[Any] = Counter()
    bad = 0
    for state in states:
        try:
            rs, app = domain.rstate_and_actions(kind, state)
        except feature_error as e:
            bad += 1
            if bad <= 5:
                print(f"  feature problem: {e}")
            continue
        rstates[rs] += 1
        if not app:
            uncovered[rs] += 1
    print(
        f"  {len(states)} sampled states -> {len(rstates)} r-states"
        + (f"; {bad} states without exactly one value per feature" if bad else "")
    )
    if uncovered:
        print(
            f"  {len(uncovered)} r-states ({sum(uncovered.values())} sampled states) have no "
            "applicable r-action, most frequent first:"
        )
        for rs, n in uncovered.most_common(5):
            print(f"    {n:5d}  {list(rs)}")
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
    elif not bad:
        print("  consistency: every r-action applies in all or none of an r-state's samples")
    return int(bool(bad or violations))
