"""The Prolog bridge: values, errors with file and line, clauses, injection safety."""

from __future__ import annotations

import math
from pathlib import Path

import pytest

from pyrelrl.engine import (
    MissingPredicateError,
    PrologError,
    PrologLoadError,
    PrologSyntaxError,
    PrologTimeout,
    String,
    Term,
    Var,
    t,
)

X, Y = Var("X"), Var("Y")


def test_values_round_trip(prolog):
    value = Term(
        "f",
        "atom",
        String("a string"),
        [1, -2, 2.5, []],
        Term("g", "x y", 3),
        "héllo wörld",
        2**62,
        -0.0,
        [Term("h", [1, [2, [3]]])],
    )
    res = prolog.query_once(t("=", X, value))
    assert res == {"X": value}
    assert isinstance(res["X"].args[1], String)
    assert not isinstance(res["X"].args[0], String)


def test_bool_and_nan(prolog):
    assert prolog.query_once(t("=", X, True)) == {"X": "true"}
    res = prolog.query_once(t("is", X, t("nan")))
    assert math.isnan(res["X"])


def test_shared_variables_and_all_solutions(prolog):
    res = prolog.query_once(t(",", t("=", X, Y), t("=", Y, 7)))
    assert res == {"X": 7, "Y": 7}
    rows = prolog.query_all(t("member", t("-", X, Y), [t("-", 1, "a"), t("-", 2, "b")]))
    assert rows == [{"X": 1, "Y": "a"}, {"X": 2, "Y": "b"}]
    assert prolog.query_once(t("member", X, [])) is None
    assert prolog.query_all(t("member", X, [])) == []


def test_assert_and_retract_clauses(prolog):
    prolog.query_once(t("dynamic", t("/", "pyrelrl_test_fact", 1)))
    prolog.assertz(t("pyrelrl_test_fact", 1))
    prolog.assertz(t(":-", t("pyrelrl_test_fact", X), t(",", t("=", X, 2), "true")))
    assert [r["X"] for r in prolog.query_all(t("pyrelrl_test_fact", X))] == [1, 2]
    assert prolog.retract(t("pyrelrl_test_fact", 1))
    assert not prolog.retract(t("pyrelrl_test_fact", 1))
    assert prolog.retract(t(":-", t("pyrelrl_test_fact", Var("_")), Var("_")))
    assert prolog.query_all(t("pyrelrl_test_fact", X)) == []


def test_syntax_error_names_file_and_line(prolog, backend, tmp_path: Path):
    bad = tmp_path / "broken.pl"
    bad.write_text(f":- module(broken_{backend}, []).\nok(1).\n\nbad(X :- .\nfine(2).\n")
    with pytest.raises(PrologSyntaxError) as info:
        prolog.consult(bad)
    assert info.value.path == str(bad)
    assert info.value.line == 4
    assert str(info.value).startswith(f"{bad}:4:")


def test_missing_file_and_load_error(prolog, backend, tmp_path: Path):
    with pytest.raises(PrologLoadError, match="no such Prolog file"):
        prolog.consult(tmp_path / "nope.pl")
    bad = tmp_path / "directive.pl"
    bad.write_text(f":- module(directive_{backend}, []).\n:- atom_length(1, 2, 3).\n")
    with pytest.raises(PrologLoadError) as info:
        prolog.consult(bad)
    assert info.value.path == str(bad)
    assert info.value.line == 2


def test_missing_predicate_is_named_with_its_file(prolog, backend, tmp_path: Path):
    rules = tmp_path / "calls_missing.pl"
    mod = f"calls_missing_{backend}"
    rules.write_text(f":- module({mod}, [go/1]).\ngo(X) :- not_defined_here(X).\n")
    prolog.consult(rules)
    with pytest.raises(MissingPredicateError) as info:
        prolog.query_once(t(":", mod, t("go", 1)))
    assert f"{mod}:not_defined_here/1" in str(info.value)
    assert str(rules) in str(info.value)


def test_time_limit(prolog):
    with pytest.raises(PrologTimeout):
        prolog.query_once(t(",", "repeat", "fail"), timeout=0.2)


def test_other_errors_carry_prolog_text(prolog):
    with pytest.raises(PrologError, match="Arguments are not sufficiently instantiated"):
        prolog.query_once(t("atom_length", X, 3))


INJECTIONS = [
    "'), halt, ('",
    "), halt, (",
    ":- shell('touch CANARY')",
    "a\"b'c\\d",
    "X",
    "_",
    "[]",
    "1 + 2",
    "é" * 5000,
    "\u0000nul",
    "halt.",
]


@pytest.mark.parametrize("text", INJECTIONS)
def test_injection_is_data(prolog, tmp_path: Path, text: str):
    canary = tmp_path / "CANARY"
    payload = text.replace("CANARY", str(canary))
    for value in (payload, String(payload), Term("f", payload)):
        res = prolog.query_once(t("=", X, value))
        assert res == {"X": value}
    length = prolog.query_once(t("atom_length", payload, Y))
    assert length == {"Y": len(payload)}
    assert not canary.exists()


def test_library_modules_and_threads(prolog):
    prolog.use_library("clpfd")
    assert prolog.query_once(t("#=", t("+", X, 2), 5)) == {"X": 3}
    import threading

    errors = []

    def other():
        try:
            prolog.query_once(t("true"))
        except RuntimeError as e:
            errors.append(str(e))

    th = threading.Thread(target=other)
    th.start()
    th.join()
    assert errors and "processes" in errors[0]


def test_a_copied_module_replaces_the_original(prolog, backend, tmp_path: Path):
    """Editing a copy of a domain's rules in another folder (same module name) works."""
    for i, folder in enumerate(("a", "b")):
        rules = tmp_path / folder / "rules.pl"
        rules.parent.mkdir()
        rules.write_text(f":- module(copied_{backend}, [v/1]).\nv({i}).\n")
        prolog.consult(rules)
        assert prolog.query_once(t(":", f"copied_{backend}", t("v", X))) == {"X": i}


def _lookups(table: dict) -> list:
    """In a fresh process (another str hash seed): find the entries by equal new keys."""
    from pyrelrl.learn.rstates import HashedRState

    relations = (Term("dist", "far"), Term("orient", "left"))
    return [table.get(Term("f", "a", [1, 2])), table.get((HashedRState(relations), 3))]


def test_cached_hashes_are_rebuilt_in_another_process():
    """Term and HashedRState keep their hash; a pickled one must not carry it along, since a
    str hashes differently in every process."""
    import multiprocessing as mp
    from concurrent.futures import ProcessPoolExecutor

    from pyrelrl.learn.rstates import HashedRState

    relations = (Term("dist", "far"), Term("orient", "left"))
    rstate = HashedRState(relations)
    assert rstate == relations and hash(rstate) == hash(relations)
    table = {Term("f", "a", [1, 2]): "term", (rstate, 3): "pair"}
    with ProcessPoolExecutor(1, mp_context=mp.get_context("spawn")) as pool:
        assert pool.submit(_lookups, table).result() == ["term", "pair"]
