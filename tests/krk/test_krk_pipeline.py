"""KRK through the one pipeline: its configuration, demonstrations, a short run that plays
better than chance and resumes exactly, and ``pyrelrl eval`` on the run folder."""

from __future__ import annotations

import argparse
import json
import re
from pathlib import Path

import numpy as np
import pytest

from pyrelrl import core_cli
from pyrelrl.errors import CheckpointError, ConfigError, TraceError
from pyrelrl.krk.demonstrations import krk_demonstrations
from pyrelrl.krk.evaluation import evaluate_on
from pyrelrl.krk.flat import FlatQ
from pyrelrl.krk.relational import Rewards, term_position
from pyrelrl.krk.sections import Experts
from pyrelrl.krk.spec import SPEC, tablebase
from pyrelrl.learn import Policy
from pyrelrl.learn.config import load_config, parse_override
from pyrelrl.learn.pipeline import run

HERE = Path(__file__).resolve().parent
RELIABILITY = HERE / "reliability.toml"
OUTPUTS = ("qtable.json", "learned.pl", "policy.pl", "metrics.jsonl", "evaluations.jsonl")


def config(path: Path = RELIABILITY, *overrides: str):
    return load_config(path, lambda _n: SPEC.schema(), [parse_override(o) for o in overrides])


def files(folder: Path) -> dict[str, str]:
    return {name: (folder / name).read_text(encoding="utf-8") for name in OUTPUTS}


def test_the_default_configuration_is_the_shipped_policys():
    cfg = config(SPEC.default_config())
    assert cfg.seed == 6 and cfg.seeding.strategy == "returns"
    assert cfg.section("rollouts").iterations == 8
    assert cfg.learning.q_init == -62.0 and cfg.training.no_action_reward == -100.0
    shipped = SPEC.default_policy()
    assert shipped is not None
    assert config(shipped / "config.toml").digest() == cfg.digest()
    # train_no_oracle.toml: the same pipeline without the rollouts; train_oracle.toml seeds Q
    # from the tablebase's judgement (an oracle) with the box_change prior, no rollouts.
    free = config(SPEC.default_config().with_name("train_no_oracle.toml"))
    assert free.seeding.strategy == "returns"
    differ = {k.split(".")[0] for k in free.differences(cfg)}
    assert differ <= {"seed", "rollouts"} and "rollouts" in differ, differ
    oracle = config(SPEC.default_config().with_name("train_oracle.toml"))
    assert oracle.seeding.strategy == "quality"
    assert oracle.seeding.post_bonus == {"box_change": {"shrinks": 2.0, "grows": -2.0}}
    differ = {k.split(".")[0] for k in oracle.differences(cfg)}
    assert differ <= {"seed", "seeding", "rollouts"} and "seeding" in differ, differ


def test_configuration_errors_name_the_file_and_line(tmp_path):
    bad = tmp_path / "bad.toml"
    bad.write_text('domain = "krk"\n\n[environment]\nsize = 8\nboard = 9\n')
    with pytest.raises(ConfigError, match=r"bad\.toml:5: unknown key 'environment\.board'"):
        config(bad)
    bad.write_text('domain = "krk"\n[environment]\nsize = 17\n')
    with pytest.raises(ConfigError, match=r"bad\.toml:3: key 'environment\.size' must be <= 16"):
        config(bad)
    bad.write_text('domain = "krk"\n[seeding]\nstrategy = "quality"\nbase = "low"\n')
    with pytest.raises(ConfigError, match=r"bad\.toml:4: key 'seeding\.base' must be a number"):
        config(bad)


def test_demonstrations_are_the_experts_games_with_their_optimal_ties(tmp_path):
    tb = tablebase(5)
    demos = krk_demonstrations(tb, Experts(games=8), 2, Rewards())
    assert demos.summary()["episodes"] == 8
    assert [s.split(" games")[0] for s in demos.sources] == ["4", "2", "2"]
    experts = [f.expert for f in demos.frames]
    assert experts[0] == "optimal" and "optimal-tie" in experts
    assert set(experts) == {"optimal", "optimal-tie", "noisy-safe-0.3", "heuristic"}
    for prev, f in zip(demos.frames, demos.frames[1:], strict=False):
        # The label cloning writes beside an induced clause (as before the pipeline).
        label = re.fullmatch(r"expert traces game (\d+) ply (\d+) \((.+)\)", f.provenance())
        assert label and int(label[1]) == f.index and label[3] == f.expert
        assert term_position(f.state)[0] == 5
        if f.expert == "optimal-tie":  # another best move of the position just before
            assert f.state == prev.state and f.actions != prev.actions
            assert f.provenance().split(" (")[0] == prev.provenance().split(" (")[0]
    for episode in demos.episodes:
        assert [t.done for t in episode] == [False] * (len(episode) - 1) + [True]
        assert all(t.reward == -1.0 for t in episode[:-1])
        assert episode[-1].reward in (99.0, -101.0)
        for a, b in zip(episode, episode[1:], strict=False):
            assert a.next_state == b.state
    # Without ties the frames are exactly the white moves of the transitions.
    plain = krk_demonstrations(tb, Experts(games=8, clone_ties=False), 2, Rewards())
    assert [f.state for f in plain.frames] == [t.state for e in demos.episodes for t in e]
    with pytest.raises(ConfigError, match="at most 1"):
        krk_demonstrations(tb, Experts(games=8, noisy=0.6, heuristic=0.6), 2, Rewards())
    bad = tmp_path / "bad.jsonl"
    bad.write_text('{"game": 0}\n')
    with pytest.raises(TraceError, match=r"bad\.jsonl:1"):
        krk_demonstrations(tb, Experts(), 0, Rewards(), [bad])


def test_a_short_run_beats_random_play_and_resumes_exactly(tmp_path, capsys):
    whole = tmp_path / "whole"
    summary = run(SPEC, config(), whole, progress=False)
    assert summary.policy is not None
    summary.policy.close()
    meta = json.loads((whole / "policy.json").read_text())
    assert meta["oracle_in_learner"] is True and meta["extra_rules"]
    assert meta["prepare"]["seeding"]["strategy"] == "quality"
    assert [e["after_episodes"] for e in summary.evaluations] == [0, 125, 250]
    tb = tablebase(5)
    with Policy.load(whole) as policy:
        ours = evaluate_on(policy, tb, positions=60, seed=3)
    # A uniformly random white player, same defence.
    flat = FlatQ(tb)
    flat.epsilon = 1.0
    rng = np.random.default_rng(0)
    starts = [tb.sample_won_white(rng) for _ in range(60)]
    random_mates = sum(flat.episode(p, i)["outcome"] == "mate" for i, p in enumerate(starts))
    assert ours.mate_rate > random_mates / 60 + 0.2
    # An interrupted run (checkpoints every 50, stopped after 120), resumed, ends exactly
    # where the uninterrupted one does.
    broken = tmp_path / "broken"
    cfg = config(RELIABILITY, "training.checkpoint_every=50")
    run(SPEC, cfg, broken, progress=False, stop_at=120).policy.close()  # type: ignore[union-attr]
    resumed = run(SPEC, cfg, broken, progress=False, resume=True)
    resumed.policy.close()  # type: ignore[union-attr]
    assert resumed.training["resumed_from"] == 120
    assert files(broken) == files(whole)
    # Resuming under another seed would mix two runs: refused, the checkpoint kept.
    before = sorted(p.read_bytes() for p in (broken / "checkpoints").iterdir())
    with pytest.raises(CheckpointError, match="differing keys: seed"):
        run(SPEC, config(RELIABILITY, "seed=5"), broken, progress=False, resume=True)
    assert sorted(p.read_bytes() for p in (broken / "checkpoints").iterdir()) == before
    # The generic evaluation of the run folder: KRK's figures, the same on every call.
    args = argparse.Namespace(
        domain=None, policy=whole, episodes=10, seed=1, overrides=[], json=None, quiet=True
    )
    capsys.readouterr()
    outs = []
    for _ in range(2):
        assert core_cli.cmd_eval(args) == 0
        outs.append(json.loads(capsys.readouterr().out))
    assert outs[0] == outs[1] and outs[0]["positions"] == 10 and outs[0]["size"] == 5
    assert "seconds" not in outs[0] and 0.0 <= outs[0]["mate_rate"] <= 1.0
