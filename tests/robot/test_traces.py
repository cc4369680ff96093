"""Trace round trip, malformed traces and determinism."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from pyrelrl.errors import TraceError
from pyrelrl.robot.maps import RobotMap
from pyrelrl.robot.traces import read_trace, record_task


@pytest.fixture(scope="module")
def recorded(tmp_path_factory: pytest.TempPathFactory, map1: RobotMap):
    i = next(i for i, t in enumerate(map1.tasks) if t.kind == "follow")
    p = tmp_path_factory.mktemp("tr") / "a.jsonl"
    trace, res = record_task(map1, i, "planner_noisy", seed=3, out=p)
    return p, trace, res, i


def test_round_trip(recorded) -> None:
    p, trace, res, i = recorded
    back = read_trace(p)
    assert (back.map, back.task_index, back.kind, back.driver, back.seed, back.control_hz) == (
        "map1",
        i,
        "follow",
        "planner_noisy",
        3,
        10,
    )
    assert len(back.steps) == len(trace.steps) == res.steps
    assert back.summary is not None and back.summary["success"] == res.success
    a, b = trace.steps[7], back.steps[7]
    assert np.allclose(a.laser, b.laser, atol=5e-4) and np.allclose(a.pose, b.pose, atol=1e-4)
    assert a.action == b.action and a.place == b.place
    assert len(a.landmarks.all()) == len(b.landmarks.all())
    assert set(b.features) == {"free_ahead", "leader_angle", "leader_distance"}
    assert {s.action for s in back.steps} <= {"go_forward", "go_back", "turn_left", "turn_right"}


def test_recording_is_deterministic(recorded, map1: RobotMap, tmp_path: Path) -> None:
    p, _, _, i = recorded
    q = tmp_path / "b.jsonl"
    record_task(map1, i, "planner_noisy", seed=3, out=q)
    assert p.read_bytes() == q.read_bytes()
    r = tmp_path / "c.jsonl"
    record_task(map1, i, "planner_noisy", seed=4, out=r)
    assert p.read_bytes() != r.read_bytes()


def _corrupt(src: Path, dst: Path, line: int, edit) -> Path:
    lines = src.read_text().splitlines()
    lines[line - 1] = edit(lines[line - 1])
    dst.write_text("\n".join(lines) + "\n")
    return dst


def _set(key, value):
    def edit(text: str) -> str:
        d = json.loads(text)
        d[key] = value
        return json.dumps(d)

    return edit


def _drop(key):
    def edit(text: str) -> str:
        d = json.loads(text)
        del d[key]
        return json.dumps(d)

    return edit


@pytest.mark.parametrize(
    "line,edit,fragment",
    [
        (5, lambda t: t[: len(t) // 2], "truncated"),
        (4, _drop("laser"), "missing field 'laser'"),
        (6, _drop("action"), "missing field 'action'"),
        (3, _set("v", "fast"), "field 'v'"),
        (3, _set("pose", [1.0, 2.0]), "field 'pose'"),
        (3, lambda t: t.replace('"omega": ', '"omega": NaN, "x": '), "NaN"),
        (7, _set("action", "jump"), "unknown action 'jump'"),
        (2, _set("place", "in_lift"), "unknown place"),
        (1, _set("format", "other"), "header"),
        (1, _drop("seed"), "missing field 'seed'"),
    ],
)
def test_malformed_traces_name_the_line(recorded, tmp_path: Path, line, edit, fragment) -> None:
    bad = _corrupt(recorded[0], tmp_path / "bad.jsonl", line, edit)
    with pytest.raises(TraceError) as e:
        read_trace(bad)
    assert fragment in str(e.value)
    assert e.value.line == line and e.value.path == str(bad)


def test_landmark_values_are_checked(recorded, tmp_path: Path) -> None:
    def edit(t: str) -> str:
        d = json.loads(t)
        d["landmarks"] = [{"kind": "door", "angle": None}]
        return json.dumps(d)

    with pytest.raises(TraceError, match="angle") as e:
        read_trace(_corrupt(recorded[0], tmp_path / "bad.jsonl", 9, edit))
    assert e.value.line == 9


def test_the_erratic_driver_is_a_poorer_expert(map1: RobotMap) -> None:
    """The mixed-quality experiments' poor expert: on the same navigate task it turns where
    the planner drives on, and takes longer to reach the goal."""
    i = next(i for i, t in enumerate(map1.tasks) if t.kind == "navigate")
    good, good_res = record_task(map1, i, "planner", seed=1)
    poor, poor_res = record_task(map1, i, "planner_erratic", seed=1)

    def turns(trace) -> float:
        return sum(s.action.startswith("turn") for s in trace.steps) / len(trace.steps)

    assert turns(poor) > turns(good) + 0.2
    assert poor_res.steps > good_res.steps
