"""Recording, training, evaluation and the chapter's 120 experiments for the robot domain.

Training (:func:`train_policy`), all on one map (map1):

1. record 15 traces of the task kind with the scripted drivers ``planner``, ``planner_slow``,
   ``planner_fast`` and ``planner_noisy`` in turn (task ``i % tasks``, seed ``i``);
2. behavioural cloning of r-actions from every frame (chapter Algorithm 2);
3. Q seeded from the experts' transitions (``seed_q``, 3 backward sweeps), Q initial -1;
4. rQ-learning (epsilon 0.1, alpha 0.1, gamma 0.9) with the scripted teacher asked in
   r-states without an applicable r-action; checkpoints, exact resume;
5. export: ``learned.pl``, ``policy.pl``, ``qtable.json``, ``lwr.json``, ``training.json``.

Evaluation (:func:`evaluate`): every task of the kind on a map, greedy policy, discrete
commands or LWR-refined continuous ones, scored by :func:`pyrelrl.robot.run.run_task` (path
error against the planner expert's driven path for the same task).
"""

from __future__ import annotations

import json
import math
import time
from collections import Counter
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from pyrelrl.engine import get_prolog
from pyrelrl.errors import ConfigError, InputError
from pyrelrl.fileio import atomic_savefig, atomic_write_text
from pyrelrl.learn import (
    Domain,
    LWRDatabase,
    QTable,
    RQLearning,
    clone,
    export_policy,
    load_tables,
    seed_q,
    train,
)
from pyrelrl.learn.checkpoint import load_checkpoint
from pyrelrl.paths import domain_dir
from pyrelrl.robot.experts import DRIVERS, make_driver
from pyrelrl.robot.maps import RobotMap, load_map
from pyrelrl.robot.observation import Observation
from pyrelrl.robot.places import default_classifier
from pyrelrl.robot.planner import GridPlanner
from pyrelrl.robot.relational import (
    LWR_FEATURES,
    LWR_SCALE,
    MAX_STEPS,
    RobotEnv,
    RouteTeacher,
    RouteTracker,
    TraceStates,
    build_lwr,
    frames,
    lwr_key,
    observe,
    route_action,
    rules_path,
    task_kind,
    trace_states,
    transitions,
)
from pyrelrl.robot.run import RunResult, leader_route_score, run_task
from pyrelrl.robot.traces import Trace, read_trace, record_task, write_trace
from pyrelrl.robot.world import DISCRETE_COMMANDS, World

TRACE_DRIVERS = ("planner", "planner_slow", "planner_fast", "planner_noisy")
N_TRACES = 15
SEED_SWEEPS = 3
DEFAULT_EPISODES = 200
LWR_FILE = "lwr.json"
INFO_FILE = "training.json"


def shipped_policy(kind: str) -> Path:
    """The folder of the policy shipped for ``navigate`` or ``follow``."""
    return domain_dir("robot") / "policies" / kind


# ---------------------------------------------------------------------------------------
# Traces


def record_traces(
    robot_map: RobotMap, kind: str, n: int = N_TRACES, out: Path | None = None
) -> list[Trace]:
    """``n`` traces of the map's tasks of ``kind`` by the drivers of :data:`TRACE_DRIVERS`
    in turn; written to ``out/<kind>_<i>.jsonl`` when ``out`` is given."""
    ids = [i for i, tk in enumerate(robot_map.tasks) if tk.kind == task_kind(kind)]
    if not ids:
        raise ConfigError(f"no {task_kind(kind)} task in the map", robot_map.path)
    clf = default_classifier()
    traces = []
    for i in range(n):
        driver = TRACE_DRIVERS[i % len(TRACE_DRIVERS)]
        assert driver in DRIVERS
        path = None if out is None else Path(out) / f"{task_kind(kind)}_{i:02d}.jsonl"
        tr, _ = record_task(
            robot_map, ids[i % len(ids)], driver, seed=i, out=path, place_classifier=clf
        )
        traces.append(tr)
    return traces


def load_traces(folder: Path, kind: str) -> list[Trace]:
    """Every ``<task kind>_*.jsonl`` trace of a folder (errors name file and line)."""
    files = sorted(Path(folder).glob(f"{task_kind(kind)}_*.jsonl"))
    if not files:
        raise ConfigError(f"no {task_kind(kind)}_*.jsonl traces", folder)
    return [read_trace(f) for f in files]


# ---------------------------------------------------------------------------------------
# Policy


@dataclass
class Policy:
    """A loaded policy: the domain with its learned clauses, the Q-table and registers."""

    domain: Domain
    kind: str
    q: QTable
    lwr: LWRDatabase | None
    folder: Path | None = None


def lwr_to_json(db: LWRDatabase) -> dict[str, Any]:
    """``lwr.json``: feature names, scales and the registers (with their weights)."""
    return {"features": list(LWR_FEATURES), "scale": list(LWR_SCALE), "registers": db.to_json()}


def load_policy(folder: str | Path, kind: str | None = None, backend: str | None = None) -> Policy:
    """Load ``learned.pl``, ``qtable.json`` and ``lwr.json`` of a policy folder."""
    folder = Path(folder)
    info_path = folder / INFO_FILE
    for name in ("learned.pl", "qtable.json"):
        if not (folder / name).exists():
            raise ConfigError(f"not a robot policy folder: {name} missing", folder)
    if kind is None:
        try:
            kind = json.loads(info_path.read_text(encoding="utf-8"))["kind"]
        except (OSError, KeyError, json.JSONDecodeError) as e:
            raise ConfigError(f"cannot read the policy's kind: {e}", info_path) from e
    domain = Domain(rules_path(), prolog=get_prolog(backend))
    domain.attach_learned(folder / "learned.pl")
    tables = load_tables(folder)
    if kind not in tables:
        raise ConfigError(f"qtable.json has no table for kind {kind!r}", folder / "qtable.json")
    lwr = None
    lwr_path = folder / LWR_FILE
    if lwr_path.exists():
        try:
            data = json.loads(lwr_path.read_text(encoding="utf-8"))
            feats = data.get("features")
            if feats is not None and list(feats) != list(LWR_FEATURES):
                raise ValueError(
                    f"registers have features {feats}, this version uses {list(LWR_FEATURES)};"
                    " train the policy again"
                )
            lwr = LWRDatabase.from_json(data["registers"], data["scale"])
            if len(lwr.scale) != len(LWR_FEATURES):
                raise ValueError(f"{len(lwr.scale)} scales for {len(LWR_FEATURES)} features")
        except (KeyError, ValueError, TypeError) as e:
            raise ConfigError(f"bad LWR register file: {e}", lwr_path) from e
    return Policy(domain, kind, tables[kind], lwr, folder)


class PolicyController:
    """The learned policy as a controller for :func:`run_task`.

    Each decision: state term -> r-state and applicable r-actions (Prolog) -> greedy r-action
    (Q) -> discrete command, or (``continuous``) the LWR over the registers of the same
    r-state and action, falling back to the discrete command without a register. The
    scripted teacher answers in r-states without an applicable r-action (counted).
    """

    def __init__(self, policy: Policy, robot_map: RobotMap, mode: str, seed: int = 0):
        if mode not in ("discrete", "continuous"):
            raise ValueError(f"mode must be discrete or continuous, not {mode!r}")
        self.policy, self.mode = policy, mode
        self.planner = GridPlanner(robot_map)
        self.rng = np.random.default_rng(seed)
        self.tracker: RouteTracker | None = None
        self.counts: Counter[str] = Counter()

    def __call__(self, obs: Observation) -> tuple[float, float]:
        if obs.step == 0 or self.tracker is None:
            self.tracker = RouteTracker(obs.task, self.planner)
        snap, term = observe(obs, self.tracker)
        p = self.policy
        rs, app = p.domain.rstate_and_actions(p.kind, term)
        if not app:
            self.counts["teacher"] += 1
            action = route_action(snap)
        else:
            ids = sorted(app)
            rid = p.q.greedy(rs, ids, self.rng)
            action = str(app[rid][0])
        self.counts["decisions"] += 1
        if self.mode == "continuous" and p.lwr is not None:
            cmd = p.lwr.predict(lwr_key(rs, action), snap.lwr_features())
            if cmd is not None:
                self.counts["lwr"] += 1
                return float(cmd[0]), float(cmd[1])
            self.counts["fallback"] += 1
        return DISCRETE_COMMANDS[action]


# ---------------------------------------------------------------------------------------
# Training


@dataclass
class TrainReport:
    """What a training run did."""

    kind: str
    traces: int
    frames: int
    bc_induced: int
    rstates_in_traces: int
    r_actions: int
    seed_skipped: int
    episodes: int
    train_s: float
    env_steps: int
    teacher_induced: int
    success_last100: float
    extra: dict[str, Any] = field(default_factory=dict)


def train_policy(
    robot_map: RobotMap,
    kind: str,
    out: str | Path,
    *,
    episodes: int = DEFAULT_EPISODES,
    seed: int = 0,
    traces: list[Trace] | None = None,
    n_traces: int = N_TRACES,
    resume: bool = False,
    progress: bool = True,
    checkpoint_every: int = 50,
    backend: str | None = None,
    lwr_speed_power: float = 1.0,
) -> TrainReport:
    """BC + Q seeding + rQ-learning on one map; writes the policy folder ``out``.

    ``lwr_speed_power`` weighs the LWR registers by their trace's speed to that power (see
    :func:`pyrelrl.robot.relational.build_lwr`); the discrete policy does not depend on it.
    """
    if not (math.isfinite(lwr_speed_power) and lwr_speed_power >= 0):
        raise InputError(f"lwr_speed_power must be finite and >= 0, not {lwr_speed_power!r}")
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    t0 = time.monotonic()
    if traces is None:
        traces = record_traces(robot_map, kind, n_traces)
    states: list[TraceStates] = [
        trace_states(tr, robot_map, f"trace {tr.driver} task {tr.task_index} seed {tr.seed}")
        for tr in traces
    ]
    learned = out / "learned.pl"
    ckpt = out / "checkpoints"
    domain = Domain(rules_path(), prolog=get_prolog(backend))
    # A kill during the first checkpoint write leaves only a temporary file: not a resume.
    resuming = resume and load_checkpoint(ckpt) is not None
    if not resuming and learned.exists():
        learned.unlink()
    domain.attach_learned(learned, load=resuming)
    fr = frames(states, kind)
    rep = clone(domain, fr, kinds=[kind]) if not resuming else None
    rstates = {domain.rstate(kind, f.state) for f in fr}
    q = QTable(-1.0)
    skipped = seed_q(
        domain, {kind: q}, transitions(states, kind), alpha=0.1, gamma=0.9, sweeps=SEED_SWEEPS
    )
    agent = RQLearning(q=q, alpha=0.1, gamma=0.9, epsilon=0.1)
    env = RobotEnv(robot_map, kind)
    teacher = RouteTeacher(env)
    t1 = time.monotonic()
    result = train(
        env,
        domain,
        {kind: agent},
        episodes=episodes,
        seed=seed,
        checkpoint_dir=ckpt,
        checkpoint_every=checkpoint_every,
        resume=resume,
        progress=progress,
        max_steps=MAX_STEPS,
        teacher=teacher,
        metric=lambda row: float(row.get("success", False)),
        label=f"train {kind}",
    )
    train_s = time.monotonic() - t1
    export_policy(domain, {kind: agent.q}, out)
    lwr = build_lwr(domain, states, kind, speed_power=lwr_speed_power)
    atomic_write_text(out / LWR_FILE, json.dumps(lwr_to_json(lwr)))
    hist = result.history
    last = hist[-100:]
    report = TrainReport(
        kind=kind,
        traces=len(traces),
        frames=len(fr),
        bc_induced=rep.total() if rep else -1,
        rstates_in_traces=len(rstates),
        r_actions=len(domain.r_action_ids(kind)),
        seed_skipped=int(skipped[kind]),
        episodes=episodes,
        train_s=round(train_s, 1),
        env_steps=int(sum(r["steps"] for r in hist)),
        teacher_induced=teacher.asked,
        success_last100=float(np.mean([r.get("success", False) for r in last])) if last else 0.0,
        extra={
            "total_s": round(time.monotonic() - t0, 1),
            "lwr_registers": len(lwr),
            "q_entries": len(agent.q),
        },
    )
    info = {
        "kind": kind,
        "map": robot_map.name,
        "seed": seed,
        "drivers": list(TRACE_DRIVERS),
        "hyper": {
            "alpha": 0.1,
            "gamma": 0.9,
            "epsilon": 0.1,
            "q_initial": -1.0,
            "seed_sweeps": SEED_SWEEPS,
            "max_steps": MAX_STEPS,
            "lwr_speed_power": lwr_speed_power,
        },
        "report": report.__dict__,
    }
    atomic_write_text(out / INFO_FILE, json.dumps(info, indent=1))
    return report


# ---------------------------------------------------------------------------------------
# Evaluation


def expert_runs(
    robot_map: RobotMap, kind: str, tasks: list[int] | None = None
) -> dict[int, RunResult]:
    """The planner expert's run of every task of ``kind`` (or of those in ``tasks``): the
    reference paths."""
    world = World(robot_map)
    planner = GridPlanner(robot_map)
    out = {}
    for i, task in enumerate(robot_map.tasks):
        if task.kind != task_kind(kind) or (tasks is not None and i not in tasks):
            continue
        ctl = make_driver("planner", robot_map, task, 0, planner)
        out[i] = run_task(world, task, ctl, seed=0, max_steps=MAX_STEPS)
    return out


def _row(i: int, res: RunResult, counts: Counter[str] | None = None) -> dict[str, Any]:
    row = {
        "task": i,
        "success": bool(res.success),
        "reason": res.reason,
        "path_error": None if res.path_error is None else round(float(res.path_error), 6),
        "proximity_penalty": float(res.penalty),
        "time_s": round(float(res.time_s), 2),
        "hits": res.hits,
    }
    if counts is not None:
        row.update({k: int(v) for k, v in counts.items()})
    return row


def _summary(rows: list[dict[str, Any]]) -> dict[str, Any]:
    def mean(key: str) -> float | None:
        vals = [r[key] for r in rows if r.get(key) is not None]
        return float(np.mean(vals)) if vals else None

    return {
        "runs": len(rows),
        "success_rate": float(np.mean([r["success"] for r in rows])) if rows else 0.0,
        "path_error": mean("path_error"),
        "proximity_penalty": mean("proximity_penalty"),
        "time_s": mean("time_s"),
        "hits": mean("hits"),
    }


def evaluate(
    policy: Policy,
    robot_map: RobotMap,
    mode: str,
    *,
    tasks: list[int] | None = None,
    experts: dict[int, RunResult] | None = None,
    max_steps: int = MAX_STEPS,
    keep_paths: bool = False,
) -> dict[str, Any]:
    """Run the policy on every task of its kind in the map; metrics per task and averaged."""
    tk = task_kind(policy.kind)
    ids = [i for i, task in enumerate(robot_map.tasks) if task.kind == tk]
    if tasks is not None:
        ids = [i for i in ids if i in tasks]
    experts = experts if experts is not None else expert_runs(robot_map, policy.kind, ids)
    world = World(robot_map)
    clf = default_classifier()
    rows, paths = [], {}
    for i in ids:
        ctl = PolicyController(policy, robot_map, mode, seed=i)
        ref = experts[i].path if i in experts else None
        res = run_task(
            world,
            robot_map.tasks[i],
            ctl,
            seed=i,
            max_steps=max_steps,
            place_classifier=clf,
            reference=ref,
        )
        rows.append(_row(i, res, ctl.counts))
        if keep_paths:
            paths[i] = res.path.tolist()
    out = {"map": robot_map.name, "task": tk, "mode": mode, **_summary(rows), "per_task": rows}
    if keep_paths:
        out["paths"] = paths
    return out


# ---------------------------------------------------------------------------------------
# Experiments


MAPS = ("map1", "map2", "map3")


def run_experiments(
    out: str | Path,
    policies: dict[str, Path] | None = None,
    maps: tuple[str, ...] = MAPS,
    plots: bool = True,
    progress: bool = True,
) -> dict[str, Any]:
    """The chapter's 120 experiments: every map x (10 navigate + 10 follow) x (discrete,
    continuous) with the policies learned on map1; summary JSON, table and plots."""
    from pyrelrl.progress import Progress

    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    policies = policies or {k: shipped_policy(k) for k in ("navigate", "follow")}
    results: list[dict[str, Any]] = []
    expert_summary: list[dict[str, Any]] = []
    bar = Progress(len(maps) * len(policies) * 2, "experiments", enabled=progress)
    all_paths: dict[tuple[str, str], dict[str, Any]] = {}
    for name in maps:
        m = load_map(name)
        for kind, folder in policies.items():
            pol = load_policy(folder, kind)
            exp = expert_runs(m, kind)
            erows = [_row(i, r) for i, r in sorted(exp.items())]
            expert_summary.append({"map": name, "task": kind, "mode": "expert", **_summary(erows)})
            if task_kind(kind) == "follow":
                expert_summary.append(_leader_route_summary(m, kind, sorted(exp)))
            entry: dict[str, Any] = {"expert": {i: r.path.tolist() for i, r in exp.items()}}
            for mode in ("discrete", "continuous"):
                res = evaluate(pol, m, mode, experts=exp, keep_paths=True)
                entry[mode] = res.pop("paths")
                results.append(res)
                bar.update(1, success=res["success_rate"])
            all_paths[(name, kind)] = entry
    bar.close()
    table = summary_table(results, expert_summary)
    summary = {
        "results": results,
        "experts": expert_summary,
        "averages": _averages(results),
        "table": table,
    }
    atomic_write_text(out / "experiments.json", json.dumps(summary, indent=1))
    atomic_write_text(out / "summary.md", table + "\n")
    if plots:
        plot_paths(out, all_paths)
    return summary


def _leader_route_summary(robot_map: RobotMap, kind: str, ids: list[int]) -> dict[str, Any]:
    """The follow tasks' floor: the leader's own route driven at its pace."""
    scores = [leader_route_score(robot_map, robot_map.tasks[i]) for i in ids]
    return {
        "map": robot_map.name,
        "task": task_kind(kind),
        "mode": "leader route",
        "runs": len(ids),
        "success_rate": None,
        "path_error": 0.0,
        "proximity_penalty": float(np.mean([p for p, _ in scores])),
        "time_s": round(float(np.mean([t for _, t in scores])), 2),
    }


def _averages(results: list[dict[str, Any]]) -> dict[str, Any]:
    avg: dict[str, Any] = {}
    for mode in ("discrete", "continuous"):
        rows = [r for r in results if r["mode"] == mode]
        avg[mode] = {
            k: float(np.mean([r[k] for r in rows if r[k] is not None]))
            for k in ("success_rate", "path_error", "proximity_penalty", "time_s")
            if any(r[k] is not None for r in rows)
        }
    return avg


def summary_table(results: list[dict[str, Any]], experts: list[dict[str, Any]]) -> str:
    """A Markdown table: one line per map x task x mode."""
    lines = [
        "| map | task | mode | runs | success | path error | proximity penalty | time s |",
        "|---|---|---|---|---|---|---|---|",
    ]

    def fmt(v: float | None, p: str) -> str:
        return "-" if v is None else format(v, p)

    for r in sorted(experts + results, key=lambda r: (r["map"], r["task"], r["mode"])):
        lines.append(
            f"| {r['map']} | {r['task']} | {r['mode']} | {r['runs']} | "
            f"{fmt(r['success_rate'], '.0%')} | {fmt(r['path_error'], '.4f')} | "
            f"{fmt(r['proximity_penalty'], '.1f')} | {fmt(r['time_s'], '.1f')} |"
        )
    return "\n".join(lines)


def plot_paths(out: Path, all_paths: dict[tuple[str, str], dict[str, Any]]) -> list[Path]:
    """One PNG per map and task kind: walls, obstacles and every task's paths."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    files = []
    for (name, kind), entry in all_paths.items():
        m = load_map(name)
        fig, ax = plt.subplots(figsize=(m.size[0] * 0.6 + 1, m.size[1] * 0.6 + 1))
        for x1, y1, x2, y2 in m.walls:
            ax.plot([x1, x2], [y1, y2], color="black", lw=2)
        for x, y, r in m.obstacles:
            ax.add_patch(plt.Circle((x, y), r, color="gray"))
        styles = {
            "expert": ("tab:green", "-"),
            "discrete": ("tab:red", "--"),
            "continuous": ("tab:blue", "-"),
        }
        for label, (color, ls) in styles.items():
            for k, (_, path) in enumerate(sorted(entry[label].items())):
                p = np.asarray(path)
                ax.plot(p[:, 0], p[:, 1], color=color, ls=ls, lw=1, label=label if k == 0 else None)
        ax.set_aspect("equal")
        ax.set_xlim(0, m.size[0])
        ax.set_ylim(0, m.size[1])
        ax.set_title(f"{name} {kind}: expert, discrete and continuous policies")
        ax.legend(loc="upper right", fontsize=7)
        f = out / f"paths_{name}_{kind}.png"
        atomic_savefig(fig, f, dpi=80, bbox_inches="tight")
        plt.close(fig)
        files.append(f)
    return files


def save_traces(traces: list[Trace], folder: Path, kind: str) -> None:
    """Write traces as ``<task kind>_<i>.jsonl``."""
    for i, tr in enumerate(traces):
        write_trace(Path(folder) / f"{task_kind(kind)}_{i:02d}.jsonl", tr)


def finite(v: float) -> bool:
    return math.isfinite(v)
