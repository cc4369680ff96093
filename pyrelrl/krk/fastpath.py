"""KRK's fast path for the per-step call: ``domains/krk/fast.pl`` through integer codes.

:class:`KRKDomain` is a :class:`~pyrelrl.learn.Domain` whose :meth:`rstate_and_actions`
asks ``krk_fast:view/8`` (same answers as relrl's generic index, with less work for KRK's
induced r-actions and fallbacks) and decodes the integer move codes it returns. With
``fast=False`` it is the plain generic path (the benchmarks' baseline).
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

from pyrelrl.engine import Prolog, Term, Var, qualified, t, to_key
from pyrelrl.learn import Domain
from pyrelrl.learn.rstates import RState, canonical_rstate
from pyrelrl.paths import domain_dir

Answer = tuple[RState, dict[int, list[Any]]]
#: The largest board whose squares fit ``krk_fast``'s move codes.
CODE_MAX_SIZE = 16


def fast_rules_path() -> Path:
    """The shipped ``domains/krk/fast.pl``."""
    return domain_dir("krk") / "fast.pl"


def decode_move(code: int) -> Term:
    """The ``move(Piece, sq(F, R), sq(F, R))`` term of a ``krk_fast`` move code."""
    piece = "rook" if code >> 16 else "king"
    frm, to = (code >> 8) & 255, code & 255
    return Term("move", piece, Term("sq", frm >> 4, frm & 15), Term("sq", to >> 4, to & 15))


def state_ints(state: Any) -> tuple[int, ...] | None:
    """(N, WKf, WKr, WRf, WRr, BKf, BKr) of a well-formed state term, else None."""
    if type(state) is not Term or state.name != "krk" or len(state.args) != 4:
        return None
    n, wk, wr, bk = state.args
    for sq in (wk, wr, bk):
        if type(sq) is not Term or sq.name != "sq" or len(sq.args) != 2:
            return None
    out = (n, *wk.args, *wr.args, *bk.args)
    for v in out:
        if type(v) is not int:
            return None
    # Move codes keep 4 bits per coordinate: larger boards take the generic path.
    return out if 0 < n <= CODE_MAX_SIZE else None


class KRKDomain(Domain):
    """The krk module as a :class:`Domain` answering :meth:`rstate_and_actions` by
    ``krk_fast:view/8`` (``fast``, the default) or by relrl's generic ``view/6``."""

    def __init__(self, rules: str | Path, *, fast: bool = True, **kw: Any) -> None:
        super().__init__(rules, **kw)
        self.fast = fast
        self.prolog.consult(fast_rules_path())
        self._moves: dict[int, Term] = {}
        self._rstates: dict[int, RState] = {}
        self._apply = _janus_apply(self.prolog)

    def rstate_and_actions(self, kind: str, state: Any) -> Answer:
        """As :meth:`Domain.rstate_and_actions`; the same answers, through ``krk_fast``."""
        ints = state_ints(state) if self.fast and kind == "krk" else None
        if ints is None or self.feature_timeout or self.module != "krk":
            return super().rstate_and_actions(kind, state)
        key: Any = None
        if self.cache_size:
            key = ints
            hit = self._cache.get(key)
            if hit is not None:
                return hit
        self.calls += 1
        flat = self._view(ints, state)
        if flat is None:
            return super().rstate_and_actions(kind, state)  # raises relrl's own error
        answer = self._decode(flat)
        if key is not None:
            self._remember(key, answer)
        return answer

    def _view(self, ints: tuple[int, ...], state: Any) -> list[int] | None:
        """``krk_fast:view/8``'s flat answer, or None when it raised (or failed)."""
        if self._apply is not None:
            try:
                flat: list[int] = self._apply("krk_fast", "view", *ints)
            except Exception:  # janus.PrologError and friends: let the generic path report
                return None
            return flat
        res = self.prolog.query_once(qualified("krk_fast", t("view", *ints, Var("A"))))
        return None if res is None else list(res["A"])

    def _decode(self, flat: list[int]) -> Answer:
        """The answer of a flat ``[RStateNo, Id, Count, Code..., Id, Count, ...]`` list."""
        r = flat[0]
        rstate = self._rstates.get(r)
        if rstate is None:
            row = self.prolog.query_once(qualified("relrl", t("interned", r, Var("T"))))
            assert row is not None
            rstate = self._rstates[r] = canonical_rstate(to_key(row["T"]))
        moves = self._moves
        app: dict[int, list[Any]] = {}
        i, end = 1, len(flat)
        while i < end:
            rid, count = flat[i], flat[i + 1]
            out = []
            for c in flat[i + 2 : i + 2 + count]:
                m = moves.get(c)
                if m is None:
                    m = moves[c] = decode_move(c)
                out.append(m)
            app[rid] = out
            i += 2 + count
        return rstate, app


def _janus_apply(prolog: Prolog) -> Any | None:
    """janus's ``apply_once`` when ``prolog`` runs on janus (integers in, one term out)."""
    if prolog.backend_name != "janus":
        return None
    import janus_swi

    return janus_swi.apply_once
