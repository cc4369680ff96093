"""Sweep benchmark: the speed-up of 2 workers over 1 for both backends, and the cost of a
training flight (the figure docs/cluster.md scales to a cluster).

    scripts/run python benchmarks/sweep.py [--chunks 8] [--flights-per-chunk 6]
        [--training-flights 20] [--out benchmarks/results/sweep.json]

The sweep is what ``pyrelrl flight eval --workers N --backend B`` runs: the shipped policy's
evaluation flights (8-goal mission, turbulence 10, seed 0) in chunks, each chunk one trial
of :func:`pyrelrl.flight.evaluation.fly_trials`. Each sweep is timed from the call of
``run_sweep`` to its return (worker start-up included, Ray's own start-up timed apart), on
a fresh result folder; both backends and both worker counts must give the same results.
Then one training run of experiment 1 (exploration cut to 10 flights), a sweep trial of one
worker with nothing else of ours running, gives the seconds per RL flight. About 5 min on
2 cores.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import tempfile
import time
from pathlib import Path
from typing import Any

from pyrelrl import registry
from pyrelrl.experiments.sweep import run_sweep
from pyrelrl.fileio import atomic_write_text
from pyrelrl.flight.evaluation import mission_data
from pyrelrl.flight.mission import builtin_mission

ROOT = Path(__file__).resolve().parent.parent
RESULTS = ROOT / "benchmarks" / "results"
TARGET = "pyrelrl.flight.evaluation:fly_trials"
TRAIN = "pyrelrl.experiments.sweep:train_trial"


def eval_jobs(chunks: int, per_chunk: int, turbulence: int = 10) -> list[dict[str, Any]]:
    """Evaluation flights of the shipped policy in ``chunks`` trials of ``per_chunk`` each."""
    policy = registry.get("flight").default_policy()
    mission = builtin_mission("eight_goals")
    return [
        {
            "id": f"chunk{k}",
            "policy": str(policy),
            "mission": mission_data(mission),
            "mission_file": None,
            "turbulence": turbulence,
            "seed": 0,
            "trials": list(range(k * per_chunk, (k + 1) * per_chunk)),
        }
        for k in range(chunks)
    ]


def timed_sweep(jobs: list[dict[str, Any]], workers: int, backend: str) -> tuple[float, Any]:
    """Seconds of one sweep on a fresh folder, and its results."""
    with tempfile.TemporaryDirectory(prefix="pyrelrl-bench-sweep-") as tmp:
        t0 = time.perf_counter()
        results = run_sweep(TARGET, jobs, tmp, workers=workers, progress=False, backend=backend)
        return time.perf_counter() - t0, results


def backend_speedup(jobs: list[dict[str, Any]], backend: str) -> tuple[dict[str, Any], Any]:
    """1 worker, then 2 (for Ray: a local Ray of that many CPUs each, started apart)."""
    seconds: dict[int, float] = {}
    init: dict[int, float] = {}
    first: Any = None
    for workers in (1, 2):
        if backend == "ray":
            import ray

            t0 = time.perf_counter()
            ray.init(num_cpus=workers, include_dashboard=False, log_to_driver=False)
            init[workers] = round(time.perf_counter() - t0, 2)
        try:
            seconds[workers], results = timed_sweep(jobs, workers, backend)
        finally:
            if backend == "ray":
                ray.shutdown()
        if first is None:
            first = results
        elif results != first:
            raise AssertionError(f"{backend}: 2 workers gave other results than 1")
        print(f"{backend}: {workers} worker(s) {seconds[workers]:.1f} s", flush=True)
    out: dict[str, Any] = {
        "seconds_1_worker": round(seconds[1], 2),
        "seconds_2_workers": round(seconds[2], 2),
        "speedup": round(seconds[1] / seconds[2], 3),
    }
    if init:
        out["ray_init_seconds"] = init
    return out, first


def seconds_per_training_flight(flights: int, seed: int = 0) -> dict[str, Any]:
    """One experiment-1 run (chapter rule set, turbulence 10) as a sweep trial of one worker
    (:func:`~pyrelrl.experiments.sweep.train_trial`, as on a cluster): its RL flights' cost."""
    trial = {
        "id": "exp1",
        "config": str(ROOT / "domains" / "flight" / "experiments" / "exp1.toml"),
        # Preparation (traces, cloning, exploration) is not what we time: exploration is cut.
        "overrides": [
            f"training.episodes={flights}",
            "r_actions.max_exploration_episodes=10",
            f"seed={seed}",
        ],
    }
    with tempfile.TemporaryDirectory(prefix="pyrelrl-bench-train-") as tmp:
        trial["scratch"] = tmp  # the worker's run folder, gone afterwards
        result = run_sweep(TRAIN, [trial], Path(tmp) / "results", workers=1, progress=False)
    t = result["exp1"]["training"]
    return {
        "config": "domains/flight/experiments/exp1.toml",
        "flights": t["episodes"],
        "seconds": t["seconds"],
        "steps": t["steps"],
        "seconds_per_flight": round(t["seconds"] / t["episodes"], 3),
        "steps_per_flight": round(t["steps"] / t["episodes"], 1),
        "preparation_seconds": result["exp1"]["prepare"].get("seconds"),
    }


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--chunks", type=int, default=8, help="trials per sweep")
    ap.add_argument(
        "--flights-per-chunk",
        type=int,
        default=6,
        help="a worker starts in seconds: trials long enough to pay",
    )
    ap.add_argument("--training-flights", type=int, default=20)
    ap.add_argument("--backends", default="processes,ray")
    ap.add_argument("--out", type=Path, default=RESULTS / "sweep.json")
    args = ap.parse_args()
    jobs = eval_jobs(args.chunks, args.flights_per_chunk)
    load_before = os.getloadavg()
    result: dict[str, Any] = {
        "machine": {
            "platform": platform.platform(),
            "python": platform.python_version(),
            "cpus": os.cpu_count(),
            # Others' jobs on the machine slow the 2-worker runs most: see the load.
            "load_average_before": [round(x, 2) for x in load_before],
        },
        "sweep": {
            "trial": TARGET,
            "trials": args.chunks,
            "flights_per_trial": args.flights_per_chunk,
            "mission": "eight_goals",
            "turbulence": 10,
        },
    }
    first: Any = None
    for backend in args.backends.split(","):
        result[backend], results = backend_speedup(jobs, backend)
        if first is None:
            first = results
        elif results != first:
            raise AssertionError(f"{backend} gave other results than the first backend")
    flights = args.chunks * args.flights_per_chunk
    result["sweep"]["eval_seconds_per_flight_1_worker"] = {
        b: round(result[b]["seconds_1_worker"] / flights, 3) for b in args.backends.split(",")
    }
    result["training"] = seconds_per_training_flight(args.training_flights)
    result["seconds_per_flight"] = result["training"]["seconds_per_flight"]
    result["machine"]["load_average_after"] = [round(x, 2) for x in os.getloadavg()]
    atomic_write_text(args.out, json.dumps(result, indent=1) + "\n")
    print(json.dumps(result, indent=1))


if __name__ == "__main__":
    main()
