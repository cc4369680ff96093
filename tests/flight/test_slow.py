"""Long flight runs (``pytest -m slow``): the experiment-1 preparation and a short training."""

from __future__ import annotations

import pytest

from pyrelrl.flight.experiment import experiments_dir, load_experiment, prepare
from pyrelrl.flight.relational import rules_path
from pyrelrl.learn import Domain


@pytest.mark.slow
def test_exp1_bc_and_exploration_counts(tmp_path) -> None:
    exp = load_experiment(experiments_dir() / "exp1.toml")
    domain = Domain(rules_path(), learned=tmp_path / "learned.pl")
    _, setup = prepare(exp, domain, tmp_path)
    bc, total = setup["bc"], setup["r_actions"]
    assert 100 <= bc["al"] <= 600 and 10 <= bc["el"] <= 75
    assert total["al"] >= bc["al"] and total["el"] >= bc["el"]
    assert setup["exploration"]["converged"]
    again = Domain(rules_path(), learned=tmp_path / "again.pl")
    _, setup2 = prepare(exp, again, tmp_path / "again")
    assert setup2["r_actions"] == total  # same seeds, same r-actions
