"""KRK's fast paths (issue 24): ``domains/krk/fast.pl`` answers as relrl's generic index does,
falls back to it for r-actions it does not know, the vectorised retrograde reproduces the
frozen one, boards up to 16x16 are accepted, and ``krk eval --workers`` plays the same games."""

from __future__ import annotations

import importlib.util
import json
from pathlib import Path
from types import ModuleType

import numpy as np
import pytest

from pyrelrl.engine import Term, Var, qualified, t
from pyrelrl.krk import retrograde
from pyrelrl.krk.board import MAX_SIZE, Board
from pyrelrl.krk.fastpath import KRKDomain, decode_move, state_ints
from pyrelrl.krk.relational import KIND, fallback_path, krk_domain, move_term, position_term
from pyrelrl.krk.tablebase import Tablebase
from pyrelrl.paths import domain_dir
from tests.krk.krk_index import legal_positions

ROOT = Path(__file__).resolve().parents[2]
POLICY = domain_dir("krk") / "policies" / "default"


def _baseline_retrograde() -> ModuleType:
    path = ROOT / "benchmarks" / "baseline" / "krk_retrograde.py"
    spec = importlib.util.spec_from_file_location("krk_retrograde_baseline", path)
    assert spec is not None and spec.loader is not None
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def _both(d: KRKDomain, s: Term) -> tuple[object, object]:
    d.clear_cache()
    d.fast = True
    fast = d.rstate_and_actions(KIND, s)
    d.fast = False
    generic = d.rstate_and_actions(KIND, s)
    d.fast = True
    return fast, generic


@pytest.fixture
def shipped(prolog):
    with krk_domain(prolog=prolog, cache_size=0) as d:
        d.consult_extra(POLICY / "learned.pl")
        d.consult_extra(fallback_path())
        yield d
        d.reset_learned()


def test_fast_path_answers_as_the_generic_index(shipped):
    """The shipped policy's r-actions and fallbacks: the same r-state, ids and moves (in
    the same order) on random legal positions of several boards, 16x16 included."""
    for n, count in ((5, 60), (8, 150), (12, 60), (16, 40)):
        for pos in legal_positions(n, count, 100 + n):
            fast, generic = _both(shipped, position_term(pos, n))
            assert fast == generic, pos


def test_fast_path_answers_on_sampled_won_positions_and_caches(shipped, tb8):
    rng = np.random.default_rng(5)
    states = [position_term(tb8.sample_won_white(rng), 8) for _ in range(100)]
    for s in states:
        fast, generic = _both(shipped, s)
        assert fast == generic, s
    shipped.cache_size = 10
    try:
        shipped.clear_cache()
        first = shipped.rstate_and_actions(KIND, states[0])
        calls = shipped.calls
        assert shipped.rstate_and_actions(KIND, states[0]) is first
        assert shipped.calls == calls
    finally:
        shipped.cache_size = 0
        shipped.clear_cache()


def test_other_r_actions_send_the_fast_path_to_the_generic_index(prolog, tb8):
    """An r-action of a shape fast.pl does not know (Exhibit 1's) is answered, and the
    answers stay the generic ones."""
    with krk_domain(prolog=prolog, cache_size=0) as d:
        d.consult_extra(POLICY / "learned.pl")
        d.consult_extra(fallback_path())
        assert _mode(d) == "fast"
        d.consult_extra(domain_dir("krk") / "exhibit1.pl")
        assert _mode(d) == "generic"
        rng = np.random.default_rng(1)
        for _ in range(10):
            fast, generic = _both(d, position_term(tb8.sample_won_white(rng), 8))
            assert fast == generic
        d.reset_learned()


def _mode(d: KRKDomain) -> str:
    res = d.prolog.query_once(qualified("krk_fast", t("current_mode", Var("M"))))
    assert res is not None
    return str(res["M"])


def test_move_codes_round_trip_and_state_ints():
    board = Board.of(16)
    pos = legal_positions(16, 1, 3)[0]
    for m in board.white_moves(pos):
        code = (0 if m.piece == "king" else 1) * 65536
        code += (m.frm[0] * 16 + m.frm[1]) * 256 + m.to[0] * 16 + m.to[1]
        assert decode_move(code) == move_term(m)
    s = position_term(pos, 16)
    assert state_ints(s) == (16, *pos.wk, *pos.wr, *pos.bk)
    assert state_ints(Term("krk", 8, Term("sq", 1, 2), Term("sq", 1, 2), "x")) is None
    bad = Term("krk", 8, Term("sq", 1, 2), Term("sq", "a", 2), Term("sq", 3, 3))
    assert state_ints(bad) is None


def test_malformed_states_raise_as_before(shipped):
    from pyrelrl.engine.errors import PrologError

    with pytest.raises(PrologError):
        shipped.rstate_and_actions(KIND, Term("krk", 8, Term("sq", 1, 2), "x", "y"))


@pytest.mark.parametrize("n", [4, 5, 6, 7, 8])
def test_retrograde_matches_the_frozen_implementation(n):
    old = _baseline_retrograde()
    wtm, btm = retrograde.solve(n)
    owtm, obtm = old.solve(n)
    assert wtm.dtype == owtm.dtype == np.int16
    assert np.array_equal(wtm, owtm) and np.array_equal(btm, obtm)


def test_boards_up_to_16(tmp_path):
    assert MAX_SIZE == 16
    assert Board.of(16).name((15, 15)) == "p16"
    with pytest.raises(ValueError, match="4..16"):
        retrograde.solve(17)
    # The cache round trip at a small size still works with the new bound.
    tb = Tablebase.build(5)
    tb.save(tmp_path / "tb5.npz")
    again = Tablebase.load(tmp_path / "tb5.npz")
    assert np.array_equal(again.codes("w"), tb.codes("w"))


def test_eval_slices_play_the_games_of_the_whole_evaluation(tb8):
    """What each worker of ``--workers`` plays (eval_slice, here in this process): the rows
    of the serial evaluation, game by game, seeded by their place in it."""
    from pyrelrl.krk import evaluation
    from pyrelrl.krk.evaluation import eval_positions, eval_slice
    from pyrelrl.krk.relational import KRKEnv
    from pyrelrl.learn import Policy, evaluate

    starts = [p for p, _ in eval_positions(tb8, 6, 4)]
    with Policy.load(POLICY) as pol:
        whole = evaluate(KRKEnv(tb8), pol, starts=starts, seed=4, avoid_revisits=True).rows
        rows = []
        evaluation._WORKER_POLICIES[str(POLICY)] = pol  # as a worker keeps it
        try:
            for first in (0, 3):
                trial = {
                    "policy": str(POLICY),
                    "size": 8,
                    "first": first,
                    "starts": [tb8.board.index(p) for p in starts[first : first + 3]],
                    "seed": 4,
                    "defence": "optimal",
                    "max_moves": 50,
                    "avoid_revisits": True,
                }
                rows += eval_slice(trial)["rows"]
        finally:
            evaluation._WORKER_POLICIES.clear()
    assert rows == whole


def test_eval_workers_flag_reaches_evaluate_on(monkeypatch, capsys):
    from pyrelrl.krk import evaluation
    from tests.krk.test_krk_cli import run

    seen = {}
    real = evaluation.evaluate_on

    def spy(*args, **kw):
        seen["workers"] = kw["workers"]
        return real(*args, **{**kw, "workers": 1})

    monkeypatch.setattr(evaluation, "evaluate_on", spy)
    assert run("krk", "eval", "--positions", "3", "--workers", "3", "--quiet") == 0
    capsys.readouterr()
    assert seen["workers"] == 3


@pytest.mark.slow
def test_eval_workers_flag_plays_the_same_games(tmp_path, capsys):
    """Two real worker processes (slow: each starts SWI-Prolog and loads the policy)."""
    from tests.krk.test_krk_cli import run

    outs = []
    for workers in ("1", "2"):
        path = tmp_path / f"w{workers}.json"
        argv = ["krk", "eval", "--positions", "12", "--seed", "4", "--quiet"]
        assert run(*argv, "--workers", workers, "--json", str(path)) == 0
        data = json.loads(path.read_text())
        del data["seconds"]
        outs.append(data)
    capsys.readouterr()
    assert outs[0] == outs[1]
    assert outs[0]["positions"] == 12


def test_inductions_extend_the_fast_index_row_by_row(prolog, tb8, tmp_path):
    """Training with a teacher induces between steps: each new r-action adds its row to
    fast.pl's index (relrl extends its own index the same way), and answers stay the
    generic ones throughout."""
    with krk_domain(prolog=prolog, learned=tmp_path / "learned.pl", cache_size=0) as d:
        d.consult_extra(fallback_path())
        rng = np.random.default_rng(2)
        synced = []
        for _ in range(6):
            pos = tb8.sample_won_white(rng)
            s = position_term(pos, 8)
            d.induce(KIND, s, move_term(tb8.best_white_moves(pos)[0]))
            fast, generic = _both(d, s)
            assert fast == generic
            res = d.prolog.query_once(qualified("krk_fast", t("synced_", Var("N"), Var("_"))))
            synced.append(0 if res is None else int(res["N"]))
        assert synced == sorted(synced) and synced[-1] >= 1
        d.reset_learned()
