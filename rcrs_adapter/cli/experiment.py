"""``rcrs experiment robustness|scores``: the paper's experiments, default vs modeled.

Prints the analogue of the paper's Table 1 (robustness milestones) or Table 2
(scores and improvement) and writes ``rows.jsonl`` (one row per run, as runs
finish; an interrupted experiment resumes from it), ``table.csv`` and
``figure.png`` to ``--out`` (default ``results/``).
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

from rcrs_adapter.cli._executors import add_executor_arguments, executor_from_args

__all__ = ["add_parser", "run"]


def add_parser(subparsers: argparse._SubParsersAction) -> None:
    p = subparsers.add_parser(
        "experiment",
        help="run the paper's robustness or score experiment",
        description=__doc__.split("\n\n")[0],
    )
    p.add_argument("experiment", choices=("robustness", "scores"))
    p.add_argument("--seeds", type=int, default=10, metavar="N", help="replicates per configuration (default 10)")
    add_executor_arguments(p)
    p.add_argument("--out", type=Path, default=Path("results"), metavar="DIR", help="output folder (default results/)")
    p.add_argument("--format", choices=("text", "json"), default="text")
    p.add_argument("--scenarios", type=Path, metavar="DIR", help="the scenario folders (default examples/scenarios)")
    p.add_argument("--cycles", type=int, metavar="N", help="override the horizon (for quick looks)")
    p.add_argument("--set", dest="overrides", action="append", default=[], metavar="KEY=VALUE",
                   help="a config key for every run (repeatable), e.g. a modeled.* option; the runs keep "
                        "the experiment's seeds, so the variant meets the same worlds")
    quake = p.add_mutually_exclusive_group()
    quake.add_argument("--fixed-earthquake", dest="fixed_earthquake", action="store_true", default=True,
                       help="hold each scenario's own earthquake (collapse.seed = its random.seed) across "
                            "replicates, varying the rest (the default)")
    quake.add_argument("--vary-earthquake", dest="fixed_earthquake", action="store_false",
                       help="let each replicate's seed draw the earthquake too (under other seeds some "
                            "civilians' buildings stand and they are unhurt)")
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    from rcrs_adapter.experiments import format_robustness, format_scores, run_experiment
    from rcrs_adapter.sim.errors import SimError

    if args.seeds < 1:
        print("rcrs experiment: error: --seeds must be at least 1", file=sys.stderr)
        return 2
    overrides = {}
    for item in args.overrides:
        key, sep, value = item.partition("=")
        if not sep or not key.strip():
            print(f"rcrs experiment: error: --set expects KEY=VALUE, got {item!r}", file=sys.stderr)
            return 2
        overrides[key.strip()] = value.strip()
    try:
        with executor_from_args(args) as ex:
            summary = run_experiment(
                args.experiment,
                seeds=args.seeds,
                out=args.out,
                executor=ex,
                scenarios=args.scenarios,
                cycles=args.cycles,
                progress=True,
                fixed_earthquake=args.fixed_earthquake,
                overrides=overrides,
            )
    except (SimError, OSError, ValueError) as err:
        print(f"rcrs experiment: error: {err}", file=sys.stderr)
        return 1
    if args.format == "json":
        json.dump(summary, sys.stdout, indent=2, sort_keys=True)
        sys.stdout.write("\n")
    else:
        text = format_scores(summary) if args.experiment == "scores" else format_robustness(summary)
        print(text)
        print(f"\nwrote {args.out / 'rows.jsonl'}, {args.out / 'table.csv'}, {args.out / 'figure.png'}")
    return 0
