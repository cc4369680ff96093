"""Extras are imported on first use: the registry, the command line and every domain's spec
load without jsbsim or pymunk, and a missing extra is a one-line error naming it."""

from __future__ import annotations

import subprocess
import sys
import types

import pytest

from pyrelrl.extras import MissingExtraError, lazy, require


def test_nothing_imports_a_simulator_until_it_is_used():
    code = (
        "import sys\n"
        "from pyrelrl import cli, registry\n"
        "cli.build_parser()\n"
        "for name in registry.names(): registry.get(name).schema()\n"
        "import pyrelrl.flight.spec, pyrelrl.robot.spec, pyrelrl.robot\n"
        "print(sorted(m for m in ('jsbsim', 'pymunk', 'matplotlib') if m in sys.modules))\n"
        "from pyrelrl.robot.maps import load_map\n"
        "from pyrelrl.robot.world import World\n"
        "World(load_map('map1'))\n"
        "print(sorted(m for m in ('jsbsim', 'pymunk') if m in sys.modules))\n"
    )
    out = subprocess.run(
        [sys.executable, "-c", code], capture_output=True, text=True, check=True, timeout=300
    )
    assert out.stdout.splitlines() == ["[]", "['pymunk']"]


def test_a_missing_extra_names_it(monkeypatch):
    monkeypatch.setitem(sys.modules, "jsbsim", None)
    with pytest.raises(MissingExtraError) as info:
        require("jsbsim", "the flight domain")
    assert str(info.value) == (
        "the flight domain needs jsbsim, which is not installed: pip install 'pyrelrl[flight]'"
    )
    stand_in = lazy("jsbsim", "the flight domain")
    with pytest.raises(MissingExtraError, match=r"pip install 'pyrelrl\[flight\]'"):
        stand_in.FGFDMExec  # noqa: B018


def test_a_lazy_module_imports_once_and_then_is_the_module():
    seen: list[types.ModuleType] = []
    stand_in = lazy("json", "a test", seen.append)
    assert stand_in.dumps([1]) == "[1]"
    assert stand_in.loads("2") == 2
    import json

    assert seen == [json] and stand_in.JSONDecodeError is json.JSONDecodeError


def test_a_module_missing_inside_an_installed_extra_is_not_reworded(monkeypatch):
    monkeypatch.setitem(sys.modules, "json.decoder", None)
    monkeypatch.delitem(sys.modules, "json", raising=False)
    with pytest.raises(ModuleNotFoundError):
        require("json", "a test")
