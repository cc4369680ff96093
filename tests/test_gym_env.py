"""The Gymnasium view of a relational environment: spaces, mask, stable ids, checker."""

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
    env = RelationalGymEnv(GridEnv(), d, "nav")
    assert env.observation_space.n == 6 and env.action_space.n == 36
    check_env(env, skip_render_check=True)
    obs, info = env.reset(seed=3)
    assert obs.sum() == 2 and info["action_mask"].sum() == 4
    rng = np.random.default_rng(0)
    total, done = 0.0, False
    while not done:
        legal = np.flatnonzero(info["action_mask"])
        obs, r, term, trunc, info = env.step(int(rng.choice(legal)))
        total += r
        done = term or trunc
    illegal = int(np.flatnonzero(~env.reset(seed=4)[1]["action_mask"])[0])
    _, r, term, _, info = env.step(illegal)
    assert term and r == -10.0 and info["invalid_action"]
    d.reset_learned()
