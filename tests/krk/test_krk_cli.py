"""KRK command line, a short end-to-end training, eval JSON and the plain swipl query."""

from __future__ import annotations

import argparse
import csv
import json
import shutil
import subprocess
import sys
from dataclasses import replace
from functools import partial
from pathlib import Path

import numpy as np
import pytest

from pyrelrl.errors import CheckpointError, InputError, TraceError
from pyrelrl.krk import cli
from pyrelrl.krk.learning import (
    FlatQ,
    TrainConfig,
    evaluate,
    fallback_path,
    read_trace_games,
    train_krk,
)
from pyrelrl.krk.tablebase import Tablebase
from pyrelrl.paths import domain_dir, prolog_dir

POLICY = domain_dir("krk") / "policies" / "default"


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


def test_short_training_beats_random_and_resumes(tmp_path):
    tb = Tablebase.load_or_build(5)
    cfg = TrainConfig(
        size=5, episodes=300, trace_games=40, seed=1, eval_every=0, checkpoint_every=150
    )
    d, q, rep = train_krk(cfg, tmp_path / "p", progress=False, tb=tb)
    for name in ("learned.pl", "policy.pl", "qtable.json", "train.json"):
        assert (tmp_path / "p" / name).is_file()
    ours = evaluate(d, q, tb, positions=60, seed=3)
    # A uniformly random white player, same starts and defence.
    flat = FlatQ(tb)
    flat.epsilon = 1.0
    rng = np.random.default_rng(0)
    starts = [tb.sample_won_white(rng) for _ in range(60)]
    random_mates = sum(flat.episode(p, i)["outcome"] == "mate" for i, p in enumerate(starts))
    assert ours.mate_rate > random_mates / 60 + 0.2
    # An interrupted run, resumed, ends exactly where the uninterrupted one does.
    train_krk(cfg, tmp_path / "r", progress=False, tb=tb, stop_at=150)
    _, q2, rep2 = train_krk(cfg, tmp_path / "r", progress=False, tb=tb, resume=True)
    assert rep2.resumed_from == 150 and q2.values == q.values
    # Resuming with another seed would mix two runs: refused, the checkpoint kept.
    other = replace(cfg, seed=2)
    before = sorted(p.read_bytes() for p in (tmp_path / "r" / "checkpoints").iterdir())
    with pytest.raises(CheckpointError, match="seed 1, not 2"):
        train_krk(other, tmp_path / "r", progress=False, tb=tb, resume=True)
    assert sorted(p.read_bytes() for p in (tmp_path / "r" / "checkpoints").iterdir()) == before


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
    for key in (
        "size",
        "positions",
        "mate_rate",
        "mean_moves_ratio",
        "max_moves",
        "draws",
        "r_states",
        "r_actions",
    ):
        assert key in data
    assert data["size"] == 5 and data["positions"] == 20 and 0 <= data["mate_rate"] <= 1
    with pytest.raises(InputError):
        run("krk", "eval", "--policy", str(tmp_path), "--size", "5", "--quiet")
    with pytest.raises(InputError):
        run("krk", "eval", "--policy", str(POLICY), "--positions", "lots", "--quiet")


def run_swipl(goal: str, files: list[Path]) -> subprocess.CompletedProcess[str]:
    """``swipl -g goal -t halt files...`` (skips the test when swipl is not on PATH)."""
    swipl = shutil.which("swipl")
    if swipl is None:
        pytest.skip("swipl not on PATH (run through scripts/run)")
    return subprocess.run(
        [swipl, "-g", goal, "-t", "halt", *map(str, files)],
        capture_output=True,
        text=True,
        timeout=120,
    )


def test_plain_swipl_query_on_rules_and_policy():
    goal = (
        "S = krk(8, sq(4,5), sq(0,0), sq(4,7)), "
        "relrl:best_action(krk, krk, S, Id, Moves), "
        "format('~w ~q~n', [Id, Moves])"
    )
    files = [
        prolog_dir() / "relrl.pl",
        domain_dir("krk") / "rules.pl",
        POLICY / "learned.pl",
        POLICY / "policy.pl",
        domain_dir("krk") / "fallback.pl",
    ]
    res = run_swipl(goal, files)
    assert res.returncode == 0, res.stderr
    ident, moves = res.stdout.strip().split(" ", 1)
    assert int(ident) >= 0
    assert moves.startswith("[move(")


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
    assert (tmp_path / "demo.json").is_file() and (tmp_path / "policy.pl").is_file()


def test_env_knows_which_moves_lead_back():
    from pyrelrl.krk.board import Move, Position
    from pyrelrl.krk.relational import KIND, KRKEnv, move_term

    tb = Tablebase.load_or_build(8)
    b = tb.board
    env = KRKEnv(tb)
    start = Position(b.parse("c3"), b.parse("h2"), b.parse("e6"), "w")
    env.next_start = start
    env.reset(seed=0)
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


def test_avoiding_revisits_breaks_the_shipped_policys_loops(tmp_path):
    """On 12x12 the bare greedy policy loops in aliased r-states; never moving back into a
    position of the same game, while another move is on offer, turns those games into mates
    (measured: 12 timeouts of 100 against 2)."""
    from pyrelrl.krk.learning import load_policy

    d, q = load_policy(POLICY)
    tb = Tablebase.load_or_build(12)
    bare = evaluate(d, q, tb, positions=100, seed=11, avoid_revisits=False)
    fresh = evaluate(d, q, tb, positions=100, seed=11)
    assert fresh.extra["avoid_revisits"] and not bare.extra["avoid_revisits"]
    assert bare.timeouts > 0
    assert fresh.timeouts < bare.timeouts and fresh.mate_rate > bare.mate_rate
    assert fresh.draws == 0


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


def test_recorded_games_are_the_evaluated_ones_and_their_waste_adds_up(tb8):
    """Recording changes no game; against optimal defence a mated game's wasted moves sum to
    its length beyond the start's dtm; no pick is better than the best offered r-action."""
    from pyrelrl.krk.learning import LOSS, GameLog, load_policy, move_delta
    from pyrelrl.krk.onpolicy import waste_report

    d, q = load_policy(POLICY)
    logs: list[GameLog] = []
    plain = evaluate(d, q, tb8, positions=40, seed=5)
    recorded = evaluate(d, q, tb8, positions=40, seed=5, record=logs)
    assert replace(recorded, seconds=0.0) == replace(plain, seconds=0.0)
    assert plain.mate_rate == 1.0 and [g.outcome for g in logs] == ["mate"] * 40
    for g in logs:
        assert g.moves[0][0] == g.start
        waste = sum(move_delta(tb8, p, m, LOSS) for p, m, _, _ in g.moves)
        assert waste == len(g.moves) - tb8.dtm(g.start)
    rep = waste_report(logs, tb8, d, after=5, top=8)
    assert rep["moves"] == sum(len(g.moves) for g in logs)
    assert rep["waste"] == pytest.approx(
        plain.mean_moves * 40 - sum(tb8.dtm(g.start) for g in logs)
    )
    rows = rep["rows"]
    assert [r["waste"] for r in rows] == sorted((r["waste"] for r in rows), reverse=True)
    assert all(r["excess"] >= 0.0 and r["picks"] > 0 for r in rows)
    assert rep["excess"] >= sum(r["excess"] for r in rows) - 1e-9


def test_waste_judges_each_move_against_what_the_game_offered(tb5):
    """On 5x5 the shipped policy often has moves that lead back into a position of the game
    left out; the report judges every pick against the r-actions and instances that were on
    offer (the pick is always among them), not against every r-action of the position."""
    from pyrelrl.krk.learning import LOSS, GameLog, load_policy, r_action_wastes
    from pyrelrl.krk.onpolicy import waste_report
    from pyrelrl.krk.relational import leads_back, position_term
    from pyrelrl.learn.loop import offered

    d, q = load_policy(POLICY)
    logs: list[GameLog] = []
    evaluate(d, q, tb5, positions=40, seed=3, record=logs)
    filtered = 0
    excess = {"offered": 0.0, "all": 0.0}
    for g in logs:
        visited: set = set()
        for pos, move, _, rid in g.moves:
            _, app = d.rstate_and_actions("krk", position_term(pos, 5))
            every = offered(app, d.last_resorts())
            fresh = offered(
                app, d.last_resorts(), partial(leads_back, tb5.board, pos, visited=visited)
            )
            filtered += fresh != every
            assert rid in fresh
            for name, app_ in (("offered", fresh), ("all", every)):
                w = r_action_wastes(tb5, pos, app_, LOSS)
                excess[name] += (w[rid] - min(w.values())) * g.weight
            visited.add(tb5.board.apply(pos, move))
    assert filtered > 0 and excess["offered"] != pytest.approx(excess["all"])
    rep = waste_report(logs, tb5, d, top=50)
    assert rep["excess"] == pytest.approx(excess["offered"])
    plain = waste_report(logs, tb5, d, top=50, avoid_revisits=False)
    assert plain["excess"] == pytest.approx(excess["all"])
    assert all(r["excess"] >= 0.0 for r in rep["rows"])


def test_waste_judges_games_played_without_avoid_revisits_by_their_own_rule(tb5):
    """Games played letting white move back are judged against everything offered: before
    the logs carried their rule, a pick whose every instance led back was looked up among
    the filtered r-actions and the report failed with a KeyError (5x5, 40 games)."""
    from pyrelrl.krk.learning import GameLog, load_policy
    from pyrelrl.krk.onpolicy import waste_report

    d, q = load_policy(POLICY)
    logs: list[GameLog] = []
    evaluate(d, q, tb5, positions=40, seed=3, record=logs, avoid_revisits=False)
    assert logs and not any(g.avoid_revisits for g in logs)
    rep = waste_report(logs, tb5, d, top=50)
    assert rep == waste_report(logs, tb5, d, top=50, avoid_revisits=False)
    assert all(r["excess"] >= 0.0 for r in rep["rows"])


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


def test_aliasing_loss_is_lower_for_the_learned_picks_than_for_arbitrary_ones(tb8):
    """On its own training board the learned Q-table picks better r-actions than one that
    rates every r-action the same (so the lowest id is picked)."""
    from pyrelrl.krk.aliasing import board_losses
    from pyrelrl.krk.learning import load_policy
    from pyrelrl.learn import QTable

    d, q = load_policy(POLICY)
    learned = board_losses(d, q, tb8, 300, 3)
    arbitrary = board_losses(d, QTable(), tb8, 300, 3)
    assert sum(r.positions for r in learned.values()) == 300
    # Measured: 126 against 253 wasted moves.
    assert sum(r.loss for r in learned.values()) < 0.75 * sum(r.loss for r in arbitrary.values())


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
