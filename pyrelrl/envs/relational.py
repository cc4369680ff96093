"""The relational Gymnasium views of the shipped domains (``pyrelrl/KRK-v0`` and the others).

Each is the domain's registry entry's environment (``make_env`` of its shipped configuration,
with the id's keywords as overrides) seen through a policy folder's r-actions (the shipped
policy, or ``policy=DIR``): the observation is the r-state, the action the r-action id, the
masks what rQ-learning is offered. Views of the same policy folder share its one loaded
:class:`Policy` (the Prolog engine allows one open Domain per module); the last one's
``close()`` releases it, after which a view of another policy folder of that domain can open.
"""

from __future__ import annotations

from collections.abc import Mapping
from pathlib import Path
from typing import Any

from pyrelrl import registry
from pyrelrl.envs.configs import domain_config
from pyrelrl.envs.gym import RelationalGymEnv
from pyrelrl.errors import ConfigError
from pyrelrl.learn.config import CONFIG_FILE, RunConfig
from pyrelrl.learn.policy import Policy

_open: dict[Path, tuple[Policy, int]] = {}
"""Loaded policy folders and how many open views use each."""


def _acquire(folder: Path) -> Policy:
    key = folder.resolve()
    policy, users = _open.get(key) or (Policy.load(key), 0)
    _open[key] = (policy, users + 1)
    return policy


def _release(folder: Path) -> None:
    key = folder.resolve()
    policy, users = _open[key]
    if users > 1:
        _open[key] = (policy, users - 1)
    else:
        del _open[key]
        policy.close()


def relational_view(
    domain: str,
    config: RunConfig,
    policy: str | Path | None = None,
) -> RelationalGymEnv:
    """The view of ``domain``'s environment made from ``config``, with the r-actions of
    ``policy`` (default: the domain's shipped one)."""
    spec = registry.get(domain)
    folder = Path(policy) if policy is not None else spec.default_policy()
    if folder is None:
        raise ConfigError(f"domain {domain} ships no policy: pass policy=DIR")
    pol = _acquire(folder)
    try:
        env = spec.make_env(config)
        t = config.training
        return RelationalGymEnv(
            env,
            pol.domain,
            pol.kinds,
            no_action_reward=t.no_action_reward,
            avoid_revisits=t.avoid_revisits,
            on_close=lambda: _release(folder),
        )
    except BaseException:
        _release(folder)
        raise


def _view(
    domain: str,
    overrides: Mapping[str, Any],
    policy: str | Path | None,
    config: str | Path | None = None,
) -> RelationalGymEnv:
    """A given policy folder's own ``config.toml`` (its kinds, rewards, rule set) is the
    base configuration; else ``config`` (default: the domain's shipped one)."""
    if policy is not None and (Path(policy) / CONFIG_FILE).is_file():
        config = Path(policy) / CONFIG_FILE
    return relational_view(domain, domain_config(domain, overrides, config), policy)


def krk(size: int = 8, policy: str | Path | None = None) -> RelationalGymEnv:
    """``pyrelrl/KRK-v0``: the shipped KRK policy's r-actions on an n x n board."""
    return _view("krk", {"environment.size": size}, policy)


def blocks(blocks: int = 4, policy: str | Path | None = None) -> RelationalGymEnv:
    """``pyrelrl/Blocks-v0``: the shipped Blocks World r-actions with ``blocks`` blocks."""
    return _view("blocks", {"environment.blocks": blocks}, policy)


def flight(
    mission: str = "eight_goals", turbulence: int = 10, policy: str | Path | None = None
) -> RelationalGymEnv:
    """``pyrelrl/Flight-v0``: both controllers of the shipped compact flight policy, one
    ``MultiDiscrete`` action (aileron r-action, elevator r-action)."""
    overrides = {"environment.mission": mission, "environment.turbulence": turbulence}
    return _view("flight", overrides, policy)


def robot_config(task: str) -> Path:
    """The shipped robot configuration of ``navigate`` or ``follow``."""
    folder = registry.get("robot").folder()
    return folder / ("train.toml" if task == "navigate" else f"train_{task}.toml")


def robot_policy(task: str) -> Path:
    """The shipped robot policy of ``navigate`` or ``follow``."""
    return registry.get("robot").folder() / "policies" / task


def robot_navigate(map: str = "map1", policy: str | Path | None = None) -> RelationalGymEnv:
    """``pyrelrl/RobotNavigate-v0``: the shipped navigate policy's r-actions on ``map``."""
    folder = policy if policy is not None else robot_policy("navigate")
    return _view("robot", {"environment.map": map}, folder, robot_config("navigate"))


def robot_follow(map: str = "map1", policy: str | Path | None = None) -> RelationalGymEnv:
    """``pyrelrl/RobotFollow-v0``: the shipped follow policy's r-actions on ``map``."""
    folder = policy if policy is not None else robot_policy("follow")
    return _view("robot", {"environment.map": map}, folder, robot_config("follow"))
