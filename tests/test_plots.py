"""``pyrelrl plot``: learning curves of run folders with seed bands, PNG + JSON; and
``pyrelrl train --tensorboard``: every metrics row as TensorBoard scalars."""

from __future__ import annotations

import json
import struct
import sys
from pathlib import Path

import numpy as np
import pytest

from pyrelrl.cli import main
from pyrelrl.errors import InputError
from pyrelrl.plots import learning_curves, metric_value, read_run

TRAIN = ["--quiet", "--set", "training.episodes=24", "--set", "training.eval_every=8"]
TRAIN += ["--set", "training.eval_episodes=3", "--set", "demonstrations.noise=0.5"]


@pytest.fixture(scope="module")
def runs(tmp_path_factory: pytest.TempPathFactory) -> dict[str, Path]:
    """Three Blocks World runs that differ only by seed, and one of another configuration."""
    tmp = tmp_path_factory.mktemp("runs")
    out = {}
    for seed in (1, 2, 3):
        out[f"seed{seed}"] = tmp / f"seed{seed}"
        assert (
            main(
                [
                    "train",
                    "blocks",
                    "--out",
                    str(out[f"seed{seed}"]),
                    *TRAIN,
                    "--set",
                    f"seed={seed}",
                ]
            )
            == 0
        )
    out["other"] = tmp / "other"
    assert (
        main(
            [
                "train",
                "blocks",
                "--out",
                str(out["other"]),
                *TRAIN,
                "--set",
                "demonstrations.episodes=3",
            ]
        )
        == 0
    )
    return out


def _column(folder: Path, key: str, name: str = "metrics.jsonl") -> list[float]:
    rows = [json.loads(line) for line in (folder / name).read_text().splitlines()]
    return [v for r in rows if (v := metric_value(r, key)) is not None]


def test_runs_differing_by_seed_are_one_curve_with_a_band(runs, tmp_path, capsys):
    png = tmp_path / "curves.png"
    folders = [str(runs[k]) for k in ("seed1", "seed2", "other", "seed3")]
    assert main(["plot", *folders, "--out", str(png), "--metric", "steps", "--window", "4"]) == 0
    assert "4 runs in 2 curves (steps, moving mean of 4)" in capsys.readouterr().out
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    data = json.loads(png.with_suffix(".json").read_text())
    seeds, other = data["groups"]
    assert seeds["seeds"] == [1, 2, 3] and seeds["label"] == "default: 3 seeds (1, 2, 3)"
    assert other["runs"] == [str(runs["other"])]
    # The band is the min and max over the seeds of each run's trailing mean of 4 episodes.
    smoothed = []
    for k in ("seed1", "seed2", "seed3"):
        steps = np.array(_column(runs[k], "steps"))
        smoothed.append([steps[max(0, i - 3) : i + 1].mean() for i in range(len(steps))])
    s = np.array(smoothed)
    assert seeds["episodes"] == 24
    assert np.allclose(seeds["mean"], s.mean(axis=0), atol=1e-6)
    assert np.allclose(seeds["min"], s.min(axis=0)) and np.allclose(seeds["max"], s.max(axis=0))
    ev = seeds["evaluations"]
    assert ev["after_episodes"] == [0, 8, 16, 24]
    per_seed = np.array(
        [_column(runs[k], "steps", "evaluations.jsonl") for k in ("seed1", "seed2", "seed3")]
    )
    assert np.allclose(ev["mean"], per_seed.mean(axis=0))


def test_labels_name_the_curves_in_order_and_must_match_their_number(runs, tmp_path):
    png = tmp_path / "labelled.png"
    folders = [str(runs[k]) for k in ("seed1", "other", "seed2")]
    argv = ["plot", *folders, "--out", str(png), "--label", "seeds 1, 2", "--label", "other"]
    assert main(argv) == 0
    data = json.loads(png.with_suffix(".json").read_text())
    assert [g["label"] for g in data["groups"]] == ["seeds 1, 2", "other"]
    assert main(argv[:-2]) == 2  # one label for two curves: refused, nothing written over
    assert json.loads(png.with_suffix(".json").read_text()) == data


def test_default_metric_is_the_domains_success_key(runs, tmp_path):
    curves = learning_curves([read_run(runs["seed1"])], "success", window=1)
    assert curves["groups"][0]["mean"] == _column(runs["seed1"], "success")
    out = tmp_path / "c.png"
    assert main(["plot", str(runs["seed1"]), "--out", str(out)]) == 0
    assert json.loads(out.with_suffix(".json").read_text())["metric"] == "success"


def test_evaluations_may_name_their_figure_otherwise(runs):
    """The evaluations' panel reads --eval-metric (the robot's success_rate against its
    episodes' success); a key the evaluations lack leaves the panel out."""
    run = read_run(runs["seed1"])
    steps = learning_curves([run], "success", window=1, eval_key="steps")
    assert steps["eval_metric"] == "steps"
    assert steps["groups"][0]["evaluations"]["mean"] == _column(
        runs["seed1"], "steps", "evaluations.jsonl"
    )
    assert (
        learning_curves([run], "success", window=1, eval_key="w100")["groups"][0]["evaluations"]
        is None
    )


def test_metric_values():
    row = {"episode": 3, "reward": {"al": 1.5, "el": -0.5}, "success": True, "steps": 7}
    assert metric_value(row, "reward") == 1.0
    assert metric_value(row, "reward.el") == -0.5
    assert metric_value(row, "success") == 1.0
    assert metric_value(row, "steps.x") is None and metric_value(row, "w100") is None


def test_an_unknown_metric_names_the_file_and_the_known_keys(runs):
    with pytest.raises(
        InputError,
        match=r"metrics.jsonl: no metric 'w100' in episode 0 "
        r"\(known: induced, no_action, reward, reward.stack, steps, success\)",
    ):
        learning_curves([read_run(runs["seed1"])], "w100")


def test_a_folder_without_metrics_is_refused(tmp_path):
    with pytest.raises(InputError, match="not a run folder"):
        read_run(tmp_path)


def test_a_broken_row_names_its_line(runs, tmp_path):
    bad = tmp_path / "bad"
    bad.mkdir()
    lines = (runs["seed1"] / "metrics.jsonl").read_text().splitlines()
    (bad / "metrics.jsonl").write_text("\n".join([lines[0], "{not json", *lines[1:]]) + "\n")
    with pytest.raises(InputError, match=r"bad/metrics.jsonl:2: not a JSON row"):
        read_run(bad)


def test_missing_matplotlib_is_a_one_line_error(runs, tmp_path, monkeypatch, capsys):
    monkeypatch.setitem(sys.modules, "matplotlib", None)
    assert main(["plot", str(runs["seed1"]), "--out", str(tmp_path / "x.png")]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert err == [
        "pyrelrl: error: pyrelrl plot needs matplotlib, which is not installed: "
        "pip install 'pyrelrl[plot]'"
    ]


def _scalars(folder: Path) -> dict[str, list[tuple[int, float]]]:
    """Every scalar of the TensorBoard event files in ``folder`` (TFRecord framing: length,
    its CRC, the Event, its CRC)."""
    from tensorboardX.proto import event_pb2

    tags: dict[str, list[tuple[int, float]]] = {}
    for path in sorted(folder.glob("events.out.tfevents.*")):
        data, i = path.read_bytes(), 0
        while i < len(data):
            (n,) = struct.unpack("<Q", data[i : i + 8])
            event = event_pb2.Event()
            event.ParseFromString(data[i + 12 : i + 12 + n])
            i += 12 + n + 4
            for v in event.summary.value:
                tags.setdefault(v.tag, []).append((event.step, v.simple_value))
    return tags


def test_tensorboard_logs_every_metrics_row(tmp_path):
    pytest.importorskip("tensorboardX")
    run, logs = tmp_path / "run", tmp_path / "tb"
    assert main(["train", "blocks", "--out", str(run), *TRAIN, "--tensorboard", str(logs)]) == 0
    tags = _scalars(logs)
    steps = _column(run, "steps")
    assert tags["train/steps"] == [(i, s) for i, s in enumerate(steps)]
    assert [v for _, v in tags["train/reward.stack"]] == pytest.approx(_column(run, "reward"))
    assert [e for e, _ in tags["eval/success"]] == [0, 8, 16, 24]


def test_missing_tensorboardx_is_a_one_line_error(tmp_path, monkeypatch, capsys):
    monkeypatch.setitem(sys.modules, "tensorboardX", None)
    argv = ["train", "blocks", "--out", str(tmp_path / "run"), *TRAIN]
    assert main([*argv, "--tensorboard", str(tmp_path / "tb")]) == 2
    assert capsys.readouterr().err.strip().splitlines() == [
        "pyrelrl: error: --tensorboard needs tensorboardX, which is not installed: "
        "pip install 'pyrelrl[tensorboard]'"
    ]
    assert not (tmp_path / "run").exists()
