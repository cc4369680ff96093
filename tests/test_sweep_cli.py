"""``pyrelrl sweep``: configurations x seeds trained as sweep trials, each run folder written
by the driver and the same as ``pyrelrl train`` makes."""

from __future__ import annotations

import json
import shutil
import subprocess

from pyrelrl.cli import main
from pyrelrl.learn import Policy
from pyrelrl.learn.export import relocated
from pyrelrl.paths import domain_dir

CONFIG = domain_dir("blocks") / "train.toml"
SHORT = ["--set", "training.episodes=30", "--set", "training.eval_every=0"]
SAME = ("learned.pl", "qtable.json", "policy.pl", "config.toml", "metrics.jsonl")


def test_sweep_runs_are_the_runs_train_makes(tmp_path, monkeypatch):
    monkeypatch.setenv("TMPDIR", str(tmp_path / "scratch"))  # the workers' run folders
    (tmp_path / "scratch").mkdir()
    out = tmp_path / "sweep"
    args = ["sweep", str(CONFIG), "--seeds", "0", "1", "--out", str(out), "--workers", "2"]
    assert main([*args, "--quiet", *SHORT]) == 0
    single = tmp_path / "single"
    assert (
        main(["train", "blocks", "--out", str(single), "--quiet", "--set", "seed=1", *SHORT]) == 0
    )
    for name in SAME:
        assert (out / "train-seed1" / name).read_bytes() == (single / name).read_bytes(), name
    assert (out / "train-seed0" / "qtable.json").read_bytes() != (
        single / "qtable.json"
    ).read_bytes()
    # The run folder is a policy folder from its new place, for Python and plain swipl.
    with Policy.load(out / "train-seed1") as policy:
        assert tuple(policy.kinds) == ("stack",)
    done = subprocess.run(
        ["swipl", "-g", "consult('load.pl'), halt"],
        cwd=out / "train-seed1",
        capture_output=True,
        text=True,
        check=False,
    )
    assert done.returncode == 0, done.stderr
    # Run again: every trial has its result, so nothing trains and the folders stay.
    before = (out / "train-seed0" / "policy.json").read_text()
    shutil.rmtree(tmp_path / "scratch")
    (tmp_path / "scratch").mkdir()
    assert main([*args, "--quiet", *SHORT]) == 0
    assert (out / "train-seed0" / "policy.json").read_text() == before
    assert not any((tmp_path / "scratch").iterdir())


def test_relocated_rebases_the_rules_paths(tmp_path):
    origin, there = tmp_path / "a" / "b" / "run", tmp_path / "elsewhere"
    meta = {"module": "m", "rules": "../../../rules.pl", "extra_rules": ["../../x.pl"]}
    files = relocated({"policy.json": json.dumps(meta), "load.pl": ""}, origin, there)
    moved = json.loads(files["policy.json"])
    assert (there / moved["rules"]).resolve() == (tmp_path / "rules.pl").resolve()
    assert (there / moved["extra_rules"][0]).resolve() == (tmp_path / "a" / "x.pl").resolve()
    assert f"'{moved['rules']}'" in files["load.pl"]


def test_sweep_refuses_a_bad_configuration_before_any_run(tmp_path, capsys):
    bad = tmp_path / "bad.toml"
    bad.write_text(CONFIG.read_text() + "\n[nonsense]\nx = 1\n")
    assert main(["sweep", str(CONFIG), str(bad), "--out", str(tmp_path / "o"), "--quiet"]) == 2
    err = capsys.readouterr().err
    assert "nonsense" in err and "bad.toml" in err
    assert not (tmp_path / "o").exists()


def test_an_address_without_the_ray_backend_is_refused(tmp_path, capsys):
    out = tmp_path / "o"
    argv = ["sweep", str(CONFIG), "--address", "head:6379", "--out", str(out), "--quiet"]
    assert main(argv) == 2
    assert "--backend ray" in capsys.readouterr().err
