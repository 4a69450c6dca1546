"""The run log: every cycle's state and messages as JSON lines (``rcrs run --log``).

Line 1 is a ``header`` (scenario, seed, timesteps, the humans at t = 0); then one
``cycle`` line per simulated cycle t with

* ``humans``: ``[id, position, x, y, hp, damage, buriedness]`` for every human;
* ``blockades``: ``created`` and ``changed`` (``[id, road, repair_cost, apexes]``)
  and ``deleted`` ids, against the previous cycle (cycle 1 creates the collapse's);
* ``commands``: the accepted commands of every agent (civilians included);
* ``rejected``: ``[agent, command, reason]`` for every refused one;
* ``messages``: one record per message (sender, channel, bytes, outcome,
  receivers) and ``heard`` is implied by them;
* ``score_rsl21``, ``score_paper``, ``civilians_alive``, and ``milestones`` reached.

Keys are sorted and floats rounded to 0.1 mm, so the same run writes the same
bytes; nothing in the log depends on the clock. Replay: start from the header and
apply each cycle's blockade diff and human rows.
"""

from __future__ import annotations

import base64
import json
from collections.abc import Mapping
from dataclasses import fields
from typing import IO, Any

from rcrs_adapter.sim.api import Command
from rcrs_adapter.sim.world import Blockade, Human, World

__all__ = ["command_to_json", "human_row", "blockade_row", "BlockadeDiff", "RunLog", "dumps"]


def dumps(record: Mapping[str, Any]) -> str:
    """One JSON line: sorted keys, no spaces."""
    return json.dumps(record, sort_keys=True, separators=(",", ":"), allow_nan=False)


def _num(value: float) -> float | int:
    rounded = round(float(value), 1)
    return int(rounded) if rounded.is_integer() else rounded


def command_to_json(command: object) -> dict[str, Any]:
    """A command as JSON (``Speak`` data in base64).

    >>> from rcrs_adapter.sim.api import Speak
    >>> command_to_json(Speak(0, b"Help"))
    {'type': 'Speak', 'channel': 0, 'data': 'SGVscA=='}
    """
    out: dict[str, Any] = {"type": type(command).__name__}
    try:
        names = [f.name for f in fields(command)]  # type: ignore[arg-type]
    except TypeError:
        return {"type": type(command).__name__, "repr": repr(command)[:200]}
    for name in names:
        value = getattr(command, name)
        if isinstance(value, bytes):
            value = base64.b64encode(value).decode("ascii")
        elif isinstance(value, tuple):
            value = list(value)
        elif isinstance(value, float):
            value = _num(value)
        out[name] = value
    return out


def human_row(human: Human) -> list[Any]:
    return [human.id, human.position, _num(human.x), _num(human.y), human.hp, human.damage,
            human.buriedness]


def blockade_row(blockade: Blockade) -> list[Any]:
    return [blockade.id, blockade.road, blockade.repair_cost, [_num(c) for c in blockade.apexes]]


class BlockadeDiff:
    """Tracks the blockades between cycles to log only what changed."""

    def __init__(self) -> None:
        self._last: dict[int, tuple] = {}

    def diff(self, world: World) -> dict[str, list[Any]]:
        now = {b.id: (b.repair_cost, b.apexes) for b in world.blockades.values()}
        created = [blockade_row(world.blockades[i]) for i in sorted(now) if i not in self._last]
        changed = [blockade_row(world.blockades[i]) for i in sorted(now)
                   if i in self._last and self._last[i] != now[i]]
        deleted = sorted(i for i in self._last if i not in now)
        self._last = now
        return {"created": created, "changed": changed, "deleted": deleted}


class RunLog:
    """Writes the JSON lines of one run to a text stream."""

    def __init__(self, stream: IO[str]) -> None:
        self.stream = stream
        self.blockades = BlockadeDiff()

    def header(self, record: Mapping[str, Any]) -> None:
        self.stream.write(dumps({"type": "header", **record}) + "\n")

    def cycle(self, record: Mapping[str, Any]) -> None:
        self.stream.write(dumps({"type": "cycle", **record}) + "\n")

    def footer(self, record: Mapping[str, Any]) -> None:
        self.stream.write(dumps({"type": "result", **record}) + "\n")

    def command_rows(self, commands: Mapping[int, list[Command]]) -> dict[str, list[Any]]:
        return {str(agent): [command_to_json(c) for c in cmds] for agent, cmds in sorted(commands.items()) if cmds}
