"""Robot benchmark: relational environment steps per second against a bare pymunk step +
laser/sonar scan loop, in the same run. Writes JSON.

    scripts/run python benchmarks/robot.py --baseline 469ec8c --out benchmarks/results/robot.json

Stages, each timed separately on map1 navigate task 0 (episodes restarted when they end):
``physics_scan`` (World.step + World.sense: the physical limit), ``observation``
(+ landmarks, place classifier), ``env`` (RobotEnv.step: + route, state term),
``env_policy`` (+ ``Policy.act`` of the shipped navigate policy: Prolog r-state and
applicable r-actions, the greedy rule; a full evaluation decision). Rates are steps per
CPU second of the process (:func:`timed`); ``env_step_vs_bare`` = env / physics_scan,
``env_vs_bare`` = env_policy / physics_scan.

``--baseline REF`` also times the package as of git commit REF (``git archive`` into a
temporary folder): each pass is a fresh worker process, the two trees alternate, and each
stage keeps its best pass, so that both are measured under the same load in one run.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import subprocess
import sys
import tempfile
import time
from pathlib import Path
from typing import Any

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
# A worker times the tree given by --tree (the baseline's copy) instead of this checkout.
_TREE = Path(sys.argv[sys.argv.index("--tree") + 1]) if "--tree" in sys.argv else ROOT
sys.path.insert(0, str(_TREE))

from pyrelrl.fileio import atomic_write_text  # noqa: E402
from pyrelrl.learn import Policy  # noqa: E402
from pyrelrl.robot.env import RobotEnv  # noqa: E402
from pyrelrl.robot.maps import load_map  # noqa: E402
from pyrelrl.robot.places import default_classifier  # noqa: E402
from pyrelrl.robot.route import route_action  # noqa: E402
from pyrelrl.robot.spec import shipped_policy  # noqa: E402
from pyrelrl.robot.world import World  # noqa: E402


def timed(fn, seconds: float, slice_s: float = 0.25) -> float:
    """Calls of ``fn`` per second of this process's CPU time: the best of slices of about
    ``slice_s`` over about ``seconds``. CPU time, and the best slice, because other jobs
    share the cores: wall time would measure their load rather than this code."""
    for _ in range(20):
        fn()
    best, t_end = 0.0, time.process_time() + seconds
    while time.process_time() < t_end:
        n, t0 = 0, time.process_time()
        while time.process_time() - t0 < slice_s:
            for _ in range(20):
                fn()
            n += 20
        best = max(best, n / (time.process_time() - t0))
    return best


def stages(seconds: float) -> dict[str, float]:
    """Steps per second of each stage, one pass."""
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
        return {
            "physics_scan_steps_per_s": timed(bare, seconds),
            "observation_steps_per_s": timed(observation, seconds),
            "env_steps_per_s": timed(env_step, seconds),
            "env_policy_steps_per_s": timed(env_policy, seconds),
        }


def summary(best: dict[str, float]) -> dict[str, float]:
    """Rounded rates plus shares of the bare loop: ``env_step_vs_bare`` (RobotEnv.step) and
    ``env_vs_bare`` (with the policy's decision, the figure this file has always kept)."""
    res = {k: round(v, 1) for k, v in best.items()}
    bare = res["physics_scan_steps_per_s"]
    res["env_step_vs_bare"] = round(res["env_steps_per_s"] / bare, 3)
    res["env_vs_bare"] = round(res["env_policy_steps_per_s"] / bare, 3)
    return res


def _worker(tree: Path, seconds: float) -> dict[str, float]:
    """One pass of :func:`stages` on ``tree`` in a fresh process."""
    cmd = [sys.executable, __file__, "--worker", "--tree", str(tree), "--seconds", str(seconds)]
    env = {**os.environ, "PYTHONPATH": str(tree)}
    out = subprocess.run(cmd, env=env, check=True, capture_output=True, text=True).stdout
    return json.loads(out.strip().splitlines()[-1])


def compare(ref: str, passes: int, seconds: float) -> dict[str, dict[str, float]]:
    """Best-of-``passes`` stage rates of git ``ref`` and of this checkout, alternating."""
    best: dict[str, dict[str, float]] = {"before": {}, "after": {}}
    with tempfile.TemporaryDirectory() as tmp:
        archive = subprocess.run(
            ["git", "-C", str(ROOT), "archive", ref, "pyrelrl", "domains", "prolog"],
            check=True,
            capture_output=True,
        ).stdout
        subprocess.run(["tar", "-x", "-C", tmp], input=archive, check=True)
        for _ in range(passes):
            for label, tree in (("before", Path(tmp)), ("after", ROOT)):
                for k, v in _worker(tree, seconds).items():
                    best[label][k] = max(best[label].get(k, 0.0), v)
    return {label: summary(b) for label, b in best.items()}


def main(argv: list[str] | None = None) -> dict[str, Any]:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--seconds", type=float, default=3.0)
    ap.add_argument("--passes", type=int, default=2, help="passes per tree; best kept")
    ap.add_argument("--baseline", metavar="REF", help="also time git commit REF (before)")
    ap.add_argument("--out", type=Path, default=ROOT / "benchmarks" / "results" / "robot.json")
    ap.add_argument("--worker", action="store_true", help=argparse.SUPPRESS)
    ap.add_argument("--tree", type=Path, help=argparse.SUPPRESS)
    args = ap.parse_args(argv)
    if args.worker:
        import pyrelrl

        assert Path(pyrelrl.__file__).is_relative_to(_TREE), pyrelrl.__file__
        print(json.dumps(stages(args.seconds)))
        return {}
    if args.baseline:
        both = compare(args.baseline, args.passes, args.seconds)
        res: dict[str, Any] = {**both["after"], "before": both["before"], "baseline": args.baseline}
    else:
        best: dict[str, float] = {}
        for _ in range(args.passes):
            for k, v in stages(args.seconds).items():
                best[k] = max(best.get(k, 0.0), v)
        res = summary(best)
    out = {
        "benchmark": "robot",
        "map": "map1",
        "control_hz": 10,
        "results": res,
        "python": platform.python_version(),
        "machine": platform.machine(),
        "note": "steps per CPU second of the process, best 0.25 s slice of "
        f"{args.passes} passes x {args.seconds} s per stage; decisions at 10 Hz, so "
        "steps/s / 10 = simulated s per s",
    }
    args.out.parent.mkdir(parents=True, exist_ok=True)
    atomic_write_text(args.out, json.dumps(out, indent=1) + "\n")
    print(json.dumps(out, indent=1))
    return out


if __name__ == "__main__":
    main()
