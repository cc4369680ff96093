"""The sweep's Ray backend on a real local Ray: Prolog trials in Ray's worker processes give
the processes backend's results, the driver writes the result files, stale trials rerun.

``prolog_trial`` is imported by the workers (the tests package is on their PYTHONPATH).
"""

from __future__ import annotations

import json
import os
import threading
from pathlib import Path
from typing import Any

import pytest

from pyrelrl.experiments import sweep
from pyrelrl.experiments.sweep import _result_path, run_sweep

ROOT = Path(__file__).resolve().parent.parent
TARGET = "tests.test_sweep_ray:prolog_trial"


def prolog_trial(spec: dict[str, Any]) -> dict[str, Any]:
    """A few Q(lambda) episodes of the grid world, with this process's own Prolog engine."""
    from examples.gridworld.gridworld import ExpertTeacher, GridEnv
    from pyrelrl.engine import get_prolog
    from pyrelrl.learn import Domain, WatkinsQLambda, train
    from tests.conftest import TOY_RULES

    env = GridEnv()
    agents = {"nav": WatkinsQLambda()}
    with Domain(TOY_RULES, prolog=get_prolog("janus")) as domain:
        train(
            env,
            domain,
            agents,
            episodes=spec["episodes"],
            seed=spec["seed"],
            progress=False,
            teacher=ExpertTeacher(env),
        )
        r_actions = len(domain.r_action_ids("nav"))
    return {
        "q": agents["nav"].q.to_json(),
        "r_actions": r_actions,
        # Same on both backends: a separate process, on its main thread (Prolog's rule).
        "in_worker": os.getpid() != spec["driver_pid"],
        "main_thread": threading.current_thread() is threading.main_thread(),
    }


def _trials(episodes: int = 6) -> list[dict[str, Any]]:
    pid = os.getpid()
    return [{"id": f"s{k}", "seed": k, "episodes": episodes, "driver_pid": pid} for k in range(3)]


@pytest.fixture
def driver_writes(monkeypatch: pytest.MonkeyPatch) -> list[str]:
    """The result files written by this (the driver's) process."""
    written: list[str] = []
    real = sweep.atomic_write_text

    def record(path: str | Path, text: str) -> None:
        written.append(Path(path).name)
        real(path, text)

    monkeypatch.setattr(sweep, "atomic_write_text", record)
    return written


def _files(folder: Path) -> dict[str, str]:
    return {p.name: p.read_text() for p in sorted(folder.glob("trial-*.json"))}


def test_ray_results_equal_the_processes_backend_and_the_driver_writes_them(
    tmp_path: Path, local_ray: None, driver_writes: list[str]
) -> None:
    trials = _trials()
    by_ray = run_sweep(TARGET, trials, tmp_path / "ray", workers=2, progress=False, backend="ray")
    assert sorted(driver_writes) == sorted(_result_path(tmp_path, t["id"]).name for t in trials)
    assert all(r["in_worker"] and r["main_thread"] for r in by_ray.values())
    assert by_ray["s0"]["q"] != by_ray["s1"]["q"]  # the seeds matter, so equality means something
    driver_writes.clear()
    by_processes = run_sweep(TARGET, trials, tmp_path / "proc", workers=2, progress=False)
    assert driver_writes == []  # the processes backend's workers write their own files
    assert by_ray == by_processes
    # Byte for byte the same files under the same names.
    assert _files(tmp_path / "ray") == _files(tmp_path / "proc")
    assert len(_files(tmp_path / "ray")) == len(trials)


def test_ray_reruns_only_stale_or_missing_trials(
    tmp_path: Path, local_ray: None, driver_writes: list[str]
) -> None:
    folder = tmp_path / "results"
    trials = _trials(episodes=4)
    first = run_sweep(TARGET, trials, folder, progress=False, backend="ray")
    assert len(driver_writes) == 3
    # Done is done: nothing runs again.
    assert run_sweep(TARGET, trials, folder, progress=False, backend="ray") == first
    assert len(driver_writes) == 3
    # One trial's settings changed, one result file lost (as after a crash): only those rerun.
    changed = [trials[0], {**trials[1], "episodes": 5}, trials[2]]
    _result_path(folder, "s2").unlink()
    driver_writes.clear()
    again = run_sweep(TARGET, changed, folder, progress=False, backend="ray")
    assert sorted(driver_writes) == sorted(_result_path(folder, i).name for i in ("s1", "s2"))
    assert again["s0"] == first["s0"] and again["s2"] == first["s2"]
    stored = json.loads(_result_path(folder, "s1").read_text())
    assert stored["trial"] == changed[1]  # overwritten in place
    assert len(_files(folder)) == 3


def test_a_killed_ray_worker_loses_only_its_trial(tmp_path: Path, local_ray: None) -> None:
    # tests.toy.jobs:trial kills its own process the first time (a crash, not an error).
    trials = [
        {"id": f"t{i}", "seed": i, "marker_dir": str(tmp_path), "die_once": i == 1}
        for i in range(3)
    ]
    results = run_sweep(
        "tests.toy.jobs:trial", trials, tmp_path / "results", progress=False, backend="ray"
    )
    assert [results[f"t{i}"]["seed"] for i in range(3)] == [0, 1, 2]
    assert len(_files(tmp_path / "results")) == 3


def test_unknown_backend_is_refused(tmp_path: Path) -> None:
    with pytest.raises(ValueError, match="backend"):
        run_sweep(TARGET, _trials(), tmp_path, backend="dask", progress=False)


def test_missing_ray_is_a_clear_error(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    import sys

    monkeypatch.setitem(sys.modules, "ray", None)  # import ray now raises ModuleNotFoundError
    with pytest.raises(RuntimeError, match=r"pyrelrl\[sweep\]"):
        run_sweep(TARGET, _trials(), tmp_path, backend="ray", progress=False)


def test_flight_options_reach_run_sweep(monkeypatch: pytest.MonkeyPatch, tmp_path: Path) -> None:
    """``pyrelrl flight eval --backend ray --address A`` hands both to run_sweep."""
    from pyrelrl.flight import cli, evaluation

    seen: dict[str, Any] = {}

    def fake_sweep(target: str, jobs: list[dict[str, Any]], folder: Any, **kw: Any) -> Any:
        seen.update(kw, target=target)
        raise SystemExit(0)  # stop before any flying

    monkeypatch.setattr(evaluation, "run_sweep", fake_sweep)
    argv = ["eval", "--trials", "4", "--workers", "2", "--quiet", "--json", str(tmp_path / "o")]
    with pytest.raises(SystemExit):
        cli.main([*argv, "--backend", "ray", "--address", "head:6379"])
    assert seen["backend"] == "ray" and seen["address"] == "head:6379"
    assert seen["workers"] == 2 and seen["target"].endswith(":fly_trials")
    seen.clear()
    with pytest.raises(SystemExit):
        cli.main(["tables", "--trials", "2", "--workers", "2", "--quiet", "--backend", "ray"])
    assert seen["backend"] == "ray" and seen["address"] is None
    seen.clear()
    with pytest.raises(SystemExit):
        cli.main(argv)
    assert seen["backend"] == "processes" and seen["address"] is None


def test_flight_backend_option_is_checked() -> None:
    from pyrelrl.flight import cli

    with pytest.raises(SystemExit) as err:
        cli.main(["eval", "--backend", "dask"])
    assert err.value.code == 2


def test_train_trial_returns_the_run_folder_and_resumes_on_its_node(tmp_path: Path) -> None:
    """A training run as a trial (in this process: the grid world is registered here only)."""
    from examples.gridworld.gridworld import SPEC
    from pyrelrl import registry
    from tests.gridworld_support import GRID

    registry.register(SPEC)
    try:
        trial = {
            "id": "grid/s1",
            "config": str(GRID),
            "overrides": ["training.episodes=20", "training.eval_every=0", "seed=1"],
            "scratch": str(tmp_path / "node"),
        }
        first = sweep.train_trial(trial)
        assert first["training"]["episodes"] == 20
        assert {"config.toml", "learned.pl", "policy.json", "metrics.jsonl"} <= set(first["files"])
        out = sweep.write_run_files(json.loads(json.dumps(first)), tmp_path / "driver" / "s1")
        assert (out / "qtable.json").read_text() == first["files"]["qtable.json"]
        # Run there again (a rerun after the driver lost it): resumed from the checkpoint.
        again = sweep.train_trial(trial)
        assert again["files"]["qtable.json"] == first["files"]["qtable.json"]
        assert again["training"]["resumed_from"] == 20
    finally:
        registry.unregister(SPEC.name)
