"""A JSON-lines record of a game played through the kernel (``rcrs connect --log``).

Line 1, the header: ``{"kernel": "host:port", "agents": [[id, kind], ...],
"config": {...}}`` (the config the agents were given). Then one line per agent
turn, in the order the turns were taken: ``{"t", "agent", "kind", "me": [position,
x, y, hp, damage, buriedness], "seen": n, "heard": n, "commands": [...],
"trace": ...}`` (commands as ``rcrs run --log`` writes them; ``trace`` is what the
agent's optional ``trace()`` returns, left out when None). The last line is the
summary: ``{"summary": {...}}``. No timings: the same game gives the same lines,
agent by agent (between agents, turns are written in the order they were taken,
which follows the network; sort by ``t`` and ``agent`` for a canonical order).

>>> import io
>>> from rcrs_adapter.sim.api import HumanView, Observation, Rest
>>> out = io.StringIO()
>>> log = GameLog(out)
>>> me = HumanView(7, "police", 10, 1.0, 2.0, 10000, 0, 0)
>>> log.turn(7, "police", Observation(time=3, agent_id=7, me=me, changes={}), [Rest()], None)
>>> out.getvalue()
'{"t": 3, "agent": 7, "kind": "police", "me": [10, 1, 2, 10000, 0, 0], "seen": 0, "heard": 0, "commands": [{"type": "Rest"}]}\\n'
"""

from __future__ import annotations

import json
from collections.abc import Mapping, Sequence
from typing import IO, Any

from rcrs_adapter.sim.api import Command, Observation
from rcrs_adapter.sim.log import command_to_json

__all__ = ["GameLog"]


def _number(value: float) -> float | int:
    return int(value) if float(value).is_integer() else round(float(value), 1)


class GameLog:
    """Writes the lines; the caller owns ``stream``."""

    def __init__(self, stream: IO[str]) -> None:
        self.stream = stream

    def _write(self, row: Mapping[str, Any]) -> None:
        # default=str: an agent's trace that is not JSON still gets written, as text
        self.stream.write(json.dumps(row, separators=(", ", ": "), default=str) + "\n")

    def header(self, kernel: str, agents: Mapping[int, str], config: Mapping[str, str]) -> None:
        self._write({"kernel": kernel, "agents": [[a, agents[a]] for a in sorted(agents)],
                     "config": dict(sorted(config.items()))})

    def turn(self, agent_id: int, kind: str, observation: Observation, commands: Sequence[Command],
             trace: Any) -> None:
        me = observation.me
        row: dict[str, Any] = {
            "t": observation.time,
            "agent": agent_id,
            "kind": kind,
            "me": [me.position, _number(me.x), _number(me.y), me.hp, me.damage, me.buriedness],
            "seen": len(observation.changes),
            "heard": len(observation.heard),
            "commands": [command_to_json(c) for c in commands],
        }
        if trace is not None:
            row["trace"] = trace
        self._write(row)

    def turn_of(self, session: Any, observation: Observation, commands: Sequence[Command]) -> None:
        """The line of one turn of a client session (``on_turn`` of
        :func:`~rcrs_adapter.kernel.client.run_agents`), with its agent's trace."""
        trace = getattr(session.agent, "trace", None)
        self.turn(session.agent_id, session.kind, observation, commands, trace() if callable(trace) else None)

    def footer(self, summary: Mapping[str, Any]) -> None:
        self._write({"summary": dict(summary)})
        self.stream.flush()
