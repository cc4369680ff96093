"""Where the shipped Prolog library and domains live, in a checkout and in an installed wheel."""

from __future__ import annotations

from pathlib import Path

_PACKAGE = Path(__file__).resolve().parent


def _data_dir(name: str) -> Path:
    # In a checkout (editable install) the folders sit beside the package; a wheel carries them
    # inside it as pyrelrl/_data/<name>.
    for candidate in (_PACKAGE.parent / name, _PACKAGE / "_data" / name):
        if candidate.is_dir():
            return candidate
    raise FileNotFoundError(f"pyrelrl's {name}/ folder is missing from {_PACKAGE}")


def prolog_dir() -> Path:
    """The folder of the domain-independent Prolog library (``relrl.pl``)."""
    return _data_dir("prolog")


def domains_dir() -> Path:
    """The folder of the shipped domains (``krk``, ``flight``, ``robot``)."""
    return _data_dir("domains")


def domain_dir(name: str) -> Path:
    """The folder of one shipped domain."""
    return domains_dir() / name
