"""Registers of the continuous modes: LWR regression, per-metre weights, the lwr.json file;
the chapter's triangulated corrections and triangulation.json."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from pyrelrl.engine import Term
from pyrelrl.errors import ConfigError
from pyrelrl.learn import Domain, LWRDatabase
from pyrelrl.robot.lwr import (
    ANCHORS,
    LWR_FEATURES,
    LWR_SCALE,
    TRIANGULATION_FILE,
    anchors,
    build_lwr,
    build_triangulation,
    lwr_key,
    metres_per_step,
    read_lwr,
    read_triangulation,
    triangulation_to_json,
)
from pyrelrl.robot.recording import trace_states
from pyrelrl.robot.traces import record_task
from pyrelrl.robot.world import DISCRETE_COMMANDS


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


def test_lwr_features_are_the_experts_inputs(snap) -> None:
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


def test_build_lwr_weighs_registers_per_metre(domain: Domain, map1) -> None:
    d = domain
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


def test_registers_of_old_lwr_features_are_refused(tmp_path: Path) -> None:
    assert read_lwr(tmp_path) is None  # a policy without registers: discrete mode only
    old = ["route_angle", "route_dist", "free_ahead", "free_left", "free_right", "gap"]
    lwr = {"features": old, "scale": [1.0] * 6, "registers": []}
    (tmp_path / "lwr.json").write_text(json.dumps(lwr))
    with pytest.raises(ConfigError, match="train the policy again"):
        read_lwr(tmp_path)
    (tmp_path / "lwr.json").write_text(json.dumps({"scale": [1.0] * 6, "registers": []}))
    with pytest.raises(ConfigError, match="6 scales"):
        read_lwr(tmp_path)


def test_anchors_are_the_goal_and_the_nearest_landmark_of_each_type() -> None:
    term = Term(
        "robot",
        "in_corridor",
        Term("goal", 0.0, 2.0),
        Term("route", 0.0, 0.6),
        "none",
        Term("free", 3.0, 1.0, 1.0),
        [Term("door", 0.0, 3.0), Term("door", 90.0, 1.0)],
        [],
        [Term("corner", 180.0, 1.5)],
        [],
    )
    a = anchors(term)
    assert ANCHORS == ("goal", "door", "wall", "corner", "obstacle")
    assert a[0] == pytest.approx([2.0, 0.0])
    assert a[1] == pytest.approx([0.0, 1.0], abs=1e-12)  # the nearer door, to the left
    assert np.isnan(a[2]).all() and np.isnan(a[4]).all()
    assert a[3] == pytest.approx([-1.5, 0.0], abs=1e-12)


def test_triangulation_registers_hold_what_the_expert_added(domain: Domain, map1, tmp_path) -> None:
    trace, _ = record_task(map1, 2, "planner", seed=0, max_steps=50)
    states = trace_states(trace, map1, trace.driver)
    db = build_triangulation(domain, [states], "navigate")
    assert len(db) == len(trace.steps)
    # Each register: the expert's command minus its discrete action's command.
    st, term = trace.steps[10], states.terms[10]
    rs = domain.rstate("navigate", term)
    base = DISCRETE_COMMANDS[st.action]
    corr = [
        c
        for a, c in zip(db._a[rs], db._c[rs], strict=True)
        if np.allclose(a, anchors(term), equal_nan=True)
    ]
    assert corr and corr[0] == pytest.approx([st.v - base[0], st.omega - base[1]])
    # At a register's own place its correction dominates; the file keeps the same answers.
    (tmp_path / TRIANGULATION_FILE).write_text(json.dumps(triangulation_to_json(db)))
    back = read_triangulation(tmp_path)
    assert back is not None and len(back) == len(db)
    got = back.correction(rs, anchors(term))
    assert got == pytest.approx(db.correction(rs, anchors(term)), abs=1e-5)


def test_bad_triangulation_files_name_the_file(tmp_path: Path) -> None:
    assert read_triangulation(tmp_path) is None
    path = tmp_path / TRIANGULATION_FILE
    path.write_text(json.dumps({"anchors": ["goal"], "bandwidth": 1.0, "registers": []}))
    with pytest.raises(ConfigError, match="train the policy again") as e:
        read_triangulation(tmp_path)
    assert str(path) in str(e.value)
    path.write_text('{"anchors": ')
    with pytest.raises(ConfigError, match="bad triangulation register file"):
        read_triangulation(tmp_path)
