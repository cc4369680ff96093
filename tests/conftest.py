"""Shared fixtures: every test that touches Prolog runs once per backend."""

from __future__ import annotations

import collections
import os
from collections.abc import Iterator
from pathlib import Path

import pytest

from pyrelrl.engine import BACKENDS, get_prolog

ROOT = Path(__file__).resolve().parent.parent
TOY_RULES = ROOT / "examples" / "gridworld" / "rules.pl"
_backend_counts: collections.Counter[str] = collections.Counter()


@pytest.fixture(params=BACKENDS)
def backend(request: pytest.FixtureRequest) -> str:
    """The name of a Prolog backend; tests using it run for janus and for pyswip."""
    _backend_counts[request.param] += 1
    return request.param


@pytest.fixture
def prolog(backend: str):
    return get_prolog(backend)


@pytest.fixture
def toy(prolog, tmp_path):
    """The grid world's Domain with its learned r-actions in a fresh ``learned.pl``."""
    from pyrelrl.learn import Domain

    d = Domain(TOY_RULES, prolog=prolog, learned=tmp_path / "learned.pl")
    d.reset_learned()
    yield d
    if not d.closed:
        d.reset_learned()
        d.close()


@pytest.fixture(scope="module")
def local_ray() -> Iterator[None]:
    """One real local Ray of 2 CPUs for a test module (starting one costs seconds);
    ``run_sweep`` uses an initialised Ray as it is. Its workers inherit the environment, so
    the checkout goes first on their PYTHONPATH: they import tests.*, examples.* and
    benchmarks.* trial functions from it."""
    ray = pytest.importorskip("ray")
    old = os.environ.get("PYTHONPATH")
    os.environ["PYTHONPATH"] = str(ROOT) + (os.pathsep + old if old else "")
    ray.init(num_cpus=2, include_dashboard=False, log_to_driver=False)
    try:
        yield
    finally:
        ray.shutdown()
        if old is None:
            os.environ.pop("PYTHONPATH", None)
        else:
            os.environ["PYTHONPATH"] = old


def pytest_terminal_summary(terminalreporter, exitstatus, config):  # noqa: ARG001
    if _backend_counts:
        parts = ", ".join(f"{n} on {b}" for b, n in sorted(_backend_counts.items()))
        terminalreporter.write_line(f"pyrelrl: Prolog-backed tests run per backend: {parts}")
