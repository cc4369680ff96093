"""The robot on the one pipeline: cloning from traces, the configurations of the shipped
policies, training with exact resume, the commands' flags, evaluation, and the greedy choice
of Python against Prolog's."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from pyrelrl.engine import Var, qualified, t
from pyrelrl.errors import DomainInUseError
from pyrelrl.learn import Policy, clone
from pyrelrl.learn.config import load_config, parse_override
from pyrelrl.learn.pipeline import run
from pyrelrl.robot.cli import CONFIGS, train_config
from pyrelrl.robot.evaluation import evaluate_policy
from pyrelrl.robot.lwr import read_lwr
from pyrelrl.robot.maps import load_map
from pyrelrl.robot.recording import frames, trace_states
from pyrelrl.robot.spec import SPEC, shipped_policy
from pyrelrl.robot.state import task_kind
from pyrelrl.robot.traces import record_task, write_trace

RELIABILITY = Path(__file__).resolve().parent / "reliability.toml"
RUN_FILES = (
    "qtable.json",
    "learned.pl",
    "policy.pl",
    "metrics.jsonl",
    "lwr.json",
    "triangulation.json",
)


def config(path: Path, *overrides: str):
    return load_config(path, lambda _n: SPEC.schema(), [parse_override(o) for o in overrides])


def test_bc_from_short_trace(prolog, map1, tmp_path: Path) -> None:
    trace, _ = record_task(map1, 0, "planner", seed=0, max_steps=40)
    ts = trace_states(trace, map1, "short")
    with SPEC.make_domain(prolog=prolog, learned=tmp_path / "learned.pl") as d:
        rep = clone(d, frames([ts], "navigate"))
        assert rep.frames == len(trace.steps) > 0
        assert rep.induced["navigate"] >= 1
        assert len(d.r_action_ids("navigate")) == rep.induced["navigate"]
        text = (tmp_path / "learned.pl").read_text()
        assert "r_action(" in text and "short frame 0" in text
        for f in frames([ts], "navigate"):
            assert d.covering("navigate", f.state, f.actions["navigate"]) is not None


@pytest.mark.parametrize("kind", ["navigate", "follow"])
def test_each_shipped_policy_keeps_the_configuration_it_was_trained_from(kind: str) -> None:
    folder = shipped_policy(kind)
    trained = config(SPEC.folder() / CONFIGS[kind])
    kept = config(folder / "config.toml")
    assert kept.digest() == trained.digest() and kept.to_table() == trained.to_table()
    meta = json.loads((folder / "policy.json").read_text())
    assert meta["format"] == 2 and meta["kinds"] == [kind]
    assert meta["config_sha256"] == trained.digest()
    assert trained.section("environment").kind == kind
    assert trained.training.episodes == meta["training"]["episodes"] == 100
    assert not (folder / "training.json").exists()


def short_traces(small_map, folder: Path) -> Path:
    """Two 40-step traces of the small map's first tasks (cloning and seeding in seconds)."""
    for i, driver in enumerate(("planner", "planner_fast")):
        trace, _ = record_task(small_map, i, driver, seed=i, max_steps=40)
        write_trace(folder / f"navigate_{i:02d}.jsonl", trace)
    return folder


def test_a_resumed_run_equals_the_uninterrupted_one(small_map, tmp_path: Path, cli) -> None:
    traces = short_traces(small_map, tmp_path / "traces")
    sets = ("training.episodes=3", "training.checkpoint_every=1", "seed=5")
    cfg = config(RELIABILITY, *sets, f"demonstrations.files=[{json.dumps(str(traces))}]")

    def files(out: Path) -> dict[str, str]:
        return {name: (out / name).read_text() for name in RUN_FILES}

    run(SPEC, cfg, tmp_path / "full", progress=False).policy.close()
    run(SPEC, cfg, tmp_path / "part", progress=False, stop_at=1).policy.close()
    summary = run(SPEC, cfg, tmp_path / "part", progress=False, resume=True)
    summary.policy.close()
    assert summary.training["resumed_from"] == 1
    assert files(tmp_path / "part") == files(tmp_path / "full")
    assert "training episode" in files(tmp_path / "full")["learned.pl"]  # the teacher taught
    # The run folder keeps the map it was trained on and evaluates on its own.
    assert (tmp_path / "full" / "map1_small.toml").is_file()
    frames = summary.prepare["demonstrations"]["frames"]
    assert summary.domain_report["lwr_registers"] == frames > 40  # one register per frame
    assert summary.domain_report["triangulation_registers"] == frames
    # Killed during its first checkpoint write: only a temporary file; --resume starts over.
    stray = tmp_path / "stray" / "checkpoints"
    stray.mkdir(parents=True)
    (stray / ".checkpoint.json.1234.tmp").write_text('{"trunc')
    run(SPEC, cfg, tmp_path / "stray", progress=False, resume=True).policy.close()
    assert files(tmp_path / "stray") == files(tmp_path / "full")
    # A folder without its register files gets the same ones back from its own traces.
    (tmp_path / "stray" / "triangulation.json").unlink()
    (tmp_path / "stray" / "lwr.json").write_text("{}")
    assert cli(["robot", "registers", "--policy", str(tmp_path / "stray")]) == 0
    assert files(tmp_path / "stray") == files(tmp_path / "full")


def test_train_flags_override_the_configuration(cli, tmp_path: Path) -> None:
    from pyrelrl.cli import build_parser

    args = build_parser().parse_args(
        ["robot", "train", "--task", "follow", "--features", "chapter", "--out", "x"]
        + ["--episodes", "7", "--lwr-speed-power", "3", "--set", "learning.alpha=0.2"]
    )
    cfg = train_config(args)
    assert cfg.path == SPEC.folder() / "train_follow.toml"
    assert cfg.section("environment").kind == "chapter_follow"
    assert cfg.training.episodes == 7 and cfg.learning.alpha == 0.2
    assert cfg.section("lwr").speed_power == 3.0
    same = config(SPEC.folder() / "train_follow.toml")
    assert cfg.differences(same) == [
        "environment.kind",
        "learning.alpha",
        "lwr.speed_power",
        "training.episodes",
    ]
    # A bad value is refused before any work, naming the key.
    out = tmp_path / "pol"
    bad = ["robot", "train", "--task", "navigate", "--out", str(out), "--lwr-speed-power", "-1"]
    assert cli(bad) == 2
    assert not out.exists()


def test_refused_values_name_the_key(cli, tmp_path: Path, capsys) -> None:
    out = tmp_path / "pol"
    assert cli(["train", "robot", "--out", str(out), "--set", "lwr.speed_power=-1"]) == 2
    assert "lwr.speed_power" in capsys.readouterr().err
    assert cli(["train", "robot", "--out", str(out), "--set", "demonstrations.drivers=['x']"]) == 2
    assert "demonstrations.drivers" in capsys.readouterr().err
    assert not (out / "traces").exists()


def test_robot_eval_and_pyrelrl_eval_drive_the_same_runs(cli, tmp_path: Path) -> None:
    out = tmp_path / "eval.json"
    args = ["--map", "map3", "--task", "navigate", "--mode", "continuous", "--tasks", "0"]
    assert cli(["robot", "eval", *args, "--max-steps", "60", "--json", str(out)]) == 0
    data = json.loads(out.read_text())
    for k in ("map", "task", "mode", "runs", "success_rate", "path_error", "proximity_penalty"):
        assert k in data
    assert data["map"] == "map3" and data["runs"] == 1 and data["mode"] == "continuous"
    row = data["per_task"][0]
    assert 0 < row["decisions"] == row["lwr"] + row.get("fallback", 0) <= 60
    generic = tmp_path / "generic.json"
    sets = ["evaluation.map=map3", "evaluation.mode=continuous", "evaluation.tasks=[0]"]
    sets += ["evaluation.max_steps=60"]
    argv = ["eval", "robot", "--episodes", "1", "--quiet", "--json", str(generic)]
    assert cli([*argv, *(x for s in sets for x in ("--set", s))]) == 0
    figures = json.loads(generic.read_text())
    assert {k: figures[k] for k in data} == data
    # The chapter's continuous actions: the discrete command plus triangulated corrections.
    tri = tmp_path / "tri.json"
    args[args.index("continuous")] = "triangulated"
    assert cli(["robot", "eval", *args, "--max-steps", "60", "--json", str(tri)]) == 0
    row = json.loads(tri.read_text())["per_task"][0]
    assert 0 < row["decisions"] == row["lwr"] + row.get("fallback", 0) and row["lwr"] > 0


def test_policies_load_one_at_a_time() -> None:
    with Policy.load(shipped_policy("navigate")) as nav:
        assert nav.kinds == ("navigate",)
        with pytest.raises(DomainInUseError):
            Policy.load(shipped_policy("follow"))
    with Policy.load(shipped_policy("follow")) as fol:
        assert fol.kinds == ("follow",) and read_lwr(fol.folder) is not None


@pytest.mark.parametrize("kind", ["navigate", "follow"])
def test_python_and_prolog_choose_alike_on_sampled_states(prolog, kind: str) -> None:
    """Policy.act and relrl:best_action/5 over the exported policy.pl: the same r-action in
    every sampled state, and neither offers one where no r-action applies."""
    folder = shipped_policy(kind)
    rng = np.random.default_rng(0)
    facts = [t("q", Var("S"), Var("I"), Var("V")), t("q_default", Var("K"), Var("V"))]
    facts.append(t("best_r_action", Var("S"), Var("I")))
    with Policy.load(folder, prolog=prolog) as policy:
        prolog.consult(folder / "policy.pl")
        try:
            offered = 0
            for state in SPEC.sample_states(kind, 300, seed=7):
                decision = policy.act(kind, state, rng)
                goal = t("best_action", "robot", kind, state, Var("Id"), Var("M"))
                answer = prolog.query_once(qualified("relrl", goal))
                if decision.id is None:
                    assert answer is None
                    continue
                offered += 1
                assert answer is not None and int(answer["Id"]) == decision.id, state
            assert offered >= 50
        finally:  # the next policy's facts must not meet these
            for fact in facts:
                prolog.query_once(t("retractall", qualified("robot", fact)))


@pytest.mark.slow
@pytest.mark.parametrize("kind", ["navigate", "follow"])
@pytest.mark.parametrize("map_name", ["map2", "map3"])
def test_shipped_policies_transfer(kind: str, map_name: str) -> None:
    m = load_map(map_name)
    folder = shipped_policy(kind)
    with Policy.load(folder) as pol:
        disc = evaluate_policy(pol, m, "discrete")
        cont = evaluate_policy(pol, m, "continuous", lwr=read_lwr(folder))
    assert disc["task"] == task_kind(kind)
    # issue 5: >= 95% in both modes on the maps not trained on, continuous faster
    assert disc["success_rate"] >= 0.95
    assert cont["success_rate"] >= 0.95
    assert cont["path_error"] < disc["path_error"]
    assert cont["proximity_penalty"] > disc["proximity_penalty"]
    assert cont["time_s"] < disc["time_s"]


@pytest.mark.slow
def test_demo_part(tmp_path: Path) -> None:
    part = SPEC.demo(tmp_path, seed=0)
    assert part is not None and part["map"] == "map2" and len(part["tasks"]) == 3
    assert set(part["results"]) == {"discrete", "continuous"}
    assert (tmp_path / "demo.json").is_file()
