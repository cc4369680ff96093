"""The registered Gymnasium ids: each one made by id, checked by Gymnasium's own checker, its
masks in both forms; keywords reach the domain; views of one policy share it."""

from __future__ import annotations

import importlib.util
import warnings

import numpy as np
import pytest

gymnasium = pytest.importorskip("gymnasium")

from gymnasium import spaces  # noqa: E402
from gymnasium.utils.env_checker import check_env  # noqa: E402

import pyrelrl.envs  # noqa: E402
from pyrelrl.envs.gym import NoActionAtStart  # noqa: E402
from pyrelrl.learn import Policy  # noqa: E402
from pyrelrl.registry import get  # noqa: E402

IDS = {
    "pyrelrl/KRK-v0": (spaces.MultiBinary, spaces.Discrete),
    "pyrelrl/Blocks-v0": (spaces.MultiBinary, spaces.Discrete),
    "pyrelrl/Flight-v0": (spaces.MultiBinary, spaces.MultiDiscrete),
    "pyrelrl/RobotNavigate-v0": (spaces.MultiBinary, spaces.Discrete),
    "pyrelrl/RobotFollow-v0": (spaces.MultiBinary, spaces.Discrete),
    "pyrelrl/KRKRaw-v0": (spaces.MultiDiscrete, spaces.Discrete),
    "pyrelrl/BlocksRaw-v0": (spaces.MultiDiscrete, spaces.Discrete),
    "pyrelrl/FlightRaw-v0": (spaces.Box, spaces.Box),
    "pyrelrl/RobotRaw-v0": (spaces.Box, spaces.Box),
}


NEEDS = {"Flight": "jsbsim", "Robot": "pymunk"}
"""The simulator a family of ids needs (the ``flight`` and ``robot`` extras)."""


def needs(env_id: str):
    """A skip mark when the simulator of ``env_id`` is not installed."""
    for prefix, module in NEEDS.items():
        if env_id.startswith(f"pyrelrl/{prefix}"):
            missing = importlib.util.find_spec(module) is None
            return pytest.mark.skipif(missing, reason=f"{module} (the extra) is not installed")
    return pytest.mark.skipif(False, reason="")


def test_every_id_is_registered():
    assert sorted(pyrelrl.envs.ids()) == sorted(IDS)
    assert all(i in gymnasium.registry for i in IDS)
    pyrelrl.envs.register_all()  # a second registration is a no-op, not a warning


def _flat(mask) -> np.ndarray:
    return np.concatenate(mask) if isinstance(mask, tuple) else mask


@pytest.mark.parametrize("env_id", [pytest.param(i, marks=needs(i)) for i in sorted(IDS)])
def test_id_passes_the_env_checker(env_id):
    env = gymnasium.make(env_id)
    obs_type, act_type = IDS[env_id]
    assert isinstance(env.observation_space, obs_type)
    assert isinstance(env.action_space, act_type)
    with warnings.catch_warnings():
        # FlightRaw's navigation features are unbounded (distance, altitudes); the checker
        # only warns about infinite Box bounds.
        warnings.filterwarnings("ignore", message=".*infinity.*")
        check_env(env.unwrapped, skip_render_check=True)
    obs, info = env.reset(seed=5)
    assert env.observation_space.contains(obs)
    for _ in range(20):
        if hasattr(env.unwrapped, "action_masks"):
            mask = info["action_mask"]
            assert all(m.dtype == np.int8 for m in (mask if isinstance(mask, tuple) else [mask]))
            assert np.array_equal(env.unwrapped.action_masks(), _flat(mask).astype(bool))
            action = env.action_space.sample(mask=mask)
        else:
            action = env.action_space.sample()
        obs, reward, terminated, truncated, info = env.step(action)
        assert isinstance(reward, float) and not info.get("invalid_action")
        if terminated or truncated:
            obs, info = env.reset()
    env.close()


@needs("pyrelrl/Flight-v0")
def test_flight_masks_per_kind():
    env = gymnasium.make("pyrelrl/Flight-v0", turbulence=0)
    al, el = env.unwrapped.kinds
    ids = env.unwrapped.ids
    assert list(env.action_space.nvec) == [len(ids[al]), len(ids[el])]
    assert env.unwrapped.env.turbulence == 0
    _, info = env.reset(seed=0)
    al_mask, el_mask = info["action_mask"]
    assert al_mask.any() and el_mask.any()
    env.close()


def test_keywords_reach_the_domain():
    with gymnasium.make("pyrelrl/Blocks-v0", blocks=6) as env:
        obs, _ = env.reset(seed=1)
        assert env.unwrapped.env.n == 6
    with gymnasium.make("pyrelrl/KRKRaw-v0", size=5) as env:
        assert env.observation_space.nvec.tolist() == [5] * 6


@needs("pyrelrl/RobotNavigate-v0")
def test_robot_map_keyword():
    with gymnasium.make("pyrelrl/RobotNavigate-v0", map="map2") as env:
        assert env.unwrapped.env.map.name == "map2"


def test_views_of_one_policy_share_it_until_the_last_closes():
    a = gymnasium.make("pyrelrl/Blocks-v0")
    b = gymnasium.make("pyrelrl/Blocks-v0", blocks=5)
    assert a.unwrapped.domain is b.unwrapped.domain
    a.close()
    b.reset(seed=0)  # still open for the other view
    b.close()
    # Released: the module can be opened again, e.g. by the shipped policy itself.
    with Policy.load(get("blocks").default_policy()) as policy:
        assert policy.kinds == ("stack",)


@needs("pyrelrl/Flight-v0")
def test_a_given_policy_brings_its_own_configuration():
    # The chapter's rule set (kinds al / el), not the default compact one (al_c / el_c).
    folder = get("flight").folder() / "policies" / "exp1"
    with gymnasium.make("pyrelrl/Flight-v0", policy=folder, turbulence=5) as env:
        assert env.unwrapped.kinds == ("al", "el")
        assert env.unwrapped.env.turbulence == 5
        env.reset(seed=0)


@needs("pyrelrl/RobotNavigate-v0")
def test_a_start_without_an_r_action_is_named():
    # map2's task 3 starts in an r-state the shipped navigate policy has no r-action for.
    with gymnasium.make("pyrelrl/RobotNavigate-v0", map="map2") as env:
        with pytest.raises(NoActionAtStart, match="start 3"):
            env.reset(seed=3, options={"start": 3})
