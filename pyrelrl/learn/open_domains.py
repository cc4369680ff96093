"""At most one open :class:`~pyrelrl.learn.domain.Domain` per Prolog module.

The SWI-Prolog engine is shared by the whole process (both backends), and a new Domain starts
by retracting its module's learned r-actions: a second open Domain on one module would erase
the first one's under its feet. A Domain claims its module when it opens and releases it when
closed; one that was garbage-collected no longer counts.
"""

from __future__ import annotations

import gc
import weakref
from pathlib import Path
from typing import Any, Protocol

from pyrelrl.errors import DomainInUseError


class _Owner(Protocol):
    module: str
    rules: Path

    @property
    def closed(self) -> bool: ...


_OPEN: dict[str, weakref.ref[Any]] = {}


def _find(module: str | None, rules: Path | None) -> _Owner | None:
    for mod, ref in list(_OPEN.items()):
        d = ref()
        if d is None or d.closed:
            del _OPEN[mod]
        elif mod == module or d.rules == rules:
            return d  # type: ignore[no-any-return]
    return None


def refuse_second(*, rules: Path, module: str | None = None) -> None:
    """Raise :class:`DomainInUseError` when a Domain on ``module`` (or on the rules file
    ``rules``) is open."""
    if _find(module, rules) is None:
        return
    gc.collect()  # a Domain kept alive only by a reference cycle does not count
    other = _find(module, rules)
    if other is not None:
        raise DomainInUseError(
            f"domain module {other.module!r} already has an open Domain (rules {other.rules});"
            f" call close() on it, or use it as a context manager (with Domain(...) as d:),"
            f" before creating another for {rules}: they share one Prolog engine, and the new"
            " one would erase the other's learned r-actions"
        )


def claim(domain: _Owner) -> None:
    """``domain`` is now the open Domain of its module."""
    _OPEN[domain.module] = weakref.ref(domain)


def release(domain: _Owner) -> None:
    """``domain`` (being closed) no longer holds its module."""
    ref = _OPEN.get(domain.module)
    if ref is not None and ref() is domain:
        del _OPEN[domain.module]
