"""Evaluating a learned flight policy: eval JSON, the chapter's Tables 1-2, Figures 3/6 plots."""

from __future__ import annotations

import json
import tempfile
import time
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Any

import numpy as np

from pyrelrl.engine import Prolog
from pyrelrl.errors import ConfigError
from pyrelrl.experiments.sweep import run_sweep
from pyrelrl.fileio import atomic_savefig
from pyrelrl.flight.fly import FlightResult, fly_mission
from pyrelrl.flight.mission import Mission, parse_mission
from pyrelrl.flight.relational import PolicyPilot, rule_set, rules_path
from pyrelrl.flight.sim import FlightSim
from pyrelrl.flight.traces import record_flight
from pyrelrl.learn import Domain, QTable, load_tables
from pyrelrl.paths import domain_dir
from pyrelrl.progress import Progress

# The chapter's Tables 1 and 2: per goal (% within 100 ft, % within 200 ft) at turbulence 0/5/10.
CHAPTER_TABLE1: dict[int, list[tuple[float, float]]] = {
    0: [(0, 100), (100, 100), (0, 100), (0, 0), (0, 100), (0, 0), (100, 100), (0, 100)],
    5: [(31, 75), (16, 41), (53, 62), (23, 35), (57, 91), (16, 33), (47, 74), (35, 58)],
    10: [(49, 89), (26, 46), (51, 70), (27, 46), (59, 95), (24, 47), (33, 66), (45, 61)],
}
CHAPTER_TABLE2: dict[int, list[tuple[float, float]]] = {
    0: [(0, 100), (100, 100), (100, 100), (0, 100)],
    5: [(66, 99), (17, 39), (38, 70), (51, 77)],
    10: [(74, 100), (29, 44), (46, 70), (39, 58)],
}
TURBULENCE_LEVELS = (0, 5, 10)


def shipped_policy_dir(name: str = "exp1") -> Path:
    """A policy shipped in ``domains/flight/policies``."""
    return domain_dir("flight") / "policies" / name


@dataclass
class Policy:
    """A trained policy folder loaded into Prolog."""

    folder: Path
    domain: Domain
    tables: dict[str, QTable]
    kinds: tuple[str, str]
    meta: dict[str, Any]

    @property
    def aircraft(self) -> str:
        return str(self.meta.get("config", {}).get("aircraft", "t6texan2"))


def load_policy(folder: str | Path, prolog: Prolog | None = None) -> Policy:
    """Read ``policy.json``, ``learned.pl`` and ``qtable.json`` of a policy folder."""
    folder = Path(folder)
    meta_path = folder / "policy.json"
    if not meta_path.is_file():
        raise ConfigError("not a policy folder (no policy.json)", folder)
    try:
        meta = json.loads(meta_path.read_text(encoding="utf-8"))
    except json.JSONDecodeError as exc:
        raise ConfigError(f"invalid JSON: {exc}", meta_path) from exc
    kinds = rule_set(str(meta.get("rules", "")))
    for name in ("learned.pl", "qtable.json"):
        if not (folder / name).is_file():
            raise ConfigError(f"policy folder lacks {name}", folder)
    domain = Domain(rules_path(), prolog=prolog)
    # Consult the clauses without taking ownership of the file (evaluation never induces).
    domain.prolog.consult(folder / "learned.pl")
    return Policy(folder, domain, load_tables(folder), kinds, meta)


def trial_seed(seed: int, trial: int) -> int:
    """Turbulence seed of one evaluation trial."""
    return int(np.random.SeedSequence([seed, trial, 5]).generate_state(1)[0])


def fly_policy(
    policy: Policy, mission: Mission, turbulence: int, seed: int, sim: FlightSim | None = None
) -> tuple[FlightResult, int]:
    """One greedy flight; returns the result and the number of steps without an r-action."""
    pilot = PolicyPilot(policy.domain, policy.tables, policy.kinds, seed)
    sim = sim or FlightSim(policy.aircraft)
    pilot.reset(seed)
    result = fly_mission(sim, mission, pilot, turbulence, seed)
    return result, pilot.no_action


def _outcome(res: FlightResult, no_action: int) -> dict[str, Any]:
    """What :func:`evaluate` keeps of one flight (JSON-able, so workers can return it)."""
    goals = [[g.index, g.within_100, g.within_200, g.miss_ft] for g in res.goals]
    return {"crashed": res.crashed, "no_action": no_action, "steps": res.steps, "goals": goals}


def mission_data(mission: Mission) -> dict[str, Any]:
    """The mission as the TOML tables :func:`parse_mission` reads (to hand it to a worker)."""
    return {
        "name": mission.name,
        "window_ft": mission.window_ft,
        "start": asdict(mission.start),
        "waypoint": [asdict(w) for w in mission.waypoints],
    }


def fly_trials(job: dict[str, Any]) -> list[dict[str, Any]]:
    """Sweep worker: load the policy and fly the trials ``job["trials"]`` of one evaluation."""
    policy = load_policy(job["policy"])
    mission = parse_mission(job["mission"], job.get("mission_file") or "<mission>")
    sim = FlightSim(policy.aircraft)
    return [
        _outcome(*fly_policy(policy, mission, job["turbulence"], trial_seed(job["seed"], i), sim))
        for i in job["trials"]
    ]


def _parallel_outcomes(
    policy: Policy,
    mission: Mission,
    turbulence: int,
    trials: int,
    seed: int,
    workers: int,
    progress: bool,
) -> list[dict[str, Any]]:
    chunks = [list(range(trials))[k :: workers * 4] for k in range(min(trials, workers * 4))]
    jobs = [
        {
            "id": f"chunk{k}",
            "policy": str(policy.folder),
            "mission": mission_data(mission),
            "mission_file": str(mission.path) if mission.path else None,
            "turbulence": turbulence,
            "seed": seed,
            "trials": chunk,
        }
        for k, chunk in enumerate(chunks)
    ]
    with tempfile.TemporaryDirectory(prefix="pyrelrl-eval-") as tmp:
        done = run_sweep(f"{__name__}:fly_trials", jobs, tmp, workers=workers, progress=progress)
    by_trial: dict[int, dict[str, Any]] = {}
    for job in jobs:
        by_trial.update(zip(job["trials"], done[job["id"]], strict=True))
    return [by_trial[i] for i in range(trials)]


def evaluate(
    policy: Policy,
    mission: Mission,
    *,
    turbulence: int,
    trials: int,
    seed: int = 0,
    progress: bool = False,
    workers: int = 1,
) -> dict[str, Any]:
    """Fly ``trials`` times; percentages over goals and trials (unreached goals are misses).

    With ``workers`` > 1 the trials run in that many processes (each with its own Prolog);
    every trial keeps its own turbulence seed, so the numbers equal the serial run's.
    """
    n = len(mission.waypoints)
    w100 = np.zeros(n)
    w200 = np.zeros(n)
    miss: list[list[float]] = [[] for _ in range(n)]
    t0 = time.monotonic()
    if workers > 1 and trials > 1:
        outcomes = _parallel_outcomes(policy, mission, turbulence, trials, seed, workers, progress)
    else:
        sim = FlightSim(policy.aircraft)
        bar = Progress(trials, f"eval {mission.name} T{turbulence}", enabled=progress)
        outcomes = []
        passed = 0
        for i in range(trials):
            o = _outcome(*fly_policy(policy, mission, turbulence, trial_seed(seed, i), sim))
            outcomes.append(o)
            passed += sum(g[1] for g in o["goals"])
            bar.update(1, w100=passed / (n * (i + 1)))
        bar.close()
    for o in outcomes:
        for index, within_100, within_200, miss_ft in o["goals"]:
            w100[index] += within_100
            w200[index] += within_200
            miss[index].append(miss_ft)
    t = max(1, trials)
    return {
        "mission": mission.name,
        "mission_file": str(mission.path) if mission.path else None,
        "policy": str(policy.folder),
        "turbulence": turbulence,
        "trials": trials,
        "seed": seed,
        "pct_within_100ft": round(100 * float(w100.sum()) / (n * t), 2),
        "pct_within_200ft": round(100 * float(w200.sum()) / (n * t), 2),
        "per_goal": [
            {
                "goal": i + 1,
                "pct_within_100ft": round(100 * float(w100[i]) / t, 2),
                "pct_within_200ft": round(100 * float(w200[i]) / t, 2),
                "median_miss_ft": round(float(np.median(miss[i])), 1) if miss[i] else None,
            }
            for i in range(n)
        ],
        "crashes": sum(bool(o["crashed"]) for o in outcomes),
        "no_action_steps": sum(int(o["no_action"]) for o in outcomes),
        "steps": sum(int(o["steps"]) for o in outcomes),
        "seconds": round(time.monotonic() - t0, 1),
    }


def chapter_average(table: dict[int, list[tuple[float, float]]], level: int) -> tuple[float, float]:
    rows = table[level]
    return (sum(r[0] for r in rows) / len(rows), sum(r[1] for r in rows) / len(rows))


def tables(
    policy: Policy,
    missions: tuple[Mission, Mission],
    *,
    trials: int = 100,
    seed: int = 0,
    progress: bool = False,
    workers: int = 1,
) -> dict[str, Any]:
    """Tables 1 and 2 (all turbulence levels) with the chapter's figures beside ours."""
    out: dict[str, Any] = {"trials": trials, "seed": seed, "policy": str(policy.folder)}
    for key, mission, chapter in (
        ("table1", missions[0], CHAPTER_TABLE1),
        ("table2", missions[1], CHAPTER_TABLE2),
    ):
        levels = {}
        for level in TURBULENCE_LEVELS:
            r = evaluate(
                policy,
                mission,
                turbulence=level,
                trials=trials,
                seed=seed,
                progress=progress,
                workers=workers,
            )
            ch = chapter[level] if len(chapter[level]) == len(mission.waypoints) else None
            r["chapter_per_goal"] = ch
            r["chapter_average"] = chapter_average(chapter, level)
            levels[str(level)] = r
        out[key] = {"mission": mission.name, "levels": levels}
    return out


def format_tables(result: dict[str, Any]) -> str:
    """Plain-text rendering: ours vs the chapter's, per goal and on average."""
    lines = []
    for key, title in (("table1", "Table 1"), ("table2", "Table 2")):
        t = result[key]
        lines.append(
            f"{title}: mission {t['mission']}, {result['trials']} trials per level "
            f"(ours / chapter, % within 100 ft | 200 ft)"
        )
        head = "Stage   " + "".join(
            f"| T{lv:<2} 100ft/ch.     200ft/ch.".ljust(27) for lv in TURBULENCE_LEVELS
        )
        lines.append(head)
        levels = t["levels"]
        n = len(levels["0"]["per_goal"])
        for i in range(n):
            cells = []
            for lv in TURBULENCE_LEVELS:
                r = levels[str(lv)]
                g = r["per_goal"][i]
                ch = r["chapter_per_goal"]
                c100 = f"{ch[i][0]:g}" if ch else "-"
                c200 = f"{ch[i][1]:g}" if ch else "-"
                cells.append(
                    f"| {g['pct_within_100ft']:5.1f}/{c100:<6} "
                    f"{g['pct_within_200ft']:5.1f}/{c200:<6}"
                )
            lines.append(f"Goal{i + 1:<4}" + "".join(cells))
        cells = []
        for lv in TURBULENCE_LEVELS:
            r = levels[str(lv)]
            a100, a200 = r["chapter_average"]
            cells.append(
                f"| {r['pct_within_100ft']:5.1f}/{a100:<6g} {r['pct_within_200ft']:5.1f}/{a200:<6g}"
            )
        lines.append("Aver.   " + "".join(cells))
        crashes = ", ".join(f"T{lv}: {levels[str(lv)]['crashes']}" for lv in TURBULENCE_LEVELS)
        lines.append(f"crashes {crashes}")
        lines.append("")
    return "\n".join(lines)


def plot_flights(
    policy: Policy,
    mission: Mission,
    path: str | Path,
    *,
    turbulence: int = 10,
    seed: int = 0,
    pilot: str = "pid",
) -> dict[str, Any]:
    """Figure 3/6-like PNG: expert trace and learned policy, plan view and altitude."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    expert = record_flight(mission, pilot, turbulence, seed, policy.aircraft)
    ex = [
        (f.raw["north_ft"], f.raw["east_ft"], f.raw["alt_ft"], f.raw["t_s"]) for f in expert.frames
    ]
    learned, _ = fly_policy(policy, mission, turbulence, seed)
    dt = 1.0 / 10
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(12, 5))
    a1.plot(
        [p[1] for p in ex], [p[0] for p in ex], "-", color="tab:blue", label=f"expert ({pilot})"
    )
    a1.plot(
        [p[1] for p in learned.trajectory],
        [p[0] for p in learned.trajectory],
        "--",
        color="tab:red",
        label="learned policy",
    )
    a1.plot(
        [w.east_ft for w in mission.waypoints],
        [w.north_ft for w in mission.waypoints],
        "ks",
        label="waypoints",
    )
    a1.set_xlabel("east (ft)")
    a1.set_ylabel("north (ft)")
    a1.set_aspect("equal", adjustable="datalim")
    a1.legend()
    a2.plot([p[3] for p in ex], [p[2] for p in ex], "-", color="tab:blue", label="expert")
    a2.plot(
        [i * dt for i in range(len(learned.trajectory))],
        [p[2] for p in learned.trajectory],
        "--",
        color="tab:red",
        label="learned policy",
    )
    for g in expert.goals:
        a2.plot(g.step * dt, mission.waypoints[g.index].altitude_ft, "bs", ms=5)
    for g in learned.goals:
        a2.plot(g.step * dt, mission.waypoints[g.index].altitude_ft, "rs", ms=5)
    a2.set_xlabel("time (s)")
    a2.set_ylabel("altitude (ft)")
    a2.legend()
    fig.suptitle(
        f"{mission.name}, turbulence {turbulence}: learned "
        f"{100 * learned.within_100_rate:.0f}% within 100 ft, expert "
        f"{100 * sum(g.within_100 for g in expert.goals) / len(mission.waypoints):.0f}%"
    )
    fig.tight_layout()
    Path(path).parent.mkdir(parents=True, exist_ok=True)
    atomic_savefig(fig, path, dpi=90)
    plt.close(fig)
    return {
        "png": str(path),
        "learned_pct_within_100ft": 100 * learned.within_100_rate,
        "learned_crashed": learned.crashed,
    }
