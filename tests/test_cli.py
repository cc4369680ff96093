"""The pyrelrl command: help lists the core commands and every registered domain; check and
train report what a user needs to know, with file and line."""

from __future__ import annotations

from pathlib import Path

import pytest

from examples.gridworld.gridworld import SPEC as GRID
from pyrelrl import registry
from pyrelrl.cli import main
from tests.conftest import TOY_RULES


def test_help_lists_core_commands_and_every_registered_domain(capsys):
    with pytest.raises(SystemExit) as info:
        main(["--help"])
    assert info.value.code == 0
    out = capsys.readouterr().out
    for command in ("domains", "train", "eval", "demo", "check", *registry.names()):
        assert command in out


def test_domains_lists_each_with_its_rules_and_sampler(capsys):
    assert main(["domains"]) == 0
    out = capsys.readouterr().out
    for name in registry.names():
        assert f"{name}: " in out
        assert str(registry.get(name).rules()) in out


def test_check_by_name_samples_states_and_counts_r_states(capsys):
    assert main(["check", "robot", "--samples", "40"]) == 0
    out = capsys.readouterr().out
    assert "kind navigate: features" in out and "sampled states ->" in out


def test_check_reports_r_states_no_r_action_covers(capsys):
    registry.register(GRID)
    try:
        assert main(["check", str(TOY_RULES), "--samples", "50"]) == 0
    finally:
        registry.unregister(GRID.name)
    out = capsys.readouterr().out
    # The rules file alone has no r-actions: every sampled r-state is uncovered.
    assert "have no applicable r-action" in out
    assert "[goal_x(" in out


def test_check_of_an_unregistered_rules_file_says_it_cannot_sample(tmp_path: Path, capsys):
    copy = tmp_path / "rules.pl"
    copy.write_text(TOY_RULES.read_text().replace(":- module(grid,", ":- module(grid_copy,"))
    assert main(["check", str(copy)]) == 0
    assert "no registered domain has this rules file" in capsys.readouterr().out


def test_check_lists_every_error_of_a_broken_file_with_its_line(tmp_path: Path, capsys):
    bad = tmp_path / "rules.pl"
    text = TOY_RULES.read_text().replace(":- module(grid,", ":- module(grid_broken_copy,")
    text = text.replace("direction(east).", "direction(east").replace(
        "clamp(V, N, C) :-", "clamp(V, N, C) :- :-"
    )
    bad.write_text(text)
    assert main(["check", str(bad)]) == 2
    err = capsys.readouterr().err
    lines = [ln for ln in err.splitlines() if ln.startswith(f"{bad}:")]
    assert len(lines) >= 2, err  # both syntax errors, each with its line
    assert "2 problem(s) loading" in err


def test_bad_training_configuration_is_refused_before_any_work(tmp_path: Path, capsys):
    out = tmp_path / "run"
    assert main(["train", "krk", "--out", str(out), "--set", "learning.alpha=2"]) == 2
    assert "key 'learning.alpha' must be <= 1.0" in capsys.readouterr().err
    assert not out.exists()
