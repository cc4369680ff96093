"""Flight benchmark: relational env steps/s vs a raw JSBSim run() loop, and Prolog's share.

    scripts/run python benchmarks/flight.py [--steps N] [--out benchmarks/results/flight.json]

Measures, in one process (per second of its CPU time, see ``clock``): (1) raw
``FGFDMExec.run()`` at 120 Hz, converted to 10 Hz agent steps (12 runs each); (2)
``FlightSim.step`` alone; (3) the full ``run_episode`` loop of the relational environment with
BC r-actions (chapter rule set, Q(lambda) learning), timing the Prolog call (both kinds'
r-states and applicable r-actions, one round trip) separately; (4) the same with all 1,200
r-actions.
"""

from __future__ import annotations

import argparse
import json
import platform
import time
from pathlib import Path

import jsbsim
import numpy as np

from pyrelrl.engine import Term, get_prolog
from pyrelrl.flight.demonstrations import trace_frames
from pyrelrl.flight.env import FlightEnv
from pyrelrl.flight.mission import builtin_mission
from pyrelrl.flight.sim import FlightSim
from pyrelrl.flight.terms import rules_path
from pyrelrl.flight.traces import record_flight
from pyrelrl.learn import Domain, QTable, clone, make_agent, run_episode

# The process's CPU time, not the wall clock: on a machine shared with other jobs the wall
# clock also counts the time this process waited for a core.
clock = time.process_time


def raw_jsbsim(steps: int) -> float:
    """Agent-equivalent steps/s of a bare run() loop (12 runs = one 10 Hz step)."""
    sim = FlightSim()
    sim.reset(builtin_mission("eight_goals").start)
    fdm = sim._fdm  # the bare FGFDMExec, trimmed and flying
    for _ in range(120):  # warm up
        fdm.run()
    t0 = clock()
    for _ in range(steps * 12):
        fdm.run()
    return steps / (clock() - t0)


def sim_only(steps: int) -> float:
    """FlightSim.step (12 runs + reading + crash checks) with a level stick, never crashed
    (a crashed sim returns at once, which would inflate the rate)."""
    sim = FlightSim()
    start = builtin_mission("eight_goals").start
    sim.reset(start, 10, 0)
    elapsed = 0.0
    for i in range(steps):
        t0 = clock()
        out = sim.step(0.0, 0.25)
        elapsed += clock() - t0
        if out.crashed:
            sim.reset(start, 10, i)
    return steps / elapsed


def env_only(steps: int, kinds=("al", "el")) -> float:
    """FlightEnv.step with a level stick and no Prolog or learning: the environment's own
    cost (simulator, navigation, state term, rewards), the ceiling of any loop over it."""
    env = FlightEnv(builtin_mission("eight_goals"), kinds, turbulence=10)
    level = {k: Term("move_stick", "nil") for k in kinds}
    env.reset(seed=0)
    t0 = clock()
    for i in range(steps):
        _, _, terminated, truncated, _ = env.step(level)
        if terminated or truncated:
            env.reset(seed=i)
    return steps / (clock() - t0)


class TimedDomain:
    """Wraps a Domain and accumulates the time spent in its Prolog calls."""

    def __init__(self, d: Domain) -> None:
        self.d = d
        self.seconds = 0.0
        self.calls = 0

    def __getattr__(self, name: str):
        return getattr(self.d, name)

    def rstate_and_actions(self, kind, state):
        t0 = clock()
        out = self.d.rstate_and_actions(kind, state)
        self.seconds += clock() - t0
        self.calls += 1
        return out

    def rstates_and_actions(self, kinds, state):
        t0 = clock()
        out = self.d.rstates_and_actions(kinds, state)
        self.seconds += clock() - t0
        self.calls += 1
        return out


def env_loop(domain: Domain, steps: int, kinds=("al", "el")) -> dict[str, float]:
    env = FlightEnv(builtin_mission("eight_goals"), kinds, turbulence=10)
    timed = TimedDomain(domain)
    agents = {k: make_agent("qlambda", QTable(-1.0), lam=0.9) for k in kinds}
    done = 0
    episode = 0
    t0 = clock()
    while done < steps:
        res = run_episode(
            env, timed, agents, np.random.default_rng(episode), seed=episode, max_steps=steps - done
        )
        done += res.steps
        episode += 1
    total = clock() - t0
    return {
        "steps": done,
        "episodes": episode,
        "steps_per_second": round(done / total, 1),
        "prolog_share": round(timed.seconds / total, 3),
        "prolog_us_per_call": round(1e6 * timed.seconds / max(1, timed.calls), 1),
    }


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--steps", type=int, default=20000)
    ap.add_argument("--out", default="benchmarks/results/flight.json")
    args = ap.parse_args()
    mission = builtin_mission("eight_goals")
    prolog = get_prolog("janus")
    with Domain(rules_path(), prolog=prolog) as bc:  # one open Domain per module at a time
        for i, pilot in enumerate(["pid", "pid-noisy", "pid-laggy", "novice", "pid"]):
            clone(bc, trace_frames(record_flight(mission, pilot, 10, 100 + i), ("al", "el")))
        n_bc = {k: len(bc.r_action_ids(k)) for k in ("al", "el")}
        result = {
            "jsbsim": jsbsim.__version__,
            "python": platform.python_version(),
            "raw_jsbsim_agent_steps_per_second": round(raw_jsbsim(args.steps), 1),
            "flightsim_steps_per_second": round(sim_only(args.steps), 1),
            "env_only_steps_per_second": round(env_only(args.steps), 1),
            "env_bc": {"r_actions": n_bc, **env_loop(bc, args.steps)},
        }
    with Domain(rules_path(), prolog=prolog) as every:
        every.all_r_actions("al")
        every.all_r_actions("el")
        result["env_all_1200"] = {"r_actions": 1200, **env_loop(every, args.steps // 2)}
    raw = result["raw_jsbsim_agent_steps_per_second"]
    result["env_bc"]["fraction_of_raw_jsbsim"] = round(
        result["env_bc"]["steps_per_second"] / raw, 3
    )
    Path(args.out).parent.mkdir(parents=True, exist_ok=True)
    Path(args.out).write_text(json.dumps(result, indent=1) + "\n", encoding="utf-8")
    print(json.dumps(result, indent=1))


if __name__ == "__main__":
    main()
