"""Robot benchmark: relational environment steps per second against a bare pymunk step +
laser/sonar scan loop, in the same run. Writes JSON.

    scripts/run python benchmarks/robot.py --out benchmarks/results/robot.json

Stages, each timed separately on map1 navigate task 0 (episodes restarted when they end):
``physics_scan`` (World.step + World.sense: the physical limit), ``observation``
(+ landmarks, place classifier), ``env`` (RobotEnv.step: + route, state term),
``env_policy`` (+ ``Policy.act`` of the shipped navigate policy: Prolog r-state and
applicable r-actions, the greedy rule; a full evaluation decision).
"""

from __future__ import annotations

import argparse
import json
import platform
import sys
import time
from pathlib import Path
from typing import Any

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from pyrelrl.fileio import atomic_write_text  # noqa: E402
from pyrelrl.learn import Policy  # noqa: E402
from pyrelrl.robot.env import RobotEnv  # noqa: E402
from pyrelrl.robot.maps import load_map  # noqa: E402
from pyrelrl.robot.places import default_classifier  # noqa: E402
from pyrelrl.robot.route import route_action  # noqa: E402
from pyrelrl.robot.spec import shipped_policy  # noqa: E402
from pyrelrl.robot.world import World  # noqa: E402


def timed(fn, seconds: float) -> float:
    """Calls per second of ``fn`` over about ``seconds``."""
    for _ in range(20):
        fn()
    n, t0 = 0, time.perf_counter()
    while time.perf_counter() - t0 < seconds:
        for _ in range(20):
            fn()
        n += 20
    return n / (time.perf_counter() - t0)


def main(argv: list[str] | None = None) -> dict[str, Any]:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--seconds", type=float, default=3.0)
    ap.add_argument("--out", type=Path, default=ROOT / "benchmarks" / "results" / "robot.json")
    args = ap.parse_args(argv)
    m = load_map("map1")
    task = m.tasks[0]
    clf = default_classifier()

    world = World(m)
    world.reset(task, 0)

    def bare() -> None:
        if world.steps > 300:
            world.reset(task, 0)
        world.sense()
        world.step(0.3, 0.2)

    from pyrelrl.robot.landmarks import extract
    from pyrelrl.robot.places import place_features

    def observation() -> None:
        if world.steps > 300:
            world.reset(task, 0)
        rd = world.sense()
        extract(rd.laser, rd.sonar)
        clf.predict_index(place_features(rd.laser, rd.sonar))
        world.step(0.3, 0.2)

    env = RobotEnv(m, "navigate")
    env.reset(seed=0)
    state = {"s": None}

    def env_step() -> None:
        assert env.snap is not None
        _, _, te, tr, _ = env.step({"navigate": route_action(env.snap)})
        if te or tr:
            env.reset(seed=0)

    pol = Policy.load(shipped_policy("navigate"))
    rng = np.random.default_rng(0)
    env.reset(seed=0)
    state["s"] = env._observe()

    def env_policy() -> None:
        decision = pol.act("navigate", state["s"], rng)
        assert env.snap is not None
        action = route_action(env.snap) if decision.action is None else str(decision.action)
        s, _, te, tr, _ = env.step({"navigate": action})
        state["s"] = env.reset(seed=0)[0] if te or tr else s

    with pol:
        res = {
            "physics_scan_steps_per_s": timed(bare, args.seconds),
            "observation_steps_per_s": timed(observation, args.seconds),
            "env_steps_per_s": timed(env_step, args.seconds),
            "env_policy_steps_per_s": timed(env_policy, args.seconds),
        }
    res = {k: round(v, 1) for k, v in res.items()}
    res["env_vs_bare"] = round(res["env_policy_steps_per_s"] / res["physics_scan_steps_per_s"], 3)
    out = {
        "benchmark": "robot",
        "map": "map1",
        "control_hz": 10,
        "results": res,
        "python": platform.python_version(),
        "machine": platform.machine(),
        "note": "one process; decisions at 10 Hz, so steps/s / 10 = simulated s per wall s",
    }
    args.out.parent.mkdir(parents=True, exist_ok=True)
    atomic_write_text(args.out, json.dumps(out, indent=1) + "\n")
    print(json.dumps(out, indent=1))
    return out


if __name__ == "__main__":
    main()
