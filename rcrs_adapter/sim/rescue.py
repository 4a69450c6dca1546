"""Rescue, load and unload: the misc simulator's commands (and the traffic
simulator's load/unload moves).

* ``AKRescue(target)``: only a Fire Brigade, in the same area as a buried
  ``target`` other than itself; each accepted command lowers buriedness by 1, so
  several brigades on one target add up.
* ``AKLoad(target)``: an Ambulance Team not already carrying anyone takes an
  unburied civilian in its own area; the civilian's position becomes the
  ambulance's id and it leaves any refuge bed or waiting list.
* ``AKUnload``: the carried civilian is put down at the ambulance's position; in a
  refuge a damaged civilian joins the waiting list (and takes a bed when free, see
  :func:`rcrs_adapter.sim.damage.admit_to_refuges`).

The kernel has already checked that the sender is alive and not buried; the
checks here are the simulators' own. Refused commands come back with a reason.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field

from rcrs_adapter.sim.api import EntityId, Load, Rejected, Rescue, Unload
from rcrs_adapter.sim.world import World

__all__ = ["RescueOutcome", "apply_rescues", "apply_loads"]


@dataclass
class RescueOutcome:
    """What the rescue phase did: refusals per agent, civilians whose buriedness
    reached 0 this cycle, and (loaded, unloaded) civilian ids."""

    rejected: dict[EntityId, list[Rejected]] = field(default_factory=dict)
    unburied: list[EntityId] = field(default_factory=list)
    loaded: list[EntityId] = field(default_factory=list)
    unloaded: list[EntityId] = field(default_factory=list)

    def refuse(self, agent: EntityId, command: object, reason: str) -> None:
        self.rejected.setdefault(agent, []).append(Rejected(command, reason))  # type: ignore[arg-type]


def apply_rescues(world: World, commands: Sequence[tuple[EntityId, Rescue]],
                  outcome: RescueOutcome | None = None) -> RescueOutcome:
    """Apply this cycle's ``Rescue`` commands in order.

    >>> from rcrs_adapter.sim.world import Area, Edge, Human
    >>> sq = tuple(Edge(a, b) for a, b in [((0, 0), (9, 0)), ((9, 0), (9, 9)), ((9, 9), (0, 9)), ((0, 9), (0, 0))])
    >>> w = World({1: Area(1, "building", sq)}, {5: Human(5, "civilian", 1, 4, 4, buriedness=2),
    ...           8: Human(8, "fire", 1, 4, 4), 9: Human(9, "fire", 1, 4, 4)})
    >>> out = apply_rescues(w, [(8, Rescue(5)), (9, Rescue(5))])
    >>> w.humans[5].buriedness, out.unburied
    (0, [5])
    """
    outcome = outcome or RescueOutcome()
    for agent_id, command in commands:
        agent = world.humans[agent_id]
        target = world.humans.get(command.target) if isinstance(command.target, int) else None
        if agent.kind != "fire":
            outcome.refuse(agent_id, command, "rescue: only a fire brigade can rescue")
        elif target is None:
            outcome.refuse(agent_id, command, f"rescue: no human {command.target}")
        elif target.id == agent_id:
            outcome.refuse(agent_id, command, "rescue: an agent cannot rescue itself")
        elif target.position != agent.position:
            outcome.refuse(agent_id, command, "rescue: target is not in the agent's area")
        elif target.buriedness <= 0:
            outcome.refuse(agent_id, command, "rescue: target is not buried")
        else:
            target.buriedness -= 1
            if target.buriedness == 0:
                outcome.unburied.append(target.id)
    return outcome


def apply_loads(world: World, commands: Sequence[tuple[EntityId, Load | Unload]],
                outcome: RescueOutcome | None = None) -> RescueOutcome:
    """Apply this cycle's ``Load``/``Unload`` commands in order.

    >>> from rcrs_adapter.sim.world import Area, Edge, Human
    >>> sq = tuple(Edge(a, b) for a, b in [((0, 0), (9, 0)), ((9, 0), (9, 9)), ((9, 9), (0, 9)), ((0, 9), (0, 0))])
    >>> w = World({1: Area(1, "building", sq)}, {5: Human(5, "civilian", 1, 4, 4),
    ...           7: Human(7, "ambulance", 1, 3, 3)})
    >>> _ = apply_loads(w, [(7, Load(5))])
    >>> w.humans[5].position, w.humans[7].carrying
    (7, 5)
    """
    outcome = outcome or RescueOutcome()
    for agent_id, command in commands:
        agent = world.humans[agent_id]
        if agent.kind != "ambulance":
            outcome.refuse(agent_id, command, f"{type(command).__name__.lower()}: only an ambulance team can")
            continue
        if isinstance(command, Load):
            target = world.humans.get(command.target) if isinstance(command.target, int) else None
            if agent.carrying is not None:
                outcome.refuse(agent_id, command, "load: already carrying a civilian")
            elif target is None or target.kind != "civilian":
                outcome.refuse(agent_id, command, f"load: {command.target} is not a civilian")
            elif target.position != agent.position:
                outcome.refuse(agent_id, command, "load: target is not in the agent's area")
            elif target.buriedness > 0:
                outcome.refuse(agent_id, command, "load: target is buried")
            else:
                area = world.areas.get(target.position)
                if area is not None and area.is_refuge:
                    for ids in (area.occupied_beds, area.waiting_list):
                        if target.id in ids:
                            ids.remove(target.id)
                target.position = agent_id
                target.carried_by = agent_id
                target.x, target.y = agent.x, agent.y
                agent.carrying = target.id
                outcome.loaded.append(target.id)
        else:
            if agent.carrying is None:
                outcome.refuse(agent_id, command, "unload: not carrying anyone")
                continue
            target = world.humans[agent.carrying]
            target.position = agent.position
            target.carried_by = None
            target.x, target.y = agent.x, agent.y
            agent.carrying = None
            outcome.unloaded.append(target.id)
    return outcome
