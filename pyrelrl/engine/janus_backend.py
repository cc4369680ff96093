"""The janus-swi backend (default): goals and results travel in the bridge's encoded form."""

from __future__ import annotations

from typing import Any

from pyrelrl.engine.backend import FastPathError
from pyrelrl.engine.terms import PlValue, String, Term, Var

# Constant query texts: only the bindings carry data. Variables starting with an underscore
# are not sent back by janus (they may be compound terms, which it cannot convert).
_RUN = "pyrelrl_bridge:run_encoded(G, M, L, R)"


_NUMBERS = (int, float)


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
        # Numbers pass as they are (exact types: a bool is an atom); state terms are mostly
        # numbers, and this is on the learner's per-step path.
        return ("$t", value.name, [a if type(a) in _NUMBERS else encode(a) for a in value.args])
    if isinstance(value, list | tuple):
        return [encode(v) for v in value]
    raise TypeError(f"cannot pass {type(value).__name__} {value!r} to Prolog")


def decode(value: Any) -> PlValue:
    """The bridge's encoded result -> Python value (lists stay lists at the top level)."""
    if type(value) is list:
        return [_decode(v) if type(v) is tuple else v for v in value]
    return _decode(value) if type(value) is tuple else value


def _decode(value: Any) -> PlValue:
    # Hot path: called for every compound of every result, so dispatch on exact types.
    cls = type(value)
    if cls is tuple:
        tag = value[0]
        if tag == "$t":
            return Term.from_args(value[1], tuple([_decode_arg(a) for a in value[2]]))
        if tag == "$s":
            return String(value[1])
        if tag == "$v":
            return Var(value[1])
        raise TypeError(f"unexpected value from the janus bridge: {value!r}")
    if cls is list:
        return [_decode(v) for v in value]
    return value


def _decode_arg(value: Any) -> PlValue:
    cls = type(value)
    if cls is tuple:
        return _decode(value)
    if cls is list:
        return tuple([_decode_arg(v) for v in value])
    return value


class JanusBackend:
    """Reach SWI-Prolog through janus-swi (about 3-6 us per small query)."""

    name = "janus"

    def __init__(self) -> None:
        import janus_swi

        self._janus = janus_swi

    def run(self, goal: PlValue, mode: str, time_limit: float) -> PlValue:
        result = self._janus.query_once(_RUN, {"G": encode(goal), "M": mode, "L": time_limit})
        return decode(result["R"])

    def views(self, domain: str, kinds: list[str], state: PlValue) -> list[Any]:
        """``relrl:views/4`` without the generic wrapper (the learner's hot path), through
        janus's ``apply_once``, which parses no query text. Raises :class:`FastPathError` on
        failure or exception; the caller then repeats the call through :meth:`run` to get
        the translated error."""
        try:
            rows = self._janus.apply_once(
                "pyrelrl_bridge", "views_encoded", encode(state), domain, kinds, fail=None
            )
        except self._janus.PrologError as e:
            raise FastPathError(str(e)) from None
        if rows is None:
            raise FastPathError("relrl:views/4 failed")
        return list(rows)
