"""Checkpoints: Q-tables, learned clauses and counters, written atomically with a checksum.

Two generations are kept (``checkpoint.json`` and ``checkpoint.prev.json``); a checkpoint
that is truncated or fails its checksum is reported and the previous one is used.
"""

from __future__ import annotations

import hashlib
import json
import os
import sys
from pathlib import Path
from typing import Any

from pyrelrl.errors import CheckpointError
from pyrelrl.fileio import atomic_write_text

FORMAT = 1
LATEST = "checkpoint.json"
PREVIOUS = "checkpoint.prev.json"


def _digest(payload: dict[str, Any]) -> str:
    canonical = json.dumps(payload, sort_keys=True, separators=(",", ":"))
    return hashlib.sha256(canonical.encode("utf-8")).hexdigest()


def save_checkpoint(folder: str | Path, payload: dict[str, Any]) -> Path:
    """Write ``payload`` as the latest checkpoint in ``folder``; the old one becomes previous."""
    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    body = {"format": FORMAT, "payload": payload}
    body["sha256"] = _digest(body)
    latest = folder / LATEST
    if latest.exists():
        os.replace(latest, folder / PREVIOUS)
    atomic_write_text(latest, json.dumps(body, sort_keys=True))
    return latest


def read_checkpoint(path: str | Path) -> dict[str, Any]:
    """The payload of one checkpoint file; :class:`CheckpointError` when it is damaged."""
    path = Path(path)
    try:
        body = json.loads(path.read_text(encoding="utf-8"))
    except FileNotFoundError:
        raise CheckpointError("checkpoint file is missing", path) from None
    except (json.JSONDecodeError, UnicodeDecodeError) as e:
        raise CheckpointError(f"checkpoint is truncated or not JSON ({e})", path) from None
    if not isinstance(body, dict) or body.get("format") != FORMAT or "sha256" not in body:
        raise CheckpointError("not a pyrelrl checkpoint (format 1)", path)
    expected = body.pop("sha256")
    if _digest(body) != expected:
        raise CheckpointError("checkpoint fails its checksum (corrupt)", path)
    payload: dict[str, Any] = body["payload"]
    return payload


def load_checkpoint(folder: str | Path) -> dict[str, Any] | None:
    """The newest intact checkpoint in ``folder`` (falling back to the previous one), or
    ``None`` when there is none at all."""
    folder = Path(folder)
    errors = []
    for name in (LATEST, PREVIOUS):
        path = folder / name
        if not path.exists():
            continue
        try:
            return read_checkpoint(path)
        except CheckpointError as e:
            errors.append(str(e))
            print(f"pyrelrl: {e}; trying the previous checkpoint", file=sys.stderr)
    if errors:
        raise CheckpointError("no intact checkpoint: " + "; ".join(errors), folder)
    return None


def check_resumable(state: dict[str, Any], seed: int, kinds: set[str], folder: str | Path) -> None:
    """Refuse to mix two runs: a resume must continue the run (seed, kinds) that wrote the
    checkpoint ``state`` found in ``folder``."""
    if int(state.get("seed", seed)) != seed:
        raise CheckpointError(
            f"the checkpoint was written by a run with seed {state['seed']}, not {seed}; resume "
            "with the same seed or train into a new folder",
            folder,
        )
    found = set(state.get("tables", {}))
    if found != kinds:
        raise CheckpointError(
            f"the checkpoint holds Q-tables for kinds {sorted(found)}, this run learns "
            f"{sorted(kinds)}; train into a new folder",
            folder,
        )
