"""Scripted experts complete the shipped tasks; the discrete label rule."""

from __future__ import annotations

import pytest

from pyrelrl.robot.experts import DRIVERS, discrete_action, make_driver
from pyrelrl.robot.maps import RobotMap, load_map
from pyrelrl.robot.planner import GridPlanner
from pyrelrl.robot.run import run_task
from pyrelrl.robot.world import World


def _manhattan(t) -> float:
    (ax, ay), (bx, by) = t.start[:2], t.target
    return abs(ax - bx) + abs(ay - by)


def _success_rate(m: RobotMap, driver: str, tasks: list[int]) -> float:
    world, planner = World(m), GridPlanner(m)
    ok = 0
    for i in tasks:
        ctl = make_driver(driver, m, m.tasks[i], seed=i, planner=planner)
        res = run_task(world, m.tasks[i], ctl, seed=i, max_steps=2000)
        ok += res.success
        assert res.reason != "broken"
    return ok / len(tasks)


def test_planner_expert_short_map1_tasks(map1: RobotMap) -> None:
    short = [i for i, t in enumerate(map1.tasks) if _manhattan(t) <= 7.0]
    assert len(short) >= 6
    assert _success_rate(map1, "planner", short) >= 0.9


@pytest.mark.slow
@pytest.mark.parametrize("name", ["map1", "map2", "map3"])
@pytest.mark.parametrize("driver", sorted(DRIVERS))
def test_every_driver_on_every_task(name: str, driver: str) -> None:
    m = load_map(name)
    assert _success_rate(m, driver, list(range(len(m.tasks)))) >= 0.9


def test_expert_run_is_safe_and_scored(map1: RobotMap) -> None:
    i = next(i for i, t in enumerate(map1.tasks) if t.kind == "navigate" and _manhattan(t) > 6)
    task = map1.tasks[i]
    res = run_task(World(map1), task, make_driver("planner", map1, task), seed=0)
    assert res.success and res.reason == "goal" and res.hits == 0
    assert res.path_error is not None and res.path_error < 0.01
    assert res.penalty < 0 and res.time_s == res.steps / 10


@pytest.mark.parametrize(
    "v,w,label",
    [
        (0.4, 0.0, "go_forward"),
        (0.3, 0.2, "go_forward"),
        (0.0, 1.0, "turn_left"),
        (0.1, -0.5, "turn_right"),
        (-0.2, 0.0, "go_back"),
        (-0.1, 0.5, "turn_left"),
        (0.0, 0.0, "go_forward"),
    ],
)
def test_discrete_action_rule(v: float, w: float, label: str) -> None:
    assert discrete_action(v, w) == label
