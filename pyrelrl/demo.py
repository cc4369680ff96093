"""``make demo``: every registered domain's demo part in turn (a short training and
evaluation, or a shipped policy beside the chapter's figures), then one ``demo.json``."""

from __future__ import annotations

import json
import time
from collections.abc import Sequence
from pathlib import Path
from typing import Any

from pyrelrl import registry
from pyrelrl.errors import InputError
from pyrelrl.fileio import atomic_write_text


def run_demo(out: Path, *, seed: int = 0, only: Sequence[str] = ()) -> dict[str, Any]:
    """Run the demo parts (all, or the domains in ``only``); write ``out/demo.json``."""
    unknown = [n for n in only if not registry.known(n)]
    if unknown:
        raise InputError(f"unknown domain(s) {unknown}; known: {', '.join(registry.names())}")
    summary: dict[str, Any] = {"seed": seed}
    for name in registry.names():
        if only and name not in only:
            continue
        t0 = time.monotonic()
        part = registry.get(name).demo(Path(out) / name, seed=seed)
        if part is not None:
            summary[name] = {**part, "demo_seconds": round(time.monotonic() - t0, 1)}
    atomic_write_text(Path(out) / "demo.json", json.dumps(summary, indent=1, default=str))
    print(f"\nwritten: {Path(out) / 'demo.json'}")
    return summary
