"""Trace files: round trip and every malformed-record error with its line number."""

from __future__ import annotations

import dataclasses
import json
from collections.abc import Callable
from pathlib import Path
from typing import Any

import pytest

from pyrelrl.errors import TraceError
from pyrelrl.flight.mission import Mission, Start, Waypoint
from pyrelrl.flight.navigation import FEATURE_NAMES
from pyrelrl.flight.sim import READING_FIELDS
from pyrelrl.flight.traces import Trace, read_trace, record_flight, write_trace

SHORT = Mission("short", 100.0, Start(5000, 180, 0), (Waypoint(3000, 300, 5100),))


@pytest.fixture(scope="module")
def trace() -> Trace:
    return record_flight(SHORT, "pid", turbulence=5, seed=2)


@pytest.fixture
def lines(trace: Trace, tmp_path: Path) -> list[str]:
    path = tmp_path / "t.jsonl"
    write_trace(path, trace)
    return path.read_text().splitlines()


def test_record_flight_contents(trace: Trace) -> None:
    h = trace.header
    assert (h.mission, h.aircraft, h.turbulence, h.pilot, h.seed, h.control_hz) == (
        "short",
        "t6texan2",
        5,
        "pid",
        2,
        10,
    )
    assert len(trace.frames) == trace.steps and not trace.crashed
    assert len(trace.goals) == 1 and trace.goals[0].within_100
    f = trace.frames[0]
    assert list(f.raw) == list(READING_FIELDS) and list(f.features) == list(FEATURE_NAMES)
    assert [fr.step for fr in trace.frames] == list(range(trace.steps))


def test_round_trip(trace: Trace, tmp_path: Path) -> None:
    path = tmp_path / "sub" / "t.jsonl"
    write_trace(path, trace)
    back = read_trace(path)
    assert back.header == trace.header and back.frames == trace.frames
    assert back.goals == trace.goals and back.steps == trace.steps
    assert record_flight(SHORT, "pid", 5, 2).frames == trace.frames  # deterministic


def check(tmp_path: Path, lines: list[str], match: str, line: int | None) -> None:
    path = tmp_path / "bad.jsonl"
    path.write_text("\n".join(lines) + "\n")
    with pytest.raises(TraceError, match=match) as info:
        read_trace(path)
    assert info.value.path == str(path) and info.value.line == line


def edit(lines: list[str], index: int, change: Callable[[dict[str, Any]], object]) -> list[str]:
    rec = json.loads(lines[index])
    change(rec)
    out = list(lines)
    out[index] = json.dumps(rec)
    return out


def test_truncated_json(tmp_path: Path, lines: list[str]) -> None:
    cut = [*lines[:5], lines[5][: len(lines[5]) // 2]]
    check(tmp_path, cut, "invalid JSON", 6)


def test_missing_end_record(tmp_path: Path, lines: list[str]) -> None:
    check(tmp_path, lines[:10], "truncated", 10)


def test_missing_field(tmp_path: Path, lines: list[str]) -> None:
    check(tmp_path, edit(lines, 3, lambda r: r.pop("stick_y")), "missing field 'stick_y'", 4)
    bad = edit(lines, 3, lambda r: r["raw"].pop("roll_deg"))
    check(tmp_path, bad, "missing field 'raw.roll_deg'", 4)
    check(tmp_path, edit(lines, 0, lambda r: r.pop("seed")), "missing field 'seed'", 1)


def test_wrong_type(tmp_path: Path, lines: list[str]) -> None:
    bad = edit(lines, 2, lambda r: r["features"].update(distance_ft="far"))
    check(tmp_path, bad, "'features.distance_ft' must be a number", 3)
    check(tmp_path, edit(lines, 0, lambda r: r.update(turbulence=1.5)), "integer", 1)
    check(tmp_path, edit(lines, 2, lambda r: r.update(stick_x=True)), "must be a number", 3)
    check(tmp_path, edit(lines, -1, lambda r: r.update(crashed="no")), "true or false", len(lines))


def test_nan_rejected(tmp_path: Path, lines: list[str]) -> None:
    bad = list(lines)
    bad[4] = bad[4].replace('"stick_x": ', '"stick_x": NaN, "x": ', 1)
    check(tmp_path, bad, "NaN is not allowed", 5)


def test_unknown_values(tmp_path: Path, lines: list[str]) -> None:
    check(tmp_path, edit(lines, 1, lambda r: r.update(extra=1)), "unknown field 'extra'", 2)
    check(tmp_path, edit(lines, 1, lambda r: r.update(kind="frmae")), "unknown record kind", 2)
    check(tmp_path, edit(lines, 0, lambda r: r.update(aircraft="b52")), "unknown aircraft", 1)
    check(tmp_path, edit(lines, 0, lambda r: r.update(turbulence=11)), "outside 0..10", 1)
    check(tmp_path, edit(lines, 0, lambda r: r.update(format="x")), "not a flight trace", 1)


def test_structure_errors(tmp_path: Path, lines: list[str]) -> None:
    check(tmp_path, lines[1:], "first record must be the header", 1)
    check(tmp_path, [lines[0], lines[2]], "frame step 1, expected 0", 2)
    check(tmp_path, [*lines, lines[1]], "after the 'end' record", len(lines) + 1)
    check(tmp_path, [lines[0], "", *lines[1:]], "empty line", 2)
    check(tmp_path, [lines[0], "[1, 2]"], "JSON object", 2)
    empty = tmp_path / "empty.jsonl"
    empty.write_text("")
    with pytest.raises(TraceError, match="empty trace"):
        read_trace(empty)
    with pytest.raises(TraceError, match="cannot read"):
        read_trace(tmp_path / "absent.jsonl")


def test_writer_refuses_nan(trace: Trace, tmp_path: Path) -> None:
    frame = trace.frames[0]
    broken = dataclasses.replace(frame, raw={**frame.raw, "roll_deg": float("nan")})
    with pytest.raises(TraceError, match="non-finite"):
        write_trace(tmp_path / "n.jsonl", Trace(trace.header, [broken], 1))
    assert not (tmp_path / "n.jsonl").exists()
