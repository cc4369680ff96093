"""Where the shipped Prolog library and domains live, in a checkout and in an installed wheel.

A wheel carries the repository's top-level ``prolog/`` and ``domains/`` as the package data
``pyrelrl/_data/{prolog,domains}``, found through :mod:`importlib.resources`; in a checkout
(an editable install, or the source tree on ``sys.path``) they sit beside the package.
"""

from __future__ import annotations

from importlib import resources
from pathlib import Path


def _package_root() -> Path:
    root = resources.files("pyrelrl")
    if not isinstance(root, Path):
        # Prolog consults files by name: the data must be real files, not zip members.
        raise FileNotFoundError(f"pyrelrl is installed as {root!r}: install it unpacked")
    return root


def _data_dir(name: str) -> Path:
    package = _package_root()
    # The wheel's data first: beside an installed package, site-packages/<name> could be
    # anybody's folder.
    for candidate in (package / "_data" / name, package.parent / name):
        if candidate.is_dir():
            return candidate
    raise FileNotFoundError(f"pyrelrl's {name}/ folder is missing from {package}")


def prolog_dir() -> Path:
    """The folder of the domain-independent Prolog library (``relrl.pl``)."""
    return _data_dir("prolog")


def domains_dir() -> Path:
    """The folder of the shipped domains (``krk``, ``flight``, ``robot``, ``blocks``)."""
    return _data_dir("domains")


def domain_dir(name: str) -> Path:
    """The folder of one shipped domain."""
    return domains_dir() / name
