"""``rcrs generate OUT_DIR``: write a generated grid city as an RCRS scenario folder.

The folder holds ``map/map.gml``, ``map/scenario.xml`` and ``config/`` exactly as
the RCRS server reads them. Size the city with ``--roads N`` (a square grid with
about N roads, and about ``--buildings M`` buildings when given) or with
``--rows``/``--cols``; place refuges (bottom right by default), civilians in
random buildings and agents on random streets, all seeded.
"""

from __future__ import annotations

import argparse
import sys

__all__ = ["add_parser", "run"]


def run(args: argparse.Namespace) -> int:
    from rcrs_adapter.sim.config import parse_override
    from rcrs_adapter.sim.errors import SimError
    from rcrs_adapter.sim.generator import generate_city, grid_for, random_placements, write_scenario

    try:
        if args.rows or args.cols:
            rows, cols, per_block = args.rows or args.cols, args.cols or args.rows, args.buildings_per_block or 3
        elif args.roads:
            rows, cols, per_block = grid_for(
                args.roads, buildings=args.buildings, buildings_per_block=args.buildings_per_block or 3
            )
        else:
            print("rcrs generate: give --roads N or --rows R --cols C", file=sys.stderr)
            return 2
        city = generate_city(
            rows,
            cols,
            block_size_m=args.block_size,
            road_width_m=args.road_width,
            buildings_per_block=per_block,
            seed=args.seed,
        )
        placements = random_placements(
            city,
            civilians=args.civilians,
            police=args.police,
            ambulance=args.ambulance,
            fire=args.fire,
            refuges=args.refuges,
            refuge_corner=args.refuge_corner,
            seed=args.seed,
        )
        overrides = dict(parse_override(text) for text in args.overrides)
        out = write_scenario(args.out_dir, city, placements, overrides, overwrite=args.force)
    except SimError as err:
        print(f"rcrs generate: {err}", file=sys.stderr)
        return 1
    except OSError as err:
        print(f"rcrs generate: {args.out_dir}: {err.strerror or err}", file=sys.stderr)
        return 1
    width, height = city.size_m
    counts = ", ".join(
        _count(n, word)
        for n, word in ((len(city.roads), "road"), (len(city.buildings), "building"), (args.refuges, "refuge"),
                        (args.civilians, "civilian"))  # fmt: skip
    )
    print(
        f"{out}: {rows} x {cols} blocks ({width:.0f} m x {height:.0f} m), {counts}, "
        f"{args.police} police, {args.ambulance} ambulance, {args.fire} fire"
    )
    return 0


def _count(n: int, word: str) -> str:
    return f"{n} {word}" + ("" if n == 1 else "s")


def add_parser(subparsers) -> None:
    parser = subparsers.add_parser(
        "generate", help="write a generated grid city as an RCRS scenario folder", description=__doc__.split("\n\n")[0]
    )
    parser.add_argument("out_dir", metavar="OUT_DIR")
    size = parser.add_argument_group("size")
    size.add_argument("--roads", type=int, help="about this many roads (a square grid)")
    size.add_argument("--buildings", type=int, help="with --roads: about this many buildings")
    size.add_argument("--rows", type=int, help="blocks north to south")
    size.add_argument("--cols", type=int, help="blocks west to east")
    size.add_argument("--buildings-per-block", type=int, help="default 3")
    size.add_argument("--block-size", type=float, default=60.0, metavar="M", help="street spacing in m (default 60)")
    size.add_argument("--road-width", type=float, default=7.0, metavar="M", help="street width in m (default 7)")
    people = parser.add_argument_group("placement")
    people.add_argument("--refuges", type=int, default=1)
    people.add_argument("--refuge-corner", default="bottom-right",
                        choices=("bottom-left", "bottom-right", "top-left", "top-right"))  # fmt: skip
    people.add_argument("--civilians", type=int, default=0)
    people.add_argument("--police", type=int, default=0)
    people.add_argument("--ambulance", type=int, default=0)
    people.add_argument("--fire", type=int, default=0)
    parser.add_argument("--seed", type=int, default=0, help="seeds the layout's floors, codes and placements")
    parser.add_argument("--set", dest="overrides", action="append", default=[], metavar="KEY=VALUE",
                        help="write this config value into config/ (repeatable)")  # fmt: skip
    parser.add_argument("--force", action="store_true", help="write into a non-empty OUT_DIR")
    parser.set_defaults(func=run)
