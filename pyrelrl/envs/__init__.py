"""Gymnasium views of the relational domains and their raw twins (optional extra ``gym``).

``import pyrelrl.envs`` registers the ids of :mod:`pyrelrl.envs.registration`
(``gymnasium.make("pyrelrl/KRK-v0")``); each env module is imported only when its id is made.
"""

from pyrelrl.envs.registration import ids, register_all

register_all()

__all__ = ["ids", "register_all"]
