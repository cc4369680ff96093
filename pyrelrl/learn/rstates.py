"""R-states as Python holds them: tuples of ground ``feature(value)`` terms, one object per
r-state in a process, with the hash computed once (the learners' hot path hashes them)."""

from __future__ import annotations

from collections.abc import Iterable
from typing import Any

RState = tuple[Any, ...]
"""An r-state: the sorted tuple of ground ``feature(value)`` terms."""


class HashedRState(tuple):
    """An r-state that computes its hash once.

    The Q-table and the eligibility traces hash an (r-state, id) pair several times per
    step; a plain tuple would hash each of its relations every time. Equal to (and hashing
    like) the plain tuple of the same relations, so either finds the other's entries.
    """

    _hash: int

    def __new__(cls, relations: Iterable[Any]) -> HashedRState:
        self = super().__new__(cls, relations)
        self._hash = tuple.__hash__(self)
        return self

    def __hash__(self) -> int:
        return self._hash

    def __reduce__(self) -> tuple[Any, ...]:
        # A str's hash differs between processes: recompute it where the r-state arrives.
        return (canonical_rstate, (tuple(self),))


_CANONICAL: dict[HashedRState, HashedRState] = {}


def canonical_rstate(relations: Iterable[Any]) -> HashedRState:
    """This process's one :class:`HashedRState` of these relations. Every Domain's answers
    and every Q-table read from a file use it, so a Q-table lookup finds its key by identity
    instead of comparing the r-states relation by relation."""
    rstate = HashedRState(relations)
    return _CANONICAL.setdefault(rstate, rstate)
