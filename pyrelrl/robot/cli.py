"""``pyrelrl robot record | train | eval | experiments``."""

from __future__ import annotations

import argparse
import json
from pathlib import Path

from pyrelrl.errors import ConfigError
from pyrelrl.fileio import atomic_write_text


def register(sub: argparse._SubParsersAction) -> None:
    robot = sub.add_parser("robot", help="mobile robot: navigation and following (pymunk)")
    rsub = robot.add_subparsers(dest="robot_command", required=True, metavar="COMMAND")

    rec = rsub.add_parser("record", help="record traces with the scripted drivers")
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

    tr = rsub.add_parser("train", help="BC + Q seeding + rQ-learning on one map")
    tr.add_argument("--map", default="map1")
    tr.add_argument("--task", choices=["navigate", "follow"], required=True)
    tr.add_argument(
        "--features",
        choices=["extended", "chapter"],
        default="extended",
        help="extended (default: route point, free range ahead) or the chapter's relations",
    )
    tr.add_argument("--out", type=Path, required=True, help="policy folder")
    tr.add_argument("--traces", type=Path, default=None, help="folder of recorded traces")
    tr.add_argument("--episodes", type=int, default=200)
    tr.add_argument("--seed", type=int, default=0)
    tr.add_argument("--checkpoint-every", type=int, default=50)
    tr.add_argument(
        "--lwr-speed-power",
        type=float,
        default=1.0,
        help="weigh LWR registers by their trace's speed to this power (1: by route covered;"
        " above 1 the faster demonstrations count more)",
    )
    tr.add_argument("--resume", action="store_true", help="continue from the newest checkpoint")
    tr.add_argument("--no-progress", action="store_true")
    tr.set_defaults(func=cmd_train)

    ev = rsub.add_parser("eval", help="run every task of a kind in a map with a policy")
    ev.add_argument("--policy", type=Path, default=None, help="policy folder (default: shipped)")
    ev.add_argument("--map", required=True)
    ev.add_argument("--task", choices=["navigate", "follow"], required=True)
    ev.add_argument("--mode", choices=["discrete", "continuous"], default="discrete")
    ev.add_argument("--tasks", type=int, nargs="*", default=None, help="only these task indices")
    ev.add_argument("--max-steps", type=int, default=1500)
    ev.add_argument("--json", type=Path, default=None, help="write the results here")
    ev.set_defaults(func=cmd_eval)

    ex = rsub.add_parser("experiments", help="the chapter's 120 experiments, table and plots")
    ex.add_argument("--out", type=Path, default=Path("runs/robot_experiments"))
    ex.add_argument("--navigate-policy", type=Path, default=None)
    ex.add_argument("--follow-policy", type=Path, default=None)
    ex.add_argument("--no-plots", action="store_true")
    ex.set_defaults(func=cmd_experiments)


def _map(name: str):
    from pyrelrl.robot.maps import load_map

    return load_map(name)


def cmd_record(args: argparse.Namespace) -> int:
    from pyrelrl.robot.pipeline import record_traces

    if args.driver != "scripted":
        return _record_by_hand(args)
    traces = record_traces(_map(args.map), args.task, args.n, args.out)
    ok = sum(bool(t.summary and t.summary.get("success")) for t in traces)
    print(f"{len(traces)} traces written to {args.out} ({ok} successful)")
    return 0


def _record_by_hand(args: argparse.Namespace) -> int:
    """One task driven by a person, saved next to the scripted traces (same format)."""
    from pyrelrl.robot.teleop import HandDriver
    from pyrelrl.robot.traces import record_task

    m = _map(args.map)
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


def cmd_train(args: argparse.Namespace) -> int:
    from pyrelrl.robot.pipeline import load_traces, train_policy

    kind = args.task if args.features == "extended" else f"chapter_{args.task}"
    traces = load_traces(args.traces, kind) if args.traces else None
    rep = train_policy(
        _map(args.map),
        kind,
        args.out,
        episodes=args.episodes,
        seed=args.seed,
        traces=traces,
        resume=args.resume,
        progress=not args.no_progress,
        checkpoint_every=args.checkpoint_every,
        lwr_speed_power=args.lwr_speed_power,
    )
    print(json.dumps(rep.__dict__, indent=1))
    return 0


def cmd_eval(args: argparse.Namespace) -> int:
    from pyrelrl.robot.pipeline import evaluate, load_policy, shipped_policy

    folder = args.policy or shipped_policy(args.task)
    pol = load_policy(folder)
    from pyrelrl.robot.relational import task_kind

    if task_kind(pol.kind) != args.task:
        raise ConfigError(f"policy is for {pol.kind}, not {args.task}", folder)
    res = evaluate(pol, _map(args.map), args.mode, tasks=args.tasks, max_steps=args.max_steps)
    print(
        f"{res['map']} {res['task']} {res['mode']}: {res['runs']} runs, success "
        f"{res['success_rate']:.0%}, path error {res['path_error']}, proximity penalty "
        f"{res['proximity_penalty']}, time {res['time_s']} s"
    )
    if args.json:
        atomic_write_text(args.json, json.dumps(res, indent=1))
    return 0


def cmd_experiments(args: argparse.Namespace) -> int:
    from pyrelrl.robot.pipeline import run_experiments, shipped_policy

    policies = {
        "navigate": args.navigate_policy or shipped_policy("navigate"),
        "follow": args.follow_policy or shipped_policy("follow"),
    }
    summary = run_experiments(args.out, policies, plots=not args.no_plots)
    print(summary["table"])
    print(
        f"written: {args.out}/experiments.json, summary.md"
        + ("" if args.no_plots else ", paths_*.png")
    )
    return 0
