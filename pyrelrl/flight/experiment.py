"""Flight experiments (chapter experiments 1-5) from strictly validated TOML configs.

Config format (every key shown; unknown keys, wrong types and missing keys are ConfigErrors
naming the file)::

    name = "exp1"
    description = "BC + exploration, maximum turbulence"
    rules = "chapter"          # chapter (al, el) | extended (al_x, el_x) | compact (al_c, el_c)
    mission = "eight_goals"    # a shipped mission stem, or a .toml path relative to this file
    turbulence = 10            # 0..10 during learning (BC traces have their own level)
    aircraft = "t6texan2"
    seed = 0
    episodes = 1500            # RL flights
    algorithm = "qlambda"      # q | sarsa | qlambda
    checkpoint_every = 100
    block = 500                # learning-curve block size (flights)

    [learning]                 # alpha, gamma, epsilon, lam (Q(lambda) only), q_init
    [rewards]                  # goal, step, crash, per_axis, shaping
    [traces]                   # pilots = [...], turbulence, seed, files = [...]
    [r_actions]                # source = "bc" | "all", exploration, teacher, patience,
                               # max_exploration_flights, seed_q, prior,
                               # teach_during_training

The pipeline: record the expert traces (saved in ``OUT/traces``), build the r-actions (BC from
the traces, then exploration with a scripted teacher; or all possible r-actions), optionally seed
Q from the traces (experiment 5) or put the experts' choice frequencies into Q as a prior
(``prior``, an extension), then rQ-learn for ``episodes`` flights with checkpoints, write the
learning curves and export the policy (``learned.pl``, ``policy.pl``, ``qtable.json``,
``policy.json``) into ``OUT``.
"""

from __future__ import annotations

import json
import time
from collections import Counter
from collections.abc import Mapping
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any

from pyrelrl.config import read_toml
from pyrelrl.errors import ConfigError
from pyrelrl.fileio import atomic_savefig, atomic_write_text
from pyrelrl.flight.mission import Mission, builtin_mission, load_mission
from pyrelrl.flight.pilots import PILOT_NAMES
from pyrelrl.flight.relational import (
    RULE_SETS,
    FlightEnv,
    Rewards,
    ScriptedTeacher,
    count_by_kind,
    rule_set,
    rules_path,
    trace_frames,
    trace_transitions,
)
from pyrelrl.flight.sim import AIRCRAFT, MAX_TURBULENCE
from pyrelrl.flight.traces import Trace, read_trace, record_flight, write_trace
from pyrelrl.learn import (
    ALGORITHMS,
    Domain,
    QTable,
    clone,
    explore,
    export_policy,
    make_agent,
    seed_q,
    train,
)
from pyrelrl.paths import domain_dir


def experiments_dir() -> Path:
    """The shipped experiment configs."""
    return domain_dir("flight") / "experiments"


@dataclass(frozen=True)
class Learning:
    alpha: float = 0.1
    gamma: float = 0.9
    epsilon: float = 0.1
    lam: float = 0.9
    q_init: float = -1.0


@dataclass(frozen=True)
class TraceSpec:
    pilots: tuple[str, ...] = ("pid", "pid-noisy", "pid-laggy", "novice", "pid")
    turbulence: int = 10
    seed: int = 100
    files: tuple[str, ...] = ()


@dataclass(frozen=True)
class RActions:
    source: str = "bc"
    exploration: bool = True
    teacher: str = "pid"
    patience: int = 20
    max_exploration_flights: int = 200
    seed_q: bool = False
    prior: float = 0.0
    teach_during_training: bool = False


@dataclass(frozen=True)
class Experiment:
    """A validated experiment config."""

    name: str
    description: str
    rules: str
    mission: str
    turbulence: int
    aircraft: str
    seed: int
    episodes: int
    algorithm: str
    checkpoint_every: int
    block: int
    learning: Learning
    rewards: Rewards
    traces: TraceSpec
    r_actions: RActions
    path: Path | None = field(default=None, compare=False)

    @property
    def kinds(self) -> tuple[str, str]:
        return rule_set(self.rules)

    def resolve(self, ref: str) -> Path:
        """A path from the config, relative to the config file."""
        p = Path(ref)
        if not p.is_absolute() and self.path is not None:
            p = self.path.parent / p
        return p

    def load_mission(self) -> Mission:
        if self.mission.endswith(".toml"):
            return load_mission(self.resolve(self.mission))
        return builtin_mission(self.mission)

    def as_dict(self) -> dict[str, Any]:
        d = asdict(self)
        d.pop("path")
        return d


# -- validation ---------------------------------------------------------------------------------

_TYPES = {int: "an integer", float: "a number", str: "a string", bool: "true or false"}


class _V:
    def __init__(self, path: str) -> None:
        self.path = path

    def err(self, msg: str) -> ConfigError:
        return ConfigError(msg, self.path)

    def table(self, data: Mapping[str, Any], key: str, allowed: set[str]) -> Mapping[str, Any]:
        if key not in data:
            raise self.err(f"missing table [{key}]")
        t = data[key]
        if not isinstance(t, dict):
            raise self.err(f"key '{key}' must be a table")
        for k in t:
            if k not in allowed:
                raise self.err(f"unknown key '{key}.{k}'")
        for k in allowed:
            if k not in t:
                raise self.err(f"missing key '{key}.{k}'")
        return t

    def get(self, t: Mapping[str, Any], key: str, typ: type, where: str = "") -> Any:
        v = t[key]
        ok = isinstance(v, typ) and not (typ is not bool and isinstance(v, bool))
        if typ is float and isinstance(v, int) and not isinstance(v, bool):
            v, ok = float(v), True
        if not ok:
            raise self.err(f"key '{where}{key}' must be {_TYPES[typ]}, not {type(v).__name__}")
        return v

    def strings(self, t: Mapping[str, Any], key: str, where: str) -> tuple[str, ...]:
        v = t[key]
        if not isinstance(v, list) or not all(isinstance(x, str) for x in v):
            raise self.err(f"key '{where}{key}' must be an array of strings")
        return tuple(v)

    def check(self, cond: bool, msg: str) -> None:
        if not cond:
            raise self.err(msg)


_TOP = {
    "name": str,
    "description": str,
    "rules": str,
    "mission": str,
    "turbulence": int,
    "aircraft": str,
    "seed": int,
    "episodes": int,
    "algorithm": str,
    "checkpoint_every": int,
    "block": int,
}
_TABLES = {"learning", "rewards", "traces", "r_actions"}


def parse_experiment(data: Mapping[str, Any], path: str | Path = "<experiment>") -> Experiment:
    """Validate a decoded TOML document."""
    v = _V(str(path))
    for k in data:
        if k not in _TOP and k not in _TABLES:
            raise v.err(f"unknown key '{k}'")
    for k in _TOP:
        if k not in data:
            raise v.err(f"missing key '{k}'")
    top = {k: v.get(data, k, typ) for k, typ in _TOP.items()}
    v.check(
        top["rules"] in RULE_SETS,
        f"key 'rules' must be one of {', '.join(RULE_SETS)}, not '{top['rules']}'",
    )
    v.check(0 <= top["turbulence"] <= MAX_TURBULENCE, "key 'turbulence' must be in 0..10")
    v.check(top["aircraft"] in AIRCRAFT, f"unknown aircraft '{top['aircraft']}'")
    v.check(top["episodes"] >= 0, "key 'episodes' must not be negative")
    v.check(
        top["algorithm"] in ALGORITHMS, f"key 'algorithm' must be one of {', '.join(ALGORITHMS)}"
    )
    v.check(
        top["checkpoint_every"] > 0 and top["block"] > 0,
        "keys 'checkpoint_every' and 'block' must be positive",
    )

    lt = v.table(data, "learning", {"alpha", "gamma", "epsilon", "lam", "q_init"})
    learning = Learning(**{k: v.get(lt, k, float, "learning.") for k in lt})
    v.check(
        0 < learning.alpha <= 1
        and 0 <= learning.gamma <= 1
        and 0 <= learning.epsilon <= 1
        and 0 <= learning.lam <= 1,
        "learning rates must lie in [0, 1] (alpha > 0)",
    )

    rt = v.table(data, "rewards", {"goal", "step", "crash", "per_axis", "shaping"})
    rewards = Rewards(
        goal=v.get(rt, "goal", float, "rewards."),
        step=v.get(rt, "step", float, "rewards."),
        crash=v.get(rt, "crash", float, "rewards."),
        per_axis=v.get(rt, "per_axis", bool, "rewards."),
        shaping=v.get(rt, "shaping", float, "rewards."),
    )

    tt = v.table(data, "traces", {"pilots", "turbulence", "seed", "files"})
    pilots = v.strings(tt, "pilots", "traces.")
    for p in pilots:
        v.check(
            p in PILOT_NAMES,
            f"unknown pilot '{p}' in traces.pilots (known: {', '.join(PILOT_NAMES)})",
        )
    traces = TraceSpec(
        pilots,
        v.get(tt, "turbulence", int, "traces."),
        v.get(tt, "seed", int, "traces."),
        v.strings(tt, "files", "traces."),
    )
    v.check(0 <= traces.turbulence <= MAX_TURBULENCE, "key 'traces.turbulence' must be 0..10")

    at = v.table(
        data,
        "r_actions",
        {
            "source",
            "exploration",
            "teacher",
            "patience",
            "max_exploration_flights",
            "seed_q",
            "prior",
            "teach_during_training",
        },
    )
    ra = RActions(
        v.get(at, "source", str, "r_actions."),
        v.get(at, "exploration", bool, "r_actions."),
        v.get(at, "teacher", str, "r_actions."),
        v.get(at, "patience", int, "r_actions."),
        v.get(at, "max_exploration_flights", int, "r_actions."),
        v.get(at, "seed_q", bool, "r_actions."),
        v.get(at, "prior", float, "r_actions."),
        v.get(at, "teach_during_training", bool, "r_actions."),
    )
    v.check(ra.source in ("bc", "all"), "key 'r_actions.source' must be 'bc' or 'all'")
    v.check(ra.teacher in PILOT_NAMES, f"unknown teacher pilot '{ra.teacher}'")
    v.check(
        ra.patience > 0 and ra.max_exploration_flights >= 0, "exploration patience must be positive"
    )
    v.check(
        bool(pilots) or bool(traces.files) or (ra.source == "all" and not ra.seed_q),
        "BC and Q seeding need traces: traces.pilots or traces.files",
    )
    return Experiment(
        **top,
        learning=learning,
        rewards=rewards,
        traces=traces,
        r_actions=ra,
        path=Path(path) if str(path) != "<experiment>" else None,
    )


def load_experiment(path: str | Path) -> Experiment:
    """Read and validate an experiment TOML file."""
    path = Path(path)
    return parse_experiment(read_toml(path, "experiment config"), path)


# -- running ------------------------------------------------------------------------------------

SETUP_FILE = "setup.json"
INITIAL_Q = "initial_q.json"
POLICY_META = "policy.json"


def _traces(exp: Experiment, mission: Mission, out: Path) -> list[tuple[str, Trace]]:
    found = []
    for i, pilot in enumerate(exp.traces.pilots):
        tr = record_flight(mission, pilot, exp.traces.turbulence, exp.traces.seed + i, exp.aircraft)
        name = f"traces/{i:02d}_{pilot}.jsonl"
        write_trace(out / name, tr)
        found.append((name, tr))
    for ref in exp.traces.files:
        p = exp.resolve(ref)
        found.append((str(p), read_trace(p)))
    return found


def _prior(
    domain: Domain,
    tables: Mapping[str, QTable],
    traces: list[tuple[str, Trace]],
    kinds: tuple[str, str],
    weight: float,
) -> None:
    """Q(s, a) += weight * (share of the experts' frames in s that chose a)."""
    counts: dict[str, Counter[tuple[Any, int]]] = {k: Counter() for k in kinds}
    for name, tr in traces:
        for fr in trace_frames(tr, kinds, name):
            for k in kinds:
                s, _ = domain.rstate_and_actions(k, fr.state)
                rid = domain.covering(k, fr.state, fr.actions[k])
                if rid is not None:
                    counts[k][(s, rid)] += 1
    for k in kinds:
        totals: Counter[Any] = Counter()
        for (s, _), n in counts[k].items():
            totals[s] += n
        for (s, rid), n in counts[k].items():
            tables[k][s, rid] = tables[k][s, rid] + weight * n / totals[s]


def _fresh(out: Path) -> None:
    for name in (
        "learned.pl",
        SETUP_FILE,
        INITIAL_Q,
        "checkpoints/checkpoint.json",
        "checkpoints/checkpoint.prev.json",
    ):
        p = out / name
        if p.exists():
            p.unlink()


def prepare(
    exp: Experiment, domain: Domain, out: Path, progress: bool = False
) -> tuple[dict[str, QTable], dict[str, Any]]:
    """Traces, r-actions and initial Q-tables (the stage before RL); writes setup.json."""
    kinds = exp.kinds
    mission = exp.load_mission()
    t0 = time.monotonic()
    traces = (
        _traces(exp, mission, out)
        if (exp.r_actions.source == "bc" or exp.r_actions.seed_q or exp.r_actions.prior)
        else []
    )
    setup: dict[str, Any] = {
        "traces": [n for n, _ in traces],
        "trace_frames": sum(len(t.frames) for _, t in traces),
    }
    if exp.r_actions.source == "bc":
        frames = [f for n, tr in traces for f in trace_frames(tr, kinds, n)]
        clone(domain, frames, progress=progress, total=len(frames))
        setup["bc"] = count_by_kind(domain, kinds)
        if exp.r_actions.exploration:
            env = FlightEnv(
                mission,
                kinds,
                turbulence=exp.turbulence,
                aircraft=exp.aircraft,
                rewards=exp.rewards,
            )
            teacher = ScriptedTeacher(env, exp.r_actions.teacher)
            rep = explore(
                env,
                domain,
                teacher,
                seed=exp.seed,
                patience=exp.r_actions.patience,
                max_episodes=exp.r_actions.max_exploration_flights,
                progress=progress,
            )
            setup["exploration"] = {
                "flights": rep.episodes,
                "converged": rep.converged,
                "induced": rep.induced,
                "per_flight": rep.per_episode,
            }
    else:
        for k in kinds:
            domain.all_r_actions(k)
    setup["r_actions"] = count_by_kind(domain, kinds)
    tables = {k: QTable(exp.learning.q_init) for k in kinds}
    if exp.r_actions.seed_q:
        episodes = [trace_transitions(tr, kinds, exp.rewards) for _, tr in traces]
        setup["seed_q_skipped"] = seed_q(
            domain, tables, episodes, alpha=exp.learning.alpha, gamma=exp.learning.gamma
        )
    if exp.r_actions.prior:
        _prior(domain, tables, traces, kinds, exp.r_actions.prior)
    setup["prepare_seconds"] = round(time.monotonic() - t0, 2)
    atomic_write_text(out / INITIAL_Q, json.dumps({k: q.to_json() for k, q in tables.items()}))
    atomic_write_text(out / SETUP_FILE, json.dumps(setup, indent=1))
    return tables, setup


def run_experiment(
    exp: Experiment,
    out: str | Path,
    *,
    episodes: int | None = None,
    resume: bool = False,
    progress: bool = True,
) -> dict[str, Any]:
    """Prepare (unless resuming), train, write curves and export the policy into ``out``."""
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    if not resume:
        _fresh(out)
    domain = Domain(rules_path(), learned=out / "learned.pl")
    if resume and (out / SETUP_FILE).exists() and (out / INITIAL_Q).exists():
        setup = json.loads((out / SETUP_FILE).read_text(encoding="utf-8"))
        raw = json.loads((out / INITIAL_Q).read_text(encoding="utf-8"))
        tables = {k: QTable.from_json(v) for k, v in raw.items()}
    else:
        if resume:
            _fresh(out)
            domain = Domain(rules_path(), learned=out / "learned.pl")
        tables, setup = prepare(exp, domain, out, progress)
    n = exp.episodes if episodes is None else episodes
    lr = exp.learning
    hyper: dict[str, float] = {"alpha": lr.alpha, "gamma": lr.gamma, "epsilon": lr.epsilon}
    if exp.algorithm == "qlambda":
        hyper["lam"] = lr.lam
    agents = {
        k: make_agent(exp.algorithm, QTable.from_json(tables[k].to_json()), **hyper)
        for k in exp.kinds
    }
    env = FlightEnv(
        exp.load_mission(),
        exp.kinds,
        turbulence=exp.turbulence,
        aircraft=exp.aircraft,
        rewards=exp.rewards,
    )
    # Extension: the scripted teacher stays on during RL, answering (and inducing an r-action)
    # wherever none applies instead of ending the flight.
    teacher = (
        ScriptedTeacher(env, exp.r_actions.teacher) if exp.r_actions.teach_during_training else None
    )
    t0 = time.monotonic()
    result = train(
        env,
        domain,
        agents,
        episodes=n,
        seed=exp.seed,
        teacher=teacher,
        checkpoint_dir=out / "checkpoints",
        checkpoint_every=exp.checkpoint_every,
        resume=resume,
        progress=progress,
        no_action_reward=exp.rewards.crash,
        metric=lambda row: float(row.get("w100", 0.0)),
        label=f"training {exp.name}",
    )
    seconds = time.monotonic() - t0
    curves = learning_curves(result.history, exp.block)
    atomic_write_text(out / "curves.json", json.dumps(curves, indent=1))
    plot_curves(curves, out / "curves.png", exp.name)
    export_policy(domain, {k: a.q for k, a in agents.items()}, out)
    steps = sum(int(r["steps"]) for r in result.history[result.resumed_from :])
    meta = {
        "experiment": exp.name,
        "description": exp.description,
        "rules": exp.rules,
        "kinds": list(exp.kinds),
        "flights": len(result.history),
        "config": exp.as_dict(),
        "setup": setup,
        "r_actions_final": count_by_kind(domain, exp.kinds),
        "training": {
            "flights_this_run": n - result.resumed_from,
            "resumed_from": result.resumed_from,
            "seconds": round(seconds, 1),
            "steps": steps,
            "steps_per_second": round(steps / seconds, 1) if seconds else 0.0,
        },
    }
    atomic_write_text(out / POLICY_META, json.dumps(meta, indent=1))
    return meta


def learning_curves(history: list[dict[str, Any]], block: int) -> dict[str, Any]:
    """Per block of flights: mean within-100/200 rates and how many flights passed every goal
    within 100 ft laterally (aileron) and vertically (elevation), as in Figures 4-5."""
    blocks = []
    for start in range(0, len(history), block):
        rows = history[start : start + block]

        def mean(key: str, rows: list[dict[str, Any]] = rows) -> float:
            return round(sum(float(r.get(key, 0.0)) for r in rows) / len(rows), 4)

        blocks.append(
            {
                "first": start + 1,
                "last": start + len(rows),
                "pct_within_100ft": round(100 * mean("w100"), 2),
                "pct_within_200ft": round(100 * mean("w200"), 2),
                "pct_lateral_100ft": round(100 * mean("lat100"), 2),
                "pct_vertical_100ft": round(100 * mean("vert100"), 2),
                "all_goals_aileron": sum(bool(r.get("all_lat100")) for r in rows),
                "all_goals_elevation": sum(bool(r.get("all_vert100")) for r in rows),
                "crashes": sum(bool(r.get("crashed")) for r in rows),
                "no_action_ends": sum(int(r.get("no_action", 0)) > 0 for r in rows),
                "mean_steps": mean("steps"),
            }
        )
    return {"block": block, "flights": len(history), "blocks": blocks}


def plot_curves(curves: dict[str, Any], path: Path, title: str) -> bool:
    """PNG of the learning curves; False (and no file) when matplotlib is missing."""
    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        return False
    blocks = curves["blocks"]
    if not blocks:
        return False
    x = [b["last"] for b in blocks]
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(10, 4))
    a1.plot(x, [b["all_goals_aileron"] for b in blocks], "o-", label="aileron")
    a1.plot(x, [b["all_goals_elevation"] for b in blocks], "s-", label="elevation")
    a1.set_xlabel("flights")
    a1.set_ylabel(f"flights passing every goal (per {curves['block']})")
    a1.legend()
    a2.plot(x, [b["pct_within_100ft"] for b in blocks], "o-", label="within 100 ft")
    a2.plot(x, [b["pct_within_200ft"] for b in blocks], "s-", label="within 200 ft")
    a2.set_xlabel("flights")
    a2.set_ylabel("% of goals")
    a2.legend()
    fig.suptitle(title)
    fig.tight_layout()
    path.parent.mkdir(parents=True, exist_ok=True)
    atomic_savefig(fig, path, dpi=90)
    plt.close(fig)
    return True
