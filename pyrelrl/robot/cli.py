"""``pyrelrl robot record | train | eval | experiments``.

``train`` and ``eval`` read a training TOML (``domains/robot/train.toml``, ``train_follow.toml``
for ``--task follow``, or a policy folder's ``config.toml``); their flags only override its
keys, as ``--set section.key=value`` does.
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path
from typing import TYPE_CHECKING, Any

from pyrelrl.core_cli import add_set_option
from pyrelrl.errors import ConfigError
from pyrelrl.experiments.sweep import BACKENDS
from pyrelrl.fileio import atomic_write_text

if TYPE_CHECKING:
    from pyrelrl.learn.config import RunConfig

CONFIGS = {"navigate": "train.toml", "follow": "train_follow.toml"}
TEACHERS = ("scripted", "none", "keyboard", "joystick")  # pyrelrl.robot.teaching.TEACHERS


def register(sub: argparse._SubParsersAction) -> None:
    robot = sub.add_parser("robot", help="mobile robot: navigation and following (pymunk)")
    rsub = robot.add_subparsers(dest="robot_command", required=True, metavar="COMMAND")

    rec = rsub.add_parser("record", help="record traces with the scripted drivers or by hand")
    rec.add_argument("--map", default="map1", help="map file or shipped name (default map1)")
    rec.add_argument("--task", choices=["navigate", "follow"], required=True)
    rec.add_argument("--n", type=int, default=15, help="number of traces (default 15)")
    rec.add_argument("--out", type=Path, required=True, help="folder for the .jsonl traces")
    rec.add_argument(
        "--driver",
        choices=["scripted", "keyboard", "joystick"],
        default="scripted",
        help="scripted drivers (default) or drive one task yourself (needs pygame-ce)",
    )
    rec.add_argument(
        "--task-index",
        type=int,
        default=None,
        help="by hand: which task of the map (default: first)",
    )
    rec.set_defaults(func=cmd_record)

    tr = rsub.add_parser(
        "train",
        help="BC + Q seeding + rQ-learning + LWR registers, from a training TOML",
        description="The pipeline of pyrelrl train robot; each flag overrides one key of the "
        "configuration (default: domains/robot/train.toml, or train_follow.toml with "
        "--task follow).",
    )
    tr.add_argument("--config", type=Path, default=None, help="training TOML")
    tr.add_argument("--out", type=Path, required=True, help="run folder (the policy at the end)")
    tr.add_argument("--task", choices=["navigate", "follow"], help="environment.kind's task")
    tr.add_argument(
        "--features",
        choices=["extended", "chapter"],
        help="extended (route point, free range ahead) or the chapter's relations",
    )
    tr.add_argument("--map", help="environment.map: a shipped name or a map file")
    tr.add_argument("--traces", type=Path, help="demonstrations.files: a folder of traces")
    tr.add_argument("--episodes", type=int, help="training.episodes")
    tr.add_argument("--seed", type=int, help="seed")
    tr.add_argument("--checkpoint-every", type=int, help="training.checkpoint_every")
    tr.add_argument(
        "--lwr-speed-power",
        type=float,
        help="lwr.speed_power: weigh LWR registers by their trace's speed to this power "
        "(1: by route covered; above 1 the faster demonstrations count more)",
    )
    add_set_option(tr)
    tr.add_argument("--resume", action="store_true", help="continue from the newest checkpoint")
    tr.add_argument("--no-progress", action="store_true")
    tr.set_defaults(func=cmd_train)

    ev = rsub.add_parser(
        "eval",
        help="run every task of a kind in a map with a policy",
        description="Each flag overrides one key of the policy's config.toml ([evaluation]).",
    )
    ev.add_argument("--policy", type=Path, default=None, help="policy folder (default: shipped)")
    ev.add_argument("--map", help="evaluation.map (default: the policy's training map)")
    ev.add_argument("--task", choices=["navigate", "follow"], help="check the policy's task")
    ev.add_argument(
        "--mode", choices=["discrete", "continuous", "triangulated"], help="evaluation.mode"
    )
    ev.add_argument("--tasks", type=int, nargs="*", default=None, help="evaluation.tasks")
    ev.add_argument("--max-steps", type=int, help="evaluation.max_steps")
    ev.add_argument("--runs", type=int, default=None, help="runs (default: each task once)")
    ev.add_argument(
        "--seed",
        type=int,
        default=0,
        help="run j of task i has noise seed i + 1000 * (seed + lap); default 0 (the chapter's)",
    )
    ev.add_argument(
        "--teacher",
        choices=list(TEACHERS),
        default="scripted",
        help="who answers where no r-action applies: the scripted route teacher (default), "
        "you at the keyboard or joystick (needs pygame-ce), or none (the run fails there)",
    )
    ev.add_argument(
        "--store",
        action="store_true",
        help="keep each answer as a new r-action in the policy folder's learned.pl (the "
        "chapter's robot learning from its user)",
    )
    add_set_option(ev)
    ev.add_argument("--json", type=Path, default=None, help="write the results here")
    ev.set_defaults(func=cmd_eval)

    ex = rsub.add_parser(
        "experiments",
        help="the chapter's 120 experiments, table and plots",
        description="Every map x policy (one trial each: the planner expert's runs and the "
        "policy in every mode); with --workers N or --backend ray the trials run in parallel "
        "and the outputs are the serial run's (docs/cluster.md).",
    )
    ex.add_argument("--out", type=Path, default=Path("runs/robot_experiments"))
    ex.add_argument("--navigate-policy", type=Path, default=None)
    ex.add_argument("--follow-policy", type=Path, default=None)
    ex.add_argument("--no-plots", action="store_true")
    ex.add_argument(
        "--maps",
        nargs="+",
        default=None,
        metavar="MAP",
        help="shipped map names or map files (default: map1 map2 map3)",
    )
    ex.add_argument(
        "--tasks",
        type=_positive,
        default=None,
        metavar="N",
        help="only the first N tasks of each kind on each map (a quick run; default all)",
    )
    ex.add_argument(
        "--workers",
        type=_positive,
        default=1,
        metavar="N",
        help="run the map x policy trials in N processes (same outputs; default 1)",
    )
    ex.add_argument(
        "--backend",
        choices=BACKENDS,
        default="processes",
        help="where the trials run: local processes (default) or Ray",
    )
    ex.add_argument(
        "--address",
        metavar="ADDR",
        default=None,
        help="with --backend ray: the Ray cluster's address (default: a local Ray of "
        "--workers CPUs)",
    )
    ex.add_argument("--no-progress", action="store_true")
    ex.add_argument(
        "--from",
        dest="from_json",
        type=Path,
        metavar="JSON",
        help="run nothing: draw the bar charts (Figures 11-12) of an existing experiments.json "
        "into --out",
    )
    ex.set_defaults(func=cmd_experiments)

    rg = rsub.add_parser(
        "registers",
        help="write a policy folder's lwr.json and triangulation.json again from its traces",
        description="Records the traces of the folder's config.toml again (deterministic) "
        "and writes both register files atomically; the policy itself is not touched.",
    )
    rg.add_argument("--policy", type=Path, required=True, help="policy folder")
    rg.set_defaults(func=cmd_registers)


def _positive(text: str) -> int:
    """An argparse type: an integer of at least 1."""
    try:
        v = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected an integer >= 1, not {text!r}") from None
    if v < 1:
        raise argparse.ArgumentTypeError(f"expected an integer >= 1, not {v}")
    return v


def _path(text: str) -> str:
    """A map or trace path of the command line (relative to the current directory): made
    absolute, since the configuration resolves paths relative to its own folder."""
    p = Path(text)
    return text if not p.suffix and not p.exists() else str(p.resolve())


def _config(path: Path, flags: list[tuple[tuple[str, ...], Any]], sets: list[str]) -> RunConfig:
    from pyrelrl import registry
    from pyrelrl.learn.config import load_config, parse_override

    overrides = [*flags, *(parse_override(s) for s in sets)]
    return load_config(path, lambda name: registry.get(name).schema(), overrides)


def cmd_record(args: argparse.Namespace) -> int:
    from pyrelrl.robot.maps import load_map
    from pyrelrl.robot.recording import record_traces

    if args.driver != "scripted":
        return _record_by_hand(args)
    traces = record_traces(load_map(args.map), args.task, args.n, args.out)
    ok = sum(bool(t.summary and t.summary.get("success")) for t in traces)
    print(f"{len(traces)} traces written to {args.out} ({ok} successful)")
    return 0


def _record_by_hand(args: argparse.Namespace) -> int:
    """One task driven by a person, saved next to the scripted traces (same format)."""
    from pyrelrl.robot.maps import load_map
    from pyrelrl.robot.teleop import HandDriver
    from pyrelrl.robot.traces import record_task

    m = load_map(args.map)
    ids = [i for i, tk in enumerate(m.tasks) if tk.kind == args.task]
    index = ids[0] if args.task_index is None and ids else args.task_index
    if index is None or index not in ids:
        raise ConfigError(f"--task-index must be one of the map's {args.task} tasks: {ids}", m.path)
    driver = HandDriver(m, joystick=args.driver == "joystick")
    args.out.mkdir(parents=True, exist_ok=True)
    n = 0
    while (path := args.out / f"{args.task}_hand_{n:02d}.jsonl").exists():
        n += 1
    try:
        trace, res = record_task(m, index, driver.name, out=path, controller=driver)
    finally:
        driver.close()
    print(f"{len(trace.steps)} steps ({res.reason}, success {res.success}) written to {path}")
    return 0


def _flags(pairs: list[tuple[Any, tuple[str, ...]]]) -> list[tuple[tuple[str, ...], Any]]:
    """(key, value) overrides of the flags that were given."""
    return [(key, value) for value, key in pairs if value is not None]


def train_config(args: argparse.Namespace) -> RunConfig:
    """The configuration of ``robot train``: the TOML with the flags applied."""
    from pyrelrl.robot.spec import SPEC
    from pyrelrl.robot.state import task_kind

    path = args.config or SPEC.folder() / CONFIGS[args.task or "navigate"]
    flags = _flags(
        [
            (args.map and _path(args.map), ("environment", "map")),
            (args.traces and [_path(str(args.traces))], ("demonstrations", "files")),
            (args.episodes, ("training", "episodes")),
            (args.seed, ("seed",)),
            (args.checkpoint_every, ("training", "checkpoint_every")),
            (args.lwr_speed_power, ("lwr", "speed_power")),
        ]
    )
    if args.task or args.features:
        kind = _config(path, [], args.overrides).section("environment").kind
        task = args.task or task_kind(kind)
        chapter = (
            kind.startswith("chapter_") if args.features is None else args.features == "chapter"
        )
        flags.append((("environment", "kind"), f"chapter_{task}" if chapter else task))
    return _config(path, flags, args.overrides)


def cmd_train(args: argparse.Namespace) -> int:
    from pyrelrl.learn.pipeline import run
    from pyrelrl.robot.spec import SPEC

    config = train_config(args)
    summary = run(SPEC, config, args.out, resume=args.resume, progress=not args.no_progress)
    assert summary.policy is not None
    summary.policy.close()
    report = {"prepare": summary.prepare, "training": summary.training, **summary.domain_report}
    print(json.dumps(report, indent=1, default=str))
    return 0


def cmd_eval(args: argparse.Namespace) -> int:
    from pyrelrl.learn import Policy
    from pyrelrl.learn.config import CONFIG_FILE
    from pyrelrl.robot.spec import SPEC, shipped_policy
    from pyrelrl.robot.state import task_kind
    from pyrelrl.robot.teaching import Taught, store_taught

    folder = args.policy or shipped_policy(args.task or "navigate")
    flags = _flags(
        [
            (args.map and _path(args.map), ("evaluation", "map")),
            (args.mode, ("evaluation", "mode")),
            (args.tasks, ("evaluation", "tasks")),
            (args.max_steps, ("evaluation", "max_steps")),
        ]
    )
    config = _config(folder / CONFIG_FILE, flags, args.overrides)
    with Policy.load(folder) as pol:
        if args.task is not None and task_kind(pol.kinds[0]) != args.task:
            raise ConfigError(f"the policy is for {pol.kinds[0]}, not {args.task}", folder)
        if args.store and args.teacher == "none":
            raise ConfigError("--store needs a teacher (--teacher none answers nothing)")
        taught = Taught() if args.store else None
        res = SPEC.evaluation(
            pol, config, runs=args.runs, seed=args.seed, teacher=args.teacher, taught=taught
        )
        stored = store_taught(pol, taught) if taught is not None else None
    print(
        f"{res['map']} {res['task']} {res['mode']}: {res['runs']} runs, success "
        f"{res['success_rate']:.0%}, path error {res['path_error']}, proximity penalty "
        f"{res['proximity_penalty']}, time {res['time_s']} s; teacher ({args.teacher}) "
        f"{res['teacher_share']:.2%} of the decisions, {res['unanswered']} unanswered"
    )
    if taught is not None:
        n = len(taught.entries)
        print(f"{n} new r-action(s) stored" + (f" in {stored}" if stored else ""))
    if args.json:
        atomic_write_text(args.json, json.dumps(res, indent=1))
    return 0


def cmd_experiments(args: argparse.Namespace) -> int:
    from pyrelrl.robot.experiments import MAPS, run_experiments
    from pyrelrl.robot.figures import bar_figures, read_experiments
    from pyrelrl.robot.spec import shipped_policy

    if args.from_json is not None:
        files = bar_figures(read_experiments(args.from_json), args.out)
        print("written: " + ", ".join(map(str, files)))
        return 0
    policies = {
        "navigate": args.navigate_policy or shipped_policy("navigate"),
        "follow": args.follow_policy or shipped_policy("follow"),
    }
    summary = run_experiments(
        args.out,
        policies,
        maps=tuple(args.maps or MAPS),
        plots=not args.no_plots,
        progress=not args.no_progress,
        tasks=args.tasks,
        workers=args.workers,
        backend=args.backend,
        address=args.address,
    )
    print(summary["table"])
    print(
        f"written: {args.out}/experiments.json, summary.md"
        + ("" if args.no_plots else ", paths_*.png, bars_*.png")
    )
    return 0


def cmd_registers(args: argparse.Namespace) -> int:
    import tempfile

    from pyrelrl.learn import Policy
    from pyrelrl.learn.config import CONFIG_FILE
    from pyrelrl.robot.spec import SPEC, write_registers

    folder: Path = args.policy
    config = _config(folder / CONFIG_FILE, [], [])
    with Policy.load(folder) as pol, tempfile.TemporaryDirectory() as tmp:
        demos = SPEC.demonstrations(config, Path(tmp), progress=False)
        db, tri = write_registers(pol.domain, config, demos, folder)
    print(f"{folder}: {len(db)} LWR registers, {len(tri)} triangulation registers")
    return 0
