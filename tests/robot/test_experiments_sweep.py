"""``pyrelrl robot experiments`` on run_sweep: the map x policy trials in 2 processes and on
a real local Ray write the very files (JSON, Markdown, figures) of the serial run."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import pytest

from pyrelrl.robot import experiments
from pyrelrl.robot.experiments import run_experiments
from pyrelrl.robot.spec import shipped_policy

# Two trials (the first navigate task of two maps): enough to show the order is kept.
MAPS = ("map3", "map1")


def _run(out: Path, **kw: Any) -> dict[str, bytes]:
    run_experiments(
        out, {"navigate": shipped_policy("navigate")}, maps=MAPS, tasks=1, progress=False, **kw
    )
    return {p.name: p.read_bytes() for p in sorted(out.iterdir())}


@pytest.fixture(scope="module")
def serial(tmp_path_factory: pytest.TempPathFactory) -> dict[str, bytes]:
    return _run(tmp_path_factory.mktemp("serial"))


def test_serial_run_writes_every_output(serial: dict[str, bytes]) -> None:
    assert sorted(serial) == [
        "bars_navigate.png",
        "experiments.json",
        "paths_map1_navigate.png",
        "paths_map3_navigate.png",
        "summary.md",
    ]
    assert b"| map3 | navigate | continuous | 1 |" in serial["summary.md"]


def test_two_processes_write_the_serial_files(serial: dict[str, bytes], tmp_path: Path) -> None:
    assert _run(tmp_path, workers=2) == serial


def test_ray_writes_the_serial_files(
    serial: dict[str, bytes], local_ray: None, tmp_path: Path
) -> None:
    assert _run(tmp_path, workers=2, backend="ray") == serial


def test_cli_options_reach_run_experiments(
    cli: Any, monkeypatch: pytest.MonkeyPatch, tmp_path: Path
) -> None:
    seen: dict[str, Any] = {}

    def fake(out: Path, policies: dict[str, Path], **kw: Any) -> dict[str, Any]:
        seen.update(kw, policies=sorted(policies))
        return {"table": ""}

    monkeypatch.setattr(experiments, "run_experiments", fake)
    argv = ["robot", "experiments", "--out", str(tmp_path), "--no-plots", "--no-progress"]
    ray = ["--workers", "4", "--backend", "ray", "--address", "head:6379"]
    assert cli([*argv, "--maps", "map2", "--tasks", "2", *ray]) == 0
    assert seen["maps"] == ("map2",) and seen["tasks"] == 2
    assert (seen["workers"], seen["backend"], seen["address"]) == (4, "ray", "head:6379")
    assert cli(argv) == 0  # the defaults: the serial run of every map and task
    assert seen["maps"] == ("map1", "map2", "map3") and seen["tasks"] is None
    assert (seen["workers"], seen["backend"], seen["address"]) == (1, "processes", None)
    with pytest.raises(SystemExit):
        cli([*argv, "--workers", "0"])


def test_address_without_ray_is_refused(
    cli: Any, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    assert cli(["robot", "experiments", "--out", str(tmp_path), "--address", "head:6379"]) == 2
    assert "--address (a Ray cluster) needs --backend ray" in capsys.readouterr().err
