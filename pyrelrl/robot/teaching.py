"""Who answers at an r-state no r-action covers while a robot policy runs, and keeping what
they teach.

The chapter's robot asks the user whenever its r-state has no r-action and stores the new
pair. Here the answer comes from the scripted route teacher (``scripted``, the default: the
planner expert's discrete choice), from a person at the keyboard or joystick (``keyboard``,
``joystick``: the robot waits in the window until a key or the stick gives a command, and
that command's discrete label is the answer; Escape ends the run), or from nobody
(``none``: the run ends there as a failure, reason ``no_action``). With storing, every
answer becomes an r-action by behavioural cloning (:meth:`Domain.induce`), used at once,
and :func:`store_taught` appends the new clauses to the policy folder's ``learned.pl``
(atomically): the next load of the policy has them, valued at its kind's initial Q.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Protocol

from pyrelrl.errors import ConfigError
from pyrelrl.learn.learned import LearnedFile, entries_of
from pyrelrl.learn.policy import LEARNED_FILE, Policy
from pyrelrl.robot.experts import discrete_action
from pyrelrl.robot.maps import RobotMap
from pyrelrl.robot.observation import Observation
from pyrelrl.robot.route import route_action
from pyrelrl.robot.state import Snapshot

if TYPE_CHECKING:
    from pyrelrl.robot.teleop import HandDriver

TEACHERS = ("scripted", "none", "keyboard", "joystick")


class Teacher(Protocol):
    """The discrete command to take where no r-action applies; None ends the run."""

    def __call__(self, obs: Observation, snap: Snapshot) -> str | None: ...


def scripted_teacher(_obs: Observation, snap: Snapshot) -> str:
    """The route teacher of training (:func:`pyrelrl.robot.route.route_action`)."""
    return route_action(snap)


class HandTeacher:
    """A person answers through a :class:`~pyrelrl.robot.teleop.HandDriver`'s window."""

    def __init__(self, driver: HandDriver) -> None:
        self.driver = driver
        self.name = driver.name

    def __call__(self, obs: Observation, snap: Snapshot) -> str | None:
        while True:  # the robot stands still until the person gives a command
            v, omega = self.driver(obs)
            if self.driver.quit:
                return None
            if v or omega:
                return discrete_action(v, omega)

    def close(self) -> None:
        self.driver.close()


def make_teacher(name: str, robot_map: RobotMap) -> Teacher | None:
    """The teacher called ``name`` (one of TEACHERS; ``none`` gives None)."""
    if name == "scripted":
        return scripted_teacher
    if name == "none":
        return None
    if name in ("keyboard", "joystick"):
        from pyrelrl.robot.teleop import HandDriver

        return HandTeacher(HandDriver(robot_map, joystick=name == "joystick"))
    raise ConfigError(f"unknown teacher {name!r} (one of {', '.join(TEACHERS)})")


@dataclass
class Taught:
    """The r-actions induced from a teacher's answers: ``(comment, clause text)`` each."""

    entries: list[tuple[str, str]] = field(default_factory=list)

    def learn(self, policy: Policy, kind: str, term: object, action: str, where: str) -> bool:
        """Induce the pair into the policy's domain; True when it is a new r-action."""
        induced = policy.domain.induce(kind, term, action, where)
        if induced.new:
            comment = f"r-action {induced.id}, kind {kind}, from {where}"
            self.entries.append((comment, induced.clause_text))
        return induced.new


def store_taught(policy: Policy, taught: Taught) -> Path | None:
    """Append the taught r-actions to the policy folder's learned file (None: nothing new)."""
    if not taught.entries:
        return None
    if policy.folder is None:
        raise ConfigError("a policy that is not a folder cannot store what it was taught")
    path = policy.folder / str(policy.meta.get("learned", LEARNED_FILE))
    learned = LearnedFile(path, policy.domain.module, entries_of(path) if path.is_file() else [])
    with learned.batch():
        for comment, text in taught.entries:
            learned.add(comment, text)
    return path
