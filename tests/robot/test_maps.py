"""Map loading and strict validation."""

from __future__ import annotations

import itertools
from pathlib import Path

import pytest

from pyrelrl.errors import ConfigError
from pyrelrl.robot.maps import load_map
from pyrelrl.robot.planner import GridPlanner

GOOD = """
name = "t"
size_m = [6.0, 4.0]
walls = [[0.0, 0.0, 6.0, 0.0], [0.0, 4.0, 6.0, 4.0], [0.0, 0.0, 0.0, 4.0], [6.0, 0.0, 6.0, 4.0],
         [3.0, 0.0, 3.0, 1.5], [3.0, 2.6, 3.0, 4.0]]
obstacles = [[1.5, 3.0, 0.3]]
[[task]]
kind = "navigate"
start = [1.0, 1.0, 0.0]
goal = [5.0, 3.0]
[[task]]
kind = "follow"
start = [1.0, 2.0, 0.0]
leader = [[2.0, 2.0], [4.5, 2.0]]
"""


def write(tmp_path: Path, text: str) -> Path:
    p = tmp_path / "m.toml"
    p.write_text(text)
    return p


def test_good_map_loads(tmp_path: Path) -> None:
    m = load_map(write(tmp_path, GOOD))
    assert m.size == (6.0, 4.0) and m.walls.shape == (6, 4) and m.obstacles.shape == (1, 3)
    assert [t.kind for t in m.tasks] == ["navigate", "follow"]
    assert m.tasks[1].target == (4.5, 2.0)


@pytest.mark.parametrize(
    "old,new,fragment",
    [
        ('name = "t"', 'name = "t"\ncolour = "red"', "unknown key 'colour'"),
        ("size_m = [6.0, 4.0]", 'size_m = ["6", 4.0]', "size_m"),
        ("size_m = [6.0, 4.0]", "size_m = [6.0]", "size_m"),
        ('kind = "navigate"', 'kind = "fly"', "task[0]: kind"),
        ("goal = [5.0, 3.0]", "", "task[0]: missing key 'goal'"),
        ("start = [1.0, 1.0, 0.0]", "start = [1.0, 1.0]", "task[0].start"),
        ("start = [1.0, 1.0, 0.0]", "start = [3.0, 1.0, 0.0]", "task[0].start"),  # in a wall
        ("start = [1.0, 1.0, 0.0]", "start = [1.5, 2.9, 0.0]", "task[0].start"),  # obstacle
        ("start = [1.0, 1.0, 0.0]", "start = [7.0, 1.0, 0.0]", "outside the map"),
        ("goal = [5.0, 3.0]", "goal = [3.02, 3.0]", "task[0].goal"),
        ("leader = [[2.0, 2.0], [4.5, 2.0]]", "", "task[1]: missing key 'leader'"),
        ("leader = [[2.0, 2.0], [4.5, 2.0]]", "leader = [[2.0, 2.0]]", "at least 2"),
        ("leader = [[2.0, 2.0], [4.5, 2.0]]", "leader = [[2.0, 2.0], [3.0, 1.0]]", "leader[1]"),
        ('kind = "navigate"', 'kind = "navigate"\nspeed = 2', "task[0]: unknown key 'speed'"),
        ("walls = [", "walls = 3\nxwalls = [", "walls"),
        ('name = "t"', "name = 5", "name"),
    ],
)
def test_bad_maps_name_file_and_key(tmp_path: Path, old: str, new: str, fragment: str) -> None:
    assert old in GOOD
    p = write(tmp_path, GOOD.replace(old, new, 1))
    with pytest.raises(ConfigError) as e:
        load_map(p)
    assert fragment in str(e.value)
    assert e.value.path == str(p)


def test_syntax_error_and_missing_file(tmp_path: Path) -> None:
    with pytest.raises(ConfigError, match="TOML"):
        load_map(write(tmp_path, GOOD + "\n[[task]\n"))
    with pytest.raises(ConfigError, match="cannot read"):
        load_map(tmp_path / "nope.toml")


def test_bad_region(tmp_path: Path) -> None:
    bad = GOOD + '\n[[region]]\nkind = "in_lift"\nrect = [0.0, 0.0, 1.0, 1.0]\n'
    with pytest.raises(ConfigError, match=r"region\[0\]: kind"):
        load_map(write(tmp_path, bad))
    bad = GOOD + '\n[[region]]\nkind = "in_room"\nrect = [1.0, 0.0, 0.0, 1.0]\n'
    with pytest.raises(ConfigError, match=r"region\[0\]: rect"):
        load_map(write(tmp_path, bad))


@pytest.mark.parametrize("name,size", [("map1", (15, 8)), ("map2", (20, 14)), ("map3", (8, 8))])
def test_shipped_maps(name: str, size: tuple[float, float]) -> None:
    m = load_map(name)
    assert m.size == size
    kinds = [t.kind for t in m.tasks]
    assert kinds.count("navigate") >= 10 and kinds.count("follow") >= 10
    assert {r.kind for r in m.regions} == {"in_room", "in_door", "in_corridor", "in_intersection"}
    manhattan = [
        abs(t.start[0] - t.target[0]) + abs(t.start[1] - t.target[1])
        for t in m.tasks
        if t.kind == "navigate"
    ]
    assert min(manhattan) < 2.5 and max(manhattan) > (9.0 if name == "map3" else 15.0)
    # every task is feasible for the planner (goal, or every leg of the leader's path)
    planner = GridPlanner(m)
    for i, t in enumerate(m.tasks):
        pts = [t.start[:2], t.goal] if t.kind == "navigate" else [t.start[:2], *t.leader]
        for a, b in itertools.pairwise(pts):
            assert planner.plan(a, b) is not None, (name, i, a, b)


def test_toml_syntax_error_names_the_line(tmp_path):
    bad = tmp_path / "broken.toml"
    bad.write_text('name = "m"\nsize_m = = [15.0, 8.0]\n')
    with pytest.raises(ConfigError) as info:
        load_map(bad)
    assert info.value.line == 2 and str(info.value).startswith(f"{bad}:2:")


def test_leader_route_score_drives_the_route_at_the_leaders_pace(tmp_path: Path) -> None:
    from pyrelrl.robot.run import leader_route_score

    m = load_map(write(tmp_path, GOOD))
    penalty, time_s = leader_route_score(m, m.tasks[1])
    assert time_s == pytest.approx(2.5 / 0.3, abs=0.1)  # 2.5 m at 0.3 m/s, 10 samples per s
    steps = round(time_s * 10)
    # 1.95 m from the long walls (-1 a step), within 1 m of the door posts near x = 3 (-3).
    assert -3 * steps < penalty < -steps
