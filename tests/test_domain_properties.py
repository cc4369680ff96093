"""Property tests on every shipped domain that can sample states: each state has exactly one
r-state, and r-actions without postconditions satisfy the chapter's consistency condition."""

from __future__ import annotations

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from pyrelrl import registry
from pyrelrl.engine import get_prolog
from pyrelrl.learn import Domain

DOMAINS = [name for name in registry.names() if registry.get(name).has_sampler()]


@pytest.fixture(scope="module", params=DOMAINS)
def shipped(request):
    spec = registry.get(request.param)
    d = Domain(spec.rules(), prolog=get_prolog("janus"))
    for learned in sorted((spec.folder() / "policies").glob("*/learned.pl")):
        d.prolog.consult(learned)
    yield spec, d
    d.reset_learned()
    d.close()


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
    spec, d = shipped
    for kind in d.kinds():
        states = spec.sample_states(kind, 12, seed)
        for s in states:
            rs = d.rstate(kind, s)
            assert len({a.name for a in rs}) == len(rs) == len(d.features(kind))
        if not _postcondition_kind(d, kind):
            assert d.consistency(kind, states) == []
