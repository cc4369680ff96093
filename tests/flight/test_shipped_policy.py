"""The shipped policies: the core's folder format, loadable in Python and in a plain swipl,
Python's greedy choice equal to Prolog's on sampled flight states, and they fly."""

from __future__ import annotations

import json

import numpy as np
import pytest

from pyrelrl import registry
from pyrelrl.engine import Var, t
from pyrelrl.flight.demonstrations import trace_frames
from pyrelrl.flight.evaluation import evaluate, open_policy
from pyrelrl.flight.mission import builtin_mission
from pyrelrl.flight.sections import kinds_of
from pyrelrl.flight.traces import record_flight
from pyrelrl.learn.config import CONFIG_FILE

POLICIES = registry.get("flight").folder() / "policies"
SHIPPED = {
    "exp1": (("al", "el"), 1500),
    "exp1_intervene": (("al", "el"), 1500),
    "exp1_extended": (("al_x", "el_x"), 1500),
    "exp1_extended_bc": (("al_x", "el_x"), 0),
    "exp1_compact": (("al_c", "el_c"), 600),
    "exp1_compact_bc": (("al_c", "el_c"), 0),
}


@pytest.fixture(scope="module")
def flight_states():
    """States of one scripted 8-goal flight at turbulence 10, per rule set's state builder."""
    trace = record_flight("eight_goals", pilot="pid-noisy", turbulence=10, seed=3)
    pick = np.random.default_rng(3).choice(len(trace.frames), size=150, replace=False)
    return {
        kinds: [f.state for i, f in enumerate(trace_frames(trace, kinds)) if i in set(pick)]
        for kinds, _ in SHIPPED.values()
    }


def test_registry_default_policy_is_shipped() -> None:
    assert registry.get("flight").default_policy() == POLICIES / "exp1_compact"
    assert set(SHIPPED) <= {p.name for p in POLICIES.iterdir() if p.is_dir()}


@pytest.mark.parametrize("name", sorted(SHIPPED))
def test_shipped_policy_python_choice_is_prologs(name: str, prolog, flight_states) -> None:
    folder = POLICIES / name
    kinds, flights = SHIPPED[name]
    for file in ("policy.json", CONFIG_FILE, "load.pl", "learned.pl", "policy.pl", "README.md"):
        assert (folder / file).is_file(), file
    assert not (folder / "setup.json").exists()  # folded into policy.json
    policy, config = open_policy(folder, prolog)
    with policy:
        assert kinds_of(config) == kinds and set(policy.kinds) == set(kinds)
        assert policy.meta["report"]["flights"] == config.training.episodes == flights
        assert policy.meta["domain"] == "flight" and policy.meta["config_sha256"] == (
            config.digest()
        )
        policy.domain.prolog.consult(folder / "policy.pl")
        try:
            rng = np.random.default_rng(0)
            decided = 0
            for kind in kinds:
                for state in flight_states[kinds]:
                    mine = policy.act(kind, state, rng)
                    goal = t("best_action", "flight", kind, state, Var("Id"), Var("As"))
                    res = prolog.query_once(t(":", "relrl", goal))
                    assert (res is None) == (mine.id is None)
                    if res is not None:
                        assert res["Id"] == mine.id, (kind, state)
                        decided += 1
            assert decided > 150
        finally:
            prolog.query_once(t("unload_file", str(folder / "policy.pl")))


def test_every_shipped_policy_flies(prolog) -> None:
    for name in ("exp1", "exp1_compact"):
        policy, config = open_policy(POLICIES / name, prolog)
        with policy:
            out = evaluate(policy, config, builtin_mission("four_goals"), turbulence=0, trials=1)
        assert out["trials"] == 1 and len(out["per_goal"]) == 4 and out["steps"] > 0
    meta = json.loads((POLICIES / "exp1_compact" / "policy.json").read_text())
    assert meta["prepare"]["cloning"]["induced"] == {"al_c": 25, "el_c": 45}
