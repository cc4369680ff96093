"""Reading the TOML files users write (missions, maps, experiment configs)."""

from __future__ import annotations

import re
import tomllib
from pathlib import Path
from typing import Any

from pyrelrl.errors import ConfigError

_AT_LINE = re.compile(r"\(at line (\d+), column \d+\)")


def read_toml(path: str | Path, what: str) -> dict[str, Any]:
    """The parsed table of a TOML file; a :class:`ConfigError` naming the file (and the line
    of a syntax error) when it cannot be read or parsed. ``what`` names the kind of file."""
    path = Path(path)
    try:
        text = path.read_text(encoding="utf-8")
    except OSError as exc:
        raise ConfigError(f"cannot read {what}: {exc.strerror or exc}", path) from exc
    try:
        return tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        m = _AT_LINE.search(str(exc))
        raise ConfigError(f"invalid TOML: {exc}", path, int(m.group(1)) if m else None) from exc
