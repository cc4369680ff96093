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
        t(":", "relrl", t("best_action", "flight", "al", state, Var("Id"), Var("As"))))
    assert res is not None and isinstance(res["Id"], int)
    out = evaluate(policy, builtin_mission("four_goals"), turbulence=0, trials=1, seed=0)
    assert out["trials"] == 1 and len(out["per_goal"]) == 4
