"""Determinism of a whole domain run: the same seed gives the same Q-table and the same
evaluation JSON on both Prolog backends and across runs (KRK, through the CLI)."""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent


def _krk(backend: str, out: Path) -> tuple[dict, dict]:
    env = {**os.environ, "PYRELRL_PROLOG": backend}
    cli = [sys.executable, "-m", "pyrelrl.cli", "krk"]
    subprocess.run(
        [
            *cli,
            "train",
            "--size",
            "6",
            "--out",
            str(out),
            "--episodes",
            "30",
            "--trace-games",
            "40",
            "--eval-every",
            "0",
            "--seed",
            "4",
            "--quiet",
        ],
        check=True,
        env=env,
        cwd=ROOT,
        capture_output=True,
    )
    subprocess.run(
        [
            *cli,
            "eval",
            "--policy",
            str(out),
            "--size",
            "5",
            "--positions",
            "40",
            "--seed",
            "2",
            "--json",
            str(out / "eval.json"),
            "--quiet",
        ],
        check=True,
        env=env,
        cwd=ROOT,
        capture_output=True,
    )
    evaluation = json.loads((out / "eval.json").read_text())
    for volatile in ("seconds", "wall_seconds", "time_s", "policy"):  # paths and timings
        evaluation.pop(volatile, None)
    return json.loads((out / "qtable.json").read_text()), evaluation


def test_krk_same_seed_same_results_on_both_backends_and_runs(tmp_path):
    janus = _krk("janus", tmp_path / "j1")
    again = _krk("janus", tmp_path / "j2")
    pyswip = _krk("pyswip", tmp_path / "p")
    assert janus == again == pyswip
    assert (tmp_path / "j1" / "learned.pl").read_text() == (
        tmp_path / "p" / "learned.pl"
    ).read_text()
