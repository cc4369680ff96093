"""The small term type through which Python values become Prolog terms and back.

Python ``str`` is a Prolog atom, :class:`String` a Prolog string, :class:`Term` a compound,
:class:`Var` a named variable, ``list``/``tuple`` a Prolog list, ``int``/``float`` numbers and
``bool`` the atoms ``true``/``false``. Nothing is ever parsed from text.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, TypeAlias


class String(str):
    """A Prolog string (as opposed to an atom, which is a plain ``str``)."""

    def __repr__(self) -> str:
        return f"String({str.__repr__(self)})"


@dataclass(frozen=True, slots=True)
class Var:
    """A logic variable; variables with the same name in one goal are the same variable."""

    name: str

    def __repr__(self) -> str:
        return self.name


def _freeze(value: Any) -> Any:
    if isinstance(value, list | tuple):
        return tuple(_freeze(v) for v in value)
    return value


@dataclass(frozen=True, slots=True)
class Term:
    """A compound term ``name(arg, ...)``; list arguments are stored as tuples (hashable)."""

    name: str
    args: tuple[Any, ...]
    # Computed once: r-states (tuples of terms) key the Q-table and the eligibility traces,
    # which hash them several times per step.
    _hash: int = field(init=False, repr=False, compare=False)

    def __init__(self, name: str, *args: Any) -> None:
        frozen = tuple(_freeze(a) for a in args)
        object.__setattr__(self, "name", name)
        object.__setattr__(self, "args", frozen)
        object.__setattr__(self, "_hash", hash((name, frozen)))

    @classmethod
    def from_args(cls, name: str, args: tuple[Any, ...]) -> Term:
        """The term ``name(*args)`` from a tuple of hashable arguments, taken as it is (no
        list to freeze): the fast way for state terms built at every step."""
        term = object.__new__(cls)
        object.__setattr__(term, "name", name)
        object.__setattr__(term, "args", args)
        object.__setattr__(term, "_hash", hash((name, args)))
        return term

    def __hash__(self) -> int:
        return self._hash

    def __reduce__(self) -> tuple[Any, ...]:
        # The hash of a str differs between processes: rebuild it where the term arrives.
        return (Term.from_args, (self.name, self.args))

    @property
    def arity(self) -> int:
        return len(self.args)

    def __repr__(self) -> str:
        if self.name in _INFIX and len(self.args) == 2:
            return f"{_show(self.args[0])}{self.name}{_show(self.args[1])}"
        if not self.args:
            return f"{self.name}()"
        return f"{self.name}({', '.join(_show(a) for a in self.args)})"


_INFIX = frozenset({":", "/", "=", "-"})


def _show(value: Any) -> str:
    if isinstance(value, Term | Var | String):
        return repr(value)
    if isinstance(value, tuple | list):
        return "[" + ", ".join(_show(v) for v in value) + "]"
    return str(value)


PlValue: TypeAlias = Any
"""Any value that converts to a Prolog term (see the module docstring)."""


def t(name: str, *args: PlValue) -> Term:
    """Shorthand for :class:`Term`: ``t("feature", "el", Var("F"))``."""
    return Term(name, *args)


def conj(*goals: PlValue) -> PlValue:
    """The conjunction ``(G1, G2, ...)`` of goals (``true`` when empty)."""
    if not goals:
        return "true"
    result = goals[-1]
    for g in reversed(goals[:-1]):
        result = Term(",", g, result)
    return result


def qualified(module: str, goal: PlValue) -> Term:
    """``Module:Goal``."""
    return Term(":", module, goal)


def to_key(value: PlValue) -> Any:
    """A hashable version of a decoded Prolog value (lists become tuples)."""
    return _freeze(value)


def show(value: PlValue) -> str:
    """Prolog-like text of a value, for humans (messages, tables); never parsed back."""
    return _show(value)
