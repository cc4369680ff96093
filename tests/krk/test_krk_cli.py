"""KRK command line: tablebase, traces, train flags over the TOML, eval JSON, the aliasing and
waste commands, the fallback's clause bodies in a clean swipl, the demo and the benchmark."""

from __future__ import annotations

import argparse
import csv
import json
import subprocess
import sys
from pathlib import Path

import pytest

from pyrelrl.errors import ConfigError, InputError, TraceError
from pyrelrl.krk import cli
from pyrelrl.krk.demonstrations import read_trace_games
from pyrelrl.krk.relational import KIND, fallback_path
from pyrelrl.krk.tablebase import Tablebase
from pyrelrl.learn.config import load_config
from pyrelrl.paths import domain_dir, prolog_dir
from tests.krk.krk_parity import run_swipl

POLICY = domain_dir("krk") / "policies" / "default"
RELIABILITY = Path(__file__).resolve().parent / "reliability.toml"


def run(*argv: str) -> int:
    parser = argparse.ArgumentParser()
    sub = parser.add_subparsers(dest="command", required=True)
    cli.register(sub)
    args = parser.parse_args(list(argv))
    return int(args.func(args) or 0)


def test_tablebase_csv_format(tmp_path, capsys):
    out = tmp_path / "tb4.csv"
    assert run("krk", "tablebase", "--size", "4", "--out", str(out), "--summary") == 0
    rows = list(csv.reader(out.open()))
    assert rows[0] == ["wk", "wr", "bk", "stm", "result", "dtm"]
    tb = Tablebase.load_or_build(4)
    summary = tb.summary()
    assert len(rows) - 1 == summary["w"].legal + summary["b"].legal
    for wk, wr, bk, stm, result, dtm in rows[1:200]:
        assert stm in ("w", "b") and result in ("win", "draw")
        assert (dtm == "") == (result == "draw") and all(len(s) == 2 for s in (wk, wr, bk))
    assert "white to move" in capsys.readouterr().out


def test_traces_command_and_bad_trace(tmp_path):
    out = tmp_path / "t.jsonl"
    assert run("krk", "traces", "--size", "5", "--games", "3", "--out", str(out)) == 0
    assert len(read_trace_games([out])) == 3
    bad = tmp_path / "bad.jsonl"
    bad.write_text(out.read_text().splitlines()[0] + "\n{not json\n")
    with pytest.raises(TraceError, match=r"bad\.jsonl:2"):
        read_trace_games([bad])


def test_train_flags_only_override_the_toml(tmp_path, capsys):
    out = tmp_path / "run"
    argv = ["krk", "train", "--config", str(RELIABILITY), "--out", str(out), "--quiet"]
    flags = ["--episodes", "40", "--squeeze-bonus", "1.5", "--grow-penalty", "0.5"]
    flags += ["--allow-revisits", "--set", "training.eval_every=0"]
    assert run(*argv, *flags) == 0
    assert "trained 40 episodes" in capsys.readouterr().out
    cfg = load_config(out / "config.toml", lambda _n: cli_schema())
    given = load_config(RELIABILITY, lambda _n: cli_schema())
    assert cfg.training.episodes == 40 and not cfg.training.avoid_revisits
    assert cfg.seeding.post_bonus == {"box_change": {"shrinks": 1.5, "grows": -0.5}}
    assert cfg.training.eval_every == 0
    # Everything else is the file's.
    assert cfg.section("environment") == given.section("environment") and cfg.seed == 4
    assert cfg.differences(given) == [
        "seeding.post_bonus.box_change.grows",
        "seeding.post_bonus.box_change.shrinks",
        "training.avoid_revisits",
        "training.episodes",
        "training.eval_every",
    ]
    for name in ("learned.pl", "policy.pl", "qtable.json", "policy.json", "load.pl"):
        assert (out / name).is_file()
    assert not (out / "train.json").exists()
    with pytest.raises(ConfigError, match="training.checkpoint_every' must be >= 1"):
        run(*argv, "--checkpoint-every", "0")


def cli_schema():
    from pyrelrl.krk.spec import SPEC

    return SPEC.schema()


def test_eval_json_fields(tmp_path):
    out = tmp_path / "e.json"
    assert (
        run(
            "krk",
            "eval",
            "--policy",
            str(POLICY),
            "--size",
            "5",
            "--positions",
            "20",
            "--json",
            str(out),
            "--quiet",
        )
        == 0
    )
    data = json.loads(out.read_text())
    assert set(data) == {
        "size",
        "positions",
        "mate_rate",
        "mean_moves_ratio",
        "max_moves",
        "draws",
        "timeouts",
        "stuck",
        "mean_moves",
        "mean_dtm",
        "r_states",
        "r_actions",
        "defence",
        "seconds",
        "weighted",
        "extra",
        "policy",
    }
    assert data["size"] == 5 and data["positions"] == 20 and 0 <= data["mate_rate"] <= 1
    # 7,661: the policy's learned and fallback r-actions (Exhibit 1 lives in exhibit1.pl now)
    assert data["r_actions"] == 7661 and data["extra"] == {"games": 20, "avoid_revisits": True}
    with pytest.raises(ConfigError, match="not a policy folder"):
        run("krk", "eval", "--policy", str(tmp_path), "--size", "5", "--quiet")
    with pytest.raises(InputError):
        run("krk", "eval", "--policy", str(POLICY), "--positions", "lots", "--quiet")


def test_fallback_keeps_later_r_action_bodies_plain():
    """A clean swipl: an r-action asserted after fallback.pl is loaded reads back with a
    plain body, which the signature index needs (not krk:Body)."""
    goal = (
        "krk:assertz((r_action(7, krk, S, M, S2) :- bk_edge(S, corner), "
        "transition(krk, S, M, S2))), "
        "clause(krk:r_action(7, krk, _, _, _), B), functor(B, N, A), format('~w/~w~n', [N, A])"
    )
    res = run_swipl(
        goal, [prolog_dir() / "relrl.pl", domain_dir("krk") / "rules.pl", fallback_path()]
    )
    assert res.returncode == 0, res.stderr
    assert res.stdout.strip() == ",/2"


def test_readme_documents_repl():
    text = (Path(domain_dir("krk")) / "README.md").read_text()
    assert "best_action" in text and "-g" in text


@pytest.mark.slow
def test_demo_runs_and_reports(tmp_path):
    from pyrelrl.krk.demo import run_demo

    res = run_demo(tmp_path, seed=0, progress=False)
    assert [r["size"] for r in res["eval"]] == [8, 10]
    assert res["eval"][0]["mate_rate"] > 0.8
    for name in ("demo.json", "policy.pl", "policy.json", "config.toml", "load.pl"):
        assert (tmp_path / name).is_file()


def test_env_knows_which_moves_lead_back():
    from pyrelrl.krk.board import Move, Position
    from pyrelrl.krk.relational import KRKEnv, move_term, position_term

    tb = Tablebase.load_or_build(8)
    b = tb.board
    env = KRKEnv(tb)
    start = Position(b.parse("c3"), b.parse("h2"), b.parse("e6"), "w")
    state, info = env.reset(seed=0, options={"start": start})
    assert state == position_term(start, 8) and info["dtm"] == tb.dtm(start)
    there = move_term(Move("king", b.parse("c3"), b.parse("d3")))
    assert not env.revisits(KIND, there)
    env.step({KIND: there})
    # Back in the start position, the same move would repeat the game's first position.
    env.game.position = start
    assert env.revisits(KIND, there)
    assert not env.revisits(KIND, move_term(Move("king", b.parse("c3"), b.parse("c4"))))
    env.reset(seed=1)  # a new game forgets the old one
    env.game.position = start
    assert not env.revisits(KIND, there)


def test_aliasing_reports_where_the_pick_wastes_moves(tmp_path, capsys):
    out = tmp_path / "alias.json"
    args = ["krk", "aliasing", "--size", "6", "--train-size", "5", "--positions", "300"]
    assert run(*args, "--top", "5", "--json", str(out), "--quiet") == 0
    rep = json.loads(out.read_text())
    assert rep["train_size"] == 5 and rep["size"] == 6
    assert rep["train_positions"] == rep["target_positions"] == 300
    assert 0.0 <= rep["target_share_unseen_on_train"] <= 1.0
    rows = rep["rows"]
    assert 0 < len(rows) <= 5
    assert [r["cost"] for r in rows] == sorted((r["cost"] for r in rows), reverse=True)
    for r in rows:
        assert r["target_loss"] >= 0.0 and 0.0 < r["target_share"] <= 1.0
        assert r["cost"] == pytest.approx(r["target_share"] * r["target_loss"])
        assert (r["train_loss"] is None) == (r["train_positions"] == 0)
    assert sum(r["cost"] for r in rows) <= rep["target_loss_per_position"] + 1e-9
    assert "r-state" in capsys.readouterr().out
    with pytest.raises(InputError):
        run(*args[:-1], "0", "--quiet")


def test_waste_command_writes_its_report(tmp_path, capsys):
    out = tmp_path / "waste.json"
    args = ["krk", "waste", "--size", "6", "--positions", "60", "--after", "3"]
    assert run(*args, "--top", "4", "--json", str(out), "--quiet") == 0
    rep = json.loads(out.read_text())
    assert rep["size"] == 6 and rep["games"] == 60 and rep["after"] == 3
    assert sum(rep["outcomes"].values()) == 60 and 0.0 <= rep["mate_rate"] <= 1.0
    assert 0 < len(rep["rows"]) <= 4
    for r in rep["rows"]:
        assert r["label"].startswith(("king: ", "rook: ", "fallback ", "hand-written"))
        assert r["best"] is not None and r["best_label"]
    assert "r-action (best) / r-state" in capsys.readouterr().out
    with pytest.raises(InputError):
        run(*args[:-2], "--after", "-1", "--quiet")


@pytest.mark.slow
def test_benchmark_trains_its_seeds_in_worker_processes(tmp_path):
    """A miniature benchmarks/krk.py run: two seeds in two spawned workers, each with its
    own Prolog engine, and the flat baseline after them."""
    out = tmp_path / "krk.json"
    subprocess.run(
        [
            sys.executable,
            str(Path(__file__).resolve().parents[2] / "benchmarks" / "krk.py"),
            *("--episodes", "40", "--trace-games", "40", "--flat-episodes", "100"),
            *("--eval-every", "20", "--eval-positions", "20", "--transfer-positions", "4"),
            *("--extra-seeds", "1", "--out", str(out), "--policy-dir", str(tmp_path / "pol")),
        ],
        check=True,
        capture_output=True,
    )
    rep = json.loads(out.read_text())
    by_seed = rep["transfer_mate_rate_by_training_seed"]
    assert sorted(by_seed) == ["0", "1"] and all(len(v) == 8 for v in by_seed.values())
    assert [p["episode"] for p in rep["relational_curve"]] == [0, 20, 40]
    assert rep["config"]["seed"] == 0 and rep["bridge"]["fast_index_us_per_step"] > 0
    assert (tmp_path / "pol" / "seed1" / "qtable.json").is_file()
    assert (tmp_path / "krk_curves.png").is_file()
