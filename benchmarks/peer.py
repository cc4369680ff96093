"""Peer benchmark: pyrelrl's flight training loop against gymnasium-jsbsim and a bare JSBSim
loop, on the same aircraft (the T-6) and control rate (10 Hz), in one run. Writes JSON.

    scripts/run python benchmarks/peer.py [--steps N] [--passes P] [--baseline REF] [--out FILE]

gymnasium-jsbsim (0.1.1, the environment a user would otherwise pick) is installed into a
throwaway virtualenv of its own (``--peer-venv DIR`` keeps and reuses one), so it never
becomes a dependency of pyrelrl; it runs in a child process of that virtualenv.

Measured, each in alternating passes (a pass's rate is only ever lowered by other work on
the machine, so each stage's best pass counts):

* ``ours``: the flight training loop as ``pyrelrl train flight`` runs it: the chapter's rule
  set (kinds ``al`` and ``el``) with the r-actions cloned from five pilots' traces, one
  Watkins Q(lambda) learner per kind, ``run_episode`` on the 8-goal mission at turbulence
  10; Prolog computes both kinds' r-states and applicable r-actions every step, and the time
  in that call is ``prolog_share`` of the loop;
* ``env_only``: ``FlightEnv.step`` with a level stick, without Prolog or learning: the
  environment's own cost, the ceiling of any training loop over it;
* ``bare``: ``FGFDMExec.run()`` on the T-6 at our integration rate (120 Hz, 12 runs per
  10 Hz step): the simulator's own limit;
* ``peer``: gymnasium-jsbsim's ``HeadingControlTask`` without FlightGear, random actions
  from its (seeded) action space, on ``Aircraft('t6texan2', ...)`` at
  ``agent_interaction_freq=10`` (its integration rate is 60 Hz, half ours), and for
  reference on its defaults (Cessna 172P at 5 Hz and at 10 Hz) and on the T-6 with its
  integration rate raised to ours (``peer_t6_120hz``).

Rates are per second of the measuring process's CPU time (ours, the bare loop and the peer
alike), so that other jobs on the machine do not count. Simulated seconds per wall second =
agent steps per second / 10 Hz (/ 5 for the 5 Hz row). ``--baseline REF`` also times the
training loop of git commit REF (``git archive``d into the temporary folder, run in a process
of its own) in the same passes: ``speedup_vs_baseline``.
Targets (issue): ``ratio_vs_peer`` >= 1.0, ``ratio_vs_bare`` >= 0.5, ``prolog_share`` <= 0.15.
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

import jsbsim

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "benchmarks"))

from flight import env_loop, env_only, raw_jsbsim  # noqa: E402

from pyrelrl.engine import get_prolog  # noqa: E402
from pyrelrl.fileio import atomic_write_text  # noqa: E402
from pyrelrl.flight.demonstrations import trace_frames  # noqa: E402
from pyrelrl.flight.mission import builtin_mission  # noqa: E402
from pyrelrl.flight.terms import rules_path  # noqa: E402
from pyrelrl.flight.traces import record_flight  # noqa: E402
from pyrelrl.learn import Domain, clone  # noqa: E402

PEER = "gymnasium-jsbsim==0.1.1"
CONTROL_HZ = 10

# Runs in the peer's virtualenv: steps/s of HeadingControl with random actions per setting.
PEER_SCRIPT = r"""
import json, sys, time
import numpy as np
from gymnasium_jsbsim import constants
from gymnasium_jsbsim.aircraft import Aircraft, cessna172P
from gymnasium_jsbsim.environment import NoFGJsbSimEnv
from gymnasium_jsbsim.tasks import HeadingControlTask

steps = int(sys.argv[1])
t6 = Aircraft("t6texan2", "t6texan2", "T-6", 180)

def rate(aircraft, hz, sim_hz):
    constants.JSBSIM_DT_HZ = sim_hz  # read when an env and its simulation are made
    env = NoFGJsbSimEnv(HeadingControlTask, aircraft=aircraft, agent_interaction_freq=hz)
    env.action_space.seed(0)
    env.reset(seed=0)
    actions = [env.action_space.sample() for _ in range(1000)]
    for i in range(50):  # warm up
        env.step(actions[i])
    t0, done = time.process_time(), 0
    while done < steps:
        _, _, term, trunc, _ = env.step(actions[done % 1000])
        done += 1
        if term or trunc:
            env.reset()
    dt = time.process_time() - t0
    env.close()
    return {"steps_per_s": steps / dt, "sim_s_per_wall_s": steps / dt / hz,
            "agent_hz": hz, "integration_hz": sim_hz, "aircraft": aircraft.jsbsim_id}

out = {
    "peer_t6_10hz": rate(t6, 10, 60),
    "peer_t6_120hz": rate(t6, 10, 120),
    "peer_default_5hz": rate(cessna172P, 5, 60),
    "peer_default_10hz": rate(cessna172P, 10, 60),
}
print(json.dumps(out))
"""


# Runs the training-loop stage on another tree of pyrelrl (``--baseline``); its own
# benchmarks/flight.py times the loop, on the CPU clock like this file.
BASELINE_SCRIPT = r"""
import json, sys, time
time.perf_counter = time.process_time  # older trees timed the wall clock
sys.path.insert(0, sys.argv[1] + "/benchmarks")
from flight import env_loop
from pyrelrl.engine import get_prolog
from pyrelrl.flight.demonstrations import trace_frames
from pyrelrl.flight.mission import builtin_mission
from pyrelrl.flight.terms import rules_path
from pyrelrl.flight.traces import record_flight
from pyrelrl.learn import Domain, clone

mission = builtin_mission("eight_goals")
d = Domain(rules_path(), prolog=get_prolog("janus"))
for i, pilot in enumerate(["pid", "pid-noisy", "pid-laggy", "novice", "pid"]):
    clone(d, trace_frames(record_flight(mission, pilot, 10, 100 + i), ("al", "el")))
import pyrelrl
assert pyrelrl.__file__.startswith(sys.argv[1]), pyrelrl.__file__
print(json.dumps(env_loop(d, int(sys.argv[2]))))
"""


def baseline_tree(ref: str, folder: Path) -> Path:
    """The package, its Prolog and domains and the flight benchmark as of git ``ref``."""
    archive = subprocess.run(
        ["git", "-C", str(ROOT), "archive", ref, "pyrelrl", "domains", "prolog", "benchmarks"],
        check=True,
        capture_output=True,
    ).stdout
    folder.mkdir(parents=True, exist_ok=True)
    subprocess.run(["tar", "-x", "-C", str(folder)], input=archive, check=True)
    return folder


def baseline_loop(tree: Path, steps: int) -> dict[str, Any]:
    """One pass of the training loop of ``tree``, in a process of its own."""
    env = {**os.environ, "PYTHONPATH": str(tree)}
    out = subprocess.run(
        [sys.executable, "-c", BASELINE_SCRIPT, str(tree), str(steps)],
        cwd=tree,  # python -c puts the working folder first on sys.path
        env=env,
        check=True,
        capture_output=True,
        text=True,
    )
    row: dict[str, Any] = json.loads(out.stdout.strip().splitlines()[-1])
    return row


def peer_python(venv: Path) -> Path:
    """The peer virtualenv's python, created and filled when missing."""
    python = venv / "bin" / "python"
    if not python.exists():
        print(f"installing {PEER} into {venv} ...", file=sys.stderr)
        subprocess.run([sys.executable, "-m", "venv", str(venv)], check=True)
        subprocess.run(
            [str(python), "-m", "pip", "install", "-q", "--disable-pip-version-check", PEER],
            check=True,
        )
    return python


def peer_rates(python: Path, steps: int) -> dict[str, Any]:
    """One pass of every peer setting, in the peer's own process."""
    out = subprocess.run(
        [str(python), "-c", PEER_SCRIPT, str(steps)], check=True, capture_output=True, text=True
    )
    rows: dict[str, Any] = json.loads(out.stdout.strip().splitlines()[-1])
    return rows


def cloned_domain() -> Domain:
    """The chapter's rule set with the r-actions BC induces from five pilots' traces."""
    mission = builtin_mission("eight_goals")
    d = Domain(rules_path(), prolog=get_prolog("janus"))
    for i, pilot in enumerate(["pid", "pid-noisy", "pid-laggy", "novice", "pid"]):
        clone(d, trace_frames(record_flight(mission, pilot, 10, 100 + i), ("al", "el")))
    return d


def best(rows: list[dict[str, Any]], key: str) -> dict[str, Any]:
    """The pass with the highest ``key``."""
    return max(rows, key=lambda r: r[key])


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--steps", type=int, default=6000, help="agent steps per stage and pass")
    ap.add_argument("--passes", type=int, default=3)
    ap.add_argument("--peer-venv", type=Path, default=None, help="keep the peer's venv here")
    ap.add_argument("--baseline", metavar="REF", help="also time the loop of git commit REF")
    ap.add_argument("--out", type=Path, default=ROOT / "benchmarks" / "results" / "peer.json")
    args = ap.parse_args()
    with tempfile.TemporaryDirectory(prefix="pyrelrl-peer-") as tmp:
        python = peer_python(args.peer_venv or Path(tmp) / "venv")
        ours: list[dict[str, Any]] = []
        bare: list[float] = []
        peer: list[dict[str, Any]] = []
        before: list[dict[str, Any]] = []
        env_rates: list[float] = []
        tree = baseline_tree(args.baseline, Path(tmp) / "baseline") if args.baseline else None
        with cloned_domain() as d:
            r_actions = {k: len(d.r_action_ids(k)) for k in ("al", "el")}
            for p in range(args.passes):
                print(f"pass {p + 1}/{args.passes}", file=sys.stderr)
                ours.append(env_loop(d, args.steps))
                bare.append(raw_jsbsim(args.steps))
                env_rates.append(env_only(args.steps))
                peer.append(peer_rates(python, args.steps))
                if tree is not None:
                    before.append(baseline_loop(tree, args.steps))
    loop = best(ours, "steps_per_second")
    ours_sim = loop["steps_per_second"] / CONTROL_HZ
    bare_sim = max(bare) / CONTROL_HZ
    peer_rows = {k: max((p[k] for p in peer), key=lambda r: r["steps_per_s"]) for k in peer[0]}
    peer_sim = peer_rows["peer_t6_10hz"]["sim_s_per_wall_s"]
    result: dict[str, Any] = {
        "peer_sim_s_per_wall_s": round(peer_sim, 1),
        "ours_sim_s_per_wall_s": round(ours_sim, 1),
        "bare_sim_s_per_wall_s": round(bare_sim, 1),
        "ratio_vs_peer": round(ours_sim / peer_sim, 3),
        "ratio_vs_bare": round(ours_sim / bare_sim, 3),
        "prolog_share": loop["prolog_share"],
        # FlightEnv.step alone (level stick, no Prolog, no learning): what any loop over
        # this environment can reach at most.
        "env_only_sim_s_per_wall_s": round(max(env_rates) / CONTROL_HZ, 1),
        "env_only_ratio_vs_bare": round(max(env_rates) / CONTROL_HZ / bare_sim, 3),
        "targets": {"ratio_vs_peer": 1.0, "ratio_vs_bare": 0.5, "prolog_share_max": 0.15},
        "ours": {"r_actions": r_actions, "integration_hz": 120, **loop},
        "peer": {
            k: {m: round(v, 1) if isinstance(v, float) else v for m, v in row.items()}
            for k, row in peer_rows.items()
        },
        "passes": {
            "ours_steps_per_s": [r["steps_per_second"] for r in ours],
            "bare_steps_per_s": [round(b, 1) for b in bare],
            "peer_t6_10hz_steps_per_s": [round(p["peer_t6_10hz"]["steps_per_s"], 1) for p in peer],
        },
        "steps_per_pass": args.steps,
        "peer_package": PEER,
        "jsbsim": jsbsim.__version__,
        "python": platform.python_version(),
        "machine": platform.machine(),
        "measured": time.strftime("%Y-%m-%d"),
    }
    if before:
        old = best(before, "steps_per_second")
        result["baseline"] = {
            "ref": args.baseline,
            **old,
            "sim_s_per_wall_s": round(old["steps_per_second"] / CONTROL_HZ, 1),
            "ratio_vs_bare": round(old["steps_per_second"] / CONTROL_HZ / bare_sim, 3),
            "passes_steps_per_s": [r["steps_per_second"] for r in before],
        }
        result["speedup_vs_baseline"] = round(loop["steps_per_second"] / old["steps_per_second"], 3)
    result["met"] = {
        "ratio_vs_peer": result["ratio_vs_peer"] >= 1.0,
        "ratio_vs_bare": result["ratio_vs_bare"] >= 0.5,
        "prolog_share": result["prolog_share"] <= 0.15,
    }
    args.out.parent.mkdir(parents=True, exist_ok=True)
    atomic_write_text(args.out, json.dumps(result, indent=1) + "\n")
    print(json.dumps({k: result[k] for k in list(result)[:6]} | {"met": result["met"]}, indent=1))


if __name__ == "__main__":
    main()
