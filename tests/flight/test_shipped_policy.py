"""The shipped experiment-1 policy loads, answers Prolog queries and flies."""

from __future__ import annotations

import pytest

from pyrelrl.engine import Term, Var, t
from pyrelrl.flight.evaluate import evaluate, load_policy, shipped_policy_dir
from pyrelrl.flight.mission import builtin_mission


@pytest.fixture
def policy(prolog):
    folder = shipped_policy_dir("exp1")
    if not (folder / "policy.json").is_file():
        pytest.skip("no shipped exp1 policy")
    return load_policy(folder, prolog)


def test_shipped_policy_answers_and_flies(policy) -> None:
    assert policy.kinds == ("al", "el")
    assert policy.meta["flights"] == 1500
    state = Term("flight", 5000.0, 3.0, -12.0, 2.0, 0.5, 0.0, 0.0)
    res = policy.domain.prolog.query_once(
        t(":", "relrl", t("best_action", "flight", "al", state, Var("Id"), Var("As")))
    )
    assert res is not None and isinstance(res["Id"], int)
    out = evaluate(policy, builtin_mission("four_goals"), turbulence=0, trials=1, seed=0)
    assert out["trials"] == 1 and len(out["per_goal"]) == 4


# Every shipped policy folder (the chapter's and the extended ones) loads and flies.
SHIPPED = {
    "exp1": ("al", "el"),
    "exp1_extended": ("al_x", "el_x"),
    "exp1_extended_bc": ("al_x", "el_x"),
    "exp1_compact": ("al_c", "el_c"),
    "exp1_compact_bc": ("al_c", "el_c"),
}


@pytest.mark.parametrize("name", sorted(SHIPPED))
def test_every_shipped_policy_loads_and_flies(name: str, prolog) -> None:
    folder = shipped_policy_dir(name)
    if not (folder / "policy.json").is_file():
        pytest.skip(f"no shipped {name} policy")
    pol = load_policy(folder, prolog)
    assert pol.kinds == SHIPPED[name]
    assert pol.meta["flights"] <= 1500
    assert (folder / "README.md").is_file()
    out = evaluate(pol, builtin_mission("four_goals"), turbulence=0, trials=1, seed=0)
    assert out["trials"] == 1 and len(out["per_goal"]) == 4 and out["no_action_steps"] >= 0
