"""Trace files: round trip, every malformed-record error with its line number, determinism."""

from __future__ import annotations

import json
from collections.abc import Callable
from pathlib import Path
from typing import Any

import pytest

from pyrelrl.errors import InputError, TraceError
from pyrelrl.krk.experts import Expert, HeuristicExpert, NoisyExpert, OptimalExpert
from pyrelrl.krk.tablebase import Tablebase
from pyrelrl.krk.traces import generate_traces, ply_record, read_traces, write_traces


def test_round_trip(tb5: Tablebase, tmp_path: Path) -> None:
    plies, outcomes = generate_traces(tb5, OptimalExpert(tb5), games=5, seed=1)
    assert outcomes == ["mate"] * 5
    path = tmp_path / "t.jsonl"
    write_traces(path, plies)
    assert read_traces(path) == plies
    first = json.loads(path.read_text().splitlines()[0])
    assert set(first) == {"game", "ply", "side", "board", "size", "move", "expert"}
    assert first["side"] == "w" and first["size"] == 5 and first["expert"] == "optimal"
    assert {p.expert for p in plies if p.side == "b"} == {"defence-optimal"}
    assert sorted({p.game for p in plies}) == [0, 1, 2, 3, 4]


@pytest.mark.parametrize(
    "make",
    [
        lambda tb: OptimalExpert(tb),
        lambda tb: NoisyExpert(tb, 0.3),
        lambda tb: HeuristicExpert(),
    ],
)
@pytest.mark.parametrize("defence", ["optimal", "random"])
def test_every_expert_writes_valid_traces(
    tb8: Tablebase, tmp_path: Path, make: Callable[[Tablebase], Expert], defence: str
) -> None:
    expert = make(tb8)
    plies, outcomes = generate_traces(tb8, expert, games=8, seed=2, defence=defence)
    assert len(outcomes) == 8
    path = tmp_path / "t.jsonl"
    write_traces(path, plies)
    assert read_traces(path) == plies


def test_same_seed_same_traces(tb5: Tablebase) -> None:
    expert = NoisyExpert(tb5, 0.3)
    a = generate_traces(tb5, expert, games=10, seed=5, defence="random")
    b = generate_traces(tb5, expert, games=10, seed=5, defence="random")
    c = generate_traces(tb5, expert, games=10, seed=6, defence="random")
    assert a == b
    assert a != c


def _lines(tb: Tablebase) -> list[dict[str, Any]]:
    plies, _ = generate_traces(tb, OptimalExpert(tb), games=2, seed=3)
    return [ply_record(p) for p in plies]


def _write(path: Path, records: list[Any]) -> None:
    path.write_text("".join((r if isinstance(r, str) else json.dumps(r)) + "\n" for r in records))


def _expect(path: Path, line: int, match: str) -> None:
    with pytest.raises(TraceError, match=match) as info:
        read_traces(path)
    assert f"{path}:{line}:" in str(info.value)
    assert info.value.line == line and info.value.path == str(path)
    assert isinstance(info.value, InputError)


def test_truncated_line(tb5: Tablebase, tmp_path: Path) -> None:
    records: list[Any] = _lines(tb5)
    records[2] = json.dumps(records[2])[:-7]
    path = tmp_path / "t.jsonl"
    _write(path, records)
    _expect(path, 3, "invalid JSON")


def test_not_an_object(tb5: Tablebase, tmp_path: Path) -> None:
    records: list[Any] = _lines(tb5)
    records[1] = "[1, 2]"
    path = tmp_path / "t.jsonl"
    _write(path, records)
    _expect(path, 2, "JSON object")


@pytest.mark.parametrize(
    ("where", "key", "match"),
    [
        (None, "game", "missing field 'game'"),
        (None, "expert", "missing field 'expert'"),
        ("board", "wr", "missing field board.'wr'"),
        ("move", "to", "missing field move.'to'"),
    ],
)
def test_missing_field(
    tb5: Tablebase, tmp_path: Path, where: str | None, key: str, match: str
) -> None:
    records = _lines(tb5)
    target = records[4] if where is None else records[4][where]
    del target[key]
    path = tmp_path / "t.jsonl"
    _write(path, records)
    _expect(path, 5, match)


@pytest.mark.parametrize(
    ("where", "key", "value", "match"),
    [
        (None, "game", "0", "'game' must be int, got str"),
        (None, "ply", True, "'ply' must be int, got bool"),
        (None, "size", 5.0, "'size' must be int"),
        (None, "board", ["a1"], "'board' must be dict"),
        ("move", "piece", 1, "move.'piece' must be str"),
        ("board", "bk", None, "board.'bk' must be str"),
    ],
)
def test_wrong_type(
    tb5: Tablebase, tmp_path: Path, where: str | None, key: str, value: object, match: str
) -> None:
    records = _lines(tb5)
    target = records[0] if where is None else records[0][where]
    target[key] = value
    path = tmp_path / "t.jsonl"
    _write(path, records)
    _expect(path, 1, match)


@pytest.mark.parametrize(
    ("where", "key", "value", "match"),
    [
        ("board", "wk", "f1", "board.wk = 'f1' is not a square of the 5x5 board"),
        ("board", "bk", "a6", "board.bk = 'a6' is not a square"),
        ("move", "to", "zz", "move.to = 'zz' is not a square"),
        (None, "side", "x", "side must be"),
        (None, "size", 17, "size must be in 4..16"),
        ("move", "piece", "queen", "move.piece must be"),
    ],
)
def test_bad_values(
    tb5: Tablebase, tmp_path: Path, where: str | None, key: str, value: object, match: str
) -> None:
    records = _lines(tb5)
    target = records[3] if where is None else records[3][where]
    target[key] = value
    path = tmp_path / "t.jsonl"
    _write(path, records)
    _expect(path, 4, match)


def test_illegal_position(tmp_path: Path) -> None:
    record = {
        "game": 0,
        "ply": 0,
        "side": "w",
        "board": {"wk": "e1", "wr": "a8", "bk": "e8"},
        "size": 8,
        "move": {"piece": "king", "from": "e1", "to": "e2"},
        "expert": "x",
    }
    path = tmp_path / "t.jsonl"
    _write(path, [record])
    _expect(path, 1, "illegal position")
    record["board"] = {"wk": "e1", "wr": "e1", "bk": "e8"}
    _write(path, [record])
    _expect(path, 1, "illegal position")


@pytest.mark.parametrize(
    ("side", "move", "why"),
    [
        ("w", {"piece": "rook", "from": "a1", "to": "b2"}, "not a rook line"),
        ("w", {"piece": "rook", "from": "a1", "to": "f1"}, "through the white king"),
        ("w", {"piece": "king", "from": "e1", "to": "e3"}, "two squares"),
        ("w", {"piece": "king", "from": "a1", "to": "a2"}, "wrong piece on from"),
        ("b", {"piece": "king", "from": "e8", "to": "e7"}, "next to the white king"),
        ("b", {"piece": "rook", "from": "a1", "to": "a2"}, "black has no rook"),
    ],
)
def test_illegal_move(tmp_path: Path, side: str, move: dict[str, str], why: str) -> None:
    board = (
        {"wk": "e1", "wr": "a1", "bk": "e8"}
        if side == "w"
        else {"wk": "e6", "wr": "a1", "bk": "e8"}
    )
    good = {
        "game": 0,
        "ply": 0,
        "side": "w",
        "board": {"wk": "e1", "wr": "a1", "bk": "e8"},
        "size": 8,
        "move": {"piece": "king", "from": "e1", "to": "d1"},
        "expert": "x",
    }
    bad = {**good, "game": 1, "side": side, "board": board, "move": move}
    path = tmp_path / "t.jsonl"
    _write(path, [good, bad])
    _expect(path, 2, "illegal move")


def test_ply_that_does_not_follow(tb5: Tablebase, tmp_path: Path) -> None:
    records = _lines(tb5)
    records[2]["ply"] = 7
    path = tmp_path / "t.jsonl"
    _write(path, records)
    _expect(path, 3, "ply 7 follows ply 1")
    records = _lines(tb5)
    # Swap two plies of the same side: each is legal on its own, but the game breaks.
    records[2], records[4] = records[4], records[2]
    records[2]["ply"], records[4]["ply"] = 2, 4
    _write(path, records)
    _expect(path, 3, "does not follow")


def test_blank_lines_are_skipped_but_counted(tb5: Tablebase, tmp_path: Path) -> None:
    records: list[Any] = _lines(tb5)
    records.insert(1, "")
    records[3] = "{"
    path = tmp_path / "t.jsonl"
    _write(path, records)
    _expect(path, 4, "invalid JSON")


def test_unreadable_file(tmp_path: Path) -> None:
    with pytest.raises(TraceError, match="cannot read"):
        read_traces(tmp_path / "absent.jsonl")
    bad = tmp_path / "bin.jsonl"
    bad.write_bytes(b"\xff\xfe\x00")
    with pytest.raises(TraceError, match="cannot read"):
        read_traces(bad)
