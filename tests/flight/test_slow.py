"""Long flight runs (``pytest -m slow``): the experiment-1 preparation, twice."""

from __future__ import annotations

import pytest

from pyrelrl import registry
from pyrelrl.learn.config import load_config
from pyrelrl.learn.pipeline import prepare


@pytest.mark.slow
def test_exp1_bc_and_exploration_counts(tmp_path) -> None:
    spec = registry.get("flight")
    config = load_config(
        spec.folder() / "experiments" / "exp1.toml", lambda n: registry.get(n).schema()
    )
    kinds = tuple(spec.make_env(config).kinds)
    reports = []
    for out in (tmp_path / "first", tmp_path / "again"):
        with spec.make_domain(learned=out / "learned.pl") as domain:
            _, report, _ = prepare(spec, config, domain, kinds, out, progress=False)
        reports.append(report)
    bc, total = reports[0]["cloning"]["induced"], reports[0]["r_actions"]
    assert 100 <= bc["al"] <= 600 and 10 <= bc["el"] <= 75
    assert total["al"] >= bc["al"] and total["el"] >= bc["el"]
    assert reports[0]["exploration"]["converged"]
    assert reports[1]["r_actions"] == total  # same seeds, same r-actions
