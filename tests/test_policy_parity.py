"""One greedy rule: for every shipped policy folder of every registered domain, the r-action
Python's Policy chooses is the one ``relrl:best_action/5`` answers from the exported
``policy.pl``, on sampled states of each kind (KRK's every-position check: tests/krk)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from pyrelrl import registry
from pyrelrl.engine import Var, qualified, t
from pyrelrl.learn import Policy

SAMPLES = 150


def shipped_policies() -> list[tuple[str, Path]]:
    out = []
    for name in registry.names():
        spec = registry.get(name)
        if not spec.has_sampler():
            continue
        for meta in sorted((spec.folder() / "policies").glob("*/policy.json")):
            out.append((name, meta.parent))
    return out


@pytest.mark.parametrize(("name", "folder"), shipped_policies(), ids=lambda v: str(v))
def test_python_and_prolog_choose_the_same_r_action(prolog, name, folder):
    spec = registry.get(name)
    with Policy.load(folder, prolog=prolog) as policy:
        prolog.consult(folder / "policy.pl")
        try:
            _compare(spec, policy, prolog)
        finally:  # other policies of the module must not see these q/3 facts
            prolog.query_once(t("unload_file", str((folder / "policy.pl").resolve())))


def _compare(spec, policy, prolog) -> None:
    rng = np.random.default_rng(0)
    compared = 0
    for kind in policy.kinds:
        for state in spec.sample_states(kind, SAMPLES, 3) or []:
            mine = policy.act(kind, state, rng).id
            goal = t("best_action", policy.domain.module, kind, state, Var("Id"), Var("_"))
            res = prolog.query_once(qualified("relrl", goal))
            theirs = None if res is None else int(res["Id"])
            assert theirs == mine, (kind, state)
            compared += mine is not None
    assert compared > 0  # the policy made decisions, not only "nothing on offer"
