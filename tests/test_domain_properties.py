"""Property tests on every shipped domain that can sample states: each state has exactly one
r-state, and r-actions without postconditions satisfy the chapter's consistency condition."""

from __future__ import annotations

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from pyrelrl.core_cli import sampler_for
from pyrelrl.engine import get_prolog
from pyrelrl.learn import Domain
from pyrelrl.paths import domain_dir

DOMAINS = [
    name
    for name in ("krk", "flight", "robot")
    if sampler_for(name) is not None and (domain_dir(name) / "rules.pl").exists()
]


@pytest.fixture(scope="module", params=DOMAINS)
def shipped(request):
    name = request.param
    d = Domain(domain_dir(name) / "rules.pl", prolog=get_prolog("janus"))
    for learned in sorted((domain_dir(name) / "policies").glob("*/learned.pl")):
        d.prolog.consult(learned)
    yield name, d
    d.reset_learned()


def _postcondition_kind(d: Domain, kind: str) -> bool:
    from pyrelrl.engine import Var, t

    return d.prolog.holds(
        t(
            ",",
            t("current_predicate", t("/", "post_feature", 2)),
            t("post_feature", kind, Var("_")),
        ),
        module=d.module,
    )


@settings(
    max_examples=15, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture]
)
@given(seed=st.integers(0, 2**31 - 1))
def test_each_state_has_one_r_state_and_consistent_r_actions(shipped, seed):
    name, d = shipped
    sample = sampler_for(name)
    for kind in d.kinds():
        states = sample(kind, 12, seed)
        for s in states:
            rs = d.rstate(kind, s)
            assert len({a.name for a in rs}) == len(rs) == len(d.features(kind))
        if not _postcondition_kind(d, kind):
            assert d.consistency(kind, states) == []
