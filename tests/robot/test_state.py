"""The robot's state term and relations (domains/robot/rules.pl), the route teacher and the
environment's rewards."""

from __future__ import annotations

import numpy as np
import pytest

from pyrelrl.engine import Var, t
from pyrelrl.learn import Domain
from pyrelrl.robot.env import RobotEnv
from pyrelrl.robot.landmarks import Landmark, Landmarks
from pyrelrl.robot.route import route_action
from pyrelrl.robot.spec import SPEC
from pyrelrl.robot.state import free_ranges, state_term


def lms(doors=(), walls=(), corners=(), obstacles=()) -> Landmarks:
    out = Landmarks()
    out.doors = [Landmark("door", a, d, length=1.0) for a, d in doors]
    out.walls = [Landmark("wall", a, d, length=n) for a, d, n in walls]
    out.corners = [Landmark("corner", a, d) for a, d in corners]
    out.obstacles = [Landmark("obstacle", a, d, "laser") for a, d in obstacles]
    return out


def value(domain: Domain, feature: str, state) -> object:
    res = domain.prolog.query_once(t(feature, state, Var("V")), module=domain.module)
    assert res is not None, feature
    return res["V"]


def test_relations_on_hand_made_landmarks(domain: Domain, snap) -> None:
    s = state_term(
        snap(place="in_door"),
        lms(
            doors=[(-12.57, 1.27), (80.0, 5.0)],
            walls=[(-90.0, 0.8, 5.0), (0.0, 3.0, 1.0)],
            corners=[(170.0, 2.0)],
            obstacles=[(-140.0, 0.2)],
        ),
    )
    assert value(domain, "place", s) == "in_door"
    assert value(domain, "doors_detected", s) == t("pos", "front", "close")
    assert value(domain, "walls_detected", s) == t("wall", "right", "close", "large")
    assert value(domain, "corners_detected", s) == t("pos", "back", "near")
    assert value(domain, "obstacles_detected", s) == t("pos", "back_right", "hit")
    assert value(domain, "goal_position", s) == t("pos", "front", "near")
    assert value(domain, "goal_reached", s) == "false"
    empty = state_term(snap(goal=(0.0, 0.4)), lms())
    for f in ("doors_detected", "walls_detected", "corners_detected", "obstacles_detected"):
        assert value(domain, f, empty) == "none"
    assert value(domain, "goal_reached", empty) == "true"
    follow = state_term(snap(leader=(5.0, 1.5, True)), lms())
    assert value(domain, "goal_reached", follow) == "true"
    assert value(domain, "leader_gap", follow) == "far"


SECTORS = [
    (0.0, "front"),
    (22.49, "front"),
    (22.5, "front_left"),
    (-22.5, "front"),
    (-22.51, "front_right"),
    (67.5, "left"),
    (112.5, "back_left"),
    (157.5, "back"),
    (-157.5, "back_right"),
    (-157.51, "back"),
    (180.0, "back"),
    (-112.5, "right"),
    (-67.5, "front_right"),
    (-67.51, "right"),
    (359.0, "front"),
]
BANDS = [
    (0.0, "hit"),
    (0.299, "hit"),
    (0.3, "close"),
    (1.499, "close"),
    (1.5, "near"),
    (3.999, "near"),
    (4.0, "far"),
    (7.9, "far"),
]


def test_sector_and_band_edges(domain: Domain, snap) -> None:
    for a, sector in SECTORS:
        r = domain.prolog.query_once(t("orientation", a, Var("S")), module=domain.module)
        assert r["S"] == sector, (a, r["S"], sector)
    for d, band in BANDS:
        r = domain.prolog.query_once(t("distance_band", d, Var("B")), module=domain.module)
        assert r["B"] == band, (d, r["B"])
    for n, size in [(0.15, "small"), (1.49, "small"), (1.5, "medium"), (4.0, "large")]:
        r = domain.prolog.query_once(t("wall_size", n, Var("S")), module=domain.module)
        assert r["S"] == size
    for f, free, want in [
        (0.44, (0.44, 1, 1), "blocked"),
        (0.45, (0.45, 1, 1), "tight"),
        (0.9, (0.9, 1, 1), "open"),
    ]:
        assert value(domain, "free_ahead", state_term(snap(free=free), lms())) == want, f
    for a, want in [
        (7.9, "ahead"),
        (8.0, "slight_left"),
        (-8.01, "slight_right"),
        (22.5, "off"),
        (-22.5, "slight_right"),
    ]:
        assert value(domain, "route_heading", state_term(snap(route=(a, 0.6)), lms())) == want


@pytest.mark.parametrize("kind", ["navigate", "follow", "chapter_navigate", "chapter_follow"])
def test_exactly_one_value_per_feature(domain: Domain, kind: str) -> None:
    states = SPEC.sample_states(kind, 60, seed=3)
    names = {str(a.name) for a in domain.rstate(kind, states[0])}
    assert names == set(domain.features(kind))
    for s in states:
        assert len(domain.rstate(kind, s)) == len(names)  # rstate/4 raises otherwise


def test_free_ranges_lane() -> None:
    laser = np.full(181, 8.0)
    laser[90] = 1.0  # straight ahead
    ahead, left, right = free_ranges(laser)
    assert ahead == pytest.approx(1.0)
    assert left == right == 3.0


def test_blocked_lane_teacher(snap) -> None:
    ahead = snap(route=(0.0, 0.6), free=(3.0, 1.0, 1.0))
    assert route_action(ahead) == "go_forward"
    # blocked: turn in place, towards the route point outside the front sector ...
    assert route_action(snap(route=(40.0, 0.6), free=(0.3, 1.0, 1.0))) == "turn_left"
    assert route_action(snap(route=(-40.0, 0.6), free=(0.3, 1.0, 1.0))) == "turn_right"
    assert route_action(snap(route=(-22.51, 0.6), free=(0.44, 1.0, 1.0))) == "turn_right"
    # ... otherwise away from the nearer side
    assert route_action(snap(route=(5.0, 0.6), free=(0.3, 0.4, 1.0))) == "turn_right"
    assert route_action(snap(route=(-5.0, 0.6), free=(0.3, 1.0, 0.4))) == "turn_left"
    # the leader too close still means backing off
    near = snap(route=(0.0, 0.6), free=(0.3, 1.0, 1.0), leader=(0.0, 0.5, False))
    assert route_action(near) == "go_back"
    assert route_action(snap(route=(0.0, 0.6), free=(0.45, 1.0, 1.0))) == "go_forward"


def test_env_rewards_and_end(map1) -> None:
    env = RobotEnv(map1, "navigate", max_steps=5)
    s, info = env.reset(seed=0)
    assert s.name == "robot" and info["task"] == 0
    total, done = 0.0, False
    for _ in range(5):
        s, r, te, tr, info = env.step({"navigate": "turn_left"})
        total += r
        done = te or tr
    assert done and info["reason"] == "timeout" and total < 0


def test_env_starts_the_task_it_is_given(map1) -> None:
    env = RobotEnv(map1, "navigate", max_steps=5)
    ids = env.task_ids
    assert env.reset(seed=0)[1]["task"] == ids[0]
    assert env.reset(seed=0, options={"start": ids[3]})[1]["task"] == ids[3]
    follow = next(i for i, task in enumerate(map1.tasks) if task.kind == "follow")
    with pytest.raises(ValueError, match="not one of"):
        env.reset(seed=0, options={"start": follow})
