"""Reliability: kill -9 and resume, determinism across backends, crash-proof sweeps,
property tests of the r-state partition, a short soak."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from pyrelrl.engine import Term, get_prolog
from pyrelrl.experiments.sweep import run_sweep
from pyrelrl.learn import Domain
from tests.conftest import TOY_RULES

ROOT = Path(__file__).resolve().parent.parent


def _job(out: Path, *extra: str) -> list[str]:
    return [sys.executable, "-m", "tests.toy.jobs", str(out), "--episodes", "60", *extra]


def test_kill_9_then_resume_gives_the_uninterrupted_q_table(tmp_path):
    env = {**os.environ, "PYTHONPATH": str(ROOT)}
    whole = tmp_path / "whole"
    subprocess.run(_job(whole), check=True, env=env, cwd=ROOT)
    rng = np.random.default_rng(1)
    broken = tmp_path / "broken"
    kills = 0
    for _ in range(3):  # kill at random moments, each time after at least one checkpoint
        proc = subprocess.Popen(_job(broken, "--resume"), env=env, cwd=ROOT)
        deadline = time.monotonic() + 60
        checkpoint = broken / "ckpt" / "checkpoints" / "checkpoint.json"
        while not checkpoint.exists() and proc.poll() is None:
            if time.monotonic() > deadline:
                break
            time.sleep(0.02)
        time.sleep(float(rng.uniform(0.0, 0.4)))
        if proc.poll() is None:
            proc.send_signal(signal.SIGKILL)
            kills += 1
        proc.wait()
    subprocess.run(_job(broken, "--resume"), check=True, env=env, cwd=ROOT)
    assert kills >= 1
    assert json.loads((broken / "final.json").read_text()) == json.loads(
        (whole / "final.json").read_text()
    )
    assert (broken / "learned.pl").read_text() == (whole / "learned.pl").read_text()


def test_same_seed_same_q_table_on_both_backends(tmp_path):
    from tests.toy.jobs import train_toy

    janus = train_toy(tmp_path / "j", episodes=30, seed=5, resume=False, backend="janus")
    pyswip = train_toy(tmp_path / "p", episodes=30, seed=5, resume=False, backend="pyswip")
    again = train_toy(tmp_path / "j2", episodes=30, seed=5, resume=False, backend="janus")
    assert janus == pyswip == again


def test_sweep_reruns_a_killed_workers_trials_and_counts_each_once(tmp_path):
    trials = [
        {"id": f"t{i}", "seed": i, "marker_dir": str(tmp_path), "die_once": i == 1}
        for i in range(4)
    ]
    os.environ["PYTHONPATH"] = str(ROOT) + os.pathsep + os.environ.get("PYTHONPATH", "")
    results = run_sweep(
        "tests.toy.jobs:trial", trials, tmp_path / "results", workers=2, progress=False
    )
    assert sorted(results) == ["t0", "t1", "t2", "t3"]
    assert [results[f"t{i}"]["seed"] for i in range(4)] == [0, 1, 2, 3]
    assert len(list((tmp_path / "results").glob("trial-*.json"))) == 4
    # A second call finds everything done and runs nothing again.
    before = {p: p.stat().st_mtime_ns for p in (tmp_path / "results").iterdir()}
    assert (
        run_sweep("tests.toy.jobs:trial", trials, tmp_path / "results", progress=False) == results
    )
    assert before == {p: p.stat().st_mtime_ns for p in (tmp_path / "results").iterdir()}


grid_states = st.tuples(st.integers(4, 9)).flatmap(
    lambda n: st.tuples(st.just(n[0]), *[st.integers(0, n[0] - 1)] * 4)
)


@pytest.fixture(scope="module")
def toy_all():
    d = Domain(TOY_RULES, prolog=get_prolog("janus"))
    d.all_r_actions("nav")
    yield d
    d.reset_learned()


@settings(max_examples=200, deadline=None)
@given(grid_states)
def test_every_state_has_exactly_one_r_state(toy_all, s):
    n, x, y, gx, gy = s
    state = Term("grid", x, y, gx, gy, n)
    rs = toy_all.rstate("nav", state)
    assert [a.name for a in rs] == ["goal_x", "goal_y"]
    assert toy_all.rstate("nav", state) == rs
    assert toy_all.rstate_and_actions("nav", state)[0] == rs


@settings(max_examples=60, deadline=None)
@given(st.lists(grid_states, min_size=2, max_size=30))
def test_r_actions_without_postconditions_are_consistent(toy_all, states):
    terms = [Term("grid", x, y, gx, gy, n) for n, x, y, gx, gy in states]
    assert toy_all.consistency("nav", terms) == []


def test_short_soak_has_no_crash_or_leak(tmp_path):
    """50k calls per backend; the slowdown is measured by the benchmark, not asserted here."""
    out = tmp_path / "soak.json"
    subprocess.run(
        [
            sys.executable,
            str(ROOT / "benchmarks" / "soak.py"),
            "--calls",
            "50000",
            "--out",
            str(out),
        ],
        check=True,
        cwd=ROOT,
        capture_output=True,
    )
    result = json.loads(out.read_text())
    for row in result["runs"]:
        assert row["errors"] == 0
        assert row["rss_growth_mb"] < 50
        assert row["calls"] >= 50_000


def test_atomic_writes_replace_whole_files_with_ordinary_permissions(tmp_path):
    from pyrelrl.fileio import atomic_write_text

    target = tmp_path / "out.txt"
    atomic_write_text(target, "first")
    atomic_write_text(target, "second")
    assert target.read_text() == "second"
    mask = os.umask(0)
    os.umask(mask)
    assert target.stat().st_mode & 0o777 == 0o666 & ~mask
    assert [p.name for p in tmp_path.iterdir()] == ["out.txt"]  # no temporary file left
