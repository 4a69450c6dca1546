"""``rcrs render SCENARIO``: a picture of the map at one cycle (png, svg or pdf).

    rcrs render SCENARIO [--seed S] [--cycle N] [--log run.jsonl] [--agents SET]
                [--map DIR] [--config DIR] [--set KEY=VALUE ...] [--dpi D] -o map.png|svg|pdf
    rcrs render --log run.jsonl [--cycle N] -o map.png|svg|pdf

Roads, buildings (collapsed ones hatched), blockades, refuges, civilians coloured
by HP (buried ones ringed, dead ones crossed) and agents by type, with a legend,
an HP colour bar and a scale bar. With ``--log`` the state at ``--cycle`` (default:
the last) of that run, on the scenario its header names (with the run's
overrides; SCENARIO, when given, replaces it, as in ``rcrs replay``); without
it, the state right after the earthquake for the seed, or, with ``--cycle N``
above 1, after running ``--agents`` (default: default) for N cycles. Exit codes:
0 success, 1 bad input, 2 usage.
"""

from __future__ import annotations

import argparse
import io
import sys
from pathlib import Path
from typing import Any

from rcrs_adapter.cli.info import add_scenario_arguments, scenario_from_args

__all__ = ["add_parser", "add_output_arguments", "bad_output", "run", "FORMATS"]

FORMATS = (".png", ".svg", ".pdf")


def add_output_arguments(parser: argparse.ArgumentParser, *, dpi: int) -> None:
    """``--dpi`` and ``-o FILE`` (png, svg or pdf), shared with ``rcrs plot``."""
    parser.add_argument("--dpi", type=int, default=dpi, help=f"resolution of a png (default {dpi})")
    parser.add_argument("-o", "--out", required=True, metavar="FILE", help="the picture to write (.png, .svg, .pdf)")


def bad_output(command: str, out: Path) -> bool:
    """True (after one line on stderr) when ``out`` is not a .png, .svg or .pdf name."""
    if out.suffix.lower() in FORMATS:
        return False
    print(f"rcrs {command}: error: -o {out}: the name must end in {', '.join(FORMATS)}", file=sys.stderr)
    return True


def add_parser(subparsers: Any) -> None:
    parser = subparsers.add_parser("render", help="draw the map at a cycle (png, svg, pdf)",
                                   description=__doc__.split("\n\n")[0])
    add_scenario_arguments(parser, optional=True)
    parser.add_argument("--seed", type=int, metavar="S", help="run seed (default: the log's, else the config's)")
    parser.add_argument("--cycle", type=int, metavar="N", help="the cycle to draw (default: the log's last, else 1)")
    parser.add_argument("--log", metavar="FILE", help="a run log (rcrs run --log) to take the state from")
    parser.add_argument("--agents", default="default", metavar="SET",
                        help="agents to run to --cycle when there is no log (default: default)")
    add_output_arguments(parser, dpi=150)
    parser.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    from rcrs_adapter.sim.errors import SimError
    from rcrs_adapter.viz.mapplot import save_scene
    from rcrs_adapter.viz.scene import read_run_log, scene_after_collapse, scene_from_log

    out = Path(args.out)
    if bad_output("render", out):
        return 2
    if args.cycle is not None and args.cycle < 0:
        print("rcrs render: error: --cycle must be 0 or more", file=sys.stderr)
        return 2
    if args.log is None and args.scenario is None:
        print("rcrs render: error: give SCENARIO, or --log with a run log", file=sys.stderr)
        return 2
    warnings: list[str] = []
    try:
        if args.log is not None:
            log = read_run_log(args.log)
            if args.seed is not None and args.seed != log.seed:
                raise SimError(f"--seed {args.seed} differs from the log's seed {log.seed}", file=args.log)
            scene = scene_from_log(_logged_scenario(args, log, warnings), log, args.cycle)
        else:
            scenario = scenario_from_args(args)
            if args.cycle is None or args.cycle == 1:
                scene = scene_after_collapse(scenario, args.seed)
            elif args.cycle == 0:  # before the earthquake: the start of a (one-cycle) run
                scene = scene_from_log(scenario, _run_log(scenario, args, 1), 0)
            else:
                scene = scene_from_log(scenario, _run_log(scenario, args, args.cycle), args.cycle)
        save_scene(scene, out, dpi=args.dpi)
    except (SimError, OSError, ValueError) as err:
        print(f"rcrs render: error: {err}", file=sys.stderr)
        return 1
    for warning in warnings:  # after the picture: an error, when there is one, says enough
        print(f"rcrs render: warning: {warning}", file=sys.stderr)
    return 0


def _logged_scenario(args: argparse.Namespace, log: Any, warnings: list[str]) -> Any:
    """The scenario of ``log`` (found as ``rcrs replay`` finds it) with the run's
    overrides and then ``--set``'s; adds to ``warnings`` what differs from the run."""
    from rcrs_adapter.cli.replay import search_roots
    from rcrs_adapter.sim.config import parse_override
    from rcrs_adapter.sim.log import load_logged_scenario

    scenario, found = load_logged_scenario(log.header, args.log, scenario=args.scenario, map_dir=args.map_dir,
                                           config_dir=args.config_dir, search=search_roots(Path(args.log)))
    warnings.extend(found)
    return scenario.with_overrides(dict(parse_override(text) for text in args.overrides))


def _run_log(scenario: Any, args: argparse.Namespace, cycles: int):  # noqa: ANN202 - a RunRecord
    """Run ``args.agents`` on ``scenario`` for ``cycles`` cycles, logging in memory."""
    from rcrs_adapter.cli.run import resolve_agent_factory
    from rcrs_adapter.sim.env import run_episode
    from rcrs_adapter.viz.scene import read_run_log

    stream = io.StringIO()
    run_episode(scenario, resolve_agent_factory(args.agents), seed=args.seed, cycles=cycles, log=stream)
    stream.seek(0)
    return read_run_log(stream)
