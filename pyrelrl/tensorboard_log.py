"""``pyrelrl train --tensorboard DIR``: every metrics row of the run as TensorBoard scalars.

Training episodes go under ``train/<key>`` at step ``episode``, periodic greedy evaluations
under ``eval/<key>`` at step ``after_episodes``; the keys are those ``pyrelrl plot --metric``
knows (``reward`` summed over kinds, ``reward.<kind>``, ``success``, ``steps``, ...). Needs
the ``tensorboard`` extra (tensorboardX).
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

from pyrelrl.extras import require
from pyrelrl.learn.runs import METRICS_FILE
from pyrelrl.plots import metric_keys, metric_value


class TensorboardLog:
    """A :data:`pyrelrl.learn.runs.RowListener` writing event files into ``folder``."""

    def __init__(self, folder: Path) -> None:
        tensorboardx = require("tensorboardX", "--tensorboard")
        self.writer = tensorboardx.SummaryWriter(logdir=str(folder))

    def __call__(self, name: str, row: dict[str, Any]) -> None:
        if name == METRICS_FILE:
            prefix, step = "train", row.get("episode")
        else:
            prefix, step = "eval", row.get("after_episodes")
        if not isinstance(step, int):
            return
        for key in metric_keys(row):
            if key == "after_episodes":
                continue
            value = metric_value(row, key)
            if value is not None:
                self.writer.add_scalar(f"{prefix}/{key}", value, step)

    def close(self) -> None:
        self.writer.close()
