"""One Prolog API over two backends (janus-swi by default, pyswip as fallback).

>>> pl = get_prolog()
>>> pl.query_once(t("succ_or_zero", Var("X")))            # doctest: +SKIP

Goals are terms (:mod:`pyrelrl.engine.terms`), never text built from data. Every Prolog
exception comes back as a Python exception from :mod:`pyrelrl.engine.errors`.
"""

from __future__ import annotations

import os
import re
import shutil
import threading
from pathlib import Path
from typing import Any

from pyrelrl.engine.backend import Backend, FastPathError
from pyrelrl.engine.errors import (
    FeatureError,
    MissingPredicateError,
    PrologError,
    PrologLoadError,
    PrologSyntaxError,
    PrologTimeout,
)
from pyrelrl.engine.terms import PlValue, Term, Var, qualified, show, t
from pyrelrl.paths import prolog_dir

BACKENDS = ("janus", "pyswip")
_instances: dict[str, Prolog] = {}


def default_backend() -> str:
    """The backend named by ``PYRELRL_PROLOG`` (``janus`` or ``pyswip``), janus otherwise."""
    name = os.environ.get("PYRELRL_PROLOG", "janus").strip().lower() or "janus"
    if name not in BACKENDS:
        raise ValueError(f"PYRELRL_PROLOG={name!r}: expected one of {', '.join(BACKENDS)}")
    return name


def get_prolog(backend: str | None = None) -> Prolog:
    """The process-wide :class:`Prolog` for ``backend`` (both share one SWI-Prolog engine)."""
    name = backend or default_backend()
    if name not in _instances:
        _instances[name] = Prolog(name)
    return _instances[name]


def _ensure_swipl_on_path() -> None:
    """Make the SWI-Prolog that ``make setup`` built findable when it is not on PATH: pyswip
    locates ``libswipl`` by running ``swipl``."""
    if shutil.which("swipl"):
        return
    cache = Path(os.environ.get("PYRELRL_CACHE", Path.home() / ".cache" / "pyrelrl"))
    candidate = cache / "swipl" / "bin"
    if (candidate / "swipl").exists():
        os.environ["PATH"] = f"{candidate}{os.pathsep}{os.environ.get('PATH', '')}"


def _make_backend(name: str) -> Backend:
    _ensure_swipl_on_path()
    if name == "janus":
        from pyrelrl.engine.janus_backend import JanusBackend

        return JanusBackend()
    if name == "pyswip":
        from pyrelrl.engine.pyswip_backend import PyswipBackend

        return PyswipBackend()
    raise ValueError(f"unknown Prolog backend {name!r}; expected one of {', '.join(BACKENDS)}")


def _load_bridge_with_janus() -> None:
    """Both backends need the bridge module; janus can consult it from a fixed query."""
    import janus_swi

    janus_swi.query_once("ensure_loaded(F)", {"F": str(prolog_dir() / "pyrelrl_bridge.pl")})


class Prolog:
    """Consult files, run queries and change clauses, all with terms."""

    def __init__(self, backend: str) -> None:
        self.backend_name = backend
        self._owner = threading.get_ident()
        if backend == "janus":
            _load_bridge_with_janus()
            self._backend = _make_backend(backend)
        else:
            self._backend = _make_backend(backend)
            self._ensure_bridge_pyswip()
        self._module_files: dict[str, str] = {}
        self.consult(prolog_dir() / "relrl.pl")

    def _ensure_bridge_pyswip(self) -> None:
        # Loading the bridge needs a call before the bridge exists: use pyswip's own API once,
        # with a constant goal and the path passed as data.
        from pyswip import Functor, Query

        ensure_loaded = Functor("ensure_loaded", 1)
        Query(ensure_loaded(str(prolog_dir() / "pyrelrl_bridge.pl")))
        # pyswip's Query methods are static: they act on the innermost open query.
        try:
            if not Query.nextSolution():
                raise PrologError("could not load the pyrelrl bridge")
        finally:
            Query.closeQuery()

    # -- files ----------------------------------------------------------------------------
    def consult(self, path: str | Path) -> str | None:
        """Load a ``.pl`` file (again, if loaded before). Returns its module name, if any.

        Raises :class:`PrologSyntaxError` / :class:`PrologLoadError` naming file and line.
        """
        path = Path(path).resolve()
        if not path.is_file():
            raise PrologLoadError("no such Prolog file", str(path), None)
        res = self._call_once(
            qualified("pyrelrl_bridge", t("load_checked", str(path), Var("R"))), 0
        )
        outcome = res["R"] if res else None
        if isinstance(outcome, Term) and outcome.name == "errors":
            raise _load_error(outcome.args[0], str(path))
        mod = self.query_once(t("module_property", Var("M"), t("file", str(path))))
        module = mod["M"] if mod else None
        if module is not None:
            self._module_files[module] = str(path)
        return module

    # -- queries --------------------------------------------------------------------------
    def query_once(
        self, goal: PlValue, *, module: str | None = None, timeout: float | None = None
    ) -> dict[str, Any] | None:
        """First solution of ``goal`` as ``{var: value}``, or ``None`` when it fails."""
        return self._call_once(self._goal(goal, module), timeout or 0)

    def query_all(
        self, goal: PlValue, *, module: str | None = None, timeout: float | None = None
    ) -> list[dict[str, Any]]:
        """Every solution of ``goal``, in order."""
        return self._call_all(self._goal(goal, module), timeout or 0)

    def holds(self, goal: PlValue, *, module: str | None = None) -> bool:
        """Whether ``goal`` has a solution."""
        return self.query_once(goal, module=module) is not None

    def assertz(self, clause: PlValue, *, module: str | None = None) -> None:
        """Add ``clause`` (a fact or ``Term(":-", Head, Body)``) at the end of its predicate."""
        self.query_once(t("assertz", self._goal(clause, module)))

    def asserta(self, clause: PlValue, *, module: str | None = None) -> None:
        """Add ``clause`` at the start of its predicate."""
        self.query_once(t("asserta", self._goal(clause, module)))

    def retract(self, clause: PlValue, *, module: str | None = None) -> bool:
        """Remove the first clause that unifies with ``clause``; False when there is none."""
        return self.query_once(t("retract", self._goal(clause, module))) is not None

    def views(
        self, domain: str, kinds: list[str], state: PlValue, *, timeout: float | None = None
    ) -> list[Any]:
        """``relrl:views(Domain, Kinds, State, Views)``: the per-step call of a learner, one
        round trip for every kind, through each backend's fast path (errors are re-raised
        as usual). Each element is ``[RStateNo, Ids, ActionNos]`` or the number of an
        answer (``relrl:view_answer/4``)."""
        self._check_thread()
        if not timeout:
            try:
                return self._backend.views(domain, kinds, state)
            except FastPathError:
                pass  # run it again through the generic path, which translates the error
        goal = qualified("relrl", t("views", domain, list(kinds), state, Var("V")))
        res = self._call_once(goal, timeout or 0)
        if res is None:
            raise PrologError(f"relrl:views/4 failed for {show(state)}")
        return list(res["V"])

    @staticmethod
    def _goal(goal: PlValue, module: str | None) -> PlValue:
        return qualified(module, goal) if module else goal

    def _check_thread(self) -> None:
        if threading.get_ident() != self._owner:
            raise RuntimeError(
                "pyrelrl's Prolog engine is used only from the thread that "
                "created it; use processes (pyrelrl.experiments.sweep) for "
                "parallel work"
            )

    def use_library(self, name: str) -> None:
        """Load ``library(Name)`` (e.g. ``"clpfd"``) into ``user``."""
        self.query_once(t("use_module", t("library", name)))

    def _call_once(self, goal: PlValue, time_limit: float) -> dict[str, Any] | None:
        payload = self._call(goal, "once", time_limit)
        return None if payload is None else _bindings(payload)

    def _call_all(self, goal: PlValue, time_limit: float) -> list[dict[str, Any]]:
        payload = self._call(goal, "all", time_limit)
        return [] if payload is None else [_bindings(b) for b in payload]

    def _call(self, goal: PlValue, mode: str, time_limit: float) -> Any:
        """The payload of ``ok(Payload)`` (``mode`` decides its shape), None on failure."""
        self._check_thread()
        result = self._backend.run(goal, mode, float(time_limit))
        if result == "fail":
            return None
        if isinstance(result, Term) and result.name == "ok":
            return result.args[0]
        if isinstance(result, Term) and result.name == "exception":
            raise self._translate(result.args[0], str(result.args[1]))
        raise PrologError(f"unexpected bridge result {result!r}")

    # -- errors ---------------------------------------------------------------------------
    def _translate(self, exc: Any, text: str) -> PrologError:
        text = text.strip()
        if exc == "time_limit_exceeded":
            return PrologTimeout("Prolog goal exceeded its time limit", exc)
        if isinstance(exc, Term) and exc.name == "error" and exc.arity == 2:
            formal, context = exc.args
            if isinstance(formal, Term) and formal.name == "existence_error" and formal.arity == 2:
                if formal.args[0] == "procedure":
                    pred = show(formal.args[1])
                    return MissingPredicateError(
                        text, pred, self._defining_file(formal.args[1]), exc
                    )
            if isinstance(formal, Term) and formal.name == "relrl_feature":
                why, feature = formal.args
                why_text = why.name if isinstance(why, Term) else str(why)
                msg = {
                    "no_value": "has no value for this state (it failed)",
                    "several_values": "gives several values for one state",
                    "non_ground": "gives a non-ground value",
                }.get(why_text, why_text)
                return FeatureError(
                    f"feature {show(feature)} {msg}: {show(context)}", show(feature), why_text, exc
                )
            if isinstance(formal, Term) and formal.name == "syntax_error":
                path, line = _location(context, text)
                return PrologSyntaxError(text, path, line, exc)
        return PrologError(text or show(exc), exc)

    def _defining_file(self, indicator: Any) -> str | None:
        if isinstance(indicator, Term) and indicator.name == ":":
            return self._module_files.get(indicator.args[0])
        return None


def _bindings(payload: list[Any]) -> dict[str, Any]:
    return {b.args[0]: b.args[1] for b in payload}


_LOCATION = re.compile(r"^(?:(?:ERROR|Warning):\s*)?(/[^:\n]+):(\d+):(?:\d+:)?", re.MULTILINE)


def _location(context: Any, text: str) -> tuple[str | None, int | None]:
    if isinstance(context, Term) and context.name in ("file", "stream") and context.arity >= 2:
        path, line = context.args[0], context.args[1]
        if isinstance(line, int):
            return (str(path) if context.name == "file" else None), line
    m = _LOCATION.search(text)
    if m:
        return m.group(1), int(m.group(2))
    return None, None


def _load_error(errors: list[Any], path: str) -> PrologLoadError:
    texts = [str(e.args[1]).strip() for e in errors]
    first, loc = errors[0].args[0], errors[0].args[2]
    loc_path, line = None, None
    if isinstance(first, Term) and first.name == "error" and first.arity == 2:
        loc_path, line = _location(first.args[1], texts[0])
    if line is None and isinstance(loc, Term) and loc.name == ":":
        loc_path, line = str(loc.args[0]), int(loc.args[1])
    if line is None:
        loc_path, line = _location(None, texts[0])
    cls = PrologLoadError
    if (
        isinstance(first, Term)
        and first.name == "error"
        and isinstance(first.args[0], Term)
        and first.args[0].name == "syntax_error"
    ):
        cls = PrologSyntaxError
    summary = " ".join(_LOCATION.sub("", ln).strip() for ln in texts[0].splitlines()).strip()
    return cls(summary or show(first), loc_path or path, line, first, texts)
