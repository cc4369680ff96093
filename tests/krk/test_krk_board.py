"""Move generation and rule checks on hand-made positions, and against a naive generator."""

from __future__ import annotations

import random

import pytest

from pyrelrl.errors import InputError
from pyrelrl.krk.board import Board, Move, Position, square_name, transform
from tests.krk import krk_naive


def sq(name: str) -> tuple[int, int]:
    return Board.of(12).parse(name)


def pos(wk: str, wr: str, bk: str, stm: str) -> Position:
    return Position(sq(wk), sq(wr), sq(bk), stm)


B8 = Board.of(8)


def test_square_names_round_trip_on_every_size() -> None:
    for n in range(4, 17):
        board = Board.of(n)
        for s in board.squares:
            assert board.parse(board.name(s)) == s
    assert square_name((0, 0)) == "a1"
    assert square_name((11, 11)) == "l12"


@pytest.mark.parametrize("name", ["i1", "a9", "a0", "", "e", "ee4", "E4", "4e"])
def test_parse_rejects_off_board_and_malformed(name: str) -> None:
    with pytest.raises(InputError):
        B8.parse(name)


@pytest.mark.parametrize("n", [3, 17, 0, True])
def test_board_size_out_of_range(n: int) -> None:
    with pytest.raises(InputError):
        Board(n)


def test_board_of_is_shared() -> None:
    assert Board.of(6) is Board.of(6)


def test_legal() -> None:
    assert B8.legal(pos("e1", "a1", "e8", "w"))
    assert not B8.legal(pos("e1", "e1", "e8", "w"))  # two pieces on one square
    assert not B8.legal(pos("e1", "a1", "e2", "w"))  # kings adjacent
    assert not B8.legal(pos("e1", "a1", "e2", "b"))
    # Black in check with white to move cannot arise; with black to move it is fine.
    assert not B8.legal(pos("e1", "a8", "e8", "w"))
    assert B8.legal(pos("e1", "a8", "e8", "b"))
    # The white king shields the black king from the rook.
    assert B8.legal(pos("c8", "a8", "e8", "w"))
    assert not B8.legal(Position((8, 0), (0, 0), (4, 7), "w"))
    assert not B8.legal(Position((4, 0), (0, 0), (4, 7), "x"))


def test_checkmate_on_back_rank() -> None:
    p = pos("e6", "a8", "e8", "b")
    assert B8.in_check(p)
    assert B8.black_moves(p) == []
    assert B8.is_checkmate(p)
    assert not B8.is_stalemate(p)


def test_stalemate_in_the_corner() -> None:
    p = pos("b6", "b7", "a8", "b")
    assert not B8.in_check(p)
    assert B8.black_moves(p) == []  # b7 is protected, a7 and b8 are covered
    assert B8.is_stalemate(p)
    assert not B8.is_checkmate(p)


def test_black_takes_unprotected_rook_only() -> None:
    hanging = pos("e1", "b7", "a8", "b")
    moves = B8.black_moves(hanging)
    assert Move("king", sq("a8"), sq("b7")) in moves
    assert B8.is_capture(hanging, Move("king", sq("a8"), sq("b7")))
    protected = pos("c6", "b7", "a8", "b")
    assert all(m.to != sq("b7") for m in B8.black_moves(protected))
    with pytest.raises(ValueError):
        B8.apply(hanging, Move("king", sq("a8"), sq("b7")))


def test_black_king_cannot_step_back_along_the_checking_line() -> None:
    p = pos("a1", "a8", "e8", "b")
    targets = {B8.name(m.to) for m in B8.black_moves(p)}
    # f8 stays on the rook's rank: the king itself does not block the rook once it moves.
    assert targets == {"d7", "e7", "f7"}


def test_black_king_keeps_away_from_white_king() -> None:
    p = pos("e5", "a1", "e7", "b")
    targets = {B8.name(m.to) for m in B8.black_moves(p)}
    assert targets == {"d8", "e8", "f8", "d7", "f7"}


def test_rook_is_blocked_by_both_kings() -> None:
    p = pos("a3", "a1", "d1", "w")
    rook = {B8.name(m.to) for m in B8.white_moves(p) if m.piece == "rook"}
    assert rook == {"a2", "b1", "c1"}
    king = {B8.name(m.to) for m in B8.white_moves(p) if m.piece == "king"}
    assert king == {"a4", "b4", "b3", "b2", "a2"}


def test_white_king_keeps_off_the_rook_and_the_black_king() -> None:
    p = pos("d4", "e4", "f6", "w")
    king = {B8.name(m.to) for m in B8.white_moves(p) if m.piece == "king"}
    assert king == {"c3", "d3", "e3", "c4", "c5", "d5"}


def test_apply_and_is_legal_move() -> None:
    p = pos("e1", "a1", "e8", "w")
    m = Move("rook", sq("a1"), sq("a7"))
    assert B8.is_legal_move(p, m)
    assert B8.apply(p, m) == pos("e1", "a7", "e8", "b")
    assert not B8.is_legal_move(p, Move("rook", sq("a1"), sq("b2")))
    assert not B8.is_legal_move(p, Move("king", sq("e1"), sq("e3")))


def test_index_round_trip() -> None:
    board = Board.of(7)
    p = Position((6, 0), (3, 5), (0, 6), "b")
    assert board.position_at(board.index(p), "b") == p


def test_symmetry_group_has_eight_distinct_images() -> None:
    images = {tuple(transform(s, 8, k) for s in B8.squares) for k in range(8)}
    assert len(images) == 8


@pytest.mark.parametrize("n", [4, 5, 8, 12])
def test_moves_match_naive_generator(n: int) -> None:
    board = Board.of(n)
    rnd = random.Random(n)
    checked = 0
    while checked < 400:
        wk, wr, bk = (rnd.choice(board.squares) for _ in range(3))
        for stm in ("w", "b"):
            p = Position(wk, wr, bk, stm)
            assert board.legal(p) == krk_naive.legal((wk, wr, bk), stm)
            if not board.legal(p):
                continue
            checked += 1
            if stm == "w":
                got = {board.apply(p, m)[:3] for m in board.white_moves(p)}
                assert got == set(krk_naive.white_successors(n, (wk, wr, bk)))
            else:
                succ, capture = krk_naive.black_successors(n, (wk, wr, bk))
                moves = board.black_moves(p)
                assert any(board.is_capture(p, m) for m in moves) == capture
                got = {board.apply(p, m)[:3] for m in moves if not board.is_capture(p, m)}
                assert got == set(succ)
