"""A sweep trial without Prolog or learners, so sweep tests import nothing else of pyrelrl."""

from __future__ import annotations

from pathlib import Path
from typing import Any


def echo_trial(spec: dict[str, Any]) -> dict[str, Any]:
    """Log every run (so tests count reruns) and echo the trial's value."""
    with open(Path(spec["marker_dir"]) / "runs.log", "a", encoding="utf-8") as f:
        f.write(f"{spec['id']}\n")
    return {"id": spec["id"], "value": spec["value"]}
