"""KRK expert traces as JSONL, one ply per line; writer, validating reader and generator.

A line looks like ``{"game": 0, "ply": 0, "side": "w", "board": {"wk": "e1", "wr": "a1",
"bk": "e8"}, "size": 8, "move": {"piece": "rook", "from": "a1", "to": "a7"}, "expert":
"optimal"}``. ``board`` is the position before the move; ``expert`` names who chose the move
(the white expert, or ``defence-<name>`` for black). Plies of a game are consecutive.
"""

from __future__ import annotations

import json
from collections.abc import Iterable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from pyrelrl.errors import TraceError
from pyrelrl.fileio import atomic_write_text
from pyrelrl.krk.board import MAX_SIZE, MIN_SIZE, Board, Move, Position
from pyrelrl.krk.experts import Expert
from pyrelrl.krk.game import ONGOING, KRKGame
from pyrelrl.krk.tablebase import Tablebase


@dataclass(frozen=True)
class TracePly:
    """One line of a trace file."""

    game: int
    ply: int
    size: int
    position: Position
    move: Move
    expert: str

    @property
    def side(self) -> str:
        """``"w"`` or ``"b"``: who made the move."""
        return self.position.stm


def ply_record(ply: TracePly) -> dict[str, Any]:
    """The JSON object of one trace line."""
    board = Board.of(ply.size)
    return {
        "game": ply.game,
        "ply": ply.ply,
        "side": ply.side,
        "board": board.describe(ply.position),
        "size": ply.size,
        "move": {
            "piece": ply.move.piece,
            "from": board.name(ply.move.frm),
            "to": board.name(ply.move.to),
        },
        "expert": ply.expert,
    }


def write_traces(path: str | Path, plies: Iterable[TracePly]) -> None:
    """Write plies as JSONL (atomically)."""
    text = "".join(json.dumps(ply_record(p), separators=(",", ":")) + "\n" for p in plies)
    atomic_write_text(path, text)


def _field(obj: dict[str, Any], key: str, kind: type, where: str, path: Path, line: int) -> Any:
    if key not in obj:
        raise TraceError(f"missing field {where}{key!r}", path, line)
    value = obj[key]
    # bool is an int subclass in Python, but true/false is never a valid count.
    if not isinstance(value, kind) or (kind is int and isinstance(value, bool)):
        raise TraceError(
            f"field {where}{key!r} must be {kind.__name__}, got {type(value).__name__}",
            path,
            line,
        )
    return value


def _parse_line(text: str, path: Path, line: int) -> TracePly:
    try:
        obj = json.loads(text)
    except json.JSONDecodeError as exc:
        raise TraceError(f"invalid JSON (truncated line?): {exc.msg}", path, line) from exc
    if not isinstance(obj, dict):
        raise TraceError(f"a ply must be a JSON object, got {type(obj).__name__}", path, line)
    game = _field(obj, "game", int, "", path, line)
    ply = _field(obj, "ply", int, "", path, line)
    side = _field(obj, "side", str, "", path, line)
    placement = _field(obj, "board", dict, "", path, line)
    size = _field(obj, "size", int, "", path, line)
    move_obj = _field(obj, "move", dict, "", path, line)
    expert = _field(obj, "expert", str, "", path, line)
    if game < 0 or ply < 0:
        raise TraceError(f"game and ply must be >= 0, got {game} and {ply}", path, line)
    if side not in ("w", "b"):
        raise TraceError(f"side must be 'w' or 'b', got {side!r}", path, line)
    if not MIN_SIZE <= size <= MAX_SIZE:
        raise TraceError(f"size must be in {MIN_SIZE}..{MAX_SIZE}, got {size}", path, line)
    board = Board.of(size)
    squares = [board_square(board, placement, k, "board.", path, line) for k in ("wk", "wr", "bk")]
    pos = Position(squares[0], squares[1], squares[2], side)
    if not board.legal(pos):
        raise TraceError(f"illegal position {board.describe(pos)} with {side} to move", path, line)
    piece = _field(move_obj, "piece", str, "move.", path, line)
    if piece not in ("king", "rook"):
        raise TraceError(f"move.piece must be 'king' or 'rook', got {piece!r}", path, line)
    frm = board_square(board, move_obj, "from", "move.", path, line)
    to = board_square(board, move_obj, "to", "move.", path, line)
    move = Move(piece, frm, to)
    if not board.is_legal_move(pos, move):
        raise TraceError(
            f"illegal move {piece} {board.name(frm)}-{board.name(to)} in {board.describe(pos)}"
            f" with {side} to move",
            path,
            line,
        )
    return TracePly(game, ply, size, pos, move, expert)


def board_square(
    board: Board, obj: dict[str, Any], key: str, where: str, path: Path, line: int
) -> tuple[int, int]:
    """Parse the square named by ``obj[key]``; :class:`TraceError` if absent or off the board."""
    name = _field(obj, key, str, where, path, line)
    sq = board.parse_or_none(name)
    if sq is None:
        raise TraceError(
            f"{where}{key} = {name!r} is not a square of the {board.n}x{board.n} board",
            path,
            line,
        )
    return sq


def _check_continuity(prev: TracePly, cur: TracePly, path: Path, line: int) -> None:
    if cur.ply != prev.ply + 1:
        raise TraceError(f"game {cur.game}: ply {cur.ply} follows ply {prev.ply}", path, line)
    if cur.size != prev.size:
        raise TraceError(f"game {cur.game}: size changes from {prev.size}", path, line)
    board = Board.of(cur.size)
    if board.is_capture(prev.position, prev.move):
        raise TraceError(f"game {cur.game}: ply after the rook was captured", path, line)
    expected = board.apply(prev.position, prev.move)
    if cur.position != expected:
        raise TraceError(
            f"game {cur.game}: board {board.describe(cur.position)} with {cur.side} to move does"
            f" not follow from the previous ply ({board.describe(expected)}, {expected.stm})",
            path,
            line,
        )


def read_traces(path: str | Path) -> list[TracePly]:
    """Read and validate a trace file; :class:`TraceError` names the file and line at fault."""
    path = Path(path)
    try:
        text = path.read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as exc:
        raise TraceError(f"cannot read trace file: {exc}", path) from exc
    plies: list[TracePly] = []
    for number, raw in enumerate(text.splitlines(), start=1):
        if not raw.strip():
            continue
        cur = _parse_line(raw, path, number)
        if plies and plies[-1].game == cur.game:
            _check_continuity(plies[-1], cur, path, number)
        plies.append(cur)
    return plies


def play_expert_game(
    game: KRKGame, expert: Expert, game_id: int, start: Position | None = None
) -> tuple[list[TracePly], str]:
    """Play one episode with ``expert`` as white; the plies and the outcome."""
    game.reset(start)
    defence = f"defence-{game.defence}"
    while game.outcome == ONGOING:
        assert game.position is not None
        game.play_white(expert.choose(game.board, game.position, game.rng))
    plies = [
        TracePly(
            game_id,
            i,
            game.n,
            p.position,
            p.move,
            expert.name if p.position.stm == "w" else defence,
        )
        for i, p in enumerate(game.history)
    ]
    return plies, game.outcome


def generate_traces(
    tablebase: Tablebase,
    expert: Expert,
    games: int,
    seed: int,
    defence: str = "optimal",
    max_moves: int = 50,
) -> tuple[list[TracePly], list[str]]:
    """``games`` episodes from uniformly sampled won starts; all plies, and each game's outcome.

    One generator seeded with ``seed`` drives the starts, the expert and the defence, so the
    same arguments give the same traces.
    """
    rng = np.random.default_rng(seed)
    game = KRKGame(tablebase.n, tablebase, defence=defence, max_moves=max_moves, rng=rng)
    plies: list[TracePly] = []
    outcomes: list[str] = []
    for g in range(games):
        game_plies, outcome = play_expert_game(game, expert, g)
        plies.extend(game_plies)
        outcomes.append(outcome)
    return plies, outcomes
