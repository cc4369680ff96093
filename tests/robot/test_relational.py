"""Relations of domains/robot/rules.pl, the state term, BC, teacher, LWR, eval JSON, train +
resume."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from pyrelrl.engine import Var, t
from pyrelrl.learn import Domain, LWRDatabase, clone
from pyrelrl.robot.landmarks import Landmark, Landmarks
from pyrelrl.robot.relational import (
    LWR_FEATURES,
    LWR_SCALE,
    RobotEnv,
    Snapshot,
    build_lwr,
    frames,
    free_ranges,
    lwr_key,
    metres_per_step,
    route_action,
    rules_path,
    sample_states,
    state_term,
    trace_states,
)


def snap(**kw) -> Snapshot:
    base = dict(
        place="in_corridor", goal=(10.0, 2.0), route=(0.0, 0.6), leader=None, free=(3.0, 1.0, 1.0)
    )
    base.update(kw)
    return Snapshot(**base)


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


@pytest.fixture
def domain(prolog) -> Domain:
    return Domain(rules_path(), prolog=prolog)


def test_relations_on_hand_made_landmarks(domain: Domain) -> None:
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


def test_sector_and_band_edges(domain: Domain) -> None:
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
    states = sample_states(kind, 60, seed=3)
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


def test_bc_from_short_trace(prolog, map1, tmp_path: Path) -> None:
    from pyrelrl.robot.traces import record_task

    trace, res = record_task(map1, 0, "planner", seed=0, max_steps=40)
    d = Domain(rules_path(), prolog=prolog, learned=tmp_path / "learned.pl")
    ts = trace_states(trace, map1, "short")
    rep = clone(d, frames([ts], "navigate"))
    assert rep.frames == len(trace.steps) > 0
    assert rep.induced["navigate"] >= 1
    assert len(d.r_action_ids("navigate")) == rep.induced["navigate"]
    text = (tmp_path / "learned.pl").read_text()
    assert "r_action(" in text and "short frame 0" in text
    for f in frames([ts], "navigate"):
        assert d.covering("navigate", f.state, f.actions["navigate"]) is not None


def test_lwr_command_on_hand_made_registers() -> None:
    rs = ("r",)
    db = LWRDatabase(LWR_SCALE)
    key = lwr_key(rs, "go_forward")
    db.add(key, [0, 0.6, 0], [0.4, 0.0])
    db.add(key, [20, 0.6, 0], [0.3, 0.5])
    near0 = db.predict(key, [1, 0.6, 0])
    assert near0 is not None and near0[0] > 0.38 and near0[1] < 0.1
    mid = db.predict(key, [10, 0.6, 0])
    assert mid == pytest.approx([0.35, 0.25], abs=1e-6)
    assert db.predict(lwr_key(rs, "turn_left"), [0, 0.6, 0]) is None


def test_lwr_features_are_the_experts_inputs() -> None:
    s = snap(route=(12.0, 0.6), free=(0.5, 0.4, 2.0), leader=(3.0, 1.2, False))
    assert len(LWR_FEATURES) == len(LWR_SCALE) == 3
    assert s.lwr_features() == [12.0, 0.6, 1.2]
    assert snap(route=(-5.0, 0.6)).lwr_features() == [-5.0, 0.6, 0.0]


def test_weighted_lwr() -> None:
    rng = np.random.default_rng(0)
    key = ("r",)  # r-states are tuples (JSON keeps them as lists of terms)
    xs = rng.uniform([-40, 0.4, 0], [40, 0.8, 2], size=(30, 3))
    ys = np.column_stack([0.4 - 0.002 * np.abs(xs[:, 0]), 0.02 * xs[:, 0]])
    plain, unit, heavy = LWRDatabase(LWR_SCALE), LWRDatabase(LWR_SCALE), LWRDatabase(LWR_SCALE)
    for i, (x, y) in enumerate(zip(xs, ys, strict=True)):
        plain.add(key, x, y)
        unit.add(key, x, y, 3.0)  # the same prior everywhere changes nothing
        heavy.add(key, x, y, 5.0 if i == 0 else 1.0)
    for q in ([0, 0.6, 1], [25, 0.5, 0.2]):
        assert unit.predict(key, q) == pytest.approx(plain.predict(key, q), abs=1e-9)
    # a heavy register pulls the mean towards its own command
    mean_u = LWRDatabase(LWR_SCALE, linear=False)
    mean_h = LWRDatabase(LWR_SCALE, linear=False)
    for i, (x, y) in enumerate(zip(xs, ys, strict=True)):
        mean_u.add(key, x, y)
        mean_h.add(key, x, y, 5.0 if i == 0 else 1.0)
    q = xs[0] + [3.0, 0.0, 0.0]
    du = abs(mean_u.predict(key, q)[1] - ys[0][1])
    dh = abs(mean_h.predict(key, q)[1] - ys[0][1])
    assert dh < du
    back = LWRDatabase.from_json(heavy.to_json(), LWR_SCALE)
    assert back.predict(key, q) == pytest.approx(heavy.predict(key, q), abs=1e-9)
    assert LWRDatabase.from_json(plain.to_json(), LWR_SCALE).predict(key, q) == pytest.approx(
        plain.predict(key, q), abs=1e-9
    )
    with pytest.raises(ValueError, match="weight"):
        heavy.add(key, xs[0], ys[0], 0.0)


def test_build_lwr_weighs_registers_per_metre(prolog, map1) -> None:
    from pyrelrl.robot.traces import record_task

    d = Domain(rules_path(), prolog=prolog)
    slow, _ = record_task(map1, 2, "planner_slow", seed=0, max_steps=60)
    fast, _ = record_task(map1, 2, "planner_fast", seed=0, max_steps=60)
    states = [trace_states(tr, map1, tr.driver) for tr in (slow, fast)]
    db = build_lwr(d, states, "navigate")
    assert len(db) == len(slow.steps) + len(fast.steps)
    ws = {round(w, 9) for v in db._w.values() for w in v}
    assert len(ws) == 2  # one weight per trace
    ps, pf = metres_per_step(slow), metres_per_step(fast)
    assert 0 < ps < pf
    assert sorted(ws) == pytest.approx([2 * ps / (ps + pf), 2 * pf / (ps + pf)], rel=1e-6)
    # speed_power 3: the same per-trace weights cubed, so the fast trace counts far more.
    cubed = build_lwr(d, states, "navigate", speed_power=3.0)
    ws3 = sorted({round(w, 9) for v in cubed._w.values() for w in v})
    assert ws3 == pytest.approx([w**3 for w in sorted(ws)], rel=1e-6)
    with pytest.raises(ValueError, match="speed_power"):
        build_lwr(d, states, "navigate", speed_power=-1.0)


def test_blocked_lane_teacher() -> None:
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


def test_policy_with_old_lwr_features_is_refused(tmp_path: Path) -> None:
    from pyrelrl.errors import ConfigError
    from pyrelrl.robot.pipeline import load_policy, shipped_policy

    src = shipped_policy("navigate")
    for name in ("learned.pl", "qtable.json", "training.json"):
        (tmp_path / name).write_bytes((src / name).read_bytes())
    old = ["route_angle", "route_dist", "free_ahead", "free_left", "free_right", "gap"]
    lwr = {"features": old, "scale": [1.0] * 6, "registers": []}
    (tmp_path / "lwr.json").write_text(json.dumps(lwr))
    with pytest.raises(ConfigError, match="train the policy again"):
        load_policy(tmp_path)
    (tmp_path / "lwr.json").write_text(json.dumps({"scale": [1.0] * 6, "registers": []}))
    with pytest.raises(ConfigError, match="6 scales"):
        load_policy(tmp_path)


def test_env_rewards_and_end(prolog, map1) -> None:
    Domain(rules_path(), prolog=prolog)
    env = RobotEnv(map1, "navigate", max_steps=5)
    s, info = env.reset(seed=0)
    assert s.name == "robot" and info["task"] == 0
    total, done = 0.0, False
    for _ in range(5):
        s, r, te, tr, info = env.step({"navigate": "turn_left"})
        total += r
        done = te or tr
    assert done and info["reason"] == "timeout" and total < 0


def test_eval_json_fields(tmp_path: Path) -> None:
    from pyrelrl.cli import main

    out = tmp_path / "eval.json"
    rc = main(
        [
            "robot",
            "eval",
            "--map",
            "map3",
            "--task",
            "navigate",
            "--mode",
            "continuous",
            "--tasks",
            "0",
            "--max-steps",
            "60",
            "--json",
            str(out),
        ]
    )
    assert rc == 0
    data = json.loads(out.read_text())
    for k in (
        "map",
        "task",
        "mode",
        "runs",
        "success_rate",
        "path_error",
        "proximity_penalty",
        "time_s",
        "per_task",
    ):
        assert k in data
    assert data["map"] == "map3" and data["runs"] == 1
    row = data["per_task"][0]
    for k in ("success", "path_error", "proximity_penalty", "time_s"):
        assert k in row


def test_train_resume_equals_uninterrupted(map1, tmp_path: Path) -> None:
    from pyrelrl.robot.pipeline import record_traces, train_policy

    traces = record_traces(map1, "navigate", n=2)
    for tr in traces:
        tr.steps = tr.steps[:40]
    kw = dict(traces=traces, progress=False, checkpoint_every=1, seed=5)
    train_policy(map1, "navigate", tmp_path / "full", episodes=2, **kw)
    train_policy(map1, "navigate", tmp_path / "part", episodes=1, **kw)
    train_policy(map1, "navigate", tmp_path / "part", episodes=2, resume=True, **kw)
    full = json.loads((tmp_path / "full" / "qtable.json").read_text())
    part = json.loads((tmp_path / "part" / "qtable.json").read_text())
    assert full == part
    # Killed during its first checkpoint write: only a temporary file; --resume starts over.
    stray = tmp_path / "stray" / "checkpoints"
    stray.mkdir(parents=True)
    (stray / ".checkpoint.json.1234.tmp").write_text('{"trunc')
    train_policy(map1, "navigate", tmp_path / "stray", episodes=2, resume=True, **kw)
    assert json.loads((tmp_path / "stray" / "qtable.json").read_text()) == full
    assert (tmp_path / "stray" / "learned.pl").read_text() == (
        tmp_path / "full" / "learned.pl"
    ).read_text()


@pytest.mark.slow
@pytest.mark.parametrize("kind", ["navigate", "follow"])
@pytest.mark.parametrize("map_name", ["map2", "map3"])
def test_shipped_policies_transfer(kind: str, map_name: str) -> None:
    from pyrelrl.robot.maps import load_map
    from pyrelrl.robot.pipeline import evaluate, load_policy, shipped_policy

    pol = load_policy(shipped_policy(kind), kind)
    m = load_map(map_name)
    disc = evaluate(pol, m, "discrete")
    cont = evaluate(pol, m, "continuous")
    # issue 5: >= 95% in both modes on the maps not trained on, continuous faster
    assert disc["success_rate"] >= 0.95
    assert cont["success_rate"] >= 0.95
    assert cont["path_error"] < disc["path_error"]
    assert cont["proximity_penalty"] > disc["proximity_penalty"]
    assert cont["time_s"] < disc["time_s"]
