"""``rcrs replay run.jsonl``: one self-contained HTML file that plays a run.

    rcrs replay run.jsonl [--scenario DIR] [--map DIR] [--config DIR] -o replay.html
                [--screenshot shot.png [--cycle N] [--select ID]]

The file has no outside references (script, style and data inline): open it in a
browser from disk. The map comes from the scenario the run was made on, found
where the log's header says (its paths are relative to the log), with the run's
``--set`` overrides; when it has moved, a folder of its name beside the log, in
the working directory or in ``examples/scenarios`` holding the same files (the
header's hashes) is taken, else the error says to give ``--scenario``, which
(like ``--map`` and ``--config``) overrides the header. Exit codes: 0 success, 1
bad input, 2 usage. ``--screenshot`` also takes a picture of
the replay at ``--cycle`` with human ``--select`` clicked, in headless Chromium
(selenium, Debian's chromium and chromium-driver).
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path
from typing import Any

__all__ = ["add_parser", "run", "search_roots"]


def search_roots(log_path: Path) -> list[Path]:
    """Where a scenario the log names is looked for by name when it is not where
    the header says: beside the log, the working directory, the checkout's
    ``examples/scenarios``."""
    return [log_path.resolve().parent, Path.cwd(), Path(__file__).resolve().parents[2] / "examples" / "scenarios"]


def _check_screenshot_choice(log: Any, cycle: int | None, select: int | None) -> None:
    """The screenshot's cycle is one the log holds and its human one the log names."""
    from rcrs_adapter.viz.scene import LogError

    if cycle is not None and not 0 <= cycle <= log.last_cycle:
        raise LogError(f"{log.path}: no cycle {cycle} (the log holds 0..{log.last_cycle})")
    if select is not None and select not in log.kinds():
        raise LogError(f"{log.path}: --select {select}: the log has no human with that id")


def add_parser(subparsers: Any) -> None:
    parser = subparsers.add_parser("replay", help="write a self-contained HTML replay of a run log",
                                   description=__doc__.split("\n\n")[0])
    parser.add_argument("log", metavar="RUN.jsonl", help="a run log (rcrs run --log)")
    parser.add_argument("--scenario", metavar="DIR",
                        help="the scenario the run was made on (default: where the log says, else found by name)")
    parser.add_argument("--map", dest="map_dir", metavar="DIR", help="the map folder (or map.gml) to use")
    parser.add_argument("--config", dest="config_dir", metavar="DIR", help="the config folder (or .cfg file) to use")
    parser.add_argument("-o", "--out", required=True, metavar="FILE", help="the HTML file to write")
    parser.add_argument("--screenshot", metavar="PNG", help="also save a screenshot of the replay (headless Chromium)")
    parser.add_argument("--cycle", type=int, metavar="N", help="the cycle of the screenshot (default: the last)")
    parser.add_argument("--select", type=int, metavar="ID", help="the human clicked in the screenshot")
    parser.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    from rcrs_adapter.sim.errors import SimError
    from rcrs_adapter.sim.log import load_logged_scenario
    from rcrs_adapter.viz.replay import write_replay
    from rcrs_adapter.viz.scene import read_run_log

    if args.screenshot is None and (args.cycle is not None or args.select is not None):
        print("rcrs replay: error: --cycle and --select choose what --screenshot shows: give --screenshot PNG",
              file=sys.stderr)
        return 2
    try:
        log = read_run_log(args.log)
        _check_screenshot_choice(log, args.cycle, args.select)
        scenario, warnings = load_logged_scenario(log.header, args.log, scenario=args.scenario, map_dir=args.map_dir,
                                                  config_dir=args.config_dir, search=search_roots(Path(args.log)))
        write_replay(scenario, log, args.out)
        if args.screenshot is not None:
            from rcrs_adapter.viz.browser import screenshot_replay

            screenshot_replay(args.out, args.screenshot, cycle=args.cycle, select=args.select)
    except (SimError, OSError, RuntimeError) as err:
        print(f"rcrs replay: error: {err}", file=sys.stderr)
        return 1
    for warning in warnings:  # after the replay: an error, when there is one, says enough
        print(f"rcrs replay: warning: {warning}", file=sys.stderr)
    return 0
