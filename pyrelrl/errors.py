"""Exceptions raised by pyrelrl, each naming the file (and line) at fault where there is one."""

from __future__ import annotations

from pathlib import Path


class PyrelrlError(Exception):
    """Base class of every error pyrelrl raises on purpose."""


class InputError(PyrelrlError):
    """Bad user input: a config, trace, map or mission that cannot be used as it is."""

    def __init__(self, message: str, path: str | Path | None = None, line: int | None = None):
        self.path = str(path) if path is not None else None
        self.line = line
        where = ""
        if self.path is not None:
            where = f"{self.path}:{line}: " if line is not None else f"{self.path}: "
        super().__init__(where + message)
        self.message = message


class ConfigError(InputError):
    """A TOML file (config, mission, map) has an unknown key, wrong type or impossible value."""


class TraceError(InputError):
    """A trace file (JSONL) has a malformed or impossible record."""


class CheckpointError(InputError):
    """A checkpoint is missing, truncated, fails its checksum or belongs to another run."""


class DomainInUseError(PyrelrlError):
    """A second :class:`~pyrelrl.learn.Domain` on a module that already has an open one (the
    Prolog engine is shared by the process), or a closed Domain asked to change clauses."""
