"""The ``pyrelrl`` command: core commands, then each registered domain's own group."""

from __future__ import annotations

import argparse
import importlib.metadata
import sys
from collections.abc import Sequence

from pyrelrl.errors import PyrelrlError


def version() -> str:
    """The installed distribution's version (the source tree's when it is not installed)."""
    try:
        return importlib.metadata.version("pyrelrl")
    except importlib.metadata.PackageNotFoundError:
        from pyrelrl import __version__

        return __version__


def build_parser() -> argparse.ArgumentParser:
    from pyrelrl import core_cli, registry

    parser = argparse.ArgumentParser(
        prog="pyrelrl",
        description="Relational reinforcement learning with r-states and r-actions in Prolog.",
        epilog="registered domains: " + ", ".join(registry.names()) + " (pyrelrl domains)",
    )
    parser.add_argument("--version", action="version", version=f"pyrelrl {version()}")
    sub = parser.add_subparsers(dest="command", required=True, metavar="COMMAND")
    core_cli.register(sub)
    for name in registry.names():
        registry.get(name).add_commands(sub)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    try:
        return int(args.func(args) or 0)
    except PyrelrlError as e:
        print(f"pyrelrl: error: {e}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print(
            "pyrelrl: interrupted; checkpoints and learned clauses saved so far are kept",
            file=sys.stderr,
        )
        return 130


if __name__ == "__main__":
    sys.exit(main())
