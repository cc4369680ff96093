"""The grid world of examples/gridworld registered for a test module, and its configuration
with overrides (tests of the pipeline, the model, planning and explain use both)."""

from __future__ import annotations

from collections.abc import Iterator
from pathlib import Path

import pytest

from examples.gridworld.gridworld import SPEC
from pyrelrl import registry
from pyrelrl.learn.config import RunConfig, load_config, parse_override

GRID = Path(__file__).resolve().parent.parent / "examples" / "gridworld" / "train.toml"


@pytest.fixture(autouse=True)
def gridworld_registered() -> Iterator[None]:
    """Registers the grid world for each test of a module that imports this fixture."""
    registry.register(SPEC)
    yield
    registry.unregister(SPEC.name)


def grid_config(*overrides: str) -> RunConfig:
    """examples/gridworld/train.toml with ``key=value`` overrides."""
    return load_config(GRID, lambda _n: SPEC.schema(), [parse_override(o) for o in overrides])
