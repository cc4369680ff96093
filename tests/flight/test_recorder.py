"""The pygame-ce recorder, headless (SDL dummy drivers); skipped without pygame-ce."""

from __future__ import annotations

import pytest

from pyrelrl.flight.mission import parse_mission
from pyrelrl.flight.traces import read_trace, write_trace

MISSION = {
    "name": "short",
    "window_ft": 100,
    "start": {"altitude_ft": 5000, "speed_kt": 180, "heading_deg": 0},
    "waypoint": [{"north_ft": 4000, "east_ft": 0, "altitude_ft": 5000}],
}


def test_record_by_hand_headless(monkeypatch, tmp_path) -> None:
    monkeypatch.setenv("SDL_VIDEODRIVER", "dummy")
    monkeypatch.setenv("SDL_AUDIODRIVER", "dummy")
    pytest.importorskip("pygame")
    from pyrelrl.flight.recorder import record_by_hand

    def push_right(stick) -> None:
        if len(seen) < 5:
            stick.x += 0.02  # what holding the right arrow does, twice as fast
        seen.append(stick.x)

    seen: list[float] = []
    trace = record_by_hand(
        parse_mission(MISSION, "m.toml"), realtime=False, max_steps=30, on_frame=push_right
    )
    assert len(trace.frames) == 30 and trace.header.pilot == "human-keyboard"
    assert trace.frames[4].stick_x == pytest.approx(0.1)
    assert trace.frames[0].stick_y == pytest.approx(0.25)
    write_trace(tmp_path / "hand.jsonl", trace)
    assert len(read_trace(tmp_path / "hand.jsonl").frames) == 30
