"""Flight configurations (strict: file, key and line in every error), a short run through the
one pipeline with an exact resume, the learning curves, evaluation JSON and the CLI."""

from __future__ import annotations

import json
import re
from pathlib import Path

import pytest

from pyrelrl import registry
from pyrelrl.errors import ConfigError
from pyrelrl.flight import cli
from pyrelrl.flight.curves import learning_curves
from pyrelrl.flight.evaluation import evaluate, open_policy
from pyrelrl.flight.mission import load_mission
from pyrelrl.flight.sections import check
from pyrelrl.learn import pipeline
from pyrelrl.learn.config import load_config
from pyrelrl.paths import domain_dir

HERE = Path(__file__).resolve().parent
EXPERIMENTS = domain_dir("flight") / "experiments"
SPEC = registry.get("flight")


def run(*args, **kwargs) -> pipeline.RunSummary:
    """A pipeline run whose policy is closed (one open Domain per module)."""
    summary = pipeline.run(*args, **kwargs)
    summary.policy.close()
    return summary


def load(path: Path, *overrides: tuple[tuple[str, ...], object]):
    config = load_config(path, lambda name: registry.get(name).schema(), overrides)
    check(config)
    return config


def config_text(*edits: tuple[str, str]) -> str:
    """exp3 (chapter rules, BC only) cut down: one pid trace, the short leg, 4 flights; then
    each (old, new) of ``edits`` replaced once."""
    base = (EXPERIMENTS / "exp3.toml").read_text(encoding="utf-8")
    base = re.sub(r'(?m)^mission = "[a-z_]+"', 'mission = "short_leg.toml"', base)
    base = re.sub(r"(?m)^episodes = \d+", "episodes = 4", base)
    base = re.sub(r"(?m)^checkpoint_every = \d+", "checkpoint_every = 2", base)
    base = re.sub(r"(?m)^block = \d+", "block = 2", base)
    base = re.sub(r"pilots = \[.*\]", 'pilots = ["pid"]', base)
    for old, new in edits:
        assert base.count(old) == 1, old
        base = base.replace(old, new)
    return base


@pytest.fixture
def cfg_dir(tmp_path: Path) -> Path:
    (tmp_path / "short_leg.toml").write_text(
        (HERE / "short_leg.toml").read_text(encoding="utf-8"), encoding="utf-8"
    )
    return tmp_path


def write(cfg_dir: Path, text: str, name: str = "exp.toml") -> Path:
    p = cfg_dir / name
    p.write_text(text, encoding="utf-8")
    return p


def test_shipped_configs_are_valid() -> None:
    names = sorted(p.stem for p in EXPERIMENTS.glob("*.toml"))
    assert {"exp1", "exp2", "exp3", "exp4", "exp5", "exp1_compact", "exp1_extended"} <= set(names)
    configs = {name: load(EXPERIMENTS / f"{name}.toml") for name in names}
    assert all(c.training.episodes == 1500 and c.domain == "flight" for c in configs.values())
    assert all(c.training.no_action_reward == c.section("rewards").crash for c in configs.values())
    e4, e5 = configs["exp4"], configs["exp5"]
    assert e4.r_actions.source == "all" and e4.seeding.strategy == "none"
    assert e5.seeding.strategy == "returns" and e5.seeding.params.alpha == 0.1
    assert configs["exp2"].section("environment").turbulence == 0
    assert not configs["exp3"].r_actions.exploration
    compact = configs["exp1_compact"]
    assert compact.seeding.strategy == "prior" and compact.seeding.params.weight == 20.0
    assert compact.training.teacher and compact.section("demonstrations").teacher == "discrete"
    # The r-space reading of experiment 1 deviates from it in the keys its header lists only.
    deviations = configs["exp1_rspace"].differences(configs["exp1"])
    assert set(deviations) - {"name", "description"} == {
        "learning.decision_reward",
        "learning.decisions",
        "rewards.step",
    }, deviations
    onward = configs["exp1_rspace_continue"].differences(configs["exp1_rspace"])
    assert set(onward) - {"name", "description"} == {
        "r_actions.exploration_decisions",
        "training.no_action",
    }, onward
    default = load(SPEC.default_config())
    assert default.training.episodes == 600 and default.section("environment").rules == "compact"


@pytest.mark.parametrize(
    ("edit", "message", "key"),
    [
        (lambda s: "bogus = 1\n" + s, "unknown key 'bogus'", "bogus"),
        (
            lambda s: s.replace("[learning]", "[learning]\nbeta = 0.1"),
            "unknown key 'learning.beta'",
            "beta",
        ),
        (
            lambda s: s.replace("turbulence = 10   ", 'turbulence = "high"', 1),
            "key 'environment.turbulence' must be an integer",
            "turbulence",
        ),
        (lambda s: s.replace("turbulence = 10   ", "turbulence = 11", 1), "must be <= 10", "turb"),
        (
            lambda s: s.replace("alpha = 0.1\n", 'alpha = "fast"\n'),
            "key 'learning.alpha' must be",
            "alpha",
        ),
        (
            lambda s: s.replace("per_axis = true", "per_axis = 1"),
            "key 'rewards.per_axis' must be true or false",
            "per_axis",
        ),
        (lambda s: s.replace('rules = "chapter"', 'rules = "mine"'), "environment.rules", "rules"),
        (lambda s: s.replace('pilots = ["pid"]', 'pilots = ["ace"]'), "unknown pilot 'ace'", "pil"),
        (
            lambda s: s.replace('teacher = "pid"', 'teacher = "ace"'),
            "demonstrations.teacher",
            "teacher =",
        ),
        (lambda s: s.replace('source = "bc"', 'source = "some"'), "r_actions.source", "source"),
        (
            lambda s: s.replace('pilots = ["pid"]', "pilots = []"),
            "need traces",
            "[demonstrations]",
        ),
    ],
)
def test_errors_name_the_file_the_key_and_its_line(cfg_dir: Path, edit, message, key) -> None:
    text = edit(config_text())
    path = write(cfg_dir, text)
    line = next(i for i, row in enumerate(text.splitlines(), 1) if row.startswith(key))
    with pytest.raises(ConfigError) as exc:
        load(path)
    assert message in str(exc.value)
    assert f"{path}:{line}:" in str(exc.value)


def test_unreadable_configs_are_named(cfg_dir: Path) -> None:
    with pytest.raises(ConfigError, match="cannot read"):
        load(cfg_dir / "nope.toml")
    bad = write(cfg_dir, config_text().replace("name =", "name = = "))
    with pytest.raises(ConfigError, match="invalid TOML") as exc:
        load(bad)
    assert str(bad) in str(exc.value)
    missing = write(cfg_dir, config_text().replace("short_leg.toml", "gone.toml"))
    with pytest.raises(ConfigError, match="mission file not found"):
        SPEC.make_env(load(missing))


def test_exploratory_flights_may_fly_another_mission(cfg_dir: Path) -> None:
    config = load(write(cfg_dir, config_text()))
    assert SPEC.exploration_env(config).mission.name == SPEC.make_env(config).mission.name
    other = load(
        write(cfg_dir, config_text()), (("environment", "exploration_mission"), "eight_goals")
    )
    assert SPEC.exploration_env(other).mission.name == "eight-goals"
    assert SPEC.make_env(other).mission.name == "short"  # training and evaluation: unchanged
    assert "exploration_mission" not in config.to_toml()  # omitted at its default
    text = config_text(("[environment]\n", '[environment]\nexploration_mission = "nowhere"\n'))
    bad = write(cfg_dir, text)
    line = text.splitlines().index('exploration_mission = "nowhere"') + 1
    with pytest.raises(ConfigError, match=f"{bad}:{line}: no shipped mission 'nowhere'"):
        SPEC.exploration_env(load(bad))


def test_train_resume_equals_uninterrupted_and_eval(cfg_dir: Path) -> None:
    config = load(write(cfg_dir, config_text()))
    straight = run(SPEC, config, cfg_dir / "straight", progress=False)
    assert straight.training["episodes"] == 4 and straight.prepare["cloning"]["induced"]["al"] > 0
    parted = cfg_dir / "parted"
    run(SPEC, config, parted, progress=False, stop_at=2)
    resumed = run(SPEC, config, parted, resume=True, progress=False)
    assert resumed.training["resumed_from"] == 2
    for name in ("qtable.json", "learned.pl", "policy.pl", "curves.json", "metrics.jsonl"):
        assert (cfg_dir / "straight" / name).read_text() == (parted / name).read_text(), name
    curves = json.loads((parted / "curves.json").read_text())
    assert [b["first"] for b in curves["blocks"]] == [1, 3]
    meta = json.loads((parted / "policy.json").read_text())
    assert meta["report"]["flights"] == 4 and meta["report"]["mission_file"] == "mission.toml"
    assert (parted / "traces" / "00_pid.jsonl").is_file()

    policy, pconfig = open_policy(parted)
    with policy:
        mission = load_mission(cfg_dir / "short_leg.toml")
        res = evaluate(policy, pconfig, mission, turbulence=5, trials=2, seed=1)
        again = evaluate(policy, pconfig, mission, turbulence=5, trials=2, seed=1)
        figures = SPEC.evaluate(policy, pconfig, episodes=2, seed=1, progress=False)
    assert res["trials"] == 2 and len(res["per_goal"]) == 1 and res["steps"] > 0
    assert set(res["per_goal"][0]) >= {"goal", "pct_within_100ft", "pct_within_200ft"}
    assert again["per_goal"] == res["per_goal"]
    # The domain's figures: the configured mission (its copy in the folder) at turbulence 10.
    assert figures["mission"] == "short" and figures["turbulence"] == 10
    assert "seconds" not in figures and figures["trials"] == 2

    out = cfg_dir / "eval.json"
    argv = ["eval", "--policy", str(parted), "--mission", str(cfg_dir / "short_leg.toml")]
    argv += ["--turbulence", "10", "--trials", "1", "--seed", "2", "--json", str(out), "--quiet"]
    assert cli.main(argv) == 0
    data = json.loads(out.read_text())
    assert data["turbulence"] == 10 and data["trials"] == 1 and data["mission"] == "short"


def test_cli_maps_flags_to_overrides_and_errors_are_clear(cfg_dir: Path, capsys) -> None:
    with pytest.raises(SystemExit):
        cli.main(["eval", "--turbulence", "11"])
    bad = write(cfg_dir, "bogus = 1\n" + config_text(), "bad.toml")
    assert cli.main(["train", "--config", str(bad), "--out", str(cfg_dir / "o")]) == 2
    assert "unknown key 'bogus'" in capsys.readouterr().err
    assert not (cfg_dir / "o").exists()  # refused before the run folder is made
    assert cli.main(["eval", "--policy", str(cfg_dir)]) == 2
    good = write(cfg_dir, config_text(), "good.toml")
    argv = ["train", "--config", str(good), "--out", str(cfg_dir / "one"), "--quiet"]
    argv += ["--episodes", "1", "--seed", "5", "--set", "curves.block=1"]
    assert cli.main(argv) == 0
    resolved = load(cfg_dir / "one" / "config.toml")
    assert resolved.training.episodes == 1 and resolved.seed == 5
    assert resolved.section("curves").block == 1
    assert "1 flights" in capsys.readouterr().out


def test_learning_curves_blocks() -> None:
    rows = [{"w100": 1.0, "w200": 1.0, "all_lat100": True, "steps": 10}] * 3 + [
        {"w100": 0.0, "w200": 0.5, "crashed": True, "steps": 4}
    ]
    c = learning_curves(rows, 2)
    assert [b["pct_within_100ft"] for b in c["blocks"]] == [100.0, 50.0]
    assert c["blocks"][1]["crashes"] == 1 and c["blocks"][0]["all_goals_aileron"] == 2


def test_teacher_during_training_fills_gaps(cfg_dir: Path) -> None:
    text = config_text(("teacher = false", "teacher = true "), ('"chapter"', '"extended"'))
    summary = run(SPEC, load(write(cfg_dir, text)), cfg_dir / "taught", progress=False)
    before = summary.prepare["r_actions"]
    after = json.loads((cfg_dir / "taught" / "policy.json").read_text())["r_actions"]
    assert set(after) == {"al_x", "el_x"}
    assert all(after[k] >= before[k] for k in after)
    assert summary.training["induced_by_teacher"] == sum(after[k] - before[k] for k in after)
    rows = [json.loads(r) for r in (cfg_dir / "taught" / "metrics.jsonl").read_text().splitlines()]
    assert len(rows) == 4 and all(int(r["no_action"]) == 0 for r in rows)
