"""The janus-swi backend (default): goals and results travel in the bridge's encoded form."""

from __future__ import annotations

from typing import Any

from pyrelrl.engine.terms import PlValue, String, Term, Var

# Constant query texts: only the bindings carry data. Variables starting with an underscore
# are not sent back by janus (they may be compound terms, which it cannot convert).
_RUN = "pyrelrl_bridge:run_encoded(G, M, L, R)"
_VIEW = "pyrelrl_bridge:decode(SE, _S, _), relrl:view(D, K, _S, R, I, A)"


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
            return Term._raw(value[1], tuple([_decode_arg(a) for a in value[2]]))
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

    def view(
        self, domain: str, kind: str, state: PlValue
    ) -> tuple[int, list[int], list[list[int]]]:
        """``relrl:view/6`` without the generic wrapper (the learner's hot path). Raises
        :class:`FastPathError` on failure or exception; the caller then repeats the call
        through :meth:`run` to get the translated error."""
        try:
            res = self._janus.query_once(_VIEW, {"SE": encode(state), "D": domain, "K": kind})
        except self._janus.PrologError as e:
            raise FastPathError(str(e)) from None
        if not res["truth"]:
            raise FastPathError("relrl:view/6 failed")
        return res["R"], res["I"], res["A"]


class FastPathError(Exception):
    """A fast-path call did not succeed normally; use the generic path for the details."""
