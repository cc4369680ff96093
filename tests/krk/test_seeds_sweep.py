"""The KRK seeds benchmark (benchmarks/krk.py) on run_sweep: two tiny training seeds on a
real local Ray give the processes backend's figures, and the driver writes both policy
folders (rebased to where it puts them) from what the trials returned."""

from __future__ import annotations

import importlib
import json
from pathlib import Path
from types import ModuleType
from typing import Any

import pytest

from pyrelrl.learn import Policy

ROOT = Path(__file__).resolve().parents[2]
NO_ORACLE = ROOT / "domains" / "krk" / "train_no_oracle.toml"


@pytest.fixture(scope="module")
def krk() -> ModuleType:
    return importlib.import_module("benchmarks.krk")


def _trials(krk: ModuleType) -> list[dict[str, Any]]:
    """Seeds 0 and 1 of the no-oracle configuration: a few expert games and episodes, small
    samples, boards 5 and 8."""
    base = [
        (("training", "episodes"), 2),
        (("demonstrations", "games"), 2),
        (("training", "eval_episodes"), 2),
    ]
    trials: list[dict[str, Any]] = krk.seed_trials(
        NO_ORACLE, [0, 1], base, 1, positions=2, eval_seed=11, check_positions=3, sizes=(5, 8)
    )
    return trials


def _untimed(value: Any) -> Any:
    """``value`` without its wall-clock figures (the only ones that differ run to run)."""
    if isinstance(value, dict):
        return {k: _untimed(v) for k, v in value.items() if "second" not in k}
    if isinstance(value, list):
        return [_untimed(v) for v in value]
    return value


def _folder(path: Path) -> dict[str, Any]:
    files: dict[str, Any] = {p.name: p.read_text() for p in sorted(path.iterdir()) if p.is_file()}
    files["policy.json"] = _untimed(json.loads(files["policy.json"]))
    return files


@pytest.fixture(scope="module")
def by_processes(krk: ModuleType, tmp_path_factory: pytest.TempPathFactory) -> Any:
    out = tmp_path_factory.mktemp("processes")
    folders = [out / "policy", out / "policy" / "seed1"]
    runs = krk.train_seeds(_trials(krk), folders, workers=2)
    return runs, folders


def test_seeds_on_processes_write_loadable_policy_folders(by_processes: Any) -> None:
    runs, folders = by_processes
    assert [r["report"]["config"]["seed"] for r in runs] == [0, 1]
    assert len(runs[0]["report"]["curve"]) == 3  # eval_every 1: after 0, 1 and 2 episodes
    assert runs[1]["report"]["curve"] == []
    assert [len(r["transfer"]) for r in runs] == [2, 2]
    assert all("files" not in r and "origin" not in r for r in runs)
    for folder in folders:
        # Rebased: the driver-written folder loads (its rules found from where it lies).
        with Policy.load(folder) as policy:
            assert len(policy.tables["krk"]) > 0
    assert (folders[0] / "seed1" / "qtable.json").is_file()
    meta = json.loads((folders[0] / "policy.json").read_text())
    assert meta["name"] == "no_oracle" and meta["oracle_in_learner"] is False


def test_seeds_on_ray_equal_the_processes_backend(
    krk: ModuleType, by_processes: Any, local_ray: None, tmp_path: Path
) -> None:
    runs, folders = by_processes
    ray_folders = [tmp_path / "policy", tmp_path / "policy" / "seed1"]
    by_ray = krk.train_seeds(_trials(krk), ray_folders, workers=2, backend="ray")
    assert _untimed(by_ray) == _untimed(runs)
    assert runs[0]["all_8x8"] != runs[1]["all_8x8"] or runs[0]["report"] != runs[1]["report"]
    for mine, theirs in zip(ray_folders, folders, strict=True):
        assert _folder(mine) == _folder(theirs)
