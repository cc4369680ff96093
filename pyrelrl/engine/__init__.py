"""The Prolog bridge: one API (:class:`Prolog`), two backends (janus-swi, pyswip)."""

from pyrelrl.engine.errors import (
    FeatureError,
    MissingPredicateError,
    PrologError,
    PrologLoadError,
    PrologSyntaxError,
    PrologTimeout,
)
from pyrelrl.engine.prolog import BACKENDS, Prolog, default_backend, get_prolog
from pyrelrl.engine.terms import String, Term, Var, conj, qualified, show, t, to_key

__all__ = [
    "BACKENDS",
    "FeatureError",
    "MissingPredicateError",
    "Prolog",
    "PrologError",
    "PrologLoadError",
    "PrologSyntaxError",
    "PrologTimeout",
    "String",
    "Term",
    "Var",
    "conj",
    "default_backend",
    "get_prolog",
    "qualified",
    "show",
    "t",
    "to_key",
]
