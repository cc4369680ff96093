"""The janus-swi backend (default): goals and results travel in the bridge's encoded form."""

from __future__ import annotations

from typing import Any

from pyrelrl.engine.terms import PlValue, String, Term, Var

# A constant query text: only the bindings carry data.
_RUN = "pyrelrl_bridge:run_encoded(G, M, L, R)"


def encode(value: PlValue) -> Any:
    """Python value -> the janus-native form that ``pyrelrl_bridge:decode/3`` reads."""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, int | float):
        return value
    if isinstance(value, String):
        return ("$s", str(value))
    if isinstance(value, str):
        return value
    if isinstance(value, Var):
        return ("$v", value.name)
    if isinstance(value, Term):
        if not value.args:
            return value.name
        return ("$t", value.name, [encode(a) for a in value.args])
    if isinstance(value, list | tuple):
        return [encode(v) for v in value]
    raise TypeError(f"cannot pass {type(value).__name__} {value!r} to Prolog")


def decode(value: Any) -> PlValue:
    """The bridge's encoded result -> Python value."""
    if isinstance(value, str):
        return value
    if isinstance(value, bool):  # janus never sends these for encoded terms; be exact anyway
        return "true" if value else "false"
    if isinstance(value, int | float):
        return value
    if isinstance(value, list):
        return [decode(v) for v in value]
    if isinstance(value, tuple):
        tag = value[0]
        if tag == "$t":
            return Term(value[1], *[decode(a) for a in value[2]])
        if tag == "$s":
            return String(value[1])
        if tag == "$v":
            return Var(value[1])
    raise TypeError(f"unexpected value from the janus bridge: {value!r}")


class JanusBackend:
    """Reach SWI-Prolog through janus-swi (about 3-6 us per small query)."""

    name = "janus"

    def __init__(self) -> None:
        import janus_swi

        self._janus = janus_swi

    def run(self, goal: PlValue, mode: str, time_limit: float) -> PlValue:
        result = self._janus.query_once(_RUN, {"G": encode(goal), "M": mode, "L": time_limit})
        return decode(result["R"])
