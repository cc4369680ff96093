"""The raw twins: primitive observations and actions over the domains' own simulators, with
the rewards of the relational views (checked by replaying the same play through both)."""

from __future__ import annotations

import numpy as np
import pytest

gymnasium = pytest.importorskip("gymnasium")

import pyrelrl.envs  # noqa: E402, F401
from pyrelrl.blocks.env import BlocksEnv  # noqa: E402
from pyrelrl.blocks.experts import expert_choice  # noqa: E402
from pyrelrl.engine import Term  # noqa: E402
from pyrelrl.envs.raw_krk import all_moves  # noqa: E402
from pyrelrl.krk.board import Board  # noqa: E402
from pyrelrl.krk.relational import move_term  # noqa: E402


def test_krk_raw_index_covers_every_legal_move_and_pays_the_relational_rewards():
    raw = gymnasium.make("pyrelrl/KRKRaw-v0", size=6).unwrapped
    moves = all_moves(6)
    assert len(set(moves)) == len(moves) == raw.action_space.n
    twin = gymnasium.make("pyrelrl/KRK-v0", size=6).unwrapped
    board = Board.of(6)
    tb = raw.env.tb
    for seed in range(3):
        obs, info = raw.reset(seed=seed)
        twin.reset(seed=seed)
        pos = raw.env.game.position
        assert twin.env.game.position == pos  # the same start for the same seed
        assert obs.tolist() == [*pos.wk, *pos.wr, *pos.bk]
        done = False
        while not done:
            legal = board.white_moves(raw.env.game.position)
            assert {raw.moves[i] for i in np.flatnonzero(info["action_mask"])} == set(legal)
            move = tb.best_white_moves(raw.env.game.position)[0]
            obs, r, term, trunc, info = raw.step(raw.moves.index(move))
            _, r2, term2, trunc2, info2 = twin.env.step({"krk": move_term(move)})
            assert (r, term, trunc) == (r2, term2, trunc2)
            done = term or trunc
        assert info["mate"] and info2["mate"]
    twin.close()


def test_blocks_raw_pads_to_its_slots_and_pays_the_simulators_rewards():
    raw = gymnasium.make("pyrelrl/BlocksRaw-v0", blocks=4, slots=6).unwrapped
    assert raw.action_space.n == 6 * 7
    obs, info = raw.reset(seed=2)
    assert obs[4:].tolist() == [7, 7]  # blocks 5 and 6 do not exist in a world of 4
    assert not info["action_mask"].reshape(6, 7)[4:].any()  # ...and never move
    sim = BlocksEnv(4)
    sim.reset(seed=2)
    assert sim.on == raw.env.on
    done, total = False, 0.0
    while not done:
        block, to = expert_choice(raw.env.on)
        action = (block - 1) * 7 + (0 if to == "table" else to)
        assert info["action_mask"][action]
        obs, r, term, trunc, info = raw.step(action)
        _, r2, term2, trunc2, _ = sim.step({"stack": Term("move", block, to)})
        assert (r, term, trunc) == (r2, term2, trunc2)
        total += r
        done = term or trunc
    assert info["success"] and total > 0
    illegal = int(np.flatnonzero(raw.reset(seed=3)[1]["action_mask"] == 0)[0])
    _, r, term, _, info = raw.step(illegal)
    assert term and info["invalid_action"] and r < 0


def test_flight_raw_flies_the_relational_envelope_with_the_same_rewards():
    pytest.importorskip("jsbsim", reason="the flight extra is not installed")
    from pyrelrl.envs.raw_flight import X_SPAN, Y_SPAN

    raw = gymnasium.make("pyrelrl/FlightRaw-v0", turbulence=3).unwrapped
    twin = gymnasium.make("pyrelrl/Flight-v0", turbulence=3).unwrapped
    raw.reset(seed=7)
    twin.reset(seed=7)
    assert (X_SPAN, Y_SPAN) == ((-0.15, 0.15), (0.05, 0.45))
    # Stick corner (-1, -1) is the labels farleft / farup: fly both the same way.
    labels = {
        twin.kinds[0]: Term("move_stick", "farleft"),
        twin.kinds[1]: Term("move_stick", "farup"),
    }
    for _ in range(30):
        obs, r, term, trunc, _ = raw.step(np.array([-1.0, -1.0], dtype=np.float32))
        _, r2, term2, trunc2, _ = twin.env.step(labels)
        assert r == pytest.approx(sum(r2.values())) and (term, trunc) == (term2, trunc2)
        assert obs[0] == pytest.approx(twin.env.features["distance_ft"], rel=1e-6)
        if term:
            break
    twin.close()


def test_robot_raw_commands_are_the_worlds_and_pay_the_same_rewards():
    pytest.importorskip("pymunk", reason="the robot extra is not installed")
    from pyrelrl.robot.world import DISCRETE_COMMANDS, OMEGA_MAX, V_MAX

    raw = gymnasium.make("pyrelrl/RobotRaw-v0").unwrapped
    twin = gymnasium.make("pyrelrl/RobotNavigate-v0").unwrapped
    obs, info = raw.reset(seed=1)
    twin.reset(seed=1)
    assert obs.shape == (181 + 4 + 3,) and info["task"] == twin.env.task_index
    v, omega = DISCRETE_COMMANDS["go_forward"]
    kind = twin.env.kind
    for _ in range(25):
        obs, r, term, trunc, _ = raw.step(np.array([v / V_MAX, omega / OMEGA_MAX]))
        _, r2, term2, trunc2, _ = twin.env.step({kind: "go_forward"})
        assert r == pytest.approx(r2) and (term, trunc) == (term2, trunc2)
        assert raw.env.world.pose == pytest.approx(twin.env.world.pose)
        if term:
            break
    twin.close()
