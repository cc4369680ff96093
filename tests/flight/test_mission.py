"""Mission TOML loading: the shipped missions and every kind of bad input."""

from __future__ import annotations

import itertools
import math
from pathlib import Path

import pytest

from pyrelrl.errors import ConfigError
from pyrelrl.flight.mission import MISSIONS_DIR, Mission, builtin_mission, load_mission

GOOD = """\
name = "t"
window_ft = 100
[start]
altitude_ft = 5000
speed_kt = 180
heading_deg = 450
[[waypoint]]
north_ft = 8000
east_ft = 0
altitude_ft = 5200
"""


def write(tmp_path: Path, text: str) -> Path:
    path = tmp_path / "m.toml"
    path.write_text(text)
    return path


def test_good_mission_loads(tmp_path: Path) -> None:
    m = load_mission(write(tmp_path, GOOD))
    assert m.name == "t"
    assert m.start.heading_deg == 90.0  # normalised into 0..360
    assert m.waypoints[0].north_ft == 8000.0
    assert math.isclose(m.length_ft(), math.hypot(8000, 200))


@pytest.mark.parametrize("name", ["eight_goals", "eight_goals_left", "four_goals"])
def test_shipped_missions(name: str) -> None:
    m = builtin_mission(name)
    assert isinstance(m, Mission)
    assert m.window_ft == 100
    assert len(m.waypoints) == {"eight_goals": 8, "eight_goals_left": 8, "four_goals": 4}[name]
    alts = [m.start.altitude_ft] + [w.altitude_ft for w in m.waypoints]
    assert any(b > a for a, b in itertools.pairwise(alts)) and any(
        b < a for a, b in itertools.pairwise(alts)
    )


def _turns(m: Mission) -> list[float]:
    pts = [(0.0, 0.0)] + [(w.north_ft, w.east_ft) for w in m.waypoints]
    bearings = [
        math.degrees(math.atan2(b[1] - a[1], b[0] - a[0])) for a, b in itertools.pairwise(pts)
    ]
    return [(b - a + 180) % 360 - 180 for a, b in itertools.pairwise(bearings)]


def _long_legs_after_large_turns(m: Mission, least_ft: float) -> bool:
    pts = [(w.north_ft, w.east_ft) for w in m.waypoints]
    return all(
        math.dist(a, b) >= least_ft
        for (a, b), turn in zip(itertools.pairwise(pts), _turns(m), strict=True)
        if abs(turn) > 40
    )


def test_eight_goals_turns_both_ways_with_long_legs(eight_goals: Mission) -> None:
    turns = _turns(eight_goals)
    assert any(t > 20 for t in turns) and any(t < -20 for t in turns)
    assert _long_legs_after_large_turns(eight_goals, 9000)


def test_the_chapter_s_training_mission_turns_only_left_and_table_2_opens_right() -> None:
    # footnote 4: the training mission involved only left turns; Table 2 starts with a right
    left = builtin_mission("eight_goals_left")
    assert all(t < -20 for t in _turns(left))
    assert _long_legs_after_large_turns(left, 10000)
    four = builtin_mission("four_goals")
    first = math.degrees(math.atan2(four.waypoints[0].east_ft, four.waypoints[0].north_ft))
    assert first - four.start.heading_deg > 20  # heading 0, first goal to the right


def test_unknown_shipped_mission() -> None:
    with pytest.raises(ConfigError, match="no shipped mission"):
        builtin_mission("nope")
    assert (MISSIONS_DIR / "eight_goals.toml").is_file()


@pytest.mark.parametrize(
    ("old", "new", "key"),
    [
        ('name = "t"', 'name = "t"\ncolour = "red"', "'colour'"),
        ("speed_kt = 180", "speed_kt = 180\nflaps = 0", "'start.flaps'"),
        ("east_ft = 0", "east_ft = 0\nup_ft = 3", "'waypoint[0].up_ft'"),
        ("window_ft = 100", 'window_ft = "100"', "'window_ft'"),
        ("window_ft = 100", "window_ft = true", "'window_ft'"),
        ("speed_kt = 180", "speed_kt = [180]", "'start.speed_kt'"),
        ("north_ft = 8000", 'north_ft = "8000"', "'waypoint[0].north_ft'"),
        ('name = "t"\n', "", "'name'"),
        ("speed_kt = 180\n", "", "'start.speed_kt'"),
        ("altitude_ft = 5200\n", "", "'waypoint[0].altitude_ft'"),
        ("window_ft = 100", "window_ft = -5", "'window_ft'"),
        ("window_ft = 100", "window_ft = 0", "'window_ft'"),
        ("window_ft = 100", "window_ft = nan", "'window_ft'"),
        ("speed_kt = 180", "speed_kt = 0", "'start.speed_kt'"),
        ("altitude_ft = 5000", "altitude_ft = -1", "'start.altitude_ft'"),
    ],
)
def test_bad_key_names_file_and_key(tmp_path: Path, old: str, new: str, key: str) -> None:
    assert old in GOOD
    path = write(tmp_path, GOOD.replace(old, new, 1))
    with pytest.raises(ConfigError) as info:
        load_mission(path)
    assert key in str(info.value)
    assert info.value.path == str(path)
    assert str(path) in str(info.value)


def test_no_waypoints(tmp_path: Path) -> None:
    text = GOOD[: GOOD.index("[[waypoint]]")]
    with pytest.raises(ConfigError, match="'waypoint'"):
        load_mission(write(tmp_path, text))
    with pytest.raises(ConfigError, match="non-empty"):
        load_mission(write(tmp_path, "waypoint = []\n" + text))


def test_start_must_be_a_table(tmp_path: Path) -> None:
    text = (
        'name = "t"\nwindow_ft = 1\nstart = 3\n[[waypoint]]\nnorth_ft=1\neast_ft=1\naltitude_ft=1\n'
    )
    with pytest.raises(ConfigError, match="'start' must be a table"):
        load_mission(write(tmp_path, text))


def test_invalid_toml_and_missing_file(tmp_path: Path) -> None:
    with pytest.raises(ConfigError, match="invalid TOML") as info:
        load_mission(write(tmp_path, "name = \n"))
    assert info.value.path is not None
    with pytest.raises(ConfigError, match="cannot read"):
        load_mission(tmp_path / "absent.toml")
