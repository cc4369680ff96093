"""The domain configuration a Gymnasium id is built from: a domain's shipped training TOML
with the id's keywords applied as ``--set`` overrides (validated the same way)."""

from __future__ import annotations

from collections.abc import Mapping
from pathlib import Path
from typing import Any

from pyrelrl import registry
from pyrelrl.errors import ConfigError
from pyrelrl.learn.config import RunConfig, load_config


def domain_config(
    domain: str, overrides: Mapping[str, Any] | None = None, config: str | Path | None = None
) -> RunConfig:
    """``config`` (default: the domain's ``train.toml``) with ``{"section.key": value}``
    overrides; a :class:`ConfigError` naming the file and key when one is invalid."""
    spec = registry.get(domain)
    path = Path(config) if config is not None else spec.default_config()
    if path is None:
        raise ConfigError(f"domain {domain} ships no training configuration")
    sets = [(tuple(k.split(".")), v) for k, v in (overrides or {}).items() if v is not None]
    return load_config(path, lambda name: registry.get(name).schema(), sets)
