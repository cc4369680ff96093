"""Sweep result files: one file per exact trial id, and stale results are run again."""

from __future__ import annotations

import json
import os
from pathlib import Path
from typing import Any

import pytest

from pyrelrl.experiments.sweep import _result_path, run_sweep

ROOT = Path(__file__).resolve().parent.parent
TARGET = "tests.toy.echo:echo_trial"


@pytest.fixture(autouse=True)
def _workers_find_tests(monkeypatch: pytest.MonkeyPatch) -> None:
    # Spawned workers import the trial function by module path.
    monkeypatch.setenv("PYTHONPATH", str(ROOT) + os.pathsep + os.environ.get("PYTHONPATH", ""))


def _runs(marker_dir: Path) -> list[str]:
    log = marker_dir / "runs.log"
    return log.read_text().splitlines() if log.exists() else []


def _sweep(trials: list[dict[str, Any]], tmp_path: Path) -> dict[str, Any]:
    return run_sweep(TARGET, trials, tmp_path / "results", workers=1, progress=False)


def test_ids_that_sanitize_alike_get_their_own_result_files(tmp_path: Path) -> None:
    ids = ["a/b", "a_b", "a b", "a:b"]
    trials = [{"id": i, "value": k, "marker_dir": str(tmp_path)} for k, i in enumerate(ids)]
    results = _sweep(trials, tmp_path)
    assert {i: results[i]["value"] for i in ids} == {i: k for k, i in enumerate(ids)}
    assert len({_result_path(tmp_path, i) for i in ids}) == len(ids)
    assert len(list((tmp_path / "results").glob("trial-*.json"))) == len(ids)
    # Done is done: a second call reruns none of them.
    assert _sweep(trials, tmp_path) == results
    assert sorted(_runs(tmp_path)) == sorted(ids)


def test_a_trial_whose_settings_changed_is_run_again(tmp_path: Path) -> None:
    old = [{"id": f"t{k}", "value": k, "marker_dir": str(tmp_path)} for k in range(2)]
    assert _sweep(old, tmp_path)["t1"]["value"] == 1
    new = [old[0], {**old[1], "value": 10}]
    results = _sweep(new, tmp_path)
    assert {i: r["value"] for i, r in results.items()} == {"t0": 0, "t1": 10}
    assert _runs(tmp_path).count("t0") == 1  # unchanged trial: its result is reused
    assert _runs(tmp_path).count("t1") == 2
    stored = json.loads(_result_path(tmp_path / "results", "t1").read_text())
    assert stored["trial"] == new[1]  # overwritten, not kept beside the stale one
    assert len(list((tmp_path / "results").glob("trial-*.json"))) == 2
    assert _sweep(new, tmp_path) == results
    assert len(_runs(tmp_path)) == 3


def test_an_unreadable_result_file_counts_as_not_done(tmp_path: Path) -> None:
    trials = [{"id": "t", "value": 1, "marker_dir": str(tmp_path)}]
    path = _result_path(tmp_path / "results", "t")
    path.parent.mkdir(parents=True)
    path.write_text("{not json")
    assert _sweep(trials, tmp_path)["t"]["value"] == 1
    assert _runs(tmp_path) == ["t"]
