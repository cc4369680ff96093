"""A domain's Prolog knowledge seen from Python: r-states, applicable r-actions, induction.

A domain is a ``rules.pl`` module (see ``prolog/relrl.pl`` for what it declares). Learned
r-actions are asserted into that module and saved, clause by clause, to a consultable file.
"""

from __future__ import annotations

from collections.abc import Iterable, Iterator, Sequence
from contextlib import contextmanager, nullcontext
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from pyrelrl.engine import (
    Prolog,
    PrologLoadError,
    Term,
    Var,
    get_prolog,
    qualified,
    show,
    t,
    to_key,
)
from pyrelrl.fileio import atomic_write_text

RState = tuple[Any, ...]
"""An r-state: the sorted tuple of ground ``feature(value)`` terms."""


@dataclass(frozen=True)
class Induced:
    """What one call of :meth:`Domain.induce` did."""

    id: int
    new: bool
    clause_text: str = ""


@dataclass(frozen=True)
class Violation:
    """An r-action applicable in only some sampled instances of an r-state."""

    rstate: RState
    id: int
    applicable: int
    instances: int


@dataclass
class LearnedFile:
    """The ``.pl`` file that collects induced r-actions, rewritten atomically on every change."""

    path: Path
    module: str
    entries: list[str] = field(default_factory=list)
    _deferred: int = 0
    _dirty: bool = False

    def header(self) -> str:
        m = self.module
        return (
            f"%  r-actions induced by pyrelrl for domain module {m}.\n"
            f"%  Consult after the domain's rules.pl; each clause is an ordinary r-action.\n"
            f":- multifile {m}:r_action/4, {m}:r_action/5.\n"
            f":- dynamic {m}:r_action/4, {m}:r_action/5.\n\n"
        )

    def add(self, comment: str, clause_text: str) -> None:
        self.entries.append(f"% {comment}\n{clause_text}")
        self.save()

    def save(self) -> None:
        if self._deferred:
            self._dirty = True
            return
        atomic_write_text(self.path, self.header() + "\n".join(self.entries))
        self._dirty = False

    @contextmanager
    def batch(self) -> Iterator[None]:
        """Write once at the end (also on error or Ctrl-C) instead of after every clause:
        cloning thousands of frames would otherwise rewrite the file thousands of times."""
        self._deferred += 1
        try:
            yield
        finally:
            self._deferred -= 1
            if not self._deferred and self._dirty:
                self.save()


def _rel(name: str, *args: Any) -> Term:
    """A goal of the ``relrl`` library module."""
    return qualified("relrl", t(name, *args))


class Domain:
    """One domain module loaded into the (per-process) SWI-Prolog engine."""

    def __init__(
        self,
        rules: str | Path,
        *,
        prolog: Prolog | None = None,
        learned: str | Path | None = None,
        feature_timeout: float = 0.0,
    ) -> None:
        self.prolog = prolog or get_prolog()
        self.rules = Path(rules).resolve()
        module = self.prolog.consult(self.rules)
        if module is None:
            raise PrologLoadError(
                "a domain's rules file must be a module (:- module(...))", str(self.rules), 1
            )
        self.module: str = module
        self.feature_timeout = feature_timeout
        self._interned: dict[int, Any] = {}  # relrl's per-process numbering of ground terms
        problems = self.prolog.query_once(_rel("check_domain", module, Var("P")))
        if problems and problems["P"]:
            raise PrologLoadError(
                "domain declarations are incomplete: " + ", ".join(show(p) for p in problems["P"]),
                str(self.rules),
                None,
            )
        self.learned: LearnedFile | None = None
        self._last_resorts: frozenset[int] | None = None
        # The engine is per process: start from the rules file's own r-actions only.
        self.reset_learned()
        if learned is not None:
            self.attach_learned(learned)

    # -- learned clauses ------------------------------------------------------------------
    def attach_learned(self, path: str | Path, *, load: bool = True) -> None:
        """Collect induced r-actions in ``path``; consult it first when it already exists."""
        path = Path(path)
        self.learned = LearnedFile(path, self.module)
        if path.exists() and load:
            self.prolog.consult(path)
            self.learned.entries = _entries_of(path)

    def reset_learned(self) -> None:
        """Retract every r-action that did not come from the rules file itself."""
        for arity in (4, 5):
            head = t("r_action", *[Var(f"A{i}") for i in range(arity)])
            from_rules = t("clause_property", Var("Ref"), t("file", str(self.rules)))
            self.prolog.query_once(
                t(
                    "forall",
                    t(
                        ",",
                        t("clause", qualified(self.module, head), Var("_"), Var("Ref")),
                        t("\\+", from_rules),
                    ),
                    t("erase", Var("Ref")),
                )
            )

    def consult_extra(self, path: str | Path) -> None:
        """Consult another file of r-actions for this module (e.g. hand-written fallbacks)."""
        self.prolog.consult(path)
        self._last_resorts = None

    def last_resorts(self) -> frozenset[int]:
        """Ids of the r-actions declared ``last_resort(Id)`` in the domain module: offered
        only when no other r-action is (see :func:`pyrelrl.learn.loop.offered`)."""
        if self._last_resorts is None:
            res = self.prolog.query_once(_rel("last_resorts", self.module, Var("Ids")))
            self._last_resorts = frozenset(int(i) for i in res["Ids"]) if res else frozenset()
        return self._last_resorts

    # -- the hot path ---------------------------------------------------------------------
    def rstate(self, kind: str, state: Any) -> RState:
        """The r-state of a ground ``state`` term for ``kind``."""
        res = self.prolog.query_once(
            _rel("rstate", self.module, kind, state, Var("R")), timeout=self.feature_timeout
        )
        assert res is not None  # rstate/4 is det or raises
        return to_key(res["R"])

    def rstate_and_actions(self, kind: str, state: Any) -> tuple[RState, dict[int, list[Any]]]:
        """The r-state and every applicable r-action id with its ground instantiations."""
        r, ids, actions = self.prolog.view(self.module, kind, state, timeout=self.feature_timeout)
        interned = self._interned
        if r not in interned or any(n not in interned for ns in actions for n in ns):
            self._fetch_interned({r, *(n for ns in actions for n in ns)} - interned.keys())
        return interned[r], {
            i: [interned[n] for n in ns] for i, ns in zip(ids, actions, strict=True)
        }

    def _fetch_interned(self, numbers: set[int]) -> None:
        rows = self.prolog.query_all(
            t(",", t("member", Var("N"), sorted(numbers)), _rel("interned", Var("N"), Var("T")))
        )
        for row in rows:
            value = row["T"]
            self._interned[row["N"]] = to_key(value) if isinstance(value, list) else value

    def applicable(self, kind: str, state: Any) -> dict[int, list[Any]]:
        """Applicable r-action ids of ``kind`` in ``state`` with their instantiations."""
        res = self.prolog.query_once(
            _rel("applicable", self.module, kind, state, Var("A")), timeout=self.feature_timeout
        )
        assert res is not None
        return {p.args[0]: list(p.args[1]) for p in res["A"]}

    def covering(self, kind: str, state: Any, action: Any) -> int | None:
        """The smallest r-action id that has ``action`` among its instantiations in ``state``."""
        res = self.prolog.query_once(
            _rel("covering_r_action", self.module, kind, state, action, Var("Id"))
        )
        return None if res is None else int(res["Id"])

    # -- induction ------------------------------------------------------------------------
    def induce(self, kind: str, state: Any, action: Any, provenance: str = "") -> Induced:
        """Behavioural cloning of one frame: a new r-action unless ``action`` is covered."""
        res = self.prolog.query_once(
            _rel("induce_text", self.module, kind, state, action, Var("R"))
        )
        assert res is not None
        result: Term = res["R"]
        if result.name == "existing":
            return Induced(int(result.args[0]), False)
        rid = int(result.args[0])
        text = str(result.args[1])
        if self.learned is not None:
            self.learned.add(
                f"r-action {rid}, kind {kind}" + (f", from {provenance}" if provenance else ""),
                text,
            )
        return Induced(rid, True, text)

    def batch(self) -> Any:
        """Context manager deferring writes of the learned file (see LearnedFile.batch)."""
        return self.learned.batch() if self.learned is not None else nullcontext()

    def _clause_text(self, clause: Any) -> str:
        res = self.prolog.query_once(_rel("clause_text", self.module, clause, Var("T")))
        assert res is not None
        return str(res["T"])

    def all_r_actions(self, kind: str) -> int:
        """Assert the full cross product of ``kind``'s feature values and actions."""
        res = self.prolog.query_once(_rel("all_r_actions", self.module, kind, Var("C")))
        assert res is not None
        clauses = res["C"]
        if self.learned is not None:
            for clause in clauses:
                rid = clause.args[0].args[0]
                self.learned.entries.append(
                    f"% r-action {rid}, kind {kind}, generated (all r-actions)\n"
                    + self._clause_text(clause)
                )
            self.learned.save()
        return len(clauses)

    def r_action_ids(self, kind: str | None = None) -> list[int]:
        """Ids of the r-actions of ``kind`` (all kinds when None)."""
        res = self.prolog.query_once(
            _rel("r_action_ids", self.module, kind if kind is not None else Var("_"), Var("Ids"))
        )
        assert res is not None
        return [int(i) for i in res["Ids"]]

    def kinds(self) -> list[str]:
        """The kinds (learning problems) the domain declares features for."""
        rows = self.prolog.query_all(t("feature", Var("K"), Var("_")), module=self.module)
        return sorted({r["K"] for r in rows})

    def features(self, kind: str) -> list[str]:
        """Feature names of ``kind`` in declaration order."""
        rows = self.prolog.query_all(t("feature", kind, Var("F")), module=self.module)
        return [r["F"] for r in rows]

    def consistency(self, kind: str, states: Sequence[Any]) -> list[Violation]:
        """The chapter's consistency condition checked on sampled ``states``."""
        res = self.prolog.query_once(
            _rel("consistency", self.module, kind, list(states), Var("V")),
            timeout=self.feature_timeout,
        )
        assert res is not None
        return [
            Violation(to_key(v.args[0]), int(v.args[1]), int(v.args[2]), int(v.args[3]))
            for v in res["V"]
        ]

    def policy_facts_text(self, entries: Iterable[Term]) -> str:
        """Consultable text of ``q/3`` and ``best_r_action/2`` facts for this domain."""
        res = self.prolog.query_once(
            _rel("policy_facts_text", self.module, list(entries), Var("T"))
        )
        assert res is not None
        return str(res["T"])


def _entries_of(path: Path) -> list[str]:
    """Split an existing learned file back into its comment + clause entries."""
    text = path.read_text(encoding="utf-8")
    body = text.split("\n\n", 1)[1] if "\n\n" in text else ""
    entries: list[str] = []
    for chunk in body.split("\n% "):
        chunk = chunk.strip("\n")
        if chunk:
            entries.append(chunk if chunk.startswith("% ") else "% " + chunk)
    return entries
