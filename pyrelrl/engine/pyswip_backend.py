"""The pyswip backend (fallback): terms are built and read through SWI-Prolog's C interface.

pyswip is used only to find and initialise ``libswipl``; its string-query API is not used, so
nothing is parsed from text. Every call runs inside a foreign frame that is discarded
afterwards and strings are copied out of SWI's discardable buffer at once, which is why the
"too many stacked strings" failure and the per-query leaks reported against pyswip cannot
build up here (see the soak test).
"""

from __future__ import annotations

import ctypes
import threading
from ctypes import POINTER, c_char_p, c_double, c_int, c_int64, c_size_t, c_uint, c_void_p
from typing import Any

from pyrelrl.engine.backend import FastPathError
from pyrelrl.engine.terms import PlValue, String, Term, Var

_PL_VARIABLE, _PL_ATOM, _PL_INTEGER, _PL_RATIONAL, _PL_FLOAT = 1, 2, 3, 4, 5
_PL_STRING, _PL_TERM, _PL_NIL, _PL_BLOB, _PL_LIST_PAIR = 6, 7, 8, 9, 10
_CVT_ATOM, _CVT_STRING, _CVT_VARIABLE = 0x1, 0x2, 0x40
_BUF_DISCARDABLE, _REP_UTF8 = 0x0, 0x00100000
_Q_NODEBUG, _Q_CATCH_EXCEPTION = 0x0004, 0x0008

_term_t = c_size_t  # uintptr_t in SWI-Prolog.h


def _bind(lib: ctypes.CDLL, name: str, restype: Any, *argtypes: Any) -> Any:
    fn = getattr(lib, name)
    fn.restype = restype
    fn.argtypes = list(argtypes)
    return fn


class _CApi:
    """The handful of C functions the bridge needs, with exact signatures."""

    def __init__(self, lib: ctypes.CDLL) -> None:
        b = _bind
        self.new_term_ref = b(lib, "PL_new_term_ref", _term_t)
        self.new_term_refs = b(lib, "PL_new_term_refs", _term_t, c_size_t)
        self.open_frame = b(lib, "PL_open_foreign_frame", c_size_t)
        self.discard_frame = b(lib, "PL_discard_foreign_frame", None, c_size_t)
        self.put_variable = b(lib, "PL_put_variable", c_int, _term_t)
        self.put_chars = b(lib, "PL_put_chars", c_int, _term_t, c_int, c_size_t, c_char_p)
        self.put_int64 = b(lib, "PL_put_int64", c_int, _term_t, c_int64)
        self.put_float = b(lib, "PL_put_float", c_int, _term_t, c_double)
        self.put_nil = b(lib, "PL_put_nil", c_int, _term_t)
        self.put_term = b(lib, "PL_put_term", c_int, _term_t, _term_t)
        self.cons_list = b(lib, "PL_cons_list", c_int, _term_t, _term_t, _term_t)
        self.cons_functor_v = b(lib, "PL_cons_functor_v", c_int, _term_t, c_size_t, _term_t)
        self.new_atom = b(lib, "PL_new_atom", c_size_t, c_char_p)
        self.new_functor = b(lib, "PL_new_functor_sz", c_size_t, c_size_t, c_size_t)
        self.term_type = b(lib, "PL_term_type", c_int, _term_t)
        self.get_nchars = b(
            lib, "PL_get_nchars", c_int, _term_t, POINTER(c_size_t), POINTER(c_void_p), c_uint
        )
        self.get_int64 = b(lib, "PL_get_int64", c_int, _term_t, POINTER(c_int64))
        self.get_float = b(lib, "PL_get_float", c_int, _term_t, POINTER(c_double))
        self.get_name_arity = b(
            lib, "PL_get_name_arity_sz", c_int, _term_t, POINTER(c_size_t), POINTER(c_size_t)
        )
        self.put_atom = b(lib, "PL_put_atom", c_int, _term_t, c_size_t)
        self.get_arg = b(lib, "PL_get_arg_sz", c_int, c_size_t, _term_t, _term_t)
        self.get_list = b(lib, "PL_get_list", c_int, _term_t, _term_t, _term_t)
        self.predicate = b(lib, "PL_predicate", c_void_p, c_char_p, c_int, c_char_p)
        self.open_query = b(lib, "PL_open_query", c_size_t, c_void_p, c_int, c_void_p, _term_t)
        self.next_solution = b(lib, "PL_next_solution", c_int, c_size_t)
        self.cut_query = b(lib, "PL_cut_query", c_int, c_size_t)
        self.exception = b(lib, "PL_exception", _term_t, c_size_t)


class PyswipBackend:
    """Reach SWI-Prolog through pyswip's copy of ``libswipl`` (about 30 us per query)."""

    name = "pyswip"

    def __init__(self) -> None:
        import pyswip.core
        import pyswip.prolog

        self._c = _CApi(pyswip.core._lib)
        self._run = self._c.predicate(b"run", 5, b"pyrelrl_bridge")
        self._views = self._c.predicate(b"views", 4, b"relrl")
        self._functors: dict[tuple[str, int], int] = {}
        self._owner = threading.get_ident()

    # -- building terms -------------------------------------------------------------------
    def _functor(self, name: str, arity: int) -> int:
        key = (name, arity)
        f = self._functors.get(key)
        if f is None:
            f = self._c.new_functor(self._c.new_atom(name.encode("utf-8")), arity)
            self._functors[key] = f
        return f

    def _put(self, ref: int, value: PlValue, variables: dict[str, int]) -> None:
        c = self._c
        ok = 1
        if isinstance(value, bool):
            s = b"true" if value else b"false"
            ok = c.put_chars(ref, _PL_ATOM | _REP_UTF8, len(s), s)
        elif isinstance(value, int):
            ok = c.put_int64(ref, value)
        elif isinstance(value, float):
            ok = c.put_float(ref, value)
        elif isinstance(value, String):
            s = str(value).encode("utf-8")
            ok = c.put_chars(ref, _PL_STRING | _REP_UTF8, len(s), s)
        elif isinstance(value, str):
            s = value.encode("utf-8")
            ok = c.put_chars(ref, _PL_ATOM | _REP_UTF8, len(s), s)
        elif isinstance(value, Var):
            if value.name == "_":
                ok = c.put_variable(ref)
            else:
                v = variables.get(value.name)
                if v is None:
                    # a ref of its own: ``ref`` may be reused (list cells) after this call
                    v = c.new_term_ref()
                    variables[value.name] = v
                ok = c.put_term(ref, v)
        elif isinstance(value, Term):
            n = len(value.args)
            if n == 0:
                s = value.name.encode("utf-8")
                ok = c.put_chars(ref, _PL_ATOM | _REP_UTF8, len(s), s)
            else:
                args = c.new_term_refs(n)
                for i, a in enumerate(value.args):
                    self._put(args + i, a, variables)
                ok = c.cons_functor_v(ref, self._functor(value.name, n), args)
        elif isinstance(value, list | tuple):
            c.put_nil(ref)
            head = c.new_term_ref()
            for item in reversed(value):
                self._put(head, item, variables)
                ok = c.cons_list(ref, head, ref)
                if not ok:
                    break
        else:
            raise TypeError(f"cannot pass {type(value).__name__} {value!r} to Prolog")
        if not ok:
            raise MemoryError("SWI-Prolog could not build a term (stack overflow?)")

    # -- reading terms --------------------------------------------------------------------
    def _text(self, ref: int, flags: int) -> str:
        length = c_size_t()
        ptr = c_void_p()
        if not self._c.get_nchars(
            ref, ctypes.byref(length), ctypes.byref(ptr), flags | _BUF_DISCARDABLE | _REP_UTF8
        ):
            raise TypeError("cannot read text from a Prolog term")
        return ctypes.string_at(ptr, length.value).decode("utf-8")

    def _get(self, ref: int) -> PlValue:
        c = self._c
        kind = c.term_type(ref)
        if kind == _PL_ATOM:
            return self._text(ref, _CVT_ATOM)
        if kind == _PL_INTEGER:
            i = c_int64()
            if not c.get_int64(ref, ctypes.byref(i)):
                raise OverflowError("a Prolog integer does not fit in 64 bits")
            return i.value
        if kind == _PL_FLOAT:
            d = c_double()
            c.get_float(ref, ctypes.byref(d))
            return d.value
        if kind == _PL_STRING:
            return String(self._text(ref, _CVT_STRING))
        if kind == _PL_NIL:
            return []
        if kind == _PL_LIST_PAIR:
            items = []
            head, tail = c.new_term_ref(), c.new_term_ref()
            c.put_term(tail, ref)
            while c.term_type(tail) == _PL_LIST_PAIR:
                c.get_list(tail, head, tail)
                items.append(self._get(head))
            if c.term_type(tail) != _PL_NIL:
                raise TypeError("partial list in a Prolog result")
            return items
        if kind == _PL_TERM:
            name, arity = c_size_t(), c_size_t()
            c.get_name_arity(ref, ctypes.byref(name), ctypes.byref(arity))
            arg = c.new_term_ref()
            c.put_atom(arg, name.value)
            fname = self._text(arg, _CVT_ATOM)
            args = []
            for k in range(1, arity.value + 1):
                c.get_arg(k, ref, arg)
                args.append(self._get(arg))
            return Term(fname, *args)
        if kind == _PL_VARIABLE:
            # SWI's name for an unbound variable (_123) identifies it within this result.
            return Var(self._text(ref, _CVT_VARIABLE))
        raise TypeError(f"unsupported Prolog term type {kind} in a result")

    # -- running --------------------------------------------------------------------------
    def views(self, domain: str, kinds: list[str], state: PlValue) -> list[Any]:
        """``relrl:views/4`` called directly (the learner's hot path); see the janus backend."""
        c = self._c
        fid = c.open_frame()
        try:
            args = c.new_term_refs(4)
            variables: dict[str, int] = {}
            self._put(args, domain, variables)
            self._put(args + 1, kinds, variables)
            self._put(args + 2, state, variables)
            qid = c.open_query(None, _Q_NODEBUG | _Q_CATCH_EXCEPTION, self._views, args)
            try:
                if not c.next_solution(qid):
                    raise FastPathError("relrl:views/4 failed or raised")
                return list(self._get(args + 3))
            finally:
                c.cut_query(qid)
        finally:
            c.discard_frame(fid)

    def run(self, goal: PlValue, mode: str, time_limit: float) -> PlValue:
        if threading.get_ident() != self._owner:
            raise RuntimeError(
                "pyrelrl's pyswip backend must be used from the thread that "
                "created it; use processes for parallel work"
            )
        c = self._c
        fid = c.open_frame()
        try:
            args = c.new_term_refs(5)
            variables: dict[str, int] = {}
            self._put(args, goal, variables)
            bindings = [Term("=", name, Var(name)) for name in variables]
            self._put(args + 1, bindings, variables)
            self._put(args + 2, mode, variables)
            self._put(args + 3, float(time_limit), variables)
            c.put_variable(args + 4)
            qid = c.open_query(None, _Q_NODEBUG | _Q_CATCH_EXCEPTION, self._run, args)
            try:
                if not c.next_solution(qid):
                    exc = c.exception(qid)
                    if exc:
                        raise RuntimeError(f"pyrelrl bridge raised: {self._get(exc)!r}")
                    raise RuntimeError("pyrelrl_bridge:run/5 failed")
                return self._get(args + 4)
            finally:
                c.cut_query(qid)
        finally:
            c.discard_frame(fid)
