"""Shared fixtures: every test that touches Prolog runs once per backend."""

from __future__ import annotations

import collections
from pathlib import Path

import pytest

from pyrelrl.engine import BACKENDS, get_prolog

TOY_RULES = Path(__file__).resolve().parent.parent / "examples" / "gridworld" / "rules.pl"
_backend_counts: collections.Counter[str] = collections.Counter()


@pytest.fixture(params=BACKENDS)
def backend(request: pytest.FixtureRequest) -> str:
    """The name of a Prolog backend; tests using it run for janus and for pyswip."""
    _backend_counts[request.param] += 1
    return request.param


@pytest.fixture
def prolog(backend: str):
    return get_prolog(backend)


def pytest_terminal_summary(terminalreporter, exitstatus, config):  # noqa: ARG001
    if _backend_counts:
        parts = ", ".join(f"{n} on {b}" for b, n in sorted(_backend_counts.items()))
        terminalreporter.write_line(f"pyrelrl: Prolog-backed tests run per backend: {parts}")
