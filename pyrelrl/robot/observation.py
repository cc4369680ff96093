"""What a controller sees at one decision; landmarks and place are computed only when asked."""

from __future__ import annotations

from dataclasses import dataclass, field
from functools import cached_property
from typing import TYPE_CHECKING, Protocol

import numpy as np

from pyrelrl.robot.features import state_features
from pyrelrl.robot.landmarks import Landmarks, extract
from pyrelrl.robot.maps import Task

if TYPE_CHECKING:
    from pyrelrl.robot.places import PlaceClassifier


class Controller(Protocol):
    """Anything that maps an observation to a command (v m/s, omega rad/s)."""

    def __call__(self, obs: Observation) -> tuple[float, float]: ...


@dataclass
class Observation:
    """Sensor readings plus the task's targets (pose is ground truth, as from localisation)."""

    step: int
    time_s: float
    pose: tuple[float, float, float]
    laser: np.ndarray
    sonar: np.ndarray
    task: Task
    leader: tuple[float, float] | None = None
    leader_finished: bool = False
    place_classifier: PlaceClassifier | None = field(default=None, repr=False)

    @property
    def goal(self) -> tuple[float, float] | None:
        return self.task.goal if self.task.kind == "navigate" else None

    @cached_property
    def landmarks(self) -> Landmarks:
        return extract(self.laser, self.sonar)

    @cached_property
    def features(self) -> dict[str, float]:
        return state_features(self.pose, self.laser, self.goal, self.leader)

    @cached_property
    def place(self) -> str | None:
        if self.place_classifier is None:
            return None
        return self.place_classifier.predict(self.laser, self.sonar)
