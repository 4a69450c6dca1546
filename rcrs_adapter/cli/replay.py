"""``rcrs replay run.jsonl``: one self-contained HTML file that plays a run.

    rcrs replay run.jsonl [--scenario DIR] [--map DIR] [--config DIR] -o replay.html
                [--screenshot shot.png [--cycle N] [--select ID]]

The file has no outside references (script, style and data inline): open it in a
browser from disk. The map comes from the scenario the run was made on: give it
with ``--scenario``, or leave it out when the log's scenario name is a folder
beside the log, in the working directory or in ``examples/scenarios``. Exit
codes: 0 success, 1 bad input, 2 usage. ``--screenshot`` also takes a picture of
the replay at ``--cycle`` with human ``--select`` clicked, in headless Chromium
(selenium, Debian's chromium and chromium-driver).
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path
from typing import Any

__all__ = ["add_parser", "run", "find_scenario"]


def find_scenario(name: str, log_path: Path) -> Path | None:
    """The folder named ``name`` beside the log, in the working directory, or in
    the checkout's ``examples/scenarios`` (first found), else None."""
    if not name or Path(name).name != name:
        return None
    roots = [log_path.resolve().parent, Path.cwd(), Path(__file__).resolve().parents[2] / "examples" / "scenarios"]
    for root in roots:
        candidate = root / name
        if candidate.is_dir():
            return candidate
    return None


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
    parser.add_argument("--scenario", metavar="DIR", help="the scenario the run was made on (default: found by name)")
    parser.add_argument("--map", dest="map_dir", metavar="DIR", help="the map folder (or map.gml) to use")
    parser.add_argument("--config", dest="config_dir", metavar="DIR", help="the config folder (or .cfg file) to use")
    parser.add_argument("-o", "--out", required=True, metavar="FILE", help="the HTML file to write")
    parser.add_argument("--screenshot", metavar="PNG", help="also save a screenshot of the replay (headless Chromium)")
    parser.add_argument("--cycle", type=int, metavar="N", help="the cycle of the screenshot (default: the last)")
    parser.add_argument("--select", type=int, metavar="ID", help="the human clicked in the screenshot")
    parser.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    from rcrs_adapter.sim.errors import SimError
    from rcrs_adapter.sim.scenario import load_scenario
    from rcrs_adapter.viz.replay import write_replay
    from rcrs_adapter.viz.scene import read_run_log

    if args.screenshot is None and (args.cycle is not None or args.select is not None):
        print("rcrs replay: error: --cycle and --select choose what --screenshot shows: give --screenshot PNG",
              file=sys.stderr)
        return 2
    try:
        log = read_run_log(args.log)
        _check_screenshot_choice(log, args.cycle, args.select)
        scenario_path = args.scenario
        if scenario_path is None:
            name = str(log.header.get("scenario", ""))
            scenario_path = find_scenario(name, Path(args.log))
            if scenario_path is None:
                raise SimError(f"the log's scenario {name!r} is not beside the log, in the working directory "
                               "or in examples/scenarios: give it with --scenario", file=args.log)
        scenario = load_scenario(scenario_path, map_dir=args.map_dir, config_dir=args.config_dir)
        write_replay(scenario, log, args.out)
        if args.screenshot is not None:
            from rcrs_adapter.viz.browser import screenshot_replay

            screenshot_replay(args.out, args.screenshot, cycle=args.cycle, select=args.select)
    except (SimError, OSError, RuntimeError) as err:
        print(f"rcrs replay: error: {err}", file=sys.stderr)
        return 1
    return 0
