"""Jobs run in subprocesses by the reliability tests (training to kill, sweep trials)."""

from __future__ import annotations

import argparse
import json
import os
import signal
from pathlib import Path
from typing import Any

from examples.gridworld.gridworld import ExpertTeacher, GridEnv
from pyrelrl.engine import get_prolog
from pyrelrl.fileio import atomic_write_text
from pyrelrl.learn import Domain, WatkinsQLambda, train
from tests.conftest import TOY_RULES


def train_toy(out: Path, episodes: int, seed: int, resume: bool, backend: str) -> dict:
    d = Domain(TOY_RULES, prolog=get_prolog(backend), learned=out / "learned.pl")
    env = GridEnv()
    agents = {"nav": WatkinsQLambda()}
    train(
        env,
        d,
        agents,
        episodes=episodes,
        seed=seed,
        run=out / "ckpt",
        checkpoint_every=5,
        resume=resume,
        progress=False,
        teacher=ExpertTeacher(env),
    )
    q = agents["nav"].q.to_json()
    atomic_write_text(out / "final.json", json.dumps(q, sort_keys=True))
    return q


def trial(spec: dict[str, Any]) -> dict[str, Any]:
    """A sweep trial; kills its own process the first time when asked to (crash test)."""
    marker = Path(spec["marker_dir"]) / f"started-{spec['id']}"
    first_time = not marker.exists()
    marker.write_text("x")
    if spec.get("die_once") and first_time:
        os.kill(os.getpid(), signal.SIGKILL)
    out = Path(spec["marker_dir"]) / f"run-{spec['id']}"
    q = train_toy(out, episodes=10, seed=spec["seed"], resume=False, backend="janus")
    return {"entries": len(q["entries"]), "seed": spec["seed"], "pid": os.getpid()}


if __name__ == "__main__":
    ap = argparse.ArgumentParser()
    ap.add_argument("out", type=Path)
    ap.add_argument("--episodes", type=int, default=60)
    ap.add_argument("--seed", type=int, default=3)
    ap.add_argument("--resume", action="store_true")
    ap.add_argument("--backend", default="janus")
    a = ap.parse_args()
    train_toy(a.out, a.episodes, a.seed, a.resume, a.backend)
