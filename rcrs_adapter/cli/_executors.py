"""The executor options ``rcrs experiment`` and ``rcrs sweep`` share."""

from __future__ import annotations

import argparse

__all__ = ["add_executor_arguments", "executor_from_args"]


def _positive(text: str) -> int:
    value = int(text)
    if value < 1:
        raise argparse.ArgumentTypeError(f"must be at least 1, got {value}")
    return value


def add_executor_arguments(parser: argparse.ArgumentParser) -> None:
    group = parser.add_mutually_exclusive_group()
    group.add_argument("--workers", type=_positive, metavar="N", help="run on a pool of N local processes")
    group.add_argument("--scheduler", metavar="ADDRESS", help="run on the Dask cluster whose scheduler is at ADDRESS")
    group.add_argument("--dask-local", type=_positive, metavar="N", help="run on a local Dask cluster of N worker processes")


def executor_from_args(args: argparse.Namespace):  # noqa: ANN201 - a context manager
    from rcrs_adapter.sweep import executor

    return executor(workers=args.workers, scheduler=args.scheduler, dask_local=args.dask_local)
