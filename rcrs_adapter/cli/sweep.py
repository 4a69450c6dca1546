"""``rcrs sweep SPEC.toml``: a grid of scenarios x agent sets x config overrides x
replicates, written as JSON lines as each run finishes; run it again to resume.

Serial by default; ``--workers N`` for a process pool, ``--scheduler ADDRESS`` or
``--dask-local N`` for Dask. The spec format is in :mod:`rcrs_adapter.sweep`.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from rcrs_adapter.cli._executors import add_executor_arguments, executor_from_args

__all__ = ["add_parser", "run"]


def add_parser(subparsers: argparse._SubParsersAction) -> None:
    p = subparsers.add_parser("sweep", help="run a grid of runs, resumably", description=__doc__.split("\n\n")[0])
    p.add_argument("spec", type=Path, metavar="SPEC.toml")
    p.add_argument("--out", type=Path, metavar="FILE.jsonl", help="results file (default: SPEC's name .jsonl)")
    add_executor_arguments(p)
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    from rcrs_adapter.sim.errors import SimError
    from rcrs_adapter.sweep import claim_results, load_sweep_spec, read_rows, run_sweep

    out = args.out or args.spec.with_suffix(".jsonl")
    try:
        spec = load_sweep_spec(args.spec)
        wanted = {r.key for r in spec.runs}
        claim_results(out, sorted({Path(r.scenario) for r in spec.runs}))
        done = {(r["scenario"], r["agents"], r["configuration"], r["replicate"]) for r in read_rows(out)}
        with executor_from_args(args) as ex:
            rows = run_sweep(spec.runs, executor=ex, out=out, progress=True)
    except (SimError, OSError, ValueError) as err:
        print(f"rcrs sweep: error: {err}", file=sys.stderr)
        return 1
    print(f"{spec.name}: {len(rows)} runs ({len(wanted - done)} run now) -> {out}")
    return 0
