"""Short training runs of the three domains through their real CLIs, as subprocesses.

Shared by the crash-safety and determinism tests of the domains: the uninterrupted janus run
of a domain is made once per test session and serves as the reference of both.
"""

from __future__ import annotations

import json
import os
import re
import signal
import subprocess
import sys
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
CLI = [sys.executable, "-m", "pyrelrl.cli"]

# What must be identical between two runs of a domain (the policy folder's outputs).
OUTPUTS = {
    "krk": ("qtable.json", "learned.pl", "policy.pl"),
    "flight": ("qtable.json", "learned.pl", "policy.pl", "curves.json"),
    "robot": ("qtable.json", "learned.pl", "policy.pl", "lwr.json"),
}
EPISODES = {"krk": 250, "flight": 30, "robot": 10}
# Checkpoint intervals of the runs that get killed; the reference runs use the CLIs' defaults
# (flight: 1000 in its config), so they write a checkpoint only at the end.
CHECKPOINT_EVERY = {"krk": 25, "flight": 1, "robot": 1}
# Seconds: the most a kill waits after its checkpoint (about one checkpoint interval), and
# how long after the start a kill during start-up comes (between half of it and all of it:
# past the interpreter's start). Either comes sooner if the run starts its next checkpoint.
JITTER = {"krk": 0.05, "flight": 0.1, "robot": 0.15}
STARTUP = {"krk": 0.4, "flight": 1.0, "robot": 1.0}

# One short straight leg: a few hundred simulation steps per flight.
FLIGHT_MISSION = """name = "short"
window_ft = 100
[start]
altitude_ft = 5000
speed_kt = 180
heading_deg = 0
[[waypoint]]
north_ft = 4000
east_ft = 300
altitude_ft = 5050
"""

# The compact rule set with the teacher on during RL, so that training itself induces
# r-actions (the learned file changes between checkpoints, which resume must undo exactly).
FLIGHT_CONFIG = """name = "crash_short"
description = "tiny compact-rules run for the reliability tests"
rules = "compact"
mission = "short.toml"
turbulence = 10
aircraft = "t6texan2"
seed = 0
episodes = {episodes}
algorithm = "qlambda"
checkpoint_every = {every}
block = 10

[learning]
alpha = 0.1
gamma = 0.9
epsilon = 0.1
lam = 0.9
q_init = -30.0

[rewards]
goal = 20.0
step = -1.0
crash = -50.0
per_axis = true
shaping = 2.0

[traces]
pilots = ["discrete", "discrete"]
turbulence = 10
seed = 100
files = []

[r_actions]
source = "bc"
exploration = true
teacher = "discrete"
patience = 20
max_exploration_flights = 3
seed_q = false
prior = 20.0
teach_during_training = true
"""


@dataclass(frozen=True)
class Inputs:
    """Files shared by every run of a session: flight configs and mission, robot map, traces."""

    flight_config: Path  # checkpoint after every flight
    flight_config_default: Path  # checkpoint at the end only
    flight_mission: Path
    robot_map: Path
    robot_traces: Path


def make_inputs(folder: Path) -> Inputs:
    folder.mkdir(parents=True, exist_ok=True)
    (folder / "short.toml").write_text(FLIGHT_MISSION, encoding="utf-8")
    for name, every in (
        ("crash_short.toml", CHECKPOINT_EVERY["flight"]),
        ("short_1000.toml", 1000),
    ):
        text = FLIGHT_CONFIG.format(episodes=EPISODES["flight"], every=every)
        (folder / name).write_text(text, encoding="utf-8")
    robot_map = folder / "map1_small.toml"
    robot_map.write_text(small_robot_map(), encoding="utf-8")
    traces = folder / "robot_traces"
    run(
        [*CLI, "robot", "record", "--map", str(robot_map), "--task", "navigate", "--n", "2"]
        + ["--out", str(traces)]
    )
    return Inputs(
        folder / "crash_short.toml",
        folder / "short_1000.toml",
        folder / "short.toml",
        robot_map,
        traces,
    )


def small_robot_map() -> str:
    """The shipped map1 with only its first three navigation tasks (short ones)."""
    text = (ROOT / "domains" / "robot" / "maps" / "map1.toml").read_text(encoding="utf-8")
    head, *tasks = text.split("[[task]]")
    navigate = [task for task in tasks if 'kind = "navigate"' in task][:3]
    assert len(navigate) == 3, "map1 has fewer than three navigation tasks"
    head = re.sub(r"(?m)^name = .*$", 'name = "map1_small"', head)
    return head + "".join("[[task]]" + task for task in navigate)


def env_for(backend: str | None) -> dict[str, str]:
    env = {k: v for k, v in os.environ.items() if k != "PYRELRL_PROLOG"}
    if backend is not None:
        env["PYRELRL_PROLOG"] = backend
    return env


def run(cmd: list[str], backend: str | None = None) -> None:
    """Run a CLI to completion; a failure shows its stderr."""
    res = subprocess.run(cmd, env=env_for(backend), cwd=ROOT, capture_output=True, text=True)
    if res.returncode != 0:
        raise AssertionError(f"{' '.join(cmd[2:])} exited {res.returncode}:\n{res.stderr[-3000:]}")


def train_cmd(
    domain: str,
    out: Path,
    inputs: Inputs,
    *,
    resume: bool = False,
    frequent: bool = False,
    episodes: int | None = None,
) -> list[str]:
    """The command of a short training run of ``domain`` into ``out``: ``episodes`` (default
    :data:`EPISODES`), ``frequent`` checkpoints (every :data:`CHECKPOINT_EVERY` episodes) or
    the CLI's default interval."""
    n = str(EPISODES[domain] if episodes is None else episodes)
    every = ["--checkpoint-every", str(CHECKPOINT_EVERY[domain])] if frequent else []
    if domain == "krk":
        cmd = [*CLI, "krk", "train", "--size", "5", "--episodes", n]
        cmd += ["--trace-games", "30", "--seed", "4", *every, "--quiet"]
    elif domain == "flight":
        config = inputs.flight_config if frequent else inputs.flight_config_default
        cmd = [*CLI, "flight", "train", "--config", str(config), "--episodes", n, "--quiet"]
    elif domain == "robot":
        cmd = [*CLI, "robot", "train", "--task", "navigate", "--map", str(inputs.robot_map)]
        cmd += ["--traces", str(inputs.robot_traces), "--episodes", n]
        cmd += ["--seed", "3", *every, "--no-progress"]
    else:
        raise ValueError(domain)
    return [*cmd, "--out", str(out), *(["--resume"] if resume else [])]


def outputs(domain: str, out: Path) -> dict[str, str]:
    return {name: (out / name).read_text(encoding="utf-8") for name in OUTPUTS[domain]}


def checkpoint_episode(folder: Path) -> int | None:
    """The episode of the newest checkpoint in ``folder`` (None while there is none)."""
    for name in ("checkpoint.json", "checkpoint.prev.json"):
        try:
            return int(
                json.loads((folder / name).read_text(encoding="utf-8"))["payload"]["episode"]
            )
        except (FileNotFoundError, json.JSONDecodeError):
            continue  # between the rename to .prev and the atomic write of the new one
    return None


def kill_at(
    cmd: list[str],
    ckpt: Path,
    log: Path,
    *,
    episode: int | None,
    delay: float,
    backend: str = "janus",
    timeout: float = 300,
) -> int | None:
    """Start ``cmd`` (stderr to ``log``); once it has written a checkpoint of ``episode`` or
    later (right away when None), wait ``delay`` seconds, or less if it starts writing its
    next checkpoint first, and SIGKILL it. Returns the newest checkpoint's episode after the
    kill; raises when the process ended by itself first (the kill would have tested nothing).
    """
    latest = ckpt / "checkpoint.json"
    with log.open("wb") as err:
        proc = subprocess.Popen(
            cmd, env=env_for(backend), cwd=ROOT, stdout=subprocess.DEVNULL, stderr=err
        )
    try:
        deadline = time.monotonic() + timeout
        stamp = start = _stamp(latest)
        while episode is not None and proc.poll() is None and time.monotonic() < deadline:
            now = _stamp(latest)
            if now != stamp:
                stamp = now
                done = checkpoint_episode(ckpt)
                if done is not None and done >= episode and now != start:
                    break
            time.sleep(0.005)
        # A new stamp (or none: the old file was just renamed to .prev) means the next
        # checkpoint is being written: kill now, at most one checkpoint interval late.
        until = time.monotonic() + delay
        while proc.poll() is None and time.monotonic() < until and _stamp(latest) == stamp:
            time.sleep(0.002)
        if proc.poll() is not None:
            err = log.read_text(errors="replace")[-2000:]
            raise AssertionError(
                f"{' '.join(cmd[2:])} ended (rc {proc.returncode}) before the kill:\n{err}"
            )
        proc.send_signal(signal.SIGKILL)
        proc.wait()
        assert proc.returncode == -signal.SIGKILL
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.wait()
    return checkpoint_episode(ckpt)


def _stamp(path: Path) -> tuple[int, int] | None:
    try:
        st = path.stat()
    except FileNotFoundError:
        return None
    return st.st_ino, st.st_mtime_ns


def crash_and_resume(
    domain: str,
    out: Path,
    inputs: Inputs,
    seed: int,
    *,
    plan: tuple[str, ...] = ("mid", "startup", "mid"),
    episodes: int | None = None,
    backends: tuple[str, ...] = ("janus",),
) -> list[int | None]:
    """SIGKILLs at seeded moments, one per entry of ``plan``, then a resumed run to the end.

    The first start is a plain ``train``, every later one ``train --resume``, on ``backends``
    in turn. A ``"mid"`` start is killed mid-training, shortly after it wrote a
    checkpoint of a seeded episode or later (one seeded episode per consecutive slice of the
    run, so the kills move forward); a ``"startup"`` start is killed at a seeded moment of its
    start-up (loading, restoring the checkpoint). Returns the newest checkpoint's episode
    after each kill.
    """
    rng = np.random.default_rng(seed)
    total = EPISODES[domain] if episodes is None else episodes
    every = CHECKPOINT_EVERY[domain]
    marks = list(range(every, total - 2 * every, every))  # checkpoints well before the end
    slices = np.array_split(np.array(marks), plan.count("mid"))
    targets = iter(int(rng.choice(part)) for part in slices)
    fresh = train_cmd(domain, out, inputs, frequent=True, episodes=episodes)
    cmd = train_cmd(domain, out, inputs, resume=True, frequent=True, episodes=episodes)
    ckpt = out / "checkpoints"
    seen = []
    for i, kind in enumerate(plan):
        if kind == "mid":
            episode, delay = next(targets), float(rng.uniform(0.0, JITTER[domain]))
        else:
            episode, delay = None, float(rng.uniform(0.5, 1.0)) * STARTUP[domain]
        log = out.parent / f"{out.name}-killed-{i}.log"
        backend = backends[i % len(backends)]
        start = fresh if i == 0 else cmd
        seen.append(kill_at(start, ckpt, log, episode=episode, delay=delay, backend=backend))
    run(cmd, backends[len(plan) % len(backends)])
    return seen


_INPUTS: dict[str, Inputs] = {}
_RUNS: dict[tuple[str, str, int], Path] = {}


def session_inputs(factory: Any) -> Inputs:
    """The shared inputs, made once per test session (``factory``: tmp_path_factory)."""
    if "inputs" not in _INPUTS:
        _INPUTS["inputs"] = make_inputs(factory.mktemp("domain-inputs"))
    return _INPUTS["inputs"]


def trained(domain: str, backend: str, factory: Any, n: int = 1) -> Path:
    """The policy folder of uninterrupted run ``n`` of ``domain`` on ``backend`` (made once
    per session; the janus run 1 is the reference of the crash tests too)."""
    key = (domain, backend, n)
    if key not in _RUNS:
        out = factory.mktemp(f"{domain}-{backend}-{n}")
        run(train_cmd(domain, out, session_inputs(factory)), backend)
        _RUNS[key] = out
    return _RUNS[key]
