"""The pyrelrl command: help lists every domain; check reports what a user needs to know."""

from __future__ import annotations

from pathlib import Path

from pyrelrl.cli import main
from pyrelrl.paths import domain_dir
from tests.conftest import TOY_RULES


def test_help_lists_core_and_domain_commands(capsys):
    try:
        main(["--help"])
    except SystemExit as e:
        assert e.code == 0
    out = capsys.readouterr().out
    for command in ("demo", "check", "krk", "flight", "robot"):
        assert command in out


def test_check_reports_kinds_features_and_r_states(capsys):
    assert main(["check", str(domain_dir("robot") / "rules.pl"), "--samples", "40"]) == 0
    out = capsys.readouterr().out
    assert "kind navigate: features" in out and "sampled states ->" in out


def test_check_names_file_and_line_of_a_broken_rules_file(tmp_path: Path, capsys):
    bad = tmp_path / "rules.pl"
    text = TOY_RULES.read_text().replace(":- module(grid,", ":- module(grid_broken_copy,")
    bad.write_text(text.replace("direction(east).", "direction(east"))
    assert main(["check", str(bad)]) == 2
    err = capsys.readouterr().err
    assert f"{bad}:" in err and "Syntax error" in err


def test_bad_training_hyperparameters_are_refused_before_any_work(tmp_path: Path, capsys):
    out = tmp_path / "pol"
    args = ["robot", "train", "--task", "navigate", "--out", str(out), "--lwr-speed-power", "-1"]
    assert main(args) == 2
    assert "lwr_speed_power must be finite and >= 0" in capsys.readouterr().err
    assert not out.exists()
