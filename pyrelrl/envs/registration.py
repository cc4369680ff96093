"""The Gymnasium ids of pyrelrl (Gymnasium 1.x has no plugin entry points: importing
:mod:`pyrelrl.envs` registers them). Keywords go to ``gymnasium.make``, e.g.
``gymnasium.make("pyrelrl/KRK-v0", size=10)``."""

from __future__ import annotations

import gymnasium

NAMESPACE = "pyrelrl"

RELATIONAL: dict[str, str] = {
    "KRK-v0": "pyrelrl.envs.relational:krk",
    "Blocks-v0": "pyrelrl.envs.relational:blocks",
    "Flight-v0": "pyrelrl.envs.relational:flight",
    "RobotNavigate-v0": "pyrelrl.envs.relational:robot_navigate",
    "RobotFollow-v0": "pyrelrl.envs.relational:robot_follow",
}
"""The relational views: observation the r-state, action the r-action id(s), masked."""

RAW: dict[str, str] = {
    "KRKRaw-v0": "pyrelrl.envs.raw_krk:KRKRawEnv",
    "BlocksRaw-v0": "pyrelrl.envs.raw_blocks:BlocksRawEnv",
    "FlightRaw-v0": "pyrelrl.envs.raw_flight:FlightRawEnv",
    "RobotRaw-v0": "pyrelrl.envs.raw_robot:RobotRawEnv",
}
"""Their raw twins: the same simulators and rewards, primitive observations and actions."""


def ids() -> list[str]:
    """Every id this package registers."""
    return [f"{NAMESPACE}/{name}" for name in (*RELATIONAL, *RAW)]


def register_all() -> None:
    """Register every id not registered yet (importing twice is harmless)."""
    for name, entry in (*RELATIONAL.items(), *RAW.items()):
        env_id = f"{NAMESPACE}/{name}"
        if env_id not in gymnasium.registry:
            gymnasium.register(id=env_id, entry_point=entry)
