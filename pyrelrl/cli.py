"""The ``pyrelrl`` command: core commands here, one sub-command group per domain."""

from __future__ import annotations

import argparse
import importlib
import sys
from collections.abc import Sequence

from pyrelrl.errors import PyrelrlError

# Each domain package may provide ``cli.register(subparsers)``; a domain that is not
# importable (missing optional piece) simply does not appear.
DOMAIN_CLIS = ("pyrelrl.krk.cli", "pyrelrl.flight.cli", "pyrelrl.robot.cli")


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="pyrelrl",
        description="Relational reinforcement learning with r-states and r-actions in Prolog.",
    )
    sub = parser.add_subparsers(dest="command", required=True, metavar="COMMAND")
    from pyrelrl import core_cli

    core_cli.register(sub)
    for name in DOMAIN_CLIS:
        try:
            module = importlib.import_module(name)
        except ModuleNotFoundError as e:
            if e.name != name:
                raise
            continue
        module.register(sub)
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
