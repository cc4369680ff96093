"""The robot's Figures 11-12 as bar charts: from an experiments.json (the shipped benchmark's
and a fresh one), by ``pyrelrl robot experiments`` and by its ``--from``."""

from __future__ import annotations

import copy
import json
from pathlib import Path

import pytest

from pyrelrl.cli import main
from pyrelrl.errors import InputError
from pyrelrl.robot.experiments import plot_paths, run_experiments
from pyrelrl.robot.figures import bar_values, read_experiments
from pyrelrl.robot.spec import shipped_policy

ROOT = Path(__file__).resolve().parents[2]
SHIPPED = ROOT / "benchmarks" / "results" / "robot_experiments.json"
PNG = b"\x89PNG\r\n\x1a\n"


def test_bar_values_are_the_rows_of_each_map_and_mode():
    data = read_experiments(SHIPPED)
    rows = {(r["map"], r["task"], r["mode"]): r for r in data["results"]}
    values = bar_values(data, "navigate")
    for mode in ("discrete", "continuous"):
        for i, m in enumerate(("map1", "map2", "map3")):
            row = rows[m, "navigate", mode]
            assert values["path_error"][mode][i] == row["path_error"]
            assert values["proximity_penalty"][mode][i] == abs(row["proximity_penalty"])
            assert values["time_s"][mode][i] == row["time_s"]


def test_from_an_existing_experiments_json(tmp_path: Path, capsys):
    out = tmp_path / "figs"
    assert main(["robot", "experiments", "--from", str(SHIPPED), "--out", str(out)]) == 0
    assert "bars_follow.png" in capsys.readouterr().out
    for task in ("navigate", "follow"):
        assert (out / f"bars_{task}.png").read_bytes()[:8] == PNG


def test_a_missing_row_is_named(tmp_path: Path):
    data = copy.deepcopy(read_experiments(SHIPPED))
    data["results"] = [
        r
        for r in data["results"]
        if (r["map"], r["task"], r["mode"]) != ("map2", "follow", "continuous")
    ]
    with pytest.raises(InputError, match="no follow continuous row for map[(]s[)] map2"):
        bar_values(data, "follow")
    bad = tmp_path / "experiments.json"
    bad.write_text(json.dumps({"table": "?"}))
    with pytest.raises(InputError, match="not the experiments.json of pyrelrl robot experiments"):
        read_experiments(bad)


def test_experiments_draw_the_bars(tmp_path: Path):
    data = run_experiments(
        tmp_path, {"navigate": shipped_policy("navigate")}, maps=("map3",), progress=False
    )
    assert (tmp_path / "bars_navigate.png").read_bytes()[:8] == PNG
    assert json.loads((tmp_path / "experiments.json").read_text())["results"] == data["results"]
    values = bar_values(data, "navigate")
    assert values["path_error"]["continuous"][0] < values["path_error"]["discrete"][0]


def test_paths_show_every_mode_evaluated(tmp_path: Path):
    line = [[1.0, 1.0], [2.0, 1.5], [3.0, 2.0]]
    three = {"expert": [line], "discrete": [line], "continuous": [line]}
    four = {**three, "triangulated": [[[1.0, 1.2], [2.5, 2.5]]]}
    (tmp_path / "a").mkdir()
    (tmp_path / "b").mkdir()
    (with_tri,) = plot_paths(tmp_path / "a", {("map1", "navigate"): four})
    (without,) = plot_paths(tmp_path / "b", {("map1", "navigate"): three})
    assert with_tri.read_bytes()[:8] == PNG == without.read_bytes()[:8]
    # A folder without triangulation.json is drawn with the other modes only.
    assert with_tri.read_bytes() != without.read_bytes()
