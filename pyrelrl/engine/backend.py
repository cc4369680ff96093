"""What a Prolog backend must do: run one goal term through ``pyrelrl_bridge:run/5``, and
the learner's per-step call ``relrl:views/4`` directly."""

from __future__ import annotations

from typing import Any, Protocol

from pyrelrl.engine.terms import PlValue


class Backend(Protocol):
    """A way to reach the (single, per-process) SWI-Prolog engine."""

    name: str

    def run(self, goal: PlValue, mode: str, time_limit: float) -> PlValue:
        """Run ``goal`` in ``mode`` (``once``/``all``) and return the decoded result term of
        ``pyrelrl_bridge:run/5``: ``ok(Bindings)``, ``fail`` or ``exception(E, Text)``."""
        ...

    def views(self, domain: str, kinds: list[str], state: PlValue) -> list[Any]:
        """``relrl:views/4``'s Views directly; raise ``FastPathError`` when it does not
        succeed."""
        ...


class FastPathError(Exception):
    """A fast-path call did not succeed normally; use the generic path for the details."""
