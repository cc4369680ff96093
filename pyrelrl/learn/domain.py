"""A domain's Prolog knowledge seen from Python: r-states, applicable r-actions, induction.

A domain is a ``rules.pl`` module (see ``prolog/relrl.pl`` for what it declares). Learned
r-actions are asserted into that module and saved, clause by clause, to a consultable file.
The Prolog engine is shared by the whole process, so one module has at most one live
:class:`Domain` at a time.
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from contextlib import nullcontext
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from pyrelrl.engine import (
    Prolog,
    PrologError,
    PrologLoadError,
    Term,
    Var,
    get_prolog,
    qualified,
    show,
    t,
    to_key,
)
from pyrelrl.errors import DomainInUseError
from pyrelrl.learn import open_domains
from pyrelrl.learn.learned import LearnedFile, entries_of
from pyrelrl.learn.rstates import RState, canonical_rstate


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


def _rel(name: str, *args: Any) -> Term:
    """A goal of the ``relrl`` library module."""
    return qualified("relrl", t(name, *args))


# What reset_learned erases unless the rules file itself defines it: an extra file's
# declarations must not outlive its r-actions into the next Domain on the module.
_RESET = ("r_action/4", "r_action/5", "last_resort/1", "fallback/1", "signature_test/3")


class Domain:
    """One domain module loaded into the (per-process) SWI-Prolog engine.

    Only one Domain per module may be open at a time: :meth:`close` it (or use it as a
    context manager) before creating another on the same module. With ``cache_size`` > 0,
    :meth:`rstate_and_actions` keeps that many answers (relations are pure functions of the
    state) until the r-action set changes through this Domain.
    """

    def __init__(
        self,
        rules: str | Path,
        *,
        prolog: Prolog | None = None,
        learned: str | Path | None = None,
        feature_timeout: float = 0.0,
        cache_size: int = 0,
    ) -> None:
        self._closed = True
        self.prolog = prolog or get_prolog()
        self.rules = Path(rules).resolve()
        self.module: str = ""
        open_domains.refuse_second(rules=self.rules)
        module = self.prolog.consult(self.rules)
        if module is None:
            raise PrologLoadError(
                "a domain's rules file must be a module (:- module(...))", str(self.rules), 1
            )
        open_domains.refuse_second(rules=self.rules, module=module)
        self.module = module
        self.feature_timeout = feature_timeout
        self.cache_size = cache_size
        self.calls = 0  # r-state + applicable evaluations in Prolog (cache misses)
        self._cache: dict[Any, tuple[RState, dict[int, list[Any]]]] = {}
        self._interned: dict[int, Any] = {}  # relrl's per-process numbering of ground terms
        self._answers: dict[int, tuple[RState, dict[int, list[Any]]]] = {}  # view_answer/4
        problems = self.prolog.query_once(_rel("check_domain", module, Var("P")))
        if problems and problems["P"]:
            raise PrologLoadError(
                "domain declarations are incomplete: " + ", ".join(show(p) for p in problems["P"]),
                str(self.rules),
                None,
            )
        self.learned: LearnedFile | None = None
        self.extras: list[Path] = []  # files consulted by consult_extra, in order
        self._last_resorts: frozenset[int] | None = None
        self._fallbacks: frozenset[int] | None = None
        open_domains.claim(self)
        self._closed = False
        try:
            # The engine is per process: start from the rules file's own r-actions only.
            self.reset_learned()
            if learned is not None:
                self.attach_learned(learned)
        except BaseException:
            self.close()
            raise

    # -- lifetime -------------------------------------------------------------------------
    def close(self) -> None:
        """Release the module, so that another Domain may be created on it. The clauses stay
        in the engine (the next Domain starts by retracting the learned ones); this one must
        not change them any more."""
        if self._closed:
            return
        self._closed = True
        self._cache.clear()
        open_domains.release(self)

    @property
    def closed(self) -> bool:
        """Whether :meth:`close` was called (or construction failed)."""
        return self._closed

    def __enter__(self) -> Domain:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    def _check_open(self) -> None:
        if self._closed:
            raise DomainInUseError(
                f"this Domain on module {self.module!r} was closed: create a new one"
            )

    def clear_cache(self) -> None:
        """Forget cached answers of :meth:`rstate_and_actions`."""
        self._cache.clear()

    # -- learned clauses ------------------------------------------------------------------
    def attach_learned(self, path: str | Path, *, load: bool = True) -> None:
        """Collect induced r-actions in ``path``; consult it first when it already exists."""
        self._check_open()
        path = Path(path)
        self.learned = LearnedFile(path, self.module)
        if path.exists() and load:
            self._changed()
            self.prolog.consult(path)
            self.learned.entries = entries_of(path)

    def _changed(self) -> None:
        """The r-action set (or its declarations) changes: cached answers are stale."""
        self._cache.clear()
        self._last_resorts = None
        self._fallbacks = None

    def reset_learned(self) -> None:
        """Retract every r-action, and every last_resort/1, fallback/1 and signature_test/3
        declaration, that did not come from the rules file itself."""
        self._check_open()
        self._changed()
        self.extras = []  # their r-actions and declarations go too
        for indicator in _RESET:
            name, _, arity = indicator.partition("/")
            head = t(name, *[Var(f"A{i}") for i in range(int(arity))])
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

    def restore_learned(self, entries: Sequence[str]) -> None:
        """Make the learned r-actions exactly ``entries`` (a checkpoint's): retract the others,
        rewrite the learned file, consult it, then consult the extra files again in order."""
        self._check_open()
        if self.learned is None:
            raise ValueError("restore_learned needs a learned file (attach_learned)")
        extras = list(self.extras)
        self.reset_learned()
        self.learned.entries = list(entries)
        self.learned.save()
        self.prolog.consult(self.learned.path)
        for path in extras:
            self.consult_extra(path)

    def consult_extra(self, path: str | Path) -> None:
        """Consult another file of r-actions for this module (e.g. hand-written fallbacks)."""
        self._check_open()
        self._changed()
        self.prolog.consult(path)
        self.extras.append(Path(path).resolve())

    def last_resorts(self) -> frozenset[int]:
        """Ids of the r-actions declared ``last_resort(Id)`` in the domain module: offered
        only when no other r-action is (see :func:`pyrelrl.learn.loop.offered`)."""
        if self._last_resorts is None:
            res = self.prolog.query_once(_rel("last_resorts", self.module, Var("Ids")))
            self._last_resorts = frozenset(int(i) for i in res["Ids"]) if res else frozenset()
        return self._last_resorts

    def fallbacks(self) -> frozenset[int]:
        """Ids of the r-actions declared ``fallback(Id)`` in the domain module: offered like
        any other, but never covering an expert's action (cloning still induces there)."""
        if self._fallbacks is None:
            res = self.prolog.query_once(_rel("fallbacks", self.module, Var("Ids")))
            self._fallbacks = frozenset(int(i) for i in res["Ids"]) if res else frozenset()
        return self._fallbacks

    # -- the hot path ---------------------------------------------------------------------
    def rstate(self, kind: str, state: Any) -> RState:
        """The r-state of a ground ``state`` term for ``kind``."""
        res = self.prolog.query_once(
            _rel("rstate", self.module, kind, state, Var("R")), timeout=self.feature_timeout
        )
        assert res is not None  # rstate/4 is det or raises
        rstate: RState = to_key(res["R"])
        return rstate

    def rstate_and_actions(self, kind: str, state: Any) -> tuple[RState, dict[int, list[Any]]]:
        """The r-state and every applicable r-action id with its ground instantiations (a
        cached answer is shared: do not change it)."""
        key: Any = None
        if self.cache_size:
            key = (kind, state)
            try:
                hit = self._cache.get(key)
            except TypeError:  # a state with a list inside: not hashable, never cached
                hit, key = None, None
            if hit is not None:
                return hit
        self.calls += 1
        [row] = self.prolog.views(self.module, [kind], state, timeout=self.feature_timeout)
        answer = self._decoded(row)
        if key is not None:
            self._remember(key, answer)
        return answer

    def _remember(self, key: Any, answer: tuple[RState, dict[int, list[Any]]]) -> None:
        """Keep ``answer`` in the answer cache (the oldest one goes when it is full)."""
        cache = self._cache
        if len(cache) >= self.cache_size:
            del cache[next(iter(cache))]
        cache[key] = answer

    def rstates_and_actions(
        self, kinds: Sequence[str], state: Any
    ) -> dict[str, tuple[RState, dict[int, list[Any]]]]:
        """:meth:`rstate_and_actions` of every kind in ``kinds`` on one state, in one Prolog
        call (the episode loop's per-step call when a domain has several controllers)."""
        if self.cache_size or len(kinds) == 1:
            return {k: self.rstate_and_actions(k, state) for k in kinds}
        self.calls += len(kinds)
        rows = self.prolog.views(self.module, list(kinds), state, timeout=self.feature_timeout)
        return {k: self._decoded(row) for k, row in zip(kinds, rows, strict=True)}

    def _decoded(self, row: Any) -> tuple[RState, dict[int, list[Any]]]:
        """An element of ``relrl:views/4``'s answer with its numbers replaced by terms."""
        if type(row) is int:  # a numbered answer: decoded once, then shared
            hit = self._answers.get(row)
            if hit is None:
                res = self.prolog.query_once(_rel("view_answer", row, Var("R"), Var("I"), Var("A")))
                if res is None:
                    raise PrologError(f"relrl:view_answer/4 has no answer {row}")
                hit = self._answers[row] = self._decoded([res["R"], res["I"], res["A"]])
            return hit
        r, ids, actions = row
        interned = self._interned
        if r not in interned or any(n not in interned for ns in actions for n in ns):
            self._fetch_interned({r, *(n for ns in actions for n in ns)} - interned.keys())
        return (
            interned[r],
            {i: [interned[n] for n in ns] for i, ns in zip(ids, actions, strict=True)},
        )

    def _fetch_interned(self, numbers: set[int]) -> None:
        rows = self.prolog.query_all(
            t(",", t("member", Var("N"), sorted(numbers)), _rel("interned", Var("N"), Var("T")))
        )
        for row in rows:
            value = row["T"]
            # Numbered lists are r-states (sorted relations); anything else is an action.
            self._interned[row["N"]] = (
                canonical_rstate(to_key(value)) if isinstance(value, list | tuple) else value
            )

    def applicable(self, kind: str, state: Any) -> dict[int, list[Any]]:
        """Applicable r-action ids of ``kind`` in ``state`` with their instantiations."""
        res = self.prolog.query_once(
            _rel("applicable", self.module, kind, state, Var("A")), timeout=self.feature_timeout
        )
        assert res is not None
        return {p.args[0]: list(p.args[1]) for p in res["A"]}

    def covering(self, kind: str, state: Any, action: Any) -> int | None:
        """The smallest r-action id, fallbacks left out, that has ``action`` among its
        instantiations in ``state``."""
        res = self.prolog.query_once(
            _rel("covering_r_action", self.module, kind, state, action, Var("Id"))
        )
        return None if res is None else int(res["Id"])

    # -- induction ------------------------------------------------------------------------
    def induce(self, kind: str, state: Any, action: Any, provenance: str = "") -> Induced:
        """Behavioural cloning of one frame: a new r-action unless ``action`` is covered (by
        an r-action other than a fallback)."""
        self._check_open()
        res = self.prolog.query_once(
            _rel("induce_text", self.module, kind, state, action, Var("R"))
        )
        assert res is not None
        result: Term = res["R"]
        if result.name == "existing":
            return Induced(int(result.args[0]), False)
        self._cache.clear()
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
        self._check_open()
        self._cache.clear()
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

    def r_actions_with_post(self, kind: str, feature: str, value: Any) -> frozenset[int]:
        """Ids of the indexed postcondition r-actions of ``kind`` whose postcondition requires
        post feature ``feature`` to have ``value`` (see ``relrl:r_action_post/5``)."""
        res = self.prolog.query_once(
            t(
                "findall",
                Var("Id"),
                _rel("r_action_post", self.module, kind, Var("Id"), feature, value),
                Var("Ids"),
            )
        )
        assert res is not None
        return frozenset(int(i) for i in res["Ids"])

    def r_action_posts(
        self, kind: str, ids: Iterable[int]
    ) -> dict[int, tuple[Any, dict[str, Any]]]:
        """Per indexed postcondition r-action of ``ids``: its generalized action and its
        postcondition (post feature -> required value); r-actions of other shapes
        (hand-written, fallbacks) are left out."""
        row = t("r", Var("Id"), Var("G"), Var("Post"))
        member = t("member", Var("Id"), sorted(set(ids)))
        post = _rel("r_action_postcondition", self.module, kind, Var("Id"), Var("G"), Var("Post"))
        res = self.prolog.query_once(t("findall", row, t(",", member, post), Var("Rows")))
        assert res is not None
        out: dict[int, tuple[Any, dict[str, Any]]] = {}
        for r in res["Rows"]:
            rid, general, post = r.args
            out.setdefault(int(rid), (general, {str(p.args[0]): p.args[1] for p in post}))
        return out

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
