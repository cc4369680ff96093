"""Short training runs of the domains through the generic CLI (``pyrelrl train DOMAIN``), as
subprocesses, from each domain's ``tests/<domain>/reliability.toml``.

Shared by the crash-safety and determinism tests: the uninterrupted janus run of a domain is
made once per test session and serves as the reference of both.
"""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
CLI = [sys.executable, "-m", "pyrelrl.cli"]
DOMAINS = ("krk", "flight", "robot", "blocks")

# What must be identical between two runs of a domain: the run folder's outputs, the pipeline's
# own and those the domain's finish() writes.
CORE_OUTPUTS = ("qtable.json", "learned.pl", "policy.pl", "metrics.jsonl", "evaluations.jsonl")
DOMAIN_OUTPUTS = {
    "krk": (),
    "flight": ("curves.json", "mission.toml", "traces/00_discrete.jsonl"),
    "robot": ("lwr.json", "traces/navigate_00.jsonl"),
    "blocks": (),
}
EPISODES = {"krk": 250, "flight": 30, "robot": 10, "blocks": 300}
# Checkpoint intervals of the runs that get killed; the reference runs use the configs' own
# (larger) interval, so they write a checkpoint only after preparation and at the end.
CHECKPOINT_EVERY = {"krk": 25, "flight": 1, "robot": 1, "blocks": 10}
# Seconds: the most a kill waits after its checkpoint (about one checkpoint interval), and
# how long after the start a kill during start-up comes (between half of it and all of it:
# past the interpreter's start). Either comes sooner if the run starts its next checkpoint.
JITTER = {"krk": 0.05, "flight": 0.1, "robot": 0.15, "blocks": 0.05}
STARTUP = {"krk": 0.4, "flight": 1.0, "robot": 1.0, "blocks": 0.4}
# `pyrelrl eval DOMAIN` arguments of the determinism test (a second or two each).
EVAL_ARGS = {
    "krk": ["--episodes", "40", "--seed", "2", "--set", "environment.size=5"],
    "flight": ["--episodes", "2", "--seed", "1"],
    "robot": ["--episodes", "3", "--seed", "0"],
    "blocks": ["--episodes", "40", "--seed", "2", "--set", "environment.blocks=6"],
}


def config(domain: str) -> Path:
    return ROOT / "tests" / domain / "reliability.toml"


def outputs_of(domain: str) -> tuple[str, ...]:
    return CORE_OUTPUTS + DOMAIN_OUTPUTS[domain]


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
    *,
    resume: bool = False,
    frequent: bool = False,
    episodes: int | None = None,
) -> list[str]:
    """A short training run of ``domain`` into ``out``: ``episodes`` (default
    :data:`EPISODES`), ``frequent`` checkpoints (every :data:`CHECKPOINT_EVERY` episodes) or
    the config's own interval."""
    n = EPISODES[domain] if episodes is None else episodes
    cmd = [*CLI, "train", domain, "--config", str(config(domain)), "--out", str(out), "--quiet"]
    cmd += ["--set", f"training.episodes={n}"]
    if frequent:
        cmd += ["--set", f"training.checkpoint_every={CHECKPOINT_EVERY[domain]}"]
    return [*cmd, *(["--resume"] if resume else [])]


def outputs(domain: str, out: Path) -> dict[str, str | None]:
    """The run's outputs that must not differ (None for one the run did not write, e.g.
    evaluations.jsonl without periodic evaluation)."""
    return {
        name: (out / name).read_text(encoding="utf-8") if (out / name).exists() else None
        for name in outputs_of(domain)
    }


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
    seed: int,
    *,
    plan: tuple[str, ...] = ("mid", "startup", "mid"),
    episodes: int | None = None,
    backends: tuple[str, ...] = ("janus",),
) -> list[int | None]:
    """SIGKILLs at seeded moments, one per entry of ``plan``, then a resumed run to the end.

    The first start is a plain ``train``, every later one ``train --resume``, on ``backends``
    in turn. A ``"mid"`` start is killed mid-training, shortly after it wrote a checkpoint of
    a seeded episode or later (one seeded episode per consecutive slice of the run, so the
    kills move forward); a ``"startup"`` start is killed at a seeded moment of its start-up
    (loading, restoring the checkpoint). Returns the newest checkpoint's episode after each
    kill.
    """
    rng = np.random.default_rng(seed)
    total = EPISODES[domain] if episodes is None else episodes
    every = CHECKPOINT_EVERY[domain]
    marks = list(range(every, total - 2 * every, every))  # checkpoints well before the end
    slices = np.array_split(np.array(marks), plan.count("mid"))
    targets = iter(int(rng.choice(part)) for part in slices)
    fresh = train_cmd(domain, out, frequent=True, episodes=episodes)
    cmd = train_cmd(domain, out, resume=True, frequent=True, episodes=episodes)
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


_RUNS: dict[tuple[str, str, int], Path] = {}


def trained(domain: str, backend: str, factory: object, n: int = 1) -> Path:
    """The run folder of uninterrupted run ``n`` of ``domain`` on ``backend`` (made once per
    session; the janus run 1 is the reference of the crash tests too). ``factory`` is
    pytest's tmp_path_factory."""
    key = (domain, backend, n)
    if key not in _RUNS:
        out = factory.mktemp(f"{domain}-{backend}-{n}")  # type: ignore[attr-defined]
        run(train_cmd(domain, out), backend)
        _RUNS[key] = out
    return _RUNS[key]


def evaluation(domain: str, policy: Path, backend: str) -> dict:
    """``pyrelrl eval DOMAIN`` JSON of a run folder, without its volatile fields."""
    out = policy / f"eval-{backend}.json"
    run(
        [*CLI, "eval", domain, "--policy", str(policy), *EVAL_ARGS[domain], "--quiet"]
        + ["--json", str(out)],
        backend,
    )
    data = json.loads(out.read_text())
    for volatile in ("seconds", "wall_seconds", "time_s", "policy"):
        data.pop(volatile, None)
    return data
