"""Shared fixtures for the flight tests."""

from __future__ import annotations

import pytest

from pyrelrl.flight.mission import Mission, builtin_mission


@pytest.fixture(scope="session")
def eight_goals() -> Mission:
    return builtin_mission("eight_goals")


@pytest.fixture(scope="session")
def four_goals() -> Mission:
    return builtin_mission("four_goals")
