"""The estimated r-MDP: counting r-transitions, model.pl written and read back (both
backends), r_transition_probability/6 in plain swipl, shipped folders' models, and the
digests of every configuration written before [planning] existed."""

from __future__ import annotations

import json
import shutil
import subprocess
from pathlib import Path

import pytest

from examples.gridworld.gridworld import SPEC, GridEnv, expert_episodes
from pyrelrl import registry
from pyrelrl.engine import Term
from pyrelrl.learn import Domain
from pyrelrl.learn.config import PlanningConfig, load_config
from pyrelrl.learn.estimate import add_demonstrations, estimate_folder
from pyrelrl.learn.export import MODEL_LINE
from pyrelrl.learn.model import KindModel, RModel, Tape, is_terminal, outcome_name, terminal
from pyrelrl.learn.modelfile import MODEL_FILE, read_model, write_model
from pyrelrl.learn.pipeline import run
from tests.gridworld_support import grid_config, gridworld_registered  # noqa: F401

ROOT = Path(__file__).resolve().parent.parent
A, B = (Term("x", "a"),), (Term("x", "b"),)


def test_a_tape_names_outcomes_and_the_model_counts_them():
    m = KindModel()
    tape = Tape()
    tape.offer(A, [1, 2])
    tape.step(A, 1, -1.0, B, [3], False)
    tape.step(B, 3, 10.0, (), [], True)  # the environment ended the episode
    tape.commit(m, outcome_name({"outcome": "mate", "success": True}))
    tape.step(A, 2, -11.0, B, [], True)  # B had no r-action: the episode ended there
    tape.commit(m, "end")
    assert m.successors(A, 1) == [(B, 1.0)]
    assert m.successors(B, 3) == [(terminal("mate"), 1.0)]
    assert m.successors(A, 2) == [(terminal("no_action"), 1.0)]
    assert m.mean_reward(B, 3) == 10.0 and m.visits(A, 2) == 1
    assert m.offered_in(A) == [1, 2] and m.offered_in(B) == [3]
    assert [s for s in m.states if is_terminal(s)] == [terminal("mate"), terminal("no_action")]
    # A time limit is not an outcome: the step goes to its real next r-state.
    tape.step(A, 1, -1.0, A, [1, 2], False)
    tape.commit(m, "end")
    assert m.successors(A, 1) == [(A, 0.5), (B, 0.5)]


def test_the_default_outcome_names():
    assert outcome_name({"outcome": "stalemate", "mate": False}) == "stalemate"
    assert outcome_name({"reason": "hit", "success": False}) == "hit"
    assert outcome_name({"crashed": True, "goals_passed": 2}) == "crash"
    assert outcome_name({"success": True}) == "goal"
    assert outcome_name({"success": False}) == "end"


def test_json_keeps_the_interning_order_and_merge_adds_counts():
    m = KindModel()
    m.add(B, 1, 2.0, A)
    m.add(A, 1, -1.0, B, n=3)
    back = KindModel.from_json(json.loads(json.dumps(m.to_json())))
    assert back.states == m.states and back.counts == m.counts and back.rewards == m.rewards
    both = KindModel()
    both.merge(m)
    both.merge(back)
    assert both.visits(A, 1) == 6 and both.mean_reward(A, 1) == -1.0


def test_traces_are_counted_with_the_covering_r_action(prolog, tmp_path):
    demos = expert_episodes(5, GridEnv(6), 0.3, 100)
    with Domain(ROOT / "examples/gridworld/rules.pl", prolog=prolog) as d:
        from pyrelrl.learn.cloning import clone

        clone(d, demos.frames, kinds=("nav",), progress=False)
        model = RModel()
        skipped = add_demonstrations(d, demos, ["nav"], model)
    m = model.kinds["nav"]
    assert skipped == {"nav": 0}
    assert m.transitions() == sum(len(e) for e in demos.episodes)
    ends = sum(n for row in m.counts.values() for j, n in row.items() if is_terminal(m.states[j]))
    assert ends == sum(1 for e in demos.episodes if e[-1].done)
    assert terminal("trace_end") in m.index


def test_model_pl_reads_back_to_the_same_counts(prolog, tmp_path):
    out = tmp_path / "run"
    cfg = grid_config("learning.algorithm=dyna", "training.episodes=30")
    run(SPEC, cfg, out, prolog=prolog, progress=False).policy.close()
    state = json.loads((out / "checkpoints" / "checkpoint.json").read_text())["payload"]
    trained = RModel.from_json(state["hook"]["model"]).kinds["nav"]
    back = read_model(prolog, out / MODEL_FILE).kinds["nav"]
    assert back.transitions() == trained.transitions() > 0
    for s, a in trained.pairs():
        assert back.successors(s, a) == trained.successors(s, a)
        assert back.mean_reward(s, a) == pytest.approx(trained.mean_reward(s, a))
    for s in trained.decision_states():
        assert back.offered_in(s) == trained.offered_in(s)
    assert read_model(prolog, out / MODEL_FILE).sources[0].startswith("20 demonstration")
    # Writing the read model again gives the same file: counts only, in a stable order.
    again = tmp_path / "again"
    again.mkdir()
    write_model(prolog, "grid", read_model(prolog, out / MODEL_FILE), again)
    assert (again / MODEL_FILE).read_text() == (out / MODEL_FILE).read_text()


def test_a_held_planner_runs_end_to_end_on_decisions(prolog, tmp_path):
    out = tmp_path / "held"
    held = ('learning.decisions="rstate"', "learning.decision_reward=-1.0")
    cfg = grid_config("learning.algorithm=prioritized_sweeping", "training.episodes=20", *held)
    run(SPEC, cfg, out, prolog=prolog, progress=False).policy.close()
    model = read_model(prolog, out / MODEL_FILE).kinds["nav"]
    plain = tmp_path / "plain"
    cfg = grid_config("learning.algorithm=prioritized_sweeping", "training.episodes=20")
    run(SPEC, cfg, plain, prolog=prolog, progress=False).policy.close()
    # One count per decision (the traces' steps merged too): fewer than one per step.
    assert (
        0 < model.transitions() < read_model(prolog, plain / MODEL_FILE).kinds["nav"].transitions()
    )


def test_swipl_answers_r_transition_probabilities_from_the_folder(tmp_path):
    out = tmp_path / "run"
    run(SPEC, grid_config("learning.algorithm=dyna", "training.episodes=30"), out, progress=False)
    assert MODEL_LINE in (out / "load.pl").read_text()
    goal = (
        "forall(grid:r_reward(nav, S, I, _, _), "
        "(aggregate_all(sum(P), relrl:r_transition_probability(grid, nav, S, I, _, P), T), "
        "format('~w~n', [T]))), "
        "aggregate_all(count, grid:r_transition(_, _, _, [terminal(goal)], _), G), "
        "format('goal ~w~n', [G])"
    )
    res = subprocess.run(
        ["swipl", "-q", "-g", goal, "-t", "halt", str(out / "load.pl")],
        capture_output=True,
        text=True,
        check=True,
    )
    lines = res.stdout.split()
    sums = [float(x) for x in lines[:-2]]
    assert sums and all(abs(x - 1.0) < 1e-9 for x in sums)
    assert lines[-2] == "goal" and int(lines[-1]) > 0


def test_a_shipped_folder_gets_its_model_from_episodes_and_traces(tmp_path):
    shipped = registry.get("blocks").default_policy()
    assert shipped is not None
    folder = tmp_path / "blocks"
    shutil.copytree(shipped, folder)
    record = estimate_folder(folder, episodes=20, seed=3)
    meta = json.loads((folder / "policy.json").read_text())
    assert meta["model"] == record
    assert record["outcomes"] == {"goal": 20}
    assert record["trace_steps_uncovered"] == {"stack": 0}
    assert any("20 greedy episodes" in s for s in record["sources"])
    assert MODEL_LINE in (folder / "load.pl").read_text()
    text = (folder / MODEL_FILE).read_text()
    assert "blocks:r_transition(stack" in text and "blocks([" not in text  # no state terms


def test_every_shipped_policy_folder_has_its_model():
    folders = [p.parent for p in (ROOT / "domains").glob("*/policies/*/policy.json")]
    assert folders
    for folder in folders:
        meta = json.loads((folder / "policy.json").read_text())
        assert (folder / MODEL_FILE).is_file(), folder
        assert meta["model"]["file"] == MODEL_FILE and meta["model"]["sources"], folder
        assert MODEL_LINE in (folder / "load.pl").read_text(), folder


def test_configurations_without_planning_keep_their_digests():
    """[planning] is left out of config.toml and of the digest while it has its defaults and
    no kind plans: every shipped folder's config still hashes to its policy.json digest."""
    folders = [p.parent for p in (ROOT / "domains").glob("*/policies/*/policy.json")]
    for folder in folders:
        cfg = load_config(folder / "config.toml", lambda n: registry.get(n).schema())
        meta = json.loads((folder / "policy.json").read_text())
        assert cfg.digest() == meta["config_sha256"], folder
        assert "[planning]" not in cfg.to_toml()
        assert cfg.planning == PlanningConfig()
    plain = grid_config()
    assert grid_config("planning.updates=100").digest() == plain.digest()  # the default
    assert grid_config("planning.updates=5").digest() != plain.digest()
    dyna = grid_config("learning.algorithm=dyna")
    assert "[planning]" in dyna.to_toml() and dyna.digest() != plain.digest()
    assert dyna.differences(grid_config("learning.algorithm=dyna", "planning.theta=0.5")) == [
        "planning.theta"
    ]
