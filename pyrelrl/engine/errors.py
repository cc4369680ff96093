"""Python exceptions for what goes wrong on the Prolog side, with file and line where known."""

from __future__ import annotations

from typing import Any

from pyrelrl.errors import PyrelrlError


class PrologError(PyrelrlError):
    """A Prolog exception: ``term`` is the decoded exception term, ``text`` SWI's message."""

    def __init__(self, text: str, term: Any = None):
        super().__init__(text)
        self.term = term
        self.text = text


class PrologLoadError(PrologError):
    """A ``.pl`` file did not load cleanly; ``path`` and ``line`` locate the first error."""

    def __init__(
        self,
        text: str,
        path: str | None,
        line: int | None,
        term: Any = None,
        errors: list[str] | None = None,
    ):
        where = f"{path}:{line}: " if path and line else (f"{path}: " if path else "")
        super().__init__(where + text, term)
        self.path = path
        self.line = line
        self.errors = errors or [text]


class PrologSyntaxError(PrologLoadError):
    """A syntax error in a ``.pl`` file."""


class MissingPredicateError(PrologError):
    """A predicate was called that no loaded file defines."""

    def __init__(self, text: str, predicate: str, should_be_in: str | None, term: Any = None):
        hint = f" (it should be defined in {should_be_in})" if should_be_in else ""
        super().__init__(f"undefined predicate {predicate}{hint}", term)
        self.predicate = predicate
        self.should_be_in = should_be_in
        self.detail = text


class PrologTimeout(PrologError):
    """A goal ran past its time limit (a feature predicate that does not terminate)."""


class FeatureError(PrologError):
    """A feature predicate failed, gave several values or a non-ground value for a state."""

    def __init__(self, text: str, feature: str, why: str, term: Any = None):
        super().__init__(text, term)
        self.feature = feature
        self.why = why
