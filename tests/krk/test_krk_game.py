"""Episode outcomes, the two defences, and determinism."""

from __future__ import annotations

import numpy as np
import pytest

from pyrelrl.errors import InputError
from pyrelrl.krk.board import Board, Move, Position
from pyrelrl.krk.experts import Expert, HeuristicExpert, NoisyExpert, OptimalExpert, RandomExpert
from pyrelrl.krk.game import MATE, ONGOING, ROOK_CAPTURED, STALEMATE, TIMEOUT, KRKGame
from pyrelrl.krk.tablebase import Tablebase

B = Board.of(8)


def p(wk: str, wr: str, bk: str) -> Position:
    return Position(B.parse(wk), B.parse(wr), B.parse(bk), "w")


def mv(piece: str, frm: str, to: str) -> Move:
    return Move(piece, B.parse(frm), B.parse(to))


def test_mate(tb8: Tablebase) -> None:
    game = KRKGame(8, tb8, rng=np.random.default_rng(0))
    game.reset(p("e6", "a1", "e8"))
    assert mv("rook", "a1", "a8") in game.white_moves()
    assert game.play_white(mv("rook", "a1", "a8")) == MATE
    with pytest.raises(RuntimeError):
        game.white_moves()


def test_stalemate(tb8: Tablebase) -> None:
    game = KRKGame(8, tb8, rng=np.random.default_rng(0))
    game.reset(p("b6", "h7", "a8"))
    assert game.play_white(mv("rook", "h7", "b7")) == STALEMATE


def test_rook_captured_by_optimal_defence(tb8: Tablebase) -> None:
    game = KRKGame(8, tb8, rng=np.random.default_rng(0))
    game.reset(p("e1", "b1", "a8"))
    assert game.play_white(mv("rook", "b1", "b7")) == ROOK_CAPTURED
    assert game.history[-1].move == mv("king", "a8", "b7")


def test_timeout_and_ongoing(tb8: Tablebase) -> None:
    game = KRKGame(8, tb8, max_moves=2, rng=np.random.default_rng(0))
    game.reset(p("e1", "a1", "e8"))
    assert game.play_white(mv("king", "e1", "e2")) == ONGOING
    assert game.position is not None and game.position.stm == "w"
    assert game.play_white(mv("king", "e2", "e3")) == TIMEOUT
    assert game.white_moves_made == 2 and len(game.history) == 4


def test_illegal_moves_and_bad_setup(tb8: Tablebase, tb5: Tablebase) -> None:
    game = KRKGame(8, tb8)
    game.reset(p("e1", "a1", "e8"))
    with pytest.raises(InputError):
        game.play_white(mv("rook", "a1", "b2"))
    with pytest.raises(InputError):
        game.reset(Position(B.parse("e1"), B.parse("a8"), B.parse("e8"), "w"))  # black in check
    with pytest.raises(InputError):
        KRKGame(8, tb5)
    with pytest.raises(InputError):
        KRKGame(8, None, defence="optimal")
    with pytest.raises(InputError):
        KRKGame(8, tb8, defence="stubborn")
    with pytest.raises(RuntimeError):
        KRKGame(8, tb8).white_moves()


def test_optimal_play_mates_in_exactly_dtm_moves(tb8: Tablebase) -> None:
    rng = np.random.default_rng(3)
    expert = OptimalExpert(tb8)
    game = KRKGame(8, tb8, defence="optimal", rng=rng)
    for _ in range(30):
        start = game.reset()
        dtm = tb8.dtm(start)
        while game.outcome == ONGOING:
            assert game.position is not None
            game.play_white(expert.choose(game.board, game.position, rng))
        assert game.outcome == MATE
        assert game.white_moves_made == dtm == game.start_dtm


def test_random_defence_never_lasts_longer_than_dtm(tb8: Tablebase) -> None:
    rng = np.random.default_rng(4)
    expert = OptimalExpert(tb8)
    game = KRKGame(8, tb8, defence="random", rng=rng)
    for _ in range(30):
        game.reset()
        while game.outcome == ONGOING:
            assert game.position is not None
            game.play_white(expert.choose(game.board, game.position, rng))
        assert game.outcome == MATE
        assert game.start_dtm is not None and game.white_moves_made <= game.start_dtm


def test_random_defence_without_tablebase_needs_a_start() -> None:
    game = KRKGame(8, None, defence="random", rng=np.random.default_rng(0))
    with pytest.raises(InputError):
        game.reset()
    game.reset(p("e1", "a1", "e8"))
    assert game.play_white(mv("rook", "a1", "a7")) == ONGOING


def _episode(tb: Tablebase, seed: int, defence: str) -> list[tuple[Position, Move]]:
    rng = np.random.default_rng(seed)
    game = KRKGame(tb.n, tb, defence=defence, rng=rng)
    game.reset()
    expert = RandomExpert()
    while game.outcome == ONGOING:
        assert game.position is not None
        game.play_white(expert.choose(game.board, game.position, rng))
    return [(ply.position, ply.move) for ply in game.history]


@pytest.mark.parametrize("defence", ["optimal", "random"])
def test_same_seed_same_episode(tb5: Tablebase, defence: str) -> None:
    assert _episode(tb5, 11, defence) == _episode(tb5, 11, defence)
    assert any(_episode(tb5, 11, defence) != _episode(tb5, s, defence) for s in range(12, 20))


def test_weaker_experts_are_weaker(tb8: Tablebase) -> None:
    """Mate rates against the optimal defence: optimal > noisy / heuristic > random."""

    def mate_rate(expert: Expert, seed: int) -> float:
        rng = np.random.default_rng(seed)
        game = KRKGame(8, tb8, rng=rng)
        mates = 0
        for _ in range(60):
            game.reset()
            while game.outcome == ONGOING:
                assert game.position is not None
                game.play_white(expert.choose(game.board, game.position, rng))
            mates += game.outcome == MATE
        return mates / 60

    assert mate_rate(OptimalExpert(tb8), 1) == 1.0
    noisy = mate_rate(NoisyExpert(tb8, 0.3), 1)
    heuristic = mate_rate(HeuristicExpert(), 1)
    assert 0.0 < noisy < 1.0
    assert 0.0 < heuristic < 1.0
    assert mate_rate(RandomExpert(), 1) < min(noisy, heuristic)
    assert mate_rate(NoisyExpert(tb8, 0.3, keep_win=True), 1) > noisy
