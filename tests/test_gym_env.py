"""The Gymnasium view of a relational environment: spaces, masks, stable ids, checker."""

from __future__ import annotations

import numpy as np
import pytest

gymnasium = pytest.importorskip("gymnasium")

from gymnasium.utils.env_checker import check_env  # noqa: E402

from examples.gridworld.gridworld import GridEnv  # noqa: E402
from pyrelrl.envs.gym import RelationalGymEnv  # noqa: E402
from pyrelrl.learn import Domain  # noqa: E402
from tests.conftest import TOY_RULES  # noqa: E402


def test_gym_env_masks_and_runs(prolog):
    d = Domain(TOY_RULES, prolog=prolog)
    d.all_r_actions("nav")
    closed = []
    env = RelationalGymEnv(GridEnv(), d, "nav", on_close=lambda: closed.append(1))
    assert env.observation_space.n == 6 and env.action_space.n == 36
    check_env(env, skip_render_check=True)
    obs, info = env.reset(seed=3)
    mask = info["action_mask"]
    assert mask.dtype == np.int8 and obs.sum() == 2 and mask.sum() == 4
    assert np.array_equal(env.action_masks(), mask.astype(bool))
    total, done = 0.0, False
    while not done:
        # Gymnasium's own masked sampling takes the int8 mask as it is.
        obs, r, term, trunc, info = env.step(env.action_space.sample(mask=info["action_mask"]))
        total += r
        done = term or trunc
    # Over (goal reached): nothing is on offer; cut off by the time limit: the state still is.
    assert (info["action_mask"].sum() == 0) == term == (not env.action_masks().any())
    illegal = int(np.flatnonzero(env.reset(seed=4)[1]["action_mask"] == 0)[0])
    _, r, term, _, info = env.step(illegal)
    assert term and r == -10.0 and info["invalid_action"]
    env.close()
    env.close()
    assert closed == [1]  # released once, however often close() is called
    d.reset_learned()


def test_gym_env_refuses_kinds_without_controller(prolog):
    d = Domain(TOY_RULES, prolog=prolog)
    d.all_r_actions("nav")
    with pytest.raises(ValueError, match="no controller given for kinds"):
        RelationalGymEnv(GridEnv(kinds=("nav", "navp")), d, "nav")
    with pytest.raises(TypeError, match="revisits"):
        RelationalGymEnv(GridEnv(), d, "nav", avoid_revisits=True)
    d.reset_learned()
