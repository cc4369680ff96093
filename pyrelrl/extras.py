"""Optional dependencies, the extras of ``pip install pyrelrl[...]``.

The core needs numpy, janus-swi and pyswip only. A domain's simulator (jsbsim for flight,
pymunk for robot) and tools such as matplotlib are extras: they are imported when first
used, and a missing one is a one-line :class:`MissingExtraError` naming the extra to
install, so that ``pyrelrl domains`` still lists every domain on a core-only install.
"""

from __future__ import annotations

import importlib
import types
from collections.abc import Callable
from typing import Any

from pyrelrl.errors import PyrelrlError

EXTRAS: dict[str, str] = {
    "jsbsim": "flight",
    "pymunk": "robot",
    "matplotlib": "plot",
    "tensorboardX": "tensorboard",
}
"""Top-level module -> the extra of pyproject.toml that installs it."""


class MissingExtraError(PyrelrlError):
    """An optional dependency is not installed; the message names the extra."""

    def __init__(self, module: str, purpose: str) -> None:
        self.module = module
        self.extra = EXTRAS[module]
        super().__init__(
            f"{purpose} needs {module}, which is not installed: pip install 'pyrelrl[{self.extra}]'"
        )


def require(module: str, purpose: str) -> types.ModuleType:
    """``import module``, or a :class:`MissingExtraError` saying what ``purpose`` lacks."""
    try:
        return importlib.import_module(module)
    except ModuleNotFoundError as e:
        if e.name != module.partition(".")[0]:
            raise  # the extra is there but something it imports is not: not ours to reword
        raise MissingExtraError(module, purpose) from None


class _LazyModule(types.ModuleType):
    """Stands for a module until an attribute is first read, then imports it (once)."""

    def __init__(
        self, name: str, purpose: str, on_import: Callable[[types.ModuleType], None] | None
    ) -> None:
        super().__init__(name)
        self.__dict__["_lazy"] = (purpose, on_import)

    def __getattr__(self, attr: str) -> Any:
        # Only called for names not in __dict__: after the first import every attribute is.
        purpose, on_import = self.__dict__["_lazy"]
        module = require(self.__name__, purpose)
        if on_import is not None:
            on_import(module)
        self.__dict__.update(module.__dict__)
        return getattr(module, attr)


def lazy(
    module: str, purpose: str, on_import: Callable[[types.ModuleType], None] | None = None
) -> types.ModuleType:
    """A stand-in for ``import module`` at the top of a file: the import happens at the first
    attribute access (``on_import(module)`` right after it), so importing the file never
    needs the extra."""
    return _LazyModule(module, purpose, on_import)
