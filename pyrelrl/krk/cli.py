"""``pyrelrl krk ...``: tablebase, traces, train, eval, exhibit1, aliasing and waste
sub-commands.

``krk train`` is ``pyrelrl train krk`` with KRK's older flags, each only overriding a key of
the TOML configuration; ``krk eval`` plays KRK's figures (``--positions all``, other board
sizes) on any policy folder.
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path
from typing import Any

from pyrelrl.core_cli import add_set_option
from pyrelrl.errors import ConfigError, InputError
from pyrelrl.fileio import atomic_write_text
from pyrelrl.krk.relational import KIND
from pyrelrl.learn import Policy, RunConfig, Schema
from pyrelrl.learn.config import CONFIG_FILE, load_config, parse_override
from pyrelrl.paths import domain_dir


def _size(text: str) -> int:
    try:
        return int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"board size must be an integer, got {text!r}") from None


def register(subparsers: Any) -> None:
    """Add the ``krk`` command group to the top-level parser."""
    krk = subparsers.add_parser("krk", help="king and rook against king")
    sub = krk.add_subparsers(dest="krk_command", required=True, metavar="SUBCOMMAND")

    p = sub.add_parser("tablebase", help="exact retrograde tablebase as CSV")
    p.add_argument("--size", type=_size, default=8)
    p.add_argument("--out", type=Path, help="CSV file: wk,wr,bk,stm,result,dtm")
    p.add_argument("--summary", action="store_true", help="print counts per dtm")
    p.set_defaults(func=cmd_tablebase)

    p = sub.add_parser("traces", help="expert traces as JSONL")
    p.add_argument("--size", type=_size, default=8)
    p.add_argument(
        "--expert", choices=["optimal", "noisy", "heuristic", "random"], default="optimal"
    )
    p.add_argument("--eps", type=float, default=0.3, help="noise of the noisy expert")
    p.add_argument("--games", type=int, default=100)
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--defence", choices=["optimal", "random"], default="optimal")
    p.add_argument("--out", type=Path, required=True)
    p.set_defaults(func=cmd_traces)

    p = sub.add_parser(
        "train",
        help="BC + Q seeding + Q(lambda) through the pipeline; writes a run and policy folder",
        description="Train from domains/krk/train.toml (the shipped policy's configuration) "
        "or --config FILE; every other option only overrides a key of that file.",
    )
    p.add_argument("--config", type=Path, help="training TOML (default: domains/krk/train.toml)")
    p.add_argument("--out", type=Path, required=True)
    p.add_argument("--size", type=_size, help="environment.size")
    p.add_argument("--episodes", type=int, help="training.episodes")
    p.add_argument("--seed", type=int, help="seed (also of the generated expert games)")
    p.add_argument("--trace-games", type=int, help="demonstrations.games")
    p.add_argument(
        "--traces",
        type=Path,
        nargs="*",
        default=[],
        help="JSONL trace files instead of generated expert games (demonstrations.files)",
    )
    p.add_argument("--algorithm", choices=["qlambda", "q", "sarsa"], help="learning.algorithm")
    p.add_argument(
        "--squeeze-bonus",
        type=float,
        help="added to the seeded Q of r-actions that shrink the black king's box "
        "(seeding.post_bonus.box_change.shrinks)",
    )
    p.add_argument(
        "--grow-penalty",
        type=float,
        help="subtracted from the seeded Q of r-actions that let the box grow "
        "(seeding.post_bonus.box_change.grows = minus this)",
    )
    p.add_argument(
        "--allow-revisits",
        action="store_true",
        help="let white move back into a position of the same game (training.avoid_revisits "
        "= false)",
    )
    p.add_argument("--eval-every", type=int, help="training.eval_every")
    p.add_argument("--checkpoint-every", type=int, help="training.checkpoint_every")
    add_set_option(p)
    p.add_argument("--resume", action="store_true")
    p.add_argument("--quiet", action="store_true")
    p.set_defaults(func=cmd_train)

    p = sub.add_parser("eval", help="play a policy from won positions against optimal defence")
    p.add_argument(
        "--policy",
        type=Path,
        default=None,
        help="policy folder (default: the shipped domains/krk/policies/default)",
    )
    p.add_argument("--size", type=_size, default=8)
    p.add_argument("--positions", default="1000", help="'all' or a number K of sampled ones")
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--defence", choices=["optimal", "random"], default="optimal")
    p.add_argument(
        "--allow-revisits",
        action="store_true",
        help="play the bare greedy policy, even back into a position of the same game",
    )
    p.add_argument(
        "--workers",
        type=int,
        default=1,
        help="play the games in this many processes (the same games and figures)",
    )
    p.add_argument("--json", type=Path, default=None)
    p.add_argument("--quiet", action="store_true")
    p.set_defaults(func=cmd_eval)

    p = sub.add_parser(
        "exhibit1",
        help="the chapter's Exhibit 1: its r-state's extension and where it applies",
        description="Counts, over every legal white-to-move position of the board, those in "
        "the r-state 'kings in opposition, rook divides them' and those where Exhibit 1 "
        "(domains/krk/exhibit1.pl) has an instance, and checks the r-action against Figure "
        "1's manoeuvre found by move generation.",
    )
    p.add_argument("--size", type=_size, default=8)
    p.add_argument("--json", type=Path, help="write the counts here")
    p.set_defaults(func=cmd_exhibit1)

    p = sub.add_parser(
        "aliasing",
        help="per r-state, the moves the policy's pick wastes on a training and a target size",
    )
    p.add_argument("--policy", type=Path, default=None, help="policy folder (default: shipped)")
    p.add_argument("--size", type=_size, default=12, help="target board size")
    p.add_argument("--train-size", type=_size, default=8)
    p.add_argument("--positions", type=int, default=20000, help="sampled won positions per size")
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--top", type=int, default=20, help="r-states to report")
    p.add_argument("--json", type=Path, default=None)
    p.add_argument("--quiet", action="store_true")
    p.set_defaults(func=cmd_aliasing)

    p = sub.add_parser(
        "waste",
        help="per (r-state, r-action), the moves the policy's own games waste, as eval plays them",
    )
    p.add_argument("--policy", type=Path, default=None, help="policy folder (default: shipped)")
    p.add_argument("--size", type=_size, default=12)
    p.add_argument("--positions", type=int, default=500, help="sampled won start positions")
    p.add_argument("--seed", type=int, default=11)
    p.add_argument(
        "--after", type=int, default=25, help="count picks after this move of lost games"
    )
    p.add_argument("--top", type=int, default=20, help="pairs to report")
    p.add_argument("--json", type=Path, default=None)
    p.add_argument("--quiet", action="store_true")
    p.set_defaults(func=cmd_waste)


def cmd_tablebase(args: argparse.Namespace) -> int:
    """Build (or load the cached) tablebase; write CSV and/or print the summary."""
    from pyrelrl.krk.tablebase import Tablebase

    if args.out is None and not args.summary:
        raise InputError("give --out FILE.csv and/or --summary")
    tb = Tablebase.load_or_build(args.size)
    if args.out is not None:
        tb.write_csv(args.out)
        print(f"wrote {args.out}")
    if args.summary:
        for stm, s in tb.summary().items():
            print(
                f"{'white' if stm == 'w' else 'black'} to move: {s.legal} legal, "
                f"{s.draws} draws, longest mate {s.max_dtm}"
            )
            for d, c in sorted(s.wins.items()):
                print(f"  dtm {d:3d}: {c}")
    return 0


def cmd_traces(args: argparse.Namespace) -> int:
    """Write expert games as JSONL traces."""
    from pyrelrl.krk.experts import HeuristicExpert, NoisyExpert, OptimalExpert, RandomExpert
    from pyrelrl.krk.tablebase import Tablebase
    from pyrelrl.krk.traces import generate_traces, write_traces

    if args.games < 1:
        raise InputError(f"--games must be positive, got {args.games}")
    tb = Tablebase.load_or_build(args.size)
    expert = {
        "optimal": lambda: OptimalExpert(tb),
        "noisy": lambda: NoisyExpert(tb, eps=args.eps),
        "heuristic": HeuristicExpert,
        "random": RandomExpert,
    }[args.expert]()
    plies, outcomes = generate_traces(tb, expert, args.games, args.seed, defence=args.defence)
    write_traces(args.out, plies)
    mates = sum(o == "mate" for o in outcomes)
    print(f"wrote {len(plies)} plies of {args.games} games to {args.out} ({mates} mates)")
    return 0


def train_overrides(args: argparse.Namespace) -> list[tuple[tuple[str, ...], Any]]:
    """The configuration keys ``krk train``'s options set (only those given)."""
    grow = None if args.grow_penalty is None else -args.grow_penalty
    pairs: list[tuple[tuple[str, ...], Any]] = [
        (("environment", "size"), args.size),
        (("training", "episodes"), args.episodes),
        (("seed",), args.seed),
        (("demonstrations", "games"), args.trace_games),
        (("demonstrations", "files"), [str(p.resolve()) for p in args.traces] or None),
        (("learning", "algorithm"), args.algorithm),
        (("seeding", "post_bonus", "box_change", "shrinks"), args.squeeze_bonus),
        (("seeding", "post_bonus", "box_change", "grows"), grow),
        (("training", "avoid_revisits"), False if args.allow_revisits else None),
        (("training", "eval_every"), args.eval_every),
        (("training", "checkpoint_every"), args.checkpoint_every),
    ]
    return [(k, v) for k, v in pairs if v is not None] + [parse_override(o) for o in args.overrides]


def cmd_train(args: argparse.Namespace) -> int:
    """Train through the pipeline into ``--out`` (a run folder holding the policy)."""
    from pyrelrl.krk.spec import SPEC
    from pyrelrl.learn.pipeline import run

    path = args.config or SPEC.default_config()
    config = load_config(path, _schema, train_overrides(args))
    if config.domain != SPEC.name:
        raise ConfigError(f"the configuration is for domain {config.domain!r}, not krk", path)
    summary = run(SPEC, config, args.out, resume=args.resume, progress=not args.quiet)
    assert summary.policy is not None
    summary.policy.close()
    prep, t = summary.prepare, summary.training
    clone = prep.get("cloning", {})
    print(
        f"trained {t['episodes']} episodes in {t['seconds']:.1f}s "
        f"({clone.get('induced', {}).get(KIND, 0)} r-actions from {clone.get('frames', 0)} "
        f"expert moves); policy in {args.out}"
    )
    return 0


def _schema(name: str) -> Schema:
    from pyrelrl import registry

    return registry.get(name).schema()


def policy_folder(arg: Path | None) -> Path:
    """``--policy``, or the shipped policy."""
    return arg if arg is not None else domain_dir("krk") / "policies" / "default"


def policy_config(folder: Path) -> RunConfig:
    """The configuration a policy folder was trained from (its ``config.toml``)."""
    path = folder / CONFIG_FILE
    if not path.is_file():
        raise ConfigError(f"the policy folder has no {CONFIG_FILE}", folder)
    return load_config(path, _schema)


def cmd_eval(args: argparse.Namespace) -> int:
    """Evaluate a policy folder on one board size and print/write the JSON."""
    from pyrelrl.krk.evaluation import evaluate_on
    from pyrelrl.krk.spec import tablebase

    folder = policy_folder(args.policy)
    positions: str | int = args.positions
    if positions != "all":
        try:
            positions = int(positions)
        except ValueError:
            raise InputError(f"--positions must be 'all' or a number, got {positions!r}") from None
    with Policy.load(folder) as policy:
        env = policy_config(folder).section("environment")
        res = evaluate_on(
            policy,
            tablebase(args.size),
            positions=positions,
            seed=args.seed,
            defence=args.defence,
            max_moves=env.max_moves,
            progress=not args.quiet,
            avoid_revisits=not args.allow_revisits,
            workers=args.workers,
        )
    data = res.to_json()
    data["policy"] = str(folder)
    text = json.dumps(data, indent=1)
    if args.json is not None:
        atomic_write_text(args.json, text + "\n")
    print(text)
    return 0


def cmd_exhibit1(args: argparse.Namespace) -> int:
    """Print (and write) Exhibit 1's counts on one board size."""
    from pyrelrl.krk.exhibit1 import exhibit1_report

    if args.size < 4:
        raise InputError(f"--size must be at least 4, got {args.size}")
    rep = exhibit1_report(args.size)
    if args.json is not None:
        atomic_write_text(args.json, json.dumps(rep, indent=1) + "\n")
    n = args.size
    print(
        f"{n}x{n}: {rep['rstate_extension']} positions in the r-state (chapter on 8x8: "
        f"more than 3,000), Exhibit 1 applies in {rep['applies_positions']} (more than 1,000) "
        f"with {rep['instances']} instances; disagreements with Figure 1's manoeuvre: "
        f"{len(rep['figure1_disagreements'])}"
    )
    return 0 if not rep["figure1_disagreements"] else 1


def cmd_aliasing(args: argparse.Namespace) -> int:
    """Print (and write) the r-states whose pick wastes most on the target size."""
    from pyrelrl.krk.aliasing import aliasing_report, board_losses
    from pyrelrl.krk.spec import tablebase

    if args.positions < 1 or args.top < 1:
        raise InputError("--positions and --top must be positive")
    folder = policy_folder(args.policy)
    with Policy.load(folder) as policy:
        losses = [
            board_losses(policy, tablebase(n), args.positions, args.seed, progress=not args.quiet)
            for n in (args.train_size, args.size)
        ]
    rep = aliasing_report(*losses, top=args.top)
    rep = {"policy": str(folder), "train_size": args.train_size, "size": args.size} | rep
    if args.json is not None:
        atomic_write_text(args.json, json.dumps(rep, indent=1) + "\n")
    n, m = args.train_size, args.size
    print(
        f"wasted moves per position beyond the best offered r-action: {n}x{n} "
        f"{rep['train_loss_per_position']:.3f}, {m}x{m} {rep['target_loss_per_position']:.3f}; "
        f"{rep['target_share_unseen_on_train']:.1%} of {m}x{m} positions in r-states unseen "
        f"on {n}x{n}"
    )
    print(f"{'cost':>6} {'share':>6} {m:>3}x{m:<3} {n:>3}x{n:<3} pick  best  r-state")
    for r in rep["rows"]:
        tl = "unseen" if r["train_loss"] is None else f"{r['train_loss']:.2f}"
        print(
            f"{r['cost']:6.3f} {r['target_share']:6.1%} {r['target_loss']:7.2f} {tl:>7} "
            f"{r['target_pick']!s:>5} {r['target_best']!s:>5}  {r['rstate']}"
        )
    return 0


def cmd_waste(args: argparse.Namespace) -> int:
    """Print (and write) the (r-state, r-action) pairs whose moves waste most in greedy play."""
    from pyrelrl.krk.evaluation import GameLog, evaluate_on
    from pyrelrl.krk.onpolicy import waste_report
    from pyrelrl.krk.spec import tablebase

    if args.positions < 1 or args.top < 1 or args.after < 0:
        raise InputError("--positions and --top must be positive and --after not negative")
    folder = policy_folder(args.policy)
    tb = tablebase(args.size)
    logs: list[GameLog] = []
    with Policy.load(folder) as policy:
        res = evaluate_on(
            policy,
            tb,
            positions=args.positions,
            seed=args.seed,
            progress=not args.quiet,
            record=logs,
        )
        rep = waste_report(logs, tb, policy.domain, after=args.after, top=args.top)
    rep = {"policy": str(folder), "seed": args.seed, "mate_rate": res.mate_rate} | rep
    if args.json is not None:
        atomic_write_text(args.json, json.dumps(rep, indent=1) + "\n")
    n = args.size
    print(
        f"{n}x{n}, {rep['games']} games: mate rate {res.mate_rate:.1%}, "
        f"outcomes {rep['outcomes']}; "
        f"{rep['waste_per_move']:.3f} moves wasted per move ({rep['excess'] / rep['moves']:.3f} "
        f"beyond the best offered r-action); the {len(rep['rows'])} rows below "
        f"make {rep['late_lost_share_of_rows']:.1%} of the {rep['late_lost_moves']} moves "
        f"after move {args.after} of lost games"
    )
    print(
        f"{'waste':>7} {'excess':>7} {'picks':>6} {'late':>5} {'id':>7}  r-action (best) / r-state"
    )
    for r in rep["rows"]:
        print(
            f"{r['waste']:7.1f} {r['excess']:7.1f} {r['picks']:6d} {r['late_lost_picks']:5d} "
            f"{r['r_action']:7d}  {r['label']}  (best {r['best']}: {r['best_label']})\n"
            f"{'':38}{r['rstate']}"
        )
    return 0
