"""Shared fixtures of the robot tests."""

from __future__ import annotations

import pytest

from pyrelrl.robot.maps import RobotMap, load_map


@pytest.fixture(scope="session")
def map1() -> RobotMap:
    return load_map("map1")
