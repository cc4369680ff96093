"""The run folder: one layout for every training run of every domain.

::

    OUT/config.toml          the resolved configuration (written when the run starts)
    OUT/metrics.jsonl        one row per training episode, appended as it ends
    OUT/evaluations.jsonl    one row per periodic greedy evaluation
    OUT/checkpoints/         checkpoint.json (+ .prev.json): Q-tables, learned clauses,
                             the preparation report, the config digest
    OUT/learned.pl           the induced r-actions
    OUT/policy.pl, qtable.json, load.pl, policy.json   the exported policy (at the end)

A resume continues the newest intact checkpoint, but only of the same configuration: a
checkpoint written under another one is refused with the keys that differ. Rows that episodes
after that checkpoint had appended are dropped, so the files always describe one run.

One difference is accepted: more ``training.episodes`` (a finished run carried on, e.g. the
chapter's curves taken past 1,500 flights) when the learning schedule does not depend on the
episode count (``alpha_power`` and ``epsilon_power`` 0: constant alpha and epsilon), so that
the longer run is exactly the run configured so from the start.
"""

from __future__ import annotations

import json
import os
from collections.abc import Callable, Iterator
from pathlib import Path
from typing import IO, Any

from pyrelrl.errors import CheckpointError
from pyrelrl.fileio import atomic_write_text
from pyrelrl.learn.checkpoint import LATEST, PREVIOUS, load_checkpoint, save_checkpoint
from pyrelrl.learn.config import CONFIG_FILE, RunConfig, _diff, _hashed

METRICS_FILE = "metrics.jsonl"
EVALUATIONS_FILE = "evaluations.jsonl"
CHECKPOINTS = "checkpoints"

RowListener = Callable[[str, dict[str, Any]], None]
"""Told of every row appended: (``METRICS_FILE`` or ``EVALUATIONS_FILE``, the row)."""


class RunFolder:
    """Files of one training run (see the module docstring)."""

    def __init__(
        self,
        folder: str | Path,
        config: RunConfig | None = None,
        *,
        on_row: RowListener | None = None,
    ) -> None:
        self.folder = Path(folder)
        self.config = config
        self.on_row = on_row
        self._state: dict[str, Any] | None = None
        self._loaded = False
        self._files: dict[str, IO[str]] = {}

    @property
    def checkpoints(self) -> Path:
        return self.folder / CHECKPOINTS

    @property
    def learned(self) -> Path:
        return self.folder / "learned.pl"

    def state(self) -> dict[str, Any] | None:
        """The newest intact checkpoint's payload (read once), or None."""
        if not self._loaded:
            self._state = load_checkpoint(self.checkpoints)
            self._loaded = True
        return self._state

    def begin(self, *, resume: bool) -> dict[str, Any] | None:
        """Start the run: with ``resume`` the checkpoint to continue (refused when it was
        written under another configuration), else None after clearing an earlier run's
        metrics and checkpoints (``learned.pl`` is the Domain's: see :meth:`fresh_learned`).
        Writes ``config.toml``."""
        self.folder.mkdir(parents=True, exist_ok=True)
        state = self.state() if resume else None
        if state is None:
            self._clear()
        else:
            self._check(state)
            done = int(state["episode"])
            self._truncate(METRICS_FILE, lambda row: int(row["episode"]) < done)
            self._truncate(EVALUATIONS_FILE, lambda row: int(row["after_episodes"]) <= done)
        if self.config is not None:
            atomic_write_text(self.folder / CONFIG_FILE, self.config.to_toml())
        return state

    def fresh_learned(self) -> Path:
        """The learned file, removed: a fresh run induces its r-actions from scratch."""
        self.learned.unlink(missing_ok=True)
        return self.learned

    def _clear(self) -> None:
        self.close()
        for name in (METRICS_FILE, EVALUATIONS_FILE):
            (self.folder / name).unlink(missing_ok=True)
        for name in (LATEST, PREVIOUS):
            (self.checkpoints / name).unlink(missing_ok=True)
        self._state, self._loaded = None, True

    def _check(self, state: dict[str, Any]) -> None:
        if self.config is None:
            return
        stored = state.get("config")
        if stored is None:
            raise CheckpointError(
                "the checkpoint records no configuration; train into a new folder",
                self.checkpoints,
            )
        if state.get("config_sha256") != self.config.digest():
            keys = sorted(_diff(_hashed(stored), _hashed(self.config.to_table()), ()))
            if self._extends(state, keys):
                return
            raise CheckpointError(
                "the checkpoint was written under another configuration (differing keys: "
                + ", ".join(keys or ["?"])
                + "); resume with the same configuration or train into a new folder",
                self.checkpoints,
            )

    def _extends(self, state: dict[str, Any], keys: list[str]) -> bool:
        """Whether the differing ``keys`` only carry the run on (module docstring)."""
        assert self.config is not None
        lc = self.config.learning
        return (
            keys == ["training.episodes"]
            and lc.alpha_power == 0
            and lc.epsilon_power == 0
            and self.config.training.episodes >= int(state["episode"])
        )

    def _truncate(self, name: str, keep: Any) -> None:
        path = self.folder / name
        if not path.exists():
            return
        rows = []
        for line in path.read_text(encoding="utf-8").splitlines():
            try:
                row = json.loads(line)
            except json.JSONDecodeError:
                break  # a line cut short by a kill: nothing after it was flushed either
            if keep(row):
                rows.append(line)
        atomic_write_text(path, "".join(r + "\n" for r in rows))

    # -- appending ------------------------------------------------------------------------
    def _append(self, name: str, row: dict[str, Any]) -> None:
        f = self._files.get(name)
        if f is None:
            f = self._files[name] = (self.folder / name).open("a", encoding="utf-8")
        f.write(json.dumps(row, sort_keys=True) + "\n")
        if self.on_row is not None:
            self.on_row(name, row)

    def append_metrics(self, row: dict[str, Any]) -> None:
        """One training episode's row (``row["episode"]`` is its 0-based index)."""
        self._append(METRICS_FILE, row)

    def append_evaluation(self, row: dict[str, Any]) -> None:
        """One periodic evaluation (``row["after_episodes"]``: episodes trained before it)."""
        self._append(EVALUATIONS_FILE, row)
        self._files[EVALUATIONS_FILE].flush()

    def save(self, payload: dict[str, Any]) -> None:
        """A checkpoint; the rows it covers are made durable first, so it never points
        past what the metrics files hold."""
        for f in self._files.values():
            f.flush()
            os.fsync(f.fileno())
        if self.config is not None:
            payload = {
                **payload,
                "config": self.config.to_table(),
                "config_sha256": self.config.digest(),
            }
        save_checkpoint(self.checkpoints, payload)
        self._state, self._loaded = payload, True

    def close(self) -> None:
        for f in self._files.values():
            f.close()
        self._files.clear()

    # -- reading back ---------------------------------------------------------------------
    def metrics(self) -> list[dict[str, Any]]:
        """Every episode row so far."""
        return self._read(METRICS_FILE)

    def evaluations(self) -> list[dict[str, Any]]:
        """Every periodic evaluation so far."""
        return self._read(EVALUATIONS_FILE)

    def _read(self, name: str) -> list[dict[str, Any]]:
        if name in self._files:
            self._files[name].flush()
        return list(_rows(self.folder / name))


def _rows(path: Path) -> Iterator[dict[str, Any]]:
    if not path.exists():
        return
    with path.open(encoding="utf-8") as f:
        for line in f:
            if line.strip():
                yield json.loads(line)
