"""Experiment configs (strict validation), a short train + resume, eval JSON and the CLI."""

from __future__ import annotations

import json
import re
from pathlib import Path

import pytest

from pyrelrl.errors import ConfigError
from pyrelrl.flight import cli
from pyrelrl.flight.evaluate import evaluate, load_policy
from pyrelrl.flight.experiment import (
    experiments_dir,
    learning_curves,
    load_experiment,
    run_experiment,
)
from pyrelrl.flight.mission import load_mission
from tests.domain_runs import FLIGHT_MISSION as MISSION


def config_text(**over: str) -> str:
    base = (experiments_dir() / "exp3.toml").read_text(encoding="utf-8")
    base = base.replace('mission = "eight_goals"', 'mission = "short.toml"')
    base = base.replace("episodes = 1500", "episodes = 4")
    base = base.replace("checkpoint_every = 100", "checkpoint_every = 2")
    base = base.replace("block = 500", "block = 2")
    base = re.sub(r"pilots = \[.*\]", 'pilots = ["pid"]', base)
    for key, value in over.items():
        base = re.sub(rf"(?m)^{key} = .*$", f"{key} = {value}", base)
    return base


@pytest.fixture
def cfg_dir(tmp_path: Path) -> Path:
    (tmp_path / "short.toml").write_text(MISSION, encoding="utf-8")
    return tmp_path


def write(cfg_dir: Path, text: str, name: str = "exp.toml") -> Path:
    p = cfg_dir / name
    p.write_text(text, encoding="utf-8")
    return p


def test_shipped_configs_are_valid() -> None:
    names = sorted(p.stem for p in experiments_dir().glob("*.toml"))
    assert {"exp1", "exp2", "exp3", "exp4", "exp5"} <= set(names)
    for name in names:
        exp = load_experiment(experiments_dir() / f"{name}.toml")
        assert exp.episodes == 1500
    e4 = load_experiment(experiments_dir() / "exp4.toml")
    assert e4.r_actions.source == "all" and not e4.r_actions.seed_q
    assert load_experiment(experiments_dir() / "exp5.toml").r_actions.seed_q
    assert load_experiment(experiments_dir() / "exp2.toml").turbulence == 0
    assert not load_experiment(experiments_dir() / "exp3.toml").r_actions.exploration


@pytest.mark.parametrize(
    ("edit", "message"),
    [
        (lambda s: "bogus = 1\n" + s, "unknown key 'bogus'"),
        (
            lambda s: s.replace("[learning]", "[learning]\nbeta = 0.1"),
            "unknown key 'learning.beta'",
        ),
        (
            lambda s: s.replace("turbulence = 10\naircraft", 'turbulence = "high"\naircraft'),
            "key 'turbulence' must be an integer",
        ),
        (lambda s: s.replace("alpha = 0.1\n", 'alpha = "fast"\n'), "key 'learning.alpha' must be"),
        (lambda s: s.replace("per_axis = true", "per_axis = 1"), "rewards.per_axis' must be true"),
        (lambda s: s.replace("seed = 0\n", ""), "missing key 'seed'"),
        (lambda s: s.replace("patience = 20\n", ""), "missing key 'r_actions.patience'"),
        (lambda s: s.replace('rules = "chapter"', 'rules = "mine"'), "key 'rules' must be"),
        (lambda s: s.replace('pilots = ["pid"]', 'pilots = ["ace"]'), "unknown pilot 'ace'"),
        (lambda s: s.replace('source = "bc"', 'source = "some"'), "r_actions.source"),
        (lambda s: s.replace("name =", "name = = "), "invalid TOML"),
    ],
)
def test_validation_errors_name_the_file(cfg_dir: Path, edit, message: str) -> None:
    path = write(cfg_dir, edit(config_text()))
    with pytest.raises(ConfigError) as exc:
        load_experiment(path)
    assert message in str(exc.value)
    assert str(path) in str(exc.value)


def test_missing_config_file(tmp_path: Path) -> None:
    with pytest.raises(ConfigError, match="cannot read"):
        load_experiment(tmp_path / "nope.toml")


def test_train_resume_equals_uninterrupted_and_eval(cfg_dir: Path) -> None:
    exp = load_experiment(write(cfg_dir, config_text()))
    straight = cfg_dir / "straight"
    meta = run_experiment(exp, straight, progress=False)
    assert meta["flights"] == 4 and meta["setup"]["bc"]["al"] > 0
    parted = cfg_dir / "parted"
    run_experiment(exp, parted, episodes=2, progress=False)
    meta2 = run_experiment(exp, parted, resume=True, progress=False)
    assert meta2["training"]["resumed_from"] == 2
    for name in ("qtable.json", "learned.pl", "curves.json"):
        assert (straight / name).read_text() == (parted / name).read_text(), name
    curves = json.loads((straight / "curves.json").read_text())
    assert [b["first"] for b in curves["blocks"]] == [1, 3]

    policy = load_policy(straight)
    res = evaluate(policy, load_mission(cfg_dir / "short.toml"), turbulence=5, trials=2, seed=1)
    for key in (
        "mission",
        "turbulence",
        "trials",
        "pct_within_100ft",
        "pct_within_200ft",
        "per_goal",
        "crashes",
    ):
        assert key in res
    assert res["trials"] == 2 and len(res["per_goal"]) == 1
    assert set(res["per_goal"][0]) >= {"goal", "pct_within_100ft", "pct_within_200ft"}
    again = evaluate(policy, load_mission(cfg_dir / "short.toml"), turbulence=5, trials=2, seed=1)
    assert again["per_goal"] == res["per_goal"]

    out = cfg_dir / "eval.json"
    rc = cli.main(
        [
            "eval",
            "--policy",
            str(straight),
            "--mission",
            str(cfg_dir / "short.toml"),
            "--turbulence",
            "10",
            "--trials",
            "1",
            "--seed",
            "2",
            "--json",
            str(out),
            "--quiet",
        ]
    )
    assert rc == 0
    data = json.loads(out.read_text())
    assert data["turbulence"] == 10 and data["trials"] == 1 and data["mission"] == "short"


def test_cli_errors_are_clear(cfg_dir: Path, capsys) -> None:
    with pytest.raises(SystemExit):
        cli.main(["eval", "--turbulence", "11"])
    bad = write(cfg_dir, "bogus = 1\n" + config_text(), "bad.toml")
    assert cli.main(["train", "--config", str(bad), "--out", str(cfg_dir / "o")]) == 2
    assert "unknown key 'bogus'" in capsys.readouterr().err
    assert cli.main(["eval", "--policy", str(cfg_dir)]) == 2


def test_learning_curves_blocks() -> None:
    rows = [{"w100": 1.0, "w200": 1.0, "all_lat100": True, "steps": 10}] * 3 + [
        {"w100": 0.0, "w200": 0.5, "crashed": True, "steps": 4}
    ]
    c = learning_curves(rows, 2)
    assert [b["pct_within_100ft"] for b in c["blocks"]] == [100.0, 50.0]
    assert c["blocks"][1]["crashes"] == 1 and c["blocks"][0]["all_goals_aileron"] == 2


def test_teacher_during_training_fills_gaps(cfg_dir: Path) -> None:
    text = config_text(teach_during_training="true", rules='"extended"')
    exp = load_experiment(write(cfg_dir, text))
    meta = run_experiment(exp, cfg_dir / "taught", progress=False)
    before, after = meta["setup"]["r_actions"], meta["r_actions_final"]
    assert set(after) == {"al_x", "el_x"}
    assert all(after[k] >= before[k] for k in after)
    assert all(
        int(r["no_action"]) == 0
        for r in json.loads((cfg_dir / "taught" / "checkpoints" / "checkpoint.json").read_text())[
            "payload"
        ]["history"]
    )
