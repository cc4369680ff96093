"""Shared fixtures of the robot tests."""

from __future__ import annotations

from collections.abc import Callable, Iterator
from pathlib import Path
from typing import Any

import pytest

from pyrelrl import registry
from pyrelrl.learn import Domain
from pyrelrl.robot.maps import RobotMap, load_map
from pyrelrl.robot.spec import SPEC
from pyrelrl.robot.state import Snapshot

SMALL_MAP = Path(__file__).resolve().parent / "map1_small.toml"


@pytest.fixture(scope="session")
def map1() -> RobotMap:
    return load_map("map1")


@pytest.fixture(scope="session")
def small_map() -> RobotMap:
    return load_map(SMALL_MAP)


@pytest.fixture
def domain(prolog) -> Iterator[Domain]:
    """The robot rules on each backend (closed after the test: one open Domain per module)."""
    with SPEC.make_domain(prolog=prolog) as d:
        yield d


@pytest.fixture
def cli(monkeypatch: pytest.MonkeyPatch) -> Callable[[list[str]], int]:
    """``pyrelrl`` with only the robot's commands (the other domains are not imported)."""
    from pyrelrl.cli import main

    monkeypatch.setattr(registry, "names", lambda: ["robot"])
    return main


@pytest.fixture
def snap() -> Callable[..., Snapshot]:
    """A snapshot in a corridor, route point straight ahead; keywords replace its fields."""

    def make(**kw: Any) -> Snapshot:
        base: dict[str, Any] = dict(
            place="in_corridor",
            goal=(10.0, 2.0),
            route=(0.0, 0.6),
            leader=None,
            free=(3.0, 1.0, 1.0),
        )
        base.update(kw)
        return Snapshot(**base)

    return make
