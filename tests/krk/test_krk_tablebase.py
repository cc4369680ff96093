"""Tablebase invariants, independent brute-force checks on small boards, and known 8x8 facts."""

from __future__ import annotations

import csv
import time
from pathlib import Path

import numpy as np
import pytest

from pyrelrl.errors import InputError
from pyrelrl.krk.board import Board, Position, transform
from pyrelrl.krk.tablebase import Tablebase, cache_path
from tests.krk import krk_naive

# The UCI "Chess (King-Rook vs. King)" data set: black-to-move 8x8 positions up to symmetry,
# by white moves to mate (index 0..16), then draws. 28,056 classes in all.
UCI_KRK_BY_DTM = [27, 78, 246, 81, 198, 471, 592, 683, 1433, 1712, 1985, 2854, 3597, 4194, 4553]
UCI_KRK_BY_DTM += [2166, 390]
UCI_KRK_DRAWS = 2796


def _symmetry_permutation(n: int, sym: int) -> np.ndarray:
    """Placement index -> index of its image under board symmetry ``sym``."""
    sq = np.array(
        [t[0] + t[1] * n for t in (transform((s % n, s // n), n, sym) for s in range(n * n))]
    )
    count = n * n
    idx = np.arange(count**3)
    wk, wr, bk = idx // (count * count), (idx // count) % count, idx % count
    return (sq[wk] * count + sq[wr]) * count + sq[bk]


@pytest.mark.parametrize("n", [4, 5])
def test_matches_naive_solver_on_small_boards(n: int, tb4: Tablebase, tb5: Tablebase) -> None:
    tb = {4: tb4, 5: tb5}[n]
    wval, bval = krk_naive.solve(n)
    summary = tb.summary()
    assert summary["w"].legal == len(wval)
    assert summary["b"].legal == len(bval)
    for stm, values in (("w", wval), ("b", bval)):
        for (wk, wr, bk), dtm in values.items():
            assert tb.dtm(Position(wk, wr, bk, stm)) == dtm
    # Every other placement is illegal.
    for stm, values in (("w", wval), ("b", bval)):
        assert np.count_nonzero(tb.codes(stm) >= -1) == len(values)


def test_small_board_counts(tb4: Tablebase, tb5: Tablebase) -> None:
    # Same numbers as the brute force above, written down so that a change shows up plainly.
    s4, s5 = tb4.summary(), tb5.summary()
    assert (s4["w"].legal, s4["b"].legal, s4["w"].max_dtm) == (1312, 2184, 7)
    assert (s5["w"].legal, s5["b"].legal, s5["w"].max_dtm) == (7040, 10488, 10)


def test_known_8x8_facts(tb8: Tablebase) -> None:
    s = tb8.summary()
    assert s["w"].legal == 175_168
    assert s["b"].legal == 223_944
    assert s["w"].max_dtm == 16
    assert s["b"].max_dtm == 16
    assert s["w"].draws == 0  # with white to move every KRK position is won
    assert s["b"].wins[0] == 216  # checkmates


def test_8x8_matches_uci_krk_dataset(tb8: Tablebase) -> None:
    codes = tb8.codes("b")
    canon = np.min(np.stack([_symmetry_permutation(8, k) for k in range(8)]), axis=0)
    legal = codes >= -1
    classes, first = np.unique(canon[legal], return_index=True)
    values = codes[legal][first]
    assert classes.size == 28_056
    assert np.count_nonzero(values == -1) == UCI_KRK_DRAWS
    assert [int(np.count_nonzero(values == d)) for d in range(17)] == UCI_KRK_BY_DTM


@pytest.mark.parametrize("name", ["tb5", "tb8"])
def test_results_invariant_under_board_symmetries(
    name: str, request: pytest.FixtureRequest
) -> None:
    tb: Tablebase = request.getfixturevalue(name)
    for sym in range(8):
        perm = _symmetry_permutation(tb.n, sym)
        for stm in ("w", "b"):
            codes = tb.codes(stm)
            assert np.array_equal(codes[perm], codes)


def test_mates_are_exactly_dtm_zero(tb5: Tablebase) -> None:
    board = tb5.board
    codes = tb5.codes("b")
    for i in np.flatnonzero(codes >= -1):
        p = board.position_at(int(i), "b")
        assert (codes[i] == 0) == board.is_checkmate(p)
    assert tb5.codes("w").min() >= -2 and not np.any(tb5.codes("w") == 0)


def test_dtm_drops_by_one_per_white_move_along_optimal_play(tb8: Tablebase) -> None:
    rng = np.random.default_rng(7)
    board = tb8.board
    for _ in range(40):
        p = tb8.sample_won_white(rng)
        d = tb8.dtm(p)
        assert d is not None and d >= 1
        while True:
            best = tb8.best_white_moves(p)
            assert best
            for m in board.white_moves(p):
                after = tb8.dtm(board.apply(p, m))
                # No move mates faster than the best ones.
                assert after is None or after >= d - 1
                assert (after == d - 1) == (m in best)
            p = board.apply(p, best[int(rng.integers(len(best)))])
            assert tb8.dtm(p) == d - 1
            if d == 1:
                assert board.is_checkmate(p)
                break
            replies = tb8.best_black_moves(p)
            p = board.apply(p, replies[int(rng.integers(len(replies)))])
            assert tb8.dtm(p) == d - 1  # black's longest resistance keeps the count
            d -= 1


def test_best_black_moves_prefers_capture_and_longest_resistance(tb8: Tablebase) -> None:
    b = tb8.board
    hanging = Position(b.parse("e1"), b.parse("b7"), b.parse("a8"), "b")
    assert tb8.dtm(hanging) is None
    assert [b.name(m.to) for m in tb8.best_black_moves(hanging)] == ["b7"]
    lost = Position(b.parse("e6"), b.parse("h1"), b.parse("e8"), "b")
    d = tb8.dtm(lost)
    assert d is not None
    best = tb8.best_black_moves(lost)
    assert best
    for m in b.black_moves(lost):
        assert (tb8.dtm(b.apply(lost, m)) == d) == (m in best)
    mated = Position(b.parse("e6"), b.parse("a8"), b.parse("e8"), "b")
    assert tb8.dtm(mated) == 0 and tb8.best_black_moves(mated) == []


def test_queries_reject_illegal_or_wrong_side(tb5: Tablebase) -> None:
    b = tb5.board
    adjacent = Position(b.parse("a1"), b.parse("e5"), b.parse("b2"), "w")
    with pytest.raises(InputError):
        tb5.dtm(adjacent)
    black = Position(b.parse("a1"), b.parse("e5"), b.parse("c3"), "b")
    with pytest.raises(InputError):
        tb5.best_white_moves(black)
    with pytest.raises(InputError):
        tb5.best_black_moves(black._replace(stm="w"))


def test_won_white_positions(tb4: Tablebase) -> None:
    won = list(tb4.won_white_positions())
    assert len(won) == tb4.summary()["w"].legal - tb4.summary()["w"].draws
    assert all(tb4.dtm(p) is not None and p.stm == "w" for p in won)
    deep = list(tb4.won_white_positions(min_dtm=7))
    assert deep and all(tb4.dtm(p) == 7 for p in deep)
    rng = np.random.default_rng(0)
    assert tb4.dtm(tb4.sample_won_white(rng, min_dtm=3, max_dtm=3)) == 3
    with pytest.raises(InputError):
        tb4.sample_won_white(rng, min_dtm=8)


def test_csv_has_one_row_per_legal_position(tb4: Tablebase, tmp_path: Path) -> None:
    path = tmp_path / "tb4.csv"
    tb4.write_csv(path)
    with path.open() as f:
        rows = list(csv.DictReader(f))
    s = tb4.summary()
    assert len(rows) == s["w"].legal + s["b"].legal
    assert list(rows[0]) == ["wk", "wr", "bk", "stm", "result", "dtm"]
    b = tb4.board
    for row in rows:
        p = Position(b.parse(row["wk"]), b.parse(row["wr"]), b.parse(row["bk"]), row["stm"])
        d = tb4.dtm(p)
        assert row["result"] == ("draw" if d is None else "win")
        assert row["dtm"] == ("" if d is None else str(d))


def test_cache_round_trip_and_rebuild(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setenv("PYRELRL_CACHE", str(tmp_path))
    target = cache_path(5)
    assert target == tmp_path / "krk" / "tb_5.npz"
    built = Tablebase.load_or_build(5)
    assert built.build_seconds is not None and target.exists()
    loaded = Tablebase.load_or_build(5)
    assert loaded.build_seconds is None  # came from disk
    for stm in ("w", "b"):
        assert np.array_equal(loaded.codes(stm), built.codes(stm))
    target.write_bytes(target.read_bytes()[:100])  # truncated
    with pytest.raises(InputError, match="tb_5.npz"):
        Tablebase.load(target)
    rebuilt = Tablebase.load_or_build(5)
    assert rebuilt.build_seconds is not None
    assert Tablebase.load(target).summary() == built.summary()


def test_load_rejects_wrong_arrays(tmp_path: Path) -> None:
    bad = tmp_path / "bad.npz"
    np.savez(bad, version=1, n=5, wtm=np.zeros(10, np.int16), btm=np.zeros(10, np.int16))
    with pytest.raises(InputError, match="bad.npz"):
        Tablebase.load(bad)
    missing = tmp_path / "missing.npz"
    np.savez(missing, version=1, n=5)
    with pytest.raises(InputError, match="missing.npz"):
        Tablebase.load(missing)


def test_8x8_builds_fast() -> None:
    start = time.perf_counter()
    Tablebase.build(8)
    assert time.perf_counter() - start < 10


@pytest.mark.slow
def test_12x12_facts() -> None:
    tb = Tablebase.build(12)
    s = tb.summary()
    assert (s["w"].legal, s["b"].legal) == (2_360_160, 2_780_360)
    assert s["w"].max_dtm == 25 and s["w"].draws == 0
    b = Board.of(12)
    p = next(tb.won_white_positions(min_dtm=25))
    assert b.legal(p) and tb.dtm(p) == 25
