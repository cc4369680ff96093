"""``pyrelrl flight ...``: record, train, evaluate, Tables 1-2, plots, compare runs, teach.

Also runnable on its own: ``python -m pyrelrl.flight.cli eval ...``.
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import sys
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import TYPE_CHECKING, Any

from pyrelrl.core_cli import add_set_option
from pyrelrl.errors import ConfigError, PyrelrlError
from pyrelrl.experiments.sweep import BACKENDS
from pyrelrl.fileio import atomic_write_text
from pyrelrl.flight.mission import Mission, mission_named
from pyrelrl.flight.pilots import PILOT_NAMES
from pyrelrl.flight.sim import AILERON_GAIN, AIRCRAFT, ELEVATOR_GAIN, MAX_TURBULENCE
from pyrelrl.flight.terms import RULE_SETS

if TYPE_CHECKING:
    from pyrelrl.learn import Policy, RunConfig

WORKERS_HELP = "fly the trials in N processes (same numbers as serial; default 1)"
POLICY_HELP = "policy folder (default: the shipped exp1_compact)"
BACKEND_HELP = "where --workers > 1 runs the trials: local processes or Ray (default processes)"
ADDRESS_HELP = "with --backend ray: the Ray cluster's address (default: start a local Ray)"


def _backend_options(sp: argparse.ArgumentParser) -> None:
    """``--backend`` and ``--address`` of the commands that run sweeps (docs/cluster.md)."""
    sp.add_argument("--backend", choices=BACKENDS, default="processes", help=BACKEND_HELP)
    sp.add_argument("--address", metavar="ADDR", default=None, help=ADDRESS_HELP)


def _mission(ref: str | None, default: str) -> Mission:
    return mission_named(default if ref is None else ref)


def _trained_mission(ref: str | None, policy: Policy, config: RunConfig) -> Mission:
    """``--mission``, else the mission the policy was trained on (Table 1's mission)."""
    if ref is not None:
        return _mission(ref, "eight_goals")
    from pyrelrl.flight.sections import mission_of

    return mission_of(config, policy.folder)


def _int_in(low: int, high: int | None = None) -> Callable[[str], int]:
    """An argparse type: an integer in low..high (no upper bound without ``high``)."""
    wanted = f"an integer in {low}..{high}" if high is not None else f"an integer >= {low}"

    def parse(text: str) -> int:
        try:
            v = int(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"expected {wanted}, not {text!r}") from None
        if v < low or (high is not None and v > high):
            raise argparse.ArgumentTypeError(f"expected {wanted}, not {v}")
        return v

    return parse


_turbulence = _int_in(0, MAX_TURBULENCE)
_positive = _int_in(1)
_count = _int_in(0)


def _write_json(path: str | None, data: Any) -> None:
    text = json.dumps(data, indent=1)
    if path:
        atomic_write_text(path, text + "\n")
    else:
        print(text)


def cmd_record(args: argparse.Namespace) -> int:
    from pyrelrl.flight.traces import record_flight, write_trace

    mission = _mission(args.mission, "eight_goals")
    if args.pilot in ("keyboard", "joystick"):
        from pyrelrl.flight.recorder import record_by_hand

        trace = record_by_hand(
            mission,
            turbulence=args.turbulence,
            seed=args.seed,
            joystick=args.pilot == "joystick",
            max_steps=args.max_steps,
        )
    else:
        trace = record_flight(
            mission, args.pilot, args.turbulence, args.seed, max_steps=args.max_steps
        )
    write_trace(args.out, trace)
    n = len(mission.waypoints)
    w100 = sum(g.within_100 for g in trace.goals)
    print(
        f"wrote {args.out}: {len(trace.frames)} frames, {w100}/{n} goals within 100 ft"
        + (f", crashed ({trace.crash_reason})" if trace.crashed else "")
    )
    return 0


def cmd_train(args: argparse.Namespace) -> int:
    """The one pipeline on a flight configuration; the flags are overrides of its keys."""
    from pyrelrl import registry
    from pyrelrl.flight.sections import check, mission_of
    from pyrelrl.learn.config import load_config, parse_override
    from pyrelrl.learn.pipeline import run

    spec = registry.get("flight")
    path = args.config or spec.default_config()
    if path is None:
        raise ConfigError("no --config and no domains/flight/train.toml")
    overrides = [parse_override(o) for o in args.overrides]
    if args.episodes is not None:
        overrides.append((("training", "episodes"), args.episodes))
    if args.seed is not None:
        overrides.append((("seed",), args.seed))
    if args.mission:
        mission = Path(args.mission).resolve()
        if not mission.is_file():
            raise ConfigError("mission file not found", mission)
        overrides.append((("environment", "mission"), str(mission)))
    config = load_config(path, lambda name: registry.get(name).schema(), overrides)
    if config.domain != spec.name:
        raise ConfigError(f"the configuration is for domain {config.domain!r}, not flight", path)
    check(config)
    mission_of(config)  # a missing mission is refused before the run folder is touched
    summary = run(spec, config, args.out, resume=args.resume, progress=not args.quiet)
    assert summary.policy is not None
    with summary.policy as policy:
        final = {k: len(policy.domain.r_action_ids(k)) for k in policy.kinds}
    prep, t = summary.prepare, summary.training
    print(
        f"{config.name}: r-actions {final} (cloned {prep.get('cloning', {}).get('induced', '-')}"
        f", exploration {prep.get('exploration', {}).get('induced', '-')}, by the teacher "
        f"during training {t['induced_by_teacher']}); {t['episodes']} flights; "
        f"{t['steps_per_second']} steps/s; policy in {args.out}"
    )
    return 0


def _policy(ref: str | None) -> tuple[Policy, RunConfig]:
    """A policy folder (default: the shipped one) and its configuration."""
    from pyrelrl import registry
    from pyrelrl.flight.evaluation import open_policy

    folder = Path(ref) if ref else registry.get("flight").default_policy()
    if folder is None:
        raise ConfigError("no --policy and no shipped flight policy")
    return open_policy(folder)


def cmd_eval(args: argparse.Namespace) -> int:
    from pyrelrl.flight.evaluation import evaluate

    policy, config = _policy(args.policy)
    mission = _trained_mission(args.mission, policy, config)
    with policy:
        result = evaluate(
            policy,
            config,
            mission,
            turbulence=args.turbulence,
            trials=args.trials,
            seed=args.seed,
            progress=not args.quiet,
            workers=args.workers,
            backend=args.backend,
            address=args.address,
        )
    _write_json(args.json, result)
    print(
        f"{mission.name} turbulence {args.turbulence}: {result['pct_within_100ft']}% within "
        f"100 ft, {result['pct_within_200ft']}% within 200 ft, {result['crashes']} crashes "
        f"in {args.trials} trials",
        file=sys.stderr,
    )
    return 0


def cmd_tables(args: argparse.Namespace) -> int:
    from pyrelrl.flight.tables import format_tables, tables

    policy, config = _policy(args.policy)
    missions = (
        _trained_mission(args.mission, policy, config),
        _mission(args.new_mission, "four_goals"),
    )
    with policy:
        result = tables(
            policy,
            config,
            missions,
            trials=args.trials,
            seed=args.seed,
            progress=not args.quiet,
            workers=args.workers,
            backend=args.backend,
            address=args.address,
        )
    text = format_tables(result)
    print(text)
    if args.json:
        atomic_write_text(args.json, json.dumps(result, indent=1) + "\n")
    if args.text:
        atomic_write_text(args.text, text + "\n")
    return 0


def cmd_plot(args: argparse.Namespace) -> int:
    from pyrelrl.flight.plots import plot_flights

    policy, config = _policy(args.policy)
    mission = _trained_mission(args.mission, policy, config)
    with policy:
        info = plot_flights(
            policy,
            config,
            mission,
            args.out,
            turbulence=args.turbulence,
            seed=args.seed,
            pilot=args.pilot,
        )
    print(f"wrote {info['png']}")
    return 0


def cmd_compare(args: argparse.Namespace) -> int:
    """Figures 4 and 5: several training runs side by side."""
    from pyrelrl.flight.compare import compare, summary_table

    result = compare(args.runs, args.out)
    print(summary_table(result["runs"]))
    print(
        f"wrote {Path(args.out).with_suffix('.json')} and .md"
        + (" and .png" if result["png"] else "")
    )
    return 0


def cmd_teach(args: argparse.Namespace) -> int:
    """Exploration mode with a person at the terminal as the teacher."""
    from pyrelrl.flight.env import FlightEnv
    from pyrelrl.flight.teachers import InteractiveTeacher
    from pyrelrl.flight.terms import rule_set, rules_path
    from pyrelrl.learn import Domain, explore

    mission = _mission(args.mission, "eight_goals")
    kinds = rule_set(args.rules)
    env = FlightEnv(mission, kinds, turbulence=args.turbulence)
    teacher = InteractiveTeacher(env, always=args.always)
    with Domain(rules_path(), learned=args.learned) as domain:
        report = explore(
            env, domain, teacher, seed=args.seed, patience=args.patience, max_episodes=args.flights
        )
    print(f"induced {report.induced} in {report.episodes} flights; clauses in {args.learned}")
    return 0


def cmd_ceiling(args: argparse.Namespace) -> int:
    """The best table policy over a rule set's r-states (cross-entropy search)."""
    from pyrelrl.flight.ceiling import CeilingSettings, search

    # The options are named after the settings' fields (step_size and floor keep defaults).
    names = {f.name for f in dataclasses.fields(CeilingSettings)}
    settings = CeilingSettings(**{k: v for k, v in vars(args).items() if k in names})
    result = search(
        settings,
        args.out,
        workers=args.workers,
        backend=args.backend,
        address=args.address,
        progress=not args.quiet,
    )
    last = result["history"][-1]
    print(
        f"{result['flights']} flights in {result['seconds']} s; last generation: best score "
        f"{last['best_score']}; the result on {settings.final_flights} fresh flights: "
        f"{100 * result['final']['w100']:.1f}% within 100 ft; "
        + (
            f"{args.out}/ceiling.json (one axis or a policy's r-actions: no policy folder)"
            if settings.helper or settings.within
            else f"policy folder {args.out} (score it: pyrelrl flight tables --policy {args.out})"
        )
    )
    return 0


TRAINED = "the mission the policy was trained on"


def register(subparsers: Any) -> None:
    """Add ``flight`` and its sub-commands to the ``pyrelrl`` command."""
    p = subparsers.add_parser("flight", help="learning to fly a JSBSim aircraft (chapter 1-5)")
    sub = p.add_subparsers(dest="flight_command", required=True, metavar="COMMAND")

    def flying(sp: argparse.ArgumentParser, default: str = "the shipped eight_goals") -> None:
        sp.add_argument(
            "--mission", metavar="FILE", help=f"mission TOML or shipped stem (default: {default})"
        )
        sp.add_argument("--seed", type=int, default=0)
        sp.add_argument("--quiet", action="store_true", help="no progress bar")

    r = sub.add_parser("record", help="record a trace with a scripted pilot or by hand")
    flying(r)
    r.add_argument("--pilot", default="pid", choices=[*PILOT_NAMES, "keyboard", "joystick"])
    r.add_argument("--turbulence", type=_turbulence, default=0)
    r.add_argument("--max-steps", type=_positive, default=None)
    r.add_argument("--out", required=True, metavar="FILE.jsonl")
    r.set_defaults(func=cmd_record)

    t = sub.add_parser(
        "train",
        help="train from a configuration (cloning, exploration, seeding, RL, export)",
        description="The one pipeline (pyrelrl train) on a flight configuration; --episodes, "
        "--mission and --seed override training.episodes, environment.mission and seed.",
    )
    t.add_argument("--config", type=Path, metavar="FILE", help="default: domains/flight/train.toml")
    t.add_argument("--out", required=True, metavar="DIR", help="run folder")
    t.add_argument("--episodes", type=_count, default=None, help="override training.episodes")
    t.add_argument("--mission", metavar="FILE", help="override environment.mission")
    t.add_argument("--seed", type=int, default=None, help="override the run's seed")
    add_set_option(t)
    t.add_argument("--resume", action="store_true", help="continue from the last checkpoint")
    t.add_argument("--quiet", action="store_true", help="no progress bar")
    t.set_defaults(func=cmd_train)

    e = sub.add_parser("eval", help="fly a policy N times and write JSON")
    flying(e, TRAINED)
    e.add_argument("--policy", metavar="DIR", help=POLICY_HELP)
    e.add_argument("--turbulence", type=_turbulence, default=10)
    e.add_argument("--trials", type=_positive, default=100)
    e.add_argument("--json", metavar="OUT", help="write the JSON here (default: stdout)")
    e.add_argument("--workers", type=_positive, default=1, help=WORKERS_HELP)
    _backend_options(e)
    e.set_defaults(func=cmd_eval)

    tb = sub.add_parser("tables", help="the chapter's Tables 1 and 2 beside ours")
    flying(tb, TRAINED)
    tb.add_argument("--new-mission", metavar="FILE", help="Table 2 mission (default four_goals)")
    tb.add_argument("--policy", metavar="DIR", help=POLICY_HELP)
    tb.add_argument("--trials", type=_positive, default=100)
    tb.add_argument("--json", metavar="OUT")
    tb.add_argument("--text", metavar="OUT")
    tb.add_argument("--workers", type=_positive, default=1, help=WORKERS_HELP)
    _backend_options(tb)
    tb.set_defaults(func=cmd_tables)

    pl = sub.add_parser("plot", help="expert trace vs learned policy (Figures 3 and 6)")
    flying(pl, TRAINED)
    pl.add_argument("--policy", metavar="DIR", help=POLICY_HELP)
    pl.add_argument("--turbulence", type=_turbulence, default=10)
    pl.add_argument("--pilot", default="pid", choices=PILOT_NAMES)
    pl.add_argument("--out", required=True, metavar="PNG")
    pl.set_defaults(func=cmd_plot)

    c = sub.add_parser("compare", help="learning curves of several runs (Figures 4 and 5)")
    c.add_argument("runs", nargs="+", metavar="DIR", help="folders written by `flight train`")
    c.add_argument("--out", required=True, metavar="PREFIX", help="writes PREFIX.json/.md/.png")
    c.set_defaults(func=cmd_compare)

    ce = sub.add_parser(
        "ceiling",
        help="the best table policy over a rule set's r-states (cross-entropy search)",
        description="Searches tables r-state -> stick label for both controllers directly "
        "(no learner) and writes the best as a policy folder with ceiling.json.",
    )
    flying(ce)
    ce.add_argument("--rules", default="chapter", choices=sorted(RULE_SETS))
    ce.add_argument("--turbulence", type=_turbulence, default=10)
    ce.add_argument("--aircraft", default="t6texan2", choices=sorted(AIRCRAFT))
    ce.add_argument("--control-hz", type=_positive, default=10, help="decisions per second")
    ce.add_argument("--aileron-gain", type=float, default=AILERON_GAIN, help="aileron per stick X")
    ce.add_argument(
        "--elevator-gain", type=float, default=ELEVATOR_GAIN, help="elevator per stick Y"
    )
    ce.add_argument("--helper", default="", choices=PILOT_NAMES, help="scripted pilot of one axis")
    ce.add_argument("--helped", default="", metavar="KIND", help="the kind --helper flies")
    ce.add_argument("--population", type=_positive, default=48, help="tables per generation")
    ce.add_argument("--elite", type=_positive, default=6, help="best tables kept")
    ce.add_argument("--generations", type=_positive, default=30)
    ce.add_argument("--flights", type=_positive, default=2, help="flights per table")
    ce.add_argument("--final-flights", type=_positive, default=20, help="check of the result")
    ce.add_argument("--within", metavar="DIR", help="search only this policy's r-actions")
    ce.add_argument(
        "--start-from", metavar="DIR", help="policy folder whose table starts the search"
    )
    ce.add_argument("--out", required=True, metavar="DIR", help="policy folder to write")
    ce.add_argument("--workers", type=_positive, default=1, help=WORKERS_HELP)
    _backend_options(ce)
    ce.set_defaults(func=cmd_ceiling, mission="eight_goals")

    te = sub.add_parser("teach", help="exploration mode with you as the teacher (terminal)")
    flying(te)
    te.add_argument("--rules", default="chapter", choices=sorted(RULE_SETS))
    te.add_argument(
        "--learned",
        required=True,
        metavar="FILE.pl",
        help="learned r-actions (read if present, extended)",
    )
    te.add_argument("--turbulence", type=_turbulence, default=10)
    te.add_argument("--flights", type=_positive, default=5)
    te.add_argument("--patience", type=_positive, default=20)
    te.add_argument("--always", action="store_true", help="ask on every step")
    te.set_defaults(func=cmd_teach)


def main(argv: Sequence[str] | None = None) -> int:
    """Stand-alone entry point (``python -m pyrelrl.flight.cli``)."""
    parser = argparse.ArgumentParser(prog="pyrelrl")
    register(parser.add_subparsers(dest="command", required=True))
    args = parser.parse_args(["flight", *(argv if argv is not None else sys.argv[1:])])
    try:
        return int(args.func(args) or 0)
    except PyrelrlError as exc:
        print(f"pyrelrl: error: {exc}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
