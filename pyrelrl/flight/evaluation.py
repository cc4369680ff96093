"""Greedy evaluation of a flight policy: ``trials`` flights of a mission, percentages per goal.

A policy is flown by :class:`~pyrelrl.flight.pilot.PolicyPilot` (the one greedy rule) with the
aircraft and rule set of its configuration. Trial ``i`` has its own turbulence seed, so
``workers`` > 1 (trials in separate processes, each with its own Prolog) gives the serial
numbers.
"""

from __future__ import annotations

import tempfile
import time
from dataclasses import asdict
from pathlib import Path
from typing import Any

import numpy as np

from pyrelrl.engine import Prolog
from pyrelrl.errors import InputError
from pyrelrl.experiments.sweep import check_backend, run_sweep
from pyrelrl.flight.fly import FlightResult, fly_mission
from pyrelrl.flight.mission import Mission, parse_mission
from pyrelrl.flight.pilot import PolicyPilot
from pyrelrl.flight.sections import environment, kinds_of
from pyrelrl.flight.sim import FlightSim
from pyrelrl.learn import Policy, RunConfig
from pyrelrl.learn.config import CONFIG_FILE, load_config
from pyrelrl.progress import Progress


def policy_config(folder: str | Path) -> RunConfig:
    """The configuration a policy folder was trained from (its ``config.toml``)."""
    from pyrelrl import registry

    return load_config(Path(folder) / CONFIG_FILE, lambda name: registry.get(name).schema())


def open_policy(folder: str | Path, prolog: Prolog | None = None) -> tuple[Policy, RunConfig]:
    """A policy folder loaded (close the policy when done) with its configuration."""
    config = policy_config(folder)
    return Policy.load(folder, prolog=prolog), config


def trial_seed(seed: int, trial: int) -> int:
    """Turbulence seed of one evaluation trial."""
    return int(np.random.SeedSequence([seed, trial, 5]).generate_state(1)[0])


def fly_policy(
    policy: Policy,
    config: RunConfig,
    mission: Mission,
    turbulence: int,
    seed: int,
    sim: FlightSim | None = None,
) -> tuple[FlightResult, int]:
    """One greedy flight; returns the result and the number of steps without an r-action."""
    pilot = PolicyPilot(policy, kinds_of(config), seed)
    sim = sim or environment(config).sim()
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
    policy, config = open_policy(job["policy"])
    with policy:
        mission = parse_mission(job["mission"], job.get("mission_file") or "<mission>")
        sim = environment(config).sim()
        turbulence, seed = job["turbulence"], job["seed"]
        return [
            _outcome(*fly_policy(policy, config, mission, turbulence, trial_seed(seed, i), sim))
            for i in job["trials"]
        ]


def _parallel_outcomes(
    folder: Path,
    mission: Mission,
    turbulence: int,
    trials: int,
    seed: int,
    workers: int,
    progress: bool,
    backend: str = "processes",
    address: str | None = None,
) -> list[dict[str, Any]]:
    chunks = [list(range(trials))[k :: workers * 4] for k in range(min(trials, workers * 4))]
    jobs: list[dict[str, Any]] = [
        {
            "id": f"chunk{k}",
            "policy": str(folder),
            "mission": mission_data(mission),
            "mission_file": str(mission.path) if mission.path else None,
            "turbulence": turbulence,
            "seed": seed,
            "trials": chunk,
        }
        for k, chunk in enumerate(chunks)
    ]
    with tempfile.TemporaryDirectory(prefix="pyrelrl-eval-") as tmp:
        done = run_sweep(
            f"{__name__}:fly_trials",
            jobs,
            tmp,
            workers=workers,
            progress=progress,
            backend=backend,
            address=address,
        )
    by_trial: dict[int, dict[str, Any]] = {}
    for job in jobs:
        by_trial.update(zip(job["trials"], done[job["id"]], strict=True))
    return [by_trial[i] for i in range(trials)]


def _serial_outcomes(
    policy: Policy,
    config: RunConfig,
    mission: Mission,
    turbulence: int,
    trials: int,
    seed: int,
    progress: bool,
) -> list[dict[str, Any]]:
    n = len(mission.waypoints)
    sim = environment(config).sim()
    bar = Progress(trials, f"eval {mission.name} T{turbulence}", enabled=progress)
    outcomes: list[dict[str, Any]] = []
    passed = 0
    for i in range(trials):
        o = _outcome(*fly_policy(policy, config, mission, turbulence, trial_seed(seed, i), sim))
        outcomes.append(o)
        passed += sum(g[1] for g in o["goals"])
        bar.update(1, w100=passed / (n * (i + 1)))
    bar.close()
    return outcomes


def evaluate(
    policy: Policy,
    config: RunConfig,
    mission: Mission,
    *,
    turbulence: int,
    trials: int,
    seed: int = 0,
    progress: bool = False,
    workers: int = 1,
    backend: str = "processes",
    address: str | None = None,
) -> dict[str, Any]:
    """Fly ``trials`` times; percentages over goals and trials (unreached goals are misses).

    ``config`` is the policy's (rule set, aircraft); with ``workers`` > 1 the trials run in
    that many processes, which load the policy from its folder; ``backend`` and ``address``
    go to :func:`~pyrelrl.experiments.sweep.run_sweep` (``"ray"``: Ray's workers).
    """
    check_backend(backend, address)
    n = len(mission.waypoints)
    t0 = time.monotonic()
    if workers > 1 and trials > 1:
        if policy.folder is None:
            raise InputError("parallel evaluation needs a policy folder (workers load it)")
        outcomes = _parallel_outcomes(
            policy.folder, mission, turbulence, trials, seed, workers, progress, backend, address
        )
    else:
        outcomes = _serial_outcomes(policy, config, mission, turbulence, trials, seed, progress)
    w100 = np.zeros(n)
    w200 = np.zeros(n)
    miss: list[list[float]] = [[] for _ in range(n)]
    for o in outcomes:
        for index, within_100, within_200, miss_ft in o["goals"]:
            w100[index] += within_100
            w200[index] += within_200
            miss[index].append(miss_ft)
    t = max(1, trials)
    return {
        "mission": mission.name,
        "mission_file": str(mission.path) if mission.path else None,
        "policy": str(policy.folder) if policy.folder is not None else None,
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
