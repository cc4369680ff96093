"""King and rook against king: rules, exact tablebase, games, experts and traces."""

from pyrelrl.krk.board import Board, Move, Position
from pyrelrl.krk.game import KRKGame
from pyrelrl.krk.tablebase import Tablebase

__all__ = ["Board", "KRKGame", "Move", "Position", "Tablebase"]
