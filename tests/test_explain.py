"""Readable policies: ``pyrelrl explain`` (Markdown and Prolog decision lists, the aliasing
report) and ``relrl:explain/4`` in plain swipl, on the grid world and the Blocks World."""

from __future__ import annotations

import re
import shutil
import subprocess
from pathlib import Path

import numpy as np
import pytest

from examples.gridworld.gridworld import SPEC
from pyrelrl import registry
from pyrelrl.cli import main
from pyrelrl.engine import Term
from pyrelrl.explain import Explainer, markdown, prolog_text
from pyrelrl.learn import Policy
from pyrelrl.learn.estimate import estimate_folder
from pyrelrl.learn.pipeline import run
from tests.gridworld_support import grid_config, gridworld_registered  # noqa: F401

ROOT = Path(__file__).resolve().parent.parent


@pytest.fixture
def dyna_run(prolog, tmp_path):
    cfg = grid_config("learning.algorithm=dyna", "training.episodes=40")
    out = tmp_path / "dyna"
    run(SPEC, cfg, out, prolog=prolog, progress=False).policy.close()
    return out


def test_the_decision_list_has_one_entry_per_r_state(prolog, dyna_run):
    with Policy.load(dyna_run, prolog=prolog) as policy:
        ex = Explainer(policy)
        entries = ex.entries("nav")
        text = markdown(ex, ["nav"], top=None, aliasing=True)
        q = policy.tables["nav"]
    assert len(entries) == len(set(q.rstates())) == 8
    visits = [e.total for e in entries]
    assert visits == sorted(visits, reverse=True)  # most visited first
    for e in entries:
        assert e.chosen == max(e.q, key=lambda i: (e.q[i], -i))  # the greedy rule
        assert f"r_action({e.chosen}, nav," in e.clause
        assert e.source.startswith("from expert episode") or e.source.startswith("from training")
        assert sum(p for _, p in e.expected) == pytest.approx(1.0)
    assert len(re.findall(r"^### \d+\. \[", text, re.M)) == 8
    assert "leads to:" in text and "| goal_x(" in text


def test_swipl_explains_the_choice_the_python_policy_makes(prolog, dyna_run):
    states = SPEC.sample_states("nav", 30, 3)
    with Policy.load(dyna_run, prolog=prolog) as policy:
        rng = np.random.default_rng(0)
        mine = [policy.act("nav", s, rng).id for s in states]
        ex = Explainer(policy)
        model = ex.model.kinds["nav"]
        succ = {
            d.rstate: model.successors(d.rstate, d.id)
            for d in (policy.act("nav", s, rng) for s in states)
        }
    goals = ",".join(
        f"relrl:explain(grid, nav, grid({','.join(str(int(a)) for a in s.args)}), "
        f"why(_, C{i}, [alt(A{i}, _, _, _)|_], E{i}, [_])), write(C{i}/A{i}/E{i}), nl"
        for i, s in enumerate(states)
    )
    res = subprocess.run(
        ["swipl", "-q", "-g", goals, "-t", "halt", str(dyna_run / "load.pl")],
        capture_output=True,
        text=True,
        check=True,
    )
    lines = res.stdout.split()
    assert [int(x.split("/")[0]) for x in lines] == mine
    assert all(x.split("/")[0] == x.split("/")[1] for x in lines)  # the best alternative first
    assert all("terminal(" in x or "goal_x(" in x for x in lines)
    assert len(succ) > 1


def test_the_prolog_format_is_a_consultable_decision_list(prolog, dyna_run, tmp_path):
    with Policy.load(dyna_run, prolog=prolog) as policy:
        text = prolog_text(Explainer(policy), ["nav"], top=5)
    path = tmp_path / "decisions.pl"
    path.write_text(text)
    goal = (
        "aggregate_all(count, decision(nav, _, _, _, _, _, _, _, _), N), write(N), nl, "
        "decision(nav, 1, RS, Id, _, V, [alt(Id, _, V)|_], [_-_|_], From), "
        "write(RS/Id/From), nl"
    )
    res = subprocess.run(
        ["swipl", "-q", "-g", goal, "-t", "halt", str(path)],
        capture_output=True,
        text=True,
        check=True,
    )
    lines = res.stdout.splitlines()
    assert lines[0] == "5"
    assert "from " in lines[1]


def test_explain_on_the_blocks_policy_through_the_cli(tmp_path, capsys):
    shipped = registry.get("blocks").default_policy()
    assert shipped is not None
    folder = tmp_path / "blocks"
    shutil.copytree(shipped, folder)
    (folder / "model.pl").unlink(missing_ok=True)
    assert main(["explain", "--policy", str(folder)]) == 0
    plain = capsys.readouterr().out
    assert "No `model.pl`" in plain and "### 6. [" in plain
    estimate_folder(folder, episodes=10, seed=1)
    assert main(["explain", "--policy", str(folder), "--aliasing", "--top", "3"]) == 0
    text = capsys.readouterr().out
    assert text.count("### ") == 4  # three entries and the aliasing table
    # The shipped greedy choices (domains/blocks/README.md) with the clauses' provenance.
    chosen = re.findall(r"\*\*r-action (\d+)\*\*", text)
    assert set(chosen) <= {"9", "1", "5", "15", "12", "7"}
    assert "height(A, D, " in text and "from expert episode" in text
    assert main(["explain", "--policy", str(folder), "--kind", "nav"]) == 2
    assert "has no kind nav (it has stack)" in capsys.readouterr().err


def test_an_r_state_without_a_model_is_explained_from_its_q_values(prolog, tmp_path):
    cfg = grid_config("training.episodes=10")
    out = tmp_path / "q"
    run(SPEC, cfg, out, prolog=prolog, progress=False).policy.close()
    assert not (out / "model.pl").exists()  # rQ-learning counts no model
    with Policy.load(out, prolog=prolog) as policy:
        ex = Explainer(policy)
        entries = ex.entries("nav")
        assert entries and all(e.expected == [] and e.total == 0 for e in entries)
        goal = Term(
            ":", "relrl", Term("explain", "grid", "nav", Term("grid", 0, 0, 3, 3, 6), _v("W"))
        )
        why = prolog.query_once(goal)["W"]
    assert why.name == "why" and why.args[3] == ()  # no model: nothing expected


def _v(name: str):
    from pyrelrl.engine import Var

    return Var(name)
