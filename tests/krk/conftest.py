"""Shared KRK fixtures: tablebases built once per test session (8x8 takes under a second)."""

from __future__ import annotations

import pytest

from pyrelrl.krk.tablebase import Tablebase


@pytest.fixture(scope="session")
def tb4() -> Tablebase:
    return Tablebase.build(4)


@pytest.fixture(scope="session")
def tb5() -> Tablebase:
    return Tablebase.build(5)


@pytest.fixture(scope="session")
def tb8() -> Tablebase:
    return Tablebase.build(8)
