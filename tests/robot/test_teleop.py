"""Driving the robot by hand (pygame-ce, headless SDL): the trace format of the experts."""

from __future__ import annotations

import pytest

from pyrelrl.robot.maps import RobotMap
from pyrelrl.robot.teleop import BACK_MPS, FORWARD_MPS, TURN_RADPS, axes_to_command, keys_to_command
from pyrelrl.robot.traces import read_trace, record_task
from pyrelrl.robot.world import OMEGA_MAX, V_MAX


def test_keys_and_axes_map_to_commands() -> None:
    assert keys_to_command(True, False, False, False) == (FORWARD_MPS, 0.0)
    assert keys_to_command(False, True, False, True) == (-BACK_MPS, -TURN_RADPS)
    assert keys_to_command(True, True, True, True) == (FORWARD_MPS - BACK_MPS, 0.0)
    assert axes_to_command(0.02, -0.05) == (0.0, 0.0)  # dead zone
    assert axes_to_command(-1.0, -1.0) == (V_MAX, OMEGA_MAX)  # forward and left
    assert axes_to_command(3.0, 2.0) == (-V_MAX, -OMEGA_MAX)


def test_drive_by_hand_records_a_trace(map1: RobotMap, monkeypatch, tmp_path) -> None:
    monkeypatch.setenv("SDL_VIDEODRIVER", "dummy")
    monkeypatch.setenv("SDL_AUDIODRIVER", "dummy")
    pytest.importorskip("pygame")
    from pyrelrl.robot.teleop import HandDriver

    def hold_up_then_escape(d: HandDriver) -> None:
        seen.append(1)
        d.v, d.omega = keys_to_command(True, False, len(seen) > 10, False)
        d.quit = len(seen) > 20

    seen: list[int] = []
    driver = HandDriver(map1, realtime=False, on_frame=hold_up_then_escape)
    index = next(i for i, tk in enumerate(map1.tasks) if tk.kind == "navigate")
    try:
        trace, res = record_task(
            map1, index, driver.name, out=tmp_path / "navigate_hand_00.jsonl", controller=driver
        )
    finally:
        driver.close()
    assert res.reason == "ended" and not res.success and len(trace.steps) == 20
    assert trace.driver == "human-keyboard"
    assert {s.action for s in trace.steps[:10]} == {"go_forward"}
    assert trace.steps[15].omega == pytest.approx(TURN_RADPS)
    back = read_trace(tmp_path / "navigate_hand_00.jsonl")
    assert len(back.steps) == 20 and back.steps[0].v == pytest.approx(FORWARD_MPS)
