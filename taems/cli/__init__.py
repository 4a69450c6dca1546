"""The ``taems`` command line. Each subcommand lives in its own module of this
package and exposes ``add_parser(subparsers)``; ``main`` wires them together.

Exit codes: 0 success, 1 errors in the input, 2 usage.
"""

from __future__ import annotations

import argparse
import importlib
import sys
from collections.abc import Sequence

__all__ = ["main"]

#: subcommand name -> module in this package defining ``add_parser(subparsers)``;
#: the parser it adds must set ``func`` (args -> exit code).
SUBCOMMANDS = {
    "check": "taems.cli.check",
    "fmt": "taems.cli.fmt",
    "schedule": "taems.cli.schedule",
    "render": "taems.cli.render",
}


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="taems", description="TAEMS tools")
    subs = parser.add_subparsers(dest="command", metavar="COMMAND")
    for name, modname in SUBCOMMANDS.items():
        try:
            mod = importlib.import_module(modname)
        except ModuleNotFoundError as err:
            if err.name != modname:
                raise
            continue  # not written yet
        mod.add_parser(subs)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    if not getattr(args, "func", None):
        parser.print_help(sys.stderr)
        return 2
    try:
        return int(args.func(args))
    except BrokenPipeError:
        return 0
    except KeyboardInterrupt:
        return 130
