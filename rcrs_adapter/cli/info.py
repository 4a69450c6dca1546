"""``rcrs info SCENARIO``: what a scenario holds, and what the earthquake does to it.

Counts roads, buildings (refuges included), refuges, civilians and agents by
type; then runs the collapse of t = 1 of a run with the given seed (default: the
config's ``random.seed``), exactly as the run does (``collapse.seed``, when set,
fixes the earthquake whatever the seed), and reports the blockades, their total
repair cost and the civilians the collapse buries.

This module also holds the scenario arguments every ``rcrs`` command shares
(:func:`add_scenario_arguments`, :func:`scenario_from_args`).
"""

from __future__ import annotations

import argparse
import json
import sys
from typing import Any

__all__ = ["add_parser", "add_scenario_arguments", "scenario_from_args", "scenario_info", "run"]


def add_scenario_arguments(parser: argparse.ArgumentParser, *, optional: bool = False) -> None:
    """SCENARIO (left out only when ``optional``), ``--map``, ``--config`` and
    ``--set KEY=VALUE`` (repeatable)."""
    parser.add_argument(
        "scenario",
        metavar="SCENARIO",
        nargs="?" if optional else None,
        help="an RCRS scenario folder (map/map.gml, map/scenario.xml, config/), a folder with "
        "scenario.xml, or a scenario.xml file",
    )
    parser.add_argument("--map", dest="map_dir", metavar="DIR", help="the map folder (or map.gml) to use")
    parser.add_argument("--config", dest="config_dir", metavar="DIR", help="the config folder (or .cfg file) to use")
    parser.add_argument(
        "--set",
        dest="overrides",
        action="append",
        default=[],
        metavar="KEY=VALUE",
        help="override a config key (repeatable); the key must be one the simulator reads",
    )


def scenario_from_args(args: argparse.Namespace):
    """Load the scenario the shared arguments name (raises SimError on bad input)."""
    from rcrs_adapter.sim.config import parse_override
    from rcrs_adapter.sim.scenario import load_scenario

    overrides = dict(parse_override(text) for text in args.overrides)
    return load_scenario(args.scenario, map_dir=args.map_dir, config_dir=args.config_dir, overrides=overrides)


def scenario_info(scenario, seed: int | None = None) -> dict[str, Any]:
    """The ``rcrs info`` figures for a loaded scenario and run seed (None: the
    config's ``random.seed``); the earthquake is the run's, so ``collapse.seed``
    holds it fixed when set (the rows of ``rcrs experiment`` and ``rcrs sweep``
    take ``buried_civilians`` from here)."""
    from rcrs_adapter.viz.scene import collapsed_world

    world, result = collapsed_world(scenario, seed)
    counts = {
        "roads": sum(1 for _ in world.roads()),
        "buildings": sum(1 for _ in world.buildings()),
        "refuges": sum(1 for _ in world.refuges()),
        "civilians": sum(1 for _ in world.civilians()),
        "agents": {
            kind: sum(1 for h in world.agents() if h.kind == kind) for kind in ("police", "ambulance", "fire")
        },
    }
    buried = sum(1 for human_id in result.buried if world.humans[human_id].kind == "civilian")
    return {
        **counts,
        "blockades": len(result.blockades),
        "repair_cost_m2": result.total_repair_cost,
        "buried_civilians": buried,
    }


def run(args: argparse.Namespace) -> int:
    from rcrs_adapter.sim.errors import SimError

    try:
        scenario = scenario_from_args(args)
        info = scenario_info(scenario, args.seed)
    except SimError as err:
        print(f"rcrs info: {err}", file=sys.stderr)
        return 1
    if args.format == "json":
        print(json.dumps(info))
        return 0
    seed = scenario.default_seed if args.seed is None else args.seed
    agents = info["agents"]
    print(f"scenario   {scenario.name} ({scenario.map_path})")
    print(f"roads      {info['roads']}")
    print(f"buildings  {info['buildings']} ({info['refuges']} refuges)")
    print(f"civilians  {info['civilians']}")
    print(f"agents     {agents['police']} police, {agents['ambulance']} ambulance, {agents['fire']} fire")
    print(f"collapse   seed {seed}: {info['blockades']} blockades, {info['repair_cost_m2']} m² to clear, "
          f"{info['buried_civilians']} civilians buried")  # fmt: skip
    return 0


def add_parser(subparsers) -> None:
    parser = subparsers.add_parser(
        "info",
        help="counts of a scenario, and its blockades and buried civilians after the collapse",
        description=__doc__.split("\n\n")[0],
    )
    add_scenario_arguments(parser)
    parser.add_argument("--seed", type=int, default=None, help="run seed (default: the config's random.seed)")
    parser.add_argument("--format", choices=("text", "json"), default="text")
    parser.set_defaults(func=run)
