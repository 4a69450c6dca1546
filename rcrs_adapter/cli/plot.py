"""``rcrs plot results.jsonl``: a metric per configuration and agent set, with
95% intervals.

    rcrs plot results.jsonl [--metric NAME] [--title TEXT] [--dpi D] -o fig.png|svg|pdf

``results.jsonl`` holds result rows (``rcrs sweep --out``, or ``rows.jsonl`` of
``rcrs experiment``). ``--metric`` is a row key or a dotted path
(``milestones.first_civilian``); default ``score_paper``. Exit codes: 0 success,
1 bad input, 2 usage.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path
from typing import Any

from rcrs_adapter.cli.render import add_output_arguments, bad_output

__all__ = ["add_parser", "run"]


def add_parser(subparsers: Any) -> None:
    parser = subparsers.add_parser("plot", help="plot a metric per configuration and agent set",
                                   description=__doc__.split("\n\n")[0])
    parser.add_argument("rows", metavar="RESULTS.jsonl", help="result rows (rcrs sweep / rcrs experiment)")
    parser.add_argument("--metric", default="score_paper", metavar="NAME",
                        help="a row key or dotted path, e.g. milestones.first_civilian (default: score_paper)")
    parser.add_argument("--title", help="the figure's title")
    add_output_arguments(parser, dpi=130)
    parser.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    from rcrs_adapter.viz.plots import PlotError, read_rows, save_metric_plot

    out = Path(args.out)
    if bad_output("plot", out):
        return 2
    try:
        rows = read_rows(args.rows)
    except (PlotError, OSError) as err:
        print(f"rcrs plot: error: {args.rows}: {err}" if not str(err).startswith(str(args.rows)) else
              f"rcrs plot: error: {err}", file=sys.stderr)
        return 1
    try:
        save_metric_plot(rows, out, args.metric, dpi=args.dpi, title=args.title)
    except PlotError as err:
        print(f"rcrs plot: error: {args.rows}: {err}", file=sys.stderr)
        return 1
    except OSError as err:  # the figure could not be written: its own name is in the message
        print(f"rcrs plot: error: {err}", file=sys.stderr)
        return 1
    return 0
