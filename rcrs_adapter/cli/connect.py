"""``rcrs connect``: drive our agents on a real RCRS kernel.

    rcrs connect [--host 127.0.0.1] [--port 27931]
                 [--agents default|modeled|PACKAGE.MODULE:FACTORY]
                 [--types police,ambulance,fire] [--timeout S] [--seed N]
                 [--set KEY=VALUE ...] [--max-agents N] [--log FILE] [--verbose]

Connects one agent per free entity of the given types (each its own TCP
connection, as RCRS's launchers do), runs each agent every cycle and exits when
the kernel shuts down, printing one summary line. ``--timeout`` is the longest
wait for the kernel at any point (default 600 s: the kernel waits for all its
agents before cycle 1). ``--set`` adds config keys the kernel does not send (the
modeled team's ``modeled.*``). ``--log FILE`` writes every agent turn as JSON lines
(:mod:`rcrs_adapter.kernel.log`). Exit codes: 0 when the kernel shut down, 1 when
nothing listens, no entity is free, the kernel closes a connection without
Shutdown, a frame is malformed or the kernel falls silent (one line on stderr),
2 usage.
"""

from __future__ import annotations

import argparse
import logging
import sys
from typing import Any

__all__ = ["add_parser", "parse_types", "run"]


def parse_types(text: str) -> tuple[str, ...]:
    """``--types`` as a tuple of agent type names, in order, without repeats.

    >>> parse_types("fire, police")
    ('fire', 'police')
    >>> parse_types("police,boat")
    Traceback (most recent call last):
    ...
    argparse.ArgumentTypeError: unknown agent type 'boat' (give police, ambulance or fire)
    """
    names = tuple(dict.fromkeys(part.strip() for part in text.split(",") if part.strip()))
    for name in names:
        if name not in ("police", "ambulance", "fire"):
            raise argparse.ArgumentTypeError(f"unknown agent type {name!r} (give police, ambulance or fire)")
    if not names:
        raise argparse.ArgumentTypeError("give at least one agent type")
    return names


def _positive(text: str) -> float:
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"not a number: {text!r}") from None
    if not value > 0:
        raise argparse.ArgumentTypeError("must be more than 0")
    return value


def _key_value(text: str) -> tuple[str, str]:
    key, sep, value = text.partition("=")
    if not sep or not key.strip():
        raise argparse.ArgumentTypeError(f"expected KEY=VALUE, got {text!r}")
    return key.strip(), value.strip()


def add_parser(subparsers: Any) -> None:
    parser = subparsers.add_parser("connect", help="drive our agents on a real RCRS kernel",
                                   description=__doc__.split("\n\n")[0])
    parser.add_argument("--host", default="127.0.0.1", help="the kernel's host (default: 127.0.0.1)")
    parser.add_argument("--port", type=int, default=27931, help="the kernel's port (default: 27931)")
    parser.add_argument("--agents", default="default", metavar="SET",
                        help="agent set: default, modeled, null or PACKAGE.MODULE:FACTORY (default: default)")
    parser.add_argument("--types", type=parse_types, default=("police", "ambulance", "fire"),
                        metavar="LIST", help="agent types to connect, comma separated (default: police,ambulance,fire)")
    parser.add_argument("--timeout", type=_positive, default=600.0, metavar="S",
                        help="longest wait for the kernel, in seconds (default: 600)")
    parser.add_argument("--seed", type=int, metavar="N",
                        help="seed of the agents' generators (default: the config's random.seed, else 1)")
    parser.add_argument("--set", dest="extra", type=_key_value, action="append", default=[], metavar="KEY=VALUE",
                        help="add a config key for the agents (repeatable), e.g. modeled.pf.alternatives=5")
    parser.add_argument("--max-agents", type=int, metavar="N", help="take at most N entities")
    parser.add_argument("--log", metavar="FILE", help="write every agent turn as JSON lines to FILE")
    parser.add_argument("--verbose", "-v", action="store_true", help="log every connection and cycle")
    parser.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    from rcrs_adapter.cli.run import AgentSpecError, resolve_agent_factory
    from rcrs_adapter.sim.errors import SimError

    if args.max_agents is not None and args.max_agents < 1:
        print("rcrs connect: error: --max-agents must be at least 1", file=sys.stderr)
        return 2
    if not 0 < args.port < 65536:
        print("rcrs connect: error: --port must be 1..65535", file=sys.stderr)
        return 2
    handler = logging.StreamHandler(sys.stderr)
    handler.setFormatter(logging.Formatter("rcrs connect: %(message)s"))
    logger = logging.getLogger("rcrs_adapter.kernel")
    logger.addHandler(handler)
    logger.setLevel(logging.DEBUG if args.verbose else logging.WARNING)
    logger.propagate = False
    log_file = None
    try:
        try:
            from rcrs_adapter.kernel.client import ClientOptions, connect_agents, run_agents
            from rcrs_adapter.kernel.log import GameLog
        except ImportError as error:
            print(f"rcrs connect: error: the kernel client needs the protobuf package "
                  f"(pip install 'taems[kernel]'): {error}", file=sys.stderr)
            return 1
        options = ClientOptions(host=args.host, port=args.port, types=args.types, timeout=args.timeout,
                                seed=args.seed, name=f"rcrs_adapter {args.agents}", extra_config=dict(args.extra),
                                max_agents=args.max_agents)
        factory = resolve_agent_factory(args.agents)
        if args.log:
            log_file = open(args.log, "w", encoding="utf-8")  # noqa: SIM115 - closed below
        sessions = connect_agents(factory, options)
        game_log = None
        if log_file is not None:
            game_log = GameLog(log_file)
            game_log.header(f"{args.host}:{args.port}", {s.agent_id: s.kind for s in sessions},
                            sessions[0].agent_config)
        summary = run_agents(sessions, options, game_log.turn_of if game_log is not None else None)
        if game_log is not None:
            game_log.footer({"agents": len(summary.agents), "last_time": summary.last_time,
                             "cycles": summary.cycles, "slow_cycles": summary.slow_cycles,
                             "failed_cycles": summary.failed_cycles, "shut_down": summary.shut_down})
    except (SimError, AgentSpecError, ValueError, OSError) as error:
        print(f"rcrs connect: error: {error}", file=sys.stderr)
        return 1
    finally:
        logger.removeHandler(handler)
        if log_file is not None:
            log_file.close()
    print(summary.line())
    return 0
