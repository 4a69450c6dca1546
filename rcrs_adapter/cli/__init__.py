"""The ``rcrs`` command line. Each subcommand lives in its own module of this
package and exposes ``add_parser(subparsers)``; the parser it adds sets ``func``
(args -> exit code).

Exit codes (SPEC section 7): 0 success, 1 bad input or failed run (one clear line
on stderr), 2 usage.
"""

from __future__ import annotations

import argparse
import importlib
import sys
from collections.abc import Sequence

__all__ = ["main"]

SUBCOMMANDS = {
    "info": "rcrs_adapter.cli.info",
    "run": "rcrs_adapter.cli.run",
    "generate": "rcrs_adapter.cli.generate",
    "experiment": "rcrs_adapter.cli.experiment",
    "sweep": "rcrs_adapter.cli.sweep",
    "connect": "rcrs_adapter.cli.connect",
    "render": "rcrs_adapter.cli.render",
    "replay": "rcrs_adapter.cli.replay",
    "plot": "rcrs_adapter.cli.plot",
}


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="rcrs", description="bundled RoboCup Rescue simulator")
    subs = parser.add_subparsers(dest="command", metavar="COMMAND")
    for name, modname in SUBCOMMANDS.items():
        try:
            mod = importlib.import_module(modname)
        except ModuleNotFoundError as err:
            if err.name != modname:
                raise
            continue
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
